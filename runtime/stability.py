"""Fixed points of an autonomous slow flow and their Routh-Hurwitz verdict (paper eq. 29-35).

Fixed points: damped Newton iterations, compiled and without the GIL (runtime/engine/wrappers.pxi `newton`), from
seeded random starts (radii log-uniform, so both small and large amplitudes are tried), deduplicated, each
reported with its residual. Stability: the characteristic polynomial det(lambda I - J) =
a4 lambda^4 + ... + a0 (eq. 30-31), the Hurwitz determinants and h1, h2, h3 (eq. 33-35); for a
slow flow of another size n (one mode, three modes) the same test with a_n .. a_0 and the Hurwitz
determinants Delta_2 .. Delta_(n-1) (h2, h3 are Delta_2, Delta_3 for n = 4).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..base.seeds import SEED
from .model import ParameterError

# A Hurwitz quantity counts as zero ("indeterminate", eq. 35's marginal case) when it is below
# RH_RTOL times the size of the terms it is made of: the kernels evaluate the coefficients to
# ~1e-13 relative, so 1e-9 flags only points within rounding-plus-Newton error of the boundary.
RH_RTOL = 1e-9
NEWTON_TOL = 1e-12  # the search's residual (max-norm of the rhs, relative to the largest constant)
POLISH_STEPS = 6  # Newton steps on each root found, until the step is at rounding level
SAME_POINT = 1e-9  # two polished roots closer than this (relative) are one fixed point
N_STARTS = 400
MAX_RH = 12  # Routh-Hurwitz by term expansion: slow flows of up to six modes


@dataclass(frozen=True)
class RouthHurwitz:
    a: tuple  # (a_n, ..., a_0): (a4, a3, a2, a1, a0) for the robot
    h1: float  # min_i a_i
    hurwitz: tuple  # Delta_2 .. Delta_(n-1): for n = 4 (h2, h3) = (a2 a3 - a4 a1, a1 a2 a3 - a4 a1^2 - a3^2 a0)
    verdict: str  # asymptotically stable / unstable / indeterminate
    rh_rtol: float  # the zero threshold, relative to the size of each quantity's terms

    @property
    def h2(self) -> float:
        return self.hurwitz[0] if len(self.hurwitz) > 0 else float("nan")

    @property
    def h3(self) -> float:
        return self.hurwitz[1] if len(self.hurwitz) > 1 else float("nan")


@dataclass(frozen=True)
class FixedPoint:
    state: tuple
    residual: float
    eigenvalues: tuple
    routh_hurwitz: RouthHurwitz
    # the other fixed points of its orbit under the slow flow's phase symmetries (listed once, here)
    images: tuple = ()
    symmetry: str = ""  # the symmetry that maps it onto them, e.g. "rotation of x1 + i y1 by 2 pi 1/3"


def _expand(M) -> tuple[float, float]:
    """det M and the sum of the magnitudes of its terms (Laplace along rows, zero entries pruned):
    the size a rounding-level determinant is judged against."""
    n = len(M)

    def walk(i, used, term, sign):
        if i == n:
            return sign * term, abs(term)
        det = size = 0.0
        for j in range(n):
            if not used >> j & 1 and M[i][j] != 0.0:
                flips = bin(used >> j).count("1")  # columns used so far to the right of j
                d, s = walk(i + 1, used | 1 << j, term * M[i][j], -sign if flips % 2 else sign)
                det, size = det + d, size + s
        return det, size

    return walk(0, 0, 1.0, 1)


def routh_hurwitz(J, rh_rtol: float = RH_RTOL) -> RouthHurwitz:
    """Routh-Hurwitz test of an n x n Jacobian (eq. 30-35 for n = 4), with a relative tolerance
    for zero: every a_i > 0 and every Hurwitz determinant Delta_2 .. Delta_(n-1) > 0."""
    J = np.asarray(J, dtype=float)
    if J.ndim != 2 or J.shape[0] != J.shape[1] or not 1 <= J.shape[0] <= MAX_RH:
        raise ParameterError(f"the Routh-Hurwitz test needs a square Jacobian of size 1..{MAX_RH}, got shape {J.shape}")
    if not rh_rtol >= 0:
        raise ParameterError(f"the Routh-Hurwitz tolerance must be >= 0, got {rh_rtol}")
    n = J.shape[0]
    a = np.poly(J)  # a_n (= 1), ..., a_0 of det(lambda I - J)
    scale = np.abs(a).max()

    def c(m):  # the paper's a_(n-m): c_0 = a_n, c_1 = a_(n-1), ...
        return a[m] if 0 <= m <= n else 0.0

    values = [(v, scale) for v in a[1:]]
    hurwitz = []
    for k in range(2, n):  # leading k x k minor of the Hurwitz matrix H_ij = c_(2j - i)
        det, size = _expand([[c(2 * j - i) for j in range(1, k + 1)] for i in range(1, k + 1)])
        hurwitz.append(det)
        values.append((det, size))
    signs = [np.sign(v) if abs(v) > rh_rtol * size else 0.0 for v, size in values]
    if min(signs) < 0:
        verdict = "unstable"
    elif min(signs) == 0:
        verdict = "indeterminate"
    else:
        verdict = "asymptotically stable"
    return RouthHurwitz(tuple(float(v) for v in a), float(a.min()), tuple(float(h) for h in hurwitz), verdict, rh_rtol)


def polish(model, c, y) -> np.ndarray:
    """Newton from a root the search accepted until the step is at rounding level, each step kept
    only if the residual does not grow: the residual ends at the rounding error of each equation's
    own terms, not at the search's tolerance relative to the largest constant (an uncoupled mode's
    zero comes out as zero, and two starts that reached one root agree to the last digits)."""
    f = model.kernels.rhs(0.0, y, c)
    for _ in range(POLISH_STEPS):
        try:
            dy = np.linalg.solve(model.kernels.jacobian(0.0, y, c), -f)
        except np.linalg.LinAlgError:
            break
        yn = y + dy
        fn = model.kernels.rhs(0.0, yn, c)
        if not np.abs(fn).max() <= np.abs(f).max():
            break
        y, f = yn, fn
        if np.abs(dy).max() <= 1e-15 * (1 + np.abs(y).max()):
            break
    return y


def _pairs(model) -> list[tuple[int, int]] | None:
    """The (x_k, y_k) index pairs of a slow flow in Cartesian amplitudes (states x1, y1, x2, ...), else None."""
    names = list(model.states)
    if len(names) % 2 or names != [f"{a}{k}" for k in range(1, len(names) // 2 + 1) for a in "xy"]:
        return None
    return [(2 * k, 2 * k + 1) for k in range(len(names) // 2)]


def _rotation(n: int, pairs, angles) -> np.ndarray:
    R = np.eye(n)
    for (i, k), a in zip(pairs, angles):
        R[np.ix_([i, k], [i, k])] = [[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]
    return R


def _is_symmetry(model, c, R, seed: int = SEED) -> bool:
    """f(R y) = R f(y) at seeded random states."""
    for y in np.random.default_rng(seed).uniform(-1, 1, (3, model.n)):
        f = model.kernels.rhs(0.0, y, c)
        if np.abs(model.kernels.rhs(0.0, R @ y, c) - R @ f).max() > 1e-9 * (1 + np.abs(f).max()):
            return False
    return True


def _angle_name(a: float) -> str:
    turn = Fraction(a / (2 * np.pi)).limit_denominator(12)
    return f"2 pi {turn}" if abs(float(turn) * 2 * np.pi - a) < 1e-6 else f"{a:.6g} rad"


def orbits(model, c, points: list) -> list[tuple[np.ndarray, list, str]]:
    """(representative, its images, the symmetry's name) per orbit of the fixed points under phase
    rotations of the modes' amplitudes, x_k + i y_k -> e^{i a_k} (x_k + i y_k), that the slow flow
    commutes with (a subharmonic resonance's 2 pi/3, say); in the points' order. Only a slow flow
    in Cartesian amplitudes (states x1, y1, x2, ...) has them; two points are tried only when every
    mode's amplitude agrees, so the search costs nothing where nothing pairs up."""
    pairs = _pairs(model) or []
    out, taken = [], [False] * len(points)
    for i, y in enumerate(points):
        if taken[i]:
            continue
        images, names = [], []
        for j in range(i + 1, len(points)) if pairs else ():
            z = points[j]
            A, B = (np.array([v[a] + 1j * v[b] for a, b in pairs]) for v in (y, z))
            if taken[j] or not np.allclose(np.abs(A), np.abs(B), rtol=1e-7, atol=1e-12):
                continue
            angles = [float(np.angle(q / p)) % (2 * np.pi) if abs(p) > 1e-12 else 0.0 for p, q in zip(A, B)]
            R = _rotation(model.n, pairs, angles)
            if np.abs(R @ y - z).max() <= 1e-7 * (1 + np.abs(y).max()) and _is_symmetry(model, c, R):
                taken[j] = True
                images.append(z)
                names.append(
                    "rotation of "
                    + ", ".join(f"x{k + 1} + i y{k + 1} by {_angle_name(a)}" for k, a in enumerate(angles) if a)
                )
        out.append((y, images, "; ".join(dict.fromkeys(names))))
    return out


def fixed_points(
    model,
    params: dict | None = None,
    *,
    starts: int = N_STARTS,
    seed: int = SEED,
    radius: float = 10.0,
    rh_rtol: float = RH_RTOL,
) -> list[FixedPoint]:
    """Every fixed point found from `starts` seeded Newton runs, with its Routh-Hurwitz verdict."""
    return fixed_points_of(model, model.constants(params), starts=starts, seed=seed, radius=radius, rh_rtol=rh_rtol)


def fixed_points_of(
    model, c, *, starts: int = N_STARTS, seed: int = SEED, radius: float = 10.0, rh_rtol: float = RH_RTOL
) -> list[FixedPoint]:
    """As fixed_points, for a given constant vector (the audit substitutes printed coefficients)."""
    if not (isinstance(starts, int) and starts >= 1):
        raise ParameterError(f"`starts` must be a positive integer, got {starts!r}")
    if not radius > 0:
        raise ParameterError(f"`radius` must be positive, got {radius}")
    if not rh_rtol >= 0:
        raise ParameterError(f"the Routh-Hurwitz tolerance must be >= 0, got {rh_rtol}")
    c = np.asarray(c, dtype=float)
    rng = np.random.default_rng(seed)
    n = model.n
    directions = rng.normal(size=(starts, n))
    radii = radius * 10 ** rng.uniform(-4, 0, size=starts)
    y0 = directions / np.linalg.norm(directions, axis=1, keepdims=True) * radii[:, None]
    Y, residuals, ok = model.kernels.newton(c, y0, NEWTON_TOL * max(1.0, np.abs(c).max()))
    found: list[np.ndarray] = []
    for y in Y[ok]:
        if all(np.abs(y - f).max() > 1e-6 * (1 + np.abs(y).max()) for f in found):
            found.append(y)
    polished: list[np.ndarray] = []
    for y in (polish(model, c, y) for y in found):
        if all(np.abs(y - f).max() > SAME_POINT * (1 + np.abs(y).max()) for f in polished):
            polished.append(y)
    out = []
    for y, images, name in orbits(model, c, sorted(polished, key=lambda f: (np.linalg.norm(f), tuple(f)))):
        J = model.kernels.jacobian(0.0, y, c)
        eig = np.linalg.eigvals(J)
        eig = eig[np.lexsort((eig.imag, -eig.real))]
        res = float(np.abs(model.kernels.rhs(0.0, y, c)).max())
        out.append(
            FixedPoint(
                tuple(y.tolist()),
                res,
                tuple(complex(e) for e in eig),
                routh_hurwitz(J, rh_rtol),
                tuple(tuple(v.tolist()) for v in images),
                name,
            )
        )
    return out
