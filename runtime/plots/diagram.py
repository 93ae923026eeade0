"""The stroboscopic bifurcation diagram: a one-parameter strobe map (the state once per forcing
period after a transient) against the parameter, the largest Lyapunov exponent beneath it, and
a continuation's branches (their state at t0, stable solid, unstable dotted) with their
bifurcations laid over it."""

from __future__ import annotations

import json

import numpy as np

from .. import keys
from ..branches import MARKERS
from ..model import ParameterError
from .style import figure, short


def strobe_samples(ds, state: str) -> np.ndarray:
    """(points, periods) array of one state's stroboscopic samples from a strobe map Dataset."""
    return ds["st"].sel(state=state).transpose(*keys.grid_dims(ds), "period").values


def _units(ds, state: str) -> str:
    by = json.loads(ds["st"].attrs.get("units_by_element", "{}"))
    return next((u for k, u in by.items() if k.startswith(f"st_{state}_")), ds["st"].attrs.get("units", "1"))


def draw(ds, state: str | None = None, branches=None):
    """The diagram's Figure; `branches`: a continuation's Dataset over the same parameter."""
    (axis,) = keys.grid_dims(ds)
    states = [str(s) for s in ds["state"].values]
    state = state or states[0]
    if state not in states:
        raise ParameterError(f"state {state!r} is not in the diagram; its states: {', '.join(states)}")
    if branches is not None and branches.attrs.get("parameter") != axis:
        raise ParameterError(
            f"the branches are continued in {branches.attrs.get('parameter')}, the diagram is over {axis}"
        )
    x = ds[axis].values
    S = strobe_samples(ds, state)
    fig, (top, bottom) = figure(2, width=8.0, height=3.2, columns=1)
    top.plot(np.repeat(x, S.shape[1]), S.ravel(), ",", color="k", alpha=0.6)
    if branches is not None:
        branch, y = branches.branch.values, branches[f"state_{state}"].values
        stable = branches.stable.values.astype(bool)
        for k in np.unique(branch):
            on = branch == k
            period = int(branches.period_multiple.values[on][0])
            for mask, line in ((stable, "-"), (~stable, ":")):
                top.plot(
                    branches[axis].values[on],
                    np.where(mask[on], y[on], np.nan),
                    line,
                    color=f"C{int(k) % 10}",
                    lw=1.2,
                    label=f"period-{period} branch {k}" if line == "-" else None,
                )
        seen = set()
        for e in range(branches.sizes.get("event", 0)):
            marker, name = MARKERS.get(str(branches.event_kind.values[e]), ("x", "event"))
            v = float(branches.event_value.values[e])
            top.plot([v], [branches[f"event_state_{state}"].values[e]], marker, ms=7, mfc="none", color="k",
                     label=None if name in seen else name)  # fmt: skip
            bottom.axvline(v, color="0.7", lw=0.6)
            seen.add(name)
        top.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1), borderaxespad=0)
    units = _units(ds, state)
    top.set_ylabel(f"{state} once per forcing period" + (f" [{units}]" if units not in ("", "1") else ""))
    bottom.errorbar(x, ds.full_lambda1.values, yerr=ds.full_stderr.values, fmt=".", ms=3, lw=0.6, color="C3")
    bottom.axhline(0, color="k", lw=0.6)
    bottom.set_ylabel(short(ds.full_lambda1, "λ1"))
    bottom.set_xlabel(short(ds[axis], axis))
    fixed = ", ".join(f"{k} = {float(ds[k]):g}" for k in ds.coords if ds[k].ndim == 0)
    top.set_title(
        f"{ds.attrs.get('system', '')}: stroboscopic bifurcation diagram{', ' + fixed if fixed else ''}", fontsize=9
    )
    return fig
