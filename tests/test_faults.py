"""Faults, each reproduced first (issue 14): engines mixed in a journal, --fresh, twin runs on one
output, corrupt cached kernels, malformed journals, read-only outputs, unreachable schedulers,
chatty and exiting system files, non-finite JSON, SIGTERM; expected failures are messages, bugs
are tracebacks with a request to report them."""

import contextlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest
from conftest import SYSTEMS

import robochaos
from robochaos.cli import main
from robochaos.runtime import build, fileset, journal
from robochaos.runtime import distributed as dist

MAP = [
    "map",
    "--quiet",
    "--threads",
    "2",
    "--method",
    "full",
    "--kp",
    "40,54",
    "--kv",
    "1,4",
    "--t-end",
    "300",
    "--transient",
    "50",
]


def _run(capsys, *argv):
    capsys.readouterr()
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _points(path):
    """The distinct points a journal holds (a point that sought its neighbours' orbits has two records;
    a line being written as it is read is not counted)."""
    points = set()
    for line in path.read_text().splitlines()[1:]:
        with contextlib.suppress(ValueError):
            points.add(json.loads(line)["i"])
    return len(points)


def test_a_journal_of_another_engine_or_version_is_refused_naming_it(tmp_path, capsys, monkeypatch):
    out = tmp_path / "m.nc"
    assert _run(capsys, *MAP, "--out", str(out))[0] == 0
    monkeypatch.setattr(build, "engine_digest", lambda: "0" * 64)  # an updated engine
    code, _, err = _run(capsys, *MAP, "--out", str(out))
    assert code == 2 and "different sweep (its engine differ)" in err
    monkeypatch.undo()
    monkeypatch.setattr("robochaos.runtime.sweep.__version__", "9.9")  # an updated robochaos
    code, _, err = _run(capsys, *MAP, "--out", str(out))
    assert code == 2 and "engine" in err and _points(journal.journal_path(out)) == 4


def test_fresh_checks_everything_before_it_deletes(tmp_path, capsys):
    out = tmp_path / "m.nc"
    assert _run(capsys, *MAP, "--out", str(out))[0] == 0
    code, _, err = _run(capsys, *MAP, "--out", str(out), "--fresh", "--scheduler", "tcp//x:1")
    assert code == 2 and "--scheduler" in err and _points(journal.journal_path(out)) == 4
    code, _, err = _run(capsys, *MAP, "--out", str(out), "--fresh", "--rtol", "-1")
    assert code == 2 and _points(journal.journal_path(out)) == 4
    assert _run(capsys, *MAP, "--out", str(out), "--fresh")[0] == 0


def test_a_second_run_on_a_locked_output_is_refused_with_the_pid(tmp_path, capsys):
    out = tmp_path / "m.nc"
    with journal.OutputLock(out):
        code, _, err = _run(capsys, *MAP, "--out", str(out))
    assert code == 2 and f"being written by another robochaos run (PID {os.getpid()})" in err
    assert not journal.journal_path(out).exists()
    assert _run(capsys, *MAP, "--out", str(out))[0] == 0  # released
    assert not journal.lock_path(out).exists()  # and its file removed with the run


def test_twin_runs_at_once_one_refused_and_no_point_lost(tmp_path):
    out = tmp_path / "m.nc"
    # ~400 points on one thread (several seconds): the twin starts while the first still runs
    cmd = [
        sys.executable,
        "-m",
        "robochaos.cli",
        "map",
        "--quiet",
        "--threads",
        "1",
        "--method",
        "full",
        "--kp",
        "20:80:20",
        "--kv",
        "0.5:2:20",
        "--settle-time",  # a sweep of a known length: its chaotic points not followed
        "0",
        "--out",
        str(out),
    ]
    first = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while not journal.journal_path(out).exists() and time.time() < deadline:
        time.sleep(0.01)
    twin = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    _, err = first.communicate(timeout=120)
    assert first.returncode == 0, err
    assert twin.returncode == 2 and f"PID {first.pid}" in twin.stderr
    assert _points(journal.journal_path(out)) == 400 and len(out.with_suffix(".csv").read_text().splitlines()) == 401


@pytest.fixture
def cached_pd(tmp_path, monkeypatch, pd):
    """A private kernel cache holding the pd module and its digest, copied from the normal cache."""
    path = build.build(pd.directory)
    monkeypatch.setenv("ROBOCHAOS_CACHE", str(tmp_path / "cache"))
    target = build.cache_dir() / path.name
    shutil.copyfile(path, target)
    shutil.copyfile(build._digest_path(path), build._digest_path(target))
    return target


@pytest.mark.parametrize("damage", ["truncate", "flip", "empty"])
def test_a_damaged_cached_module_is_not_trusted(cached_pd, damage):
    data = bytearray(cached_pd.read_bytes())
    assert build._verified(cached_pd)
    if damage == "truncate":
        data = data[: len(data) // 2]
    elif damage == "flip":
        data[len(data) // 2] ^= 0x10
    else:
        data = bytearray()
    cached_pd.write_bytes(bytes(data))
    assert not build._verified(cached_pd)


def test_a_truncated_cached_module_is_rebuilt_and_loads(cached_pd, pd):
    cached_pd.write_bytes(cached_pd.read_bytes()[:1000])
    code = "import sys; from robochaos.runtime import build; print(build.load(sys.argv[1]).info()['N'])"
    proc = subprocess.run(
        [sys.executable, "-c", code, str(pd.directory)],
        capture_output=True,
        text=True,
        timeout=300,
        env=os.environ.copy(),
    )
    assert proc.returncode == 0 and proc.stdout.strip() == "4", proc.stderr
    assert "does not match its digest" in proc.stderr and build._verified(cached_pd)


def test_malformed_journal_records_are_dropped_and_computed_again(tmp_path, capsys):
    out, ref = tmp_path / "m.nc", tmp_path / "ref.nc"
    assert _run(capsys, *MAP, "--out", str(ref))[0] == 0
    path = journal.journal_path(out)
    lines = journal.journal_path(ref).read_bytes().splitlines()
    good = [json.loads(line) for line in lines[1:]]
    bad_class = {**good[1], "full_class": 99}
    bad = [b'{"i": 2}', b"42", b"{}", json.dumps(bad_class).encode(), b"\xff\xfe\x00binary", b'{"i": 3, "full_cl']
    path.write_bytes(b"\n".join([lines[0], json.dumps(good[0]).encode(), *bad]) + b"\n")
    code, _, err = _run(capsys, *MAP, "--out", str(out))
    assert code == 0, err
    assert "6 unreadable or malformed records dropped" in err
    assert out.with_suffix(".csv").read_text() == ref.with_suffix(".csv").read_text()
    assert json.loads(out.with_suffix(".meta.json").read_text())["computed_this_run"] == 3


def _fail_replace(monkeypatch, module):
    def refuse(src, dst):
        raise PermissionError(13, "Permission denied", str(dst))

    monkeypatch.setattr(module.os, "replace", refuse)


def test_a_read_only_output_folder_is_a_message_at_every_stage(tmp_path, capsys, monkeypatch):
    """At start (a folder that cannot be written), on resume (the journal cannot be rewritten) and
    after all the work (the files cannot be written: every point stays in the journal)."""
    code, _, err = _run(capsys, *MAP, "--out", "/proc/robochaos/m.nc")
    assert code == 2 and "cannot write the output" in err
    out = tmp_path / "m.nc"
    with monkeypatch.context() as m:

        def refuse(files, path, write):
            raise PermissionError(13, "Permission denied", str(path))

        m.setattr(fileset.FileSet, "add", refuse)
        code, _, err = _run(capsys, *MAP, "--out", str(out))
    assert code == 2 and "all 4 points are kept in" in err and "nothing is computed again" in err
    assert _points(journal.journal_path(out)) == 4 and not out.exists()
    with monkeypatch.context() as m:
        _fail_replace(m, journal)
        code, _, err = _run(capsys, *MAP, "--out", str(out))
    assert code == 2 and "cannot write the output" in err
    code, _, err = _run(capsys, *MAP, "--out", str(out))
    assert code == 0 and json.loads(out.with_suffix(".meta.json").read_text())["computed_this_run"] == 0


def test_an_unreachable_scheduler_is_a_message(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(dist, "CONNECT_SECONDS", 1)
    t0 = time.time()
    code, _, err = _run(capsys, *MAP, "--out", str(tmp_path / "m.nc"), "--scheduler", "tcp://127.0.0.1:9")
    assert code == 2 and "cannot reach the Dask scheduler" in err and time.time() - t0 < 30
    assert not journal.journal_path(tmp_path / "m.nc").exists() or _points(journal.journal_path(tmp_path / "m.nc")) == 0


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda d: d / "x.yaml", "is not a Python file"),
        (lambda d: d / "kernels.so", "is not a Python file"),
        (lambda d: SYSTEMS / "exits.py", "called sys.exit(3)"),
    ],
)
def test_bad_system_files_are_messages(tmp_path, capsys, make, message):
    path = make(tmp_path)
    if not path.exists():
        path.write_bytes(b"\x7fELF not really")
    code, out, err = _run(capsys, "lyap", "--system", str(path))
    assert code == 2 and out == "" and message in err


def test_a_plot_in_a_missing_folder_is_refused_before_work(tmp_path, capsys):
    code, _, err = _run(capsys, "slowflow", "--plot", str(tmp_path / "no" / "sf.png"))
    assert code == 2 and "does not exist" in err


def test_json_stays_strict_and_clean(capsys):
    code, out, err = _run(
        capsys,
        "lyap",
        "--system",
        str(SYSTEMS / "chatty.py"),
        "--start",
        "one",
        "--t-end",
        "20",
        "--transient",
        "2",
        "--json",
    )
    assert code == 0 and json.loads(out)["exponents"] == pytest.approx([-1.0], abs=1e-6)
    code, out, _ = _run(capsys, "lyap", "--Kp", "1e300", "--json", "--t-end", "30", "--transient", "5")

    def refuse(name):
        raise AssertionError(f"{name} in --json output")

    res = json.loads(out, parse_constant=refuse)
    assert code == 1 and res["exponents"] == [None] * 4 and res["status"] != "ok"


def test_a_file_that_prints_sends_it_to_stderr(capfd):
    """print() and os.write(1, ...) alike (run by the derivation, the first time a file's content is
    seen; later runs hit the cache)."""
    from robochaos.derive.load import load_system_file

    capfd.readouterr()
    assert load_system_file(SYSTEMS / "chatty.py").name == "chatty"
    out, err = capfd.readouterr()
    assert "hello from a chatty system file" in err and "straight to the file descriptor" in err and out == ""


def test_an_unexpected_error_is_a_traceback_asking_for_a_report(capsys, monkeypatch):
    def boom(*a, **k):
        raise ValueError("an internal inconsistency")

    monkeypatch.setattr(robochaos.api, "lyapunov_spectrum", boom)
    code, _, err = _run(capsys, "lyap")
    assert code == 70 and "Traceback" in err and "please report it" in err


def test_sigterm_stops_a_sweep_with_a_message_and_keeps_its_points(tmp_path):
    out = tmp_path / "m.nc"
    cmd = [
        sys.executable,
        "-m",
        "robochaos.cli",
        "map",
        "--method",
        "full",
        "--kp",
        "20:80:10",
        "--kv",
        "0.5:2:10",
        "--t-end",
        "2200",
        "--threads",
        "1",
        "--out",
        str(out),
    ]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    path = journal.journal_path(out)
    deadline = time.time() + 120
    while (not path.exists() or _points(path) < 2) and proc.poll() is None and time.time() < deadline:
        time.sleep(0.02)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143 and "terminated (SIGTERM)" in err and "run the same command again" in err
    assert _points(path) >= 2


def test_zero_threads_and_overflow_are_named(tmp_path, capsys):
    code, _, err = _run(capsys, *MAP, "--threads", "0", "--out", str(tmp_path / "a.nc"))
    assert code == 2 and "positive integer, got 0" in err
    ds = robochaos.chaos_map("pd", {"Kp": [1e300]}, method="slowflow", t_end=60.0, transient=10.0)
    reasons = json.loads(ds.sf_reason.attrs["reasons"])
    assert "overflow" in reasons[ds.sf_reason.values[0]]


# ---- issue 25: the rest of the faults, each reproduced first


def test_a_journal_record_with_an_integer_too_large_for_a_float_is_dropped(tmp_path, capsys):
    out, ref = tmp_path / "m.nc", tmp_path / "ref.nc"
    assert _run(capsys, *MAP, "--out", str(ref))[0] == 0
    lines = journal.journal_path(ref).read_text().splitlines()
    huge = {**json.loads(lines[2]), "full_lambda1": 10**400}
    journal.journal_path(out).write_text("\n".join([lines[0], lines[1], json.dumps(huge), *lines[3:]]) + "\n")
    code, _, err = _run(capsys, *MAP, "--out", str(out))
    assert code == 0 and "1 unreadable or malformed record dropped" in err, err
    assert out.with_suffix(".csv").read_text() == ref.with_suffix(".csv").read_text()
    code, _, err = _run(capsys, *MAP, "--out", str(out))  # the rerun reads the rewritten journal
    assert code == 0 and "dropped" not in err


class FullDisk:
    """A file whose writes fail with ENOSPC after `room` of them, flushing on close too (as a
    buffered file on a full disk does)."""

    def __init__(self, fh, room):
        self.fh, self.room = fh, room

    def _full(self):
        import errno

        raise OSError(errno.ENOSPC, "No space left on device")

    def write(self, text):
        if self.room <= 0:
            self._full()
        self.room -= 1
        return self.fh.write(text)

    def flush(self):
        return self.fh.flush()

    def close(self):
        self.fh.close()
        if self.room <= 0:
            self._full()

    def __getattr__(self, name):
        return getattr(self.fh, name)


def _full_disk(monkeypatch, room):
    real = open

    def opened(path, mode="r", *args, **kwargs):
        fh = real(path, mode, *args, **kwargs)
        return FullDisk(fh, room) if str(path).endswith(".tmp") and "a" in mode else fh

    monkeypatch.setattr(journal, "open", opened, raising=False)


def test_a_full_disk_mid_run_is_said_with_its_hint_and_keeps_the_points(tmp_path, capsys, monkeypatch):
    out = tmp_path / "m.nc"
    with monkeypatch.context() as m:
        _full_disk(m, room=3)  # the header and two records
        code, _, err = _run(capsys, *MAP, "--out", str(out))
    assert code == 2 and "No space left on device" in err and "free the disk" in err, err
    assert _points(journal.journal_path(out)) == 2
    with monkeypatch.context() as m:  # a resume on the full disk: refused, the journal as it was
        _full_disk(m, room=0)
        code, _, err = _run(capsys, *MAP, "--out", str(out))
    assert code == 2 and "No space left on device" in err and _points(journal.journal_path(out)) == 2
    assert not list(tmp_path.glob("*.tmp")), list(tmp_path.iterdir())
    code, _, err = _run(capsys, *MAP, "--out", str(out))
    assert code == 0 and json.loads(out.with_suffix(".meta.json").read_text())["computed_this_run"] == 2


@pytest.mark.parametrize(
    "damage", ["empty system.json", "truncated kernels.pxi", "missing constants.py", "missing equations.py"]
)
def test_a_damaged_cached_derivation_is_derived_again(tmp_path, monkeypatch, capsys, damage):
    from robochaos.derive import pipeline

    monkeypatch.setenv("ROBOCHAOS_CACHE", str(tmp_path / "cache"))
    path = SYSTEMS / "settles.py"
    folder = pipeline.derived_file(path, "system")
    before = {f.name: f.read_bytes() for f in folder.iterdir()}
    name = damage.split()[-1]
    if damage.startswith("empty"):
        (folder / name).write_text("")
    elif damage.startswith("truncated"):
        (folder / name).write_bytes(before[name][: len(before[name]) // 2])
    else:
        (folder / name).unlink()
    capsys.readouterr()
    again = pipeline.derived_file(path, "system")
    assert "damaged or incomplete; deriving it again" in capsys.readouterr().err
    assert {f.name: f.read_bytes() for f in again.iterdir()} == before


def test_fresh_is_a_choice_of_the_diagram_and_the_api(tmp_path, capsys):
    out = tmp_path / "d.nc"
    argv = ["diagram", "--quiet", "--param", "Kv=4:3:3", "--Kp", "54", "--out", str(out)]
    assert _run(capsys, *argv)[0] == 0
    assert _run(capsys, *argv, "--fresh")[0] == 0
    assert json.loads(out.with_suffix(".meta.json").read_text())["computed_this_run"] == 3
    m = tmp_path / "m.nc"
    for fresh in (False, True):
        robochaos.chaos_map("pd", {"Kp": [40, 54]}, t_end=300.0, transient=50.0, out=m, fresh=fresh)
    assert json.loads(m.with_suffix(".meta.json").read_text())["computed_this_run"] == 2


def test_a_strobe_map_is_bounded_by_its_output(tmp_path):
    import numpy as np

    from robochaos.base.errors import RobochaosError

    with pytest.raises(RobochaosError, match="values"):
        robochaos.sweep("pd", {"Kv": np.linspace(0.5, 4, 200000)}, {"Kp": 54}, method="strobe", strobe_periods=5000)
    robochaos.sweep("pd", {"Kv": np.linspace(0.5, 4, 20000)}, {"Kp": 54}, method="strobe")  # 4e6 values: allowed


def _file_set(out):
    return {p.name: p.read_bytes() for p in sorted(out.parent.iterdir()) if not p.name.endswith((".lock", ".journal"))}


def test_a_continuation_writes_its_files_as_one_set(tmp_path, monkeypatch):
    from robochaos.runtime.plots import branches as drawing

    out = tmp_path / "new" / "folder" / "c.nc"  # made before the work
    robochaos.continuation("pd", "Kv", (4.0, 3.9), {"Kp": 54}, out=out)
    assert not journal.lock_path(out).exists()
    first = _file_set(out)
    meta = json.loads(first["c.meta.json"])
    assert set(meta["files"]) == {"c.nc", "c.csv", "c.events.csv", "c.png"}
    assert all(meta["files"][n] == __import__("hashlib").sha256(first[n]).hexdigest() for n in meta["files"])

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(drawing, "draw", interrupted)  # an interruption while the set is written
    with pytest.raises(KeyboardInterrupt):
        robochaos.continuation("pd", "Kv", (4.0, 3.8), {"Kp": 54}, out=out)
    assert _file_set(out) == first  # the earlier set whole, no temporary left


def test_a_diagram_writes_its_plot_in_the_maps_set(tmp_path, monkeypatch):
    from robochaos.runtime.plots import diagram

    out = tmp_path / "d.nc"
    robochaos.bifurcation_diagram("pd", "Kv", "4:3:3", {"Kp": 54}, out=out)
    first = _file_set(out)
    assert {"d.nc", "d.csv", "d.meta.json", "d.png"} <= set(first)
    assert "d.png" in json.loads(first["d.meta.json"])["files"]

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(diagram, "draw", interrupted)
    with pytest.raises(KeyboardInterrupt):
        robochaos.bifurcation_diagram("pd", "Kv", "4:3:3", {"Kp": 54}, out=out, fresh=True)
    assert _file_set(out) == first
