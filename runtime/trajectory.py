"""A trajectory of a compiled system sampled on a given time grid (the engine's Dormand-Prince
5(4) integrator, its steps shortened to land on each sampled time)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import status as st
from .model import Model, ParameterError
from .settings import IntegrationSettings


@dataclass(frozen=True)
class Trajectory:
    """The states at `t`: `y[k, i]` is state i at time t[k]; rows past a failure are NaN."""

    system: str
    t: np.ndarray
    y: np.ndarray
    states: tuple
    state_labels: tuple
    status: str
    message: str
    parameters: dict

    def to_dict(self) -> dict:
        return {
            "system": self.system,
            "status": self.status,
            "message": self.message,
            "states": list(self.state_labels),
            "parameters": self.parameters,
            "t": self.t.tolist(),
            "y": self.y.tolist(),
        }


def trajectory(model: Model, times, params: dict | None = None, start="rest", **settings) -> Trajectory:
    """Integrate from `start` at times[0] and sample at every entry of `times` (increasing)."""
    s = IntegrationSettings.of(settings).as_dict()
    t = np.asarray(times, dtype=float)
    if t.ndim != 1 or t.size < 2 or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise ParameterError(f"`times` must be at least 2 finite, increasing values, got shape {t.shape}")
    c = model.constants(params)
    y0 = model.start(start, c)
    Y, code, t_stop, *_ = model.kernels.integrate(
        c, y0, t, s["rtol"], s["atol"], max_norm=s["max_norm"], max_steps=s["max_steps"]
    )
    name, message = st.describe(code, t_stop)
    return Trajectory(
        model.name,
        t,
        Y,
        tuple(model.states),
        tuple(model.state_labels),
        name,
        message,
        dict(zip(model.parameter_names, model.parameter_vector(params).tolist())),
    )
