"""A trajectory's picture: each state against time (one labelled axis each, the transient shaded),
the phase portrait of two states after the transient and, for a forced system, the stroboscopic
Poincaré section (the state once per forcing period)."""

from __future__ import annotations

import numpy as np

from ..model import ParameterError
from .style import new_figure, short

KIND = "trajectory"
MAX_SERIES = 6  # states drawn against time (the first ones; `phase` picks the portrait's)


def states(ds) -> list[str]:
    return [str(v) for v in ds.data_vars if ds[v].dims == ("time",)]


def draw(ds, phase: tuple[str, str] | None = None):
    """The trajectory's Figure; `phase`: the two states of the portrait and section (default the
    first and the one half-way along, a robot's angle and its rate)."""
    names = states(ds)
    if phase is None:
        phase = (names[0], names[min(len(names) - 1, len(names) // 2)])
    bad = [s for s in phase if s not in names]
    if bad:
        raise ParameterError(f"phase: {', '.join(bad)} not a state of the run; its states: {', '.join(names)}")
    shown = names[:MAX_SERIES]
    fig = new_figure(figsize=(14, max(4.2, 1.25 * len(shown))))
    grid = fig.add_gridspec(len(shown), 3)
    t, transient = ds.time.values, float(ds.attrs.get("transient", 0.0))
    series = [fig.add_subplot(grid[k, 0]) for k in range(len(shown))]
    for k, (ax, s) in enumerate(zip(series, shown)):
        ax.plot(t, ds[s].values, lw=0.6, color=f"C{k}")
        ax.set_ylabel(short(ds[s], s), fontsize=8)
        if transient > t[0]:
            ax.axvspan(t[0], transient, color="0.92", lw=0)
        if k < len(shown) - 1:
            ax.tick_params(labelbottom=False)
    series[-1].set_xlabel(short(ds.time, str(ds.time.attrs.get("long_name", "time"))))
    series[0].set_title("states against time (the transient shaded)", fontsize=9)
    i, j = phase
    portrait = fig.add_subplot(grid[:, 1])
    keep = t >= transient
    portrait.plot(ds[i].values[keep], ds[j].values[keep], lw=0.5)
    portrait.set_title("phase portrait after the transient", fontsize=9)
    section = fig.add_subplot(grid[:, 2])
    if f"section_{i}" in ds and ds.sizes.get("section_time", 0):
        x, y = ds[f"section_{i}"].values, ds[f"section_{j}"].values
        section.plot(x, y, ".", ms=2.5 if len(x) > 200 else 4, color="k")
        section.set_title(f"Poincaré section, once per forcing period ({np.isfinite(x).sum()} points)", fontsize=9)
    else:
        section.text(0.5, 0.5, "no forcing period declared:\nno stroboscopic section", ha="center", va="center")
        section.set_axis_off()
    for ax in (portrait, section):
        ax.set_xlabel(short(ds[i], i))
        ax.set_ylabel(short(ds[j], j))
    fig.suptitle(f"{ds.attrs.get('system', '')}: {_parameters(ds)} ({ds.attrs.get('status', '')})", fontsize=10)
    return fig


def _parameters(ds) -> str:
    import json

    values = json.loads(ds.attrs.get("parameters", "{}"))
    return ", ".join(f"{k} = {v:g}" for k, v in values.items())
