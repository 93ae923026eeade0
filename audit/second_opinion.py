"""Checks of the coefficients that decide stability that do not use the symbolic engine: measured
on the full equations (eq. 8 or 11, compiled kernels), then set beside the derivation and the
printed recipe.

- Damping: J121 and J221 are the decay rates of the two modes, -Re of the eigenvalues of the
  linearised, unforced (Af = 0) equations at rest; light damping (Kv = 0.1) keeps the O(Kv^2)
  difference small.
- Amplitude-dependent frequency: J123 (mode 1's |A1|^2 term of b1', eq. 26): the undamped,
  unforced equations started at rest on mode 1's shape, theta = 2 a1 (1, c21), oscillate at
  omega1 + J123 a1^2 + O(a1^4); the period is measured from zero crossings over 400 periods and
  J123 fitted over three amplitudes.
"""

from __future__ import annotations

import numpy as np

from robochaos.runtime.model import load_model

AMPLITUDES = (0.01, 0.02, 0.03)  # a1: theta1 swings by 2 a1 rad
PERIODS = 400


def _mode_rates(model, params):
    c = model.constants({**params, "Af1": 0.0, "Af2": 0.0})
    lam = np.linalg.eigvals(model.kernels.jacobian(0.0, np.zeros(model.n), c))
    up = sorted((l for l in lam if l.imag > 0), key=lambda l: -l.imag)  # mode 1 is the faster
    return [-l.real for l in up], [l.imag for l in up]


def damping(params: dict, derived: dict, recipe: dict, controller: str = "pd") -> list[dict]:
    rates, freqs = _mode_rates(load_model(controller), params)
    rows = []
    for k, name in ((0, "J121"), (1, "J221")):
        rows.append(
            {
                "coefficient": name,
                "measured": rates[k],
                "measured frequency": freqs[k],
                "derived": derived[name],
                "printed recipe": complex(recipe[name]).real,
            }
        )
    return rows


def _frequency(model, c, y0, omega):
    period = 2 * np.pi / omega
    t = np.linspace(0.0, PERIODS * period, PERIODS * 64 + 1)
    Y, status, *_ = model.kernels.integrate(c, y0, t, 1e-12, 1e-14)
    if status != 0:
        raise RuntimeError(f"the free-vibration run stopped with status {status}")
    th = Y[:, 0]
    idx = np.nonzero((th[:-1] < 0) & (th[1:] >= 0))[0]
    crossings = t[idx] - th[idx] * (t[idx + 1] - t[idx]) / (th[idx + 1] - th[idx])
    slope, _ = np.polyfit(np.arange(crossings.size), crossings, 1)
    return 2 * np.pi / slope


def frequency_shift(params: dict, derived: dict, recipe: dict, controller: str = "pd") -> dict:
    """J123 measured on the full equations (Kv = 0, Af = 0) against the derivation and the recipe."""
    model = load_model(controller)
    c = model.constants({**params, "Kv": 0.0, "Af1": 0.0, "Af2": 0.0})
    w1, c21 = derived["omega1"], derived["c21"]
    shifts = []
    for a in AMPLITUDES:
        y0 = np.array([2 * a, 2 * a * c21, 0.0, 0.0])
        shifts.append(_frequency(model, c, y0, w1) - w1)
    A2 = np.array(AMPLITUDES) ** 2
    fit = np.linalg.lstsq(np.column_stack([A2, A2**2]), np.array(shifts), rcond=None)[0]
    return {
        "coefficient": "J123",
        "amplitudes a1": list(AMPLITUDES),
        "measured shifts": shifts,
        "measured": float(fit[0]),
        "derived": derived["J123"],
        "printed recipe": complex(recipe["J123"]).real,
    }


def kpn_readings(point=(54.0, 1.0), omega: float = 2.0) -> dict:
    """The largest exponent of the full PD equations at the paper's chaotic point (Fig. 3a) under each
    definition of Kpn, Kvn: eq. 9's Kp/(Omega^2 (m2 r2^2 + I2)) (the maps'), and eq. 11's and the
    appendix's Kp/Omega^2, which is eq. 9's at gains (m2 r2^2 + I2) times larger."""
    import robochaos

    model = load_model("pd")
    d = dict(zip(model.parameter_names, model.parameter_vector({}).tolist()))
    inertia = d["m2"] * d["r2"] ** 2 + d["I2"]
    out = {"point": list(point), "Omega": omega, "m2 r2^2 + I2": inertia}
    for name, scale in (("eq. 9", 1.0), ("eq. 11, appendix", inertia)):
        gains = {"Kp": point[0] * scale, "Kv": point[1] * scale, "Omega": omega}
        res = robochaos.lyapunov(model, gains, exponents=1)
        out[name] = {
            "gains in eq. 9's terms": [gains["Kp"], gains["Kv"]],
            "lambda1": res.exponents[0],
            "stderr": res.stderr[0],
        }
    return out
