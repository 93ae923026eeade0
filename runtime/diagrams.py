"""The stroboscopic bifurcation diagram: a one-parameter `map --method strobe` (the state once per
forcing period after a transient) drawn against the parameter, the largest Lyapunov exponent
beneath it on the same axis, and continued branches (runtime/continuation/) with their
bifurcation points laid over it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from . import keys
from .branches import MARKERS


def strobe_samples(ds, state: str) -> np.ndarray:
    """(points, periods) array of one state's stroboscopic samples from a strobe map Dataset."""
    return ds["st"].sel(state=state).transpose(*keys.grid_dims(ds), "period").values


def plot(ds, model, path: Path, state: str | None = None, branches=None):
    """Top: the samples of `state` (default the first) against the map's one axis, with the branches'
    state at t0 (stable solid, unstable dashed) and their events; bottom: full_lambda1."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    (axis,) = keys.grid_dims(ds)
    state = state or model.states[0]
    label = model.state_labels[model.states.index(state)]
    x = ds[axis].values
    S = strobe_samples(ds, state)
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 6), gridspec_kw={"height_ratios": [2.2, 1]})
    top.plot(np.repeat(x, S.shape[1]), S.ravel(), ",", color="k", alpha=0.6)
    seen = set()
    for k, b in enumerate(branches or []):
        v = np.array(b.values)
        if not len(v):
            continue
        y = np.array([s[model.states.index(state)] for s in b.states])
        st = np.array(b.stable, dtype=bool)
        for mask, style in ((st, "-"), (~st, ":")):
            top.plot(
                v,
                np.where(mask, y, np.nan),
                style,
                color=f"C{k % 10}",
                lw=1.2,
                label=f"period-{b.period_multiple} branch {k}" if style == "-" else None,
            )
        for e in b.events:
            m, name = MARKERS[e.kind]
            top.plot(
                [e.value],
                [e.state[model.states.index(state)]],
                m,
                ms=7,
                mfc="none",
                color="k",
                label=None if name in seen else name,
            )
            bottom.axvline(e.value, color="0.7", lw=0.6)
            seen.add(name)
    top.set_ylabel(f"{label} once per forcing period")
    if branches:
        top.legend(fontsize=7, loc="best")
    lam, err = ds.full_lambda1.values, ds.full_stderr.values
    bottom.errorbar(x, lam, yerr=err, fmt=".", ms=3, lw=0.6, color="C3")
    bottom.axhline(0, color="k", lw=0.6)
    bottom.set_ylabel(f"λ1 (1/{model.manifest['time']})")
    p = model.parameter(axis)
    bottom.set_xlabel(axis + (f" ({p['units']})" if p.get("units") not in (None, "", "1") else ""))
    fixed = ", ".join(f"{k} = {float(ds[k]):g}" for k in ds.coords if ds[k].ndim == 0)
    top.set_title(f"{model.name}: stroboscopic bifurcation diagram{', ' + fixed if fixed else ''}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=150, format="png")
    plt.close(fig)
