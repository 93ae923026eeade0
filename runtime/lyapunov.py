"""The Lyapunov spectrum of a compiled system, with its error, its finite-time check and the
tracking error on the attractor.

The averaging window (transient, t_end] is split into blocks; each block gives an estimate of
every exponent, and the standard error over blocks is the error bar. The largest exponent of
the first and of the last block are reported as well: a chaotic transient that settles shows
as a positive first block and a negative last one.
"""
from __future__ import annotations

import math
import platform
from dataclasses import asdict, dataclass, field

import numpy as np

from ..base.provenance import __version__
from . import status as st
from .model import Model, ParameterError

# Defaults: the paper's ode45 tolerances (sec. 5); a transient of 200 and a window of 2000 in
# tau (about 320 forcing periods); one re-orthonormalisation per unit of tau keeps tangent
# growth below e^(lambda_max) per interval; ten blocks give a usable standard error.
DEFAULTS = dict(t_end=2200.0, transient=200.0, rtol=1e-6, atol=1e-9, qr_interval=1.0, blocks=10,
                max_norm=1e8, max_steps=200_000_000)


@dataclass
class LyapunovResult:
    system: str
    exponents: list            # per unit of the model's time (tau), largest first
    stderr: list               # standard error over blocks, same units
    exponents_per_second: list  # exponents times d(tau)/dt
    time_rate: float           # d(tau)/dt (Omega for the robots)
    largest_first_block: float
    largest_last_block: float
    tracking_error: dict       # largest |error| after the transient, by name
    divergence_mean: float     # time-averaged trace of the Jacobian over the window
    status: str
    message: str
    t_stop: float
    settings: dict
    stats: dict
    running_t: list = field(default_factory=list, repr=False)
    running: list = field(default_factory=list, repr=False)  # running exponents at running_t

    @property
    def chaotic(self) -> bool:
        """Largest exponent positive beyond three standard errors, in the last block too."""
        lam, err = self.exponents[0], self.stderr[0]
        return self.status == "ok" and lam > 3 * err and self.largest_last_block > 0

    @property
    def verdict(self) -> str:
        """chaotic / stable (largest exponent below zero by 3 stderr, last block too) / marginal / the status."""
        if self.status != "ok":
            return self.status
        if self.chaotic:
            return "chaotic"
        lam, err = self.exponents[0], self.stderr[0]
        return "stable" if lam + 3 * err < 0 and self.largest_last_block < 0 else "marginal"

    def to_dict(self, running=False) -> dict:
        d = asdict(self)
        if not running:
            d.pop("running_t")
            d.pop("running")
        d["chaotic"] = self.chaotic
        return d


def check_settings(s: dict, n: int):
    """Raise ParameterError naming the first setting that is not allowed."""
    def need(ok, msg):
        if not ok:
            raise ParameterError(msg)
    for key in ("t_end", "transient", "rtol", "atol", "qr_interval", "max_norm"):
        need(isinstance(s[key], (int, float)) and math.isfinite(s[key]), f"`{key}` must be a finite number, got {s[key]!r}")
    need(s["transient"] >= 0, f"`transient` must be >= 0, got {s['transient']}")
    need(s["t_end"] > s["transient"], f"`t_end` must be greater than `transient` ({s['transient']}), got {s['t_end']}")
    need(s["rtol"] > 0 and s["atol"] > 0, f"`rtol` and `atol` must be positive, got {s['rtol']}, {s['atol']}")
    need(s["qr_interval"] > 0, f"`qr_interval` must be positive, got {s['qr_interval']}")
    need(int(s["blocks"]) == s["blocks"] and s["blocks"] >= 2, f"`blocks` must be an integer >= 2, got {s['blocks']}")
    need(int(s["max_steps"]) == s["max_steps"] and s["max_steps"] >= 1,
         f"`max_steps` must be a positive integer, got {s['max_steps']}")
    need(int(s["exponents"]) == s["exponents"] and 1 <= s["exponents"] <= n,
         f"`exponents` must be an integer from 1 to {n}, got {s['exponents']}")


def lyapunov_spectrum(model: Model, params: dict | None = None, start="rest", *, exponents=None,
                      record=False, **settings) -> LyapunovResult:
    """Benettin's method on the compiled variational equations; see DEFAULTS for the settings."""
    unknown = sorted(set(settings) - set(DEFAULTS))
    if unknown:
        raise ParameterError(f"unknown setting {', '.join(unknown)}; allowed: {', '.join(DEFAULTS)}")
    s = {**DEFAULTS, **settings, "exponents": model.n if exponents is None else exponents}
    check_settings(s, model.n)
    c = model.constants(params)
    y0 = model.start(start, c)
    m, nblocks = int(s["exponents"]), int(s["blocks"])
    cap = int((s["t_end"] - s["transient"]) / s["qr_interval"]) + nblocks + 2 if record else 0
    raw = model.kernels.lyapunov(c, y0, 0.0, float(s["transient"]), float(s["t_end"]), m, float(s["rtol"]),
                                 float(s["atol"]), float(s["qr_interval"]), nblocks, float(s["max_norm"]),
                                 int(s["max_steps"]), cap)
    name, message = st.describe(raw["status"], raw["t_stop"])
    window = s["t_end"] - s["transient"]
    rate = model.time_rate(c)
    if raw["status"] == st.OK:
        block = raw["block_sums"] / (window / nblocks)
        lam = raw["block_sums"].sum(axis=0) / window
        err = block.std(axis=0, ddof=1) / math.sqrt(nblocks)
        first, last = block[0, 0], block[-1, 0]
        div = raw["div_integral"] / window
    else:  # no partial numbers: the status says why
        lam = err = np.full(m, np.nan)
        first = last = div = math.nan
    running_t = raw["rec_t"] - s["transient"]
    running = raw["rec_sum"] / np.maximum(running_t, 1e-300)[:, None]
    return LyapunovResult(
        system=model.name, exponents=lam.tolist(), stderr=err.tolist(),
        exponents_per_second=(lam * rate).tolist(), time_rate=rate,
        largest_first_block=float(first), largest_last_block=float(last),
        tracking_error=dict(zip(model.error_names, raw["err_max"].tolist())),
        divergence_mean=float(div), status=name, message=message, t_stop=float(raw["t_stop"]),
        settings={**s, "start": start if isinstance(start, str) else list(map(float, start)),
                  "y0": y0.tolist(), "parameters": dict(zip(model.parameter_names, model.parameter_vector(params).tolist())),
                  "method": "Benettin/QR on the variational equations, Dormand-Prince 5(4)",
                  "robochaos": __version__, "kernels": model.kernels.__name__,
                  "python": platform.python_version(), "numpy": np.__version__},
        stats={k: int(raw[k]) for k in ("nsteps", "nrejected", "nfev")},
        running_t=running_t.tolist(), running=running.tolist(),
    )
