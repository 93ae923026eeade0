"""Curves of codimension-1 bifurcations of period-k orbits in two parameters: a fold, period
doubling or symmetry-breaking pitchfork that `continue` located in one parameter (p1), followed in
a second (p2) with p1 free. The problem is a BranchProblem whose unknowns are (x, p1) and whose
parameter is p2, so the pseudo-arclength stepper runs it unchanged (docs/orbits.md).

Formulation: minimally augmented (Govaerts 2000; MatCont's for equilibria). The equations are the
orbit's G(x) = P(x) - x = 0 and one scalar g = 0, where g solves the bordered system

    [ M    b ] [v]   [0]
    [ c^T  0 ] [g] = [1],      M = DP(x) - mu I,

mu = +1 (fold) or -1 (period doubling). g vanishes exactly where M is singular, and the bordered
matrix stays regular there while the critical multiplier is simple, so n + 1 equations in the
n + 2 unknowns (x, p1, p2) define a regular curve; b and c, M's singular vectors for its smallest
singular value, are renewed at every accepted point. Chosen over the standard augmented system
(x, v, p1 with M v = 0 and a norm on v) because it adds one unknown, not n + 1, and needs no
derivative of M in the eigenvector's equations; over det M because the determinant's scale is the
product of every other multiplier's distance from mu.

A symmetry-breaking pitchfork is a regular bifurcation of the symmetric problem: with a time-shift
symmetry (S, T/2) and odd k, the period doubling of the half-period map H = S phi(kT/2) (P = H,
mu = -1); with a spatial symmetry (shift 0), the fold of the antisymmetric block of DP on the
symmetric subspace (x's unknowns only its coordinates where S is +1, the test on those where it
is -1, mu = +1). Mathieu's zero solution, every coordinate antisymmetric, reduces to g(p1, p2) = 0.

The Jacobian: G's derivative in x is DP - I from the variational equations; g's derivatives and
both derivatives in p1 by forward differences (step fd_step relative to max(1, |value|)). They
set Newton's rate, not the curve: the residuals G and g are evaluated exactly.

Codimension-2 points: the other multipliers' crossings (`tests`, from the spectrum), and the zero
of the curve's own normal-form coefficient (`degeneracies`, normal_form.py at one difference step
at every accepted point): a cusp on a fold curve (a = 0), a generalised period doubling on a
period-doubling curve (c = 0), a degenerate pitchfork (c = 0), a Chenciner point on a
Neimark-Sacker curve (d = 0) and a Bautin point on a slow flow's Hopf curve (l1 = 0): there the
criticality changes. A fold's a changes sign with its eigenvector's, so the eigenvector is kept
turned one way along the curve (the last accepted point's).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .. import status as st
from ..model import Model, ParameterError
from ..orbit import Shooter, check_settings, harmonics, sorted_eigvals, state_scale, symmetry_of
from .normal_form import orbit_coefficients
from .problem import Branch, is_complex, nearest_pair, pairs_outside

CURVES = ("fold", "period_doubling", "pitchfork")
# the point on each kind of curve where its normal-form coefficient vanishes (the criticality changes)
DEGENERACIES = {
    "fold": "cusp",
    "period_doubling": "generalised_period_doubling",
    "pitchfork": "degenerate_pitchfork",
    "neimark_sacker": "chenciner",
    "hopf": "bautin",
}
FORMS_KEPT = 8  # the coefficients remembered (a step's two ends and its locating trials)


class CurveProblem:
    """The `curve` bifurcation of period-k orbits of `model` in (free, name), the others fixed."""

    kind = "curve"
    fold_at = 1.0  # a fold's critical multiplier (an equilibrium's eigenvalue: 0)
    forms = True  # the normal-form tests (ContinuationSettings.normal_forms)

    def __init__(
        self,
        model: Model,
        curve: str,
        free: str,
        name: str,
        fixed: dict,
        k: int,
        settings: dict,
        fd_step: float,
        codim2: bool = True,
    ):
        self.set_up(model, curve, CURVES, free, name, fixed, k)
        self.s, self.fd, self.codim2 = check_settings(settings), float(fd_step), codim2
        n = model.n
        self.half, self.keep, self.test = False, np.arange(n), np.arange(n)
        self.mu = -1.0 if curve == "period_doubling" else 1.0
        if curve == "pitchfork":
            sym = model.symmetry
            if sym is None:
                raise ParameterError(f"a pitchfork curve needs a declared symmetry; system `{model.name}` has none")
            signs = np.asarray(sym["signs"])
            if sym["shift"] == 0.5 and k % 2 == 1:
                self.half, self.mu = True, -1.0
            elif sym["shift"] == 0:
                self.keep, self.test = np.flatnonzero(signs > 0), np.flatnonzero(signs < 0)
            else:
                raise ParameterError(
                    f"a pitchfork curve needs a spatial symmetry or one shifted by half a period with an odd period "
                    f"multiple; system `{model.name}` shifts by {sym['shift']:g} of the period, k = {k}"
                )
        self.start_tracking()

    def start_tracking(self):
        """No borders, orientation or remembered coefficients yet."""
        self.borders: tuple[np.ndarray, np.ndarray] | None = None
        self._last: tuple | None = None
        self._orient: np.ndarray | None = None
        self._forms: dict = {}

    def set_up(self, model: Model, curve: str, allowed, free: str, name: str, fixed: dict, k: int):
        """The checked parameters (two different ones of the model's) and the curve's kind."""
        if curve not in allowed:
            raise ParameterError(f"a {self.kind} is one of {', '.join(allowed)}, got {curve!r}")
        model.parameter(free)
        model.parameter(name)
        if free == name:
            raise ParameterError(f"a curve needs two different parameters, got {free!r} twice")
        self.model, self.curve, self.free, self.name, self.k = model, curve, free, name, k
        self.fixed = {p: v for p, v in fixed.items() if p not in (free, name)}

    # the unknowns z = (x's kept coordinates, p1) and the full state
    def state(self, z) -> np.ndarray:
        x = np.zeros(self.model.n)
        x[self.keep] = z[:-1]
        return x

    def unknowns(self, x, p1) -> np.ndarray:
        return np.append(np.asarray(x, dtype=float)[self.keep], float(p1))

    def shooter(self, p1: float, p2: float) -> Shooter:
        sh = Shooter(self.model, self.model.constants({**self.fixed, self.free: p1, self.name: p2}), self.k, self.s)
        bad = sh.problem()
        if bad:
            raise ParameterError(bad[1])
        return sh

    def _map(self, z, p2):
        """(G, M, DP) at (z, p2), or None where the flow fails."""
        x = self.state(z)
        sh = self.shooter(z[-1], p2)
        y, D, code, _ = sh.half_map(x) if self.half else sh.flow(x)
        if code != st.OK:
            return None
        M = D[np.ix_(self.test, self.test)] - self.mu * np.eye(len(self.test))
        return (y - x)[self.keep], M, D

    def set_borders(self, M):
        """b, c: M's left and right singular vectors for its smallest singular value."""
        U, _, Vt = np.linalg.svd(M)
        self.borders = (U[:, -1], Vt[-1])

    def g(self, M) -> float:
        """The bordered system's last unknown: zero where M is singular."""
        if self.borders is None:
            self.set_borders(M)
        assert self.borders is not None
        b, c = self.borders
        m = len(b)
        A = np.zeros((m + 1, m + 1))
        A[:m, :m], A[:m, m], A[m, :m] = M, b, c
        rhs = np.zeros(m + 1)
        rhs[m] = 1.0
        return float(np.linalg.solve(A, rhs)[m])

    def _f(self, z, p2):
        r = self._map(z, p2)
        return None if r is None else (np.append(r[0], self.g(r[1])), r)

    def residual(self, z, p2):
        """(F = (G, g), its Jacobian in z, Phi's multipliers) at (z, p2), or None where a flow fails."""
        base = self._f(z, p2)
        if base is None:
            return None
        F, (_, M, D) = base
        m = len(z)
        J = np.empty((m, m))
        J[: m - 1, : m - 1] = self.jacobian_x(D)
        for j in range(m):
            h = self.fd * max(1.0, abs(z[j]))
            zj = z.copy()
            zj[j] += h
            out = self._f(zj, p2)
            if out is None:
                return None
            d = (out[0] - F) / h
            if j == m - 1:
                J[:, j] = d
            else:
                J[m - 1, j] = d[-1]
        self._last = (z.copy(), float(p2), M, D)
        return F, J, self.spectrum(D)

    def jacobian_x(self, D) -> np.ndarray:
        """G's derivative in x's unknowns: DP - I."""
        return D[np.ix_(self.keep, self.keep)] - np.eye(len(self.keep))

    def spectrum(self, D) -> np.ndarray:
        """The orbit's Floquet multipliers (a symmetric orbit's are the squares of H's)."""
        return sorted_eigvals(D @ D) if self.half else sorted_eigvals(D)

    def g_only(self, z, p2):
        out = self._f(z, p2)
        return None if out is None else out[0]

    def tol(self, z) -> float:
        return float(self.s["tol"]) * state_scale(self.state(z))

    def accept(self, z, p2):
        """A point was accepted: the borders become its M's singular vectors, a fold's eigenvector
        its orientation for the cusp test."""
        last = self._last
        if last is not None and last[1] == p2 and np.array_equal(last[0], z):
            M, D = last[2], last[3]
        else:
            r = self._map(z, p2)
            if r is None:
                return
            M, D = r[1], r[2]
        self.set_borders(M)
        if self.curve == "fold":
            w, V = np.linalg.eig(D)
            q = V[:, int(np.argmin(np.abs(w - self.fold_at)))].real
            q = q / np.linalg.norm(q)
            self._orient = -q if self._orient is not None and q @ self._orient < 0 else q

    @property
    def degeneracy(self) -> str:
        """The name of the point where the curve's coefficient vanishes."""
        return DEGENERACIES[self.curve]

    def degeneracies(self, z, p2, steps=(1,)) -> dict:
        """{degeneracy: the curve's normal-form coefficient at (z, p2) at each multiple of the
        difference step}, nan where it is not defined; {} where the curve began at a double
        multiplier (`codim2` False) or where the tests are off (`forms` False)."""
        if not (self.codim2 and self.forms):
            return {}
        key = (np.asarray(z, dtype=float).tobytes(), float(p2), tuple(steps))
        if key not in self._forms:
            if len(self._forms) >= FORMS_KEPT:
                self._forms.pop(next(iter(self._forms)))
            self._forms[key] = self.coefficients(np.asarray(z, dtype=float), float(p2), steps)
        return {self.degeneracy: self._forms[key]}

    def coefficients(self, z, p2, steps) -> tuple:
        """The normal-form coefficient of the curve's kind at each multiple of the difference step."""
        sh, last = self.shooter(z[-1], p2), self._last
        A = last[3] if last is not None and last[1] == p2 and np.array_equal(last[0], z) else None
        return orbit_coefficients(sh, self.curve, self.state(z), self.half, self._orient, steps, A)

    def describe(self, z, p2) -> dict:
        x = self.state(z)
        sh = self.shooter(z[-1], p2)
        symmetric = True if self.curve == "pitchfork" else symmetry_of(sh, x)[0]
        H, amp = harmonics(sh, x, self.k * int(self.s["harmonics"]), int(self.s["samples"]), bool(symmetric))
        return {"amplitude": amp, "harmonics": H[:, self.k :: self.k], "symmetric": symmetric}

    def critical_index(self, spectrum) -> int:
        """The multiplier on its crossing: the one nearest +1 (fold, pitchfork) or -1."""
        target = -1.0 if self.curve == "period_doubling" else 1.0
        return int(np.argmin(np.abs(spectrum - target)))

    def excluded(self, spectrum) -> list[int]:
        """The critical multipliers (one here; a Neimark-Sacker curve's pair)."""
        return [self.critical_index(spectrum)]

    def others(self, spectrum) -> tuple[list[int], np.ndarray]:
        """The indices and values of the multipliers that are not critical."""
        rest = [j for j in range(len(spectrum)) if j not in self.excluded(spectrum)]
        return rest, spectrum[rest]

    def is_stable(self, spectrum) -> bool:
        """Whether every other multiplier is inside the unit circle: the curve bounds a region of
        stable orbits there."""
        return bool(np.all(np.abs(self.others(spectrum)[1]) < 1))

    def tests(self, spectrum) -> dict:
        """Codimension-2 test functions over the other multipliers (MatCont's for cycles, by the
        multipliers alone): a real one through -1 or +1 and a complex pair through the unit circle.
        None where the curve began at a double multiplier (`codim2` False: they would flicker)."""
        if not self.codim2:
            return {}
        others = self.others(spectrum)[1]
        tests: dict = {name: float(np.prod(others - t).real) for name, t in self.crossings().items()}
        tests[self.pair_crossing] = pairs_outside(others)
        return tests

    @property
    def pair_crossing(self) -> str:
        """The name of the point where another complex pair crosses the unit circle."""
        return {"period_doubling": "flip_neimark_sacker", "neimark_sacker": "double_neimark_sacker"}.get(
            self.curve, f"{self.curve}_neimark_sacker"
        )

    def crossings(self) -> dict:
        """The codimension-2 points where another real multiplier reaches +1 or -1, by name."""
        if self.curve == "period_doubling":
            return {"fold_flip": 1.0, "resonance_1_2": -1.0}
        return {f"{self.curve}_flip": -1.0, "resonance_1_1": 1.0}

    def critical(self, kind, spectrum):
        """(index of the multiplier crossing, a smooth test): the curve's own, or for a
        codimension-2 test the other multiplier nearest its crossing."""
        if kind in (self.curve, self.degeneracy):
            c = self.critical_index(spectrum)
            return c, float(abs(spectrum[c]) - 1)
        rest, others = self.others(spectrum)
        t = self.crossings().get(kind)
        if t is None:
            j, test = nearest_pair(others)
            return rest[j], test
        j = int(np.argmin(np.where(is_complex(others), np.inf, np.abs(others.real - t))))
        return rest[j], float((np.prod(others - t) / np.prod(1 + np.abs(others))).real)

    def distance(self, kind, mu) -> float:
        t = self.crossings().get(kind)
        return float(abs(abs(mu) - 1) if t is None else abs(mu - t))

    @staticmethod
    def normal_form(kind, x, p):
        """No normal form of a codimension-2 point (its coefficients of higher order) yet."""
        return math.nan, math.nan, ""

    def classify(self, kind, x, p, was_symmetric) -> str:
        return kind

    def matrix(self, z, p2):
        r = self._map(z, p2)
        return None if r is None else r[2]


@dataclass
class Curve:
    """A continued bifurcation curve: per point the two parameters, the orbit's state at t0, its
    multipliers, whether the others are inside the unit circle (`stable`) and each state's max
    |value| over the orbit; `origin`, the event it was started from."""

    system: str
    kind: str  # fold, period_doubling, pitchfork, neimark_sacker; hopf (a slow flow's)
    parameter: str  # p2, continued
    free: str  # p1, solved for
    fixed: dict
    period_multiple: int
    state_labels: tuple
    origin: dict
    values: list = field(default_factory=list)
    free_values: list = field(default_factory=list)
    states: list = field(default_factory=list)
    spectra: list = field(default_factory=list)
    stable: list = field(default_factory=list)
    amplitude: list = field(default_factory=list)
    residuals: list = field(default_factory=list)
    events: list = field(default_factory=list)  # codimension-2 points: dicts of kind, both values, state
    status: str = "ok"
    message: str = ""
    model: Model | None = field(default=None, repr=False, compare=False)  # for to_xarray's names and units

    def to_xarray(self):
        """This curve alone as a curves file's Dataset (`Curves.to_xarray`: all of them)."""
        from ..curves import to_dataset

        return to_dataset([self], self.model, {})

    def nearest(self, points, scale) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For each (parameter, free parameter) point: its distance from the curve's polyline with
        each coordinate divided by its `scale` (grid steps, say), the chord nearest it and where
        along that chord (0 to 1); inf where the curve has fewer than two points."""
        pts = np.asarray(points, dtype=float).reshape(-1, 2) / scale
        k = np.arange(len(pts))
        if len(self.values) < 2:
            return np.full(len(pts), np.inf), np.zeros(len(pts), int), np.zeros(len(pts))
        xy = np.column_stack([self.values, self.free_values]) / scale
        a, d = xy[:-1], np.diff(xy, axis=0)
        rel = pts[:, None, :] - a[None]
        t = np.clip(np.einsum("pkj,kj->pk", rel, d) / np.maximum(np.einsum("kj,kj->k", d, d), 1e-300), 0, 1)
        gaps = np.linalg.norm(rel - t[..., None] * d[None], axis=2)
        j = np.argmin(gaps, axis=1)
        return gaps[k, j], j, t[k, j]


def continue_curve(
    problem: CurveProblem,
    stepper,
    state,
    free_value: float,
    value: float,
    span: tuple[float, float],
    origin: dict,
    free_span: tuple[float, float] | None = None,
) -> Curve:
    """The curve through the orbit `state` at free = free_value, name = value (a located event's
    point, or a guess near the curve): corrected there with name held, then continued towards both
    ends of `span`, each way until `name` leaves span or the free parameter leaves free_span; the
    points run along the curve: the walk towards span's lower end reversed, then the one towards
    its upper end."""
    curve = Curve(
        problem.model.name,
        problem.curve,
        problem.name,
        problem.free,
        dict(problem.fixed),
        problem.k,
        tuple(problem.model.state_labels),
        origin,
        model=problem.model,
    )
    z0 = np.append(problem.unknowns(state, free_value), float(value))
    first = stepper.correct(z0, np.append(np.zeros(len(z0) - 1), 1.0))
    if first is None:
        curve.status = "failed"
        curve.message = f"no {problem.curve} point near {problem.free} = {free_value:.6g} at {problem.name} = {value:g}"
        return curve
    z1 = first[0]
    problem.accept(z1[:-1], z1[-1])
    borders, orient, halves = problem.borders, problem._orient, []
    points: list[tuple] = []
    lo, hi = min(span), max(span)
    flo, fhi = (-math.inf, math.inf) if free_span is None else (min(free_span), max(free_span))
    tiny = 1e-9 * max(1.0, hi - lo)

    def stop(z):
        return not (lo - tiny <= z[-1] <= hi + tiny and flo <= z[-2] <= fhi)

    def land(z, z1):
        """The point between z and z1 on the bound that z1 passed, and that coordinate's unit vector."""
        for i, (a, b) in ((-1, (lo, hi)), (-2, (flo, fhi))):
            edge = a if z1[i] < a else b if z1[i] > b else None
            if edge is not None and math.isfinite(edge) and z1[i] != z[i]:
                e = np.zeros(len(z))
                e[i] = 1.0
                return z + (edge - z[i]) / (z1[i] - z[i]) * (z1 - z), e
        return None

    for end in (lo, hi):
        if abs(end - z1[-1]) <= 1e-12 * max(1.0, abs(end)):
            continue
        problem.borders, problem._orient, problem._forms = borders, orient, {}  # each way from the start's
        half = stepper.walk(Branch.of(problem), z1, end - z1[-1], stop, land=land)
        if half.status == "ok":
            z = np.append(half.states[-1], half.values[-1])
            at_free = not flo < z[-2] < fhi and lo < z[-1] < hi  # on (or past) the free parameter's bound
            out = f"{problem.free} = {z[-2]:.6g}" if at_free else f"{problem.name} = {z[-1]:.6g}"
            half.message = f"reached {out} (the end of its span) at {problem.name} = {z[-1]:.6g}"
        rows = list(zip(half.values, half.states, half.spectra, half.stable, half.amplitude, half.residuals))
        points += rows[::-1] if end < z1[-1] else rows[1 if points else 0 :]  # the start once
        halves.append(half)
        for e in half.events[::-1] if end < z1[-1] else half.events:
            curve.events.append(
                {
                    "kind": e.kind,
                    problem.name: e.value,
                    problem.free: float(e.state[-1]),
                    "state": problem.state(e.state),
                    "spectrum": e.spectrum,
                    "accuracy": e.accuracy,
                }
            )
    for value_, z, spec, stable, amp, res in points:
        curve.values.append(float(value_))
        curve.free_values.append(float(z[-1]))
        curve.states.append(problem.state(z))
        curve.spectra.append(spec)
        curve.stable.append(bool(stable))
        curve.amplitude.append(amp)
        curve.residuals.append(float(res))
    bad = [h for h in halves if h.status != "ok"]
    curve.status = bad[0].status if bad else "ok"
    curve.message = "; ".join(h.message for h in halves)
    return curve
