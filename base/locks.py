"""OS locks on open files (flock; msvcrt's on Windows), released by the OS when the process ends
however it ends: for an output a run holds (runtime/journal.py) and for a cache entry being built
(runtime/build.py, derive/pipeline.py), so that a second process waits for the first's result
instead of doing the same work."""

from __future__ import annotations

import sys
import time
from contextlib import contextmanager
from pathlib import Path


def try_lock(fh) -> bool:
    """An exclusive lock on the open file `fh` without waiting; False where another holds it."""
    return _lock(fh, wait=False)


def _lock(fh, wait: bool) -> bool:
    if sys.platform == "win32":  # a lock on the first byte
        import msvcrt

        while True:
            try:
                fh.seek(0)
                msvcrt.locking(fh.fileno(), msvcrt.LK_NBLCK, 1)
                return True
            except OSError:
                if not wait:
                    return False
                time.sleep(0.1)
    import fcntl

    try:
        fcntl.flock(fh, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
        return True
    except BlockingIOError:
        return False


@contextmanager
def exclusive(path: Path):
    """Hold the lock on the file `path` (made if missing) for the block, waiting for it if another
    process or thread holds it. The file stays (removing it could let a waiter and a newcomer both in)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a") as fh:
        _lock(fh, wait=True)
        yield
