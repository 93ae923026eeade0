"""The engine beyond two degrees of freedom: natural frequencies as roots found by the kernels.

Three checks that share nothing with the engine's algebra: three Duffing oscillators mixed by a
non-orthogonal matrix (the modal coefficients are known), the three-mass chain of
examples/chain3.py against its modal closed form (the frequencies and shapes of a fixed-fixed
chain, the modal masses), and the chain's compiled slow flow against a direct integration of its
full equations as eps shrinks.
"""

import math

import numpy as np
import pytest
import sympy as sp
from conftest import ROOT, write_system_dir
from references import LONG_RUN, assert_matches_sympy, compiled_slow_flow, sympy_functions

from robochaos.derive.load import load_problem_file
from robochaos.derive.mms.engine import solve
from robochaos.derive.mms.problem import MMSError, MMSProblem, Ordering, Resonance, omega
from robochaos.derive.realroot import RealRoot, real_root
from robochaos.derive.system import Parameter, System
from robochaos.runtime.model import Model

t = sp.Symbol("t", real=True)
MIX = sp.Matrix([[1, 2, 1], [1, -1, 1], [0, 1, 2]])  # x = MIX z; not orthogonal: K0 is not symmetric
W = (3, 2, 1)


def resolve(expr, intermediates):
    for sym, value in reversed(intermediates):
        expr = expr.xreplace({sym: value})
    return expr


def mixed_duffings(T):
    x, v, a = (sp.symbols(f"{s}1:4", real=True) for s in ("x", "v", "a"))
    mus, als = sp.symbols("mu1:4", real=True), sp.symbols("alpha1:4", real=True)
    z, zd = T.inv() * sp.Matrix(x), T.inv() * sp.Matrix(v)
    modal = sp.Matrix([2 * mus[k] * zd[k] + W[k] ** 2 * z[k] + als[k] * z[k] ** 3 for k in range(3)])
    eqs = sp.Matrix(a) + T * modal
    return (
        MMSProblem(
            name="mixed3",
            description="",
            time=t,
            coordinates=x,
            velocities=v,
            accelerations=a,
            equations=tuple(sp.expand(e) for e in eqs),
            parameters=tuple(Parameter(s, 0.1) for s in (*mus, *als)),
            derived=(),
            forcing_frequency=sp.Integer(1),
            ordering=Ordering("weak damping", {m: 2 for m in mus}),
        ),
        mus,
        als,
    )


def test_three_mixed_duffing_oscillators_decouple():
    """A_k' = -mu_k A_k + 3 i alpha_k/(2 w_k T_1k^2) A_k^2 Ab_k for each mode and nothing else, with the
    frequencies left as roots of the characteristic polynomial (no closed form used by the engine)."""
    prob, mus, als = mixed_duffings(MIX)
    res = solve(prob)
    names = {str(s) for s, _ in res.intermediates}
    assert {"Lc0", "Lc3", "d21"} <= names and "Lq1" not in names  # roots, and left eigenvectors
    A, Ab = res.amplitudes, res.conjugates
    for k in range(3):
        expected = -mus[k] * A[k] + 3 * sp.I * als[k] / (2 * W[k] * MIX[0, k] ** 2) * A[k] ** 2 * Ab[k]
        got = sp.expand(resolve(res.amplitude_equations[k], res.intermediates))
        assert sp.simplify(got - expected) == 0, (k, got)


def test_two_mixed_duffing_oscillators_to_fifth_order_give_each_backbone():
    """Free and undamped to eps^5: in the mixed coordinates each mode keeps the second-order
    Duffing backbone A' = i 3 alpha/(2 w c^2) |A|^2 A - i 15 alpha^2/(16 w^3 c^4) |A|^4 A (c = T_1k,
    the mode-shape normalisation), with no cross-coupling at either order (exact)."""
    T, w = sp.Matrix([[1, 2], [1, -1]]), (2, 1)
    x, v, a = (sp.symbols(f"{s}1:3", real=True) for s in ("x", "v", "a"))
    als = sp.symbols("alpha1:3", real=True)
    z = T.inv() * sp.Matrix(x)
    eqs = sp.Matrix(a) + T * sp.Matrix([w[k] ** 2 * z[k] + als[k] * z[k] ** 3 for k in range(2)])
    prob = MMSProblem(
        name="free2",
        description="",
        time=t,
        coordinates=x,
        velocities=v,
        accelerations=a,
        equations=tuple(sp.expand(e) for e in eqs),
        parameters=tuple(Parameter(s, 0.1) for s in als),
        derived=(),
        forcing_frequency=sp.Integer(1),
        ordering=Ordering("free", {}),
        order=5,
    )
    res = solve(prob)
    A, Ab = res.amplitudes, res.conjugates
    for k in range(2):
        c = T[0, k]
        expected = sp.I * (
            3 * als[k] / (2 * w[k] * c**2) * A[k] ** 2 * Ab[k]
            - 15 * als[k] ** 2 / (16 * w[k] ** 3 * c**4) * A[k] ** 3 * Ab[k] ** 2
        )
        assert sp.simplify(resolve(res.amplitude_equations[k], res.intermediates) - expected) == 0


def test_a_mode_that_leaves_the_first_coordinate_at_rest_is_normalised_on_the_next():
    """Mixing whose third mode is (0, 1, 2): it cannot be (1, c23, c33); it is (c13, 1, c33) with
    c13 = 0, and its cubic coefficient is 3 i alpha_3/(2 w_3 T_23^2)."""
    T = sp.Matrix([[1, 2, 0], [1, -1, 1], [0, 1, 2]])
    prob, mus, als = mixed_duffings(T)
    res = solve(prob)
    values = dict(res.intermediates)
    assert "c33" in map(str, values) and "c23" not in map(str, values)
    assert sp.simplify(resolve(sp.Symbol("c13", real=True), res.intermediates)) == 0
    A, Ab = res.amplitudes, res.conjugates
    expected = -mus[2] * A[2] + 3 * sp.I * als[2] / (2 * W[2] * T[1, 2] ** 2) * A[2] ** 2 * Ab[2]
    assert sp.simplify(sp.expand(resolve(res.amplitude_equations[2], res.intermediates)) - expected) == 0


@pytest.fixture(scope="module")
def chain(tmp_path_factory):
    """(problem, result, slow flow System, compiled slow flow) of examples/chain3.py."""
    prob = load_problem_file(ROOT / "examples" / "chain3.py")
    return prob, *compiled_slow_flow(prob, tmp_path_factory.mktemp("chain3"))


def chain_closed_form(k, alpha, c, F, Omega):
    """Modes of the fixed-fixed chain: omega^2 = (2 + s sqrt 2) k, shapes (1, -s sqrt 2, 1) and
    (1, 0, -1); modal masses 4, 2, 4. With the dashpot on m3 and the cubic spring on m1 (shape
    components 1): damping c phi_3^2/(2 m), own cubic 3 alpha/(2 omega m), cross 6 alpha/(2 omega m),
    forcing on m1 -F/(4 omega m) (J24, mode 2 only)."""
    w = [math.sqrt((2 + math.sqrt(2)) * k), math.sqrt(2 * k), math.sqrt((2 - math.sqrt(2)) * k)]
    m = [4.0, 2.0, 4.0]
    out = {f"omega{i + 1}": w[i] for i in range(3)}
    out |= {"c21": -math.sqrt(2), "c31": 1.0, "c22": 0.0, "c32": -1.0, "c23": math.sqrt(2), "c33": 1.0}
    for i in range(3):
        out[f"J{i + 1}21"] = c / (2 * m[i])
        for j in range(3):
            out[f"J{i + 1}2{3 + j}"] = (3 if i == j else 6) * alpha / (2 * w[i] * m[i])
    out["J24"] = -F / (4 * w[1] * m[1])
    out["sigma"] = Omega - w[1]  # the declared Omega = omega2 + sigma
    return out


def test_chain_coefficients_are_the_modal_closed_form(chain, rng):
    """The compiled `_derived` kernel (omega_k from its root finder) against the chain's closed form."""
    _, _, _, model = chain
    for _ in range(4):
        values = {
            "k": rng.uniform(0.2, 5),
            "alpha": rng.uniform(-2, 2),
            "c": rng.uniform(0.01, 1),
            "F": rng.uniform(0.1, 2),
            "Omega": rng.uniform(0.5, 3),
        }
        named = dict(zip(model.manifest["constants"], model.constants(values)))
        for name, value in chain_closed_form(**values).items():
            assert named[name] == pytest.approx(value, rel=1e-12, abs=1e-12), name


def test_chain_kernels_match_sympy(chain, rng):
    """Every constant, the rhs and the Jacobian of the compiled slow flow against plain sympy/numpy
    (RealRoot evaluated by numpy.roots through lambdify)."""

    _, _, system, model = chain
    ref = sympy_functions(system)
    for _ in range(3):
        values = {
            "k": rng.uniform(0.2, 5),
            "alpha": rng.uniform(-2, 2),
            "c": rng.uniform(0.01, 1),
            "F": rng.uniform(0.1, 2),
            "Omega": rng.uniform(0.5, 3),
        }
        assert_matches_sympy(model, ref, values, rng)


def test_chain_damping_rates_are_the_eigenvalues_of_the_damped_chain(chain):
    """J_k21 against -Re of the eigenvalues of the linear chain with its dashpot, by numpy: the
    difference is O(c^2) (it falls by 4 as c halves)."""
    _, _, _, model = chain
    K = np.array([[2.0, -1, 0], [-1, 2, -1], [0, -1, 2]])
    errors = []
    for c in (0.08, 0.04, 0.02):
        named = dict(zip(model.manifest["constants"], model.constants({"k": 1.0, "c": c})))
        C = np.diag([0.0, 0.0, c])
        lam = np.linalg.eigvals(np.block([[np.zeros((3, 3)), np.eye(3)], [-K, -C]]))
        lam = sorted(lam[lam.imag > 0], key=lambda z: -z.imag)
        errors.append(max(abs(named[f"J{i + 1}21"] + lam[i].real) for i in range(3)))
        for i in range(3):
            assert named[f"omega{i + 1}"] == pytest.approx(lam[i].imag, rel=c)
    rates = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert errors[-1] < 1e-4 and np.all(rates > 1.5), (errors, rates)


def _chain_fourier(full, slows, eps, c=2.0, F=1.0, sigma=0.3):
    """|Fourier coefficient| of x1 at Omega over ten periods of the full chain's steady state, and
    |A2| at each slow flow's steady state (x1's content at omega2 is A2 alone: c12 = 1 and the
    resonant remainder is normalised with a zero first component)."""
    values = {"k": 1.0, "alpha": 1.0, "c": c * eps**2, "F": F * eps**3, "Omega": math.sqrt(2) + sigma * eps**2}
    settle = 30.0 / (c * eps**2 / 4)
    amplitudes = []
    for slow in slows:
        Y, status, *_ = slow.kernels.integrate(
            slow.constants(values), np.zeros(6), [0.0, settle], 1e-12, 1e-16, max_steps=LONG_RUN
        )
        assert status == 0
        amplitudes.append(np.hypot(Y[-1, 2], Y[-1, 3]))
    period = 2 * np.pi / values["Omega"]
    times = settle + np.linspace(0, 10 * period, 4000, endpoint=False)
    Y, status, *_ = full.kernels.integrate(
        full.constants(values), np.zeros(6), np.concatenate([[0.0], times]), 1e-12, 1e-16, max_steps=LONG_RUN
    )
    assert status == 0
    return abs(np.mean(Y[1:, 0] * np.exp(-1j * values["Omega"] * times))), amplitudes


def test_chain_slow_flow_predicts_the_full_equations(chain, user_model):
    """Near the middle mode's primary resonance the slow flow's amplitude matches the full chain's
    with a relative error falling as eps^2 at order 3 (7.9e-3, 1.9e-3 at eps = 0.2, 0.1)."""
    prob, _, _, slow3 = chain
    full = user_model("chain3")
    errors = []
    for eps in (0.2, 0.1):
        a_full, (a3,) = _chain_fourier(full, (slow3,), eps)
        errors.append(abs(a3 - a_full) / a_full)
    assert errors[-1] < 3e-3 and np.log2(errors[0] / errors[1]) > 1.8, errors


@pytest.mark.slow
def test_chain_slow_flow_to_fifth_order_predicts_the_full_equations(chain, user_model, tmp_path):
    """The same with the expansion carried to order 5: the error falls as eps^4 (1.1e-3, 2.0e-4,
    1.3e-5 at eps = 0.4, 0.2, 0.1; order 3: 3.2e-2, 7.9e-3, 1.9e-3): the order-5 terms, the resonant
    remainders of three coupled modes included, are right. (The fast set has order 5 exact on two
    mixed Duffing oscillators.)"""
    from dataclasses import replace

    prob, _, _, slow3 = chain
    _, _, slow5 = compiled_slow_flow(replace(prob, name="chain3_slowflow_o5", order=5), tmp_path)
    full = user_model("chain3")
    errors = []
    for eps in (0.4, 0.2, 0.1):
        a_full, amplitudes = _chain_fourier(full, (slow3, slow5), eps)
        errors.append([abs(a - a_full) / a_full for a in amplitudes])
    errors = np.array(errors)
    rates = np.log2(errors[:-1] / errors[1:])
    assert errors[-1, 0] < 3e-3 and np.all(rates[:, 0] > 1.8), (errors, rates)
    assert errors[-1, 1] < 3e-5 and rates[-1, 1] > 3.5, (errors, rates)


@pytest.fixture(scope="module")
def roots_model(tmp_path_factory):
    """A system whose derived constants are the five roots of its parameters' quintic."""
    cs = sp.symbols("p0:6", real=True)
    y = sp.Symbol("y", real=True)
    system = System(
        name="quintic_roots",
        time=t,
        states=(y,),
        rhs=(sp.Integer(0),),
        parameters=tuple(Parameter(s, 1.0) for s in cs),
        derived=tuple((sp.Symbol(f"r{k}", real=True), RealRoot(k, *cs)) for k in range(1, 6)),
    )
    return Model(write_system_dir(system, tmp_path_factory.mktemp("roots")))


@pytest.mark.parametrize(
    "roots",
    [
        (3.0, 1.0, -0.5, -2.0, -7.0),  # well separated, both signs
        (1e3, 10.0, 1.0, 0.1, 1e-3),  # six decades
        (2.0, 2.0, 1.0, 1.0 + 1e-6, -1.0),  # a double root and a close pair
        (5.0, 5.0, 5.0, 0.0, -4.0),  # a triple root and a zero root
    ],
)
def test_the_kernels_root_finder_against_the_roots(roots_model, roots):
    """The kernels' Laguerre root finder on polynomials built from known roots (times -2.5)."""
    coefficients = -2.5 * np.polynomial.polynomial.polyfromroots(roots)
    got = roots_model.constants(dict(zip([f"p{j}" for j in range(6)], coefficients)))[6:11]
    multiple = len(set(np.round(roots, 3))) < len(roots)
    tol = 1e-4 if multiple else 1e-12  # a root of multiplicity m is only defined to eps^(1/m)
    np.testing.assert_allclose(got, sorted(roots, reverse=True), rtol=tol, atol=tol)
    assert [real_root(k, *coefficients) for k in range(1, 6)] == pytest.approx(got, rel=tol, abs=tol)


def test_the_root_finder_gives_nan_unless_every_root_is_real(roots_model):
    """(x^2 + 1)(x - 1)(x - 2)(x - 3): two roots are complex, so no k is answered; nor a zero leading
    coefficient."""
    coefficients = np.polynomial.polynomial.polymul([1, 0, 1], np.polynomial.polynomial.polyfromroots([1, 2, 3]))
    for c in (coefficients, [1.0, 2, 3, 4, 5, 0]):
        got = roots_model.constants(dict(zip([f"p{j}" for j in range(6)], c)))[6:11]
        assert np.all(np.isnan(got))
        assert all(math.isnan(real_root(k, *c)) for k in range(1, 6))


def test_real_root_is_exact_for_rational_coefficients():
    assert RealRoot(2, -6, 11, -6, 1) == 2 and RealRoot(1, 2, 0, -1) == sp.sqrt(2)
    with pytest.raises(ValueError, match="k must be an integer in 1..3"):
        RealRoot(4, -6, 11, -6, 1)


def test_a_real_root_over_scattered_constants_is_refused_at_generation(tmp_path):
    """The kernels read a RealRoot's coefficients as one array: they must be consecutive slots."""
    from robochaos.derive.codegen import derive_kernels

    a, b, c, y = sp.symbols("a b c y", real=True)
    system = System(
        name="scattered",
        time=t,
        states=(y,),
        rhs=(-y,),
        parameters=tuple(Parameter(s, 1.0) for s in (a, b, c)),
        derived=((sp.Symbol("r", real=True), RealRoot(1, a, c, b)),),
    )
    with pytest.raises(ValueError, match="must be consecutive derived constants"):
        derive_kernels(system)


def test_a_double_natural_frequency_is_refused_as_such():
    """Three masses with the same frequency on a ring of equal springs (omega^2 = 3k twice): the modes
    of the double root are not separable, and the message says so instead of blaming a coordinate."""
    x, v, a = (sp.symbols(f"{s}1:4", real=True) for s in ("x", "v", "a"))
    k, mu = sp.symbols("k mu", real=True)
    ring = [2 * x[i] - x[(i + 1) % 3] - x[(i - 1) % 3] for i in range(3)]
    prob = MMSProblem(
        name="ring",
        description="",
        time=t,
        coordinates=x,
        velocities=v,
        accelerations=a,
        equations=tuple(a[i] + k * (x[i] + ring[i]) + 2 * mu * v[i] + x[i] ** 3 for i in range(3)),
        parameters=(Parameter(k, 1.0), Parameter(mu, 0.1)),
        derived=(),
        forcing_frequency=sp.Integer(1),
        ordering=Ordering("weak damping", {mu: 2}),
    )
    with pytest.raises(MMSError, match=r"omega1 is a multiple root .* 1:1 internal resonance"):
        solve(prob)


def test_one_to_one_internal_resonance_gives_the_textbook_amplitude_equations():
    """x1'' + 2 mu x1' + w1^2 x1 + alpha x1^3 + beta x1 x2^2 = 0 and its mirror, w1 = w2 + eps^2 sigma
    declared (Eq(omega1, omega2)): A1' = -mu A1 + i/(2 w1) (3 alpha |A1|^2 A1 + 2 beta |A2|^2 A1
    + beta A2^2 Ab1 e^{-2 i sigma t}) and the mirror (hand-derived: the harmonic 2 w2 - w1 is secular
    for mode 1). Mode 2, (0, 1), is normalised on x2; each harmonic counts for every mode it hits."""
    x, v, a = (sp.symbols(f"{s}1:3", real=True) for s in ("x", "v", "a"))
    w1, w2, alpha, beta, mu = sp.symbols("w1 w2 alpha beta mu", positive=True)
    sigma = sp.Symbol("sigma", real=True)
    eqs = (
        a[0] + 2 * mu * v[0] + w1**2 * x[0] + alpha * x[0] ** 3 + beta * x[0] * x[1] ** 2,
        a[1] + 2 * mu * v[1] + w2**2 * x[1] + alpha * x[1] ** 3 + beta * x[1] * x[0] ** 2,
    )
    prob = MMSProblem(
        name="one_to_one",
        description="",
        time=t,
        coordinates=x,
        velocities=v,
        accelerations=a,
        equations=eqs,
        parameters=tuple(Parameter(s, d) for s, d in ((w1, 1.05), (w2, 1.0), (alpha, 1.0), (beta, 0.5), (mu, 0.1))),
        derived=(),
        forcing_frequency=sp.Integer(1),
        ordering=Ordering("weak damping", {mu: 2}),
        resonances=(Resonance(sp.Eq(omega(1), omega(2)), sigma),),
    )
    res = solve(prob)
    A, Ab = res.amplitudes, res.conjugates
    X, Xb, _ = res.detunings[0]  # X = e^{i sigma t}, sigma = omega1 - omega2
    w = {w1: sp.Symbol("W1", positive=True), w2: sp.Symbol("W2", positive=True)}
    frequencies = {sp.Symbol("omega1", positive=True): w[w1], sp.Symbol("omega2", positive=True): w[w2]}
    for k, (om, pair) in enumerate(((w1, Xb**2), (w2, X**2))):
        l = 1 - k
        expected = -mu * A[k] + sp.I / (2 * w[om]) * (
            3 * alpha * A[k] ** 2 * Ab[k] + 2 * beta * A[l] * Ab[l] * A[k] + beta * A[l] ** 2 * Ab[k] * pair
        )
        got = res.amplitude_equations[k]
        for sym, value in reversed(res.intermediates):  # mode shapes resolved; omega_k kept as w_k (w1 > w2)
            if str(sym) not in ("omega1", "omega2"):
                got = got.xreplace({sym: value})
        assert sp.simplify(got.xreplace(frequencies) - expected) == 0, k
