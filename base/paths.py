"""Where things live, shared by derive/ and runtime/ (this module imports neither)."""

from __future__ import annotations

import importlib.util
import os
from importlib import resources
from pathlib import Path

INDEX_FILE = "index.json"  # the registry of built-in systems, written by `make derive`


def cache_root() -> Path:
    """$ROBOCHAOS_CACHE, else $XDG_CACHE_HOME/robochaos, else ~/.cache/robochaos (make clean removes it)."""
    root = os.environ.get("ROBOCHAOS_CACHE")
    if root:
        return Path(root)
    return Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "robochaos"


def module_from_file(name: str, path):
    """The module in file `path` (a Python source or a compiled extension), imported as `name`."""
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise ImportError(f"{path} is not a module Python can load")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def generated_dir() -> Path:
    """The committed generated/ folder (package data robochaos.generated)."""
    return Path(str(resources.files("robochaos.generated")))


def output_folder(path) -> Path:
    """`path` as a folder that exists and can be written (made if it is missing), checked before any
    work by writing a file there; an OutputError naming it otherwise."""
    import tempfile

    from .errors import OutputError

    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=path):
            pass
    except OSError as exc:
        raise OutputError(f"cannot write the output folder {path}: {exc.strerror or exc}") from None
    return path


def output_file(path, suffix: str) -> Path:
    """`path` as an output file ending in `suffix` whose folder can be written (made if missing)."""
    from .errors import OutputError

    path = Path(path)
    if path.suffix != suffix:
        kind = {".nc": "a NetCDF file"}.get(suffix, "a file")
        raise OutputError(f"the output must be {kind} ending in {suffix}, got {path}")
    output_folder(path.parent)
    return path
