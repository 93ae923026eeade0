"""Periodic orbits with the period unknown (the limit cycles of autonomous systems) and multiple
shooting (for any periodic orbit that single shooting cannot hold: strongly unstable or stiff).

Newton in the unknowns x_1..x_m (the orbit's states at the m segments' starts) and, for an
autonomous system, the period T, on

    phi(t_j, t_j + T/m, x_j) - x_{j+1} = 0,   j = 1..m (x_{m+1} = x_1),
    <f(x_ref), x_1 - x_ref> = 0               (autonomous only),

the last the Poincare phase condition: x_1 stays on the hyperplane through x_ref (the first
guess) normal to the flow there, which fixes the phase that every cycle leaves free (the
standard choice of AUTO's and MatCont's shooting codes; AUTO's collocation uses an integral one).
The Jacobian, bordered by the flow f(y_j) / m in T's column and f(x_ref) in the phase row, is
nonsingular at a hyperbolic cycle; each segment's Phi_j comes from the compiled variational
equations, and the monodromy matrix is their product. With m segments no flow runs longer than
T/m, so an orbit whose multipliers reach e^30 over a period stays within Newton's reach (the
error of a single shot grows as the largest multiplier).

An autonomous cycle's first guess: from the start after `transient_time`, the first time the
state crosses back the hyperplane through itself (normal to f there), in the same direction and
within RETURN_SPREAD of the run's spread about it, is the period. Its multipliers: the trivial
one, whose eigenvector is the flow's direction f(x_1) (its value 1 to the shooting accuracy: a
check), is named (`trivial`) and left out of the verdict.

A cycle with a multiplier on the unit circle besides the trivial one is on the boundary, as a
forced orbit is."""

from __future__ import annotations

import math

import numpy as np

from . import endings
from . import status as st
from .model import Model
from .orbit import PeriodicOrbit, limits, sorted_eigvals, stability, state_scale

# The first guess's return: within this fraction of the largest distance of the run from its
# first state (a cycle reached after the transient comes back within a small part of its size).
RETURN_SPREAD = 0.2
SAMPLES = 20_000  # the first-guess run's samples over max_period
MAX_STEP = 1.0  # a Newton step longer than this times max(1, max|x_j|) (every segment's) is cut back to it


def first_guess(model: Model, c, x, s: dict):
    """(x, T, status code, t_stop): the state after transient_time from x and the time it first
    comes back to its hyperplane (module doc); T NaN where it does not within max_period."""
    Y, code, t_stop, *_ = model.kernels.integrate(
        c, x, [0.0, float(s["transient_time"])], s["transient_rtol"], s["transient_atol"], **_bounds(s)
    )
    if code != st.OK:
        return Y[-1], math.nan, code, t_stop
    x0 = Y[-1]
    times = np.linspace(0.0, float(s["max_period"]), SAMPLES + 1)
    Y, code, t_stop, *_ = model.kernels.integrate(c, x0, times, s["transient_rtol"], s["transient_atol"], **_bounds(s))
    if code != st.OK:
        return x0, math.nan, code, t_stop
    g = (Y - x0) @ np.asarray(model.kernels.rhs(0.0, x0, c))
    dist = np.max(np.abs(Y - x0), axis=1)
    up = np.flatnonzero((g[:-1] < 0) & (g[1:] >= 0) & (dist[1:] <= RETURN_SPREAD * dist.max()))
    if not up.size:
        return x0, math.nan, st.OK, t_stop
    i = int(up[0])
    T = times[i] + (times[i + 1] - times[i]) * g[i] / (g[i] - g[i + 1])
    return x0, float(T), st.OK, t_stop


def shoot(model: Model, c, X, t0: float, T: float, free: bool, s: dict):
    """Damped Newton (module doc) from the segments' states X (m x n) and period T (an unknown
    where `free`): (X, T, the segments' Phi_j, residual, iterations, status code, t_stop, steps).
    The residual is max|r| / max(1, max|x_1|); it stops at `tol` or after max_iter."""
    X = np.array(X, dtype=float, ndmin=2)
    m, n = X.shape
    ref, f_ref = X[0].copy(), np.asarray(model.kernels.rhs(t0, X[0], c))
    steps = 0

    def evaluate(X, T):
        nonlocal steps
        r, Phis, F = np.empty((m, n)), [], []
        for j in range(m):
            tj = t0 + j * T / m
            y, Phi, code, t_stop, nsteps = model.kernels.flow(c, X[j], tj, tj + T / m, **limits(s))
            steps += nsteps
            if code != st.OK:
                return None, code, t_stop
            r[j] = y - X[(j + 1) % m]
            Phis.append(np.asarray(Phi))
            F.append(np.asarray(model.kernels.rhs(tj + T / m, y, c)))
        phase = [float(f_ref @ (X[0] - ref))] if free else []
        return (np.concatenate([r.ravel(), phase]), Phis, F), st.OK, math.nan

    out, code, t_stop = evaluate(X, T)
    it = 0
    while out is not None:
        res, Phis, F = out
        r = float(np.max(np.abs(res))) / state_scale(X[0])
        if r <= s["tol"] or it >= s["max_iter"]:
            return X, T, Phis, r, it, st.OK, t_stop, steps
        J = np.zeros((m * n + free, m * n + free))
        for j in range(m):
            rows = slice(j * n, (j + 1) * n)
            J[rows, j * n : (j + 1) * n] += Phis[j]
            k = (j + 1) % m
            J[rows, k * n : (k + 1) * n] -= np.eye(n)
            if free:
                J[rows, -1] = F[j] / m
        if free:
            J[-1, :n] = f_ref
        try:
            dz = np.linalg.solve(J, -res)
        except np.linalg.LinAlgError:
            return X, T, Phis, r, it, st.OK, t_stop, steps
        dz *= min(1.0, MAX_STEP * state_scale(X) / max(float(np.max(np.abs(dz))), 1e-300))
        X, T, it = X + dz[: m * n].reshape(m, n), T + (dz[-1] if free else 0.0), it + 1
        if not T > 0:
            return X, T, Phis, r, it, st.OK, t_stop, steps
        out, code, t_stop = evaluate(X, T)
    return X, T, [], math.nan, it, code, t_stop, steps


def segments_from(model: Model, c, x, t0: float, T: float, m: int, s: dict):
    """(the m segments' first states along the flow from x over T, status code, t_stop)."""
    Y, code, t_stop, *_ = model.kernels.integrate(c, x, t0 + T * np.arange(m) / m, s["rtol"], s["atol"], **_bounds(s))
    return Y, code, t_stop


def trivial_index(multipliers, M, f) -> int:
    """The index of the multiplier whose eigenvector is most nearly the flow's direction f."""
    w, V = np.linalg.eig(M)
    k = int(np.argmax(np.abs(V.conj().T @ f) / (np.linalg.norm(V, axis=0) * np.linalg.norm(f))))
    return int(np.argmin(np.abs(multipliers - w[k])))


def cycle(model: Model, c, base: dict, x, s: dict) -> PeriodicOrbit:
    """The limit cycle of an autonomous system reached from state x (module doc); a start where
    f = 0 (an equilibrium, such as Lorenz's origin from rest) is told at once: its run never moves."""
    if not np.any(np.asarray(model.kernels.rhs(0.0, x, c))):
        return PeriodicOrbit(
            **base,
            state=np.asarray(x, dtype=float),
            status="no_return",
            message="the start is an equilibrium (f = 0 there): its run never moves; start off it",
        )
    x0, T, code, t_stop = first_guess(model, c, x, s)
    if code != st.OK:
        name, msg = st.describe(code, t_stop)
        return PeriodicOrbit(**base, status="integration_failed", message=f"the transient: {msg} ({name})")
    if not math.isfinite(T):
        at_rest = endings.equilibrium(model, c, x0, 0.0) is not None
        return PeriodicOrbit(
            **base,
            state=x0,
            status="no_return",
            message=f"the state did not come back to its hyperplane near itself within max_period = "
            f"{s['max_period']:g} after the transient: "
            + ("it sits at an equilibrium" if at_rest else "no cycle reached (an equilibrium, a torus or chaos?)"),
        )
    return converge(model, c, base, x0, 0.0, T, True, s)


def converge(model: Model, c, base: dict, x, t0: float, T: float, free: bool, s: dict) -> PeriodicOrbit:
    """Multiple shooting (s["segments"] segments; the period free where `free`) from x at t0 with
    period T, and the orbit's multipliers (the trivial one named where `free`), harmonics and
    amplitude."""
    m = int(s["segments"])
    X, code, t_stop = segments_from(model, c, x, t0, T, m, s)
    if code == st.OK:
        X, T, Phis, r, it, code, t_stop, steps = shoot(model, c, X, t0, T, free, s)
    common = dict(base, t0=t0, period=T, boundary_tol=float(s["boundary_tol"]), segments=m)
    if code != st.OK:
        name, msg = st.describe(code, t_stop)
        return PeriodicOrbit(**common, state=X[0], status="integration_failed", message=f"{msg} ({name})")
    if not r <= s["tol"]:
        return PeriodicOrbit(
            **common,
            state=X[0],
            residual=r,
            iterations=it,
            nsteps=steps,
            status="not_converged",
            message=f"Newton did not converge: residual {r:.3g} after {it} iterations (tolerance {s['tol']:g})",
        )
    M = np.eye(model.n)
    for Phi in Phis:
        M = Phi @ M
    mult = sorted_eigvals(M)
    trivial = trivial_index(mult, M, np.asarray(model.kernels.rhs(t0, X[0], c))) if free else None
    others = np.delete(mult, trivial) if trivial is not None else mult
    F, amp, *_ = model.kernels.harmonics(
        c, X[0], t0, T, int(s["samples"]) * base["period_multiple"], int(s["harmonics"]), None, **limits(s)
    )
    return PeriodicOrbit(
        **common,
        state=X[0],
        residual=r,
        iterations=it,
        status="ok",
        message="converged",
        multipliers=mult,
        trivial=trivial,
        verdict=stability(others, common["boundary_tol"]) if others.size else "boundary",
        harmonics=F,
        amplitude=amp,
        monodromy=M,
        nsteps=steps,
    )


def _bounds(s: dict) -> dict:
    return {"max_norm": s["max_norm"], "max_steps": s["max_steps"]}
