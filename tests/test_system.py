"""Tier 1-2: the System hand-off, the printer and the templates; no compiler needed."""

import re

import jinja2
import numpy as np
import pytest
import sympy as sp

from robochaos.derive.printer import KernelPrinter
from robochaos.derive.render import _environment
from robochaos.derive.system import Parameter, System, SystemDefinitionError

t, x, y, a = sp.symbols("t x y a")


def make(**kw):
    base = dict(name="s", time=t, states=(x, y), parameters=(Parameter(a, 1.0),), rhs=(y, -a * x))
    return System(**{**base, **kw})


@pytest.mark.parametrize(
    "kw, match",
    [
        (dict(rhs=(y,)), "1 expressions for 2 states"),
        (dict(rhs=(y, -sp.Symbol("b") * x)), "uses b, which is not a state"),
        (dict(parameters=(Parameter(a, 1.0), Parameter(a, 2.0))), "names used twice"),
        (dict(rhs=(y, sp.Piecewise((x, x > 0), (0, True)))), "cannot be compiled"),
        (dict(rhs=(y, sp.Function("g")(x))), "cannot be compiled"),
        (dict(name="not a name"), "Python identifier"),
        (dict(derived=((sp.Symbol("k"), a * x),)), "derived constant `k` uses x"),
        (dict(starts={"s0": (1,)}), "start `s0` has 1 values for 2 states"),
        (dict(escape={"z": 10.0}), "`escape` names z, not a state"),
        (dict(escape={x: 0.0}), "escape bound of x must be a positive finite number, got 0.0"),
    ],
)
def test_bad_systems_are_refused_by_name(kw, match):
    with pytest.raises(SystemDefinitionError, match=match):
        make(**kw)


def test_parameter_default_and_bound_are_checked():
    with pytest.raises(SystemDefinitionError, match="numeric default"):
        Parameter(a, "abc")
    with pytest.raises(SystemDefinitionError, match="violates its bound"):
        Parameter(a, -1.0, greater_than=0)


def test_printer_names_missing_symbol_and_unrolls_powers():
    p = KernelPrinter({x: "y[0]"})
    assert p.doprint(x**3) == "(y[0]*y[0]*y[0])"
    assert p.doprint(1 / (x + 1) ** 2) == "1.0/((y[0] + 1)*(y[0] + 1))"
    assert p.doprint(x**-2) == "1.0/(y[0]*y[0])"
    assert p.doprint(sp.sqrt(x)) == "sqrt(y[0])"
    with pytest.raises(ValueError, match="`b` is missing"):
        p.doprint(x + sp.Symbol("b"))
    with pytest.raises(ValueError, match="uses `erf`"):
        p.doprint(sp.erf(x))


def test_printed_expression_evaluates_like_sympy(rng):
    expr = sp.sin(x) ** 2 / (1 + x**4) - sp.Rational(3, 7) * sp.sqrt(x) + sp.pi
    code = KernelPrinter({x: "x"}).doprint(expr)
    import math

    env = {n: getattr(math, n) for n in ("sin", "sqrt", "cos")} | {"M_PI": math.pi}
    for v in rng.uniform(0.1, 3, 5):
        assert eval(code, env | {"x": v}) == pytest.approx(float(expr.subs(x, v)), rel=1e-14)


def test_templates_fail_on_undefined_names():
    env = _environment()
    with pytest.raises(jinja2.UndefinedError):
        env.from_string("{{ k.misspelt }}").render(k={})


def _derived_system(parameters):
    """Derived constants that share subexpressions, one read by later ones (k1), and one long line."""
    a, b = (p.symbol for p in parameters if p.name in ("a", "b"))
    k1, k2, k3, k4 = sp.symbols("k1 k2 k3 k4", real=True)
    derived = (
        (k1, a + b),
        (k2, (k1 * a + 1) ** 2 + sp.sin(k1 * a + 1)),
        (k3, sp.cos(k1 * a + 1) / (k2 + 3)),
        (k4, sp.expand((a + 2 * b + k1 + k2 + k3 + 1) ** 5)),
    )
    return make(parameters=parameters, derived=derived), derived


def test_derived_constants_are_cse_d_in_order_named_and_wrapped(tmp_path, rng):
    """The derived block (CSE'd, each temporary placed before its first use, lines wrapped) computes
    what sympy computes, in the generated Python twin; every generated line fits WIDTH; constants
    are read by name, so a new parameter renumbers the enum, not the kernels' lines."""
    from robochaos.derive.codegen import WIDTH, derive_kernels
    from robochaos.derive.render import render_kernels, write_system
    from robochaos.runtime import constants

    b = sp.Symbol("b", real=True)
    system, derived = _derived_system((Parameter(a, 1.0), Parameter(b, 0.5)))
    write_system(derive_kernels(system), tmp_path / "s", "test")
    for v in rng.uniform(0.1, 1, (5, 2)):
        values = {a: v[0], b: v[1]}
        for sym, expr in derived:
            values[sym] = float(expr.xreplace(values))
        got = constants.derived(tmp_path / "s", v)
        np.testing.assert_allclose(got[2:6], [values[s] for s, _ in derived], rtol=1e-12)
    kernels = render_kernels(derive_kernels(system), "test")
    assert max(len(line) for line in kernels.splitlines()[5:]) <= WIDTH  # below the banner
    body = _function(kernels, "_derived")
    assert "c[C_k1] = " in body and not re.search(r"c\[\d", body)

    wider, _ = _derived_system((Parameter(a, 1.0), Parameter(sp.Symbol("z", real=True), 0.0), Parameter(b, 0.5)))
    assert _function(render_kernels(derive_kernels(wider), "test"), "_derived") == body


def _function(kernels: str, name: str) -> str:
    start = kernels.index(f"cdef inline void {name}(")
    return kernels[start : kernels.index("cdef inline", start + 1)]
