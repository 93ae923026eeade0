"""What a run ends on, from its last state: an equilibrium (with its eigenvalues) or a stable
periodic orbit of a forced system (period k forcing periods, k up to MAX_PERIODS, refined by
shooting, with its Floquet multipliers). runtime/lyapunov.py's verdicts read them: an exponent
measured at an equilibrium is the equilibrium's eigenvalue, not chaos, and a run that ends on a
stable orbit is stable (or was a chaotic transient), whatever its window's average says."""

from __future__ import annotations

import math

import numpy as np

from . import status as st
from .model import Model
from .orbit import ORBIT_DEFAULTS, Shooter, sorted_eigvals, state_scale

# An equilibrium: max|f(y)| <= EQUILIBRIUM_TOL (1 + max|y|) at the run's last state (a trajectory
# merely passing near one is not that close at the instant the run ends).
EQUILIBRIUM_TOL = 1e-8
# A stable orbit: the state comes back within RETURN_TOL (relative to max(1, |x|)) after k forcing
# periods, k <= MAX_PERIODS (the robots' cascades reach period 8 before chaos); Newton refines it
# to NEWTON_TOL in at most NEWTON_ITER iterations, and every multiplier lies inside
# exp(-MARGIN k T): an exponent within MARGIN of zero (an undamped or a neutral orbit) is left to
# the window's own verdict.
RETURN_TOL = 1e-3
MAX_PERIODS = 8
NEWTON_TOL = 1e-7
NEWTON_ITER = 8
MARGIN = 1e-3
# The orbit a run ends on is refined at SHOOT_RTOL, SHOOT_ATOL (or the run's, where tighter): its
# exponents replace the window's, so they are computed to ~1e-9, a few periods' cost.
SHOOT_RTOL, SHOOT_ATOL = 1e-10, 1e-12


def equilibrium(model: Model, c, y, t: float) -> dict | None:
    """{"state", "eigenvalues" (largest real part first), "stable"} where a run of `model` without
    a forcing period ends at an equilibrium, state `y` at time t; else None (a forced system
    has none: it ends on an orbit)."""
    if model.period(c) is not None:
        return None
    y = np.asarray(y, dtype=float)
    if not np.max(np.abs(model.kernels.rhs(t, y, c))) <= EQUILIBRIUM_TOL * (1 + np.max(np.abs(y))):
        return None
    w = np.linalg.eigvals(np.asarray(model.kernels.jacobian(t, y, c)).reshape(model.n, model.n))
    w = w[np.lexsort((-w.imag, -w.real))]
    return {
        "state": y.tolist(),
        "eigenvalues": [complex(v) for v in w],
        "exponents": w.real.tolist(),
        "stable": bool(w.real.max() < 0),
    }


def stable_orbit(model: Model, c, x, t0: float, k: int, s: dict):
    """(the orbit's state at t0, ln|mu_j| / (k T) largest first, steps) where Newton from `x` finds
    a period-k orbit with every exponent below -MARGIN, else None. `s`: the integrator's settings."""
    T = model.period(c)
    if T is None:
        return None
    sh = Shooter(
        model,
        c,
        k,
        {
            **ORBIT_DEFAULTS,
            **{key: s[key] for key in ("rtol", "atol", "max_norm", "max_steps")},
            "tol": NEWTON_TOL,
            "max_iter": NEWTON_ITER,
        },
        t0,
    )
    x, Phi, r, _, code, _ = sh.shoot(x)
    if code != st.OK or not r <= NEWTON_TOL * state_scale(x):
        return None
    with np.errstate(divide="ignore"):  # a multiplier that underflows to 0: its exponent is -inf
        lam = np.log(np.abs(sorted_eigvals(Phi))) / (k * T)
    if not lam[0] < -MARGIN:
        return None
    return x, lam, sh.nsteps


def orbit_at_end(model: Model, c, y, t0: float, s: dict) -> dict | None:
    """The stable periodic orbit a forced run is on at its end (state `y` at time t0): the least k
    <= MAX_PERIODS after which the state comes back within RETURN_TOL, refined by Newton; None
    where there is none (or the system is autonomous). {"period_multiple", "state", "exponents",
    "moduli", "nsteps"}."""
    T = model.period(c)
    if T is None or not (math.isfinite(T) and T > 0):
        return None
    times = t0 + T * np.arange(MAX_PERIODS + 1)
    Y, code, _, nsteps, *_ = model.kernels.integrate(
        c, y, times, s["rtol"], s["atol"], max_norm=s["max_norm"], max_steps=s["max_steps"]
    )
    if code != st.OK:
        return None
    scale = state_scale(Y[0])
    back = [k for k in range(1, MAX_PERIODS + 1) if np.max(np.abs(Y[k] - Y[0])) <= RETURN_TOL * scale]
    tight = {**s, "rtol": min(s["rtol"], SHOOT_RTOL), "atol": min(s["atol"], SHOOT_ATOL)}
    found = stable_orbit(model, c, Y[0], t0, back[0], tight) if back else None
    if found is None:
        return None
    x, lam, steps = found
    return {
        "period_multiple": back[0],
        "state": x.tolist(),
        "exponents": lam.tolist(),
        "moduli": np.exp(lam * back[0] * T).tolist(),
        "stable": True,
        "nsteps": int(nsteps + steps),
    }
