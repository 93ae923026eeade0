"""The preview's integrator: the engine's Dormand-Prince 5(4) (runtime/engine/integrator.pxi) line
for line in Python, with the same step control, step budget, error norm, dense output and status
codes, so that a preview takes the same steps as a compiled run up to rounding."""

from __future__ import annotations

import math

import numpy as np

from ..settings import BUDGET_TIME
from ..status import CODES

ST = {name.upper(): code for code, (name, _) in CODES.items()}

# Dormand-Prince 5(4) tableau, its error weights and its continuous extension (CONTD5)
C2, C3, C4, C5 = 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9
A21 = 1.0 / 5
A31, A32 = 3.0 / 40, 9.0 / 40
A41, A42, A43 = 44.0 / 45, -56.0 / 15, 32.0 / 9
A51, A52, A53, A54 = 19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729
A61, A62, A63, A64, A65 = 9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656
A71, A73, A74, A75, A76 = 35.0 / 384, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84
E1, E3, E4, E5, E6, E7 = 71.0 / 57600, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525, -1.0 / 40
D1, D3 = -12715105075.0 / 11282082432, 87487479700.0 / 32700410799
D4, D5 = -10690763975.0 / 1880347072, 701980252875.0 / 199316789632
D6, D7 = -1453857185.0 / 822651844, 69997945.0 / 29380423
SAFETY, FAC_MIN, FAC_MAX = 0.9, 0.2, 10.0
EPS = 2.220446049250313e-16
BUDGET_PACE, BUDGET_FLOOR = 2.0, 1.0 / 16


def _sample_tol(t: float) -> float:
    """How close to a sample time a time counts as on it (integrator.pxi's _sample_tol)."""
    return 16 * EPS * max(abs(t), 1.0)


class DP:
    """One integration's state: the engine's DP struct. `field(t, Y, m, div)` is the integrated
    vector field (the state, m tangent vectors and, with div, the divergence). Its callers run it
    under np.errstate(all="ignore"): an overflow is a rejected step, as in the engine."""

    def __init__(self, field, n_states, y0, t0, t_last, rtol, atol, h_fixed, max_norm, max_steps):
        self.field, self.N = field, n_states
        self.m, self.div, self.dense = 0, False, False
        self.t = self.t_first = t0
        self.t_last = t_last
        self.rtol, self.atol, self.h_fixed, self.max_norm = rtol, atol, h_fixed, max_norm
        self.max_steps = int(min(max_steps * max(1.0, (t_last - t0) / BUDGET_TIME), 1e18))
        self.nsteps = self.nrejected = self.nfev = 0
        self.y = np.array(y0, dtype=float)
        self.h = 0.0
        self.k1 = np.zeros(0)  # the derivative at (t, y): set by start
        self.cont: tuple = ()  # the last step's interpolant, where dense
        self.t_prev, self.h_prev = 0.0, 0.0
        self.jump = None  # a sampled system's jump(t, Y, m) at a sample, with its period hs
        self.escaped = lambda y: False  # past the system's escape bounds (the kernels' escaped)
        self.hs, self.t_sample, self.k_sample = 0.0, math.inf, 0

    def with_tangents(self, m: int, div: bool):
        """Integrate m tangent vectors from the identity's first m columns (a zero one past N: the
        parameter's tangent) and the divergence."""
        self.m, self.div = m, div
        V = np.eye(self.N, max(m, 1))[:, :m]
        self.y = np.concatenate([self.y[: self.N], V.ravel(), [0.0] if div else []])

    def f(self, t, Y):
        self.nfev += 1
        return self.field(t, Y, self.m, self.div)

    def norm(self, v, ref):
        """The RMS norm of v scaled by atol + rtol |ref|, summed in order as the engine sums it
        (numpy's pairwise sum would change the last bits, and with them the steps)."""
        acc = 0.0
        for x in ((v / (self.atol + self.rtol * np.abs(ref))) ** 2).tolist():
            acc += x
        return math.sqrt(acc / v.shape[0])

    def sample_start(self):
        """The first sample time at or after t (integrator.pxi's _sample_start)."""
        self.t_sample = math.inf
        hs = self.hs
        if self.jump is None or not (hs > 0 and math.isfinite(hs)):
            return
        k, tol = math.floor(self.t / hs), _sample_tol(self.t)
        while k * hs < self.t - tol:
            k += 1
        while (k - 1) * hs >= self.t - tol:
            k -= 1
        self.k_sample, self.t_sample = k, k * hs

    def sample_due(self) -> bool:
        """Apply the sample at t if one is due (_sample_due); whether one was."""
        if self.jump is None or self.t < self.t_sample - _sample_tol(self.t_sample):
            return False
        self.y = self.jump(self.t, self.y, self.m)
        self.k_sample += 1
        self.t_sample = self.k_sample * self.hs
        return True

    def start(self):
        """The derivative at the start and, unless fixed, Hairer's starting step; a sample due at
        the start is applied first."""
        self.sample_start()
        self.sample_due()
        self.k1 = self.f(self.t, self.y)
        if self.h_fixed > 0:
            self.h = self.h_fixed
            return
        d0, d1 = self.norm(self.y, self.y), self.norm(self.k1, self.y)
        h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
        k2 = self.f(self.t + h0, self.y + h0 * self.k1)
        d2 = self.norm(k2 - self.k1, self.y) / h0
        h1 = max(1e-6, h0 * 1e-3) if max(d1, d2) <= 1e-15 else (0.01 / max(d1, d2)) ** 0.2
        self.h = min(100 * h0, h1)
        if not math.isfinite(self.h) or self.h <= 0:
            self.h = 1e-6

    def over_budget(self) -> bool:
        share = 1.0
        if self.t_last > self.t_first:
            share = max(BUDGET_FLOOR, min(1.0, BUDGET_PACE * (self.t - self.t_first) / (self.t_last - self.t_first)))
        return self.nsteps >= self.max_steps * share

    def step(self, t_stop) -> int:
        """Advance by one accepted step, never past t_stop nor a sample time (a sample due at its
        start applied first); the status code."""
        if self.jump is not None:
            if self.sample_due():
                self.k1 = self.f(self.t, self.y)
            t_stop = min(t_stop, self.t_sample)
        rejected = nonfinite = state_bad = False
        y, k1, f = self.y, self.k1, self.f
        while True:
            if self.over_budget():
                return ST["MAX_STEPS"]
            h = self.h
            clamped = self.t + h >= t_stop - 4 * EPS * abs(t_stop)
            if clamped:
                h = t_stop - self.t
            if h < 16 * EPS * max(abs(self.t), 1.0) and not clamped:
                return self._nonfinite(state_bad) if nonfinite else ST["STEP_TOO_SMALL"]
            t = self.t
            k2 = f(t + C2 * h, y + h * A21 * k1)
            k3 = f(t + C3 * h, y + h * (A31 * k1 + A32 * k2))
            k4 = f(t + C4 * h, y + h * (A41 * k1 + A42 * k2 + A43 * k3))
            k5 = f(t + C5 * h, y + h * (A51 * k1 + A52 * k2 + A53 * k3 + A54 * k4))
            k6 = f(t + h, y + h * (A61 * k1 + A62 * k2 + A63 * k3 + A64 * k4 + A65 * k5))
            ynew = y + h * (A71 * k1 + A73 * k3 + A74 * k4 + A75 * k5 + A76 * k6)
            k7 = f(t + h, ynew)
            self.nsteps += 1
            e = h * (E1 * k1 + E3 * k3 + E4 * k4 + E5 * k5 + E6 * k6 + E7 * k7)
            err = self.norm(e, np.maximum(np.abs(y), np.abs(ynew)))
            finite = np.isfinite(ynew) & np.isfinite(k7)
            if not finite.all():
                err = math.inf  # reject and shrink: a too-long step may overflow
                state_bad = state_bad or not finite[: self.N].all()
            nonfinite = not math.isfinite(err)
            if self.h_fixed > 0:
                if nonfinite:
                    return self._nonfinite(state_bad)
            elif err > 1.0:
                self.nrejected += 1
                rejected = True
                self.h = h * (FAC_MIN if nonfinite else max(FAC_MIN, SAFETY * err**-0.2))
                continue
            else:
                fac = FAC_MAX if err == 0.0 else min(FAC_MAX, max(FAC_MIN, SAFETY * err**-0.2))
                if rejected:
                    fac = min(fac, 1.0)
                self.h = max(self.h, h * fac) if clamped else h * fac
            if self.dense:
                self._keep_interpolant(h, y, ynew, k1, k3, k4, k5, k6, k7)
            self.t = t_stop if clamped else self.t + h
            self.y, self.k1 = ynew, k7
            if (np.abs(ynew[: self.N]) > self.max_norm).any() or self.escaped(ynew[: self.N].tolist()):
                return ST["UNBOUNDED"]
            return ST["OK"]

    @staticmethod
    def _nonfinite(state_bad: bool) -> int:
        return ST["NONFINITE"] if state_bad else ST["TANGENT_COLLAPSE"]

    def _keep_interpolant(self, h, y, ynew, k1, k3, k4, k5, k6, k7):
        n = self.N
        ydiff = ynew[:n] - y[:n]
        bspl = h * k1[:n] - ydiff
        dense = h * (D1 * k1 + D3 * k3 + D4 * k4 + D5 * k5 + D6 * k6 + D7 * k7)[:n]
        self.cont = (y[:n].copy(), ydiff, bspl, ydiff - h * k7[:n] - bspl, dense)
        self.t_prev, self.h_prev = self.t, h

    def integrate_to(self, t_stop) -> int:
        while self.t < t_stop:
            status = self.step(t_stop)
            if status != ST["OK"]:
                return status
        return ST["OK"]

    def integrate_sampled(self, t_stop, dt, ns, Y) -> int:
        """Integrate to t_stop, the state at t + j dt (j < ns) into the rows of Y from the steps'
        interpolants (the samples cost no steps)."""
        t0, j = self.t, 1
        Y[0] = self.y[: self.N]
        self.dense = True
        while self.t < t_stop:
            status = self.step(t_stop)
            if status != ST["OK"]:
                return status
            while j < ns and t0 + dt * j <= self.t:
                th = (t0 + dt * j - self.t_prev) / self.h_prev
                th1 = 1.0 - th
                c0, c1, c2, c3, c4 = self.cont
                Y[j] = c0 + th * (c1 + th1 * (c2 + th * (c3 + th1 * c4)))
                j += 1
        return ST["OK"]
