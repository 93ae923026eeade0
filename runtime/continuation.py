"""Pseudo-arclength continuation of a branch of solutions in one parameter, with the bifurcations
on it detected and located (Keller 1977; Kuznetsov, Elements of Applied Bifurcation Theory,
ch. 10; the test functions of AUTO and MatCont).

One algorithm for two kinds of solution, each a `BranchProblem`:
- periodic orbits of a forced system (`OrbitProblem`: G = phi_kT(x; p) - x, the spectrum the
  Floquet multipliers; folds at +1, period doublings at -1, Neimark-Sacker points where a complex
  pair crosses the unit circle; on a symmetric orbit a +1 crossing is a fold or, where the
  half-period map's multiplier is -1, a symmetry-breaking pitchfork);
- fixed points of an autonomous system such as a slow flow (`FixedPointProblem`: G = f(x; p), the
  spectrum the Jacobian's eigenvalues; folds at 0, Hopf points where a complex pair crosses the
  imaginary axis).

A step: the tangent v of the branch (the null vector of [G_x | G_p], oriented as the last one), a
predictor z + ds v, and Newton on (G(z) = 0, v.(z - z_pred) = 0). ds halves when Newton fails and
grows by 1.5 after an easy step, within [ds_min, ds_max]. An event between two points is located
by the secant-bisection method on its test function along the same predictor line, until the
critical multiplier (eigenvalue) is within locate_tol of its crossing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from . import status as st
from .model import Model, ParameterError
from .orbit import Shooter, check_settings, half_period_map, harmonics, sorted_eigvals, state_scale, symmetry_of
from .settings import Settings, setting


# max_unstable: a branch switched onto at a period doubling or pitchfork stops after this many
# unstable points in a row (past its own next bifurcation it is of little use and, with
# multipliers in the hundreds and k periods per flow, costs the most). The first branch runs on
# (its unstable parts, the middle of a fold's S, are part of the picture).
@dataclass(frozen=True)
class ContinuationSettings(Settings):
    """The pseudo-arclength stepper's settings (`continue`, `robochaos.continuation`)."""

    kind: ClassVar[str] = "continuation setting"
    ds: float = setting(0.01, "first arclength step", gt=0)
    ds_min: float = setting(1e-6, "smallest arclength step (the branch stops below it)", gt=0)
    ds_max: float = setting(0.05, "largest arclength step", gt=0)
    max_points: int = setting(400, "points per branch at most", ge=2)
    max_unstable: int = setting(25, "a switched branch stops after this many unstable points in a row", ge=2)
    corrector_iter: int = setting(8, "Newton iterations of the corrector at most", ge=2)
    locate_tol: float = setting(1e-6, "an event is located until its test function is below it", gt=0)
    fd_step: float = setting(1e-7, "finite-difference step of the parameter derivative", gt=0)

    def check(self):
        if not self.ds_min <= self.ds <= self.ds_max:
            raise ParameterError(f"need ds_min <= ds <= ds_max, got {self.ds_min}, {self.ds}, {self.ds_max}")


CONTINUATION_DEFAULTS = ContinuationSettings.defaults()
EVENTS = ("fold", "period_doubling", "neimark_sacker", "pitchfork", "hopf")


@dataclass(frozen=True)
class Event:
    """A bifurcation located on a branch: `kind` in EVENTS, at parameter value `value`, with the
    state, spectrum and critical eigenvector there (`vector`, for switching branches), and the
    test function's magnitude where it was located (`accuracy`)."""

    kind: str
    value: float
    state: np.ndarray
    spectrum: np.ndarray
    vector: np.ndarray
    accuracy: float
    index: int  # the branch point after which it lies

    def to_dict(self) -> dict:
        return {
            "kind": self.kind,
            "value": self.value,
            "state": self.state.tolist(),
            "spectrum": [[float(z.real), float(z.imag)] for z in self.spectrum],
            "accuracy": self.accuracy,
            "after_point": self.index,
        }


@dataclass
class Branch:
    """A continued branch: per point the parameter, state, spectrum, stability and amplitudes."""

    system: str
    parameter: str
    kind: str  # "orbit" or "fixed_point"
    state_labels: tuple
    fixed: dict
    period_multiple: int = 0
    values: list = field(default_factory=list)
    states: list = field(default_factory=list)
    spectra: list = field(default_factory=list)
    stable: list = field(default_factory=list)
    symmetric: list = field(default_factory=list)
    amplitude: list = field(default_factory=list)  # max |x_i| over the orbit (|x_i| for a fixed point)
    harmonics: list = field(default_factory=list)  # (n, H): amplitude at j x the forcing frequency, j = 1..H
    events: list = field(default_factory=list)
    status: str = "ok"
    message: str = ""

    @property
    def first_harmonic(self) -> list:
        """Each point's amplitudes at the forcing frequency (NaN for fixed points)."""
        return [h[:, 0] if h.shape[1] else np.full(h.shape[0], np.nan) for h in self.harmonics]


def _complex(z) -> np.ndarray:
    """Which of the eigenvalues z are complex (not real to rounding)."""
    return np.abs(z.imag) > 1e-9 * np.maximum(1, np.abs(z))


class OrbitProblem:
    """Period-k orbits of `model` along parameter `name`, the others fixed."""

    kind = "orbit"

    def __init__(self, model: Model, name: str, fixed: dict, k: int, settings: dict):
        model.parameter(name)
        self.model, self.name, self.fixed, self.k = model, name, dict(fixed), k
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

    def g_only(self, x, p):
        sh = self.shooter(p)
        Y, code, _ = sh.states(x, [sh.t0, sh.t0 + self.k * sh.T])
        return None if code != st.OK else Y[-1] - x

    def tol(self, x) -> float:
        return float(self.s["tol"]) * state_scale(x)

    def describe(self, x, p) -> dict:
        sh = self.shooter(p)
        symmetric, _ = symmetry_of(sh, x)
        H, amp = harmonics(sh, x, self.k * int(self.s["harmonics"]), int(self.s["samples"]))
        return {"amplitude": amp, "harmonics": H[:, self.k :: self.k], "symmetric": symmetric}

    @staticmethod
    def is_stable(spectrum) -> bool:
        return bool(np.max(np.abs(spectrum)) < 1)

    @staticmethod
    def tests(spectrum) -> dict:
        """Test functions whose sign change marks an event: det(Phi - I), det(Phi + I), and the number
        of complex multipliers outside the unit circle."""
        mu = spectrum
        cplx = _complex(mu)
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
        cplx = _complex(mu)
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

    def classify(self, kind, x, p, was_symmetric) -> str:
        """On a symmetric branch, a +1 crossing is a pitchfork where the half-period map's multiplier
        is -1, a fold where it is +1. (At the crossing itself the orbit's symmetry is not pinned:
        G cannot see an asymmetric change along H's -1 eigenvector, so the branch's flag decides.)"""
        if kind == "fold" and was_symmetric:
            half = half_period_map(self.shooter(p), x)
            if half is not None and np.min(np.abs(half[1] + 1)) < np.min(np.abs(half[1] - 1)):
                return "pitchfork"
        return kind

    def matrix(self, x, p):
        """The linearisation whose eigenvector at an event is the critical direction."""
        r = self.residual(x, p)
        return r[1] + np.eye(len(x))


class FixedPointProblem:
    """Fixed points of an autonomous `model` (a slow flow) along parameter `name`."""

    kind = "fixed_point"

    def __init__(self, model: Model, name: str, fixed: dict, settings: dict):
        model.parameter(name)
        unknown = sorted(set(settings) - {"tol"})
        if unknown:
            raise ParameterError(f"unknown fixed-point setting {', '.join(unknown)}; allowed: tol")
        self.model, self.name, self.fixed, self.k = model, name, dict(fixed), 0
        self.s = {"tol": float(settings.get("tol", 1e-10))}

    def _c(self, p):
        return self.model.constants({**self.fixed, self.name: p})

    def residual(self, x, p):
        c = self._c(p)
        G = self.model.kernels.rhs(0.0, x, c)
        J = self.model.kernels.jacobian(0.0, x, c)
        if not (np.all(np.isfinite(G)) and np.all(np.isfinite(J))):
            return None
        return G, J, sorted_eigvals_flow(J)

    def g_only(self, x, p):
        G = self.model.kernels.rhs(0.0, x, self._c(p))
        return G if np.all(np.isfinite(G)) else None

    def tol(self, x) -> float:
        return self.s["tol"] * state_scale(x)

    def describe(self, x, p) -> dict:
        return {"amplitude": np.abs(x), "harmonics": np.empty((len(x), 0)), "symmetric": None}

    @staticmethod
    def is_stable(spectrum) -> bool:
        return bool(np.max(spectrum.real) < 0)

    @staticmethod
    def tests(spectrum) -> dict:
        lam = spectrum
        cplx = _complex(lam)
        return {"fold": float(np.prod(lam).real), "hopf": int(np.sum(cplx & (lam.real > 0)))}

    @staticmethod
    def critical(kind, spectrum):
        lam = spectrum
        if kind == "fold":
            i = int(np.argmin(np.abs(lam)))
            return i, float(lam[i].real)
        cplx = _complex(lam)
        d = np.where(cplx, np.abs(lam.real), np.inf)
        i = int(np.argmin(d))
        return i, float(lam[i].real)

    @staticmethod
    def distance(kind, lam) -> float:
        return float(abs(lam) if kind == "fold" else abs(lam.real))

    def classify(self, kind, x, p, was_symmetric) -> str:
        return kind

    def matrix(self, x, p):
        return self.residual(x, p)[1]


def sorted_eigvals_flow(J) -> np.ndarray:
    w = np.linalg.eigvals(J)
    return w[np.lexsort((-w.imag, -w.real))]


def _check(s: dict) -> dict:
    return ContinuationSettings.of(s).as_dict()


class Continuation:
    """The pseudo-arclength stepper over one BranchProblem."""

    def __init__(self, problem, settings: dict):
        self.pb, self.s = problem, _check(settings)

    def jacobian(self, x, p):
        """(G, [G_x | G_p], spectrum): G_p by a forward difference of G; None where the flow fails or
        p leaves the parameter's allowed range (the step is then shortened)."""
        h = self.s["fd_step"] * max(1.0, abs(p))
        try:
            r = self.pb.residual(x, p)
            if r is None:
                return None
            G, Gx, spec = r
            Gh = self.pb.g_only(x, p + h)
        except ParameterError:
            return None
        if Gh is None:
            return None
        return G, np.column_stack([Gx, (Gh - G) / h]), spec

    @staticmethod
    def tangent(A, previous):
        """The unit null vector of A (n x (n+1)), oriented along `previous`."""
        v = np.linalg.svd(A)[2][-1]
        return -v if v @ previous < 0 else v

    def correct(self, z_pred, v):
        """Newton on (G, v.(z - z_pred)) from z_pred: (z, A, spectrum, iterations) or None."""
        z = z_pred.copy()
        n = len(z) - 1
        for it in range(self.s["corrector_iter"] + 1):
            r = self.jacobian(z[:n], z[n])
            if r is None:
                return None
            G, A, spec = r
            if np.max(np.abs(G)) <= self.pb.tol(z[:n]):
                return z, A, spec, it
            if it == self.s["corrector_iter"]:
                return None
            try:
                dz = np.linalg.solve(np.vstack([A, v]), -np.append(G, v @ (z - z_pred)))
            except np.linalg.LinAlgError:
                return None
            z = z + dz
            if not np.all(np.isfinite(z)):
                return None
        return None

    def locate(self, kind, za, va, ds_b):
        """The point between za (sigma = 0) and za + ds_b va where the event's test function crosses
        zero: secant-bisection (Illinois) in sigma, until the critical multiplier is within locate_tol of its
        crossing. (z, spectrum, that distance)."""

        def g(sigma):
            out = self.correct(za + sigma * va, va)
            if out is None:
                return None
            z, _, spec, _ = out
            i, test = self.pb.critical(kind, spec)
            return test, z, spec, self.pb.distance(kind, spec[i])

        lo, hi = 0.0, ds_b
        ga, gb = g(lo), g(hi)
        if ga is None or gb is None or not ga[0] * gb[0] <= 0:
            return None  # no crossing of this test (e.g. a complex pair outside the circle turned real)
        best = min((ga, gb), key=lambda r: r[3])
        fa, fb = ga[0], gb[0]
        side = 0
        for _ in range(60):
            if best[3] <= self.s["locate_tol"] or abs(hi - lo) < 1e-15 * max(1.0, abs(ds_b)):
                break
            mid = hi - fb * (hi - lo) / (fb - fa) if fb != fa and fa * fb < 0 else (lo + hi) / 2
            if not min(lo, hi) < mid < max(lo, hi):
                mid = (lo + hi) / 2
            gm = g(mid)
            if gm is None:
                return None
            if gm[3] < best[3]:
                best = gm
            if gm[0] * fb < 0:
                lo, fa = hi, fb
                side = 0
            else:
                fa = fa / 2 if side == 1 else fa
                side = 1
            hi, fb = mid, gm[0]
        return best[1], best[2], best[3]

    def run(self, branch: Branch, z0, direction: float, stop, v0=None, max_unstable=None):
        """Continue from the solution z0 = (x, p): dp/ds starts with the sign of `direction` (or
        along v0); stop(p) says when the branch has left the range."""
        n = len(z0) - 1
        r = self.jacobian(z0[:n], z0[n])
        if r is None:
            branch.status, branch.message = "failed", "the flow failed at the first point"
            return branch
        _, A, spec = r
        guide = v0 if v0 is not None else np.append(np.zeros(n), math.copysign(1.0, direction))
        v = self.tangent(A, guide)
        z = z0
        self._record(branch, z, spec)
        ds = self.s["ds"]
        unstable = 0
        while len(branch.values) < self.s["max_points"]:
            out = self.correct(z + ds * v, v)
            if out is None:
                ds /= 2
                if ds < self.s["ds_min"]:
                    branch.status = "step_too_small"
                    branch.message = (
                        f"the corrector failed at every step down to ds_min = {self.s['ds_min']:g} "
                        f"after {self.pb.name} = {z[n]:.6g}"
                    )
                    break
                continue
            z1, A1, spec1, iters = out
            self._events(branch, z, v, ds, spec, spec1)
            v1 = self.tangent(A1, v)
            z, v, spec = z1, v1, spec1
            self._record(branch, z, spec)
            if stop(z[n]):
                break
            unstable = 0 if branch.stable[-1] else unstable + 1
            if max_unstable is not None and unstable >= max_unstable:
                branch.status = "unstable"
                branch.message = f"stopped after {unstable} unstable points in a row (max_unstable)"
                break
            if iters <= 3:
                ds = min(ds * 1.5, self.s["ds_max"])
        else:
            branch.status, branch.message = "max_points", f"stopped after max_points = {self.s['max_points']}"
        if branch.status == "ok":
            branch.message = f"reached {self.pb.name} = {z[n]:.6g}"
        return branch

    def _record(self, branch, z, spec):
        n = len(z) - 1
        info = self.pb.describe(z[:n], z[n])
        branch.values.append(float(z[n]))
        branch.states.append(z[:n].copy())
        branch.spectra.append(spec)
        branch.stable.append(self.pb.is_stable(spec))
        branch.symmetric.append(info["symmetric"])
        branch.amplitude.append(info["amplitude"])
        branch.harmonics.append(info["harmonics"])

    def _events(self, branch, za, va, ds, spec_a, spec_b):
        ta, tb = self.pb.tests(spec_a), self.pb.tests(spec_b)
        n = len(za) - 1
        for kind in ta:
            a, b = ta[kind], tb[kind]
            crossed = (a != b) if isinstance(a, int) else (a * b < 0)
            if not crossed:
                continue
            found = self.locate(kind, za, va, ds)
            if found is None:
                continue
            z, spec, _ = found
            x, p = z[:n], z[n]
            i, _ = self.pb.critical(kind, spec)
            acc = self.pb.distance(kind, spec[i])
            w, V = np.linalg.eig(self.pb.matrix(x, p))
            j = int(np.argmin(np.abs(w - spec[i])))
            vec = V[:, j]
            vec = (vec / np.linalg.norm(vec)).real if abs(spec[i].imag) < 1e-12 else vec / np.linalg.norm(vec)
            branch.events.append(
                Event(
                    self.pb.classify(kind, x, p, branch.symmetric[-1]),
                    float(p),
                    x.copy(),
                    spec,
                    vec,
                    acc,
                    len(branch.values) - 1,
                )
            )


def continue_branch(problem, start_state, start_value: float, end_value: float, **settings) -> Branch:
    """Continue `problem`'s branch from a solution at start_value towards end_value."""
    cont = Continuation(problem, settings)
    model = problem.model
    branch = Branch(
        model.name,
        problem.name,
        problem.kind,
        tuple(model.state_labels),
        dict(problem.fixed),
        period_multiple=problem.k,
    )
    lo, hi = sorted((start_value, end_value))
    span = hi - lo
    stop = lambda p: not (lo - 1e-9 * max(1, span) <= p <= hi + 1e-9 * max(1, span))  # noqa: E731
    z0 = np.append(np.asarray(start_state, dtype=float), float(start_value))
    return cont.run(branch, z0, end_value - start_value, stop)


def _is_new(kind, base, x, p) -> bool:
    """Whether a solution found from a switch is off the old branch: not of the old period (period
    doubling), or not symmetric (pitchfork)."""
    if kind == "period_doubling":
        G = base.g_only(x, p)
        return G is not None and float(np.max(np.abs(G))) > 1e3 * base.tol(x)
    return base.describe(x, p)["symmetric"] is False


# A switched branch starts from the bifurcation point offset by SWITCH_FIRST x the state's size along
# the critical eigenvector, doubled until Newton converges onto the new branch (SWITCH_TRIES times):
# the new branch's parameter moves by about the square of the offset, so its first point lies within
# ~1e-8 of its birth and no bifurcation between them is missed (a period-8 orbit's stable interval
# in the PD robot's cascade is 2e-3 wide; an offset of 1e-2 started the branch past it).
SWITCH_FIRST, SWITCH_TRIES = 1e-4, 14


def switch_branch(problem_factory, branch: Branch, event: Event, end_value: float, **settings) -> Branch:
    """Continue the branch born at a period doubling (period 2k) or a pitchfork (the asymmetric
    branch) from `event`: the new branch leaves the event point along the critical eigenvector."""
    if event.kind not in ("period_doubling", "pitchfork"):
        raise ParameterError(f"branch switching needs a period_doubling or pitchfork event, got {event.kind!r}")
    k = branch.period_multiple * (2 if event.kind == "period_doubling" else 1)
    problem = problem_factory(k)
    cont = Continuation(problem, settings)
    n = len(event.state)
    v = np.append(np.real(event.vector), 0.0)
    v /= np.linalg.norm(v)
    h = SWITCH_FIRST * state_scale(event.state)
    z_event = np.append(event.state, event.value)
    base = problem_factory(branch.period_multiple)
    out = None
    for _ in range(SWITCH_TRIES):
        out = cont.correct(z_event + h * v, v)
        if out is not None and _is_new(event.kind, base, out[0][:n], out[0][n]):
            break
        h *= 2
        out = None
    new = Branch(branch.system, branch.parameter, branch.kind, branch.state_labels, branch.fixed, period_multiple=k)
    if out is None:
        new.status, new.message = "failed", f"no {event.kind} branch found near {branch.parameter} = {event.value:.6g}"
        return new
    z1 = out[0]
    lo, hi = sorted((event.value, end_value))
    span = max(hi - lo, 1e-12)
    stop = lambda p: not (lo - 0.05 * span <= p <= hi + 1e-9 * span)  # noqa: E731
    return cont.run(new, z1, end_value - event.value, stop, v0=z1 - z_event, max_unstable=cont.s["max_unstable"])


def split_settings(settings: dict) -> tuple[dict, dict]:
    """(orbit settings, continuation settings) from one dict; anything else is an error."""
    from .orbit import ORBIT_DEFAULTS

    unknown = sorted(set(settings) - set(ORBIT_DEFAULTS) - set(CONTINUATION_DEFAULTS))
    if unknown:
        raise ParameterError(
            f"unknown setting {', '.join(unknown)}; allowed: {', '.join([*ORBIT_DEFAULTS, *CONTINUATION_DEFAULTS])}"
        )
    return (
        {k: v for k, v in settings.items() if k in ORBIT_DEFAULTS},
        {k: v for k, v in settings.items() if k in CONTINUATION_DEFAULTS},
    )


def check(settings: dict, kind: str = "orbit"):
    """Raise ParameterError naming the first setting not allowed for a continuation of `kind`
    (orbit: the orbit and continuation settings and `max_branches`; fixed_point: the continuation's
    and `tol`)."""
    if kind == "orbit":
        settings = dict(settings)
        k = settings.pop("max_branches", 1)
        if isinstance(k, bool) or not isinstance(k, int) or k < 1:
            raise ParameterError(f"`max_branches` must be an integer >= 1, got {k!r}")
        orbit_s, cont_s = split_settings(settings)
        check_settings(orbit_s)
        _check(cont_s)
    else:
        _check({k: v for k, v in settings.items() if k != "tol"})


def _failed(model, name, kind, fixed, k, message) -> Branch:
    return Branch(
        model.name, name, kind, tuple(model.state_labels), fixed, period_multiple=k, status="failed", message=message
    )


def continue_orbits(
    model: Model,
    name: str,
    start_value: float,
    end_value: float,
    params: dict | None = None,
    start="rest",
    *,
    period_multiple: int = 1,
    switch: bool = True,
    max_branches: int = 6,
    **settings,
) -> list[Branch]:
    """The branch of period-k orbits through the one reached from `start` at name = start_value,
    continued to end_value; with `switch`, the branches born at its period doublings and pitchforks
    too (and theirs), up to max_branches in all. Branch 0 is the first."""
    from .orbit import periodic_orbit

    check(settings, "orbit")
    orbit_s, cont_s = split_settings(settings)
    model.parameter(name)
    fixed = {k: v for k, v in (params or {}).items() if k != name}
    orb = periodic_orbit(model, {**fixed, name: start_value}, start, period_multiple=period_multiple, **orbit_s)
    if orb.status in ("no_period", "invalid_multiple"):
        raise ParameterError(orb.message)
    if not orb.ok:
        return [
            _failed(
                model,
                name,
                "orbit",
                fixed,
                period_multiple,
                f"no periodic orbit at {name} = {start_value:g} to start from: {orb.message}",
            )
        ]
    factory = lambda k: OrbitProblem(model, name, fixed, k, orbit_s)  # noqa: E731
    branches = [continue_branch(factory(period_multiple), orb.state, start_value, end_value, **cont_s)]
    todo = list(branches) if switch else []
    while todo and len(branches) < max_branches:
        branch = todo.pop(0)
        for event in branch.events:
            if event.kind in ("period_doubling", "pitchfork") and len(branches) < max_branches:
                new = switch_branch(factory, branch, event, end_value, **cont_s)
                branches.append(new)
                todo.append(new)
    return branches


def continue_fixed_points(
    model: Model, name: str, start_value: float, end_value: float, params: dict | None = None, state=None, **settings
) -> list[Branch]:
    """The branch of fixed points of an autonomous system (a slow flow) through `state` (default:
    the one of smallest amplitude found by seeded Newton starts) at name = start_value, continued to
    end_value, with its folds and Hopf points."""
    from .stability import fixed_points

    model.parameter(name)
    fixed = {k: v for k, v in (params or {}).items() if k != name}
    check(settings, "fixed_point")
    tol = {k: settings.pop(k) for k in ("tol",) if k in settings}
    if state is None:
        fps = fixed_points(model, {**fixed, name: start_value})
        if not fps:
            return [_failed(model, name, "fixed_point", fixed, 0, f"no fixed point found at {name} = {start_value:g}")]
        state = fps[0].state
    problem = FixedPointProblem(model, name, fixed, tol)
    return [continue_branch(problem, state, start_value, end_value, **settings)]
