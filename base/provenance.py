"""What produced a result: the robochaos version, the git commit of the source tree, the versions
of the numerical packages. Recorded beside every result file."""

from __future__ import annotations

import platform
import subprocess
from functools import lru_cache
from importlib import metadata
from pathlib import Path

from .preview import engine

try:
    __version__ = metadata.version("robochaos")
except metadata.PackageNotFoundError:  # run from a source tree that is not installed
    __version__ = "0+unknown"


@lru_cache(maxsize=1)
def git_commit() -> str | None:
    """The commit of the source tree robochaos runs from (with `-dirty` for local changes), or None
    where it is not a git checkout or git is missing."""
    root = Path(__file__).resolve().parents[1]
    if not (root / ".git").exists():
        return None
    try:
        head = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return head + ("-dirty" if dirty else "")


def versions() -> dict:
    """robochaos, its commit, Python and the numerical packages that can change a number."""
    import numpy
    import scipy

    return {
        "robochaos": __version__,
        "git_commit": git_commit(),
        "python": platform.python_version(),
        "numpy": numpy.__version__,
        "scipy": scipy.__version__,
        "engine": engine(),
    }
