"""The journal of a sweep and the lock on its output.

The journal is one JSON line per finished point after a header with the sweep's key, so that an
interrupted sweep resumes where it stopped and a different sweep is never mixed in. The lock is
an advisory lock (flock) on `<out>.lock`, held for the whole run: a second run on the same
output is refused with the PID that holds it.
"""

from __future__ import annotations

import fcntl
import json
import os
import sys
from pathlib import Path

from ..base.errors import RobochaosError

VERSION = 2


class JournalError(RobochaosError):
    """An output in use, unwritable, or a journal of another sweep; raised before any work starts."""


def journal_path(out: Path) -> Path:
    return out.with_name(out.name + ".journal")


def lock_path(out: Path) -> Path:
    return out.with_name(out.name + ".lock")


def _cannot_write(path: Path, exc: OSError) -> JournalError:
    return JournalError(f"cannot write the output {path}: {exc.strerror or exc}")


class OutputLock:
    """An exclusive advisory lock on an output, released on exit (or when the process dies)."""

    def __init__(self, out: Path):
        self.out, self.path = out, lock_path(out)
        self.fh = None

    def __enter__(self):
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fh = open(self.path, "a+")
        except OSError as exc:
            raise _cannot_write(self.out, exc) from None
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            fh.seek(0)
            holder = fh.read().strip() or "unknown"
            fh.close()
            raise JournalError(
                f"{self.out.name} is being written by another robochaos run "
                f"(PID {holder}); wait for it to finish, or choose another --out"
            ) from None
        fh.seek(0)
        fh.truncate()
        fh.write(f"{os.getpid()}\n")
        fh.flush()
        self.fh = fh
        return self

    def __exit__(self, *exc):
        fcntl.flock(self.fh, fcntl.LOCK_UN)
        self.fh.close()


def _records(lines: list[bytes], valid) -> tuple[dict, int]:
    """The valid records by point, and how many lines were dropped (torn, corrupt or malformed)."""
    done, dropped = {}, 0
    for line in lines:
        try:
            rec = json.loads(line.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError):
            dropped += 1
            continue
        if valid(rec):
            done[rec["i"]] = rec
        else:
            dropped += 1
    return done, dropped


def open_journal(description: dict, key: str, out: Path, replace_stale: bool, valid, fresh: bool = False):
    """Finished points from an earlier run of the same sweep, and the journal opened for appending.

    `valid(record)` tells a usable record; others (a torn last line, corrupt bytes, a malformed or
    foreign record) are dropped with one warning, and their points computed again. A journal of a
    different sweep is refused, naming what differs, or with replace_stale (the figures job, which
    owns its folder) kept as *.journal.stale. `fresh` discards an earlier journal (called with the
    output locked, after every check).
    """
    path = journal_path(out)
    header = json.loads(json.dumps({"robochaos_map_journal": VERSION, "key": key, **description}))
    done = {}
    try:
        if fresh:
            path.unlink(missing_ok=True)
        if path.exists():
            lines = path.read_bytes().splitlines()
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
                return open_journal(description, key, out, False, valid)
            done, dropped = _records(lines[1:], valid)
            if dropped:
                print(
                    f"{path}: {dropped} unreadable or malformed record{'s' if dropped > 1 else ''} dropped "
                    "(a run killed mid-write leaves one); those points are computed again",
                    file=sys.stderr,
                )
            # rewrite without the dropped lines, so that appends start on a fresh line
            tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
            tmp.write_text("\n".join([json.dumps(old)] + [json.dumps(done[i]) for i in sorted(done)]) + "\n")
            os.replace(tmp, path)
            fh = open(path, "a")
        else:
            fh = open(path, "w")
            fh.write(json.dumps(header) + "\n")
            fh.flush()
    except OSError as exc:
        raise _cannot_write(out, exc) from None
    return done, fh
