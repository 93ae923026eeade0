"""The criticality of a located bifurcation of a periodic orbit: the normal-form coefficient of
the period map P restricted to its centre manifold (Kuznetsov, Elements of Applied Bifurcation
Theory, 3rd ed., 2004, sections 5.4 and 8.7), from P's derivatives along the critical
eigenvectors by central differences of the flow.

With A = DP, A q = mu q, A^T p = conj(mu) p, <q, q> = 1 and <p, q> = 1 (<u, v> = conj(u) . v),
B and C the second and third derivatives of P:

- fold (mu = 1): a = 1/2 <p, B(q, q)>, the map x -> x + a x^2; a != 0 is a nondegenerate fold,
  its zero on a fold curve a cusp.
- period doubling (mu = -1): c = 1/6 <p, C(q, q, q)> - 1/2 <p, B(q, (A - I)^-1 B(q, q))>, the map
  x -> -x + c x^3: c > 0 supercritical (a stable period-2k orbit born where the orbit is
  unstable), c < 0 subcritical.
- symmetry-breaking pitchfork (mu = 1, critical direction antisymmetric): on a half-period
  symmetric orbit the period doubling of H = S phi(kT/2) (a multiplier -1 of H), its c as above;
  under a spatial symmetry c = 1/6 <p, C(q, q, q)> - 1/2 <p, B(q, w)>, w the solution of
  (A - I) w = B(q, q) with <p, w> = 0, the map x -> x + c x^3: c < 0 supercritical.
- Neimark-Sacker (mu = e^{i theta}): the first Lyapunov coefficient d = 1/2 Re(e^{-i theta}
  [<p, C(q, q, qbar)> + 2 <p, B(q, (I - A)^-1 B(q, qbar))> + <p, B(qbar, (e^{2 i theta} I - A)^-1
  B(q, q))>]), the map z -> e^{i theta} z (1 + d |z|^2): d < 0 supercritical (a stable invariant
  circle, a torus of the flow), d > 0 subcritical.
- an equilibrium of a vector field (a slow flow; `vector_field_form`, B and C of f): a fold
  (eigenvalue 0), a = 1/2 <p, B(q, q)>; a Hopf point (i omega), the first Lyapunov coefficient
  l1 = 1/(2 omega) Re(<p, C(q,q,qbar)> - 2 <p, B(q, A^-1 B(q,qbar))> + <p, B(qbar, (2 i omega I - A)^-1
  B(q,q))>) (Kuznetsov 3.20): l1 < 0 supercritical (a stable limit cycle, a torus of the forced
  system the slow flow stands for).

The differences: B(d, d) = (P(x + h d) - 2 P(x) + P(x - h d)) / h^2 and C(d, d, d) = (P(x + 2h d)
- 2 P(x + h d) + 2 P(x - h d) - P(x - 2h d)) / (2 h^3), the mixed terms by polarisation, the flow
to rtol 1e-12; each coefficient is computed with h and 2h and extrapolated (Richardson: the
O(h^2) terms cancel), and the extrapolation's change is reported as its accuracy (an upper
estimate: it is the error of the step-h value); a coefficient no larger than its accuracy is
"undetermined"."""

from __future__ import annotations

import math

import numpy as np

from .. import status as st
from ..orbit import Shooter, state_scale

H_SECOND, H_THIRD = 1e-3, 4e-3  # the difference steps relative to max(1, |x|)
NOT_SIMPLE = 1e-6  # |<p, q>| of unit eigenvectors below it: a double multiplier (a Jordan block)
NEAR_DOUBLE = 1e-2  # another multiplier this close to the critical one: one double multiplier, split by rounding


class Degenerate(ValueError):
    """The normal form is not defined here (a double critical multiplier: Mathieu's boundaries)."""


FLOW = {"rtol": 1e-12, "atol": 1e-14}


class Derivatives:
    """The second and third derivatives B, C of a map F (the period map, or a vector field) at x,
    by central differences with steps relative to max(1, |x|)."""

    def __init__(self, F, x):
        self.x = np.asarray(x, dtype=float)
        self.scale = state_scale(self.x)
        self._seen: dict = {}
        self._F = F
        self.F0 = self.F(self.x)

    def F(self, y):
        """F at y, each point once (B(d, d) and C(d, d, d) share x +- h d)."""
        key = y.tobytes()
        if key not in self._seen:
            self._seen[key] = self._F(y)
        return self._seen[key]

    def B2(self, d, h):
        """B(d, d) for a real direction d."""
        e = h * self.scale
        return (self.F(self.x + e * d) - 2 * self.F0 + self.F(self.x - e * d)) / e**2

    def C3(self, d, h):
        """C(d, d, d) for a real direction d."""
        e, x, F = h * self.scale, self.x, self.F
        return (F(x + 2 * e * d) - 2 * F(x + e * d) + 2 * F(x - e * d) - F(x - 2 * e * d)) / (2 * e**3)

    def B(self, u, v, h):
        """B(u, v), bilinear and symmetric, for complex directions (by polarisation)."""
        u, v = np.asarray(u, dtype=complex), np.asarray(v, dtype=complex)

        def real(a, b):
            if not (np.any(a) and np.any(b)):
                return np.zeros(len(self.x))
            return (self.B2(a + b, h) - self.B2(a - b, h)) / 4

        return real(u.real, v.real) - real(u.imag, v.imag) + 1j * (real(u.real, v.imag) + real(u.imag, v.real))

    def Cqqqbar(self, q, h):
        """C(q, q, conj(q)) = C(a,a,a) + C(a,b,b) + i (C(a,a,b) + C(b,b,b)) for q = a + i b."""
        a, b = q.real, q.imag
        Ca, Cb = self.C3(a, h), self.C3(b, h)
        if not np.any(b):
            return Ca.astype(complex)
        Cp, Cm = self.C3(a + b, h), self.C3(a - b, h)
        aab, abb = (Cp - Cm - 2 * Cb) / 6, (Cp + Cm - 2 * Ca) / 6
        return Ca + abb + 1j * (aab + Cb)


def period_map(sh: Shooter, half: bool):
    """P(y): the flow over kT, or the half-period map H = S phi(kT/2)."""
    duration = sh.k * sh.T / 2 if half else sh.k * sh.T
    signs = sh.signs() if half else 1.0

    def P(y):
        Y, code, _ = sh.states(np.asarray(y, dtype=float), [sh.t0, sh.t0 + duration])
        if code != st.OK:
            raise FloatingPointError(f"the flow failed near the event (status {code})")
        return Y[-1] * signs

    return P, duration, signs


def _eigenvectors(A, mu, orient=None):
    """(q, p) for the eigenvalue of A nearest mu: A q = mu q, A^T p = conj(mu) p, <q, q> = 1,
    <p, q> = 1; a real q turned to point along `orient` where given (a fold's coefficient changes
    sign with q's, so a curve's cusp test needs one orientation along the curve)."""
    w, V = np.linalg.eig(A)
    i = int(np.argmin(np.abs(w - mu)))
    if np.sort(np.abs(w - w[i]))[1] < NEAR_DOUBLE:
        raise Degenerate("another multiplier is within NEAR_DOUBLE of the critical one (a double multiplier)")
    q = V[:, i]
    wl, U = np.linalg.eig(A.T)
    p = U[:, int(np.argmin(np.abs(wl - np.conj(mu))))]
    if abs(mu.imag) < 1e-12:
        q, p = q.real, p.real
    q, p = q / np.linalg.norm(q), p / np.linalg.norm(p)
    if orient is not None and np.isrealobj(q) and q @ orient < 0:
        q = -q
    if abs(np.vdot(p, q)) < NOT_SIMPLE:
        raise Degenerate("the critical multiplier is not simple (its left and right eigenvectors are orthogonal)")
    p = p / np.conj(np.vdot(p, q))
    return q, p, complex(w[int(np.argmin(np.abs(w - mu)))])


def coefficient(kind: str, d: Derivatives, A, h: float, half: bool = False, flow: bool = False, orient=None) -> float:
    """The normal-form coefficient of `kind` at step h (module docstring; `hopf` and a fold of a
    vector field, vector_field_form's); a fold's q along `orient` where given."""
    I = np.eye(len(d.x))
    if kind in ("neimark_sacker", "hopf"):
        w = np.linalg.eigvals(A)
        near = np.abs(np.abs(w) - 1) if kind == "neimark_sacker" else np.abs(w.real)
        if not np.any(w.imag > 1e-9):
            raise Degenerate("no complex pair (a neutral saddle: the pair's product or sum is real)")
        q, p, mu = _eigenvectors(A, w[int(np.argmin(np.where(w.imag > 1e-9, near, np.inf)))])
        Bqq, Bqqb = d.B(q, q, h), d.B(q, np.conj(q), h)
        t1 = np.vdot(p, d.Cqqqbar(q, h))
        if kind == "hopf":
            t2 = -2 * np.vdot(p, d.B(q, np.linalg.solve(A, Bqqb), h))
            t3 = np.vdot(p, d.B(np.conj(q), np.linalg.solve(2 * mu * I - A, Bqq), h))
            return float((t1 + t2 + t3).real / (2 * mu.imag))
        t2 = 2 * np.vdot(p, d.B(q, np.linalg.solve(I - A, Bqqb), h))
        t3 = np.vdot(p, d.B(np.conj(q), np.linalg.solve(mu**2 / abs(mu) ** 2 * I - A, Bqq), h))
        return float(0.5 * (np.conj(mu) / abs(mu) * (t1 + t2 + t3)).real)
    if kind == "fold":  # a multiplier +1 of a map, an eigenvalue 0 of a vector field
        q, p, _ = _eigenvectors(A, 0j if flow else 1.0 + 0j, orient)
        return float(0.5 * p @ d.B2(q, h))
    mu = -1.0 + 0j if kind == "period_doubling" or half else 1.0 + 0j
    q, p, _ = _eigenvectors(A, mu)
    Bqq = d.B2(q, h)
    if mu.real < 0:
        w = np.linalg.solve(A - I, Bqq)
    else:  # a spatial pitchfork: A - I is singular along q, B(q, q) symmetric
        w = np.linalg.lstsq(A - I, Bqq, rcond=None)[0]
        w = w - (p @ w) * q
    return float(d.C3(q, h) @ p / 6 - 0.5 * p @ d.B(q, w, h).real)


CRITICAL_SIGN = {"period_doubling": 1, "neimark_sacker": -1, "hopf": -1}  # the sign of a supercritical event


def criticality(kind: str, c: float, half: bool) -> str:
    """supercritical / subcritical from the coefficient's sign (a fold: nondegenerate)."""
    if kind == "fold":
        return "nondegenerate" if c != 0 else "degenerate"
    good = CRITICAL_SIGN.get(kind, 1 if half else -1)
    return "supercritical" if c * good > 0 else "subcritical" if c != 0 else "degenerate"


def _orbit_derivatives(sh: Shooter, x, half: bool, A=None):
    """(B and C of the period map P, or of H where `half`, at x; DP there, or A where given), the
    flow to FLOW's tolerances."""
    fine = Shooter(sh.model, sh.c, sh.k, {**sh.s, **FLOW}, sh.t0)
    P, duration, signs = period_map(fine, half)
    d = Derivatives(P, x)
    if A is not None:
        return d, A
    _, D, code, _ = fine.flow(d.x, duration)
    if code != st.OK:
        raise FloatingPointError(f"the flow failed at the event (status {code})")
    return d, D * np.reshape(signs, (-1, 1)) if half else D


def _field_derivatives(model, c, x):
    """(B and C of the vector field f at x, the kernels' Jacobian there)."""

    def f(y):
        return model.kernels.rhs(0.0, np.asarray(y, dtype=float), c)

    return Derivatives(f, x), model.kernels.jacobian(0.0, np.asarray(x, dtype=float), c)


def normal_form(sh: Shooter, kind: str, x, half: bool) -> tuple[float, float, str]:
    """(coefficient, its accuracy, supercritical / subcritical / nondegenerate) of the event `kind`
    at the orbit x (of P, or of H where `half`); (nan, nan, "degenerate") where the critical
    multiplier is not simple, (nan, nan, "") where a flow fails."""
    return _extrapolated(kind, lambda: _orbit_derivatives(sh, x, half), half, False)


def vector_field_form(model, c, kind: str, x) -> tuple[float, float, str]:
    """The same for an equilibrium of an autonomous vector field f (a slow flow): a fold (an
    eigenvalue 0: a = 1/2 <p, B(q, q)>) or a Hopf point (i omega: the first Lyapunov coefficient
    l1 = 1/(2 omega) Re(<p, C(q,q,qbar)> - 2 <p, B(q, A^-1 B(q,qbar))> + <p, B(qbar, (2 i omega I -
    A)^-1 B(q,q))>), l1 < 0 supercritical); the Jacobian A is the kernels' own."""
    return _extrapolated(kind, lambda: _field_derivatives(model, c, x), False, True)


def orbit_coefficients(sh: Shooter, kind: str, x, half: bool, orient=None, steps=(1,), A=None) -> tuple:
    """The coefficient alone at each multiple of the difference step in `steps` (no extrapolation:
    a curve's test function, whose sign change marks a codimension-2 point, and its check at two
    steps), DP taken as A where given (the curve's own, at its tolerance); nan where it is not
    defined or a flow fails."""
    return _at_steps(kind, lambda: _orbit_derivatives(sh, x, half, A), half, False, orient, steps)


def field_coefficients(model, c, kind: str, x, orient=None, steps=(1,)) -> tuple:
    """The same for an equilibrium of a vector field."""
    return _at_steps(kind, lambda: _field_derivatives(model, c, x), False, True, orient, steps)


def _step(kind: str) -> float:
    """The difference step: a fold's coefficient needs second differences only."""
    return H_SECOND if kind == "fold" else H_THIRD


def _at_steps(kind, derivatives, half: bool, flow: bool, orient, steps) -> tuple:
    h = _step(kind)
    try:
        d, A = derivatives()
        return tuple(coefficient(kind, d, A, m * h, half, flow, orient) for m in steps)
    except (FloatingPointError, Degenerate, np.linalg.LinAlgError, ZeroDivisionError):
        return (math.nan,) * len(steps)


def _extrapolated(kind, derivatives, half: bool, flow: bool) -> tuple[float, float, str]:
    """The coefficient at steps h and 2h, Richardson-extrapolated, its change as the accuracy."""
    h = _step(kind)
    try:
        d, A = derivatives()
        c1, c2 = (coefficient(kind, d, A, step, half, flow) for step in (h, 2 * h))
    except FloatingPointError:
        return math.nan, math.nan, ""
    except Degenerate:
        return math.nan, math.nan, "degenerate"
    c = (4 * c1 - c2) / 3  # the O(h^2) terms cancel
    accuracy = abs(c - c1)
    return c, accuracy, criticality(kind, c, half) if accuracy < abs(c) else "undetermined"
