"""Periodic orbits with the period unknown (autonomous systems' limit cycles) and multiple shooting
(runtime/cycles.py), against closed forms and second methods: Liouville's formula for the
product of the multipliers, the Hopf normal form's period and multiplier near the Brusselator's
Hopf point, Lorenz's symmetry and its period from a plain integration, single against multiple
shooting."""

import math

import numpy as np
import pytest
from scipy.integrate import simpson

import robochaos
from robochaos.cli import main
from robochaos.runtime.model import ParameterError

LORENZ = {"sigma": 10.0, "rho": 350.0, "beta": 8 / 3}


def _divergence_integral(model, c, x, T, n=4001):
    """The integral of tr J over one period along the orbit through x (Simpson's rule on samples)."""
    times = np.linspace(0.0, T, n)
    Y, *_ = model.kernels.integrate(c, x, times, 1e-12, 1e-14)
    return simpson([model.kernels.divergence(t, y, c) for t, y in zip(times, Y)], x=times)


def test_the_brusselator_s_cycle_near_its_hopf_point_is_the_normal_form_s(user_model):
    """Just past the Hopf point b = 1 + a^2 (a = 1, b = 2.02) the cycle's period is 2 pi / a and its
    nontrivial multiplier exp(2 Re(lambda) T) = exp(-2 pi (b - 1 - a^2) / a), to O(b - b_H); that
    multiplier is exp of the divergence's integral over the cycle (Liouville, the trivial one being
    1) to 1e-8; the trivial multiplier is named and is 1."""
    model = user_model("brusselator")
    a, b = 1.0, 2.02
    o = robochaos.orbit(model, {"a": a, "b": b}, [1.2, 2.0])
    assert o.ok and o.verdict == "stable" and o.trivial is not None
    assert abs(o.multipliers[o.trivial] - 1) < 1e-8
    (mu,) = np.delete(o.multipliers, o.trivial)
    assert o.period == pytest.approx(2 * math.pi / a, rel=5e-3)
    assert mu.real == pytest.approx(math.exp(-2 * math.pi * (b - 1 - a * a) / a), rel=1e-2)
    c = model.constants({"a": a, "b": b})
    assert mu.real == pytest.approx(math.exp(_divergence_integral(model, c, o.state, o.period)), rel=1e-8)


def test_lorenz_s_symmetric_cycle_at_rho_350():
    """Lorenz at rho = 350 (Sparrow, The Lorenz Equations, 1982: a stable symmetric orbit): the
    product of the multipliers is exp(-(sigma + 1 + beta) T) (the divergence is constant); half a
    period maps the state to its image (-x, -y, z); the period is the spacing of x's maxima on a
    plain integration from another start, parabola-interpolated."""
    model = robochaos.load("examples/lorenz.py")
    o = robochaos.orbit(model, LORENZ, [1.0, 1.0, 1.0])
    assert o.ok and o.verdict == "stable" and abs(o.multipliers[o.trivial] - 1) < 1e-9
    assert np.prod(o.multipliers).real == pytest.approx(math.exp(-(10 + 1 + 8 / 3) * o.period), rel=1e-9)
    c = model.constants(LORENZ)
    Y, *_ = model.kernels.integrate(c, o.state, [0.0, o.period / 2], 1e-12, 1e-14)
    np.testing.assert_allclose(Y[-1], o.state * [-1, -1, 1], atol=1e-7 * np.max(np.abs(o.state)))
    dt = 1e-4
    times = 60.0 + dt * np.arange(int(12 * o.period / dt))
    Y, *_ = model.kernels.integrate(c, [-3.0, 5.0, 20.0], np.concatenate([[0.0], times]), 1e-12, 1e-14)
    x = Y[1:, 0]
    peak = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:]) & (x[1:-1] > 0.9 * x.max())) + 1
    shift = 0.5 * (x[peak - 1] - x[peak + 1]) / (x[peak - 1] - 2 * x[peak] + x[peak + 1])
    assert np.diff(times[peak] + shift * dt) == pytest.approx(o.period, abs=1e-7)


@pytest.mark.parametrize("case", ["lorenz", "brusselator", "pd"])
def test_multiple_shooting_finds_single_shooting_s_orbit(user_model, case):
    """Four segments against one: the same orbit (state, period, multipliers) of an autonomous
    cycle (period free) and of the PD robot's forced orbit (period fixed)."""
    model, params, start = {
        "lorenz": (robochaos.load("examples/lorenz.py"), LORENZ, [1.0, 1.0, 1.0]),
        "brusselator": (user_model("brusselator"), {"a": 1.0, "b": 3.0}, [1.2, 2.0]),
        "pd": (robochaos.load("pd"), {"Kp": 54.0, "Kv": 4.0, "Omega": 2.0}, "rest"),
    }[case]
    one, four = (robochaos.orbit(model, params, start, segments=m) for m in (1, 4))
    assert one.ok and four.ok and four.segments == 4
    np.testing.assert_allclose(four.state, one.state, atol=1e-8 * np.max(np.abs(one.state)))
    assert four.period == pytest.approx(one.period, rel=1e-10)
    np.testing.assert_allclose(four.multipliers, one.multipliers, atol=1e-8)


def test_multiple_shooting_holds_a_strongly_unstable_orbit_that_single_shooting_cannot(user_model):
    """saddle.py, x'' = lam^2 x + cos t: its orbit x = -cos t / (1 + lam^2) has the multiplier
    exp(2 pi lam), 3.6e9 at lam = 3.5, so one shot's flow error (rtol 1e-10 of the state, times the
    multiplier) keeps its residual above the tolerance; four or sixteen segments of the period reach
    the orbit and that multiplier (the stable one, 2.8e-10, is lost in the product's rounding). At
    lam = 1 sixteen segments converge too: the Newton step's cut was scaled by the first segment's
    state alone, not the largest, and stalled."""
    model = user_model("saddle")
    for lam, counts in ((3.5, (4, 16)), (1.0, (16,))):
        orbit = np.array([-1 / (1 + lam**2), 0.0])
        start = list(orbit + [1e-3, 0.0])
        if lam == 3.5:
            single = robochaos.orbit(model, {"lam": lam}, start, transient_periods=0)
            assert single.status == "not_converged", single
        for m in counts:
            o = robochaos.orbit(model, {"lam": lam}, start, transient_periods=0, segments=m)
            assert o.ok and o.verdict == "unstable", (lam, m, o.message)
            np.testing.assert_allclose(o.state, orbit, atol=1e-9)
            assert abs(o.multipliers[0]) == pytest.approx(math.exp(2 * math.pi * lam), rel=1e-7)


def test_a_close_return_of_the_chaotic_relaxation_van_der_pol_starts_its_unstable_period_5_orbit(user_model):
    """The relaxation Van der Pol oscillator at mu = 8.53, F = 1.2, Omega = 2 pi / 10 (chaotic:
    Parlitz and Lauterborn, Phys. Rev. A 36, 1428, 1987): from the transient's end Newton finds
    no period-5 orbit; from the state of a 2000-period run that comes back closest after five periods
    (return_periods) it finds an unstable one. Checked with scipy's LSODA: the orbit's state comes
    back after five periods, and its largest multiplier is the flow map's by central differences."""
    from scipy.integrate import solve_ivp

    model = user_model("vanderpol")
    mu, F, w = 8.53, 1.2, 2 * math.pi / 10
    params = {"mu": mu, "F": F, "Omega": w}
    assert robochaos.orbit(model, params, period_multiple=5).status == "not_converged"
    o = robochaos.orbit(model, params, period_multiple=5, return_periods=2000)
    assert o.ok and o.verdict == "unstable" and o.start_return < 1e-3, o
    T = 5 * 2 * math.pi / w

    def flow(x):
        rhs = lambda t, y: [y[1], mu * (1 - y[0] ** 2) * y[1] - y[0] + F * math.cos(w * t)]  # noqa: E731
        return solve_ivp(rhs, (0, T), x, method="LSODA", rtol=1e-12, atol=1e-12).y[:, -1]

    assert np.max(np.abs(flow(o.state) - o.state)) < 1e-5
    h = 1e-6
    D = np.column_stack([(flow(o.state + h * e) - flow(o.state - h * e)) / (2 * h) for e in np.eye(2)])
    assert np.max(np.abs(np.linalg.eigvals(D))) == pytest.approx(abs(o.multipliers[0]), rel=1e-4)
    with pytest.raises(ParameterError, match="return_periods = 10 needs a forcing period"):
        robochaos.orbit("examples/lorenz.py", LORENZ, [1.0, 1.0, 1.0], return_periods=10)


def test_a_start_that_settles_at_an_equilibrium_has_no_cycle(user_model):
    """Below the Hopf point (b = 1.5) the Brusselator's fixed point is stable: the state comes to
    rest, never back across its hyperplane, and the answer says so (no_return), not an orbit."""
    o = robochaos.orbit(user_model("brusselator"), {"a": 1.0, "b": 1.5}, [1.2, 2.0])
    assert o.status == "no_return" and "max_period" in o.message


def test_a_start_at_an_equilibrium_is_told_at_once():
    """Lorenz's origin from rest: f = 0 there, so the run would never move; the answer comes
    without integrating (no step taken), naming the equilibrium."""
    o = robochaos.orbit("examples/lorenz.py", LORENZ)
    assert o.status == "no_return" and "equilibrium" in o.message and o.nsteps == 0


def test_the_command_names_the_trivial_multiplier(capsys):
    args = ["orbit", "--system", "examples/lorenz.py", "--start", "1,1,1"]
    assert main([*args, "--param", "rho=350"]) == 0
    out = capsys.readouterr().out
    assert "limit cycle" in out and out.count("trivial: along the flow") == 1
    assert main([*args, "--param", "rho=28", "--max-period", "0.5"]) == 1  # chaos: no return within 0.5
    assert "no_return" in capsys.readouterr().out


def test_the_cycle_born_at_the_brusselator_s_hopf_point_is_continued_and_is_shooting_s(user_model):
    """The switch at the Hopf point b = 1 + a^2 = 2 (a = 1) onto the born cycle: its first point has
    the period 2 pi / omega = 2 pi (the pair +-i a) at b = 2 + O(h^2); its size grows as
    sqrt(b - 2) (the first harmonic's ratio between two nearby b); the branch is stable, as the
    supercritical Hopf point says; at points along it plain shooting from a run (`orbit`) finds
    the same period and multiplier."""
    model = user_model("brusselator")
    (fp,) = robochaos.continuation(model, "b", (1.5, 2.5), {"a": 1.0}, kind="fixed_point", start=[1.0, 1.5])
    (hopf,) = fp.events
    assert hopf.kind == "hopf" and hopf.criticality == "supercritical"
    (cyc,) = robochaos.continuation(model, "b", (2.0, 3.0), {"a": 1.0}, kind="cycle", start=hopf)
    b, T = np.array(cyc.values), np.array([s[-1] for s in cyc.states])
    assert cyc.kind == "cycle" and cyc.status == "ok" and b.max() >= 3.0 and all(cyc.stable)
    assert abs(b[0] - 2.0) < 1e-6 and abs(T[0] - 2 * math.pi) < 1e-4 and cyc.events == []
    size = np.array([h[0] for h in cyc.first_harmonic])  # x's amplitude at 1 / T
    i, j = (int(np.argmin(np.abs(b - v))) for v in (2.002, 2.008))
    assert abs((size[j] / size[i]) / math.sqrt((b[j] - 2) / (b[i] - 2)) - 1) < 0.05
    for k in (len(b) // 3, 2 * len(b) // 3):
        orb = robochaos.orbit(model, {"a": 1.0, "b": b[k]})
        assert orb.ok and abs(orb.period - T[k]) < 1e-7 * T[k]
        (mu,) = np.delete(orb.multipliers, orb.trivial)
        assert abs(mu - cyc.spectra[k][0]) < 1e-6


def test_lorenz_s_symmetric_cycle_continued_down_in_rho_meets_a_multiplier_plus_one():
    """From rho = 350 down, the symmetric cycle meets a multiplier +1 (a symmetry-breaking
    pitchfork: no symmetry is analysed on cycles, so it is called a fold), near the r = 313 that
    Sparrow (The Lorenz Equations, 1982) gives; shooting a little either side finds its second
    multiplier either side of 1, and the product of the multipliers is Liouville's
    exp(-(sigma + 1 + beta) T) along the branch."""
    model = robochaos.load("examples/lorenz.py")
    fixed = {k: v for k, v in LORENZ.items() if k != "rho"}
    (cyc,) = robochaos.continuation(
        model, "rho", (350.0, 300.0), fixed, kind="cycle", start=[1.0, 1.0, 1.0], ds=0.5, ds_max=2.0
    )
    assert cyc.status == "ok" and min(cyc.values) <= 300.0
    (fold,) = cyc.events
    assert fold.kind == "fold" and 312 < fold.value < 314 and fold.accuracy < 1e-5
    sides = []
    for rho in (fold.value - 0.05, fold.value + 0.05):
        orb = robochaos.orbit(model, {**fixed, "rho": rho}, list(fold.state[:-1]), transient_time=0)
        assert orb.ok
        sides.append(float(np.max(np.abs(np.delete(orb.multipliers, orb.trivial)))) - 1)
    assert sides[0] * sides[1] < 0, sides
    beta, sigma = LORENZ["beta"], LORENZ["sigma"]
    for s, spec in zip(cyc.states[::10], cyc.spectra[::10]):
        assert abs(np.prod(spec).real / math.exp(-(sigma + 1 + beta) * s[-1]) - 1) < 1e-6


def test_continue_takes_cycles_and_writes_their_period(tmp_path, capsys):
    out = tmp_path / "c.nc"
    argv = ["continue", "--system", "examples/lorenz.py", "--kind", "cycle", "--param", "rho=350:330"]
    code = main([*argv, "--start", "1,1,1", "--ds", "0.5", "--ds-max", "2", "--out", str(out)])
    text = capsys.readouterr().out
    assert code == 0 and "limit cycles (period 0.388488 to " in text
    import xarray as xr

    with xr.open_dataset(out) as ds:
        assert (
            float(ds.period[0]) == pytest.approx(0.388488, abs=1e-6)
            and "trivial" in ds.spectrum_real.attrs["long_name"]
        )
    code = main([*argv, "--start", "1,1,1", "--out", str(out), "--curve", "sigma=9:11"])
    assert code == 2 and "no bifurcation curves of limit cycles yet" in capsys.readouterr().err
