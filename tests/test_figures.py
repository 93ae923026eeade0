"""`robochaos figures --quick`: the Fig. 3/5 study writes its plots and a table that agrees with its runs."""

import csv
import json

import numpy as np
import pytest

import robochaos
from robochaos.cli import main
from robochaos.study import lyapunov_claims as figures


@pytest.fixture(scope="module")
def quick_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("out")
    assert main(["figures", "--out", str(out), "--quick", "--threads", "2"]) == 0
    return out


def test_plots_and_tables_are_written(quick_out):
    for name in ("fig3_pd_lyapunov.png", "fig5_model_lyapunov.png"):
        assert (quick_out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = list(csv.DictReader(open(quick_out / "lyapunov_claims.csv")))
    assert len(rows) == 2 * len(figures.OMEGAS) + 2 * len(figures.MISMATCHES)
    assert "Report on the paper's claims" in (quick_out / "report.md").read_text()


def test_maps_are_drawn_and_their_tables_follow_from_the_map_files(quick_out):
    """The agreement table and the observations are recomputed from the NetCDF files the job wrote."""
    xr = pytest.importorskip("xarray")
    from robochaos.study import maps

    for name in ("fig2_pd_maps.png", "fig4_model_maps.png"):
        assert (quick_out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = list(csv.DictReader(open(quick_out / "maps_agreement.csv")))
    assert len(rows) == len(maps.VARIANTS) * (len(maps.FIG2_OMEGAS) + len(maps.FIG4_ES))  # each slow flow
    with xr.open_dataset(quick_out / "maps_quick" / "fig2_pd.nc", engine="scipy") as ds:
        assert list(ds.Omega.values) == list(maps.FIG2_OMEGAS)
        for row, om in zip([r for r in rows if r["slow flow"] == "paper"], maps.FIG2_OMEGAS):
            sf = ds.sf_class.sel(Omega=om).values
            full = ds.full_class.sel(Omega=om).values
            assert int(row["slowflow_chaotic"]) == int((sf == 2).sum())
            assert int(row["full_chaotic"]) == int((full == 2).sum())
            assert int(row["both_chaotic"]) == int(((sf == 2) & (full == 2)).sum())
            assert int(row["points"]) == sf.size
    with xr.open_dataset(quick_out / "maps_quick" / "fig4_model_printed.nc", engine="scipy") as ds:
        for row, e in zip([r for r in rows if r["slow flow"] == "printed" and "model" in r["figure"]], maps.FIG4_ES):
            assert int(row["slowflow_chaotic"]) == int((ds.sf_class.sel(e=e).values == 2).sum())
        assert "model_slowflow_printed" in ds.attrs["kernels"]
    obs = list(csv.DictReader(open(quick_out / "paper_observations.csv")))
    assert {o["method"] for o in obs} == {
        "slow flow (paper variant)",
        "full equations",
        "slow flow (consistent variant)",
        "slow flow (printed recipe)",
    }
    assert all(o["reproduced"] in ("yes", "no") and o["evidence"] for o in obs)
    report = (quick_out / "report.md").read_text()
    assert "The paper's observations" in report and "Fig. 3 and Fig. 5" in report


def test_the_routes_to_chaos_follow_from_their_files(quick_out):
    """The report's bifurcation table is the branches' events file, and the Floquet table counts the
    Floquet map's classes."""
    import xarray as xr

    report = (quick_out / "report.md").read_text()
    for stem in ("route_pd_Kv", "route_model_e"):
        assert (quick_out / f"{stem}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        events = list(csv.DictReader(open(quick_out / f"{stem}_branches.events.csv")))
        assert events, stem
        for e in events:
            assert f"| {float(e[stem.rsplit('_', 1)[1]]):.6g} |" in report
    with xr.open_dataset(quick_out / "floquet_pd.nc", engine="scipy") as fl:
        stable = int((fl.fl_class.values == robochaos.FLOQUET_CLASSES.index("stable")).sum())
    assert f"| PD, Ω = 2 | {stable} |" in report
    assert (quick_out / "floquet_boundaries.png").exists()
    assert "Where the multiple-scales approximation holds" in report
    assert (quick_out / "validity_pd.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    folds = [r for r in csv.DictReader(open(quick_out / "frequency_response_full.events.csv")) if r["kind"] == "fold"]
    section = report[report.index("### A frequency response") :]
    assert folds and f"folds at Ω = {float(folds[0]['Omega']):.5g}" in section


def test_the_band_followed_to_lower_omega_is_read_from_the_zoom_maps(quick_out):
    """The 'moves to lower Kp' row counts the zoom windows' chaotic points (their NetCDF files), and
    the full equations find the band at both zoomed Omega, its mean Kp scaling as Omega^2: the same
    equations in (Kpn, Kvn), up to rounding, which can flip a point at the band's edge (1.2 % in
    the mean at Omega = 0.2 on the quick grid); the Omega between them are not run, and the
    band's row says they are the reference's by eq. 9."""
    import xarray as xr

    rows = list(csv.DictReader(open(quick_out / "paper_observations.csv")))
    (row,) = [r for r in rows if "lower Kp" in r["observation"] and r["method"] == "full equations"]
    means = []
    assert not list((quick_out / "maps_quick").glob("zoom_pd_omega0.5_*.nc"))
    (band,) = [r for r in rows if "chaos for low Kv" in r["observation"] and r["method"] == "full equations"]
    assert "Ω=0.5 " in band["evidence"] and "eq. 9: the Ω = 2 zoom's" in band["evidence"].split("Ω=0.5 ")[1]
    for om in (0.2, 2.0):
        with xr.open_dataset(quick_out / "maps_quick" / f"zoom_pd_omega{om:g}_paper.nc", engine="scipy") as ds:
            hit = ds.full_class.values == robochaos.CLASSES.index("chaotic")
            kp = np.broadcast_to(ds.Kp.values[:, None] if ds.full_class.dims[0] == "Kp" else ds.Kp.values, hit.shape)
            assert f"Ω={om:g}: {int(hit.sum())} chaotic" in row["evidence"]
            means.append(float(kp[hit].mean()))
    assert row["reproduced"] == "yes"
    np.testing.assert_allclose(means[0] / 0.01, means[-1], rtol=0.02)


def test_the_class_counts_follow_from_the_map_files_and_the_docs_table_is_compared(quick_out):
    """map_classes.csv counts the full equations' classes of the files the job wrote; docs/maps.md's
    table of them is read back (every map it names is one the job counts) and compared: equal to
    itself, and not to the quick grids' counts."""
    xr = pytest.importorskip("xarray")
    from robochaos.study import maps

    rows = [
        {k: v if k == "map" else int(v) for k, v in r.items()}
        for r in csv.DictReader(open(quick_out / "map_classes.csv"))
    ]
    with xr.open_dataset(quick_out / "maps_quick" / "fig4_model.nc", engine="scipy") as ds:
        cls = ds.full_class.values
        panel = ds.full_class.sel(e=-0.9).values
    whole = next(r for r in rows if r["map"] == "Fig. 4, model-based, all e")
    at = next(r for r in rows if r["map"] == "Fig. 4, e = -0.9")
    assert whole["points"] == cls.size and at["points"] == panel.size
    for k, name in enumerate(robochaos.CLASSES[1:], 1):
        assert whole[name] == int((cls == k).sum()) and at[name] == int((panel == k).sum())
    docs = maps.docs_counts()
    assert docs and {d["map"] for d in docs} <= {r["map"] for r in rows}
    assert maps.docs_differences(docs) == []
    assert maps.docs_differences(rows)  # the quick grids are not the default ones the docs count


def test_the_report_tables_fit_a_page(quick_out):
    """No table in report.md is wider than 11 columns or 200 characters a row (the full tables are the
    CSV files beside it)."""
    rows = [line for line in (quick_out / "report.md").read_text().splitlines() if line.startswith("|")]
    assert rows
    assert max(line.count("|") - 1 for line in rows) <= 11
    assert max(len(line) for line in rows) <= 200, max(rows, key=len)


def test_the_report_opens_with_a_summary_read_back_from_the_files(quick_out):
    """The summary comes before every section, and its verdicts and counts are the files' own."""
    from collections import Counter

    report = (quick_out / "report.md").read_text()
    assert report.index("## Summary") < report.index("## The chaos maps") < report.index("## The appendix audit")
    summary = report[report.index("## Summary") : report.index("## The chaos maps")]
    rows = list(csv.DictReader(open(quick_out / "paper_observations.csv")))
    for obs in {r["observation"] for r in rows}:
        mine = {r["method"]: r["reproduced"] for r in rows if r["observation"] == obs}
        line = next(l for l in summary.splitlines() if l.startswith(f"| {obs} |"))
        assert (
            line
            == f"| {obs} | "
            + " | ".join(
                mine.get(m, "–")
                for m in (
                    "full equations",
                    "slow flow (paper variant)",
                    "slow flow (consistent variant)",
                    "slow flow (printed recipe)",
                )
            )
            + " |"
        )
    audit = json.loads((quick_out / "audit.json").read_text())
    for verdict, n in Counter(v["verdict"] for v in audit["verdicts_model"]).items():
        assert f"{n} {verdict}" in summary
    held = sum(r["holds"] == "yes" for r in csv.DictReader(open(quick_out / "lyapunov_claims.csv")))
    assert f"{held} of " in summary and "Kv = 0 it is undamped" in summary


def _png_dpi(path) -> float:
    """The resolution a PNG declares (its pHYs chunk, pixels per metre), in dots per inch."""
    data = path.read_bytes()
    i = data.index(b"pHYs")
    return int.from_bytes(data[i + 4 : i + 8], "big") * 0.0254


def test_a_study_figure_is_a_300_dpi_png_with_a_pdf_beside_it_and_a_draft_in_the_quick_job(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from robochaos.study import plotting

    fig, ax = plt.subplots(figsize=(2, 1.5))
    ax.plot([0, 1], [1, 0])
    plotting.save(fig, tmp_path / "print.png")
    with plotting.drafts():
        plotting.save(fig, tmp_path / "draft.png")
    plt.close(fig)
    assert _png_dpi(tmp_path / "print.png") == pytest.approx(plotting.DPI, abs=0.5)
    assert (tmp_path / "print.pdf").read_bytes()[:5] == b"%PDF-"
    assert _png_dpi(tmp_path / "draft.png") == pytest.approx(plotting.DRAFT_DPI, abs=0.5)
    assert not (tmp_path / "draft.pdf").exists()


def test_every_study_figure_is_saved_by_the_study_s_save(quick_out):
    """Each figure of the quick job went through plotting.save (a draft there; print quality in the
    main job, the test above)."""
    from robochaos.study import plotting

    for stem in (
        "fig2_pd_maps",
        "fig4_model_maps",
        "fig3_pd_lyapunov",
        "fig5_model_lyapunov",
        "floquet_boundaries",
        "validity_pd",
        "validity_pd_kp",
        "frequency_response",
        "zoom_pd",
    ):
        assert _png_dpi(quick_out / f"{stem}.png") == pytest.approx(plotting.DRAFT_DPI, abs=0.5), stem
        assert not (quick_out / f"{stem}.pdf").exists(), stem


def test_the_exponent_scale_is_centred_at_zero_and_clipped_at_the_chaotic_range():
    """A stable exponent of -3.3 beside a chaotic 0.25 must not wash the chaos out (the old scale,
    +-max|lambda|, put 0.25 at 0.54 of the colour range): 0.25 is the full red, -3.3 saturates blue."""
    from robochaos.study import plotting

    norm = plotting.lambda_norm([-3.3, -0.5, 0.0, 0.1, 0.25, np.nan])
    assert float(norm(0.25)) == pytest.approx(1.0) and float(norm(0.0)) == pytest.approx(0.5)
    assert float(norm(-3.3)) < 0.0 and float(norm(0.1)) == pytest.approx(0.7)
    quiet = plotting.lambda_norm([-2.0, -0.1])  # nothing chaotic: the scale stays readable
    assert float(quiet(plotting.LAMBDA_MIN_SCALE)) == pytest.approx(1.0)


def test_table_verdicts_follow_from_the_recorded_runs(quick_out):
    data = json.loads((quick_out / "lyapunov_claims.json").read_text())
    assert data["meta"]["settings"]["t_end"] == figures.QUICK["t_end"] and data["meta"]["numpy"]
    by_key = {}
    for run in data["runs"]:
        c, r = run["case"], run["result"]
        lam, err = r["exponents"][0], r["stderr"][0]
        ending = r["equilibrium"] or r["end_orbit"]  # what the run ends on (docs/runtime.md, rules 2 and 3)
        expected = (
            ("stable" if ending["taken"] else "transient_chaos")
            if ending and ending["stable"]
            else "unstable_equilibrium"
            if ending
            else "chaotic"
            if lam > 3 * err and r["largest_last_block"] > 0
            else "transient_chaos"
            if r["settling_time"] is not None
            else "stable"
            if lam + 3 * err < 0 and r["largest_last_block"] < 0
            else "quasiperiodic"  # a forced run: lambda1 and the time direction are two zeros
            if abs(lam) <= 3 * err and r["returns_after"] is None
            else "marginal"
        )
        by_key.setdefault((c["controller"], c["Kv"], c["Omega"], c["e"]), {})[c["start"]] = expected
        assert sum(r["exponents"]) == pytest.approx(r["divergence_mean"], rel=5e-3, abs=1e-3)
    for row in data["table"]:
        verdicts = by_key[(row["controller"], row["Kv"], row["Omega"], row["e"])]
        assert {k: row[f"verdict_{k}"] for k in verdicts} == verdicts
        found = set(verdicts.values())
        assert row["holds"] == (
            "yes" if found == {row["claim"]} else "no" if row["claim"] not in found else "depends on start"
        )


def test_random_starts_are_seeded():
    a, b = figures.random_starts(3), figures.random_starts(3)
    assert all(np.array_equal(a[k], b[k]) for k in a)
    assert np.all(np.abs(a["random1"]) <= [np.pi / 2, np.pi / 4, np.pi / 2, np.pi / 4])


def test_same_numbers_whatever_the_thread_count():
    todo = [c for c in figures.cases(1) if c.Omega == 2.0][:4]
    settings = dict(t_end=300.0, transient=50.0)
    one = figures.run_cases(todo, settings, 1, workers=1)
    two = figures.run_cases(todo, settings, 1, workers=2)
    assert [r.exponents for r in one] == [r.exponents for r in two]


def test_the_censuses_of_the_chaotic_points_are_written_and_reported(quick_out):
    """Each census file's starts end somewhere accounted for, and the report's table is the file's."""
    xr = pytest.importorskip("xarray")
    from robochaos.study import censuses

    report = (quick_out / "report.md").read_text()
    assert "## Every attractor at the chaotic points" in report
    for controller, _, _ in censuses.POINTS:
        with xr.open_dataset(quick_out / f"census_{controller}.nc", engine="scipy") as ds:
            n = ds.sizes["start"]
            assert n == censuses.SETTINGS["quick"]["starts"] + 2  # rest, the desired motion, the random ones
            ended = ds.ends_on.values
            assert int((ended >= 0).sum()) + int((ds.fate.values == 2).sum()) + int((ds.fate.values == 1).sum()) == n
            for a in range(ds.sizes["attractor"]):
                assert f"{float(ds.fraction.values[a]):.3f} ±" in report
                assert int((ended == a).sum()) == round(float(ds.fraction.values[a]) * n)
    controller, name, values, _ = censuses.CASCADE
    with xr.open_dataset(quick_out / f"cascade_{controller}_{name}.nc", engine="scipy") as ds:
        assert ds.sizes["value"] == int(values["quick"].split(":")[2]) and ds.attrs["parameter"] == name
        for v, row in zip(ds.value.values, ds.fraction.values):  # each value's row in the report
            assert f"| {v:.4g} | " in report and abs(np.nansum(row) - 1) < 1e-12


def test_the_basin_images_and_the_attractor_maps_are_the_report_s(quick_out):
    """Each census point's basin image (its entropy as the report gives it) and each chaotic
    panel's attractor map (the report's counts read from the file)."""
    xr = pytest.importorskip("xarray")
    from robochaos.study import censuses

    report = (quick_out / "report.md").read_text()
    side = censuses.BASINS["quick"]["resolution"]
    for controller, _, _ in censuses.POINTS:
        assert (quick_out / f"basins_{controller}.png").stat().st_size > 10_000
        with xr.open_dataset(quick_out / f"basins_{controller}.nc", engine="scipy") as ds:
            assert ds.basin.shape == (side, side)
            assert f"basin entropy S_b {ds.attrs['basin_entropy']:.3f}" in report
    assert len(censuses.PANELS) == 10  # every panel of Fig. 2 and 4
    for key, _, _, title, chaotic in censuses.PANELS:
        kp, kv = censuses.PANEL_GRID["quick"][chaotic]
        with xr.open_dataset(quick_out / "maps" / f"attractors_{key}.nc", engine="scipy") as ds:
            n, multi = ds.at_attractors.size, int((ds.at_attractors.values > 1).sum())
            assert ds.Kp.values.min() > 0 and ds.Kv.values.min() > 0  # outside the premise: left out
        assert f"| {title} | {kp}, {kv} | {n} | {multi} | " in report


def test_the_census_summary_counts_starts_that_settled_on_no_attractor():
    """The report's sentence on a census: starts on a neutral orbit (the PD robot at Kp = 0) are
    said to be so, not counted as having settled without wandering."""
    from robochaos.study import censuses

    res = robochaos.attractors("pd", {"Kp": 0.0, "Kv": 10.0, "Omega": 2.0}, starts=4)
    text = censuses.summary(res, 2 * 3.141592653589793)
    assert f"; {len(res.starts)} neutral." in text and "settled without wandering" not in text


def test_the_curves_agreement_measures_are_plane_geometry():
    """study/routes.py's measures of the curves on the Floquet map, on an elliptic arch
    (Kp, Kv) = (50 + 10 cos t, 2 sin t): under it where Kv < 2 sqrt(1 - ((Kp - 50) / 10)^2), and
    distances in grid steps of (2, 1)."""
    from robochaos.study.routes import grid_distance, under

    t = np.linspace(0, np.pi, 2001)
    arch = robochaos.Curve("arch", "pitchfork", "Kp", "Kv", {}, 1, ("x",), {})
    arch.values, arch.free_values = list(50 + 10 * np.cos(t)), list(2 * np.sin(t))
    points = [(50, 1.0), (50, 3.0), (55, 1.70), (55, 1.76), (65, 0.5), (41, 0.1)]
    assert under(points, arch).tolist() == [True, False, True, False, False, True]
    d = grid_distance([(50, 3.0), (62, 0.0), (50, 1.0)], [arch], np.array([2.0, 1.0]))
    np.testing.assert_allclose(d, [1.0, 1.0, 1.0], atol=1e-5)
