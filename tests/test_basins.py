"""Basin images and their entropies (runtime/basins.py): the entropies and the uncertainty exponent
against closed forms, the unforced double well's image against an independent classification
(scipy's integrator), the forced double well's boundary smooth below Melnikov's threshold and
fractal above it, the files."""

import math

import numpy as np
import pytest
from conftest import system_file
from scipy.integrate import solve_ivp
from scipy.stats import binom

import robochaos
from robochaos.cli import main
from robochaos.runtime.basins import basin_entropy, uncertainty_exponent


def _h(p):
    p = np.asarray(p, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.nan_to_num(-p * np.log(p)) + np.nan_to_num(-(1 - p) * np.log(1 - p))


def test_one_basin_has_no_entropy_and_a_straight_boundary_the_entropy_of_its_share():
    assert basin_entropy(np.zeros((20, 20), int)) == (0.0, pytest.approx(math.nan, nan_ok=True), 16, 0)
    image = np.zeros((20, 20), int)
    image[:, 7:] = 1  # a vertical boundary through the second column of boxes: 2 of 5 columns are 0
    s_b, s_bb, boxes, boundary = basin_entropy(image, 5)
    assert (boxes, boundary) == (16, 4)
    assert s_bb == pytest.approx(float(_h(2 / 5)), rel=1e-12) and s_b == pytest.approx(s_bb / 4, rel=1e-12)
    line = np.zeros((40, 40), int)
    line[:, 7:] = 1  # boxes of 5: 8 of 64 cut; of 10: 4 of 16, twice the share: a curve's exponent 1
    assert uncertainty_exponent(line, 5) == pytest.approx(1.0, abs=1e-12)


def test_independent_random_labels_give_the_binomial_expectation():
    """Each start 0 or 1 with probability 1/2: a box's entropy is H(K / 25), K ~ Binomial(25, 1/2),
    so S_b's expectation is the sum over k of the binomial pmf times H(k / 25)."""
    rng = np.random.default_rng(7)
    image = rng.integers(0, 2, (500, 500))
    s_b, _, boxes, _ = basin_entropy(image, 5)
    k = np.arange(26)
    mean = float(np.sum(binom.pmf(k, 25, 0.5) * _h(k / 25)))
    sd = math.sqrt(float(np.sum(binom.pmf(k, 25, 0.5) * _h(k / 25) ** 2)) - mean**2)
    assert abs(s_b - mean) < 4 * sd / math.sqrt(boxes)


def test_the_double_well_s_basins_are_scipy_s(user_model, tmp_path):
    """Each start of a 16 x 16 slice of the unforced double well ends in the well scipy's
    integrator (an independent method) takes it to, bar starts undecided on the saddle's stable
    manifold; the boundary is that smooth manifold: S_bb below ln 2."""
    well = user_model("doublewell")
    res = robochaos.basins(well, None, ("x", -2.0, 2.0), ("v", -2.0, 2.0), resolution=16, max_samples=600)
    xs, vs = res.values
    X, V = np.meshgrid(xs, vs)  # rows: v, columns: x, as the image

    def every_start(t, y):  # all 256 starts as one system
        x, v = np.split(y, 2)
        return np.concatenate([v, -0.5 * v + x - x**3])

    sol = solve_ivp(every_start, (0, 100), np.concatenate([X.ravel(), V.ravel()]), rtol=1e-9, atol=1e-11)
    ends = sol.y[: X.size, -1].reshape(X.shape)
    wells = {a: round(att.state[0]) for a, att in enumerate(res.census.attractors)}
    assert sorted(wells.values()) == [-1, 1]
    decided = res.labels >= 0
    assert decided.mean() > 0.97
    assert np.all(np.vectorize(lambda a: wells.get(a, 0))(res.labels)[decided] == np.sign(ends)[decided])
    assert res.boundary_entropy < math.log(2) and res.fractal is None
    fig = res.plot(tmp_path / "b.png")
    (ax,) = fig.axes
    assert [t.get_text().split(" (")[0] for t in ax.get_legend().get_texts()] == ["#0 equilibrium", "#1 equilibrium"]
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("x", "v")
    path = tmp_path / "b.nc"
    res.to_xarray().to_netcdf(path, engine="scipy")  # the file `basins --out` writes draws the same
    again = robochaos.plot(path)
    assert [t.get_text() for t in again.axes[0].get_legend().get_texts()] == [
        t.get_text() for t in ax.get_legend().get_texts()
    ]


@pytest.mark.parametrize(
    ("omega", "gamma", "attractors", "fractal"), [(1.0, 0.05, 2, None), (1.0, 0.25, 2, True), (0.8, 0.35, 3, True)]
)
def test_the_forced_double_well_s_boundary_is_fractal_only_past_melnikov_s_threshold(
    user_model, omega, gamma, attractors, fractal
):
    """x'' + 0.25 x' - x + x^3 = gamma cos(omega t): the saddle's manifolds touch at gamma = 0.188
    (omega = 1) and 0.177 (omega = 0.8) by Melnikov's method (tests/systems/forcedwell.py). Below,
    the two wells' boundary is a smooth curve: the uncertainty exponent near 1. Above, it is
    fractal: with two attractors (S_bb can be at most ln 2) the exponent says so, far below 1; with
    a third, the large cross-well orbit, S_bb > ln 2 (Daza et al.'s criterion) says so too."""
    res = robochaos.basins(
        user_model("forcedwell"),
        {"gamma": gamma, "omega": omega},
        ("x", -2.0, 2.0),
        ("v", -2.0, 2.0),
        resolution=80,
    )
    assert len(res.census.attractors) == attractors and res.census.undecided == 0
    assert all(a.kind == "periodic" and a.period_multiple == 1 for a in res.census.attractors)
    assert res.fractal is fractal, (res.entropy, res.boundary_entropy, res.uncertainty_exponent)
    if fractal is None:
        assert res.uncertainty_exponent > 0.8
    elif attractors == 2:
        assert res.uncertainty_exponent < 0.2 and res.boundary_entropy <= math.log(2)
    else:
        assert res.boundary_entropy > math.log(2)


def test_the_command_writes_the_image_and_its_plot(tmp_path, capsys):
    out, png = tmp_path / "b.nc", tmp_path / "b.png"
    base = [
        "basins",
        "--system",
        str(system_file("doublewell")),
        "--resolution",
        "10",
        "--quiet",
        "--max-samples",
        "300",
    ]
    assert main([*base, "--slice", "x=-2:2", "--slice", "v=-2:2", "--out", str(out), "--plot", str(png)]) == 0
    text = capsys.readouterr().out
    assert "basin entropy S_b" in text and png.stat().st_size > 10_000
    xr = pytest.importorskip("xarray")
    with xr.open_dataset(out, engine="scipy") as ds:
        assert ds.basin.shape == (10, 10) and "attractor_0" in ds.basin.attrs["flag_meanings"]
        assert ds.attrs["boundary_basin_entropy"] == pytest.approx(float(text.split("S_bb ")[1].split()[0]), abs=1e-4)
    assert main([*base, "--slice", "x=-2:2"]) == 2
    assert "give two --slice" in capsys.readouterr().err
    assert main([*base, "--slice", "x=-2:2", "--slice", "x=-1:1"]) == 2
    assert "two different states" in capsys.readouterr().err
    assert main([*base, "--slice", "x=-2:2", "--slice", "y=-1:1"]) == 2
    assert "the slice names y, not a state of doublewell" in capsys.readouterr().err
