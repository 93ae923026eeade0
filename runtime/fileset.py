"""A result's files written as one set: a map's NetCDF, CSV and settings, a continuation's
branches, events and plot.

Each file is written to a private temporary beside its place; only when every one is written are
they moved into place (os.replace, atomic for each), with Ctrl-C and SIGTERM held back for those
few renames, and the record of the set (`.meta.json`, with each file's sha256) last. An
interruption or an error while writing leaves the earlier set as it was and no temporary behind.
"""

from __future__ import annotations

import hashlib
import json
import os
import signal
import threading
from contextlib import contextmanager
from pathlib import Path


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@contextmanager
def signals_held():
    """SIGINT and SIGTERM received inside the block are delivered when it ends (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught = []
    sigs = [s for s in (signal.SIGINT, getattr(signal, "SIGTERM", None)) if s is not None]
    old = {s: signal.signal(s, lambda signum, frame: caught.append(signum)) for s in sigs}
    try:
        yield
    finally:
        for s, handler in old.items():
            signal.signal(s, handler)
        for s in caught:
            signal.raise_signal(s)


class FileSet:
    """`with FileSet() as files: files.add(path, write); ...; files.record(meta_path, meta)`:
    write(tmp) writes one file to the temporary path it is given; on a clean exit every file is
    moved into place, the record last; on an exception none is."""

    def __init__(self):
        self.staged: list[tuple[Path, Path]] = []

    def add(self, path, write) -> Path:
        path = Path(path)
        tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
        self.staged.append((tmp, path))
        write(tmp)
        return path

    def record(self, path, meta: dict) -> Path:
        """The set's record: `meta` with the name and sha256 of every file added before it."""
        files = {final.name: sha256(tmp) for tmp, final in self.staged}
        text = json.dumps({**meta, "files": files}, indent=1) + "\n"
        return self.add(path, lambda tmp: Path(tmp).write_text(text))

    @property
    def paths(self) -> list[Path]:
        return [final for _, final in self.staged]

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        try:
            if kind is None:
                with signals_held():
                    for tmp, final in self.staged:
                        os.replace(tmp, final)
        finally:
            for tmp, _ in self.staged:
                tmp.unlink(missing_ok=True)
