"""Bifurcation curves in two parameters (runtime/continuation/curve.py): Mathieu's stability
boundaries against Abramowitz and Stegun, the PD robot's curves against plain shooting on both
sides of each point, and the command line's files."""

import json
import math

import numpy as np
import pytest
import xarray as xr
from conftest import SYSTEMS
from references import nayfeh_folds
from scipy.special import mathieu_a, mathieu_b

import robochaos
from robochaos.cli import main
from robochaos.runtime.model import ParameterError

MATHIEU = str(SYSTEMS / "mathieu.py")
DUFFING = "examples/duffing.py"

# Abramowitz and Stegun, Table 20.1 (q = 1), and the power series 20.2.25, of the characteristic
# values in the order the zero solution meets them as a grows from -1 at q = 1
AS_Q1 = {"a0": -0.45513860, "b1": -0.11024882, "a1": 1.85910807, "b2": 3.91702477, "a2": 4.37130098}
SERIES = {
    "a0": lambda q: -(q**2) / 2 + 7 * q**4 / 128 - 29 * q**6 / 2304,
    "b1": lambda q: 1 - q - q**2 / 8 + q**3 / 64 - q**4 / 1536 - 11 * q**5 / 36864,
    "a1": lambda q: 1 + q - q**2 / 8 - q**3 / 64 - q**4 / 1536 + 11 * q**5 / 36864,
    "b2": lambda q: 4 - q**2 / 12 + 5 * q**4 / 13824,
    "a2": lambda q: 4 + 5 * q**2 / 12 - 763 * q**4 / 13824,
}
SCIPY = {
    "a0": lambda q: mathieu_a(0, q),
    "b1": lambda q: mathieu_b(1, q),
    "a1": lambda q: mathieu_a(1, q),
    "b2": lambda q: mathieu_b(2, q),
    "a2": lambda q: mathieu_a(2, q),
}
# the multiplier +1 (solutions of period pi: a pitchfork of the zero solution under x -> -x) or -1
KINDS = {"a0": "pitchfork", "b1": "period_doubling", "a1": "period_doubling", "b2": "pitchfork", "a2": "pitchfork"}


@pytest.fixture(scope="module")
def mathieu():
    model = robochaos.load(MATHIEU)
    branches = robochaos.continuation(model, "a", (-1.0, 5.0), {"q": 1.0}, start=[0.0, 0.0], switch=False)
    return model, branches


def test_mathieu_s_stability_boundaries_are_abramowitz_and_stegun_s(mathieu):
    """The zero solution continued in a at q = 1 meets the five characteristic values below 5
    (Table 20.1) as pitchforks (+1) and period doublings (-1); each one's curve in q, from 1 down
    to 0.1, is the characteristic value's to 1e-6 at every point (scipy's Mathieu functions, an
    independent evaluation), the table's at q = 1 and the power series' at small q."""
    model, branches = mathieu
    events = branches[0].events
    assert [e.kind for e in events] == list(KINDS.values())
    for e, (name, a) in zip(events, AS_Q1.items()):
        assert abs(e.value - a) < 1e-6, (name, e.value)
        assert e.criticality == "degenerate"  # both multipliers are +1 or -1 (a Jordan block): no normal form
    curves = robochaos.bifurcation_curves(model, branches, "q", (0.1, 1.0))
    assert [c.kind for c in curves] == list(KINDS.values())
    for c, name in zip(curves, AS_Q1):
        q, a = np.array(c.values), np.array(c.free_values)
        assert c.status == "ok" and q.min() <= 0.1 and q.max() == 1.0 and len(q) > 10, (name, c.message)
        assert np.all(np.diff(q) > 0)  # from the span's lower end to its upper
        assert np.max(np.abs(a - np.array([SCIPY[name](v) for v in q]))) < 1e-6, name
        assert abs(a[-1] - AS_Q1[name]) < 1e-6, name
        small = q < 0.15
        assert small.any() and np.max(np.abs(a[small] - SERIES[name](q[small]))) < 1e-6, name
        assert np.allclose(np.array(c.states), 0.0)  # the zero solution throughout
        assert c.events == []  # begun at a double multiplier: no codimension-2 tests (they would flicker)


def test_a_conservative_pair_on_the_unit_circle_is_no_neimark_sacker_point(mathieu):
    """Inside Mathieu's stability zones the zero solution's multipliers are a pair on the unit
    circle (the flow keeps area), their computed moduli 1 within the flow's error, of either sign:
    at q = 0.5 the branch meets the five characteristic values (scipy's, to 1e-6) and nothing
    else, whatever the steps (a count of the pairs with |mu| > 1 had found a Neimark-Sacker point
    in the first zone, at a = 0.0075 to 0.031 by the step)."""
    model, _ = mathieu
    for ds_max in (0.03, 0.1):
        (branch,) = robochaos.continuation(
            model, "a", (-1.0, 5.0), {"q": 0.5}, start=[0.0, 0.0], switch=False, ds_max=ds_max
        )
        assert [e.kind for e in branch.events] == list(KINDS.values()), ds_max
        for e, name in zip(branch.events, KINDS):
            assert abs(e.value - SCIPY[name](0.5)) < 1e-6, (name, e.value)


def test_a_curve_stops_where_the_free_parameter_leaves_its_span(mathieu):
    """a_1(q) from q = 1 (a = 1.859) down: with a kept to [1.5, 2] the curve ends where a_1 = 1.5,
    its last point corrected onto that bound."""
    model, branches = mathieu
    (curve,) = robochaos.bifurcation_curves(
        model, branches, "q", (0.1, 1.0), kinds=["period_doubling"], free_span=(1.5, 2.0)
    )[1:]
    a = np.array(curve.free_values)
    assert curve.status == "ok" and "reached a = " in curve.message
    assert abs(a[0] - 1.5) < 1e-12 and a.min() >= 1.5 - 1e-12 and abs(mathieu_a(1, curve.values[0]) - a[0]) < 1e-6


def test_a_curve_s_span_must_hold_the_branch_and_its_kinds_are_known(mathieu):
    model, branches = mathieu
    with pytest.raises(ParameterError, match="must hold the branches' q = 1"):
        robochaos.bifurcation_curves(model, branches, "q", (0.1, 0.5))
    with pytest.raises(ParameterError, match="no curve of hopf yet; allowed: fold, period_doubling"):
        robochaos.bifurcation_curves(model, branches, "q", (0.1, 1.0), kinds=["hopf"])
    with pytest.raises(ParameterError, match="unknown parameter 'w'"):
        robochaos.bifurcation_curves(model, branches, "w", (0.1, 1.0))


def _largest_real(model, params, state, target):
    orb = robochaos.orbit(model, params, list(state), transient_periods=0)
    assert orb.ok, orb.message
    mu = np.asarray(orb.multipliers)
    real = mu[np.abs(mu.imag) < 1e-9].real
    return real[np.argmin(np.abs(real - target))]


@pytest.mark.slow
def test_the_pd_robot_s_pitchfork_and_period_doubling_curves_bound_what_shooting_sees(pd):
    """PD at Omega = 2: the symmetric orbit's pitchfork (Kv = 2.6777 at Kp = 54) and the asymmetric
    orbit's period doubling (2.5217) followed over Kp 50 to 58; at points along each curve, plain
    shooting a hair either side in Kv finds the critical multiplier on either side of +1 or -1; at
    the fold-flip point located on the period-doubling curve, shooting finds multipliers +1 and -1."""
    branches = robochaos.continuation(pd, "Kv", (2.8, 2.5), {"Kp": 54.0, "Omega": 2.0}, start=[0.1, 0, 0, 0])
    curves = robochaos.bifurcation_curves(pd, branches, "Kp", (50.0, 58.0), free_span=(0.5, 4.0))
    kinds = [c.kind for c in curves]
    assert "pitchfork" in kinds and "period_doubling" in kinds
    for c in curves:
        assert c.status == "ok" and min(c.values) <= 50 and max(c.values) >= 58, c.message
        target = -1.0 if c.kind == "period_doubling" else 1.0
        for j in (0, len(c.values) // 2, len(c.values) - 1):
            kp, kv = c.values[j], c.free_values[j]
            sides = [
                _largest_real(pd, {"Kp": kp, "Kv": kv + d, "Omega": 2.0}, c.states[j], target) - target
                for d in (-1e-4, 1e-4)
            ]
            assert sides[0] * sides[1] < 0 and max(map(abs, sides)) < 0.05, (c.kind, kp, kv, sides)
    (flip,) = [c for c in curves if c.kind == "period_doubling"]
    (ff,) = flip.events
    assert ff["kind"] == "fold_flip" and 56 < ff["Kp"] < 58
    orb = robochaos.orbit(pd, {"Kp": ff["Kp"], "Kv": ff["Kv"], "Omega": 2.0}, list(ff["state"]), transient_periods=0)
    mu = np.asarray(orb.multipliers)
    assert orb.ok and np.min(np.abs(mu - 1)) < 1e-5 and np.min(np.abs(mu + 1)) < 1e-5, mu


def test_continue_with_a_curve_writes_the_curves_files(tmp_path, capsys):
    out = tmp_path / "m.nc"
    code = main(
        [
            "continue",
            "--system",
            MATHIEU,
            "--param",
            "a=-1:0.5",
            "--param",
            "q=1",
            "--start",
            "0,0",
            "--no-switch",
            "--curve",
            "q=0.6:1",
            "--out",
            str(out),
        ]
    )
    text = capsys.readouterr().out
    assert code == 0, text
    assert "curve 0: pitchfork" in text and "curve 1: period_doubling" in text
    path = tmp_path / "m_curves_q.nc"
    with xr.open_dataset(path) as ds:
        assert list(ds.curve_kind.values) == ["pitchfork", "period_doubling"]
        assert ds.attrs["parameter"] == "q" and ds.attrs["free_parameter"] == "a"
        first = ds.where(ds.curve == 0, drop=True)
        np.testing.assert_allclose(first.a.values, [mathieu_a(0, v) for v in first.q.values], atol=1e-6)
    meta = json.loads(path.with_suffix(".meta.json").read_text())
    assert [c["kind"] for c in meta["curves"]] == ["pitchfork", "period_doubling"]
    assert path.with_suffix(".png").stat().st_size > 10_000 and path.with_suffix(".csv").exists()
    code = main(["continue", "--system", MATHIEU, "--param", "a=-1:0.5", "--start", "0,0", "--curve", "q=1"])
    assert code == 2 and "--curve must be NAME=FROM:TO" in capsys.readouterr().err


def test_the_brusselator_s_hopf_curve_is_b_equals_one_plus_a_squared(user_model):
    """A slow flow's kind of curve: the Hopf point at (a, b) = (1, 2) followed in a from 0.5 to 2 by
    the bordered bialternate product lies on b = 1 + a^2 (Strogatz, exercise 8.3.1) to 1e-8."""
    model = user_model("brusselator")
    branches = robochaos.continuation(model, "b", (1.5, 2.5), {"a": 1.0}, kind="fixed_point", start=[1.0, 1.5])
    (curve,) = robochaos.bifurcation_curves(model, branches, "a", (0.5, 2.0))
    a, b = np.array(curve.values), np.array(curve.free_values)
    assert curve.kind == "hopf" and curve.status == "ok" and a.min() <= 0.5 and a.max() >= 2.0
    assert np.max(np.abs(b - 1 - a**2)) < 1e-8
    np.testing.assert_allclose(np.array(curve.states), np.column_stack([a, b / a]), atol=1e-8)


def test_the_duffing_slow_flow_s_fold_curve_is_nayfeh_s_and_ends_in_its_cusp():
    """x'' + 2 mu x' + x + x^3 = F cos(Omega t), its slow flow (Nayfeh and Mook 4.1.1): the lower
    fold at F = 0.1 followed down in F satisfies the closed-form fold condition at every point,
    turns at the cusp F_c = 16 mu^(3/2) / 3^(5/4), Omega_c = 1 + sqrt(3) mu (the forcing below which
    the response has no fold) and comes back up as the upper fold."""
    mu, F = 0.05, 0.1
    Fc, Oc = 16 * mu**1.5 / 3**1.25, 1 + math.sqrt(3) * mu
    branches = robochaos.continuation(
        DUFFING, "Omega", (0.9, 1.5), {"mu": mu, "alpha": 1.0, "F": F}, kind="fixed_point"
    )
    lower, upper = sorted(e.value for e in branches[0].events)
    curve = robochaos.bifurcation_curves(DUFFING, branches, "F", (0.5 * Fc, F), ds=0.001, ds_max=0.002, max_points=2000)
    c = min(curve, key=lambda c: abs(c.origin["Omega"] - lower))
    f, om = np.array(c.values), np.array(c.free_values)
    assert c.kind == "fold" and c.status == "ok"
    for fv, ov in zip(f, om):
        if fv > 1.02 * Fc:
            assert min(abs(np.array(nayfeh_folds(mu, 1.0, fv)) - ov)) < 1e-9, (fv, ov)
    assert abs(f.min() / Fc - 1) < 1e-4 and abs(om[f.argmin()] - Oc) < 1e-4
    np.testing.assert_allclose(sorted([om[0], om[-1]]), [lower, upper], atol=2e-3)  # one fold to the other


def test_continue_with_a_curve_takes_a_slow_flow_too(tmp_path, capsys):
    out = tmp_path / "d.nc"
    argv = ["continue", "--system", DUFFING, "--kind", "fixed_point", "--param", "Omega=0.9:1.5"]
    code = main([*argv, "--param", "F=0.1", "--param", "mu=0.05", "--curve", "F=0.03:0.1", "--out", str(out)])
    text = capsys.readouterr().out
    # the two folds at F = 0.1 lie on one curve, through the cusp: followed once
    lower = min(nayfeh_folds(0.05, 1.0, 0.1))  # the closed form's lower fold, the second one met
    assert code == 0 and text.count(": fold from branch 0") == 1 and f"passes the fold at Omega = {lower:.6g}" in text
    with xr.open_dataset(tmp_path / "d_curves_F.nc") as ds:
        assert list(ds.curve_kind.values) == ["fold"] and "eigenvalue" in ds.spectrum_real.attrs["long_name"]
        assert float(ds.F.min()) < 1.05 * 16 * 0.05**1.5 / 3**1.25  # down to the closed-form cusp F_c


def test_the_wedge_matrices_have_the_pairs_sums_and_products_as_eigenvalues(rng):
    """The exterior-square matrices behind Hopf and Neimark-Sacker curves, against numpy's
    eigenvalues of random matrices."""
    from robochaos.runtime.continuation.wedge import bialternate, wedge_square

    for n in (2, 3, 5):
        A = rng.normal(size=(n, n))
        w = np.linalg.eigvals(A)
        pairs = [(i, j) for i in range(n) for j in range(i)]
        for M, f in ((bialternate(A), np.add), (wedge_square(A), np.multiply)):
            got, want = np.linalg.eigvals(M), np.array([f(w[i], w[j]) for i, j in pairs])
            assert M.shape == (len(pairs), len(pairs))
            assert (
                max(np.min(np.abs(got - v)) for v in want) < 1e-9 and max(np.min(np.abs(want - v)) for v in got) < 1e-9
            )


def test_a_neimark_sacker_curve_and_its_strong_resonances_are_the_closed_form():
    """circlemap.py: the origin's multipliers are exp(2 pi (alpha +- i omega)), so its
    Neimark-Sacker curve in (omega, alpha) is alpha = 0, with the 1:4 and 1:3 resonances where the
    angle 2 pi omega is pi/2 and 2 pi/3: omega = 1/4 and 1/3."""
    model = robochaos.load(str(SYSTEMS / "circlemap.py"))
    branches = robochaos.continuation(model, "alpha", (-0.05, 0.05), {"omega": 0.3}, start=[0.0, 0.0], switch=False)
    (curve,) = robochaos.bifurcation_curves(model, branches, "omega", (0.2, 0.45))
    assert curve.kind == "neimark_sacker" and curve.status == "ok"
    assert min(curve.values) <= 0.2 and max(curve.values) >= 0.45 and np.max(np.abs(curve.free_values)) < 1e-9
    found = {e["kind"]: e["omega"] for e in curve.events}
    assert set(found) == {"resonance_1_4", "resonance_1_3"}, curve.events
    assert abs(found["resonance_1_4"] - 0.25) < 1e-7 and abs(found["resonance_1_3"] - 1 / 3) < 1e-7


def test_the_henon_map_s_curves_and_strong_resonances_are_where_henon_s_closed_forms_put_them():
    """henon.py (a map as a sampled system): Henon (1976) gives the fixed point's fold at
    a = -(1 - b)^2 / 4 and its flip at a = 3 (1 - b)^2 / 4; the determinant is -b, so the
    Neimark-Sacker curve is b = -1, with trace 2 kappa = 2 - 2 sqrt(1 + a): the 1:1 resonance at
    (a, b) = (-1, -1) (on the fold curve too), 1:4 at (0, -1), 1:3 at (5/4, -1) and 1:2 at (3, -1)
    (on the flip curve too); the period-2 orbit born at the flip flips at (1 - b)^2 + (1 + b)^2 / 4. A two-state Neimark-Sacker curve used to stop with an error where its
    pair met on the real axis."""
    model = robochaos.load(str(SYSTEMS / "henon.py"))
    start = [0.5, -0.25]
    flip = lambda b: 3 * (1 - b) ** 2 / 4  # noqa: E731
    fold = lambda b: -((1 - b) ** 2) / 4  # noqa: E731
    up = robochaos.continuation(model, "a", (0.2, 2.4), {"b": -0.5}, start=start, max_branches=2)
    # the period-2 orbit's flip: its 2-step Jacobian has trace 4 a^2 x1 x2 + 2 b, det b^2, and
    # x1 x2 = ((1 - b)^2 - a) / a^2, so 1 + trace + det = 0 at a = (1 - b)^2 + (1 + b)^2 / 4
    (two,) = [e.value for e in up[1].events if e.kind == "period_doubling"]
    assert up[1].period_multiple == 2 and abs(two - (1.5**2 + 0.5**2 / 4)) < 1e-8, up[1].events
    up = up[:1]
    down = robochaos.continuation(model, "a", (0.2, -0.6), {"b": -0.5}, start=start, switch=False, max_points=60)
    assert [(e.kind, round(e.value, 9)) for e in up[0].events] == [("period_doubling", round(flip(-0.5), 9))]
    assert [(e.kind, round(e.value, 9)) for e in down[0].events] == [("fold", round(fold(-0.5), 9))]
    meets = {}
    for branches, law in ((up, flip), (down, fold)):
        (curve,) = robochaos.bifurcation_curves(model, branches, "b", (-1.3, -0.2))
        assert curve.status == "ok" and min(curve.values) <= -1.3 and max(curve.values) >= -0.2
        assert max(abs(a - law(b)) for b, a in zip(curve.values, curve.free_values)) < 1e-9
        meets.update({e["kind"]: (e["a"], e["b"]) for e in curve.events})
    assert set(meets) == {"resonance_1_1", "resonance_1_2"}, meets
    assert np.allclose(meets["resonance_1_1"], (-1, -1), atol=1e-6) and np.allclose(
        meets["resonance_1_2"], (3, -1), atol=1e-6
    )
    across = robochaos.continuation(model, "b", (-0.5, -1.2), {"a": 1.0}, start=start, switch=False)
    (event,) = across[0].events
    assert event.kind == "neimark_sacker" and abs(event.value + 1) < 1e-7
    (curve,) = robochaos.bifurcation_curves(model, across, "a", (-1.5, 3.2), max_points=120)
    assert np.max(np.abs(np.asarray(curve.free_values) + 1)) < 1e-9
    found = {e["kind"]: e["a"] for e in curve.events}
    want = {"resonance_1_1": -1.0, "resonance_1_4": 0.0, "resonance_1_3": 1.25, "resonance_1_2": 3.0}
    assert set(found) == set(want), curve.events
    assert all(abs(found[k] - v) < 3e-6 for k, v in want.items()), found  # located to 1e-6 in kappa


def test_a_closed_neimark_sacker_curve_through_two_events_is_followed_once(mb):
    """Computed torque at (Kp, Kv) = (46, 1): the orbit's Neimark-Sacker points at e = -0.7879 and
    -0.7974 lie on one curve in (Kv, e), a loop that turns at Kv = 1.12; it is followed once; at its
    points shooting finds a complex pair on the unit circle, and continuation in e finds two
    Neimark-Sacker points just below the loop's top and none above it."""
    branches = robochaos.continuation(mb, "e", (-0.7, -0.8), {"Kp": 46.0, "Kv": 1.0, "Omega": 2.0}, switch=False)
    assert [e.kind for e in branches[0].events] == ["neimark_sacker", "neimark_sacker"]
    (curve,) = robochaos.bifurcation_curves(mb, branches, "Kv", (0.5, 4.0), free_span=(-1.0, 0.0))
    second = branches[0].events[1].value
    assert f"passes the neimark_sacker at e = {second:.6g}" in curve.message and 1.1 < max(curve.values) < 1.15
    # continue in e, the second method: two Neimark-Sacker points just below the loop's top Kv, none above
    for kv, count in ((max(curve.values) - 0.05, 2), (max(curve.values) + 0.05, 0)):
        (b,) = robochaos.continuation(mb, "e", (-0.7, -0.82), {"Kp": 46.0, "Kv": kv, "Omega": 2.0}, switch=False)
        assert sum(e.kind == "neimark_sacker" for e in b.events) == count, (kv, [e.kind for e in b.events])
    for j in (5, len(curve.values) // 2):
        p = {"Kp": 46.0, "Kv": curve.values[j], "e": curve.free_values[j], "Omega": 2.0}
        orb = robochaos.orbit(mb, p, list(curve.states[j]), transient_periods=0)
        mu = np.asarray(orb.multipliers)
        pair = mu[np.abs(mu.imag) > 1e-6]
        assert orb.ok and len(pair) >= 2 and np.min(np.abs(np.abs(pair) - 1)) < 1e-6, mu


def test_curves_on_threads_are_the_curves_in_order():
    """Two folds of Duffing's slow flow on one curve: on one thread the second starts no curve; on
    two both are followed at once and the second dropped, so the result is the same curve, with the
    same message, whatever the thread count."""
    branches = robochaos.continuation(
        DUFFING, "Omega", (0.9, 1.5), {"mu": 0.05, "alpha": 1.0, "F": 0.1}, kind="fixed_point"
    )
    assert len(branches[0].events) == 2
    one, two = (robochaos.bifurcation_curves(DUFFING, branches, "F", (0.03, 0.1), threads=n) for n in (1, 2))
    assert len(one) == len(two) == 1 and "passes the fold" in one[0].message
    assert one[0].message == two[0].message and one[0].values == two[0].values
    assert [(e["kind"], e["F"], e["Omega"]) for e in one[0].events] == [
        (e["kind"], e["F"], e["Omega"]) for e in two[0].events
    ]
    with pytest.raises(robochaos.RobochaosError, match="the number of threads must be a positive integer, got 0"):
        robochaos.bifurcation_curves(DUFFING, branches, "F", (0.03, 0.1), threads=0)
