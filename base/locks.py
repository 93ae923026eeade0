"""OS locks on open files (filelock's native lock on a descriptor: flock on Unix, LockFileEx on
one byte on Windows), released by the OS when the process ends however it ends: for an output a
run holds (runtime/journal.py) and for a cache entry being built (runtime/build.py,
derive/pipeline.py), so that a second process waits for the first's result instead of doing the
same work."""

from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

from filelock import lock_descriptor


def try_lock(fh) -> bool:
    """An exclusive lock on the open file `fh` without waiting; False where another holds it."""
    return lock_descriptor(fh.fileno(), blocking=False)


@contextmanager
def exclusive(path: Path):
    """Hold the lock on the file `path` (made if missing) for the block, waiting for it if another
    process or thread holds it. The file stays (removing it could let a waiter and a newcomer both in)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a") as fh:
        lock_descriptor(fh.fileno(), poll_interval=0.05)
        yield
