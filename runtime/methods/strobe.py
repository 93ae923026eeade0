"""`strobe`: the state sampled once per forcing period after a transient (st_<state>_<k>), with
the full equations' largest exponent (its companion): the stroboscopic bifurcation diagram over
one axis (`robochaos diagram`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import keys
from ..settings import IntegrationSettings, setting
from .base import Field, PointMethod, element


@dataclass(frozen=True)
class StrobeSettings(IntegrationSettings):
    """The stroboscopic samples of a point (the integrator's settings are the full method's)."""

    strobe_transient: int = setting(150, "forcing periods integrated before the first sample", ge=0)
    strobe_periods: int = setting(48, "forcing periods sampled, one sample each", ge=1)


class Strobe(PointMethod):
    name = "strobe"
    prefix = "full"  # a failed sample run fails the point's full-equation record
    model = "full"
    settings = StrobeSettings
    description = "the full equations' exponent and the state once per forcing period after a transient"
    companions = ("full",)
    forced = True

    def fields(self, model, settings: dict) -> list[Field]:
        units = model.units
        return [
            element("st", (s, k), f"{lab} at t = (strobe_transient + {k}) forcing periods", units.get(s, "1"))
            for s, lab in zip(model.states, model.state_labels)
            for k in range(settings["strobe_periods"])
        ]

    def point(self, model, params, start, settings, **context) -> dict:
        """The state sampled once per forcing period after the transient (NaN past a failure)."""
        c = model.constants(params)
        T = model.period(c)
        n0, n = settings["strobe_transient"], settings["strobe_periods"]
        times = np.concatenate([[0.0], T * (n0 + np.arange(n))])
        Y, *_ = model.kernels.integrate(
            c,
            model.start(start, c),
            times,
            settings["rtol"],
            settings["atol"],
            max_norm=settings["max_norm"],
            max_steps=settings["max_steps"],
        )
        return {keys.strobe(s, k): float(Y[1 + k, i]) for i, s in enumerate(model.states) for k in range(n)}
