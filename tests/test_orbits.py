"""Periodic orbits, Floquet multipliers and continuation (runtime/orbit.py, runtime/continuation/),
against closed forms (the forced linear oscillator, Nayfeh's Duffing frequency response), a second
method (a long simulation, the Lyapunov exponent) and brackets found by plain shooting."""

import json
import math

import numpy as np
import pytest
from references import nayfeh_folds

import robochaos
from robochaos.cli import main
from robochaos.runtime.continuation import arclength
from robochaos.runtime.model import ParameterError

DUFFING = "examples/duffing.py"


@pytest.fixture(scope="module")
def duffing(user_model):
    return user_model("duffing")


def test_linear_oscillator_orbit_and_multipliers_match_the_closed_form(duffing):
    """x'' + 2 mu x' + w0^2 x = F cos(Omega t): x = X cos(Omega t - phi), multipliers exp(lambda T)."""
    mu, w0, F, Om = 0.1, 1.3, 0.7, 0.8
    orb = robochaos.orbit(duffing, {"mu": mu, "w0": w0, "alpha": 0.0, "F": F, "Omega": Om})
    assert orb.ok and orb.verdict == "stable" and orb.symmetric
    X = F / math.hypot(w0**2 - Om**2, 2 * mu * Om)
    phi = math.atan2(2 * mu * Om, w0**2 - Om**2)
    np.testing.assert_allclose(orb.state, [X * math.cos(phi), X * Om * math.sin(phi)], atol=1e-9)
    T = 2 * math.pi / Om
    lam = -mu + 1j * math.sqrt(w0**2 - mu**2)
    exact = np.exp(np.array([lam, lam.conjugate()]) * T)
    np.testing.assert_allclose(np.sort_complex(orb.multipliers), np.sort_complex(exact), atol=1e-8)
    np.testing.assert_allclose(np.sort_complex(orb.half_multipliers**2), np.sort_complex(exact), atol=1e-8)
    assert orb.harmonics[0, 1] == pytest.approx(X, rel=1e-9)
    assert orb.harmonics[0, 0] < 1e-9 and orb.harmonics[0, 2] < 1e-9


def test_a_spatially_symmetric_orbits_harmonics_integrate_the_whole_period(user_model):
    """Under a spatial symmetry (shift 0) S y = y says nothing of the second half period: the
    harmonics of a forced oscillator beside an unforced one (tests/systems/split.py, signs +1 on
    the forced one) are its closed-form response's, on an orbit and along a branch (they were
    computed from half the period, as a time-shift symmetry's are: the first harmonic came out 0)."""
    split = user_model("split")
    c, F, W = 0.2, 1.0, 0.7
    X = F / math.hypot(1 - W**2, c * W)
    orb = robochaos.orbit(split, {"c": c, "F": F, "W": W})
    assert orb.ok and orb.symmetric
    assert orb.harmonics[0, 1] == pytest.approx(X, rel=1e-8) and orb.harmonics[2, 1] < 1e-9
    (branch,) = robochaos.continuation(split, "W", (W, W + 0.02), {"c": c, "F": F}, max_branches=1)
    for w, h in zip(branch.values, branch.first_harmonic):
        assert h[0] == pytest.approx(F / math.hypot(1 - w**2, c * w), rel=1e-7)


def test_shooting_equals_the_end_of_a_long_simulation_and_the_lyapunov_exponent():
    params = {"Kp": 54, "Kv": 4, "Omega": 2}
    orb = robochaos.orbit("pd", params)
    assert orb.ok and orb.verdict == "stable" and orb.residual < 1e-9
    periods = 400
    traj = robochaos.trajectory("pd", [0.0, periods * orb.period], params, rtol=1e-11, atol=1e-13)
    np.testing.assert_allclose(traj.y[-1], orb.state, atol=1e-7)
    lyap = robochaos.lyapunov("pd", params, exponents=1)
    assert lyap.exponents[0] == pytest.approx(math.log(orb.moduli[0]) / orb.period, abs=3 * lyap.stderr[0] + 1e-3)


def test_what_cannot_be_an_orbit_is_a_status(user_model):
    lorenz = robochaos.orbit(user_model("lorenz"), period_multiple=2)
    assert lorenz.status == "no_period" and "forcing period" in lorenz.message
    at_rest = robochaos.orbit(user_model("lorenz"))  # the origin, an equilibrium: no cycle comes back
    assert at_rest.status == "no_return" and "is an equilibrium" in at_rest.message
    assert robochaos.orbit("pd", period_multiple=0).status == "invalid_multiple"
    chaotic = robochaos.orbit("pd", {"Kp": 54, "Kv": 1}, max_iter=3)
    assert chaotic.status == "not_converged" and chaotic.iterations == 3 and chaotic.residual > 1e-6
    assert "residual" in chaotic.message and "3 iterations" in chaotic.message
    with pytest.raises(ParameterError, match="unknown orbit setting"):
        robochaos.orbit("pd", rtoll=1)


def test_a_wrong_declaration_is_refused():
    import sympy as sp

    t, x, v, w = sp.symbols("t x v w", real=True)
    wrong = robochaos.System(
        name="wrong_period",
        time=t,
        states=(x, v),
        parameters=(robochaos.Parameter(w, 2.0, "frequency", 0),),
        rhs=(v, -x - 0.1 * v + sp.cos(w * t)),
        period=sp.pi / w,
    )
    with pytest.raises(ParameterError, match="forcing period"):
        robochaos.orbit(wrong)


def test_the_orbit_command_and_its_exit_codes(capsys):
    assert main(["orbit", "--Kp", "54", "--Kv", "4", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    api = robochaos.orbit("pd", {"Kp": 54, "Kv": 4})
    np.testing.assert_allclose(out["state"], api.state, rtol=1e-12)
    np.testing.assert_allclose(out["moduli"], api.moduli, rtol=1e-12)
    assert out["verdict"] == "stable" and out["symmetric"] is True
    assert main(["orbit", "--period-multiple", "0"]) == 2
    assert "integer >= 1" in capsys.readouterr().out
    assert main(["orbit", "--Kv", "1", "--tol", "1e-14", "--transient-periods", "0"]) == 1


def test_the_pd_robot_route_pitchfork_then_period_doubling():
    """The continued symmetric orbit loses stability in a symmetry-breaking pitchfork, the asymmetric
    orbit in a period doubling; plain shooting from a transient on either side brackets each."""
    branches = robochaos.continuation("pd", "Kv", (4.0, 2.3), {"Kp": 54}, max_branches=3)
    events = [(b, e) for b in branches for e in b.events]
    kinds = [e.kind for _, e in events]
    assert kinds[:2] == ["pitchfork", "period_doubling"], kinds
    pf, pd = events[0][1].value, events[1][1].value
    assert 2.3 < pd < pf < 4.0
    above = robochaos.orbit("pd", {"Kp": 54, "Kv": pf + 0.02})
    below = robochaos.orbit("pd", {"Kp": 54, "Kv": pf - 0.02}, transient_periods=200)
    assert above.verdict == "stable" and above.symmetric is True
    assert below.verdict == "stable" and below.symmetric is False
    assert robochaos.orbit("pd", {"Kp": 54, "Kv": pd + 0.01}, transient_periods=200).verdict == "stable"
    period2 = robochaos.orbit("pd", {"Kp": 54, "Kv": pd - 0.01}, period_multiple=2, transient_periods=200)
    assert period2.verdict == "stable"
    period1 = robochaos.orbit("pd", {"Kp": 54, "Kv": pd - 0.01}, transient_periods=200)
    assert period1.status != "ok" or period1.verdict == "unstable"
    assert all(abs(e.accuracy) <= 1e-6 for _, e in events)
    assert branches[1].period_multiple == 1 and branches[2].period_multiple == 2
    for b in branches[1:3]:  # each point's harmonics (of the forcing frequency) are its orbit's
        k, i = b.period_multiple, len(b.values) // 2
        orb = robochaos.orbit("pd", {"Kp": 54, "Kv": b.values[i]}, b.states[i], period_multiple=k, transient_periods=0)
        h = orb.harmonics[:, k::k]
        np.testing.assert_allclose(b.harmonics[i][:, : h.shape[1]], h, rtol=1e-6, atol=1e-9)
        assert b.harmonics[i].shape == (4, 5) and np.all(b.first_harmonic[i] == b.harmonics[i][:, 0])


def test_duffing_slow_flow_folds_match_nayfeh():
    p = {"mu": 0.05, "alpha": 1.0, "F": 0.1}
    (branch,) = robochaos.continuation(DUFFING, "Omega", (0.9, 1.5), p, kind="fixed_point")
    folds = sorted(e.value for e in branch.events if e.kind == "fold")
    np.testing.assert_allclose(folds, nayfeh_folds(0.05, 1.0, 0.1), rtol=1e-7)
    assert branch.values[-1] >= 1.5 and branch.status == "ok"


def test_duffing_full_branch_through_two_folds_approaches_nayfeh_as_the_forcing_shrinks():
    """mu ~ s^2, F ~ s^3 keeps the first-order picture (amplitude ~ s, detuning ~ s^2); the full
    equations' folds approach it with an error ~ s^2 relative to the detuning."""
    errors = []
    for s in (1.0, 0.7):
        mu, F = 0.01 * s**2, 0.008 * s**3
        p = {"mu": mu, "alpha": 1.0, "F": F}
        branch = robochaos.continuation(
            DUFFING, "Omega", (1 - 0.03 * s**2, 1 + 0.08 * s**2), p, ds=1e-3 * s**2, ds_max=5e-3 * s**2
        )[0]
        folds = sorted(e.value for e in branch.events if e.kind == "fold")
        assert len(folds) == 2 and branch.values[-1] >= 1 + 0.08 * s**2, (folds, branch.message)  # through both
        assert np.any(np.diff(branch.values) < 0)  # it turned back between them
        ref = nayfeh_folds(mu, 1.0, F)
        errors.append(max(abs(f - r) / (r - 1) for f, r in zip(folds, ref)))
    assert errors[1] < errors[0] / 1.5 and errors[1] < 0.1, errors


def test_the_continue_command_writes_the_branch(tmp_path, capsys):
    out = tmp_path / "c.nc"
    assert main(["continue", "--param", "Kv=4:2.6", "--Kp", "54", "--no-switch", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    import xarray as xr

    ds = xr.open_dataset(out, engine="scipy")
    (api,) = robochaos.continuation("pd", "Kv", (4, 2.6), {"Kp": 54}, switch=False)
    assert [e.kind for e in api.events] == ["pitchfork"]
    assert f"pitchfork at Kv = {api.events[0].value:.8g}" in text  # the CLI prints the API's event
    np.testing.assert_allclose(ds.Kv.values, api.values, rtol=1e-12)
    assert list(ds.event_kind.values) == ["pitchfork"] and ds.Kv.attrs["units"] == "N m s/rad"
    rows = (tmp_path / "c.csv").read_text().splitlines()
    assert rows[0].startswith("branch,period_multiple,Kv,stable") and len(rows) == len(api.values) + 1
    assert (tmp_path / "c.events.csv").read_text().count("pitchfork") == 1 and (tmp_path / "c.png").stat().st_size > 0
    for bad, msg in (
        (["--param", "Kv=4"], "exactly one"),
        (["--param", "Kv=4:2", "--Kp", "1:2"], "exactly one"),
        (["--param", "Kv=4:4"], "two different"),
    ):
        assert main(["continue", *bad, "--out", str(out)]) == 2
        assert msg in capsys.readouterr().err
    lorenz = tmp_path / "lorenz.nc"
    assert main(["continue", "--system", "examples/lorenz.py", "--param", "rho=20:30", "--out", str(lorenz)]) == 2
    assert "forcing period" in capsys.readouterr().err and not lorenz.exists()


FL_GRID = {"Kp": [50.0, 54.0, 58.0], "Kv": [1.0, 2.0, 3.0, 4.0, 6.0]}


def test_the_floquet_map_matches_single_orbits_and_the_thread_count():
    """Each point's largest multiplier equals the one `orbit` finds there (neighbour starts change the
    route to the orbit, not the orbit); one thread and two give the same numbers."""
    from robochaos import FLOQUET_CLASSES, FLOQUET_MAP_DEFAULTS

    ds = robochaos.chaos_map("pd", FL_GRID, method="floquet", threads=2)
    one = robochaos.chaos_map("pd", FL_GRID, method="floquet", threads=1)
    for v in ds.data_vars:
        np.testing.assert_array_equal(ds[v].values, one[v].values)
    settings = {k: FLOQUET_MAP_DEFAULTS[k] for k in ("rtol", "atol", "tol")}
    assert ds.fl_from_neighbour.values.sum() > 0
    compared = set()
    for i, kp in enumerate(FL_GRID["Kp"]):
        for j, kv in enumerate(FL_GRID["Kv"]):
            orb = robochaos.orbit("pd", {"Kp": kp, "Kv": kv}, transient_periods=200, **settings)
            cls = FLOQUET_CLASSES[int(ds.fl_class.values[i, j])]
            if (
                orb.ok
                and cls != "not_found"
                and np.allclose(
                    orb.state,
                    ds.fl_state.sel(state=["theta1", "theta2", "dtheta1", "dtheta2"]).values[i, j],
                    atol=1e-5,
                )
            ):
                assert ds.fl_max_modulus.values[i, j] == pytest.approx(orb.moduli[0], abs=1e-6)
                for h in (1, 3):
                    assert ds.fl_harmonic.sel(harmonic=h, state=["theta1", "theta2"]).values[i, j] == pytest.approx(
                        orb.harmonics[:2, h], rel=1e-4
                    )
                assert (cls == "stable") == (orb.verdict == "stable")
                compared.add((kp, kv))
    # every point of the stable region; in the chaotic band (Kv <= 2) which orbit a transient
    # reaches, if any, depends on its length
    assert compared >= {(kp, kv) for kp in FL_GRID["Kp"] for kv in FL_GRID["Kv"] if kv >= 3}
    assert FLOQUET_CLASSES[int(ds.fl_class.sel(Kp=54.0, Kv=4.0))] == "stable"
    assert ds.fl_class.attrs["flag_meanings"].split() == list(FLOQUET_CLASSES)


def test_an_interrupted_floquet_map_resumes_to_the_same_numbers(tmp_path):
    """A line cut in the middle resumes from its last journaled orbit: the same file as an
    uninterrupted run."""
    from robochaos.runtime.journal import journal_path

    full = robochaos.chaos_map("pd", FL_GRID, method="floquet", out=tmp_path / "a.nc")
    out = tmp_path / "b.nc"
    robochaos.chaos_map("pd", FL_GRID, method="floquet", out=out)
    journal = journal_path(out)
    lines = journal.read_text().splitlines()
    keep = [lines[0]] + [ln for ln in lines[1:] if json.loads(ln)["i"] in (0, 1, 2, 5, 6)]  # lines cut mid-way
    journal.write_text("\n".join(keep) + "\n")
    out.unlink()
    resumed = robochaos.chaos_map("pd", FL_GRID, method="floquet", out=out)
    assert json.loads(out.with_suffix(".meta.json").read_text())["computed_this_run"] == 15 - 5
    for v in full.data_vars:
        np.testing.assert_array_equal(full[v].values, resumed[v].values)


def test_a_floquet_map_needs_a_forced_system(user_model):
    from robochaos.runtime.sweep import SweepError

    with pytest.raises(SweepError, match="forcing period"):
        robochaos.chaos_map(user_model("lorenz"), {"rho": [20, 28]}, method="floquet")


def test_the_stroboscopic_samples_are_the_orbits_and_the_diagram_command(tmp_path, capsys):
    """Past the transient the samples of a stable period-1 point all equal the shooting orbit's state
    at t0; past the first period doubling they alternate between the period-2 orbit's two states."""
    ds = robochaos.bifurcation_diagram("pd", "Kv", [2.49, 4.0], {"Kp": 54})
    from robochaos.runtime.plots.diagram import strobe_samples

    S = {s: strobe_samples(ds, s) for s in ("theta1", "theta2", "dtheta1", "dtheta2")}
    one = robochaos.orbit("pd", {"Kp": 54, "Kv": 4.0})
    np.testing.assert_allclose(
        np.stack([S[s][1] for s in S]).T, np.tile(one.state, (S["theta1"].shape[1], 1)), atol=1e-5
    )
    two = robochaos.orbit("pd", {"Kp": 54, "Kv": 2.49}, period_multiple=2, transient_periods=200)
    assert two.ok and two.verdict == "stable"
    other = robochaos.trajectory(
        "pd", [0.0, two.period / 2], {"Kp": 54, "Kv": 2.49}, two.state, rtol=1e-11, atol=1e-13
    ).y[-1]
    samples = np.stack([S[s][0] for s in S]).T  # (periods, states)
    d = [min(np.max(np.abs(row - two.state)), np.max(np.abs(row - other))) for row in samples]
    assert max(d) < 1e-4 and np.max(np.abs(two.state - other)) > 1e-2
    out = tmp_path / "d.nc"
    assert main(["diagram", "--param", "Kv=4:2.4:6", "--Kp", "54", "--out", str(out), "--quiet"]) == 0
    assert out.with_suffix(".png").stat().st_size > 0 and out.with_suffix(".csv").exists()
    assert main(["diagram", "--param", "Kv=4:2.4", "--out", str(out)]) == 2
    assert "FROM:TO:COUNT" in capsys.readouterr().err


def test_the_trajectory_command_plots_and_its_section_is_the_orbit(tmp_path, capsys, user_model):
    """At a stable period-1 point the stroboscopic section collapses onto the shooting orbit's state."""
    png = tmp_path / "t.png"
    assert (
        main(
            [
                "trajectory",
                "--Kp",
                "54",
                "--Kv",
                "4",
                "--t-end",
                "1500",
                "--transient",
                "1000",
                "--samples",
                "301",
                "--section-periods",
                "40",
                "--json",
                "--plot",
                str(png),
            ]
        )
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    section = np.array(out["strobe"])
    assert len(section) == 40
    np.testing.assert_allclose(
        section, np.tile(robochaos.orbit("pd", {"Kp": 54, "Kv": 4}).state, (len(section), 1)), atol=1e-5
    )
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    lorenz = user_model("lorenz")
    assert (
        main(
            [
                "trajectory",
                "--system",
                str(lorenz.directory),
                "--t-end",
                "10",
                "--transient",
                "1",
                "--samples",
                "11",
                "--json",
            ]
        )
        == 0
    )
    assert json.loads(capsys.readouterr().out)["strobe"] is None
    assert main(["trajectory", "--t-end", "10", "--transient", "20"]) == 2


def test_the_validity_measure_is_small_where_the_expansion_holds():
    """study/validity.py's first-order response at the slow flow's smallest stable fixed point against
    the full orbit's harmonics, at Af scaled by eps = 0.2 and 0.1 with Kv = eps^2 (where the
    expansion is consistent; test_mms's point, omega1 near 3). The consistent variant: the forced
    response within 2 %, mode 1 at 3 tau within 5 % at eps = 0.1 and closer than at 0.2. The paper's
    variant is off by more than 20 % at the forcing frequency even there: its second resonance
    condition puts a free oscillation of mode 2 at the forcing frequency that the full orbit lacks.
    And more than 100 % off at the paper's Af and Kv = 4."""
    from robochaos.study.validity import first_order_response

    errors = {}
    for eps in (0.2, 0.1):
        kp = 54 * (3 / 3.2101127221272567) ** 2 * (1 - 0.5 * eps**2 / 3) ** 2
        small = {"Kp": kp, "Kv": eps**2, "Omega": 2.0, "Af1": eps * np.pi / 2, "Af2": eps * np.pi / 4}
        orb = robochaos.orbit("pd", small, transient_periods=400)
        for variant in ("paper", "consistent"):
            fps = robochaos.fixed_points("pd", small, variant)
            stable = [f for f in fps if f.routh_hurwitz.verdict == "asymptotically stable"]
            pred = first_order_response(variant, small, stable[0].state)
            for h in (1, 3):
                full = orb.harmonics[:2, h]
                errors[variant, h, eps] = float(np.max(np.abs(pred[h] - full) / full))
    assert max(errors["consistent", 1, eps] for eps in (0.2, 0.1)) < 0.02, errors
    assert errors["consistent", 3, 0.1] < min(0.05, errors["consistent", 3, 0.2]), errors
    assert min(errors["paper", 1, eps] for eps in (0.2, 0.1)) > 0.2, errors
    paper = robochaos.orbit("pd", {"Kp": 54, "Kv": 4})
    big = first_order_response("consistent", {"Kp": 54, "Kv": 4, "Omega": 2.0}, [0.0, 0.0, 0.0, 0.0])
    assert big[1][0] > 2 * paper.harmonics[0, 1]


def test_the_driven_pendulum_cascade_against_baker_gollub_and_feigenbaum(user_model):
    """Baker and Gollub's pendulum (q = 2, omega_D = 2/3): the symmetric period-1 orbit first breaks
    its symmetry in a pitchfork (a symmetric orbit cannot period-double: Swift and Wiesenfeld 1984),
    then period doublings follow, the first below g = 1.07 (period two there, Baker and Gollub) and
    the next above it, with gaps whose ratio is near Feigenbaum's delta = 4.669. Each switched
    branch starts at its birth, stable, and reports its own doubling: the period-8 orbit's, 6e-4
    past its birth, too (issue 24: switched branches used to start past it)."""
    pendulum = user_model("pendulum")
    branches = robochaos.continuation(pendulum, "g", (0.9, 1.09), start=[0.1, 0.0], max_branches=5)
    assert [e.kind for e in branches[0].events] == ["pitchfork"]
    births = [e for b in branches for e in b.events if e.kind in ("pitchfork", "period_doubling")]
    for parent_event, child in zip(births, branches[1:]):
        assert abs(child.values[0] - parent_event.value) < 1e-5 and child.stable[0], (parent_event, child.values[:2])
    assert [b.period_multiple for b in branches] == [1, 1, 2, 4, 8]
    pds = sorted(e.value for b in branches for e in b.events if e.kind == "period_doubling")
    assert len(pds) == 4 and pds[0] < 1.07 < pds[1], pds
    for a, b, c in zip(pds, pds[1:], pds[2:]):
        assert (b - a) / (c - b) == pytest.approx(4.669, rel=0.05), pds
    two = robochaos.orbit(pendulum, {"g": 1.07}, [0.1, 0.0], period_multiple=2, transient_periods=300)
    assert two.verdict == "stable"
    assert robochaos.orbit(pendulum, {"g": 1.07}, [0.1, 0.0], transient_periods=300).verdict == "unstable"


@pytest.mark.slow
def test_the_pd_cascade_s_switched_branches_stay_on_their_own_sheets(monkeypatch):
    """The PD robot's cascade at Kp = 54 to period 16: every period-doubled branch leaves its
    supercritical birth downwards in Kv and stays below it, its points orbits of their period
    (`orbit` from a point finds it again, by multiple shooting as continuation shoots them: the
    period-16 branch's multipliers reach millions, past single shooting's noise floor), the
    doublings' gaps shrinking near
    Feigenbaum's delta. Without the jump guard, single shooting's (`corrector` "python") step of
    ds_max on the period-16 branch lands on a stable orbit at Kv 2.49, above the branch's birth."""
    fixed = {"Kp": 54.0, "Omega": 2.0}
    branches = robochaos.continuation("pd", "Kv", (4.0, 0.5), fixed, max_branches=6)
    assert [b.period_multiple for b in branches] == [1, 1, 2, 4, 8, 16]
    for b in branches[2:]:
        assert max(b.values) <= b.values[0] + 1e-9, (b.period_multiple, max(b.values), b.values[0])
        i = len(b.values) // 2
        k = b.period_multiple
        orb = robochaos.orbit(
            "pd", {**fixed, "Kv": b.values[i]}, b.states[i], period_multiple=k, transient_periods=0, segments=k
        )
        assert orb.ok and np.max(np.abs(orb.state - b.states[i])) < 1e-6 * max(1.0, np.max(np.abs(b.states[i])))
    pds = sorted((e.value for b in branches for e in b.events if e.kind == "period_doubling"), reverse=True)
    assert len(pds) == 5
    for a, b, c in zip(pds, pds[1:], pds[2:]):
        assert 3 < (a - b) / (b - c) < 7, pds
    monkeypatch.setattr(arclength, "MAX_TURN", math.pi)
    monkeypatch.setattr(arclength, "JUMP_SHARE", math.inf)
    unguarded = robochaos.continuation("pd", "Kv", (4.0, 0.5), fixed, max_branches=6, corrector="python")
    assert max(unguarded[5].values) > unguarded[5].values[0] + 0.01


def test_fixed_point_continuation_finds_the_brusselator_hopf(user_model):
    """The Brusselator's fixed point (a, b/a) loses stability in a Hopf bifurcation at b = 1 + a^2."""
    model = user_model("brusselator")
    for a in (1.0, 1.5):
        (branch,) = robochaos.continuation(
            model, "b", (1.2, 1.5 + a * a), {"a": a}, kind="fixed_point", start=[a, 1.2 / a]
        )
        events = [(e.kind, e.value) for e in branch.events]
        assert [k for k, _ in events] == ["hopf"], events
        assert events[0][1] == pytest.approx(1 + a * a, abs=1e-6)
        np.testing.assert_allclose(branch.states[-1], [a, branch.values[-1] / a], atol=1e-8)
        assert branch.stable[0] and not branch.stable[-1]


def test_coexisting_orbits_are_listed_once_each():
    """Seeded starts meet a period-2 orbit at either of its phases, x(t0) or x(t0 + T): it is listed
    once. (PD just past the first period doubling: the asymmetric orbit's period-2 successor and its
    mirror image are two distinct orbits.)"""
    params = {"Kp": 54, "Kv": 2.49}
    found = robochaos.orbits(
        "pd", params, ("rest", "desired"), random=6, radius=1.0, period_multiple=2, transient_periods=200
    )
    assert found and all(o.ok for o in found)
    alone = robochaos.orbits(
        "pd", params, ("rest", "desired"), random=6, radius=1.0, period_multiple=2, transient_periods=200, threads=1
    )  # the same orbits, in the same order, on one thread as on every core
    assert [o.state.tolist() for o in alone] == [o.state.tolist() for o in found]
    for a in found:
        other_phase = robochaos.trajectory("pd", [0.0, a.period / 2], params, a.state, rtol=1e-11, atol=1e-13).y[-1]
        assert np.max(np.abs(other_phase - a.state)) > 1e-3  # a true period-2 orbit
        assert not any(np.max(np.abs(other_phase - b.state)) < 1e-5 for b in found), "listed at both phases"


def test_a_newton_step_never_leaves_the_state_scale(duffing):
    """A nearly singular Phi - I gives a huge Newton step (an unbounded one threw the robot's flow far
    out, 0.2 s a trial); the compiled Newton bounds each step by max(1, max|x|). On the linear
    oscillator at resonance, x'' + 2 mu x' + x = F cos t with mu = 1e-3, the flow map is affine and
    an unbounded Newton step lands on the orbit (0, F / (2 mu)) = (0, 20) from rest at once; the
    bounded steps walk there in the number of steps the rule predicts, and end on the closed form."""
    mu, F = 1e-3, 0.04
    exact = np.array([0.0, F / (2 * mu)])
    x, predicted = np.zeros(2), 0
    while np.max(np.abs(exact - x)) > 1e-12:  # the rule on the exact affine map: x + lam (x* - x)
        dx = exact - x
        x = x + min(1.0, max(1.0, np.max(np.abs(x))) / np.max(np.abs(dx))) * dx
        predicted += 1
    orb = robochaos.orbit(
        duffing, {"mu": mu, "w0": 1.0, "alpha": 0.0, "F": F, "Omega": 1.0}, [0.0, 0.0], transient_periods=0
    )
    assert orb.ok and orb.iterations == predicted == 6
    np.testing.assert_allclose(orb.state, exact, atol=1e-6)  # tol 1e-9 on G = (Phi - I)(x - x*), |Phi - I| ~ 2 pi mu


def test_a_symmetric_orbit_on_the_half_period_map_is_the_full_periods():
    """symmetric=True: Newton on H(x) = S phi(T/2, x) finds the orbit full-period shooting finds, with
    the multipliers the squares of H's (against the monodromy matrix's own eigenvalues) and fewer
    integration steps; without the symmetry it is the full-period search."""
    p = {"Kp": 54.0, "Kv": 4.0}
    start = robochaos.orbit("pd", p, tol=1e-4).state  # a start that needs Newton's steps
    full = robochaos.orbit("pd", p, start, transient_periods=0)
    half = robochaos.orbit("pd", p, start, transient_periods=0, symmetric=True)
    assert full.ok and half.ok and full.symmetric and half.symmetric
    np.testing.assert_allclose(half.state, full.state, atol=1e-8)
    np.testing.assert_allclose(half.multipliers, full.multipliers, atol=1e-8)
    np.testing.assert_allclose(half.half_multipliers**2, half.multipliers, atol=1e-12)
    np.testing.assert_allclose(half.harmonics, full.harmonics, atol=1e-8)
    assert half.nsteps < 0.8 * full.nsteps
    two = robochaos.orbit("pd", p, period_multiple=2, symmetric=True)  # k even: no half-period map
    assert two.ok and two.nsteps == robochaos.orbit("pd", p, period_multiple=2).nsteps


LINE_KV = [10.0, 9.0, 8.0, 7.0, 6.0, 5.0]
TIGHT = {"rtol": 1e-10, "atol": 1e-12, "tol": 1e-9}


def _continue(pd, history, hp, signs, half, kvs=LINE_KV):
    """engine `continue_line` over PD at Kp = 54 along `kvs`, at the orbit defaults' accuracy."""
    C = np.array([pd.constants({"Kp": 54.0, "Kv": kv}) for kv in kvs])
    return pd.kernels.continue_line(
        C,
        kvs,
        history,
        hp,
        t0=0.0,
        k=1,
        signs=signs,
        half=half,
        rtol=1e-10,
        atol=1e-12,
        tol=1e-9,
        max_iter=8,
        m=64,
        nh=5,
        sym_tol=1e-7,
    )


def test_the_compiled_continuation_is_shooting_point_by_point():
    """engine `continue_line` on the half-period map, over the whole period with no symmetry, and
    over the whole period with the symmetry checked, gives at each point the orbit, multipliers and
    harmonics that `orbit` finds there from its own transient; in the last mode a symmetric orbit
    ends the run (the next point goes on the half-period map)."""
    pd = robochaos.load("pd")
    start = robochaos.orbit(pd, {"Kp": 54.0, "Kv": 11.0})
    signs = pd.symmetry["signs"]
    half = _continue(pd, [start.state], [11.0], signs, True)
    plain = _continue(pd, [start.state], [11.0], None, False)
    checked = _continue(pd, [start.state], [11.0], signs, False)
    assert half["n"] == plain["n"] == len(LINE_KV) and not half["failed"] and not plain["failed"]
    assert checked["n"] == 1 and not checked["failed"] and checked["symmetric"][0] == 1
    for j, kv in enumerate(LINE_KV):
        ref = robochaos.orbit(pd, {"Kp": 54.0, "Kv": kv})
        assert ref.ok and ref.symmetric
        for out, mult in (
            (half, np.linalg.eigvals(half["Phi"][j]) ** 2),
            (plain, np.linalg.eigvals(plain["Phi"][j])),
        ):
            np.testing.assert_allclose(out["state"][j], ref.state, atol=1e-8)
            np.testing.assert_allclose(np.sort(np.abs(mult))[::-1], ref.moduli, atol=1e-8)
            np.testing.assert_allclose(out["harmonics"][j], ref.harmonics, atol=1e-8)
            np.testing.assert_allclose(out["amplitude"][j], ref.amplitude, atol=1e-8)
    np.testing.assert_allclose(checked["state"][0], half["state"][0], atol=1e-8)
    dh = [np.sort(np.abs(np.linalg.eigvals(out[key][0]))) for out, key in ((checked, "DH"), (half, "Phi"))]
    np.testing.assert_allclose(dh[0], dh[1], atol=1e-8)  # the half-period map's multipliers, both ways


def test_the_continuation_predictor_saves_newton_iterations():
    """Newton from the polynomial through the last three orbits (quadratic) takes fewer iterations
    along a line than Newton from the nearest orbit, to the same orbits."""
    pd = robochaos.load("pd")
    history = [robochaos.orbit(pd, {"Kp": 54.0, "Kv": kv}, **TIGHT) for kv in (11.0, 12.0, 13.0)]
    predicted = _continue(pd, [h.state for h in history], [11.0, 12.0, 13.0], pd.symmetry["signs"], True)
    nearest, x = [], history[0].state
    for kv in LINE_KV:  # one row at a time: the nearest orbit alone, no extrapolation
        one = _continue(pd, [x], [kv + 1.0], pd.symmetry["signs"], True, [kv])
        nearest.append(int(one["iterations"][0]))
        x = one["state"][0]
        np.testing.assert_allclose(x, predicted["state"][len(nearest) - 1], atol=1e-8)
    assert predicted["n"] == len(LINE_KV)
    assert predicted["iterations"].sum() < sum(nearest)


def test_the_transient_accuracy_does_not_move_the_orbit():
    """The transient runs to transient_rtol (1e-6), not the shooting's 1e-10: far fewer steps, the
    same orbit and multipliers."""
    params = {"Kp": 54, "Kv": 4}
    quick = robochaos.orbit("pd", params)
    exact = robochaos.orbit("pd", params, transient_rtol=1e-10, transient_atol=1e-12)
    assert quick.ok and exact.ok and exact.nsteps > 2 * quick.nsteps
    np.testing.assert_allclose(quick.state, exact.state, atol=1e-9)
    np.testing.assert_allclose(quick.moduli, exact.moduli, atol=1e-9)


def test_newton_is_not_tried_from_a_start_too_far_from_an_orbit():
    """max_start_residual: a chaotic transient's end (PD at (54, 1)) is refused with a message
    saying so and no iteration; a settled one (54, 4) is tried and converges; 0 always tries."""
    far = robochaos.orbit("pd", {"Kp": 54, "Kv": 1}, max_start_residual=1e-3)
    assert far.status == "not_converged" and far.iterations == 0 and "not tried" in far.message
    assert robochaos.orbit("pd", {"Kp": 54, "Kv": 1}, max_iter=2).iterations > 0
    assert robochaos.orbit("pd", {"Kp": 54, "Kv": 4}, max_start_residual=1e-3).ok
    with pytest.raises(ParameterError, match="max_start_residual"):
        robochaos.orbit("pd", max_start_residual=-1)


def test_floquet_phases_continue_every_point_from_one_computed_before():
    """On a 3-d grid the phases and their lines reach every point once, each from its neighbour one
    step up the axis it is continued along, computed earlier; only the corner (every axis at its
    last value) starts from a transient."""
    sw = robochaos.api.sweep("pd", {"Kp": [40.0, 50.0], "Kv": [1.0, 2.0, 3.0], "Omega": [1.5, 2.0]}, method="floquet")
    shape, order = sw.grid.shape, {}
    for q, points in sw.phases(list(range(sw.grid.size))):
        for unit in sw.units(points, {i: {"i": i} for i in order}, q):
            assert unit["axis"] == sw.grid.names[q]
            for i in unit["indices"]:
                idx = np.unravel_index(i, shape)
                assert all(k == n - 1 for k, n in zip(idx[q + 1 :], shape[q + 1 :]))
                if idx[q] + 1 < shape[q]:
                    assert np.ravel_multi_index(idx[:q] + (idx[q] + 1,) + idx[q + 1 :], shape) in order
                else:
                    assert all(k == n - 1 for k, n in zip(idx, shape))
                order[i] = len(order)
    assert sorted(order) == list(range(sw.grid.size))
