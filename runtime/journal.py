"""The journal of a sweep: one JSON line per finished point after a header with the sweep's key,
so that an interrupted sweep resumes where it stopped and a different sweep is never mixed in."""
from __future__ import annotations

import json
import os
import sys
from pathlib import Path


class JournalError(ValueError):
    """A journal that belongs to another sweep or is not a journal; raised before any work starts."""


def journal_path(out: Path) -> Path:
    return out.with_name(out.name + ".journal")


def open_journal(description: dict, key: str, out: Path, replace_stale: bool) -> tuple[dict, object]:
    """Finished points from an earlier run of the same sweep, and the journal opened for appending.

    A journal of a different sweep is refused, or, with replace_stale (the figures job, which owns
    its folder), renamed to *.journal.stale and started afresh.
    """
    path = journal_path(out)
    header = json.loads(json.dumps({"robochaos_map_journal": 2, "key": key, **description}))
    done = {}
    if path.exists():
        lines = path.read_text().splitlines()
        try:
            old = json.loads(lines[0])
        except (IndexError, json.JSONDecodeError):
            raise JournalError(f"{path} is not a robochaos map journal; delete it or choose another --out") from None
        if not isinstance(old, dict) or old.get("key") != key:
            old = old if isinstance(old, dict) else {}
            diff = [k for k in description if old.get(k) != header[k]]
            if not replace_stale:
                raise JournalError(f"{path} holds a different sweep (its {', '.join(diff) or 'version'} differ); "
                                   f"delete it, or choose another --out, to start this one")
            print(f"{path}: an earlier sweep with other {', '.join(diff) or 'versions'}; kept as "
                  f"{path.name}.stale, starting afresh", file=sys.stderr)
            os.replace(path, path.with_name(path.name + ".stale"))
            return open_journal(description, key, out, False)
        for line in lines[1:]:
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                continue   # the last line of a killed run may be cut short
            done[rec["i"]] = rec
        # rewrite without a torn last line, so that appends start on a fresh line
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text("\n".join([lines[0]] + [json.dumps(done[i]) for i in sorted(done)]) + "\n")
        os.replace(tmp, path)
        fh = open(path, "a")
    else:
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            fh = open(path, "w")
        except OSError as exc:
            raise JournalError(f"cannot write the output {out}: {exc.strerror or exc}") from None
        fh.write(json.dumps(header) + "\n")
        fh.flush()
    return done, fh
