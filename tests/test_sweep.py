"""Chaos-map sweeps: grids, per-point verdicts checked against eigenvalues and direct runs, thread
count independence, resume after Ctrl-C and kill -9, and the files a researcher opens."""

import csv
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import robochaos
from robochaos.cli import main
from robochaos.runtime import methods
from robochaos.runtime import sweep as sw
from robochaos.runtime.backends import Threads
from robochaos.runtime.grid import MAX_POINTS, GridError, parse_axis
from robochaos.runtime.journal import JournalError, journal_path
from robochaos.runtime.lyapunov import lyapunov_spectrum
from robochaos.runtime.stability import fixed_points

SHORT = dict(t_end=260.0, transient=60.0)


def small_sweep(method="both", kp=(0.0, 30.0, 54.0), kv=(0.5, 1.0, 6.0), omega=(2.0,)):
    return robochaos.sweep("pd", {"Omega": omega, "Kp": kp, "Kv": kv}, method=method, variant="paper", **SHORT)


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    job = small_sweep()
    out = tmp_path_factory.mktemp("map") / "pd.nc"
    return job, out, sw.run(job, out, backend=Threads(2), progress=False)


@pytest.mark.parametrize(
    "text, values",
    [
        ("0:100:5", (0, 25, 50, 75, 100)),
        ("2", (2,)),
        ("0.2,0.5,1", (0.2, 0.5, 1)),
        ("3:3:1", (3,)),
        ("-0.9:-0.1:5", (-0.9, -0.7, -0.5, -0.3, -0.1)),
        ("-0.9,-0.3", (-0.9, -0.3)),
    ],
)
def test_axes_parse(text, values):
    assert parse_axis(text, "Kp") == pytest.approx(values)


@pytest.mark.parametrize(
    "text, message",
    [
        ("0:100", "start:stop:count"),
        ("0:100:-3", "at least 1, got -3"),
        ("10:0:5", "start 10 is greater than stop 0"),
        ("0:100:2.5", "whole number, got '2.5'"),
        ("a,b", "not a number"),
        ("1,1", "repeat"),
        ("0:1:1", "start == stop"),
        ("nan", "finite"),
        (f"0:1:{MAX_POINTS + 1}", "more than a map may have"),
    ],
)
def test_malformed_axes_are_refused_by_name(text, message):
    with pytest.raises(GridError, match=message) as info:
        parse_axis(text, "Kp")
    assert "axis Kp" in str(info.value)


@pytest.mark.parametrize(
    "axes, params, message",
    [
        ({"Omega": (0.0,)}, {}, "Omega: 0 is outside its bound, Omega > 0"),
        ({"m1": (1.0, -2.0)}, {}, "m1: -2 is outside its bound, m1 > 0 (a mass, length or inertia must be positive)"),
        ({"e": (0.3,)}, {}, "e is not a parameter of `pd`"),
        ({"Kpn": (1.0, 2.0)}, {}, "Kpn is a derived constant of `pd`"),
        ({"Kp": (1.0,)}, {"mass": 3.0}, "fixed value mass is not a parameter"),
        ({"Kp": (1.0,)}, {"Omega": -1.0}, "fixed value Omega: -1 is outside its bound"),
        ({"Kp": (1.0,)}, {"Kp": 2.0}, "both an axis and a fixed value"),
        ({n: (1.0,) for n in ("Kp", "Kv", "Omega", "Af1", "Af2")}, {}, "1 to 4 axes, got 5"),
        ({}, {}, "1 to 4 axes, got 0"),
        ({"Kp": tuple(range(1000)), "Kv": tuple(range(1000))}, {}, "1,000,000 points"),
    ],
)
def test_grids_the_system_cannot_take_are_refused(axes, params, message):
    with pytest.raises(GridError) as info:
        robochaos.sweep("pd", axes, params, method="full")
    assert message in str(info.value)


def test_each_verdict_follows_from_an_independent_check(ran):
    """RH-stable points: the recorded fixed point is a zero whose eigenvalues all have negative real
    parts; Lyapunov points: the exponent equals a direct run and the class follows its threshold."""
    job, _, ds = ran
    d = {k: ds[k].values for k in ds.data_vars}
    c_stable = methods.CLASSES.index("stable_routh_hurwitz")
    checked = set()
    for i in range(job.grid.size):
        idx = np.unravel_index(i, job.grid.shape)
        p = job.grid.params(i)
        cls = d["sf_class"][idx]
        if cls == c_stable:
            y = ds.sf_fp.sel(sf_state=list(job.slow.state_labels)).values[idx]
            c = job.slow.constants(p)
            assert np.abs(job.slow.kernels.rhs(0.0, y, c)).max() < 1e-8
            assert np.linalg.eigvals(job.slow.kernels.jacobian(0.0, y, c)).real.max() < 0
            assert d["sf_n_stable"][idx] >= 1 and np.isnan(d["sf_lambda1"][idx])
            checked.add("rh")
        elif d["sf_status"][idx] == 0:
            direct = lyapunov_spectrum(job.slow, p, "small", exponents=1, **{**sw.MAP_DEFAULTS, **SHORT})
            assert d["sf_lambda1"][idx] == direct.exponents[0]
            assert methods.CLASSES[cls] == {"stable": "stable_lyapunov"}.get(direct.verdict, direct.verdict)
            fps = fixed_points(job.slow, p, starts=methods.FP_STARTS, seed=methods.FP_SEED)
            assert not fps or fps[0].routh_hurwitz.verdict != "asymptotically stable"
            checked.add("lyapunov")
        full = lyapunov_spectrum(job.full, p, "rest", exponents=1, **{**sw.MAP_DEFAULTS, **SHORT})
        assert d["full_lambda1"][idx] == full.exponents[0]
        assert ds.full_track.sel(error="theta1").values[idx] == full.tracking_error["theta1"]
    assert checked == {"rh", "lyapunov"}


def test_a_bad_point_is_a_status_with_a_reason_not_a_stop(ran):
    """Kp = 0 gives a zero natural frequency: the slow flow fails there, every other point is computed."""
    job, _, ds = ran
    sf = ds.sf_status.sel(Omega=2.0)
    kp0 = ds.Kp.values == 0.0
    assert (sf.values[kp0] == methods.STATUSES.index("failed")).all()
    reasons = json.loads(ds.sf_reason.attrs["reasons"])
    assert "natural frequency" in reasons[ds.sf_reason.sel(Omega=2.0, Kp=0.0).values[0]]
    assert (sf.values[~kp0] == 0).all() and (ds.full_status.values == 0).all()


def test_same_numbers_whatever_the_thread_count(ran, tmp_path):
    job, _, ds = ran
    one = sw.run(small_sweep(), tmp_path / "one.nc", backend=Threads(1), progress=False)
    for k in ds.data_vars:
        assert np.array_equal(ds[k].values, one[k].values, equal_nan=True), k


def test_files_open_in_xarray_and_agree_with_the_csv_and_the_returned_dataset(ran):
    xr = pytest.importorskip("xarray")
    job, out, returned = ran
    with xr.open_dataset(out, engine="scipy") as ds:
        grid = {d: ds.sizes[d] for d in robochaos.keys.grid_dims(ds)}
        assert grid == dict(zip(job.grid.names, job.grid.shape)) == {"Omega": 1, "Kp": 3, "Kv": 3}
        assert ds.sf_fp.dims == ("Omega", "Kp", "Kv", "sf_state") and ds.full_track.dims[-1] == "error"
        at = ds.sel(Omega=2.0, Kp=54.0, Kv=1.0)
        vector = {
            f.name: float(at[f.vector].sel(dict(zip(robochaos.keys.VECTORS[f.vector][0], f.at))))
            for f in job.fields
            if f.vector
        }
        assert list(ds.Kp.values) == list(job.grid.values("Kp"))
        assert json.loads(ds.attrs["settings"])["t_end"] == SHORT["t_end"]
        assert json.loads(ds.attrs["versions"])["numpy"] == np.__version__
        assert ds.sf_class.attrs["flag_meanings"].split() == list(methods.CLASSES)
        lam = ds.full_lambda1.sel(Omega=2.0, Kp=54.0, Kv=1.0).item()
        for k in returned.data_vars:
            assert np.array_equal(ds[k].values, returned[k].values, equal_nan=True), k
    rows = list(csv.DictReader(open(out.with_suffix(".csv"))))
    assert len(rows) == job.grid.size
    row = next(r for r in rows if float(r["Kp"]) == 54.0 and float(r["Kv"]) == 1.0)
    assert float(row["full_lambda1"]) == lam
    # the CSV stays flat: each element of a vector is a column named as before, with the same value
    assert len(vector) == 4 + 5 + 2 + 2 + 2 + 4 and {k: row[k] for k in vector} == {
        k: repr(v) for k, v in vector.items()
    }
    assert row["sf_class"] in methods.CLASSES and row["full_status"] == "ok"
    meta = json.loads(out.with_suffix(".meta.json").read_text())
    assert meta["key"] == job.key and meta["versions"]["robochaos"]


def test_a_different_grid_is_not_mixed_into_an_old_journal(ran):
    _, out, _ = ran
    with pytest.raises(JournalError, match="different sweep .*grid"):
        sw.run(small_sweep(kp=(30.0, 54.0)), out, progress=False)


def _journal_points(path):
    try:
        return max(0, len(path.read_text().splitlines()) - 1)
    except FileNotFoundError:
        return 0


# 100 points of ~0.02 s each on one thread (2 s): long enough that the interrupts below land
# mid-sweep on a loaded machine too
RESUMED = ["map", "--method", "full", "--kp", "20:80:10", "--kv", "0.5:2:10", "--t-end", "2200", "--transient", "100"]
POINTS = 100


def _default_sigint():
    """A shell that starts the tests in the background ignores SIGINT for them, and an ignored SIGINT
    is inherited: give the child the default, as an interactive Ctrl-C would find it."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _cli_map(out, threads=1):
    cmd = [sys.executable, "-m", "robochaos.cli", *RESUMED, "--threads", str(threads), "--out", str(out)]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=_default_sigint)


def _interrupt_when(proc, journal, points, sig):
    deadline = time.time() + 120
    while _journal_points(journal) < points and proc.poll() is None and time.time() < deadline:
        time.sleep(0.02)
    proc.send_signal(sig)
    return proc.communicate(timeout=60)


def test_interrupted_sweeps_resume_and_lose_nothing(tmp_path):
    """Ctrl-C exits 130 with the finished points kept; kill -9 mid-write loses at most a torn line;
    the resumed map equals an uninterrupted one."""
    out = tmp_path / "m.nc"
    journal = journal_path(out)
    proc = _cli_map(out)
    _, err = _interrupt_when(proc, journal, 3, signal.SIGINT)
    assert proc.returncode == 130 and "run the same command again to resume" in err
    after_int = _journal_points(journal)
    assert after_int >= 3 and not out.exists()
    proc = _cli_map(out)
    _interrupt_when(proc, journal, after_int + 3, signal.SIGKILL)
    assert proc.returncode == -signal.SIGKILL
    with open(journal, "a") as fh:
        fh.write('{"i": 15, "full_cl')  # what a kill in the middle of a write leaves
    before = _journal_points(journal) - 1
    proc = _cli_map(out, threads=2)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    assert f"resuming, {before} of {POINTS} points" in err
    meta = json.loads(out.with_suffix(".meta.json").read_text())
    assert meta["computed_this_run"] == POINTS - before
    ref = tmp_path / "ref.nc"
    assert main([*RESUMED, "--quiet", "--out", str(ref)]) == 0
    a, b = out.with_suffix(".csv").read_text(), ref.with_suffix(".csv").read_text()
    assert a == b


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--kp", "0:100"], "start:stop:count"),
        (["--kv", "0:20:-1"], "at least 1"),
        (["--omega", "0"], "Omega: 0 is outside its bound, Omega > 0"),
        (["--controller", "model", "--e", "-2"], "e: -2 is outside its bound, e > -1 (masses cannot be negative)"),
        (["--controller", "model", "--e", "-1.5:-0.5:3"], "e: -1.5 is outside its bound"),
        (["--e", "-0.5"], "e is not a parameter of `pd`"),
        (["--axis", "Kpn=1:2:3"], "derived constant"),
        (["--axis", "Kp"], "NAME=VALUES"),
        (["--axis", "Kp=1,2", "--param", "Kp=3"], "`Kp` given twice, as --param Kp=3 and as --axis Kp=1,2"),
        (["--kp", "0:100:1000", "--kv", "0:1:1000"], "more than a map may have"),
        (["--system", "examples/lorenz.py"], "give the map's axes"),
        (
            ["--system", "examples/lorenz.py", "--axis", "rho=1,2", "--method", "slowflow"],
            "must define `problem = MMSProblem(...)`",
        ),
        (
            ["--system", "examples/lorenz.py", "--axis", "rho=1,2", "--variant", "paper"],
            "--variant is for the built-in",
        ),
        (["--system", "examples/lorenz.py", "--axis", "rho=1,2", "--start", "sideways"], "start must be one of"),
        (["--rtol", "-1"], "rtol"),
        (["--max-steps", "0"], "`max_steps` must be an integer >= 1"),
        (["--out", "/proc/nope/m.nc"], "cannot write"),
        (["--out", "m.txt"], "ending in .nc"),
    ],
)
def test_map_refuses_bad_input_before_any_work(argv, message, capsys, tmp_path, monkeypatch):
    root = Path(__file__).resolve().parents[1]
    monkeypatch.chdir(tmp_path)
    argv = [str(root / a) if a.startswith("examples/") else a for a in argv]
    assert main(["map", "--quiet", *argv]) == 2
    assert message in capsys.readouterr().err
    assert not list(tmp_path.iterdir())
