"""Fixed points of an autonomous slow flow and their Routh-Hurwitz verdict (paper eq. 29-35).

Fixed points: damped Newton iterations, compiled and without the GIL (engine.pxi `newton`), from
seeded random starts (radii log-uniform, so both small and large amplitudes are tried), deduplicated, each
reported with its residual. Stability: the characteristic polynomial det(J - lambda I) =
a4 lambda^4 + ... + a0 (eq. 30-31), the Hurwitz determinants and h1, h2, h3 (eq. 33-35).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# A Hurwitz quantity counts as zero ("indeterminate", eq. 35's marginal case) when it is below
# RH_RTOL times the size of the terms it is made of: the kernels evaluate the coefficients to
# ~1e-13 relative, so 1e-9 flags only points within rounding-plus-Newton error of the boundary.
RH_RTOL = 1e-9
NEWTON_TOL = 1e-12    # residual (max-norm of the rhs) accepted as a fixed point
N_STARTS = 400
SEED = 20261213


@dataclass(frozen=True)
class RouthHurwitz:
    a: tuple           # (a4, a3, a2, a1, a0)
    h1: float          # min_i a_i
    h2: float          # a2 a3 - a4 a1
    h3: float          # a1 a2 a3 - a4 a1^2 - a3^2 a0
    verdict: str       # asymptotically stable / unstable / indeterminate
    rtol: float


@dataclass(frozen=True)
class FixedPoint:
    state: tuple
    residual: float
    eigenvalues: tuple
    routh_hurwitz: RouthHurwitz


def routh_hurwitz(J, rtol: float = RH_RTOL) -> RouthHurwitz:
    """Routh-Hurwitz test of a 4x4 Jacobian (eq. 30-35), with a relative tolerance for zero."""
    J = np.asarray(J, dtype=float)
    if J.shape != (4, 4):
        raise ValueError(f"the Routh-Hurwitz test of eq. 32-35 is for 4x4 Jacobians, got shape {J.shape}")
    if not rtol >= 0:
        raise ValueError(f"the tolerance must be >= 0, got {rtol}")
    a4, a3, a2, a1, a0 = np.poly(J)            # det(lambda I - J) = det(J - lambda I) for n = 4
    h2, h2_size = a2 * a3 - a4 * a1, abs(a2 * a3) + abs(a4 * a1)
    h3 = a1 * a2 * a3 - a4 * a1**2 - a3**2 * a0
    h3_size = abs(a1 * a2 * a3) + abs(a4 * a1**2) + abs(a3**2 * a0)
    scale = max(abs(a4), abs(a3), abs(a2), abs(a1), abs(a0))
    signs = [np.sign(v) if abs(v) > rtol * size else 0.0
             for v, size in ((a3, scale), (a2, scale), (a1, scale), (a0, scale), (h2, h2_size), (h3, h3_size))]
    if min(signs) < 0:
        verdict = "unstable"
    elif min(signs) == 0:
        verdict = "indeterminate"
    else:
        verdict = "asymptotically stable"
    return RouthHurwitz((a4, a3, a2, a1, a0), float(min(a4, a3, a2, a1, a0)), float(h2), float(h3), verdict, rtol)


def fixed_points(model, params: dict | None = None, *, starts: int = N_STARTS, seed: int = SEED,
                 radius: float = 10.0, rtol: float = RH_RTOL) -> list[FixedPoint]:
    """Every fixed point found from `starts` seeded Newton runs, with its Routh-Hurwitz verdict."""
    return fixed_points_of(model, model.constants(params), starts=starts, seed=seed, radius=radius, rtol=rtol)


def fixed_points_of(model, c, *, starts: int = N_STARTS, seed: int = SEED, radius: float = 10.0,
                    rtol: float = RH_RTOL) -> list[FixedPoint]:
    """As fixed_points, for a given constant vector (the audit substitutes printed coefficients)."""
    if not (isinstance(starts, int) and starts >= 1):
        raise ValueError(f"`starts` must be a positive integer, got {starts!r}")
    if not radius > 0:
        raise ValueError(f"`radius` must be positive, got {radius}")
    if not rtol >= 0:
        raise ValueError(f"the Routh-Hurwitz tolerance must be >= 0, got {rtol}")
    c = np.asarray(c, dtype=float)
    rng = np.random.default_rng(seed)
    n = model.n
    directions = rng.normal(size=(starts, n))
    radii = radius * 10 ** rng.uniform(-4, 0, size=starts)
    y0 = directions / np.linalg.norm(directions, axis=1, keepdims=True) * radii[:, None]
    Y, residuals, ok = model.kernels.newton(c, y0, NEWTON_TOL * max(1.0, np.abs(c).max()))
    found = []
    for y, res in zip(Y[ok], residuals[ok]):
        if all(np.abs(y - f[0]).max() > 1e-7 * (1 + np.abs(y).max()) for f in found):
            found.append((y, res))
    out = []
    for y, res in sorted(found, key=lambda f: (np.linalg.norm(f[0]), tuple(f[0]))):
        J = model.kernels.jacobian(0.0, y, c)
        eig = np.linalg.eigvals(J)
        eig = eig[np.lexsort((eig.imag, -eig.real))]
        out.append(FixedPoint(tuple(y.tolist()), float(res), tuple(complex(e) for e in eig),
                              routh_hurwitz(J, rtol) if n == 4 else None))
    return out
