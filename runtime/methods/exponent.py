"""The largest Lyapunov exponent at a map point, with its error and block statistics: what the
slow-flow and full-equation methods share (runtime/lyapunov.py computes it)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from .. import keys
from ..lyapunov import LyapunovSettings, lyapunov_spectrum
from ..settings import with_defaults
from .base import CLASSES, Field, per_time, rate, timed

# A map point's Lyapunov settings: those of `lyap` but for three, where a single run keeps the whole
# window it was asked for: a map point stops once its verdict is settled, from the third of its ten
# blocks on (600 of 2000 tau after the transient), a forced run that has settled on a stable
# period-1 orbit by the end of its transient takes its exponent from the orbit's multipliers
# (stop_orbit), and a chaotic-looking run goes on for 10,000 more (settle_time; lyap 20,000): the
# main job's maps have ~750 such points, and at 20,000 the continuation doubled its time (4 min 44
# s -> 8 min 26 s). docs/maps.md has the agreement with whole windows on the Fig. 2/4 grids, every
# disagreement by kind, and the speed.
if TYPE_CHECKING:  # a class the type checker can see (with_defaults keeps LyapunovSettings's fields)
    MapLyapunovSettings = LyapunovSettings
else:
    MapLyapunovSettings = with_defaults(
        LyapunovSettings,
        "MapLyapunovSettings",
        "The Lyapunov settings of a map point: it stops once its verdict is settled, and a settled forced run takes "
        "its exponents from its stable period-1 orbit.",
        stop_min_blocks=3,
        stop_orbit=1,
        settle_time=10000.0,
    )

_STATUS_OF = {"ok": 0, "nonfinite": 1, "unbounded": 1, "step_too_small": 2, "max_steps": 2, "tangent_collapse": 2}
_CLASS_OF = {**{c: i for i, c in enumerate(CLASSES)}, "stable": CLASSES.index("stable_lyapunov")}


def block_fields(prefix: str, model) -> list[Field]:
    """The error and block statistics of the largest exponent (runtime/lyapunov.py)."""
    t = per_time(model)
    return [
        Field(keys.field(prefix, "stderr"), "f", rate(model, "its standard error over blocks"), t),
        Field(keys.field(prefix, "first_block"), "f", rate(model, "its estimate over the first block"), t),
        Field(keys.field(prefix, "last_block"), "f", rate(model, "its estimate over the last block"), t),
        Field(keys.field(prefix, "positive_fraction"), "f", "the fraction of blocks where it is positive"),
        Field(
            keys.field(prefix, "settling_time"),
            "f",
            timed(model, "transient_chaos: the model time where it settles (NaN otherwise)"),
            model.units.get(model.manifest["time"], "1"),
        ),
        Field(
            keys.field(prefix, "stop_time"),
            "f",
            timed(
                model,
                "the model time where the run ended (t_end; earlier where the "
                "sequential rule settled the verdict; transient + one forcing period "
                "where the run had settled on a stable period-1 orbit, stop_orbit)",
            ),
            model.units.get(model.manifest["time"], "1"),
        ),
    ]


def largest_exponent(rec: dict, prefix: str, model, params, start, settings: dict):
    """`rec` with the largest exponent's prefixed fields from `start`; the LyapunovResult."""
    lyap = {k: v for k, v in settings.items() if k in LyapunovSettings.names()}
    res = lyapunov_spectrum(model, params, start, exponents=1, **lyap)
    values = {
        "status": _STATUS_OF[res.status],
        "reason": "" if res.status == "ok" else res.message,
        "class": _CLASS_OF.get(res.verdict, CLASSES.index("failed")),
        "lambda1": res.exponents[0],
        "stderr": res.stderr[0],
        "first_block": res.largest_first_block,
        "last_block": res.largest_last_block,
        "positive_fraction": res.positive_block_fraction,
        "settling_time": math.nan if res.settling_time is None else res.settling_time,
        "stop_time": res.t_stop,
    }
    rec.update({keys.field(prefix, name): v for name, v in values.items()})
    return res
