"""The multiple-scales engine against textbook results, linear algebra and bad input."""

import dataclasses

import numpy as np
import pytest
import sympy as sp
from conftest import ROOT
from references import LONG_RUN, superharmonic_response

from robochaos.derive.load import load_problem_file
from robochaos.derive.mms.engine import solve
from robochaos.derive.mms.problem import FORCING, MMSError, MMSProblem, Ordering, Resonance, omega
from robochaos.derive.system import Parameter

t = sp.Symbol("t", real=True)


def resolve(expr, intermediates):
    """Substitute the engine's intermediate quantities (last first) until none is left."""
    for sym, value in reversed(intermediates):
        expr = expr.xreplace({sym: value})
    return expr


def test_duffing_primary_resonance_is_nayfeh_and_mook():
    """A' = -mu A + 3 i alpha/(2 w0) A^2 Ab - i F/(4 w0) e^{i sigma t}: Nayfeh and Mook (1979), eq. 4.1.14,
    which in their polar form A = a/2 e^{i beta} (a = 2 a1 of the project's A = a1 e^{i b1}) is a' = -mu a + F/(2 w0) sin g,
    a g' = sigma a - 3 alpha a^3/(8 w0) + F/(2 w0) cos g, g = sigma t - beta."""
    prob = load_problem_file(ROOT / "examples" / "duffing.py")
    res = solve(prob)
    (eq,) = res.amplitude_equations
    A, Ab = res.amplitudes[0], res.conjugates[0]
    X = res.detunings[0][0]
    mu, w0, alpha, F = (sp.Symbol(n, real=True) for n in ("mu", "w0", "alpha", "F"))
    expected = -mu * A + 3 * sp.I * alpha / (2 * w0) * A**2 * Ab - sp.I * F / (4 * w0) * X
    w0p = sp.Symbol("w0", positive=True)
    diff = resolve(eq - expected, res.intermediates).xreplace({w0: w0p})
    assert sp.simplify(diff) == 0


def test_a_term_pushed_past_the_order_is_named_not_dropped_silently():
    """Nayfeh's ordering (x = eps x0, the cubic coefficient at eps) written into this engine, whose
    states carry eps already, puts alpha x^3 at eps^4, past the order-3 expansion: the slow flow
    comes out linear, and a warning names the term. The engine's own ordering keeps it, silently."""
    import dataclasses

    prob = load_problem_file(ROOT / "examples" / "duffing.py")
    mu, alpha, F = (sp.Symbol(n, real=True) for n in ("mu", "alpha", "F"))
    nayfeh = dataclasses.replace(prob, ordering=Ordering("Nayfeh's, misread", {mu: 2, F: 3, alpha: 1}))
    res = solve(nayfeh)
    (eq,) = res.amplitude_equations
    A, Ab = res.amplitudes[0], res.conjugates[0]
    assert sp.Poly(resolve(eq, res.intermediates), A, Ab).total_degree() == 1  # the cubic term is gone
    (warning,) = res.warnings
    assert "equation 1" in warning and "alpha*x**3 (at eps^4)" in warning and "Nayfeh" in warning
    assert solve(prob).warnings == []


def test_an_order_one_detuning_and_an_undeclared_near_resonance_are_warned_with_the_numbers():
    """Duffing's primary resonance declared where the defaults put the forcing at 3 w0 (sigma = 2,
    of order one); the consistent PD variant, whose defaults put omega2 within 2.7 % of the forcing
    that no declared condition covers (the paper's second condition would)."""
    import dataclasses

    from robochaos.derive.models import pd_mms

    prob = load_problem_file(ROOT / "examples" / "duffing.py")
    far = dataclasses.replace(
        prob,
        parameters=tuple(
            dataclasses.replace(p, default=3.0) if p.symbol.name == "Omega" else p for p in prob.parameters
        ),
    )
    (warning,) = solve(far).warnings
    assert "far from holding" in warning and "= 2 against terms of 3" in warning and "numbering" in warning
    near = [w for w in solve(pd_mms.problem("consistent")).warnings if "near resonance" in w]
    assert len(near) == 1 and "-Omega_f + omega2 = -0.0265" in near[0] and "2.7%" in near[0], near
    assert not any("near resonance" in w for w in solve(pd_mms.problem("paper")).warnings)


ROTATION = sp.Matrix([[sp.Rational(3, 5), -sp.Rational(4, 5)], [sp.Rational(4, 5), sp.Rational(3, 5)]])
SKEW = sp.Matrix([[1, 2], [1, -1]])  # not orthogonal: K0 = T diag(w^2) T^-1 is not symmetric
W = (2, 1)  # natural frequencies of z1, z2; omega1 is the higher


def rotated_duffings(T=ROTATION):
    """x = T z with z_k'' + 2 mu_k z_k' + w_k^2 z_k + alpha_k z_k^3 = 0, as an MMSProblem in x."""
    x1, x2, v1, v2, a1, a2 = sp.symbols("x1 x2 v1 v2 a1 a2", real=True)
    mu1, mu2, al1, al2 = sp.symbols("mu1 mu2 alpha1 alpha2", real=True)
    x, v, acc = sp.Matrix([x1, x2]), sp.Matrix([v1, v2]), sp.Matrix([a1, a2])
    z, zd = T.inv() * x, T.inv() * v
    modal = sp.Matrix(
        [2 * m * zd[k] + W[k] ** 2 * z[k] + al * z[k] ** 3 for k, (m, al) in enumerate(((mu1, al1), (mu2, al2)))]
    )
    eqs = acc + T * modal
    prob = MMSProblem(
        name="rotated",
        description="",
        time=t,
        coordinates=(x1, x2),
        velocities=(v1, v2),
        accelerations=(a1, a2),
        equations=tuple(sp.expand(e) for e in eqs),
        parameters=tuple(Parameter(s, 0.1) for s in (mu1, mu2, al1, al2)),
        derived=(),
        forcing_frequency=sp.Integer(1),
        ordering=Ordering("weak damping", {mu1: 2, mu2: 2}),
    )
    return prob, (mu1, mu2), (al1, al2)


@pytest.mark.parametrize("T", [ROTATION, SKEW], ids=["orthogonal", "skew"])
def test_two_mixed_duffing_oscillators_decouple(T):
    """In the modal amplitudes A_k (first component of the mode shape 1)
    A_k' = -mu_k A_k + 3 i alpha_k /(2 w_k T_1k^2) A_k^2 Ab_k, and no cross-coupling. The skew mixing
    makes K0 non-symmetric, so the projection needs the left eigenvectors (rows of T^-1)."""
    prob, mus, alphas = rotated_duffings(T)
    res = solve(prob)
    A, Ab = res.amplitudes, res.conjugates
    assert any(str(s).startswith("d2") for s, _ in res.intermediates) == (T == SKEW)
    for k, (m, al) in enumerate(zip(mus, alphas)):
        expected = -m * A[k] + 3 * sp.I * al / (2 * W[k] * T[0, k] ** 2) * A[k] ** 2 * Ab[k]
        assert sp.simplify(resolve(res.amplitude_equations[k], res.intermediates) - expected) == 0


def test_secular_terms_vanish_for_two_degrees_of_freedom_independent_sympy():
    """Plain sympy on the rotated oscillators, mode shapes from the rotation itself (not the
    engine's c2k): the eps^3 terms at exp(i w_k T0) projected on mode k vanish under the engine's
    dA_k/dT2, for both modes."""
    prob, _, _ = rotated_duffings()
    res = solve(prob)
    T0, T1, T2, eps = sp.symbols("T0 T1 T2 epsilon", real=True)
    As = [sp.Function(f"A{k + 1}")(T1, T2) for k in range(2)]
    Abs = [sp.Function(f"Ab{k + 1}")(T1, T2) for k in range(2)]
    phis = [ROTATION[:, k] / ROTATION[0, k] for k in range(2)]
    q0 = sum(
        (phis[k] * (As[k] * sp.exp(sp.I * W[k] * T0) + Abs[k] * sp.exp(-sp.I * W[k] * T0)) for k in range(2)),
        sp.zeros(2, 1),
    )

    def d(f):
        return f.diff(T0) + eps * f.diff(T1) + eps**2 * f.diff(T2)

    x = eps * q0
    subs = dict(zip(prob.coordinates, x)) | dict(zip(prob.velocities, d(x))) | dict(zip(prob.accelerations, d(d(x))))
    mu_scale = {m: eps**2 * m for m in prob.ordering.powers}
    table = {a: f for a, f in zip(res.amplitudes, As)} | {a: f for a, f in zip(res.conjugates, Abs)}
    rates = {
        sp.Derivative(As[k], T2): resolve(res.amplitude_equations[k], res.intermediates).xreplace(table)
        for k in range(2)
    }
    rates |= {sp.Derivative(a, T1): 0 for a in As}
    for k in range(2):
        secular = sp.Integer(0)
        for i, eq in enumerate(prob.equations):
            order3 = sp.expand(eq.xreplace(mu_scale).xreplace(subs)).coeff(eps, 3)
            shifted = sp.expand(sp.powsimp(sp.expand(order3 * sp.exp(-sp.I * W[k] * T0))))
            secular += phis[k][i] * sum(term for term in sp.Add.make_args(shifted) if not term.has(T0))
        assert secular.has(sp.Derivative(As[k], T2))
        assert sp.simplify(sp.expand(secular.subs(rates))) == 0


def test_damping_coefficients_match_the_eigenvalues_of_the_damped_linear_robot(pd, tmp_path):
    """J121, J221 (no forcing, light damping) against -Re of the eigenvalues of the full PD
    equations linearised at rest (the compiled full-equation Jacobian)."""
    from robochaos.derive.models import pd_mms
    from robochaos.derive.pipeline import write_slow_flow
    from robochaos.runtime.model import Model

    system, coeffs, res = pd_mms.slow_flow("consistent")
    write_slow_flow(system, coeffs, res, tmp_path / system.name, "test")
    slow = Model(tmp_path / system.name)
    for kv in (0.02, 0.2):
        values = {"Kp": 54.0, "Kv": kv, "Omega": 2.0, "Af1": 0.0, "Af2": 0.0}
        named = dict(zip(slow.manifest["constants"], slow.constants(values)))
        jac = pd.kernels.jacobian(0.0, np.zeros(4), pd.constants(values))
        eig = np.linalg.eigvals(jac)
        fast, slow_mode = sorted(eig[eig.imag > 0], key=lambda l: -l.imag)
        assert named["J121"] == pytest.approx(-fast.real, rel=1e-3 * (kv / 0.02) ** 2)
        assert named["J221"] == pytest.approx(-slow_mode.real, rel=1e-3 * (kv / 0.02) ** 2)
        assert named["omega1"] == pytest.approx(fast.imag, rel=1e-2 * (kv / 0.02) ** 2)


@pytest.mark.parametrize(
    "change, match",
    [
        (dict(equations=(sp.Symbol("ddx") + sp.Abs(sp.Symbol("x")),)), "no Taylor expansion"),
        (dict(resonances=(Resonance(sp.Eq(FORCING, omega(2)), sp.Symbol("s")),)), "unknown frequency omega2"),
        (dict(equations=(sp.Symbol("ddx") + sp.Symbol("x") + sp.Symbol("b"),)), "left unordered"),
        (dict(ordering=Ordering("none", {})), "velocity terms"),
    ],
)
def test_unsupported_problems_are_refused_by_name(change, match):
    x, dx, ddx = sp.symbols("x dx ddx")
    base = dict(
        name="bad",
        description="",
        time=t,
        coordinates=(x,),
        velocities=(dx,),
        accelerations=(ddx,),
        equations=(ddx + sp.Symbol("c") * dx + x,),
        parameters=(),
        derived=(),
        forcing_frequency=sp.Integer(1),
        ordering=Ordering("o", {sp.Symbol("c"): 2}),
    )
    with pytest.raises(MMSError, match=match):
        solve(MMSProblem(**{**base, **change}))


def test_paper_resonances_cannot_hold_together_under_hard_forcing():
    """3 Omega = omega1 and 2 Omega = omega1 - omega2 together give omega2 = Omega: the consistent
    engine refuses them (E_f -> 0); the paper's variant keeps them with a warning."""
    from dataclasses import replace

    from robochaos.derive.models import pd_mms

    paper = pd_mms.problem("paper")
    with pytest.raises(MMSError, match="primary resonance of mode 2"):
        solve(replace(paper, combine_resonances=True))
    assert any("primary resonance of mode 2" in w for w in solve(paper).warnings)


def _amplitudes(full, slow, eps, mu=0.5, F=1.0, sigma=0.3):
    """Steady amplitude of x from the full Duffing equation and from its slow flow (2|A|)."""
    values = {"w0": 1.0, "alpha": 1.0, "mu": mu * eps**2, "F": F * eps**3, "Omega": 1.0 + sigma * eps**2}
    settle = 25.0 / (mu * eps**2)
    c = slow.constants(values)
    Y, status, *_ = slow.kernels.integrate(c, np.zeros(2), [0.0, settle], 1e-10, 1e-14, max_steps=LONG_RUN)
    assert status == 0
    a_slow = 2 * np.hypot(*Y[-1])
    c = full.constants(values)
    period = 2 * np.pi / values["Omega"]
    times = settle + np.linspace(0, 5 * period, 2001)
    Y, status, *_ = full.kernels.integrate(
        c, np.zeros(2), np.concatenate([[0.0], times]), 1e-11, 1e-14, max_steps=LONG_RUN
    )
    assert status == 0
    return np.abs(Y[1:, 0]).max(), a_slow


def test_slow_flow_predicts_the_full_equations_with_the_expansion_error(user_model, tmp_path):
    """Near primary resonance the slow-flow amplitude matches the full Duffing equation, with a
    relative error that falls as eps^2 (first-order MMS, next terms O(eps^2) relative)."""
    from robochaos.derive.mms.forms import slow_flow_system
    from robochaos.derive.pipeline import write_slow_flow
    from robochaos.runtime.model import Model

    prob = load_problem_file(ROOT / "examples" / "duffing.py")
    res = solve(prob)
    system, coeffs = slow_flow_system(res, prob.name, prob.description)
    write_slow_flow(system, coeffs, res, tmp_path / system.name, "test")
    slow, full = Model(tmp_path / system.name), user_model("duffing")
    errors = []
    for eps in (0.4, 0.2, 0.1):
        a_full, a_slow = _amplitudes(full, slow, eps)
        errors.append(abs(a_full - a_slow) / a_full)
    rates = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert errors[-1] < 0.01 and np.all(rates > 1.5), (errors, rates)


def test_robot_slow_flow_predicts_the_full_pd_equations():
    """PD robot near the superharmonic resonance 3 = omega1 (consistent variant), Af = eps Af_paper,
    Kv = eps^2, omega1 = 3 - 0.5 eps^2: the full equations' Fourier coefficient of theta1 at 3 tau
    is the slow flow's x1 + i y1 at its steady state (relative error 0.12, 0.019, 0.002 at eps = 0.2,
    0.1, 0.05: faster than eps^2), and the one at tau is the forced response F1 |i E1| (within 1%)."""
    from robochaos.runtime.model import load_model, load_slow_flow

    full, slow = load_model("pd"), load_slow_flow("pd", "consistent")
    kp_at_3 = 54 * (3 / 3.2101127221272567) ** 2  # omega1 = 3.2101 at Kp = 54, Omega = 2; omega1 ~ sqrt(Kp)
    errors3, errors1 = [], []
    for eps in (0.2, 0.1, 0.05):
        values = {
            "Kp": kp_at_3 * (1 - 0.5 * eps**2 / 3) ** 2,
            "Kv": eps**2,
            "Omega": 2.0,
            "Af1": eps * np.pi / 2,
            "Af2": eps * np.pi / 4,
        }
        named = dict(zip(slow.manifest["constants"], slow.constants(values)))
        a_slow, c3, c1 = superharmonic_response(full, slow, values, 30 / named["J121"])
        errors3.append(abs(c3 - a_slow) / c3)
        errors1.append(abs(c1 - abs(named["F1"] * named["E1"])) / c1)
    rates = np.log2(np.array(errors3[:-1]) / np.array(errors3[1:]))
    assert errors3[-1] < 5e-3 and np.all(rates > 1.5), (errors3, rates)
    assert max(errors1) < 1e-2, errors1  # the first-order forced response (eq. 17)


def test_secular_terms_vanish_under_the_engine_slow_flow_independent_sympy():
    """A second, plain-sympy multiple-scales computation for Duffing (functions of T1, T2 and
    sympy's own chain rule): with dA/dT1 = 0 and dA/dT2 from the engine, the eps^3 terms at
    exp(i w0 T0) vanish. (q1 = 0 here: no eps^2 terms; q2 adds nothing secular.)"""
    prob = load_problem_file(ROOT / "examples" / "duffing.py")
    res = solve(prob)
    T0, T1, T2, eps = sp.symbols("T0 T1 T2 epsilon", real=True)
    mu, w0, alpha, F = (sp.Symbol(n, real=True) for n in ("mu", "w0", "alpha", "F"))
    sigma = sp.Symbol("sigma", real=True)
    A = sp.Function("A")(T1, T2)
    Ab = sp.Function("Ab")(T1, T2)
    x = eps * (A * sp.exp(sp.I * w0 * T0) + Ab * sp.exp(-sp.I * w0 * T0))

    def d(f):
        return sp.diff(f, T0) + eps * sp.diff(f, T1) + eps**2 * sp.diff(f, T2)

    # Omega t = (w0 + eps^2 sigma) T0 = w0 T0 + sigma T2; mu and F ordered at eps^2 and eps^3
    eq = d(d(x)) + 2 * mu * eps**2 * d(x) + w0**2 * x + alpha * x**3 - F * eps**3 * sp.cos(w0 * T0 + sigma * T2)
    order3 = sp.expand(sp.expand(eq).coeff(eps, 3) * sp.exp(-sp.I * w0 * T0))
    order3 = sp.expand(sp.powsimp(sp.expand(order3.rewrite(sp.exp))))
    secular = sum(t for t in sp.Add.make_args(order3) if not t.has(T0))
    assert secular.has(sp.Derivative(A, T2))
    (rate,) = res.amplitude_equations
    table = {res.amplitudes[0]: A, res.conjugates[0]: Ab, res.detunings[0][0]: sp.exp(sp.I * sigma * T2)}
    rate = resolve(rate, res.intermediates).xreplace(table)
    residual = secular.subs({sp.Derivative(A, T2): rate, sp.Derivative(A, T1): 0})
    w0p = sp.Symbol("w0", positive=True)
    assert sp.simplify(sp.expand(residual.xreplace({w0: w0p}))) == 0


def test_polar_form_of_duffing_is_the_textbook_one():
    """A = a e^{ib}: a' = -mu a + F/(4 w0) sin(sigma t - b), b' = -3 alpha a^2/(2 w0) ... with
    Nayfeh and Mook's amplitude 2a: a_NM' = -mu a_NM + F/(2 w0) sin(gamma), gamma = sigma t - b."""
    from robochaos.derive.mms.forms import name_coefficients, polar_form

    prob = load_problem_file(ROOT / "examples" / "duffing.py")
    res = solve(prob)
    coeffs, named = name_coefficients(res)
    ((da, db),) = polar_form(res, named)
    a, b = sp.Symbol("a1", positive=True), sp.Symbol("b1", real=True)
    sigma, t = sp.Symbol("sigma", real=True), prob.time
    values = {sp.Symbol(c.name, real=True): c.expression for c in coeffs}
    mu, w0, alpha, F = (sp.Symbol(n, real=True) for n in ("mu", "w0", "alpha", "F"))
    w0p = sp.Symbol("w0", positive=True)
    got_a = resolve(da.xreplace(values), res.intermediates).xreplace({w0: w0p})
    got_b = resolve(db.xreplace(values), res.intermediates).xreplace({w0: w0p})
    sigma = sp.Symbol("Omega", real=True) - w0p  # the engine's sigma = Omega - omega1
    assert sp.simplify(got_a - (-mu * a + F / (4 * w0p) * sp.sin(sigma * t - b))) == 0
    assert sp.simplify(got_b - (3 * alpha * a**2 / (2 * w0p) - F / (4 * w0p * a) * sp.cos(sigma * t - b))) == 0


def test_fifth_order_gives_the_second_order_duffing_backbone():
    """Free Duffing to eps^5: A' = i 3 alpha/(2 w0) |A|^2 A - i 15 alpha^2/(16 w0^3) |A|^4 A, i.e. with
    A = (a/2) e^{i beta} the backbone w = w0 + 3 alpha a^2/(8 w0) - 15 alpha^2 a^4/(256 w0^3)
    (the Lindstedt-Poincare result; Nayfeh, Introduction to Perturbation Techniques, 1981, ch. 4)."""
    x, dx, ddx = sp.symbols("x dx ddx", real=True)
    w0, alpha = sp.Symbol("w0", positive=True), sp.Symbol("alpha", real=True)
    prob = MMSProblem(
        name="free",
        description="",
        time=t,
        coordinates=(x,),
        velocities=(dx,),
        accelerations=(ddx,),
        equations=(ddx + w0**2 * x + alpha * x**3,),
        parameters=(),
        derived=(),
        forcing_frequency=sp.Integer(1),
        ordering=Ordering("free", {}),
        order=5,
    )
    res = solve(prob)
    A, Ab = res.amplitudes[0], res.conjugates[0]
    expected = sp.I * (3 * alpha / (2 * w0) * A**2 * Ab - 15 * alpha**2 / (16 * w0**3) * A**3 * Ab**2)
    assert sp.simplify(resolve(res.amplitude_equations[0], res.intermediates) - expected) == 0


def _renamed(prob, name, assumptions):
    """`prob` with its cubic coefficient alpha replaced by a symbol of the same name and other
    assumptions (two problems that share a name but not a symbol)."""
    old = next(p.symbol for p in prob.parameters if p.name == "alpha")
    new = sp.Symbol("alpha", **assumptions)
    return dataclasses.replace(
        prob,
        name=name,
        equations=tuple(e.xreplace({old: new}) for e in prob.equations),
        parameters=tuple(dataclasses.replace(p, symbol=new) if p.symbol == old else p for p in prob.parameters),
    )


def test_two_derivations_run_side_by_side():
    """Each derivation has its own symbol table: two at once, in threads, whose problems give one name
    (alpha) different assumptions, give what each gives alone (a module-global table, reset by
    every derivation, mixed them up)."""
    import sys
    import threading

    base = load_problem_file(ROOT / "examples" / "duffing.py")
    probs = [_renamed(base, "a", {"real": True}), _renamed(base, "b", {"positive": True})]
    alone = [sp.srepr(solve(p).amplitude_equations) for p in probs]
    together, errors = [None, None], []
    start = threading.Barrier(2)

    def run(i):
        try:
            start.wait()
            for _ in range(3):
                together[i] = sp.srepr(solve(probs[i]).amplitude_equations)
        except Exception as exc:  # reported below
            errors.append(exc)

    old = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)
    try:
        threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
        for th in threads:
            th.start()
        for th in threads:
            th.join()
    finally:
        sys.setswitchinterval(old)
    assert not errors and together == alone and alone[0] != alone[1]


def test_a_naming_hook_names_the_coefficients():
    """MMSProblem.naming renames a system's coefficients (the default is the paper's J convention)."""
    from robochaos.derive.mms.forms import slow_flow_system
    from robochaos.derive.mms.naming import Naming

    class Mine(Naming):
        def names(self, k, monomial, res):
            re, im = super().names(k, monomial, res)
            return "my_" + re, "my_" + im

    prob = load_problem_file(ROOT / "examples" / "duffing.py")
    _, default = slow_flow_system(solve(prob), "d", "d")
    _, mine = slow_flow_system(solve(dataclasses.replace(prob, naming=Mine())), "d", "d")
    assert {c.name for c in default} >= {"J121", "J123"}
    assert [c.name for c in mine] == ["my_" + c.name for c in default]
    assert [c.expression for c in mine] == [c.expression for c in default]
