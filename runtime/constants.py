"""A system's derived constants without compiling its kernels: the generated constants.py (the same
expressions as the kernels' _derived, in plain Python), for reading coefficients at once
(`robochaos coefficients`) where a first compile would take a minute."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np

from ..base.paths import module_from_file

CONSTANTS_FILE = "constants.py"


def real_root(c, first: int, degree: int, k: int) -> float:
    """The k-th largest root of c[first] + c[first + 1] x + ... + c[first + degree] x^degree, NaN
    unless every root is real (as the kernels' root finder, runtime/roots.pxi)."""
    coefficients = np.asarray(c[first : first + degree + 1], dtype=float)[::-1]
    if not np.all(np.isfinite(coefficients)) or coefficients[0] == 0:
        return float("nan")
    roots = np.roots(coefficients)
    scale = max(1.0, float(np.max(np.abs(roots))))
    if np.any(np.abs(roots.imag) > 1e-7 * scale):
        return float("nan")
    return float(np.sort(roots.real)[::-1][k - 1])


@cache
def _module(path: str, mtime_ns: int):
    """The generated module, loaded once per version of the file (a system derived again reloads)."""
    return module_from_file(f"robochaos_constants_{abs(hash((path, mtime_ns)))}", path)


def _generated(directory):
    path = Path(directory) / CONSTANTS_FILE
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: regenerate the system (make derive, or derive its file again)")
    return _module(str(path), path.stat().st_mtime_ns)


def derived(directory, parameters) -> np.ndarray:
    """The constant vector of the system generated into `directory` at the parameter vector."""
    with np.errstate(all="ignore"):
        return np.asarray(_generated(directory).derived(parameters, real_root), dtype=float)


def starts(directory, c) -> np.ndarray:
    """The system's named starting states at the constant vector c, shape (starts, states)."""
    with np.errstate(all="ignore"):
        return np.asarray(_generated(directory).starts(np.asarray(c, dtype=float)), dtype=float)
