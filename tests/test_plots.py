"""A picture of every result (runtime/plots/, `robochaos plot`, `robochaos.plot`): read back from
the Figure objects (axes labels with the file's units, legend entries with the classes' counts,
colour bars only for numbers) and the rendered images' sizes, not pixels; and the results'
Datasets (`to_xarray`) against the objects they come from."""

from __future__ import annotations

import math

import numpy as np
import pytest

import robochaos
from robochaos.base.errors import RobochaosError
from robochaos.cli import main
from robochaos.runtime.plots import style


def _legend(ax) -> list[str]:
    legend = ax.get_legend()
    return [] if legend is None else [t.get_text() for t in legend.get_texts()]


def _png_size(path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


@pytest.fixture(scope="module")
def small_map(tmp_path_factory):
    out = tmp_path_factory.mktemp("map") / "m.nc"
    code = main(["map", "--axis", "Kp=40:60:3", "--axis", "Kv=0.5:4:2", "--method", "both", "--t-end", "250",
                 "--out", str(out), "--quiet"])  # fmt: skip
    assert code == 0
    return out


def test_a_map_draws_classes_in_a_legend_and_exponents_on_a_colour_bar(small_map):
    ds = robochaos.result_dataset(small_map)
    fig = robochaos.plot(ds)
    panels = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
    bars = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
    assert (
        len(panels) == 4 and len(bars) == 2
    )  # sf_class, full_class, sf_lambda1, full_lambda1: bars for the two numbers
    assert {ax.get_xlabel() for ax in panels} == {"Kp [N m/rad]"} and {ax.get_ylabel() for ax in panels} == {
        "Kv [N m s/rad]"
    }
    assert {ax.get_ylabel() for ax in bars} == {"sf_lambda1 [1/tau]", "full_lambda1 [1/tau]"}
    names = robochaos.CLASSES
    for ax, var in zip(panels[:2], ("sf_class", "full_class")):
        values = ds[var].values.ravel()
        expected = [f"{names[k]} ({int((values == k).sum())})" for k in range(len(names)) if (values == k).any()]
        assert _legend(ax) == expected  # every class present, counted, and only those
        assert sum(int(t.rsplit("(", 1)[1][:-1]) for t in _legend(ax)) == 6


def test_plot_command_writes_the_image_and_refuses_options_that_do_not_apply(small_map, tmp_path, capsys):
    png = tmp_path / "map.png"
    assert main(["plot", str(small_map), "--out", str(png), "--var", "full_class"]) == 0
    one = robochaos.plot(small_map, variables=["full_class"])  # the figure the command rendered
    assert len(one.axes) == 1 and _png_size(png) == tuple(round(v * style.DPI) for v in one.get_size_inches())
    assert main(["plot", str(small_map), "--phase", "theta1", "theta2"]) == 2
    assert (
        "holds a map: phase do not apply to it (a map takes variables, select, state, branches)"
        in capsys.readouterr().err
    )
    assert main(["plot", str(small_map), "--var", "nonsense", "--out", str(png)]) == 2
    assert "nonsense not in the map; its variables: " in capsys.readouterr().err
    bad = tmp_path / "x.nc"
    bad.write_text("not netcdf")
    assert main(["plot", str(bad)]) == 2 and "not a NetCDF file robochaos wrote" in capsys.readouterr().err
    assert main(["plot", str(small_map), "--out", str(tmp_path / "m.docx")]) == 2
    assert "is not one matplotlib writes" in capsys.readouterr().err


def test_a_trajectory_file_holds_the_run_and_its_section_and_draws_them(tmp_path):
    nc, png = tmp_path / "t.nc", tmp_path / "t.png"
    args = ["trajectory", "--Kp", "54", "--Kv", "1", "--t-end", "60", "--transient", "20", "--samples", "601"]
    assert main([*args, "--section-periods", "30", "--out", str(nc), "--plot", str(png)]) == 0
    ds = robochaos.result_dataset(nc)
    run = robochaos.trajectory("pd", np.linspace(0, 60, 601), {"Kp": 54, "Kv": 1})
    np.testing.assert_array_equal(ds.theta2.values, run.y[:, 1])
    assert ds.theta1.attrs["units"] == "rad" and ds.sizes["section_time"] == 30
    T = 2 * math.pi
    assert ds.section_time.values[0] == pytest.approx(T * math.ceil(20 / T)) and np.all(np.diff(ds.section_time) > 0)
    fig = robochaos.plot(ds)
    labels = [ax.get_ylabel() for ax in fig.axes]
    assert labels[:4] == ["theta1 [rad]", "theta2 [rad]", "dtheta1 [rad]", "dtheta2 [rad]"]
    assert fig.axes[-1].get_title().endswith("(30 points)")
    assert _png_size(png) == tuple(round(v * style.DPI) for v in fig.get_size_inches())  # the --plot one, rendered


def test_the_section_is_the_run_once_per_period():
    """poincare_section against plain samples of one run at the same multiples of T (at a stable
    point: the two runs' steps differ, which chaos would amplify)."""
    T = 2 * math.pi
    sec = robochaos.poincare_section("pd", {"Kp": 54, "Kv": 4}, periods=12, transient=3 * T)
    run = robochaos.trajectory("pd", T * np.arange(0, 15), {"Kp": 54, "Kv": 4})
    np.testing.assert_allclose(sec.t, run.t[3:])
    np.testing.assert_allclose(sec.y, run.y[3:], rtol=1e-6, atol=1e-6)
    with pytest.raises(RobochaosError, match="need periods >= 1"):
        robochaos.poincare_section("pd", periods=0)


def test_an_orbit_file_holds_its_multipliers_and_path(tmp_path):
    nc = tmp_path / "o.nc"
    assert main(["orbit", "--Kp", "54", "--Kv", "4", "--out", str(nc)]) == 0
    ds = robochaos.result_dataset(nc)
    orb = robochaos.orbit("pd", {"Kp": 54, "Kv": 4})
    np.testing.assert_allclose(
        ds.multipliers.values[:, 0] + 1j * ds.multipliers.values[:, 1], orb.multipliers, rtol=1e-9
    )
    path = np.column_stack([ds[f"path_{s}"].values for s in ("theta1", "theta2", "dtheta1", "dtheta2")])
    np.testing.assert_allclose(path[0], orb.state, atol=1e-12)
    np.testing.assert_allclose(path[-1], orb.state, atol=1e-6)  # closed after one period
    fig = robochaos.plot(ds)
    assert _legend(fig.axes[1]) == ["multipliers"] and fig.axes[1].get_xlabel() == "Re μ"
    assert fig.axes[0].get_xlabel() == "theta1 [rad]"


def test_a_continuation_file_draws_its_branches_and_events(tmp_path, capsys):
    nc = tmp_path / "c.nc"
    branches = robochaos.continuation("pd", "Kv", (3.0, 2.4), {"Kp": 54}, out=nc, progress=True)
    lines = [ln for ln in capsys.readouterr().err.splitlines() if "continuation of pd in Kv: branch" in ln]
    assert len(lines) == len(branches) and all(f"branch {k} " in ln for k, ln in enumerate(lines))  # one as each ends
    ds = robochaos.result_dataset(nc)
    fig = robochaos.plot(ds)
    top, bottom = fig.axes
    events = {e.kind for b in branches for e in b.events}
    entries = _legend(top)
    assert [t for t in entries if t.startswith("branch ")] == [
        f"branch {k}: period {b.period_multiple}" for k, b in enumerate(branches)
    ]
    names = {"pitchfork": "symmetry-breaking pitchfork (BP)", "period_doubling": "period doubling (PD)"}
    assert {t for t in entries if not t.startswith("branch ")} == {names[k] for k in events}
    assert top.get_ylabel() == "max |θ1| over the orbit [rad]" and bottom.get_yscale() == "log"
    assert bottom.get_xlabel() == "Kv [N m s/rad]"
    for e, b in ((e, i) for i, br in enumerate(branches) for e in br.events):  # the files' events where found
        j = list(ds.event_value.values).index(e.value)
        assert int(ds.event_branch[j]) == b and ds.event_state_theta1.values[j] == e.state[0]
    with pytest.raises(RobochaosError, match="state 'nope' is not in the file"):
        robochaos.plot(ds, state="nope")
    mine = branches.to_xarray()  # the returned Branches hold what the file holds
    assert set(mine.data_vars) == set(ds.data_vars)
    for v in ds.data_vars:
        np.testing.assert_array_equal(mine[v].values, ds[v].values)
    one = branches[1].to_xarray()
    np.testing.assert_array_equal(one.Kv.values, branches[1].values)
    assert robochaos.plot(branches).axes[0].get_ylabel() == top.get_ylabel()


def test_a_spectrum_as_a_dataset():
    res = robochaos.lyapunov("pd", {"Kp": 54, "Kv": 4}, t_end=400.0)
    ds = res.to_xarray()
    np.testing.assert_array_equal(ds.exponents.values, res.exponents)
    np.testing.assert_array_equal(ds.blocks.values, res.blocks)
    assert ds.attrs["verdict"] == res.verdict and ds.sizes["exponent"] == 4


def test_a_slow_flows_continuation_draws_its_mode_amplitude():
    """Duffing's primary resonance (examples/duffing.py): the slow flow's a1 = |x1 + i y1| (eq.
    26's a_k, half the swing of x) is bounded by F / (4 mu w0), reached at the peak where the
    response's two branches meet (a1^2 mu^2 <= (F / (4 w0))^2 on every fixed point); the plot
    draws a1, not max |x1| (which the Cartesian frame's phase makes small)."""
    F, mu, w0 = 0.1, 0.05, 1.0
    branches = robochaos.continuation("examples/duffing.py", "Omega", (0.9, 1.5), {"F": F}, kind="fixed_point")
    ds = branches.to_xarray()
    a1 = ds.mode_amplitude_a1.values
    np.testing.assert_allclose(a1, np.hypot(ds.state_x1.values, ds.state_y1.values), rtol=1e-15)
    bound = F / (4 * mu * w0)
    assert a1.max() <= bound * (1 + 1e-9) and a1.max() > 0.995 * bound
    assert {e.kind for e in branches[0].events} == {"fold"}
    top = robochaos.plot(branches).axes[0]
    assert top.get_ylabel() == "a1 = |x1 + i y1|"
    folds = [ln for ln in top.get_lines() if ln.get_marker() == "o"]
    heights = sorted(float(ln.get_ydata()[0]) for ln in folds)
    expected = sorted(float(np.hypot(e.state[0], e.state[1])) for e in branches[0].events)
    np.testing.assert_allclose(heights, expected, rtol=1e-12)  # each fold drawn at its own state's a1


def test_curves_draw_from_their_dataset_as_from_the_objects():
    """The pitchfork's curve in (Kp, Kv): `Curves.to_xarray()` and a single Curve's hold the
    points; the file's picture and `draw_curves` on the objects draw the same line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    branches = robochaos.continuation("pd", "Kv", (2.8, 2.5), {"Kp": 54}, start=[0.1, 0, 0, 0], max_branches=1)
    curves = robochaos.bifurcation_curves("pd", branches, "Kp", (53.0, 55.0), kinds=["pitchfork"], free_span=(2.5, 2.8))
    ds = curves.to_xarray()
    np.testing.assert_array_equal(ds.Kp.values[ds.curve.values == 0], curves[0].values)
    np.testing.assert_array_equal(curves[0].to_xarray().Kv.values, curves[0].free_values)
    fig = robochaos.plot(ds)
    (ax,) = fig.axes
    assert _legend(ax) == ["symmetry-breaking pitchfork (BP), period 1"]
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("Kp [N m/rad]", "Kv [N m s/rad]")
    _, theirs = plt.subplots()
    robochaos.draw_curves(theirs, curves)
    np.testing.assert_array_equal(ax.lines[0].get_ydata(), theirs.lines[0].get_ydata())
    plt.close("all")
