"""A trajectory of a compiled system sampled on a given time grid (the engine's Dormand-Prince
5(4) integrator, its steps shortened to land on each sampled time)."""

from __future__ import annotations

import json
from dataclasses import dataclass, field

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
    time: str = "t"  # the model's time's name
    units: dict = field(default_factory=dict)  # the time's and states' units, where declared

    def to_xarray(self, section: Trajectory | None = None, transient: float = 0.0):
        """The run as a CF Dataset along `time`, one variable per state, and where given the
        stroboscopic `section` (a Trajectory sampled once per forcing period) along
        `section_time`; `transient` marks where the plot's phase portrait begins."""
        import xarray as xr

        from ..base.provenance import versions

        unit = lambda name: self.units.get(name, "1")  # noqa: E731
        data = {
            s: ("time", self.y[:, i], {"long_name": lab, "units": unit(s)})
            for i, (s, lab) in enumerate(zip(self.states, self.state_labels))
        }
        coords = {"time": ("time", self.t, {"long_name": self.time, "units": unit(self.time)})}
        if section is not None:
            coords["section_time"] = (
                "section_time",
                section.t,
                {"long_name": f"{self.time} once per forcing period", "units": unit(self.time)},
            )
            for i, (s, lab) in enumerate(zip(self.states, self.state_labels)):
                data[f"section_{s}"] = (
                    "section_time",
                    section.y[:, i],
                    {"long_name": f"{lab} once per forcing period", "units": unit(s)},
                )
        attrs = {
            "title": f"robochaos trajectory: {self.system}",
            "robochaos_result": "trajectory",
            "Conventions": "CF-1.8",
            "system": self.system,
            "status": self.status,
            "message": self.message,
            "parameters": json.dumps(self.parameters),
            "transient": float(transient),
            "versions": json.dumps(versions()),
        }
        return xr.Dataset(data, coords=coords, attrs=attrs)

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
        model.manifest["time"],
        dict(model.units),
    )
