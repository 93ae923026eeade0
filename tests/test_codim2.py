"""Codimension-2 points on bifurcation curves (runtime/continuation/curve.py, equilibrium_curve.py):
where a curve's own normal-form coefficient vanishes (cusp, generalised period doubling,
degenerate pitchfork, Chenciner, Bautin) on systems whose coefficient is known in closed form
along the curve; the Bogdanov-Takens points and cusps of the forced Van der Pol oscillator's slow
flow against Holmes and Rand's averaged equations; and the full Duffing equations' cusp
approaching the slow flow's as the damping and forcing shrink."""

import math

import numpy as np
import pytest
from conftest import SYSTEMS

import robochaos


@pytest.mark.parametrize(
    "system, kind, fixed, curve_kind, point",
    [
        # c = -2 pi a (normalforms.py, turn 1/2): the period-doubling curve alpha = 0 changes criticality at a = 0
        ("normalforms.py", "orbit", {"turn": 0.5}, "period_doubling", "generalised_period_doubling"),
        # c = 2 pi a under x -> -x (turn 1): the pitchfork curve alpha = 0
        ("normalforms.py", "orbit", {"turn": 1.0}, "pitchfork", "degenerate_pitchfork"),
        # d = 4 pi a (circlemap.py): its Neimark-Sacker curve alpha = 0
        ("circlemap.py", "orbit", {}, "neimark_sacker", "chenciner"),
        # l1 = 2 a / omega, the same system as a vector field: its Hopf curve alpha = 0
        ("circlemap.py", "fixed_point", {}, "hopf", "bautin"),
    ],
)
def test_a_curve_s_coefficient_vanishes_where_its_closed_form_does(system, kind, fixed, curve_kind, point):
    """Each curve is alpha = 0, the origin's, for every a; its coefficient is a times a constant,
    so the criticality changes at a = 0 and nowhere else on a from -0.5 to 0.5."""
    model = robochaos.load(str(SYSTEMS / system))
    extra = {"switch": False} if kind == "orbit" else {}
    (branch,) = robochaos.continuation(
        model, "alpha", (-0.05, 0.05), {**fixed, "a": -0.5}, kind=kind, start=[0.0, 0.0], **extra
    )
    (curve,) = robochaos.bifurcation_curves(model, [branch], "a", (-0.5, 0.5))
    assert curve.kind == curve_kind and curve.status == "ok" and max(curve.values) >= 0.5
    assert np.max(np.abs(curve.free_values)) < 1e-9
    (event,) = [e for e in curve.events if e["kind"] == point]
    assert abs(event["a"]) < 1e-6 and abs(event["alpha"]) < 1e-9, event


def test_a_fold_curve_s_cusp_is_where_its_coefficient_pi_f_second_derivative_vanishes():
    """foldmap.py with f(u) = alpha + beta u + u^3: folds where f = f' = 0, the curve
    (alpha, beta) = (2 u^3, -3 u^2), each fold's coefficient pi f''(u) = 6 pi u (its sign the
    eigenvector's: only its zero is compared); the cusp at the origin, where the curve followed
    in beta from the fold at u = 0.1 (beta = -0.03) turns back to the one at u = -0.1."""
    model = robochaos.load(str(SYSTEMS / "foldmap.py"))
    fixed = {"a": 0.0, "b": 1.0, "beta": -0.03}
    (branch,) = robochaos.continuation(
        model, "alpha", (-0.01, 0.01), fixed, start=[0.25, 0.0], switch=False, transient_periods=0
    )
    folds = [e for e in branch.events if e.kind == "fold"]
    assert len(folds) == 2 and abs(folds[0].value - 0.002) < 1e-8
    assert abs(abs(folds[0].coefficient) - 0.6 * math.pi) < 1e-5  # 6 pi u at u = 0.1
    (curve,) = robochaos.bifurcation_curves(model, [branch], "beta", (-0.03, 0.03), ds_max=0.005)
    assert "passes the fold" in curve.message  # one curve through both folds
    beta, alpha = np.array(curve.values), np.array(curve.free_values)
    u = np.array(curve.states)[:, 0]  # x = u at t0 = 0
    np.testing.assert_allclose(np.column_stack([alpha, beta]), np.column_stack([2 * u**3, -3 * u**2]), atol=1e-9)
    (cusp,) = curve.events
    assert cusp["kind"] == "cusp" and abs(cusp["beta"]) < 1e-7 and abs(cusp["alpha"]) < 1e-9, cusp
    (plain,) = robochaos.bifurcation_curves(model, [branch], "beta", (-0.03, 0.03), ds_max=0.005, normal_forms=0)
    assert plain.events == [] and np.allclose(plain.free_values, curve.free_values)  # the same curve, untested


VDP = str(SYSTEMS / "vanderpol.py")


def test_the_forced_van_der_pol_slow_flow_s_bogdanov_takens_points_and_cusps_are_holmes_and_rand_s():
    """x'' - (mu - nu x^2) x' + x = F cos(Omega t) near Omega = 1: averaging (x = A e^{it} + c.c.,
    A = W e^{i (Omega - 1) t}) gives W' = (mu W - nu |W|^2 W) / 2 - i (Omega - 1) W - i F / 4, which
    W = sqrt(mu / nu) Z, time mu t / 2 turn into Holmes and Rand's averaged equations (Q. Appl.
    Math. 35, 495, 1978; Guckenheimer and Holmes, Nonlinear Oscillations, section 2.1)
    Z' = Z (1 - |Z|^2) + i sigma Z - i gamma with sigma = -2 (Omega - 1) / mu and gamma =
    F sqrt(nu) / (2 mu^(3/2)). Their equilibria: gamma^2 = r ((1 - r)^2 + sigma^2), r = |Z|^2;
    trace 2 - 4 r, determinant (1 - r)(1 - 3 r) + sigma^2. Folds: sigma^2 = (1 - r)(3 r - 1); the
    Hopf curve: r = 1/2; so the Bogdanov-Takens points (both) at r = 1/2, sigma = +-1/2,
    gamma = 1/2, and the cusps where sigma and gamma both turn along the fold curve, r = 2/3,
    sigma = +-1/sqrt(3), gamma^2 = 8/27. The slow flow is the multiple-scales engine's, derived
    from the oscillator (not the averaged equations), at mu = 0.1, nu = 0.2."""
    mu, nu = 0.1, 0.2
    model = robochaos.load_slow_flow(VDP)
    F_of = lambda gamma: 2 * gamma * mu**1.5 / math.sqrt(nu)  # noqa: E731
    Omega_of = lambda sigma: 1 - sigma * mu / 2  # noqa: E731
    fixed = {"mu": mu, "nu": nu}
    # the fold curve from the folds at sigma = 0.3, in Omega with F free (F > 0: F = 0 is the unforced circle)
    branches = robochaos.continuation(model, "F", (0.01, 0.2), {**fixed, "Omega": Omega_of(0.3)}, kind="fixed_point")
    assert len(branches[0].events) == 2
    curves = robochaos.bifurcation_curves(
        model, branches, "Omega", (0.9, 1.1), free_span=(0.3 * F_of(0.5), 1.0), locate_tol=1e-9
    )
    events = sorted((e for c in curves for e in c.events), key=lambda e: e["Omega"])
    assert len(curves) == 1 and [e["kind"] for e in events] == ["cusp", "bogdanov_takens", "bogdanov_takens", "cusp"]
    want = [
        (Omega_of(1 / math.sqrt(3)), F_of(math.sqrt(8 / 27)), 2 / 3),
        (Omega_of(0.5), F_of(0.5), 0.5),
        (Omega_of(-0.5), F_of(0.5), 0.5),
        (Omega_of(-1 / math.sqrt(3)), F_of(math.sqrt(8 / 27)), 2 / 3),
    ]
    for e, (Om, F, r) in zip(events, want):
        assert abs(e["Omega"] - Om) < 1e-8 and abs(e["F"] / F - 1) < 1e-7, (e["kind"], e["Omega"], Om, e["F"], F)
        assert abs(np.sum(np.asarray(e["state"]) ** 2) * nu / mu - r) < 1e-6  # |W|^2 = r mu / nu
    # the Hopf curve from sigma = 1 (gamma^2 = (1/4 + sigma^2) / 2) ends in the same Bogdanov-Takens point
    (branch,) = robochaos.continuation(
        model, "F", (0.01, 0.4), {**fixed, "Omega": Omega_of(1.0)}, kind="fixed_point", locate_tol=1e-9
    )
    (hopf,) = branch.events
    assert hopf.kind == "hopf" and abs(hopf.value / F_of(math.sqrt(0.625)) - 1) < 1e-8
    (curve,) = robochaos.bifurcation_curves(model, [branch], "Omega", (Omega_of(1.2), Omega_of(0.3)), locate_tol=1e-9)
    (bt,) = [e for e in curve.events if e["kind"] == "bogdanov_takens"]
    assert abs(bt["Omega"] - Omega_of(0.5)) < 1e-8 and abs(bt["F"] / F_of(0.5) - 1) < 1e-7


def test_the_full_duffing_equations_cusp_approaches_the_slow_flow_s_as_damping_and_forcing_shrink(user_model):
    """x'' + 2 mu x' + x + x^3 = F cos(Omega t): the slow flow's cusp F_c = 16 mu^(3/2) / 3^(5/4),
    Omega_c = 1 + sqrt(3) mu (Nayfeh and Mook 4.1.1) is a first-order result; the cusp of the full
    equations' fold curve of orbits (its fold coefficient's zero) approaches it, F to O(mu) and
    Omega to O(mu^2): halving mu halves F's relative error and quarters Omega's."""
    duffing = user_model("duffing")
    errors = []
    for mu in (0.04, 0.02, 0.01):
        Fc, Oc = 16 * mu**1.5 / 3**1.25, 1 + math.sqrt(3) * mu
        fixed = {"mu": mu, "w0": 1.0, "alpha": 1.0, "F": 2.2 * Fc}
        steps = {"ds": 0.05 * mu, "ds_max": 0.2 * mu, "max_points": 800}
        branches = robochaos.continuation(duffing, "Omega", (1 - 2 * mu, 1 + 10 * mu), fixed, switch=False, **steps)
        assert [e.kind for e in branches[0].events][:1] == ["fold"]
        curves = robochaos.bifurcation_curves(duffing, branches[:1], "F", (0.5 * Fc, 2.2 * Fc), kinds=["fold"])
        cusps = [e for c in curves for e in c.events if e["kind"] == "cusp"]
        assert len(cusps) == 1, [c.events for c in curves]
        errors.append((cusps[0]["F"] / Fc - 1, cusps[0]["Omega"] - Oc))
    (f1, o1), (f2, o2), (f3, o3) = errors
    assert 0 < f3 < 0.03 and 0.4 < f2 / f1 < 0.6 and 0.4 < f3 / f2 < 0.6, errors
    assert 0.15 < o2 / o1 < 0.35 and 0.15 < o3 / o2 < 0.35, errors
