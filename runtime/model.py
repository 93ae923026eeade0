"""A compiled system: its manifest (names, defaults, bounds) and its kernel module.

Parameters are validated here, at the boundary, with messages that name the value and what is
allowed; the kernels never see a bad one.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from ..paths import generated_dir
from . import build

BUILTIN = {"pd": "pd", "model": "model_based", "model_based": "model_based"}  # CLI names to folders


class ParameterError(ValueError):
    """A parameter, start or setting that is not allowed."""


class Model:
    def __init__(self, directory):
        self.directory = Path(directory)
        manifest = self.directory / "system.json"
        if not manifest.is_file():
            raise ParameterError(f"{self.directory} holds no generated system (system.json missing)")
        self.manifest = json.loads(manifest.read_text())
        self.name = self.manifest["name"]
        self.states = self.manifest["states"]
        self.state_labels = self.manifest["state_labels"]
        self.params = self.manifest["parameters"]
        self.parameter_names = [p["name"] for p in self.params]
        self.error_names = self.manifest["errors"]
        self.start_names = ["rest"] + [s for s in self.manifest["starts"] if s != "rest"]
        self.kernels = build.load(self.directory)

    @property
    def n(self) -> int:
        return len(self.states)

    def parameter_vector(self, values: dict | None = None) -> np.ndarray:
        """Defaults overridden by `values` (name -> number), checked against the bounds."""
        values = dict(values or {})
        unknown = sorted(set(values) - set(self.parameter_names))
        if unknown:
            raise ParameterError(f"unknown parameter {', '.join(map(repr, unknown))} for system `{self.name}`; "
                                 f"allowed: {', '.join(self.parameter_names)}")
        vec = []
        for p in self.params:
            v = values.get(p["name"], p["default"])
            try:
                v = float(v)
            except (TypeError, ValueError):
                raise ParameterError(f"`{p['name']}` must be a number, got {v!r}") from None
            if not math.isfinite(v):
                raise ParameterError(f"`{p['name']}` must be finite, got {v}")
            lo = p["greater_than"]
            if lo is not None and not v > lo:
                why = f" ({p['reason']})" if p["reason"] else ""
                raise ParameterError(f"`{p['name']}` must be greater than {lo:g}{why}, got {v:g}")
            vec.append(v)
        return np.array(vec)

    def constants(self, values: dict | None = None) -> np.ndarray:
        """The kernels' constant vector: parameters, then derived constants (P1, Kpn, ...)."""
        return self.kernels.derived(self.parameter_vector(values))

    def time_rate(self, c) -> float:
        return float(c[self.kernels.info()["TIME_RATE_SLOT"]])

    def start(self, spec, c) -> np.ndarray:
        """A starting state: a name (`rest` is all zeros; others from the system) or N numbers."""
        if isinstance(spec, str):
            if spec == "rest":
                return np.zeros(self.n)
            named = self.manifest["starts"]
            if spec in named:
                return self.kernels.starts(c)[named.index(spec)]
            try:
                spec = [float(v) for v in spec.split(",")]
            except ValueError:
                raise ParameterError(f"start must be one of {', '.join(self.start_names)} or {self.n} "
                                     f"comma-separated numbers, got {spec!r}") from None
        y0 = np.asarray(spec, dtype=float)
        if y0.shape != (self.n,) or not np.all(np.isfinite(y0)):
            raise ParameterError(f"a starting state needs {self.n} finite numbers "
                                 f"({', '.join(self.states)}), got {spec!r}")
        return y0


SLOW_FLOW_VARIANTS = ("paper", "consistent")


def load_slow_flow(controller: str, variant: str = "paper") -> Model:
    """The slow flow of a built-in controller (derive/models/*_mms.py), `paper` or `consistent` variant."""
    if controller not in ("pd", "model"):
        raise ParameterError(f"unknown controller {controller!r}; allowed: pd, model")
    if variant not in SLOW_FLOW_VARIANTS:
        raise ParameterError(f"unknown variant {variant!r}; allowed: {', '.join(SLOW_FLOW_VARIANTS)}")
    return Model(generated_dir() / f"{controller}_slowflow_{variant}")


def load_model(name_or_dir) -> Model:
    """A built-in model (`pd`, `model`) or a folder written by `python -m robochaos.derive`."""
    if isinstance(name_or_dir, str) and name_or_dir in BUILTIN:
        return Model(generated_dir() / BUILTIN[name_or_dir])
    path = Path(name_or_dir)
    if not path.is_dir():
        raise ParameterError(f"unknown controller {str(name_or_dir)!r}; allowed: pd, model")
    return Model(path)
