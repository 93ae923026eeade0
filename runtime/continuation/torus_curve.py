"""Neimark-Sacker curves of period-k orbits in two parameters: the minimally augmented system of
curve.py with M = DP ^ DP - I (the wedge square's eigenvalues are the products mu_i mu_j, so M is
singular where a complex pair is on the unit circle; also at a neutral saddle of the map,
mu_i mu_j = 1 real, where the spectrum shows no pair on the circle). The curve's pair is the
two multipliers whose product is nearest 1, and kappa = Re(mu + 1/mu) / 2 of it (cos theta while
the pair is on the circle, (mu + 1/mu) / 2 once it is a real neutral saddle: MatCont's test,
smooth through the ends of the complex part) names the strong resonances 1:1 (kappa = 1, the pair
meets at +1), 1:2 (-1), 1:3 (-1/2) and 1:4 (0); another multiplier through +1 or -1, or a second
pair through the circle, the fold-, flip- and double Neimark-Sacker points."""

from __future__ import annotations

import itertools

import numpy as np

from .. import status as st
from ..model import Model
from ..orbit import check_settings
from .curve import CurveProblem
from .problem import is_complex
from .wedge import wedge_square

RESONANCES = {"resonance_1_1": 1.0, "resonance_1_2": -1.0, "resonance_1_3": -0.5, "resonance_1_4": 0.0}  # kappa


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
        """The curve's pair: the two multipliers whose product is nearest 1 (a complex pair first
        where two are as near), the one with the larger imaginary part (or modulus) first."""
        i, j = min(
            itertools.combinations(range(len(spectrum)), 2),
            key=lambda p: (abs(spectrum[p[0]] * spectrum[p[1]] - 1), not is_complex(spectrum[list(p)]).all()),
        )
        return sorted((i, j), key=lambda k: (-spectrum[k].imag, -abs(spectrum[k])))

    def critical_index(self, spectrum) -> int:
        return self.excluded(spectrum)[0]

    def crossings(self) -> dict:
        return {"fold_neimark_sacker": 1.0, "flip_neimark_sacker": -1.0}

    def tests(self, spectrum) -> dict:
        """kappa against the strong resonances, and the other multipliers' tests."""
        k = _kappa(spectrum[self.critical_index(spectrum)])
        return {**{name: k - value for name, value in RESONANCES.items()}, **super().tests(spectrum)}

    def critical(self, kind, spectrum):
        if kind in RESONANCES:
            i = self.critical_index(spectrum)
            return i, _kappa(spectrum[i]) - RESONANCES[kind]
        return super().critical(kind, spectrum)

    def distance(self, kind, mu) -> float:
        return abs(_kappa(mu) - RESONANCES[kind]) if kind in RESONANCES else super().distance(kind, mu)


def _kappa(mu) -> float:
    """Re(mu + 1/mu) / 2: cos theta of a multiplier on the unit circle, (mu + 1/mu) / 2 of a neutral
    saddle's (its partner is 1/mu)."""
    return float(((mu + 1 / mu) / 2).real)
