"""The Dask backend: a real LocalCluster with two worker processes gives the local backend's numbers,
and a worker killed mid-sweep loses no point."""

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import robochaos
from robochaos.cli import main
from robochaos.runtime import distributed as dist
from robochaos.runtime import sweep as sw
from robochaos.runtime.backends import Threads
from robochaos.runtime.journal import journal_path

pytest.importorskip("distributed")

SETTINGS = dict(t_end=2200.0, transient=200.0)


def job(kp=(20.0, 35.0, 50.0, 65.0, 80.0, 95.0), kv=(0.5, 1.0, 1.5, 2.0)):
    return robochaos.sweep("pd", {"Omega": (2.0,), "Kp": kp, "Kv": kv}, method="both", variant="paper", **SETTINGS)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("ref") / "ref.nc"
    sw.run(job(), out, backend=Threads(2), progress=False)
    return out.with_suffix(".csv").read_text()


def test_local_cluster_gives_the_local_numbers(tmp_path, reference):
    out = tmp_path / "dask.nc"
    sw.run(job(), out, progress=False, backend=dist.Dask("local:2"))
    assert json.loads(out.with_suffix(".meta.json").read_text())["backend"] == "dask"
    assert out.with_suffix(".csv").read_text() == reference


def test_a_user_system_runs_on_workers_that_never_derived_it(tmp_path, monkeypatch):
    """The tiles carry the system's generated files: workers with an empty cache give the threads' numbers."""
    lorenz = Path(__file__).resolve().parents[1] / "examples" / "lorenz.py"
    sweep = robochaos.sweep(str(lorenz), {"rho": (20.0, 24.0, 28.0)}, start="off_origin", t_end=200.0, transient=20.0)
    here = sw.run(sweep, backend=Threads(1), progress=False)
    monkeypatch.setenv("ROBOCHAOS_CACHE", str(tmp_path / "worker_cache"))  # inherited by the worker processes
    there = sw.run(sweep, backend=dist.Dask("local:1"), progress=False)
    assert np.array_equal(here.full_lambda1.values, there.full_lambda1.values)
    assert list((tmp_path / "worker_cache" / "systems").iterdir())


def test_a_worker_killed_mid_sweep_loses_no_point(tmp_path, reference):
    from distributed import Client, LocalCluster

    out = tmp_path / "killed.nc"
    with (
        LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster,
        Client(cluster) as client,
    ):
        pids = client.run(os.getpid)
        result = {}
        backend = dist.Dask(cluster.scheduler_address)
        runner = threading.Thread(
            target=lambda: result.update(
                json.loads(json.dumps(sw.run(job(), out, progress=False, backend=backend).attrs, default=str))
            )
        )
        runner.start()
        journal = journal_path(out)
        deadline = time.time() + 120
        while (not journal.exists() or len(journal.read_text().splitlines()) < 5) and time.time() < deadline:
            time.sleep(0.01)
        at_kill = len(journal.read_text().splitlines()) - 1
        os.kill(sorted(pids.values())[0], signal.SIGKILL)
        runner.join(timeout=300)
    assert 4 <= at_kill < job().grid.size - 4  # the kill came mid-sweep
    meta = json.loads(out.with_suffix(".meta.json").read_text())
    assert not runner.is_alive() and result and meta["computed_this_run"] == job().grid.size
    assert out.with_suffix(".csv").read_text() == reference


def test_tiles_run_for_seconds_and_balance_the_workers():
    todo = list(range(1000))
    parts = dist.tiles(todo, 0.01, 2)
    assert [i for p in parts for i in p] == todo
    assert len(parts[0]) == 125  # 8 tiles: at least 4 per worker
    assert len(dist.tiles(todo, 0.0001, 1)[0]) == 250
    assert len(dist.tiles(list(range(100_000)), 0.01, 2)[0]) == 200  # ~TILE_SECONDS each


@pytest.mark.parametrize("address", ["localhost:8786", "local:0", "tcp://", "local:two"])
def test_bad_scheduler_addresses_are_refused(address, capsys, tmp_path):
    assert (
        main(["map", "--quiet", "--kp", "54", "--kv", "1", "--scheduler", address, "--out", str(tmp_path / "m.nc")])
        == 2
    )
    assert "--scheduler" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize(
    "extra, message", [(["--curve", "Kp=50:58"], "--scheduler 'local:two'"), ([], "give --curve NAME=FROM:TO")]
)
def test_continue_refuses_a_bad_scheduler_before_any_work(extra, message, capsys, tmp_path):
    """A bad address, or --scheduler without curves to run, is refused before the continuation
    (nothing written)."""
    args = ["continue", "--param", "Kv=2.6:2.4", "--param", "Kp=54", "--scheduler", "local:two", *extra]
    assert main([*args, "--out", str(tmp_path / "c.nc")]) == 2
    assert message in capsys.readouterr().err
    assert not list(tmp_path.iterdir())


def test_without_a_scheduler_the_dask_backend_is_not_loaded(tmp_path):
    """(xarray itself imports dask where it is installed; robochaos starts no client and loads no backend.)"""
    code = (
        "import sys; from robochaos.cli import main; "
        f"main(['map', '--quiet', '--method', 'full', '--kp', '54', '--kv', '1', '--t-end', '300', "
        f"'--transient', '50', '--out', r'{tmp_path / 'm.nc'}']); "
        "import gc, distributed; print('robochaos.runtime.distributed' in sys.modules, "
        "any(isinstance(o, distributed.Client) for o in gc.get_objects()))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip().splitlines()[-1] == "False False"


def test_a_floquet_map_on_workers_gives_the_threads_numbers(tmp_path):
    """The Floquet map's lines travel as units carrying the orbits they continue from (the first
    line is computed here): two worker processes give the threads' numbers."""
    grid = {"Kp": (50.0, 54.0, 58.0), "Kv": (1.0, 2.0, 3.0, 4.0, 6.0)}
    here = robochaos.chaos_map("pd", grid, method="floquet", threads=2)
    out = tmp_path / "fl.nc"
    there = robochaos.chaos_map("pd", grid, method="floquet", scheduler="local:2", out=out)
    assert json.loads(out.with_suffix(".meta.json").read_text())["backend"] == "dask"
    for v in here.data_vars:
        np.testing.assert_array_equal(here[v].values, there[v].values)


def test_an_attractor_map_on_dask_is_the_threads_map(tmp_path):
    """The census at every point and the neighbours' orbits as seeds (runtime/seeding.py's rounds,
    here on the workers too) give the same numbers on two worker processes as on two threads."""
    duffing = Path(__file__).resolve().parents[1] / "examples" / "duffing.py"
    sweep = robochaos.sweep(
        str(duffing),
        {"Omega": (1.0, 1.3, 1.45, 1.6, 1.75, 2.1)},
        {"mu": 0.05, "F": 0.3},
        method="attractors",
        starts=4,
    )
    here = sw.run(sweep, tmp_path / "threads.nc", backend=Threads(2), progress=False)
    there = sw.run(sweep, tmp_path / "dask.nc", backend=dist.Dask("local:2"), progress=False)
    assert (tmp_path / "threads.csv").read_text() == (tmp_path / "dask.csv").read_text()
    assert here.at_seeded.values.sum() > 0  # the rounds ran, and found orbits
    assert np.array_equal(here.at_attractors.values, there.at_attractors.values)


def test_bifurcation_curves_on_dask_are_the_threads_curves():
    """Two curves (the Henon map's flip and fold, a user system the workers load from its spec)
    followed on two worker processes: the same points, bit for bit, and the same codimension-2
    points as on two threads."""
    henon = Path(__file__).resolve().parent / "systems" / "henon.py"
    model = robochaos.load(str(henon))
    up = robochaos.continuation(model, "a", (0.2, 2.0), {"b": -0.5}, start=[0.5, -0.25], switch=False)
    down = robochaos.continuation(model, "a", (0.2, -0.6), {"b": -0.5}, start=[0.5, -0.25], switch=False, max_points=60)
    branches = [*up, *down]
    here = robochaos.bifurcation_curves(model, branches, "b", (-1.3, -0.2), threads=2)
    there = robochaos.bifurcation_curves(model, branches, "b", (-1.3, -0.2), scheduler="local:2")
    assert [c.kind for c in here] == [c.kind for c in there] == ["period_doubling", "fold"]
    for a, b in zip(here, there):
        assert np.array_equal(a.values, b.values) and np.array_equal(a.free_values, b.free_values)
        assert [e["kind"] for e in a.events] == [e["kind"] for e in b.events] and b.model is model
