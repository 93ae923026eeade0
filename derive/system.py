"""The hand-off from physics to code: a first-order system described with sympy.

A `System` is everything the code generator needs and nothing more: the time symbol, the
state symbols, the run-time parameters (with defaults and allowed ranges), named derived
constants (the paper's P1, Kpn, ...), the right-hand side, and optional extras (tracking
errors, named starting states, the rate that converts the model's time to seconds).
The two robot models and a user's own system are written the same way.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import sympy as sp

from ..base.errors import RobochaosError


class SystemDefinitionError(RobochaosError):
    """A system description that cannot be turned into kernels."""


RESERVED = ("time_rate", "forcing_period")  # constant slots the code generator adds


@dataclass(frozen=True)
class Parameter:
    """A run-time parameter: one slot of the kernels' constant vector.

    `greater_than` is an exclusive lower bound checked before any run; `reason` says why
    (it is printed in the error message). `units` (UDUNITS spelling, "1" for a pure number) go
    into the maps' NetCDF files.
    """

    symbol: sp.Symbol
    default: float
    description: str = ""
    greater_than: float | None = None
    reason: str = ""
    units: str = ""

    def __post_init__(self):
        if isinstance(self.symbol, str):
            object.__setattr__(self, "symbol", sp.Symbol(self.symbol, real=True))
        if not isinstance(self.symbol, sp.Symbol):
            raise SystemDefinitionError(f"parameter symbol must be a sympy Symbol, got {self.symbol!r}")
        try:
            default = float(self.default)
        except (TypeError, ValueError):
            raise SystemDefinitionError(
                f"parameter `{self.symbol}` needs a numeric default, got {self.default!r}"
            ) from None
        if not math.isfinite(default):
            raise SystemDefinitionError(f"parameter `{self.symbol}` default must be finite, got {default}")
        if self.greater_than is not None and not default > self.greater_than:
            raise SystemDefinitionError(
                f"parameter `{self.symbol}` default {default} violates its bound > {self.greater_than}"
            )
        object.__setattr__(self, "default", default)

    @property
    def name(self) -> str:
        return str(self.symbol)


@dataclass(frozen=True)
class Symmetry:
    """(y, t) -> (S y, t + shift * period) with S = diag(signs) maps solutions onto solutions:
    rhs(t + shift * period, S y) = S rhs(t, y). Both robot controllers have it with every sign -1
    and shift 1/2 (the desired motion is odd in half a period). Periodic orbits and their
    continuation use it to tell a symmetry-breaking pitchfork from a fold."""

    signs: tuple
    shift: float = 0.5

    def __post_init__(self):
        signs = tuple(int(v) for v in self.signs)
        if not signs or any(v not in (-1, 1) for v in signs):
            raise SystemDefinitionError(f"symmetry signs must be +1 or -1, one per state, got {self.signs!r}")
        if not 0 <= float(self.shift) < 1:
            raise SystemDefinitionError(f"symmetry shift is a fraction of the period in [0, 1), got {self.shift!r}")
        object.__setattr__(self, "signs", signs)
        object.__setattr__(self, "shift", float(self.shift))


@dataclass(frozen=True)
class Sampling:
    """Sampled-data control: at every sample time t = k h (k an integer, h the parameter `period`)
    each state named in `update` takes its expression's value, computed from the state just
    before the sample (the left limit), and holds it until the next sample (its rhs must be 0):
    a zero-order hold. The other states are continuous. A state at a sample time is the left
    limit: a run from a sample time applies that sample first.

    The expressions may use what the rhs may, and also floor, ceiling, sign and Heaviside (a
    quantiser: sign(x) floor(|x|) truncates toward zero; a dead zone): the kernels differentiate
    them piecewise (a step's derivative 0, a clip's 0 or 1), which is the jump map's exact
    derivative away from its kinks and its steps."""

    period: sp.Symbol
    update: tuple

    def __post_init__(self):
        object.__setattr__(self, "update", tuple((s, sp.sympify(e)) for s, e in _as_pairs(self.update, "update")))
        if not isinstance(self.period, sp.Symbol):
            raise SystemDefinitionError(f"the sample period must be a parameter's sympy Symbol, got {self.period!r}")
        if not self.update:
            raise SystemDefinitionError("sampling needs at least one held state in `update`")

    @property
    def held(self) -> tuple:
        return tuple(s for s, _ in self.update)

    def discarded(self) -> tuple:
        """The held states whose values no update reads: a sample forgets them, so the tangent map
        of a sample has a zero column for each and the hybrid system's Lyapunov spectrum has
        N - len(discarded) finite exponents (the others are minus infinity)."""
        read = set().union(*(e.free_symbols for _, e in self.update))
        return tuple(s for s in self.held if s not in read)


def _as_pairs(items, what):
    """Accept a dict or a sequence of (key, value) pairs; keep the given order."""
    pairs = tuple(items.items()) if isinstance(items, dict) else tuple(tuple(p) for p in items)
    for p in pairs:
        if len(p) != 2:
            raise SystemDefinitionError(f"each entry of `{what}` must be a (name, expression) pair, got {p!r}")
    return pairs


def _distinct_nodes(expr) -> set:
    """Every distinct subexpression of `expr` once: its checks walk the expression as a DAG, where
    sympy's traversals walk it as a tree (a six-joint arm's mass matrix: 56 million visits)."""
    seen: set = set()
    stack = [expr]
    while stack:
        x = stack.pop()
        if x not in seen:
            seen.add(x)
            stack.extend(a for a in x.args if a not in seen)
    return seen


@dataclass(frozen=True)
class System:
    """A first-order system dy/dt = rhs(t, y; parameters), explicit in time.

    - `derived`: (symbol, expression) pairs evaluated once per parameter set, in order; each may
      use the parameters and earlier derived symbols. They keep the paper's names (P1, Kpn, ...).
    - `errors`: (name, expression) pairs whose largest magnitude after the transient is reported
      (the tracking error for a robot).
    - `starts`: (name, state tuple) pairs of named starting states, in parameters.
    - `time_rate`: d(model time)/d(seconds), in parameters (Omega for tau = Omega t).
    - `period`: the forcing period in model time, in parameters (2 pi for the robots, 2 pi/Omega
      for Duffing), where the rhs depends on time periodically: periodic orbits, their Floquet
      multipliers and continuation need it. None for an autonomous system.
    - `symmetry`: a `Symmetry` of the equations, if they have one.
    - `units`: name -> units of the time, states and errors (parameters carry their own), for the
      files a map writes; a name left out is written without physical units.
    - `escape`: (state, bound) pairs: a run whose |state| passes its bound has escaped: the
      integrator ends it unbounded (compiled into the kernels), the attractor census calls it
      escaped (a runaway, as the robots' whirling arm, not followed on); numbers.
    - `amplitudes`: (name, (x, y)) pairs: a mode amplitude |x + i y| of two states (a slow flow's
      a_k of its Cartesian x_k, y_k; the multiple-scales engine declares them), which
      continuation writes and draws beside the states.
    - `mass`: an N x N mass matrix M(t, y) (rows, or a sympy Matrix), so that M y' = rhs: the
      kernels solve for y' numerically at every evaluation (LU with partial pivoting on the rows
      that are not the identity's), and the variational equations likewise, never symbolically
      (a robot's M(q) q'' = tau - c - g beyond three joints). Default none: y' = rhs.
    - `residual`: with a mass matrix, optionally, (rate symbol, expression) pairs, one per solved
      row (the rows of M that are not the identity's, `solved_rows()`, in order): the symbol
      stands for that row's state's rate y'_r and the expression is rhs_r - sum_s M_rs y'_s as
      one expression in them (an arm's tau - friction - ID(q, q', q''), the inverse dynamics by
      one recursion with q'' as symbols). Only the Jacobian uses it, differentiating it at the
      solved rates: one recursion's derivatives instead of M's and the rhs's apart (the PUMA
      560's Jacobian a fifth fewer operations). Default none: rhs - M y' from the two.
    - `sampling`: a `Sampling` (sampled-data control: states held between samples, updated at
      t = k h), or None. A sampled system declares a `period` (the forcing period, or h itself
      where nothing else depends on time); it is periodic with it where the period is a multiple
      of h. A symmetry is not supported with it.
    """

    name: str
    time: sp.Symbol
    states: tuple
    parameters: tuple
    rhs: tuple
    derived: tuple = ()
    errors: tuple = ()
    starts: tuple = ()
    time_rate: sp.Expr = sp.Integer(1)
    period: sp.Expr | None = None
    symmetry: Symmetry | None = None
    description: str = ""
    state_labels: tuple = field(default=())
    units: tuple = ()
    escape: tuple = ()
    amplitudes: tuple = ()
    mass: tuple = ()
    residual: tuple = ()
    sampling: Sampling | None = None

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise SystemDefinitionError(f"system name must be a Python identifier, got {self.name!r}")
        set_("states", tuple(self.states))
        set_("parameters", tuple(p if isinstance(p, Parameter) else Parameter(*p) for p in self.parameters))
        set_("rhs", tuple(sp.sympify(e) for e in self.rhs))
        set_("derived", tuple((s, sp.sympify(e)) for s, e in _as_pairs(self.derived, "derived")))
        set_("errors", tuple((str(n), sp.sympify(e)) for n, e in _as_pairs(self.errors, "errors")))
        set_("starts", tuple((str(n), tuple(sp.sympify(v) for v in s)) for n, s in _as_pairs(self.starts, "starts")))
        set_("time_rate", sp.sympify(self.time_rate))
        if self.period is not None:
            set_("period", sp.sympify(self.period))
        set_("state_labels", tuple(self.state_labels) or tuple(str(s) for s in self.states))
        set_("units", tuple((str(n), str(u)) for n, u in _as_pairs(self.units, "units")))
        set_("escape", tuple((str(n), b) for n, b in _as_pairs(self.escape, "escape")))
        set_(
            "amplitudes", tuple((str(n), tuple(map(str, pair))) for n, pair in _as_pairs(self.amplitudes, "amplitudes"))
        )
        if len(self.mass):
            rows = sp.Matrix(self.mass)
            if rows.shape != (len(self.states), len(self.states)):
                raise SystemDefinitionError(
                    f"`mass` must be {len(self.states)} x {len(self.states)} (one row per state), got {rows.shape}"
                )
            set_("mass", tuple(tuple(rows.row(i)) for i in range(rows.rows)))
        set_("residual", tuple((s, sp.sympify(e)) for s, e in _as_pairs(self.residual, "residual")))
        self._validate()

    def _validate(self):
        if not isinstance(self.time, sp.Symbol):
            raise SystemDefinitionError(f"`time` must be a sympy Symbol, got {self.time!r}")
        if not self.states or not all(isinstance(s, sp.Symbol) for s in self.states):
            raise SystemDefinitionError(f"`states` must be a non-empty sequence of sympy Symbols, got {self.states!r}")
        if len(self.rhs) != len(self.states):
            raise SystemDefinitionError(
                f"`rhs` has {len(self.rhs)} expressions for {len(self.states)} states; they must match"
            )
        if len(self.state_labels) != len(self.states):
            raise SystemDefinitionError("`state_labels` must have one label per state")
        names = [str(s) for s in (self.time, *self.states)] + [p.name for p in self.parameters]
        names += [str(s) for s, _ in self.derived]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise SystemDefinitionError(f"names used twice (time, states, parameters, derived): {', '.join(dup)}")
        for reserved in RESERVED:
            if reserved in names:
                raise SystemDefinitionError(f"`{reserved}` is a reserved name")
        known = {p.symbol for p in self.parameters}
        for sym, expr in self.derived:
            if not isinstance(sym, sp.Symbol):
                raise SystemDefinitionError(f"derived name must be a sympy Symbol, got {sym!r}")
            self._check_symbols(expr, known, f"derived constant `{sym}`")
            known.add(sym)
        self._check_symbols(self.time_rate, known, "`time_rate`")
        if self.period is not None:
            self._check_symbols(self.period, known, "`period`")
        if self.symmetry is not None:
            if not isinstance(self.symmetry, Symmetry):
                raise SystemDefinitionError(f"`symmetry` must be a Symmetry, got {self.symmetry!r}")
            if len(self.symmetry.signs) != len(self.states):
                raise SystemDefinitionError(
                    f"`symmetry` has {len(self.symmetry.signs)} signs for {len(self.states)} states"
                )
            if self.period is None and self.symmetry.shift != 0:
                raise SystemDefinitionError("a symmetry with a time shift needs the system's `period`")
        dynamic = known | {self.time, *self.states}
        for state, expr in zip(self.states, self.rhs):
            self._check_symbols(expr, dynamic, f"rhs of `{state}`")
        for name, expr in self.errors:
            self._check_symbols(expr, dynamic, f"error `{name}`")
        for i, row in enumerate(self.mass):
            for j, expr in enumerate(row):
                self._check_symbols(expr, dynamic, f"mass[{i}][{j}]")
        if self.residual:
            self._validate_residual(dynamic)
        unitless = sorted(
            {n for n, _ in self.units} - {str(self.time), *map(str, self.states), *(n for n, _ in self.errors)}
        )
        if unitless:
            raise SystemDefinitionError(
                f"`units` names {', '.join(unitless)}, which is not the time, a state "
                "or an error (parameters carry their own units)"
            )
        for name, bound in self.escape:
            if name not in map(str, self.states):
                raise SystemDefinitionError(f"`escape` names {name}, not a state ({', '.join(map(str, self.states))})")
            if not (isinstance(bound, (int, float)) and math.isfinite(bound) and bound > 0):
                raise SystemDefinitionError(
                    f"the escape bound of {name} must be a positive finite number, got {bound!r}"
                )
        for name, pair in self.amplitudes:
            if len(pair) != 2 or not set(pair) <= set(map(str, self.states)):
                raise SystemDefinitionError(
                    f"amplitude `{name}` must name two states ({', '.join(map(str, self.states))}), got {pair!r}"
                )
        if self.sampling is not None:
            self._validate_sampling(known, dynamic)
        for name, start in self.starts:
            if len(start) != len(self.states):
                raise SystemDefinitionError(f"start `{name}` has {len(start)} values for {len(self.states)} states")
            for v in start:
                self._check_symbols(v, known, f"start `{name}`")

    def _validate_sampling(self, known, dynamic):
        sampling = self.sampling
        if not isinstance(sampling, Sampling):
            raise SystemDefinitionError(f"`sampling` must be a Sampling, got {sampling!r}")
        bounds = {p.symbol: p.greater_than for p in self.parameters}
        if sampling.period not in bounds:
            raise SystemDefinitionError(f"the sample period `{sampling.period}` is not a parameter")
        if bounds[sampling.period] is None or bounds[sampling.period] < 0:
            raise SystemDefinitionError(
                f"the sample period `{sampling.period}` needs the bound greater_than=0 (a sample period is positive)"
            )
        if self.period is None:
            raise SystemDefinitionError(
                "a sampled system needs its `period`: the forcing period, or the sample period itself"
            )
        if self.symmetry is not None:
            raise SystemDefinitionError("a symmetry is not supported on a sampled system")
        rhs = dict(zip(self.states, self.rhs))
        held = sampling.held
        for s in held:
            if s not in rhs:
                raise SystemDefinitionError(f"sampling updates `{s}`, which is not a state")
            if rhs[s] != 0:
                raise SystemDefinitionError(f"the held state `{s}` must have rhs 0 between samples, got {rhs[s]}")
        dup = sorted({str(s) for s in held if held.count(s) > 1})
        if dup:
            raise SystemDefinitionError(f"sampling updates {', '.join(dup)} twice")
        if len(sampling.discarded()) == len(self.states):
            raise SystemDefinitionError("a sample may not forget every state")
        for s, expr in sampling.update:
            self._check_symbols(expr, dynamic, f"the sample update of `{s}`", steps=True)

    def _validate_residual(self, dynamic):
        if not self.mass:
            raise SystemDefinitionError("`residual` needs a mass matrix (`mass`): it is M y' = rhs's residual")
        solved = self.solved_rows()
        if len(self.residual) != len(solved):
            raise SystemDefinitionError(
                f"`residual` has {len(self.residual)} rows for the mass matrix's {len(solved)} solved rows "
                "(the rows that are not the identity's); they must match"
            )
        rates = [s for s, _ in self.residual]
        taken = {str(s) for s in dynamic}
        for s in rates:
            if not isinstance(s, sp.Symbol) or str(s) in taken or rates.count(s) > 1:
                raise SystemDefinitionError(
                    f"a residual's rate must be a new sympy Symbol (not the time, a state, a parameter or "
                    f"another rate), got {s!r}"
                )
        for i, (_, expr) in enumerate(self.residual):
            self._check_symbols(expr, set(dynamic) | set(rates), f"residual row {i}")

    def solved_rows(self) -> list[int]:
        """The rows of the mass matrix that are not the identity's (none: an explicit system, as a
        mass matrix equal to the identity is)."""
        eye = sp.eye(len(self.states))
        M = sp.Matrix(self.mass) if self.mass else eye
        return [i for i in range(eye.rows) if M.row(i) != eye.row(i)]

    def explicit_rhs(self) -> tuple:
        """y' itself, M^-1 rhs by sympy's LU solve where there is a mass matrix: for checks on small
        systems (the kernels never solve symbolically)."""
        if not self.mass:
            return self.rhs
        return tuple(sp.Matrix(self.mass).LUsolve(sp.Matrix(self.rhs)))

    @staticmethod
    def _check_symbols(expr, allowed, where, steps=False):
        """Only known symbols, finite values, nothing that cannot be compiled; a step (floor,
        ceiling, sign, Heaviside) only where `steps`, a sample's update (the flow between samples
        must be continuous)."""
        nodes, allowed = _distinct_nodes(expr), set(allowed)
        unknown = sorted(str(s) for s in nodes if isinstance(s, sp.Symbol) and s not in allowed)
        if unknown:
            raise SystemDefinitionError(
                f"{where} uses {', '.join(unknown)}, which is not a state, the time, a parameter "
                "or an earlier derived constant"
            )
        if nodes & {sp.zoo, sp.oo, -sp.oo, sp.nan}:
            raise SystemDefinitionError(
                f"{where} is `{expr}`: it holds an infinite or undefined value (zoo, oo or nan: a division "
                "by zero such as 1/0?), which cannot be computed"
            )
        kinds = (sp.Derivative, sp.Integral, sp.Piecewise, sp.core.function.AppliedUndef)
        bad = sorted((a for a in nodes if isinstance(a, kinds)), key=str)
        if bad:
            raise SystemDefinitionError(f"{where} contains `{bad[0]}`, which cannot be compiled")
        jumps = sorted((a for a in nodes if isinstance(a, (sp.floor, sp.ceiling, sp.Heaviside, sp.sign))), key=str)
        if jumps and not steps:
            raise SystemDefinitionError(
                f"{where} contains `{jumps[0]}`, a step: the flow must be continuous (a step belongs in a "
                "sample's update, System.sampling)"
            )
