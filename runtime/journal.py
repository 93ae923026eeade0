"""The journal of a sweep and the lock on its output.

The journal is one JSON line per finished point after a header with the sweep's key, so that an
interrupted sweep resumes where it stopped and a different sweep is never mixed in. A run holds
two OS locks (filelock's native lock: flock, or LockFileEx on Windows) for its whole length, each on an open file and
released by the OS when the process ends, however it ends: on `<out>.lock`, which holds its PID
(removed when the run ends), and on the journal itself. A second run on the same output needs both, so deleting the lock file
(or the journal) while a run holds it does not let a second run in.
"""

from __future__ import annotations

import contextlib
import json
import os
import sys
from pathlib import Path
from typing import IO

from ..base.errors import RobochaosError
from ..base.locks import try_lock

VERSION = 2


class JournalError(RobochaosError):
    """An output in use, unwritable, or a journal of another sweep; raised before any work starts."""


def journal_path(out: Path) -> Path:
    return out.with_name(out.name + ".journal")


def lock_path(out: Path) -> Path:
    return out.with_name(out.name + ".lock")


def _cannot_write(path: Path, exc: OSError) -> JournalError:
    return JournalError(f"cannot write the output {path}: {exc.strerror or exc}")


def _in_use(out: Path, holder: str) -> JournalError:
    return JournalError(
        f"{out.name} is being written by another robochaos run (PID {holder}); wait for it to finish, "
        "or choose another --out"
    )


def _same_file(fh, path: Path) -> bool:
    try:
        a, b = os.fstat(fh.fileno()), os.stat(path)
    except OSError:
        return False
    return (a.st_dev, a.st_ino) == (b.st_dev, b.st_ino)


class OutputLock:
    """The lock on `<out>.lock` (with this run's PID in it), held until exit or the process's end."""

    def __init__(self, out: Path):
        self.out, self.path = out, lock_path(out)
        self.fh: IO[str] | None = None

    def __enter__(self):
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            while True:  # the file locked must still be the one at the path (a racing delete)
                fh = open(self.path, "a+")
                if not try_lock(fh):
                    fh.seek(0)
                    holder = fh.read().strip() or "unknown"
                    fh.close()
                    raise _in_use(self.out, holder)
                if _same_file(fh, self.path):
                    break
                fh.close()
            fh.seek(0)
            fh.truncate()
            fh.write(f"{os.getpid()}\n")
            fh.flush()
        except OSError as exc:
            raise _cannot_write(self.out, exc) from None
        self.fh = fh
        return self

    def __exit__(self, *exc):
        """The lock file removed (a run waiting on its old inode finds the path gone and starts over),
        then closed, which releases the lock."""
        if self.fh is None:
            return
        if _same_file(self.fh, self.path):
            with contextlib.suppress(OSError):
                self.path.unlink()
        self.fh.close()


def _records(lines: list[bytes], valid) -> tuple[dict, int]:
    """The valid records by point, and how many lines were dropped (torn, corrupt or malformed)."""
    done, dropped = {}, 0
    for line in lines:
        try:
            rec = json.loads(line.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError, RecursionError):
            dropped += 1
            continue
        if valid(rec):
            done[rec["i"]] = rec
        else:
            dropped += 1
    return done, dropped


def _write_locked(path: Path, lines: list[str]):
    """`lines` as the file at `path`, written to a temporary that is locked before it is moved into
    place, so the journal is never unlocked while this run holds it; the open file, for appending."""
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    fh = None
    try:
        fh = open(tmp, "a")
        try_lock(fh)  # a file of this run's own: nobody else can hold it
        fh.write("".join(line + "\n" for line in lines))
        fh.flush()
        os.replace(tmp, path)
        return fh
    except BaseException:
        if fh is not None:
            with contextlib.suppress(OSError):  # a full disk fails the close's flush too
                fh.close()
        tmp.unlink(missing_ok=True)
        raise


def open_journal(description: dict, key: str, out: Path, replace_stale: bool, valid, fresh: bool = False):
    """Finished points from an earlier run of the same sweep, and the journal opened (and locked)
    for appending.

    `valid(record)` tells a usable record; others (a torn last line, corrupt bytes, a malformed or
    foreign record) are dropped with one warning, and their points computed again. A journal of a
    different sweep is refused, naming what differs, or with replace_stale (the figures job, which
    owns its folder) kept as *.journal.stale. `fresh` discards an earlier journal (called with the
    output locked, after every check). A journal locked by another run is refused.
    """
    path = journal_path(out)
    header = json.loads(json.dumps({"robochaos_map_journal": VERSION, "key": key, **description}))
    old_fh = None
    try:
        if path.exists():
            old_fh = open(path, "rb")
            if not try_lock(old_fh):
                raise _in_use(out, "unknown: its lock file was removed")
        if old_fh is None or fresh:
            return {}, _write_locked(path, [json.dumps(header)])
        lines = old_fh.read().splitlines()
        try:
            old = json.loads(lines[0].decode("utf-8"))
        except (IndexError, UnicodeDecodeError, json.JSONDecodeError):
            raise JournalError(
                f"{path} is not a robochaos map journal; delete it, run with --fresh, or choose another --out"
            ) from None
        if not isinstance(old, dict) or old.get("key") != key:
            old = old if isinstance(old, dict) else {}
            diff = [k for k in description if old.get(k) != header[k]]
            if not replace_stale:
                raise JournalError(
                    f"{path} holds a different sweep (its {', '.join(diff) or 'version'} differ); "
                    f"run with --fresh to discard it, or choose another --out"
                )
            print(
                f"{path}: an earlier sweep with other {', '.join(diff) or 'versions'}; kept as "
                f"{path.name}.stale, starting afresh",
                file=sys.stderr,
            )
            os.replace(path, path.with_name(path.name + ".stale"))
            return {}, _write_locked(path, [json.dumps(header)])
        done, dropped = _records(lines[1:], valid)
        if dropped:
            print(
                f"{path}: {dropped} unreadable or malformed record{'s' if dropped > 1 else ''} dropped "
                "(a run killed mid-write leaves one); those points are computed again",
                file=sys.stderr,
            )
        # rewritten without the dropped lines, so that appends start on a fresh line
        return done, _write_locked(path, [json.dumps(old)] + [json.dumps(done[i]) for i in sorted(done)])
    except OSError as exc:
        raise _cannot_write(out, exc) from None
    finally:
        if old_fh is not None:
            old_fh.close()
