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
    sorted_eigvals,
    state_scale,
    symmetry_of,
)
from .normal_form import normal_form
from .problem import is_complex


class OrbitProblem:
    """Period-k orbits of `model` along parameter `name`, the others fixed."""

    kind = "orbit"

    def __init__(self, model: Model, name: str, fixed: dict, k: int, settings: dict):
        model.parameter(name)
        self.model, self.name, self.fixed, self.k = model, name, dict(fixed), k
        self.parameter_flow = model.sampling is None  # `augmented` (a sampled system's jumps are not in it)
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
        stepper's Newton in C): (z, [G_x | G_p], spectrum, iterations, G), or None where it does not
        converge. Not for a sampled system (`parameter_flow` False)."""
        try:
            c = self.model.constants({**self.fixed, self.name: float(z_pred[-1])})
        except ParameterError:  # the predictor left the parameter's range: the step is shortened
            return None
        bound = self.model.parameter(self.name)["greater_than"]
        z, G, Phi, w, iterations, converged, _, _ = self.model.kernels.arclength_correct(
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
            **limits(self.s),
        )
        if not converged:
            return None
        return z, np.column_stack([Phi - np.eye(len(G)), w]), sorted_eigvals(Phi), iterations, G

    def g_only(self, x, p):
        sh = self.shooter(p)
        Y, code, _ = sh.states(x, [sh.t0, sh.t0 + self.k * sh.T])
        return None if code != st.OK else Y[-1] - x

    def tol(self, x) -> float:
        return float(self.s["tol"]) * state_scale(x)

    def describe(self, x, p) -> dict:
        sh = self.shooter(p)
        symmetric, _ = symmetry_of(sh, x)
        H, amp = harmonics(sh, x, self.k * int(self.s["harmonics"]), int(self.s["samples"]), bool(symmetric))
        return {"amplitude": amp, "harmonics": H[:, self.k :: self.k], "symmetric": symmetric}

    @staticmethod
    def is_stable(spectrum) -> bool:
        return bool(np.max(np.abs(spectrum)) < 1)

    @staticmethod
    def tests(spectrum) -> dict:
        """Test functions whose sign change marks an event: det(Phi - I), det(Phi + I), and the number
        of complex multipliers outside the unit circle."""
        mu = spectrum
        cplx = is_complex(mu)
        return {
            "fold": float(np.prod(mu - 1).real),
            "period_doubling": float(np.prod(mu + 1).real),
            "neimark_sacker": int(np.sum(cplx & (np.abs(mu) > 1))),
        }

    @staticmethod
    def critical(kind, spectrum):
        """(index of the critical multiplier, a smooth test that changes sign at the crossing): for a
        fold or a period doubling det(Phi -+ I) / prod(1 + |mu|) and the real multiplier nearest +1
        or -1 (a complex pair can meet on the real axis and split across +1: the determinant sees
        that, the distance of one multiplier does not); for Neimark-Sacker |mu| - 1 of the complex
        multiplier nearest the unit circle."""
        mu = spectrum
        cplx = is_complex(mu)
        if kind in ("fold", "period_doubling"):
            target = 1.0 if kind == "fold" else -1.0
            d = np.where(cplx, np.inf, np.abs(mu.real - target))
            return int(np.argmin(d)), float((np.prod(mu - target) / np.prod(1 + np.abs(mu))).real)
        d = np.where(cplx, np.abs(np.abs(mu) - 1), np.inf)
        i = int(np.argmin(d))
        return i, (float(abs(mu[i]) - 1) if np.isfinite(d[i]) else math.nan)

    @staticmethod
    def distance(kind, mu) -> float:
        """How far the critical multiplier is from its crossing (the located event's accuracy)."""
        return float(abs(mu - 1) if kind == "fold" else abs(mu + 1) if kind == "period_doubling" else abs(abs(mu) - 1))

    def accept(self, x, p) -> None:
        """Nothing to renew at an accepted point."""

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
