"""Settings defined once. Each computation's settings are a frozen dataclass whose fields carry
their default, type, unit, bounds and help (`setting`); the checks, the API's tables of defaults
(`defaults()`, the dicts robochaos exports) and the command line's options are all made from
them, so a default is written in one place only.

    @dataclass(frozen=True)
    class StrobeSettings(Settings):
        strobe_periods: int = setting(48, "forcing periods sampled", unit="forcing periods", ge=1)

`StrobeSettings.of({"strobe_periods": 5})` checks every value (an unknown name is refused with
the allowed ones, a value out of its bounds with the bound); `with_defaults` makes the same
settings with other defaults (a map's early stop), metadata and checks kept.
"""

from __future__ import annotations

import math
import typing
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields, make_dataclass
from typing import Any, ClassVar, TypeVar

from ..base.errors import ParameterError

_BOUNDS = (("gt", ">"), ("ge", ">="), ("lt", "<"), ("le", "<="))

# The integrator's one set of defaults, shared by `lyap`, `map`, trajectories, the transients before
# shooting and the paper's study (docs/runtime.md): rtol 1e-6, atol 1e-9 are the paper's ode45
# tolerances (sec. 5), which it checked for convergence against smaller ones (at the paper's
# points 1e-8 moves the exponents by less than their error); a state beyond MAX_NORM diverges; a
# regular run needs at most ~1e6 steps (robots ~1e5, Rossler's hyperchaos with four vectors ~2e5
# per 2000 time units), and near the paper variant's singular first order (omega2 -> Omega) the
# slow flow turns so stiff that an unbounded budget would take minutes per point: there the run
# ends `max_steps`. The budget is per BUDGET_TIME of the model's time, and a run over a longer span
# gets proportionally more (runtime/engine/integrator.pxi): a guard against a stuck run, not a
# limit on the window asked for.
RTOL, ATOL, MAX_NORM, MAX_STEPS = 1e-6, 1e-9, 1e8, 4_000_000
BUDGET_TIME = 2200.0


def setting(default, help: str, *, unit: str = "", choices=None, **bounds) -> Any:
    """A settings field: its default, a help text, its unit, allowed `choices` or bounds (gt, ge, lt, le)."""
    unknown = set(bounds) - {b for b, _ in _BOUNDS}
    if unknown:
        raise TypeError(f"unknown bound {', '.join(sorted(unknown))}")
    return field(default=default, metadata={"help": help, "unit": unit, "choices": choices, **bounds})


@dataclass(frozen=True)
class Option:
    """One setting as the documentation and the command line show it."""

    name: str
    type: type
    default: Any
    help: str
    unit: str
    choices: tuple | None
    bounds: tuple  # ((">", 0.0), ...)

    @property
    def flag(self) -> str:
        return "--" + self.name.replace("_", "-")

    def describe(self) -> str:
        """The help with the unit, bounds and default, as `--help` prints it."""
        parts = [self.help]
        if self.unit:
            parts.append(f"in {self.unit}")
        if self.choices:
            parts.append("one of " + ", ".join(map(str, self.choices)))
        parts += [f"{op} {v:g}" for op, v in self.bounds]
        default = f"{self.default:g}" if isinstance(self.default, float) else self.default
        return "; ".join(parts) + f"; default {default}"


@dataclass(frozen=True)
class Settings:
    """The base of every settings class: values checked on construction (types, bounds, then `check`)."""

    kind: ClassVar[str] = "setting"  # how errors name it ("orbit setting", "continuation setting")

    def __post_init__(self):
        hints = _hints(type(self))
        for f in fields(self):
            object.__setattr__(self, f.name, _checked(f, hints[f.name], getattr(self, f.name)))
        self.check()

    def check(self):
        """Checks between fields (t_end > transient), for a subclass to add."""

    @classmethod
    def of(cls, values: Mapping | None = None, **more):
        """The settings from a mapping of names to values (the rest default); unknown names refused."""
        values = {**(values or {}), **more}
        allowed = [f.name for f in fields(cls)]
        unknown = sorted(set(values) - set(allowed))
        if unknown:
            raise ParameterError(f"unknown {cls.kind} {', '.join(unknown)}; allowed: {', '.join(allowed)}")
        return cls(**values)

    @classmethod
    def defaults(cls) -> dict:
        return {f.name: f.default for f in fields(cls)}

    @classmethod
    def names(cls) -> list[str]:
        return [f.name for f in fields(cls)]

    @classmethod
    def options(cls) -> list[Option]:
        hints = _hints(cls)
        return [
            Option(
                f.name,
                hints[f.name],
                f.default,
                f.metadata.get("help", ""),
                f.metadata.get("unit", ""),
                f.metadata.get("choices"),
                tuple((op, f.metadata[b]) for b, op in _BOUNDS if f.metadata.get(b) is not None),
            )
            for f in fields(cls)
        ]

    def as_dict(self) -> dict:
        return asdict(self)


def _hints(cls: type) -> dict:
    """The type hints of a settings class, once per class (a point's settings are checked often)."""
    if cls not in _HINTS:
        _HINTS[cls] = typing.get_type_hints(cls)
    return _HINTS[cls]


_HINTS: dict[type, dict] = {}


def _checked(f, kind, value):
    """`value` of field `f` (of type `kind`), or a ParameterError naming it and what is allowed."""
    meta, given = f.metadata, value
    choices = meta.get("choices")
    bounds = [(op, meta[b]) for b, op in _BOUNDS if meta.get(b) is not None]
    if kind is int:
        ok = isinstance(value, int) and not isinstance(value, bool)
        if not ok and isinstance(value, float) and value.is_integer():  # 10.0 from a JSON file
            value, ok = int(value), True
        what = "an integer"
    elif kind is float:
        ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
        value = float(value) if ok else value
        what = "a finite number"
    else:
        ok, what = isinstance(value, kind), f"a {kind.__name__}"
    if ok and choices is not None:
        ok, what = value in choices, "one of " + ", ".join(map(str, choices))
    for op, bound in bounds:
        ok = ok and {">": value > bound, ">=": value >= bound, "<": value < bound, "<=": value <= bound}[op]
    if not ok:
        limits = "".join(f" {op} {bound:g}" for op, bound in bounds)
        raise ParameterError(f"`{f.name}` must be {what}{limits}, got {given!r}")
    return value


S = TypeVar("S", bound="Settings")


def with_defaults(base: type[S], name: str, doc: str, **defaults) -> type[S]:
    """`base` with other defaults for some of its fields (their help, unit, bounds and checks kept)."""
    unknown = sorted(set(defaults) - {f.name for f in fields(base)})
    if unknown:
        raise TypeError(f"{base.__name__} has no field {', '.join(unknown)}")
    hints = _hints(base)
    changed = [
        (f.name, hints[f.name], field(default=defaults[f.name], metadata=f.metadata))
        for f in fields(base)
        if f.name in defaults
    ]
    cls = make_dataclass(name, changed, bases=(base,), frozen=True, namespace={"__doc__": doc})
    cls.__module__ = base.__module__
    return cls


@dataclass(frozen=True)
class IntegrationSettings(Settings):
    """How the compiled integrator (Dormand-Prince 5(4)) runs: a trajectory's settings."""

    rtol: float = setting(RTOL, "relative tolerance of each step", gt=0)
    atol: float = setting(ATOL, "absolute tolerance of each step", gt=0)
    max_norm: float = setting(MAX_NORM, "a state with a component beyond it diverges (status unbounded)", gt=0)
    max_steps: int = setting(
        MAX_STEPS,
        f"step budget per {BUDGET_TIME:g} of the model's time, a longer run getting proportionally more "
        "(status max_steps when it runs out)",
        ge=1,
    )
