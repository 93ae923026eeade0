"""The grid of a map: 1 to MAX_AXES axes over a system's own parameters, and fixed values for the rest.

An axis is written `start:stop:count` (inclusive, evenly spaced), one number, or comma-separated
numbers; negative values are allowed in every form. A grid is checked against the system it maps
(every axis a declared parameter, not a derived constant; every value inside the parameter's
declared bound) before any point is computed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..base.errors import RobochaosError

MAX_AXES = 4
# Every finished point is held as a record (~4 kB) while the files are written, and the journal
# holds about 1 kB a point: 200,000 points (a 450 x 450 map, or 21^4) stay within a few GB.
MAX_POINTS = 200_000
# The values a map holds (points x fields: about 45 a point for both methods on a robot, 200 for a
# stroboscopic map of 48 periods): 1e7 keep the records within about 1 GB and the journal 200 MB.
MAX_VALUES = 10_000_000


class GridError(RobochaosError):
    """An axis, a grid or a fixed value that cannot be mapped; raised before any work starts."""


def parse_axis(text: str, name: str) -> tuple:
    """The values of axis `name` from `text` (start:stop:count, a number, or a,b,c)."""
    what = f"axis {name} = {text!r}"
    try:
        if ":" in text:
            parts = text.split(":")
            if len(parts) != 3:
                raise GridError(
                    f"{what}: a range is start:stop:count (for example 0:100:51), got {len(parts)} "
                    f"field{'s' if len(parts) != 1 else ''}"
                )
            start, stop, count_text = float(parts[0]), float(parts[1]), parts[2]
            if not count_text.strip().lstrip("-").isdigit():
                raise GridError(f"{what}: the count must be a whole number, got {count_text!r}")
            count = int(count_text)
            if count < 1:
                raise GridError(f"{what}: the count must be at least 1, got {count}")
            if count > MAX_POINTS:
                raise GridError(f"{what}: {count} values is more than a map may have ({MAX_POINTS})")
            if start > stop:
                raise GridError(f"{what}: start {start:g} is greater than stop {stop:g}")
            if count == 1 and start != stop:
                raise GridError(f"{what}: one point needs start == stop; give a count of at least 2")
            values = np.linspace(start, stop, count)
        else:
            values = np.array([float(v) for v in text.split(",")])
    except ValueError as exc:
        if isinstance(exc, GridError):
            raise
        raise GridError(f"{what}: not a number, a list or a range start:stop:count") from None
    if not np.all(np.isfinite(values)):
        raise GridError(f"{what}: values must be finite")
    if len(set(values.tolist())) != values.size:
        raise GridError(f"{what}: values repeat")
    return tuple(float(v) for v in values)


def parse_assignment(text: str) -> tuple[str, str]:
    """`NAME=VALUE` as (name, value text)."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip() or not value.strip():
        raise GridError(f"an axis is NAME=VALUES (for example Kp=0:100:51 or e=-0.9,-0.6), got {text!r}")
    return name.strip(), value.strip()


def _numbers(values, what: str) -> tuple:
    """`values` as a tuple of floats, or a GridError naming `what`."""
    try:
        return tuple(float(v) for v in np.atleast_1d(np.asarray(values, dtype=object)).tolist())
    except (TypeError, ValueError):
        raise GridError(
            f"{what}: the values must be numbers (a sequence, or text start:stop:count), got {values!r}"
        ) from None


@dataclass(frozen=True)
class Grid:
    """Axes (name, values), outermost first (C order: the last axis varies fastest), and fixed
    parameter values (name, value) shared by every point."""

    axes: tuple
    fixed: tuple = ()

    def __post_init__(self):
        axes = tuple(
            (str(n), _numbers(vals, f"axis {n}"))
            for n, vals in (self.axes.items() if isinstance(self.axes, dict) else self.axes)
        )
        fixed = tuple(
            (str(n), _numbers([v], f"fixed value {n}")[0])
            for n, v in (self.fixed.items() if isinstance(self.fixed, dict) else self.fixed)
        )
        object.__setattr__(self, "axes", axes)
        object.__setattr__(self, "fixed", fixed)
        if not 1 <= len(axes) <= MAX_AXES:
            raise GridError(
                f"a map has 1 to {MAX_AXES} axes, got {len(axes)}{' (' + ', '.join(self.names) + ')' if axes else ''}"
            )
        names = [n for n, _ in axes]
        for n in sorted({n for n in names if names.count(n) > 1}):
            raise GridError(f"axis {n} is given twice")
        for n, vals in axes:
            if not vals:
                raise GridError(f"axis {n} is empty")
            if not all(math.isfinite(v) for v in vals):
                raise GridError(f"axis {n}: values must be finite")
            if len(set(vals)) != len(vals):
                raise GridError(f"axis {n}: values repeat")
        for n, v in fixed:
            if n in names:
                raise GridError(f"{n} is both an axis and a fixed value; give it once")
            if not math.isfinite(v):
                raise GridError(f"fixed value {n} must be finite, got {v}")
        if self.size > MAX_POINTS:
            raise GridError(
                f"the grid has {self.size:,} points ({' x '.join(map(str, self.shape))}), more than "
                f"a map may have ({MAX_POINTS:,}: every finished point is held in memory while the files "
                f"are written); split it into several maps"
            )

    @property
    def names(self) -> tuple:
        return tuple(n for n, _ in self.axes)

    @property
    def shape(self) -> tuple:
        return tuple(len(v) for _, v in self.axes)

    @property
    def size(self) -> int:
        return math.prod(self.shape)

    def values(self, name: str) -> tuple:
        return dict(self.axes)[name]

    def params(self, i: int) -> dict:
        """The parameter values of flat point i (C order over the axes): fixed values, then the axes'."""
        idx = np.unravel_index(i, self.shape)
        return {**dict(self.fixed), **{n: vals[k] for (n, vals), k in zip(self.axes, idx)}}

    def check(self, model):
        """Raise GridError unless every axis and fixed value is a parameter of `model` inside its bound."""
        for name, vals in [*self.axes, *((n, (v,)) for n, v in self.fixed)]:
            kind = "axis" if name in self.names else "fixed value"
            if name not in model.parameter_names:
                if name in model.manifest["constants"]:
                    raise GridError(
                        f"{kind} {name} is a derived constant of `{model.name}` (computed from its "
                        f"parameters); map one of its parameters: {', '.join(model.parameter_names)}"
                    )
                raise GridError(
                    f"{kind} {name} is not a parameter of `{model.name}`; its parameters: "
                    f"{', '.join(model.parameter_names)}"
                )
            p = model.params[model.parameter_names.index(name)]
            lo = p["greater_than"]
            bad = [v for v in vals if lo is not None and not v > lo]
            if bad:
                why = f" ({p['reason']})" if p["reason"] else ""
                raise GridError(f"{kind} {name}: {bad[0]:g} is outside its bound, {name} > {lo:g}{why}")

    def to_dict(self) -> dict:
        return {"axes": [[n, list(v)] for n, v in self.axes], "fixed": [[n, v] for n, v in self.fixed]}

    @classmethod
    def from_dict(cls, d: dict) -> Grid:
        return cls(tuple((n, tuple(v)) for n, v in d["axes"]), tuple((n, v) for n, v in d["fixed"]))
