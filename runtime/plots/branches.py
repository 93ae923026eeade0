"""A continuation's picture: each branch's amplitude against the parameter (solid stable, dashed
unstable) with its bifurcations marked, and beneath it the stability measure that decides them
(the largest multiplier's modulus of an orbit, the largest real part of a fixed point's
eigenvalues)."""

from __future__ import annotations

import numpy as np

from ..branches import MARKERS
from ..model import ParameterError
from .style import figure, short

KIND = "continuation"


def amplitude_variable(ds, state: str | None) -> str:
    """The variable drawn: a slow flow's mode amplitude (`mode_amplitude_*`, the first by default),
    else max |state| over the orbit (`amplitude_*`, the first state by default)."""
    modes = [str(v) for v in ds.data_vars if str(v).startswith("mode_amplitude_")]
    plain = [str(v) for v in ds.data_vars if str(v).startswith("amplitude_")]
    if state is None:
        return (modes or plain)[0]
    for name in (f"mode_amplitude_{state}", f"amplitude_{state}"):
        if name in ds:
            return name
    choices = [v.removeprefix("mode_amplitude_").removeprefix("amplitude_") for v in modes + plain]
    raise ParameterError(f"state {state!r} is not in the file; choose one of {', '.join(choices)}")


def stability(ds) -> tuple[np.ndarray, str, float]:
    """Per point the measure whose crossing is a bifurcation, its label and its critical value."""
    if ds.attrs.get("kind") == "fixed_point":
        return np.nanmax(ds.spectrum_real.values, axis=1), "largest real part of the eigenvalues", 0.0
    return np.nanmax(ds.spectrum_modulus.values, axis=1), "largest |Floquet multiplier|", 1.0


def joined(mask: np.ndarray) -> np.ndarray:
    """`mask` widened by one point after each of its runs, so that a stable and an unstable run
    of a branch meet at the crossing instead of leaving a gap."""
    out = mask.copy()
    out[1:] |= mask[:-1]
    return out


def event_heights(ds, name: str, y: np.ndarray, branch: np.ndarray) -> np.ndarray:
    """Where each event is drawn: a mode amplitude from the event's own state; max |state| over an
    orbit (not known at the event) from the branch point it follows."""
    if name.startswith("mode_amplitude_"):
        x, yy = ds[name].attrs["states"].split()
        return np.hypot(ds[f"event_state_{x}"].values, ds[f"event_state_{yy}"].values)
    heights: list = []
    for k, after in zip(ds.event_branch.values, ds.event_point.values):
        on = np.flatnonzero(branch == k)
        heights.append(y[on[min(max(int(after), 0), len(on) - 1)]] if len(on) else np.nan)
    return np.array(heights)


def draw(ds, state: str | None = None):
    """The continuation's Figure: `state`'s amplitude (default: a slow flow's first mode, else
    the first state) over the parameter, and the stability measure beneath."""
    name = amplitude_variable(ds, state)
    parameter = ds.attrs["parameter"]
    fig, (top, bottom) = figure(2, width=7.0, height=3.0, columns=1)
    branch = ds.branch.values
    x, y = ds[parameter].values, ds[name].values
    measure, what, critical = stability(ds)
    stable = ds.stable.values.astype(bool)
    for k in np.unique(branch):
        on = branch == k
        colour = f"C{int(k) % 10}"
        period = int(ds.period_multiple.values[on][0])
        label = f"branch {k}" + (f": period {period}" if period else "")
        for mask, line in ((stable[on], "-"), (~stable[on], "--")):
            keep = joined(mask)
            top.plot(
                x[on], np.where(keep, y[on], np.nan), line, color=colour, lw=1.4, label=label if line == "-" else None
            )
            bottom.plot(x[on], np.where(keep, measure[on], np.nan), line, color=colour, lw=1.0)
    seen = set()
    heights = event_heights(ds, name, y, branch) if ds.sizes.get("event", 0) else np.zeros(0)
    for e, h in enumerate(heights):
        marker, text = MARKERS.get(str(ds.event_kind.values[e]), ("x", str(ds.event_kind.values[e])))
        v = float(ds.event_value.values[e])
        criticality = str(ds.event_criticality.values[e])
        top.plot([v], [h], marker, color="k", ms=7, mfc="none", label=None if text in seen else text)
        bottom.axvline(v, color="0.75", lw=0.6)
        if criticality in ("supercritical", "subcritical"):
            top.annotate(criticality[:3] + ".", (v, h), textcoords="offset points", xytext=(4, 4), fontsize=6)
        seen.add(text)
    bottom.axhline(critical, color="0.4", lw=0.7)
    if critical == 1.0:  # multipliers' moduli span decades past a period doubling
        bottom.set_yscale("log")
    heading = ds[name].attrs.get("long_name", name)
    top.set_ylabel(short(ds[name], heading.split(" at the ")[0] if name.startswith("mode_") else heading), fontsize=8)
    bottom.set_ylabel(what, fontsize=8)
    bottom.set_xlabel(short(ds[parameter], parameter))
    if top.get_legend_handles_labels()[0]:
        top.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1), borderaxespad=0)
    kind = ds.attrs.get("title", "").partition(", ")[2] or "branches"
    top.set_title(f"{ds.attrs.get('system', '')}: {kind} (solid stable, dashed unstable)", fontsize=9)
    return fig
