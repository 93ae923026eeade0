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


def draw(ds, state: str | None = None, fig=None, axes=None):
    """The continuation's Figure (or drawn on the given `axes`: amplitude, stability)."""
    name = amplitude_variable(ds, state)
    parameter = ds.attrs["parameter"]
    if axes is None:
        fig, axes = figure(2, width=7.0, height=3.0, columns=1)
    top, bottom = axes
    branch = ds.branch.values
    x, y = ds[parameter].values, ds[name].values
    measure, what, critical = stability(ds)
    stable = ds.stable.values.astype(bool)
    for k in np.unique(branch):
        on = branch == k
        colour = f"C{int(k) % 10}"
        period = int(ds.period_multiple.values[on][0])
        for mask, line in ((stable, "-"), (~stable, "--")):
            keep = on & mask
            yy = np.where(keep[on], y[on], np.nan)
            top.plot(
                x[on], yy, line, color=colour, lw=1.4, label=f"branch {k}: period {period}" if line == "-" else None
            )
            bottom.plot(x[on], np.where(keep[on], measure[on], np.nan), line, color=colour, lw=1.0)
    seen = set()
    for e in range(ds.sizes.get("event", 0)):
        kind = str(ds.event_kind.values[e])
        marker, text = MARKERS.get(kind, ("x", kind))
        k, after = int(ds.event_branch.values[e]), int(ds.event_point.values[e]) if "event_point" in ds else 0
        on = np.flatnonzero(branch == k)
        j = on[min(max(after, 0), len(on) - 1)] if len(on) else 0
        v = float(ds.event_value.values[e])
        criticality = str(ds.event_criticality.values[e])
        top.plot([v], [y[j]], marker, color="k", ms=7, mfc="none", label=None if text in seen else text)
        bottom.axvline(v, color="0.75", lw=0.6)
        if criticality in ("supercritical", "subcritical"):
            top.annotate(criticality[:3] + ".", (v, y[j]), textcoords="offset points", xytext=(4, 4), fontsize=6)
        seen.add(text)
    bottom.axhline(critical, color="0.4", lw=0.7)
    if critical == 1.0:  # multipliers' moduli span decades past a period doubling
        bottom.set_yscale("log")
    top.set_ylabel(short(ds[name], ds[name].attrs.get("long_name", name)))
    bottom.set_ylabel(what, fontsize=8)
    bottom.set_xlabel(short(ds[parameter], parameter))
    if top.get_legend_handles_labels()[0]:
        top.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1), borderaxespad=0)
    kind = ds.attrs.get("title", "").partition(", ")[2] or "branches"
    top.set_title(f"{ds.attrs.get('system', '')}: {kind} (solid stable, dashed unstable)", fontsize=9)
    return fig
