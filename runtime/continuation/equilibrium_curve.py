"""Fold and Hopf curves of the equilibria of an autonomous system (a slow flow) in two parameters:
the minimally augmented system of curve.py with f(x) = 0 for P(x) - x = 0 and, for g, the
bordered Jacobian J (a fold: an eigenvalue 0) or the bordered bialternate product 2J (.) I
(a Hopf point: its eigenvalues are the sums lambda_i + lambda_j, so it is singular where a pair
is +-i omega; also at a neutral saddle, lambda_i = -lambda_j real, which the spectrum along the
curve shows: a Hopf point has a complex pair on the imaginary axis).
So the slow flow's prediction of a boundary can be drawn beside the full equations' curve."""

from __future__ import annotations

import numpy as np

from ..model import Model
from .curve import CurveProblem
from .fixed_points import sorted_eigvals_flow
from .normal_form import field_coefficients
from .problem import is_complex
from .wedge import bialternate

CURVES = ("fold", "hopf")


class EquilibriumCurveProblem(CurveProblem):
    """The fold or Hopf curve of an autonomous `model`'s equilibria in (free, name)."""

    fold_at = 0.0

    def __init__(self, model: Model, curve: str, free: str, name: str, fixed: dict, settings: dict, fd_step: float):
        self.set_up(model, curve, CURVES, free, name, fixed, 0)
        self.s, self.fd, self.codim2 = {"tol": float(settings.get("tol", 1e-10))}, float(fd_step), True
        self.half, self.keep = False, np.arange(model.n)
        self.start_tracking()

    def _c(self, z, p2):
        return self.model.constants({**self.fixed, self.free: z[-1], self.name: p2})

    def _map(self, z, p2):
        """(f, the bordered matrix M, J) at (z, p2), or None where f is not finite."""
        c, x = self._c(z, p2), self.state(z)
        f = self.model.kernels.rhs(0.0, x, c)
        J = self.model.kernels.jacobian(0.0, x, c)
        if not (np.all(np.isfinite(f)) and np.all(np.isfinite(J))):
            return None
        return f, (J if self.curve == "fold" else bialternate(J)), J

    def jacobian_x(self, D) -> np.ndarray:
        return D

    def spectrum(self, D) -> np.ndarray:
        return sorted_eigvals_flow(D)

    def critical_index(self, spectrum) -> int:
        """The eigenvalue on its crossing: the one nearest 0 (fold), the one of the critical pair
        with Im >= 0 (Hopf)."""
        if self.curve == "fold":
            return int(np.argmin(np.abs(spectrum)))
        return _pair(spectrum)[0]

    def excluded(self, spectrum) -> list[int]:
        """The critical eigenvalue, or a Hopf curve's pair."""
        return [self.critical_index(spectrum)] if self.curve == "fold" else list(_pair(spectrum))

    def is_stable(self, spectrum) -> bool:
        """Whether every other eigenvalue is in the left half plane."""
        return bool(np.all(self.others(spectrum)[1].real < 0))

    def tests(self, spectrum) -> dict:
        """Bogdanov-Takens and fold-Hopf points, and a Hopf curve's double Hopf points (module
        docstring): real products that change sign, and counts of pairs right of the axis."""
        others = self.others(spectrum)[1]
        right = int(np.sum(is_complex(others) & (others.real > 0)))
        if self.curve == "fold":
            return {"bogdanov_takens": float(np.prod(others).real), "fold_hopf": right}
        i, j = _pair(spectrum)
        return {
            "bogdanov_takens": float((spectrum[i] * spectrum[j]).real),
            "fold_hopf": float(np.prod(others).real),
            "double_hopf": right,
        }

    def critical(self, kind, spectrum):
        """(index, a smooth test): the curve's own eigenvalue (its real part; a Hopf curve's
        Bogdanov-Takens point: the pair's product), or the other real eigenvalue nearest 0, or the
        other complex one nearest the axis (its real part)."""
        if kind == "bogdanov_takens" and self.curve == "hopf":
            i, j = _pair(spectrum)
            return i, float((spectrum[i] * spectrum[j]).real)
        if kind in (self.curve, self.degeneracy):
            i = self.critical_index(spectrum)
            return i, float(spectrum[i].real)
        rest, others = self.others(spectrum)
        pair = kind == "double_hopf" or (kind == "fold_hopf" and self.curve == "fold")
        cplx = is_complex(others)
        d = np.where(cplx if pair else ~cplx, np.abs(others.real), np.inf)
        k = int(np.argmin(d))
        return rest[k], float(others[k].real)

    def distance(self, kind, lam) -> float:
        """|omega| of a Hopf curve's pair at a Bogdanov-Takens point, else |Re lambda|."""
        return float(abs(lam) if kind == "bogdanov_takens" and self.curve == "hopf" else abs(lam.real))

    def coefficients(self, z, p2, steps) -> tuple:
        """The fold's a or the Hopf point's l1 at each multiple of the difference step (nan on a
        neutral saddle)."""
        return field_coefficients(self.model, self._c(z, p2), self.curve, self.state(z), self._orient, steps)

    def describe(self, z, p2) -> dict:
        x = self.state(z)
        return {"amplitude": np.abs(x), "harmonics": np.empty((len(x), 0)), "symmetric": None}


def _pair(spectrum) -> tuple[int, int]:
    """The two eigenvalues whose sum is nearest 0 (a Hopf pair +-i omega, a neutral saddle's
    +-lambda), the one with Im >= 0 first."""
    n = len(spectrum)
    i, j = min(
        ((a, b) for a in range(n) for b in range(a + 1, n)), key=lambda ab: abs(spectrum[ab[0]] + spectrum[ab[1]])
    )
    return (i, j) if spectrum[i].imag >= spectrum[j].imag else (j, i)
