"""Attractors continued along a parameter (runtime/attractor_sweep.py): the hardening Duffing
oscillator's two responses followed across its hysteresis band, each identity's amplitude the
harmonic balance's branch, born and lost at its folds; the command's files."""

import numpy as np
import pytest
from conftest import system_file

import robochaos
from robochaos.cli import main
from robochaos.runtime.model import ParameterError

MU, F = 0.05, 0.3  # x'' + 0.1 x' + x + x^3 = 0.3 cos(Omega t)


def _amplitudes(omega):
    """The first-order harmonic balance's response amplitudes (Nayfeh and Mook 4.1), largest first:
    one outside the band, the upper, middle (unstable) and lower branch inside it."""
    z = np.roots([9 / 16, 1.5 * (1 - omega**2), (1 - omega**2) ** 2 + (2 * MU * omega) ** 2, -(F**2)])
    return sorted((float(np.sqrt(r.real)) for r in z if abs(r.imag) < 1e-9 and r.real > 0), reverse=True)


def test_the_duffing_oscillator_s_two_responses_are_followed_across_the_band(user_model):
    """Up in Omega from 1: the resonant response (identity 0) grows until the upper fold (about
    1.75, harmonic balance) and is lost past it; the small response (identity 1) is born at the
    lower fold (about 1.35) and goes on. Each identity's largest |x| is its harmonic-balance branch
    to 3 % (the first harmonic alone), and the basin fractions of the random starts add up to 1."""
    along = robochaos.attractors_along(
        user_model("duffing"), "Omega", "1.0:2.0:11", {"mu": MU, "F": F}, starts=30, box={"x": (-3, 3), "v": (-3, 3)}
    )
    ds = along.to_xarray()
    assert ds.sizes["identity"] == 2
    present = ds.present.values.astype(bool)
    omegas = ds.value.values
    assert present[:, 0].tolist() == [w < 1.75 for w in omegas]
    assert present[:, 1].tolist() == [w > 1.35 for w in omegas]
    for v, (res, ids) in enumerate(zip(along.censuses, along.ids)):
        hb = _amplitudes(omegas[v])
        for att, i in zip(res.attractors, ids):
            assert att.kind == "periodic" and att.period_multiple == 1
            want = hb[0] if i == 0 else hb[-1]
            assert att.tracking_error["x"] == pytest.approx(want, rel=0.03), (omegas[v], i)
    np.testing.assert_allclose(np.nansum(ds.fraction.values, axis=1), 1.0)


def test_the_command_sweeps_one_parameter_and_draws_it(tmp_path, capsys):
    out, png = tmp_path / "along.nc", tmp_path / "along.png"
    base = ["attractors", "--system", str(system_file("duffing")), "--param", "mu=0.05", "--param", "F=0.3"]
    base += ["--box", "x=-3:3", "--box", "v=-3:3", "--starts", "12"]
    assert main([*base, "--param", "Omega=1.8:1.2:3", "--out", str(out), "--plot", str(png)]) == 0
    text = capsys.readouterr().out
    assert text.splitlines()[1].startswith("  Omega = 1.8:") and png.stat().st_size > 10_000
    xr = pytest.importorskip("xarray")
    with xr.open_dataset(out, engine="scipy") as ds:
        assert ds.value.values.tolist() == [1.8, 1.5, 1.2] and ds.attrs["parameter"] == "Omega"
    assert main([*base, "--param", "Omega=1:2:3", "--param", "alpha=0.5:1:3"]) == 2
    assert "give one parameter as FROM:TO:COUNT" in capsys.readouterr().err
    assert main([*base, "--param", "Omega=1.5", "--plot", str(png)]) == 2
    assert "--plot draws attractors along a parameter" in capsys.readouterr().err


def test_the_attractors_are_drawn_over_the_stroboscopic_diagram(user_model, tmp_path):
    """The plot's top panel holds the diagram's samples of every value (one start) beneath the
    identities' section points; a diagram over another parameter is refused."""
    duffing, fixed = user_model("duffing"), {"mu": MU, "F": F}
    along = robochaos.attractors_along(duffing, "Omega", "1.2:1.8:3", fixed, starts=4, box={"x": (-3, 3)})
    diagram = robochaos.bifurcation_diagram(duffing, "Omega", "1.2:1.8:12", fixed)
    fig = along.plot(tmp_path / "a.png", diagram=diagram)
    top, bottom = fig.axes
    grey = top.lines[0]
    assert len(grey.get_xdata()) == 12 * diagram.sizes["period"]
    assert [t.get_text() for t in top.get_legend().get_texts()] == ["stroboscopic diagram (rest)"]
    assert bottom.get_ylabel() == "basin fraction" and len(bottom.lines) == along.identities
    other = robochaos.bifurcation_diagram(duffing, "F", "0.2:0.3:2", {"mu": MU, "Omega": 1.5})
    with pytest.raises(ParameterError, match="not Omega"):
        along.plot(tmp_path / "b.png", diagram=other)
    nc = tmp_path / "along.nc"
    along.to_xarray().to_netcdf(nc, engine="scipy")  # the file `attractors --out` writes draws the same
    again = robochaos.plot(nc, diagram=diagram)
    assert len(again.axes[0].lines) == len(top.lines) and len(again.axes[1].lines) == along.identities
    drawn = [np.sort(ln.get_ydata()) for ln in again.axes[0].lines[1:]]
    assert all(np.array_equal(a, np.sort(b.get_ydata())) for a, b in zip(drawn, top.lines[1:]))
