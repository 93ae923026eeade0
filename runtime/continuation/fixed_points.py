"""Fixed points of an autonomous system (a slow flow) as a BranchProblem: G = f(x; p), the spectrum
the Jacobian's eigenvalues; folds at 0, Hopf points where a complex pair crosses the imaginary axis."""

from __future__ import annotations

import numpy as np

from ..model import Model, ParameterError
from ..orbit import state_scale
from .normal_form import vector_field_form
from .problem import is_complex


class FixedPointProblem:
    """Fixed points of an autonomous `model` (a slow flow) along parameter `name`."""

    kind = "fixed_point"

    def __init__(self, model: Model, name: str, fixed: dict, settings: dict):
        model.parameter(name)
        unknown = sorted(set(settings) - {"tol"})
        if unknown:
            raise ParameterError(f"unknown fixed-point setting {', '.join(unknown)}; allowed: tol")
        self.model, self.name, self.fixed, self.k = model, name, dict(fixed), 0
        self.s = {"tol": float(settings.get("tol", 1e-10))}

    def _c(self, p):
        return self.model.constants({**self.fixed, self.name: p})

    def residual(self, x, p):
        c = self._c(p)
        G = self.model.kernels.rhs(0.0, x, c)
        J = self.model.kernels.jacobian(0.0, x, c)
        if not (np.all(np.isfinite(G)) and np.all(np.isfinite(J))):
            return None
        return G, J, sorted_eigvals_flow(J)

    def g_only(self, x, p):
        G = self.model.kernels.rhs(0.0, x, self._c(p))
        return G if np.all(np.isfinite(G)) else None

    def tol(self, x) -> float:
        return self.s["tol"] * state_scale(x)

    def describe(self, x, p) -> dict:
        return {"amplitude": np.abs(x), "harmonics": np.empty((len(x), 0)), "symmetric": None}

    @staticmethod
    def is_stable(spectrum) -> bool:
        return bool(np.max(spectrum.real) < 0)

    @staticmethod
    def tests(spectrum) -> dict:
        lam = spectrum
        cplx = is_complex(lam)
        return {"fold": float(np.prod(lam).real), "hopf": int(np.sum(cplx & (lam.real > 0)))}

    @staticmethod
    def critical(kind, spectrum):
        lam = spectrum
        if kind == "fold":
            i = int(np.argmin(np.abs(lam)))
            return i, float(lam[i].real)
        cplx = is_complex(lam)
        d = np.where(cplx, np.abs(lam.real), np.inf)
        i = int(np.argmin(d))
        return i, float(lam[i].real)

    @staticmethod
    def distance(kind, lam) -> float:
        return float(abs(lam) if kind == "fold" else abs(lam.real))

    def accept(self, x, p) -> None:
        """Nothing to renew at an accepted point."""

    @staticmethod
    def degeneracies(x, p, steps=(1,)) -> dict:
        """None along one parameter (a branch's events are of codimension 1)."""
        return {}

    def normal_form(self, kind, x, p):
        """The fold's coefficient or the Hopf point's first Lyapunov coefficient (normal_form.py)."""
        return vector_field_form(self.model, self._c(p), kind, x)

    def classify(self, kind, x, p, was_symmetric) -> str:
        return kind

    def matrix(self, x, p):
        return self.residual(x, p)[1]


def sorted_eigvals_flow(J) -> np.ndarray:
    w = np.linalg.eigvals(J)
    return w[np.lexsort((-w.imag, -w.real))]
