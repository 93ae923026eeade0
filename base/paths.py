"""Where things live, shared by derive/ and runtime/ (this module imports neither)."""

from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

INDEX_FILE = "index.json"  # the registry of built-in systems, written by `make derive`


def cache_root() -> Path:
    """$ROBOCHAOS_CACHE, else $XDG_CACHE_HOME/robochaos, else ~/.cache/robochaos (make clean removes it)."""
    root = os.environ.get("ROBOCHAOS_CACHE")
    if not root:
        root = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "robochaos"
    return Path(root)


def generated_dir() -> Path:
    """The committed generated/ folder (package data robochaos.generated)."""
    return Path(str(resources.files("robochaos.generated")))
