"""Periodic orbits of a periodically forced system by shooting, and their Floquet multipliers.

Newton on G(x) = phi(t0, t0 + kT, x) - x, where T is the system's forcing period (System.period)
and k the period multiple, compiled (engine `shoot`); the Jacobian Phi - I comes from the
compiled variational equations, and Phi at the converged orbit is the monodromy matrix, whose
eigenvalues are the Floquet multipliers. Where the system declares a symmetry (y, t) -> (S y, t + T/2) and k is odd, an
orbit with S x(t0 + kT/2) = x(t0) is symmetric; its half-period map H(x) = S phi(t0, t0 + kT/2, x)
has multipliers whose squares are the orbit's, and which tell a symmetry-breaking pitchfork
(H's multiplier -1) from a fold (+1) (Swift and Wiesenfeld 1984).

An orbit that cannot be found is a status with its reason, never an exception.
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import dataclass, field, replace
from typing import ClassVar

import numpy as np

from ..base.seeds import SEED
from . import status as st
from .model import Model, ParameterError
from .settings import ATOL, BUDGET_TIME, MAX_NORM, MAX_STEPS, RTOL, Settings, setting


# Shooting needs the flow map to many more digits than the Newton tolerance: rtol 1e-10 and
# atol 1e-12 give residuals near 1e-11 on the robots; tol is on max|G| / max(1, max|x|). The
# transient only brings the state near the attractor: it is integrated to the Lyapunov maps'
# accuracy (transient_rtol, transient_atol), a fifth of the steps at 1e-10. max_start_residual > 0:
# Newton is not tried from a start whose residual exceeds it (relative, as tol): 0, always tried.
@dataclass(frozen=True)
class OrbitSettings(Settings):
    """The settings of a periodic orbit by shooting (`orbit`, `robochaos.orbit`)."""

    kind: ClassVar[str] = "orbit setting"
    rtol: float = setting(1e-10, "relative tolerance of the flow map", gt=0)
    atol: float = setting(1e-12, "absolute tolerance of the flow map", gt=0)
    tol: float = setting(1e-9, "Newton's tolerance on max|x(t0 + kT) - x(t0)| / max(1, max|x|)", gt=0)
    max_iter: int = setting(40, "Newton iterations at most", ge=1)
    transient_periods: int = setting(40, "forcing periods integrated before Newton", ge=0)
    transient_rtol: float = setting(RTOL, "relative tolerance of the transient", gt=0)
    transient_atol: float = setting(ATOL, "absolute tolerance of the transient", gt=0)
    max_start_residual: float = setting(
        0.0, "Newton is not tried from a start whose residual exceeds it (relative, as tol); 0: always", ge=0
    )
    boundary_tol: float = setting(1e-6, "a multiplier within it of modulus 1 is on the boundary", gt=0)
    harmonics: int = setting(5, "harmonics 1..H of the forcing frequency reported", ge=0)
    samples: int = setting(64, "samples over the orbit for its harmonics", ge=8)
    max_norm: float = setting(MAX_NORM, "a state with a component beyond it diverges", gt=0)
    max_steps: int = setting(MAX_STEPS, f"step budget of each flow, per {BUDGET_TIME:g} of the model's time", ge=1)
    segments: int = setting(
        1, "shooting segments: more than 1 is multiple shooting, for strongly unstable or stiff orbits", ge=1
    )
    return_periods: int = setting(
        0,
        "forcing periods searched after the transient for the state that comes back closest after k periods, "
        "Newton's start (an unstable orbit in a chaotic set); 0: the transient's end",
        ge=0,
    )
    transient_time: float = setting(
        100.0, "an autonomous system's time integrated before its cycle is sought", unit="the model's time", ge=0
    )
    max_period: float = setting(
        100.0, "the longest period an autonomous system's cycle is sought at", unit="the model's time", gt=0
    )


ORBIT_DEFAULTS = OrbitSettings.defaults()
STATUSES = st.of(st.ORBIT)  # runtime/status.py
VERDICTS = ("stable", "unstable", "boundary")
# a close return of period k is passed over where the run came back within this factor of it after
# a divisor of k (the orbit near it has that shorter period)
RETURN_PRIME = 10.0
SYMMETRY_TOL = 1e-7  # |S x(t0 + kT/2) - x(t0)| / max(1, |x|) below it: a symmetric orbit


@dataclass(frozen=True)
class PeriodicOrbit:
    """A period-k orbit through `state` at time `t0`, or why there is none (`status`, `message`).

    `multipliers` are the monodromy matrix's eigenvalues, largest modulus first; `verdict` is
    stable (all moduli below 1 - boundary_tol), unstable (one above 1 + boundary_tol) or
    boundary. `harmonics[i, j]` is the amplitude of state i at j/k times the forcing frequency
    (j = 0 the mean); `amplitude[i]` its largest |value| over the orbit.
    """

    system: str
    parameters: dict
    period_multiple: int
    status: str
    message: str
    t0: float = 0.0
    period: float = math.nan
    state: np.ndarray = field(default_factory=lambda: np.empty(0))
    residual: float = math.nan
    iterations: int = 0
    multipliers: np.ndarray = field(default_factory=lambda: np.empty(0, complex))
    verdict: str = ""
    boundary_tol: float = math.nan
    symmetric: bool | None = None
    half_multipliers: np.ndarray | None = None
    harmonics: np.ndarray = field(default_factory=lambda: np.empty((0, 0)))
    amplitude: np.ndarray = field(default_factory=lambda: np.empty(0))
    monodromy: np.ndarray = field(default_factory=lambda: np.empty((0, 0)), repr=False)
    state_labels: tuple = ()
    nsteps: int = 0
    segments: int = 1  # multiple shooting's segments (runtime/cycles.py); 1: single shooting
    start_return: float = math.nan  # the close return Newton started from (return_periods), relative
    trivial: int | None = None  # an autonomous cycle's trivial multiplier (its index), out of the verdict

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def moduli(self) -> np.ndarray:
        return np.abs(self.multipliers)

    def to_xarray(self, path=None):
        """The orbit as a CF Dataset: its state at t0, multipliers (`multiplier`, `part`),
        harmonic amplitudes (`state`, `harmonic`) and, where given, its `path` over one period
        (a Trajectory from t0, along `time`); the scalars as attributes."""
        import xarray as xr

        from ..base.provenance import versions

        units = dict(getattr(path, "units", {}) or {})
        names = list(path.states) if path is not None else list(self.state_labels)
        state_units = [units.get(s, "1") for s in names]
        data = {
            "state_at_t0": (
                "state",
                self.state[: len(names)],
                {"long_name": f"the state at t0 = {self.t0:g}", "units": "1"},
            ),
            "multipliers": (
                ("multiplier", "part"),
                np.column_stack([self.multipliers.real, self.multipliers.imag])
                if self.multipliers.size
                else np.zeros((0, 2)),
                {"long_name": "Floquet multipliers, largest modulus first", "units": "1"},
            ),
        }
        if self.harmonics.size:
            data["harmonics"] = (
                ("state", "harmonic"),
                self.harmonics,
                {"long_name": "amplitude at j/k of the forcing frequency", "units": "1"},
            )
        coords = {
            "state": (
                "state",
                names,
                {
                    "long_name": "state",
                    "units": "1",
                    "labels": json.dumps(list(self.state_labels)),
                    "state_units": json.dumps(state_units),
                },
            ),
            "part": ("part", ["re", "im"]),
        }
        if path is not None:
            coords["time"] = ("time", path.t, {"long_name": path.time, "units": units.get(path.time, "1")})
            for i, s in enumerate(names):
                data[f"path_{s}"] = (
                    "time",
                    path.y[:, i],
                    {"long_name": f"{self.state_labels[i]} over one period", "units": state_units[i]},
                )
        scalars = {k: v for k, v in self.to_dict().items() if isinstance(v, (str, int, float)) and v is not None}
        attrs = {
            "title": f"robochaos periodic orbit: {self.system}",
            "robochaos_result": "orbit",
            "Conventions": "CF-1.8",
            **{k: (int(v) if isinstance(v, bool) else v) for k, v in scalars.items()},
            "parameters": json.dumps(self.parameters),
            "symmetric": "unknown" if self.symmetric is None else "yes" if self.symmetric else "no",
            "trivial": -1 if self.trivial is None else int(self.trivial),
            "versions": json.dumps(versions()),
        }
        return xr.Dataset(data, coords=coords, attrs=attrs)

    def to_dict(self) -> dict:
        """JSON-ready: complex numbers as [re, im]."""
        cx = lambda z: None if z is None else [[float(v.real), float(v.imag)] for v in z]  # noqa: E731
        return {
            "system": self.system,
            "parameters": self.parameters,
            "period_multiple": self.period_multiple,
            "status": self.status,
            "message": self.message,
            "t0": self.t0,
            "period": self.period,
            "states": list(self.state_labels),
            "state": self.state.tolist(),
            "residual": self.residual,
            "iterations": self.iterations,
            "multipliers": cx(self.multipliers),
            "moduli": self.moduli.tolist(),
            "verdict": self.verdict,
            "boundary_tol": self.boundary_tol,
            "symmetric": self.symmetric,
            "half_multipliers": cx(self.half_multipliers),
            "harmonics": self.harmonics.tolist(),
            "amplitude": self.amplitude.tolist(),
            "start_return": None if math.isnan(self.start_return) else self.start_return,
            "nsteps": self.nsteps,
            "segments": self.segments,
            "trivial": self.trivial,
        }


def limits(s: dict) -> dict:
    """The flow's tolerances and limits of orbit settings `s`, as the engine's keywords."""
    return {k: s[k] for k in ("rtol", "atol", "max_norm", "max_steps")}


def check_settings(settings: dict) -> dict:
    """The orbit settings with their defaults, every value checked (OrbitSettings)."""
    return OrbitSettings.of(settings).as_dict()


class Shooter:
    """The flow map of one system at one parameter point over k forcing periods, with its checks."""

    def __init__(self, model: Model, c: np.ndarray, k: int, settings: dict, t0: float = 0.0):
        self.model, self.c, self.k, self.s, self.t0 = model, c, k, settings, t0
        T = model.period(c)
        self.periodic = T is not None
        self.T = math.nan if T is None else T  # problem() says so where there is no period
        self.nsteps = 0

    def problem(self) -> tuple[str, str] | None:
        """(status, message) where no orbit can be sought, else None."""
        h, sampling = self.model.sample_period(self.c), self.model.sampling
        if not self.periodic and h is not None and sampling is not None:
            T = float(self.c[self.model.kernels.info()["PERIOD_SLOT"]])
            return "no_period", (
                f"system `{self.model.name}` is sampled: its period {T:.9g} is not a whole number of sample "
                f"periods {sampling['period']} = {h:.9g} (T/h = {T / h:.9g}), so it is not periodic"
            )
        if not self.periodic:
            return "no_period", (
                f"system `{self.model.name}` declares no forcing period (System.period): "
                "periodic orbits need a periodically forced system"
            )
        if not (isinstance(self.k, (int, np.integer)) and self.k >= 1):
            return "invalid_multiple", f"the period multiple must be an integer >= 1, got {self.k!r}"
        if not (math.isfinite(self.T) and self.T > 0):
            return "no_period", f"the forcing period must be positive and finite, got {self.T}"
        return None

    def shoot(self, x, half: bool = False):
        """Damped Newton on P(x) - x, P the flow map over kT or, where `half`, the half-period map
        H(x) = S phi(t0, t0 + kT/2, x) of a symmetric system (its fixed points are the symmetric
        orbits, at half the cost of a step): (x, DP at x, residual, iterations, status code,
        t_stop). Compiled, without the GIL (runtime/engine/orbits.pxi `_shoot`): no step longer than
        max(1, max|x|), each halved up to three times until the residual falls; it stops where
        Phi - I is singular."""
        s = self.s
        x, Phi, r, iters, code, t_stop, nsteps = self.model.kernels.shoot(
            self.c,
            x,
            self.t0,
            self.k * self.T / 2 if half else self.k * self.T,
            self.signs() if half else None,
            max_start=s["max_start_residual"],
            **{k: s[k] for k in ("rtol", "atol", "tol", "max_iter", "max_norm", "max_steps")},
        )
        self.nsteps += nsteps
        return x, Phi, r, iters, code, t_stop

    def flow(self, x, duration=None):
        """(y(t0 + duration), Phi, status code, t_stop); duration defaults to kT."""
        s = self.s
        y1, Phi, code, t_stop, nsteps = self.model.kernels.flow(
            self.c,
            x,
            self.t0,
            self.t0 + (self.k * self.T if duration is None else duration),
            **limits(s),
        )
        self.nsteps += nsteps
        return y1, Phi, code, t_stop

    def signs(self) -> np.ndarray:
        """The diagonal of the declared symmetry's S, (y, t) -> (S y, t + T/2)."""
        sym = self.model.symmetry
        if sym is None:
            raise ParameterError(f"system `{self.model.name}` declares no symmetry (System.symmetry)")
        return np.asarray(sym["signs"], dtype=float)

    def half_map(self, x):
        """(H(x), DH, status code, t_stop) of the half-period map H(x) = S phi(t0, t0 + kT/2, x),
        whose fixed points are the symmetric orbits (a symmetric system and odd k: `halves`)."""
        y, Phi, code, t_stop = self.flow(x, self.k * self.T / 2)
        S = self.signs()[:, None]
        return (S[:, 0] * y, S * Phi, code, t_stop) if code == st.OK else (y, Phi, code, t_stop)

    def states(self, x, times, transient: bool = False):
        """The state alone from x at t0, sampled at `times` (from t0), to the shooting accuracy or
        the transient's: (Y, status code, t_stop)."""
        s = self.s
        Y, code, t_stop, nsteps, *_ = self.model.kernels.integrate(
            self.c,
            x,
            times,
            s["transient_rtol" if transient else "rtol"],
            s["transient_atol" if transient else "atol"],
            max_norm=s["max_norm"],
            max_steps=s["max_steps"],
        )
        self.nsteps += nsteps
        return Y, code, t_stop

    def closest_return(self, x, periods: int):
        """(x_j, its return distance, status code, t_stop): of the states x_j at t0 + jT, j < periods,
        on the run from x, the one whose distance max|x_(j+k) - x_j| / max(1, max|x_j|) is the least
        (Lathrop and Kostelich's close returns, Phys. Rev. A 40, 4028, 1989), passing over those
        that come back as close after a divisor of k (a period-k search near an orbit of a shorter
        period, unless no other is left). At the transient's accuracy: a start for Newton."""
        k = self.k
        Y, code, t_stop = self.states(x, self.t0 + self.T * np.arange(periods + k), transient=True)
        if code != st.OK:
            return x, math.nan, code, t_stop
        scale = np.maximum(1.0, np.max(np.abs(Y[:periods]), axis=1))
        gap = lambda d: np.max(np.abs(Y[d : periods + d] - Y[:periods]), axis=1) / scale  # noqa: E731
        d_k = gap(k)
        shorter = [gap(d) for d in range(1, k) if k % d == 0]
        own = np.all([g > RETURN_PRIME * d_k for g in shorter], axis=0) if shorter else np.ones(periods, bool)
        j = int(np.argmin(np.where(own, d_k, np.inf))) if own.any() else int(np.argmin(d_k))
        return Y[j], float(d_k[j]), code, t_stop

    def settle(self, x):
        """The state after transient_periods forcing periods from x (at a time congruent to t0)."""
        n = int(self.s["transient_periods"])
        if n == 0:
            return x, st.OK, self.t0
        Y, code, t_stop = self.states(x, [self.t0, self.t0 + n * self.T], transient=True)
        return Y[-1], code, t_stop


def state_scale(x) -> float:
    """max(1, max|x|): the scale of tolerances on a state (absolute below 1, relative above)."""
    return max(1.0, float(np.max(np.abs(x))))


def stability(multipliers, boundary_tol: float) -> str:
    m = float(np.max(np.abs(multipliers)))
    return "stable" if m < 1 - boundary_tol else ("unstable" if m > 1 + boundary_tol else "boundary")


def sorted_eigvals(M) -> np.ndarray:
    return _largest_first(np.linalg.eigvals(M))


def _largest_first(w) -> np.ndarray:
    return w[np.lexsort((-w.imag, -np.abs(w)))]


def halves(sh: Shooter) -> bool:
    """Whether the system's symmetry gives a half-period map at this period multiple (odd k)."""
    sym = sh.model.symmetry
    return sym is not None and sym["shift"] == 0.5 and sh.k % 2 == 1


def symmetry_of(sh: Shooter, x) -> tuple[bool | None, np.ndarray | None]:
    """(whether the orbit through x is symmetric, its half-period map's multipliers if it is);
    (None, None) where no symmetry applies (compiled, runtime/engine/orbits.pxi `_symmetry`). Under a
    spatial symmetry (shift 0) an orbit is symmetric where S x = x, with no half-period map."""
    sym = sh.model.symmetry
    if sym is not None and sym["shift"] == 0:
        return bool(np.max(np.abs(sh.signs() * x - x)) <= SYMMETRY_TOL * state_scale(x)), None
    if not halves(sh):
        return None, None
    s = sh.s
    flag, DH, nsteps = sh.model.kernels.symmetry(
        sh.c,
        x,
        sh.t0,
        sh.k * sh.T / 2,
        sh.signs(),
        sym_tol=SYMMETRY_TOL,
        **limits(s),
    )
    sh.nsteps += nsteps
    return symmetry_verdict(flag, DH)


def symmetry_verdict(flag: int, DH) -> tuple[bool | None, np.ndarray | None]:
    """The engine's symmetry flag (1 symmetric, 0 not, 2 its flow failed) as (symmetric or None,
    the half-period map's multipliers where symmetric)."""
    symmetric = {0: False, 1: True}.get(int(flag))
    return symmetric, sorted_eigvals(DH) if symmetric else None


def half_period_map(sh: Shooter, x):
    """(H(x) - x, multipliers of DH) for a symmetric system and odd k, else None."""
    if not halves(sh):
        return None
    y, DH, code, _ = sh.half_map(x)
    if code != st.OK:
        return None
    return y - x, sorted_eigvals(DH)


def harmonics(sh: Shooter, x, n_harmonics: int, samples: int, symmetric: bool = False):
    """Amplitudes of harmonics 0..n_harmonics (of 1/(kT)) and max |x_i| over one orbit, from
    `samples` per forcing period (compiled, runtime/engine/orbits.pxi `_harmonics`); a symmetric orbit's second
    half is S times its first (half the integration) where the symmetry has a half-period map
    (`halves`; under a spatial symmetry, S x = x says nothing of the second half)."""
    m, s = samples * sh.k, sh.s
    F, amp, _, nsteps = sh.model.kernels.harmonics(
        sh.c,
        x,
        sh.t0,
        sh.k * sh.T,
        m,
        n_harmonics,
        sh.signs() if symmetric and halves(sh) and m % 2 == 0 else None,
        **limits(s),
    )
    sh.nsteps += nsteps
    return F, amp


def sampled_harmonics(Y, n_harmonics: int):
    """`harmonics` from the orbit's m samples over its period (Y, m x N, equally spaced from its
    start; engine `_dft`'s sums by numpy's FFT): (N x (n_harmonics + 1) amplitudes, max |x_i|)."""
    m = len(Y)
    F = np.abs(np.fft.fft(Y, axis=0))[np.arange(n_harmonics + 1) % m].T / m
    F[:, 1:] *= 2.0
    return F, np.max(np.abs(Y), axis=0)


def sampled_symmetry(sh: Shooter, x, Y) -> bool | None:
    """`symmetry_of`'s verdict from the orbit's samples Y over its period (its state at half the
    period the middle sample, m even): no flow, and no half-period multipliers."""
    if not halves(sh) or len(Y) % 2:  # a spatial symmetry, none, or no sample at half the period
        return symmetry_of(sh, x)[0]
    return bool(np.max(np.abs(sh.signs() * Y[len(Y) // 2] - x)) <= SYMMETRY_TOL * state_scale(x))


def check_declarations(model: Model, c, seed: int = SEED):
    """The declared period and symmetry hold at seeded random points (a wrong declaration would give
    orbits of the wrong system): a ParameterError naming the mismatch otherwise."""
    T = model.period(c)
    if T is None:
        return
    sym = model.symmetry
    u, Y = _declaration_samples(model.n, seed)
    bad = (
        model.kernels.mismatches(
            c, u * T, Y, T, 0.0 if sym is None else sym["shift"], None if sym is None else sym["signs"]
        )
        > DECLARATION_TOL
    )
    if bad.any():
        k, what = np.argwhere(bad)[0]
        if what == 0:
            raise ParameterError(
                f"system `{model.name}` declares the forcing period {T:g}, but its rhs at "
                f"t + {T:g} differs from the rhs at t = {u[k] * T:.6g}"
            )
        shift, signs = (sym["shift"], tuple(sym["signs"])) if sym is not None else (0.0, ())
        raise ParameterError(
            f"system `{model.name}` declares the symmetry (y, t) -> (S y, t + "
            f"{shift:g} T) with S = diag{signs}, which its rhs does not have"
        )


DECLARATION_TOL = 1e-9  # the rhs's mismatch, relative to 1 + max|rhs|, that a declaration may leave


@functools.cache
def _declaration_samples(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Three seeded times u T (u in [0, 1)) and states uniform in [-1, 1]^n, drawn once (a map
    checks every point)."""
    rng = np.random.default_rng(seed)
    draws = [(rng.uniform(0, 1), rng.uniform(-1, 1, n)) for _ in range(3)]
    return np.array([d[0] for d in draws]), np.array([d[1] for d in draws])


def periodic_orbit(
    model: Model,
    params: dict | None = None,
    start="rest",
    *,
    period_multiple: int = 1,
    t0: float = 0.0,
    symmetric: bool = False,
    **settings,
) -> PeriodicOrbit:
    """The period-k orbit reached from `start` (a name or a state) after transient_periods forcing
    periods, refined by shooting; a PeriodicOrbit whose status says whether it was found.
    `symmetric`: seek a symmetric orbit first, on the half-period map (half the cost; the full
    period where none converges or the system has no such symmetry). An autonomous system's limit
    cycle, its period an unknown, and multiple shooting (`segments` > 1): runtime/cycles.py."""
    from . import cycles  # it builds on this module's orbits

    s = check_settings(settings)
    p = model.parameter_vector(params)
    c = model.kernels.derived(p)
    base = orbit_base(model, p, period_multiple)
    if model.period(c) is None and period_multiple == 1 and model.sampling is None:
        check_declarations(model, c)
        if s["return_periods"]:
            raise ParameterError(
                f"return_periods = {s['return_periods']} needs a forcing period; system `{model.name}` is "
                "autonomous: its cycle starts from the run's first return (transient_time, max_period)"
            )
        return cycles.cycle(model, c, base, model.start(start, c), s)
    sh = Shooter(model, c, period_multiple, s, t0)
    bad = sh.problem()
    if bad:
        return PeriodicOrbit(**base, status=bad[0], message=bad[1])
    check_declarations(model, c)
    x0 = model.start(start, c)
    x, code, t_stop = sh.settle(x0)
    gap = math.nan
    if code == st.OK and s["return_periods"]:
        x, gap, code, t_stop = sh.closest_return(x, int(s["return_periods"]))
    if code != st.OK:
        name, msg = st.describe(code, t_stop)
        return PeriodicOrbit(
            **base, status="integration_failed", message=f"the transient: {msg} ({name})", nsteps=sh.nsteps
        )
    if s["segments"] > 1:
        orb = cycles.converge(model, c, base, x, t0, period_multiple * sh.T, False, s)
    elif symmetric and halves(sh) and (half := refine(sh, x, base, half=True)).ok:
        orb = half
    else:
        orb = refine(sh, x, base)
    return replace(orb, start_return=gap)


def orbit_base(model: Model, p, period_multiple: int) -> dict:
    """The PeriodicOrbit fields that say which orbit is sought: the system, its parameters (the
    vector p), the period multiple and the state labels."""
    return dict(
        system=model.name,
        parameters=dict(zip(model.parameter_names, p.tolist())),
        period_multiple=period_multiple,
        state_labels=tuple(model.state_labels),
    )


def refine(sh: Shooter, x, base: dict, half: bool = False) -> PeriodicOrbit:
    """Shooting from x (on the half-period map where `half`: a symmetric orbit, whose monodromy
    matrix is DH^2 and residual H's), and the orbit's multipliers, symmetry and harmonics."""
    s = sh.s
    x, Phi, r, iters, code, t_stop = sh.shoot(np.asarray(x, dtype=float), half)
    common = dict(
        base, t0=sh.t0, period=sh.k * sh.T, residual=r, iterations=iters, boundary_tol=float(s["boundary_tol"])
    )
    if code != st.OK:
        name, msg = st.describe(code, t_stop)
        return PeriodicOrbit(
            **common, state=x, status="integration_failed", message=f"{msg} ({name})", nsteps=sh.nsteps
        )
    if not r <= float(s["tol"]) * state_scale(x):
        far = iters == 0 and 0 < float(s["max_start_residual"]) * state_scale(x) < r
        return PeriodicOrbit(
            **common,
            state=x,
            status="not_converged",
            nsteps=sh.nsteps,
            message=f"Newton not tried: the start's residual {r:.3g} exceeds max_start_residual "
            f"({float(s['max_start_residual']) * state_scale(x):.3g})"
            if far
            else f"Newton did not converge: residual {r:.3g} after {iters} iterations "
            f"(tolerance {float(s['tol']) * state_scale(x):.3g})",
        )
    symmetric, half_mult = (True, None) if half else symmetry_of(sh, x)
    H, amp = harmonics(sh, x, int(s["harmonics"]), int(s["samples"]), bool(symmetric))
    return converged(common, x, Phi, half, symmetric, half_mult, H, amp, sh.nsteps)


def converged(common: dict, x, Phi, half: bool, symmetric, half_mult, H, amp, nsteps: int) -> PeriodicOrbit:
    """The orbit through x that Newton converged to: Phi is DP there, of the half-period map
    where `half` (a symmetric orbit: its multipliers are the squares of DH's, its monodromy
    matrix DH^2); else the symmetry and the half-period map's multipliers are given."""
    if half:
        w = np.linalg.eigvals(Phi)
        mult, symmetric, half_mult, Phi = _largest_first(w**2), True, _largest_first(w), Phi @ Phi
    else:
        mult = sorted_eigvals(Phi)
    return PeriodicOrbit(
        **common,
        state=x,
        status="ok",
        message="converged",
        multipliers=mult,
        verdict=stability(mult, common["boundary_tol"]),
        symmetric=symmetric,
        half_multipliers=half_mult,
        harmonics=H,
        amplitude=amp,
        monodromy=Phi,
        nsteps=nsteps,
    )


def periodic_orbits(
    model: Model,
    params: dict | None = None,
    starts=("rest",),
    *,
    random: int = 0,
    radius: float = 1.0,
    seed: int = SEED,
    period_multiple: int = 1,
    threads: int | None = None,
    **settings,
) -> list[PeriodicOrbit]:
    """Coexisting period-k orbits: one search from each of `starts` and from `random` seeded states
    uniform in [-radius, radius]^n, on `threads` threads (default: the cores this process may
    use); the distinct converged orbits, stable first, then by amplitude (the same for any count:
    the searches are compared in the starts' order)."""
    from concurrent.futures import ThreadPoolExecutor

    from .backends import Threads

    if not (isinstance(random, int) and random >= 0):
        raise ParameterError(f"`random` must be an integer >= 0, got {random!r}")
    if not (isinstance(radius, (int, float)) and math.isfinite(radius) and radius > 0):
        raise ParameterError(f"`radius` must be a positive finite number, got {radius!r}")
    rng = np.random.default_rng(seed)
    all_starts = list(starts) + [rng.uniform(-radius, radius, model.n) for _ in range(random)]
    model.kernels  # noqa: B018 (compiled once, before the threads ask for it)
    with ThreadPoolExecutor(Threads(threads).workers) as pool:
        searched = list(
            pool.map(
                lambda s: periodic_orbit(model, params, s, period_multiple=period_multiple, **settings), all_starts
            )
        )
    found: list = []
    phases: list = []
    for orb in searched:
        if orb.ok and not any(np.max(np.abs(orb.state - p)) <= 1e-6 * state_scale(p) for ph in phases for p in ph):
            found.append(orb)
            phases.append(_phases(model, orb))
    return sorted(found, key=lambda o: (o.verdict != "stable", float(np.max(o.amplitude))))


def _phases(model: Model, orb: PeriodicOrbit) -> np.ndarray:
    """The orbit's states at t0 + jT, j = 0..k-1: a period-k orbit found from another start may pass
    t0 (mod T) at any of them, and is the same orbit."""
    k = orb.period_multiple
    if k == 1:
        return orb.state[None, :]
    c = model.constants(orb.parameters)
    T = orb.period / k
    Y, *_ = model.kernels.integrate(c, orb.state, orb.t0 + T * np.arange(k), 1e-11, 1e-13)
    return Y
