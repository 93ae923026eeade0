"""Tier 1-2: the System hand-off, the printer and the templates; no compiler needed."""

import jinja2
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
