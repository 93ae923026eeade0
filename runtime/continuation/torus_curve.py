"""Neimark-Sacker curves of period-k orbits in two parameters: the minimally augmented system of
curve.py with M = DP ^ DP - I (the wedge square's eigenvalues are the products mu_i mu_j, so M is
singular where a complex pair is on the unit circle; also at a neutral saddle of the map,
mu_i mu_j = 1 real, where the spectrum shows no pair on the circle). On the curve the pair's
angle theta names the strong resonances 1:3 (theta = 2 pi / 3) and 1:4 (pi / 2), and another
multiplier through +1 or -1, or a second pair through the circle, the fold-, flip- and double
Neimark-Sacker points."""

from __future__ import annotations

import math

import numpy as np

from .. import status as st
from ..model import Model
from ..orbit import check_settings
from .curve import CurveProblem
from .problem import is_complex
from .wedge import wedge_square

RESONANCES = {"resonance_1_3": -0.5, "resonance_1_4": 0.0}  # cos theta at each


class NeimarkSackerCurveProblem(CurveProblem):
    """The Neimark-Sacker curve of period-k orbits of `model` in (free, name)."""

    def __init__(self, model: Model, free: str, name: str, fixed: dict, k: int, settings: dict, fd_step: float):
        self.set_up(model, "neimark_sacker", ("neimark_sacker",), free, name, fixed, k)
        self.s, self.fd, self.codim2 = check_settings(settings), float(fd_step), True
        self.half, self.keep = False, np.arange(model.n)
        self.start_tracking()

    def _map(self, z, p2):
        """(G, DP ^ DP - I, DP) at (z, p2), or None where the flow fails."""
        x = self.state(z)
        y, D, code, _ = self.shooter(z[-1], p2).flow(x)
        if code != st.OK:
            return None
        W = wedge_square(D)
        return y - x, W - np.eye(len(W)), D

    def excluded(self, spectrum) -> list[int]:
        """The indices of the complex pair nearest the unit circle (both), or [] if none."""
        cplx = is_complex(spectrum) & (spectrum.imag > 0)
        if not cplx.any():
            return []
        i = int(np.argmin(np.where(cplx, np.abs(np.abs(spectrum) - 1), np.inf)))
        return [i, int(np.argmin(np.abs(spectrum - np.conj(spectrum[i]))))]

    def critical_index(self, spectrum) -> int:
        pair = self.excluded(spectrum)
        return pair[0] if pair else int(np.argmin(np.abs(np.abs(spectrum) - 1)))

    def crossings(self) -> dict:
        return {"fold_neimark_sacker": 1.0, "flip_neimark_sacker": -1.0}

    def tests(self, spectrum) -> dict:
        """cos theta against the 1:3 and 1:4 resonances, and the other multipliers' tests."""
        c = _cos(spectrum[self.critical_index(spectrum)]) if self.excluded(spectrum) else math.nan
        return {**{name: c - value for name, value in RESONANCES.items()}, **super().tests(spectrum)}

    def critical(self, kind, spectrum):
        if kind in RESONANCES:
            i = self.critical_index(spectrum)
            return i, _cos(spectrum[i]) - RESONANCES[kind]
        return super().critical(kind, spectrum)

    def distance(self, kind, mu) -> float:
        return abs(_cos(mu) - RESONANCES[kind]) if kind in RESONANCES else super().distance(kind, mu)


def _cos(mu) -> float:
    """cos of the multiplier's angle."""
    return math.cos(math.atan2(mu.imag, mu.real))
