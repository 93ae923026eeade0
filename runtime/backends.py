"""Where a sweep's points run. A backend has `describe()` (recorded beside the results),
`connect()`, a context manager inside which it can run (a cluster's client is connected before the
output is touched, so a scheduler that cannot be reached costs no finished work), and
`records(sweep, units, progress)`, which yields each point's record as its unit (Sweep.units: a
point, or a line of the Floquet map) finishes, in any order of units.
Threads here; Dask in runtime/distributed.py, with the same interface."""

from __future__ import annotations

import itertools
import os
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from contextlib import contextmanager

from ..base.errors import RobochaosError


class BackendError(RobochaosError):
    """A backend setting that is not allowed (thread count, scheduler address)."""


def make_backend(threads: int | None = None, scheduler: str | None = None):
    """Threads in this process, or Dask where a scheduler is given (imported only then)."""
    if scheduler is None:
        return Threads(threads)
    from .distributed import Dask

    return Dask(scheduler)


def available_cores() -> int:
    """The cores this process may run on: its CPU affinity mask where the platform keeps one (SLURM,
    taskset and containers set it; os.cpu_count() counts the machine's), else os.cpu_count()."""
    try:
        return len(os.sched_getaffinity(0)) or 1
    except (AttributeError, OSError):  # no affinity on this platform (macOS, Windows)
        return os.cpu_count() or 1


class Threads:
    """A thread pool in this process (the compiled integrations release the GIL); by default one
    thread per available core."""

    def __init__(self, workers: int | None = None):
        workers = available_cores() if workers is None else workers
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
            raise BackendError(f"the number of threads must be a positive integer, got {workers!r}")
        self.workers = workers

    def describe(self) -> dict:
        return {"backend": "threads", "threads": self.workers}

    @contextmanager
    def connect(self):
        yield self

    def records(self, sweep, units: list[dict], progress: bool = True):
        """Finished records as their units finish; 2 units per thread in flight, so an interrupt loses few."""
        pool = ThreadPoolExecutor(self.workers)
        try:
            queue = iter(units)
            pending = {pool.submit(sweep.compute, u) for u in itertools.islice(queue, 2 * self.workers)}
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for fut in finished:
                    yield from fut.result()
                    nxt = next(queue, None)
                    if nxt is not None:
                        pending.add(pool.submit(sweep.compute, nxt))
        finally:
            pool.shutdown(wait=True, cancel_futures=True)
