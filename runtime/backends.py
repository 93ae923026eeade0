"""Where a sweep's points run. A backend has `describe()` (recorded beside the results) and
`records(sweep, todo, progress)`, which yields each point's record as it finishes, in any order.
Threads here; Dask in runtime/distributed.py, with the same interface."""
from __future__ import annotations

import itertools
import os
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

from ..base.errors import RobochaosError


class BackendError(RobochaosError):
    """A backend setting that is not allowed (thread count, scheduler address)."""


def make_backend(threads: int | None = None, scheduler: str | None = None):
    """Threads in this process, or Dask where a scheduler is given (imported only then)."""
    if scheduler is None:
        return Threads(threads)
    from .distributed import Dask
    return Dask(scheduler)


class Threads:
    """A thread pool in this process (the compiled integrations release the GIL)."""

    def __init__(self, workers: int | None = None):
        workers = (os.cpu_count() or 1) if workers is None else workers
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
            raise BackendError(f"the number of threads must be a positive integer, got {workers!r}")
        self.workers = workers

    def describe(self) -> dict:
        return {"backend": "threads", "threads": self.workers}

    def records(self, sweep, todo: list[int], progress: bool = True):
        """Finished records as they finish; 2 points per thread in flight, so an interrupt loses few."""
        pool = ThreadPoolExecutor(self.workers)
        try:
            queue = iter(todo)
            pending = {pool.submit(sweep.point, i) for i in itertools.islice(queue, 2 * self.workers)}
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for fut in finished:
                    yield fut.result()
                    nxt = next(queue, None)
                    if nxt is not None:
                        pending.add(pool.submit(sweep.point, nxt))
        finally:
            pool.shutdown(wait=True, cancel_futures=True)
