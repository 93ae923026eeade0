"""The preview: every kernel function in plain Python over a system's generated equations.py, so
that any command runs at once, without a compiler, slower (a first look at a new system; the
compiled kernels are the same algorithm, line for line). Switched on with `robochaos.preview()`,
`--preview` or $ROBOCHAOS_PREVIEW (robochaos.base.preview)."""

from __future__ import annotations

from functools import cache
from pathlib import Path

from ...base.paths import module_from_file
from .. import constants
from .engine import Engine

EQUATIONS_FILE = "equations.py"


@cache
def _engine(directory: str, mtime_ns: int, n_parameters: int, name: str) -> Engine:
    path = Path(directory) / EQUATIONS_FILE
    eq = module_from_file(f"robochaos_preview_{abs(hash((directory, mtime_ns)))}", path)
    return Engine(eq, lambda p: constants.derived(directory, p), n_parameters, f"preview:{name}")


def load(directory, n_parameters: int, name: str) -> Engine:
    """The preview's kernels of the system generated into `directory` (reloaded once it is derived again)."""
    path = Path(directory) / EQUATIONS_FILE
    if not path.is_file():
        raise FileNotFoundError(
            f"{path} is missing: regenerate the system (make derive, or derive its file again) for the preview"
        )
    return _engine(str(Path(directory)), path.stat().st_mtime_ns, n_parameters, name)
