"""Limit cycles of an autonomous system as a BranchProblem: the unknowns are the cycle's state x on
its section and its period T, the equations phi_T(x; p) - x = 0 and the Poincare phase condition
<f(x_ref), x - x_ref> = 0 (runtime/cycles.py), with x_ref the last accepted point's state, so
that the section moves with the branch (AUTO's and MatCont's practice). The Jacobian in (x, T) is
[[M - I, f(phi_T(x))], [f(x_ref)^T, 0]], M the monodromy matrix from the compiled variational
equations. The spectrum a branch records is the n - 1 multipliers besides the trivial one (the
one whose eigenvector is the flow's direction), so a cycle's folds, period doublings and
Neimark-Sacker points are detected, located and named by the same test functions as a forced
orbit's (orbits.py).

`hopf_start` is the switch at a Hopf point of an equilibrium branch onto the born cycle: the
corrector from the equilibrium moved by h Re(q) along the critical eigenvector q, with the period
2 pi / omega, h doubled from SWITCH_FIRST of the state's size until Newton lands on a cycle (off
the equilibrium), so the cycle's first point lies within O(h^2) of the Hopf point in the
parameter."""

from __future__ import annotations

import math

import numpy as np

from .. import status as st
from ..cycles import trivial_index
from ..model import Model, ParameterError
from ..orbit import check_settings, limits, sorted_eigvals, state_scale
from .orbits import OrbitProblem
from .problem import Event, Known
from .switching import SWITCH_FIRST, SWITCH_TRIES


class CycleProblem:
    """Limit cycles of the autonomous `model` along parameter `name`, the others fixed."""

    kind = "cycle"
    # the phase condition's section moves to each accepted cycle (`accept`): consecutive points'
    # tangents are not those of one curve, so the stepper neither estimates a curvature from them
    # nor takes their turn for a jump (arclength.py)
    one_curve = False

    def __init__(self, model: Model, name: str, fixed: dict, settings: dict):
        model.parameter(name)
        self.model, self.name, self.fixed, self.k = model, name, dict(fixed), 1
        self.s = check_settings(settings)
        if model.period(model.constants(fixed)) is not None:
            raise ParameterError(
                f"system `{model.name}` is periodically forced (System.period): its orbits are continued as "
                "kind='orbit'; kind='cycle' is for the limit cycles of an autonomous system"
            )
        self.ref: tuple[np.ndarray, np.ndarray] | None = None

    def _c(self, p):
        return self.model.constants({**self.fixed, self.name: p})

    def _shoot(self, u, p):
        """(x, T, phi_T(x), M, c), or None where T <= 0 or the flow fails."""
        x, T = np.asarray(u[:-1], dtype=float), float(u[-1])
        if not T > 0:
            return None
        c = self._c(p)
        y, M, code, *_ = self.model.kernels.flow(c, x, 0.0, T, **limits(self.s))
        return None if code != st.OK else (x, T, np.asarray(y), np.asarray(M), c)

    def _G(self, x, y, c) -> np.ndarray:
        """(phi_T(x) - x, the phase condition), the section through the first state seen where none is set."""
        if self.ref is None:
            self.ref = (x.copy(), np.asarray(self.model.kernels.rhs(0.0, x, c)))
        x_ref, f_ref = self.ref
        return np.append(y - x, f_ref @ (x - x_ref))

    def residual(self, u, p):
        """(G, G_(x,T), the non-trivial multipliers) at (u, p), or None where the flow fails."""
        r = self._shoot(u, p)
        if r is None:
            return None
        x, T, y, M, c = r
        G = self._G(x, y, c)
        assert self.ref is not None
        n = len(x)
        J = np.zeros((n + 1, n + 1))
        J[:n, :n], J[:n, n], J[n, :n] = M - np.eye(n), self.model.kernels.rhs(T, y, c), self.ref[1]
        return G, J, self.spectrum(M, x, c)

    def spectrum(self, M, x, c) -> np.ndarray:
        """The multipliers but the trivial one."""
        mult = sorted_eigvals(M)
        return np.delete(mult, trivial_index(mult, M, np.asarray(self.model.kernels.rhs(0.0, x, c))))

    def g_only(self, u, p):
        """G alone, by the flow without its variational equations."""
        x, T = np.asarray(u[:-1], dtype=float), float(u[-1])
        if not T > 0:
            return None
        c = self._c(p)
        lim = limits(self.s)
        Y, code, *_ = self.model.kernels.integrate(
            c, x, [0.0, T], lim["rtol"], lim["atol"], max_norm=lim["max_norm"], max_steps=lim["max_steps"]
        )
        return None if code != st.OK else self._G(x, np.asarray(Y[-1]), c)

    def tol(self, u) -> float:
        return float(self.s["tol"]) * state_scale(u[:-1])

    def describe(self, u, p) -> dict:
        """Max |x_i| over the cycle and its harmonics (of 1/T)."""
        x, T = np.asarray(u[:-1], dtype=float), float(u[-1])
        F, amp, *_ = self.model.kernels.harmonics(
            self._c(p), x, 0.0, T, int(self.s["samples"]), int(self.s["harmonics"]), None, **limits(self.s)
        )
        return {"amplitude": amp, "harmonics": F[:, 1:], "symmetric": None}

    is_stable = staticmethod(OrbitProblem.is_stable)
    tests = staticmethod(OrbitProblem.tests)
    critical = staticmethod(OrbitProblem.critical)
    distance = staticmethod(OrbitProblem.distance)

    @staticmethod
    def degeneracies(x, p, steps=(1,)) -> dict:
        """None along one parameter."""
        return {}

    def accept(self, u, p) -> None:
        """The section moves to the accepted cycle's state."""
        x = np.asarray(u[:-1], dtype=float)
        self.ref = (x.copy(), np.asarray(self.model.kernels.rhs(0.0, x, self._c(p))))

    @staticmethod
    def normal_form(kind, x, p):
        """No criticality of a cycle's events yet (the period map on the section)."""
        return math.nan, math.nan, ""

    @staticmethod
    def classify(kind, x, p, was_symmetric) -> str:
        """No symmetry is analysed on cycles: a multiplier +1 is a fold (or an unnamed pitchfork)."""
        return kind

    def matrix(self, u, p):
        """The monodromy matrix (its eigenvector at an event: the critical direction)."""
        r = self._shoot(u, p)
        return np.full((len(u) - 1, len(u) - 1), np.nan) if r is None else r[3]


def hopf_start(problem: CycleProblem, stepper, event: Event) -> Known | None:
    """The born cycle's first point from a Hopf `event` of an equilibrium branch of the same system
    (module doc), as a Known with the direction it leaves in; None where Newton lands on none."""
    if event.kind != "hopf":
        raise ParameterError(f"a cycle branch starts from a hopf event of a fixed-point branch, got {event.kind!r}")
    x_star, p_h = np.asarray(event.state, dtype=float), float(event.value)
    J = problem.model.kernels.jacobian(0.0, x_star, problem._c(p_h))
    w, V = np.linalg.eig(J)
    i = int(np.argmin(np.where(w.imag > 1e-12, np.abs(w.real), np.inf)))
    if not w[i].imag > 1e-12:
        raise ParameterError(f"no complex pair at the Hopf point {problem.name} = {p_h:.6g}")
    q = np.real(V[:, i])
    q /= np.linalg.norm(q)
    T_h = 2 * math.pi / float(w[i].imag)
    v = np.append(q, [0.0, 0.0])
    h = SWITCH_FIRST * state_scale(x_star)
    for _ in range(SWITCH_TRIES):
        z_pred = np.append(x_star + h * q, [T_h, p_h])
        problem.ref = None  # the section through the predicted state
        out = stepper.correct(z_pred, v)
        if out is not None:
            z = out[0]
            off = np.max(np.abs(z[:-2] - x_star)) > 0.1 * h
            if off and abs(z[-2] / T_h - 1) < 0.5:
                problem.accept(z[:-1], z[-1])
                return Known(z[:-1], float(z[-1]), direction=z - np.append(x_star, [T_h, p_h]))
        h *= 2
    return None
