"""Periodic orbits of a forced system as a BranchProblem: G = phi_kT(x; p) - x, the spectrum the
Floquet multipliers; folds at +1, period doublings at -1, Neimark-Sacker points where a complex
pair crosses the unit circle; on a symmetric orbit a +1 crossing is a fold or, where the
half-period map's multiplier is -1, a symmetry-breaking pitchfork."""

from __future__ import annotations

import math

import numpy as np

from .. import status as st
from ..model import Model, ParameterError
from ..orbit import (
    Shooter,
    check_settings,
    half_period_map,
    halves,
    harmonics,
    limits,
    sampled_harmonics,
    sampled_symmetry,
    sorted_eigvals,
    state_scale,
    symmetry_of,
)
from .normal_form import normal_form
from .problem import is_complex, nearest_pair, pairs_outside

# period-k orbits from this k on are corrected by multiple shooting, one segment a forcing period
SEGMENTS_FROM = 2


class OrbitProblem:
    """Period-k orbits of `model` along parameter `name`, the others fixed."""

    kind = "orbit"

    def __init__(self, model: Model, name: str, fixed: dict, k: int, settings: dict):
        model.parameter(name)
        self.model, self.name, self.fixed, self.k = model, name, dict(fixed), k
        self.parameter_flow = model.sampling is None  # `augmented` (a sampled system's jumps are not in it)
        # (z, the segments' starts, their P and W) of the last corrected and the last accepted point,
        # and (the accepted z, its segments' tangents, their curvature)
        self._converged: tuple | None = None
        self._accepted: tuple | None = None
        self._tangents: tuple | None = None
        self.s = check_settings(settings)
        if model.period(model.constants(fixed)) is None:
            raise ParameterError(
                f"system `{model.name}` declares no forcing period (System.period): "
                "periodic orbits need a periodically forced system"
            )

    def shooter(self, p: float) -> Shooter:
        c = self.model.constants({**self.fixed, self.name: p})
        sh = Shooter(self.model, c, self.k, self.s)
        bad = sh.problem()
        if bad:
            raise ParameterError(bad[1])
        return sh

    def residual(self, x, p):
        """(G, G_x, spectrum) at (x, p), or None where the flow fails."""
        y, Phi, code, _ = self.shooter(p).flow(x)
        if code != st.OK:
            return None
        return y - x, Phi - np.eye(len(x)), sorted_eigvals(Phi)

    def augmented(self, x, p, h):
        """(G, [G_x | G_p], spectrum) from one flow: G_p the flow's derivative in p integrated with
        the variational equations (engine flow_p, df/dp by a forward difference of step h) plus
        f at the end times k dT/dp where the period moves with p; None where the flow fails or
        p + h is not allowed. Not for a sampled system (`parameter_flow` False)."""
        sh = self.shooter(p)
        try:
            cp = self.model.constants({**self.fixed, self.name: p + h})
        except ParameterError:
            return None
        end = sh.t0 + self.k * sh.T
        y, Phi, w, code, _, _ = self.model.kernels.flow_p(sh.c, cp, h, x, sh.t0, end, **limits(sh.s))
        if code != st.OK:
            return None
        period_h = self.model.period(cp)
        if period_h is not None and period_h != sh.T:  # the span moves with p: d/dp phi(t0 + kT(p)) adds f k dT/dp
            w = w + np.asarray(self.model.kernels.rhs(end, y, sh.c)) * self.k * (period_h - sh.T) / h
        return y - x, np.column_stack([Phi - np.eye(len(x)), w]), sorted_eigvals(Phi)

    def arclength_correct(self, z_pred, v, max_iter: int, fd_step: float, noise_share: float):
        """The pseudo-arclength corrector compiled, without the GIL (engine `arclength_correct`, the
        stepper's Newton in C): (z, [G_x | G_p], spectrum, iterations, the residuals), or None where
        it does not converge. A period-k orbit with k >= SEGMENTS_FROM is shot in k segments of one
        forcing period (multiple shooting: Newton converges where the k-period map's multipliers of
        thousands defeat it), the segments' starts predicted along the branch's tangent
        (`segment_starts`); the last flow samples the orbit for `describe`. Not for a sampled system
        (`parameter_flow` False)."""
        try:
            c = self.model.constants({**self.fixed, self.name: float(z_pred[-1])})
        except ParameterError:  # the predictor left the parameter's range: the step is shortened
            return None
        bound = self.model.parameter(self.name)["greater_than"]
        segments = self.k if self.k >= SEGMENTS_FROM else 1
        z, R, Phi, w, iterations, converged, _, _, X, P, W, S = self.model.kernels.arclength_correct(
            c,
            self.model.parameter_names.index(self.name),
            -math.inf if bound is None else float(bound),
            0.0,
            self.k,
            z_pred,
            v,
            tol=float(self.s["tol"]),
            noise_share=noise_share,
            max_iter=max_iter,
            fd_step=fd_step,
            segments=segments,
            starts=self.segment_starts(z_pred, v) if segments > 1 else None,
            samples=int(self.s["samples"]) * self.k // segments,
            **limits(self.s),
        )
        if not converged:
            return None
        self._converged = (z, X, P, W, S)
        return z, np.column_stack([Phi - np.eye(len(w)), w]), sorted_eigvals(Phi), iterations, R

    def segment_starts(self, z_pred, v):
        """The segments' starts for a correction from z_pred along the tangent v: the last accepted
        point's (z, X, P, W) moved by t = (z_pred - z).v along the segments' tangents T_i = D_i v,
        D_0 = [I | 0], D_{i+1} = P_i D_i + [0 | W_i] (the starts' derivatives along the segments'
        flows), + t^2/2 their curvature from the last step's turn of T_i, as the stepper's
        predictor does for x (`predictor`); None before any point (one run from x then). Along the
        branch's tangent the starts move by the step's size; along any other direction, as x's own
        curvature term, D_i grows with the multipliers."""
        if self._accepted is None:
            return None
        z, X, P, W, _ = self._accepted
        n = len(z) - 1
        D = np.hstack([np.eye(n), np.zeros((n, 1))])
        T = np.empty_like(X)
        for i in range(len(X)):
            T[i] = D @ v
            D = P[i] @ D
            D[:, n] += W[i]
        if self._tangents is None or not np.array_equal(self._tangents[0], z):  # a new accepted point
            last = self._tangents
            curvature = (
                np.zeros_like(T) if last is None else (T - last[1]) / max(float(np.linalg.norm(z - last[0])), 1e-300)
            )
            self._tangents = (z, T, curvature)
        t = float((np.asarray(z_pred, dtype=float) - z) @ v)
        return X + t * T + 0.5 * t * t * self._tangents[2]

    def g_only(self, x, p):
        sh = self.shooter(p)
        Y, code, _ = sh.states(x, [sh.t0, sh.t0 + self.k * sh.T])
        return None if code != st.OK else Y[-1] - x

    def tol(self, x) -> float:
        return float(self.s["tol"]) * state_scale(x)

    def describe(self, x, p) -> dict:
        """The orbit's harmonics, amplitude and symmetry: from the samples of the compiled
        corrector's last flow where x is the point it accepted (no flow), else by their own flows."""
        sh, nh = self.shooter(p), self.k * int(self.s["harmonics"])
        got = self._accepted if _holds(self._accepted, x, p) else None
        if got is not None and got[4] is not None:
            symmetric = sampled_symmetry(sh, x, got[4])
            H, amp = sampled_harmonics(got[4], nh)
        else:
            symmetric, _ = symmetry_of(sh, x)
            H, amp = harmonics(sh, x, nh, int(self.s["samples"]), bool(symmetric))
        return {"amplitude": amp, "harmonics": H[:, self.k :: self.k], "symmetric": symmetric}

    @staticmethod
    def is_stable(spectrum) -> bool:
        return bool(np.max(np.abs(spectrum)) < 1)

    @staticmethod
    def tests(spectrum) -> dict:
        """Test functions whose sign change marks an event: det(Phi - I), det(Phi + I), and the number
        of complex multipliers outside the unit circle (past problem.py's NEUTRAL_BAND)."""
        mu = spectrum
        return {
            "fold": float(np.prod(mu - 1).real),
            "period_doubling": float(np.prod(mu + 1).real),
            "neimark_sacker": pairs_outside(mu),
        }

    @staticmethod
    def critical(kind, spectrum):
        """(index of the critical multiplier, a smooth test that changes sign at the crossing): for a
        fold or a period doubling det(Phi -+ I) / prod(1 + |mu|) and the real multiplier nearest +1
        or -1 (a complex pair can meet on the real axis and split across +1: the determinant sees
        that, the distance of one multiplier does not); for Neimark-Sacker `nearest_pair`'s (the
        complex multiplier nearest the unit circle)."""
        mu = spectrum
        cplx = is_complex(mu)
        if kind in ("fold", "period_doubling"):
            target = 1.0 if kind == "fold" else -1.0
            d = np.where(cplx, np.inf, np.abs(mu.real - target))
            return int(np.argmin(d)), float((np.prod(mu - target) / np.prod(1 + np.abs(mu))).real)
        return nearest_pair(mu)

    @staticmethod
    def distance(kind, mu) -> float:
        """How far the critical multiplier is from its crossing (the located event's accuracy)."""
        return float(abs(mu - 1) if kind == "fold" else abs(mu + 1) if kind == "period_doubling" else abs(abs(mu) - 1))

    def accept(self, x, p) -> None:
        """The accepted point's segments (multiple shooting) predict the next correction's; its
        samples give its description."""
        self._accepted = self._converged if _holds(self._converged, x, p) else None

    @staticmethod
    def degeneracies(x, p, steps=(1,)) -> dict:
        """None along one parameter (a branch's events are of codimension 1)."""
        return {}

    def normal_form(self, kind, x, p):
        """The event's normal-form coefficient and criticality (normal_form.py); a pitchfork of a
        half-period symmetric orbit through its half-period map's period doubling."""
        sh = self.shooter(p)
        return normal_form(sh, kind, x, half=kind == "pitchfork" and halves(sh))

    def classify(self, kind, x, p, was_symmetric) -> str:
        """On a symmetric branch, a +1 crossing is a pitchfork where the half-period map's multiplier
        is -1, a fold where it is +1 (under a spatial symmetry: a pitchfork where the critical
        eigenvector is antisymmetric, S v = -v). (At the crossing itself the orbit's symmetry is not pinned:
        G cannot see an asymmetric change along H's -1 eigenvector, so the branch's flag decides.)"""
        if kind == "fold" and was_symmetric:
            sh, sym = self.shooter(p), self.model.symmetry
            if sym is not None and sym["shift"] == 0:
                _, Phi, code, _ = sh.flow(x)
                if code == st.OK:
                    w, V = np.linalg.eig(Phi)
                    v = V[:, int(np.argmin(np.abs(w - 1)))]
                    S = sh.signs()
                    if np.linalg.norm(S * v + v) < np.linalg.norm(S * v - v):
                        return "pitchfork"
                return kind
            half = half_period_map(sh, x)
            if half is not None and np.min(np.abs(half[1] + 1)) < np.min(np.abs(half[1] - 1)):
                return "pitchfork"
        return kind

    def matrix(self, x, p):
        """The linearisation whose eigenvector at an event is the critical direction."""
        r = self.residual(x, p)
        return r[1] + np.eye(len(x))


def _holds(kept: tuple | None, x, p) -> bool:
    """Whether a kept correction (z, ...) is the point (x, p)."""
    return kept is not None and kept[0][-1] == p and np.array_equal(kept[0][:-1], x)
