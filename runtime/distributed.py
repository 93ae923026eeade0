"""The Dask backend of the sweeps (`robochaos map --scheduler tcp://HOST:PORT` or `local:N`).

Points go out in tiles sized so that each task runs for about TILE_SECONDS (Dask's per-task
overhead is about a millisecond); every tile carries the sweep's description (with a user
system's generated files), and each worker rebuilds the sweep and loads, or compiles, the
kernels from its own cache. The client journals
records as tiles finish, so an interrupted sweep resumes as the local backend does; a tile whose
worker dies is run again elsewhere by the scheduler (and `retries` covers a failing task). Dask is
imported only here, and only when a scheduler is given. `Dask` has the interface of the
backends in runtime/backends.py.
"""

from __future__ import annotations

import math
import re
import socket
import sys
import time
from contextlib import contextmanager

from .backends import BackendError
from .sweep import Sweep

TILE_SECONDS = 2.0
MAX_TILE = 4096
TILES_PER_WORKER = 4  # at least this many tiles per worker, for balance
RETRIES = 3
CONNECT_SECONDS = 10  # an unreachable scheduler is reported after this long
_SWEEPS: dict = {}  # per worker process: sweep key -> Sweep (kernels loaded once)


ADDRESS = re.compile(r"tcp://(\[[0-9A-Fa-f:.]+\]|[^\s:/\[\]]+):(\d{1,5})")


def check_address(scheduler: str):
    """tcp://HOST:PORT or local:N; refused before any work starts."""
    if re.fullmatch(r"local:\d+", scheduler):
        if int(scheduler.split(":")[1]) < 1:
            raise BackendError(f"--scheduler {scheduler!r}: local:N needs N >= 1 worker processes")
        return
    m = ADDRESS.fullmatch(scheduler)
    if not m or not 1 <= int(m.group(2)) <= 65535:
        raise BackendError(
            f"--scheduler {scheduler!r}: give a Dask scheduler address tcp://HOST:PORT (a port 1-65535) "
            "or local:N (tls:// and ws:// schedulers need security settings that robochaos does not take)"
        )


def probe(scheduler: str, seconds: float):
    """Raise BackendError unless a Dask scheduler answers at tcp://HOST:PORT within `seconds`: a
    Dask server sends its handshake (its compression and pickle settings) as soon as a client
    connects, so a service of another kind (a dashboard, a web server) is told apart without
    waiting on it, which Client does for ever."""
    match = ADDRESS.fullmatch(scheduler)
    if match is None:
        raise BackendError(f"scheduler {scheduler!r}: give tcp://HOST:PORT")
    host, port = match.groups()
    try:
        sock = socket.create_connection((host.strip("[]"), int(port)), timeout=seconds)
    except OSError as exc:
        raise BackendError(
            f"--scheduler {scheduler}: cannot reach the Dask scheduler within {seconds:g} s "
            f"({type(exc).__name__}: {exc}); is it running, and is the address right?"
        ) from None
    with sock:
        try:
            sock.settimeout(seconds)
            answer = sock.recv(256)
        except OSError:
            answer = b""
    if b"pickle-protocol" not in answer:
        raise BackendError(
            f"--scheduler {scheduler}: something answers there, but not a Dask scheduler (no Dask handshake "
            f"within {seconds:g} s); is it the dashboard's port? The scheduler's is 8786 by default"
        )


class Dask:
    """Points on a Dask cluster: `tcp://HOST:PORT` (a running scheduler) or `local:N` (N processes here)."""

    def __init__(self, scheduler: str):
        check_address(scheduler)
        self.scheduler = scheduler
        self.client = None

    def describe(self) -> dict:
        return {"backend": "dask", "scheduler": self.scheduler}

    @contextmanager
    def connect(self):
        """The client, connected (an unreachable scheduler is an error before any work), for the block."""
        client, cluster = _client(self.scheduler)
        self.client = client
        try:
            yield self
        finally:
            self.client = None
            client.close()
            if cluster is not None:
                cluster.close()

    def records(self, sweep: Sweep, units: list[dict], progress: bool = True):
        if self.client is None:
            raise RuntimeError("Dask.records needs the block of Dask.connect()")
        return records(sweep, units, self.client, self.scheduler, progress)


def run_tile(description: dict, key: str, units: list[dict]) -> list[dict]:
    """On a worker: the records of a tile of units (Sweep.units)."""
    sweep = _SWEEPS.get(key)
    if sweep is None:
        sweep = Sweep.from_description(description)
        if sweep.key != key:
            mine = sweep.describe()
            theirs = {
                **description,
                "systems": {
                    r: {k: v for k, v in spec.items() if k != "files"} for r, spec in description["systems"].items()
                },
            }
            diff = [k for k in mine if mine[k] != theirs.get(k)]
            raise RuntimeError(
                f"this worker would compute a different sweep (its {', '.join(diff)} differ from "
                f"the client's): install the same robochaos, compiler and generated kernels"
            )
        _SWEEPS[key] = sweep
    return [rec for unit in units for rec in sweep.compute(unit)]


def _client(scheduler: str):
    from distributed import Client, LocalCluster

    if scheduler.startswith("local:"):
        n = int(scheduler.split(":")[1])
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
        return Client(cluster), cluster
    probe(scheduler, CONNECT_SECONDS)
    try:
        return Client(scheduler, timeout=f"{CONNECT_SECONDS}s"), None
    except (OSError, TimeoutError) as exc:
        raise BackendError(
            f"--scheduler {scheduler}: cannot reach the Dask scheduler within {CONNECT_SECONDS} s "
            f"({type(exc).__name__}: {exc}); is it running, and is the address right?"
        ) from None


def tiles(todo: list, seconds_per_unit: float, workers: int) -> list[list]:
    """Contiguous tiles of about TILE_SECONDS each, at least TILES_PER_WORKER per worker when there is enough work."""
    size = max(1, min(MAX_TILE, math.ceil(TILE_SECONDS / max(seconds_per_unit, 1e-6))))
    size = max(1, min(size, math.ceil(len(todo) / (TILES_PER_WORKER * max(workers, 1)))))
    return [todo[k : k + size] for k in range(0, len(todo), size)]


def records(sweep: Sweep, units: list[dict], client, scheduler: str, progress: bool = True):
    """Finished records as tiles finish; the first unit is computed here, timed, to size the tiles."""
    if not units:
        return
    from distributed import as_completed

    t0 = time.perf_counter()
    first = sweep.compute(units[0])
    per_point = (time.perf_counter() - t0) / len(first)
    yield from first
    rest = units[1:]
    if not rest:
        return
    n_workers = max(1, len(client.scheduler_info()["workers"]))
    per_unit = per_point * len(first)
    parts = tiles(rest, per_unit, n_workers)
    if progress:
        print(
            f"dask {scheduler}: {n_workers} workers, {len(parts)} tiles of up to {len(parts[0])} units "
            f"(about {per_unit * len(parts[0]):.1f} s each)",
            file=sys.stderr,
        )
    description = sweep.describe(portable=True)
    futures = [client.submit(run_tile, description, sweep.key, part, pure=False, retries=RETRIES) for part in parts]
    for fut in as_completed(futures):
        yield from fut.result()
