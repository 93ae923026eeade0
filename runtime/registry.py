"""The built-in systems, as `make derive` listed them in generated/index.json (derive/builtin.py).

The runtime, the sweeps and the command line resolve every built-in name here, so a system is
named in one place only.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

from ..base.errors import RobochaosError
from ..base.paths import INDEX_FILE, generated_dir


class UnknownSystemError(RobochaosError):
    """A built-in name, alias or slow-flow variant that the registry does not list."""


@lru_cache(maxsize=1)
def index() -> dict:
    path = generated_dir() / INDEX_FILE
    if not path.is_file():
        raise UnknownSystemError(f"{path} is missing: run `make derive`")
    return json.loads(path.read_text())


def _entries() -> dict:
    """Every name and alias -> its registry entry."""
    out = {}
    for entry in index()["systems"]:
        for key in (entry["name"], *entry["aliases"]):
            out[key] = entry
    return out


def names() -> list[str]:
    """The names and aliases a built-in system answers to (the command line's --controller choices)."""
    return sorted(_entries())


def entry(name: str) -> dict:
    """The registry entry of a built-in system by name or alias."""
    found = _entries().get(name)
    if found is None:
        raise UnknownSystemError(f"unknown built-in system {name!r}; allowed: {', '.join(names())}")
    return found


def folder(name: str) -> Path:
    return generated_dir() / entry(name)["folder"]


def slow_flow_folder(name: str, variant: str | None = None) -> Path:
    """The generated folder of a built-in system's slow flow; `variant` None is its default."""
    e = entry(name)
    variant = variant or e["default_slow_flow"]
    if variant not in e["slow_flows"]:
        raise UnknownSystemError(
            f"unknown slow-flow variant {variant!r} of `{e['name']}`; allowed: {', '.join(e['slow_flows']) or 'none'}"
        )
    return generated_dir() / e["slow_flows"][variant]


def variants(name: str | None = None) -> list[str]:
    """The slow-flow variants of one built-in system, or of any (the command line's --variant choices)."""
    systems = [entry(name)] if name else index()["systems"]
    return sorted({v for e in systems for v in e["slow_flows"]})
