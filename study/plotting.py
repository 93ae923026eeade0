"""What every figure of the study shares: how it is saved, and the colour scale of the largest
Lyapunov exponent."""

from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

import numpy as np

DPI = 300  # print resolution; a PDF (vector) is written beside every PNG
DRAFT_DPI = 100  # the quick job's figures (`figures --quick`): a draft PNG, no PDF
_draft = [False]
LAMBDA_MIN_SCALE = 0.05  # the exponent's colour scale never ends below this (per unit tau)


def save(fig, path: Path) -> None:
    """The figure as `path` (PNG, 300 dpi) and the same name with .pdf; inside `drafts()`, the PNG
    alone at DRAFT_DPI (print quality costs a third of the quick job)."""
    path = Path(path)
    fig.savefig(path, dpi=DRAFT_DPI if _draft[0] else DPI)
    if not _draft[0]:
        fig.savefig(path.with_suffix(".pdf"))


@contextmanager
def drafts(on: bool = True):
    """Figures saved inside are drafts (where `on`)."""
    before, _draft[0] = _draft[0], on
    try:
        yield
    finally:
        _draft[0] = before


def lambda_norm(values):
    """A diverging scale centred at zero and clipped at the largest positive exponent (at least
    LAMBDA_MIN_SCALE): chaos (0.05-0.4 on the paper's maps) shows dark red, while the stable
    exponents, down to -3, saturate blue instead of washing the chaotic ones out."""
    from matplotlib.colors import TwoSlopeNorm

    v = np.asarray(values, dtype=float)
    pos = v[np.isfinite(v) & (v > 0)]
    lim = max(float(pos.max()) if pos.size else 0.0, LAMBDA_MIN_SCALE)
    return TwoSlopeNorm(0.0, -lim, lim)
