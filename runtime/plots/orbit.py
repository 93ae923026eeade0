"""A periodic orbit's picture: its path over one period in the plane of two states (the state at
t0 marked), its Floquet multipliers against the unit circle (the trivial one of a cycle apart),
and each state's harmonic amplitudes."""

from __future__ import annotations

import json

import numpy as np

from ..model import ParameterError
from .style import figure

KIND = "orbit"


def draw(ds, phase: tuple[str, str] | None = None):
    """The orbit's Figure; `phase`: the path's two states (default the first and the one half-way
    along)."""
    names = [str(s) for s in ds.state.values]
    units = json.loads(ds.state.attrs.get("state_units", "[]")) or ["1"] * len(names)
    phase = phase or (names[0], names[min(len(names) - 1, len(names) // 2)])
    bad = [s for s in phase if s not in names]
    if bad:
        raise ParameterError(f"phase: {', '.join(bad)} not a state of the orbit; its states: {', '.join(names)}")
    fig, (path, circle, bars) = figure(3, width=4.6, height=4.2, columns=3)
    i, j = (names.index(s) for s in phase)
    axis = lambda k: names[k] + (f" [{units[k]}]" if units[k] not in ("", "1") else "")  # noqa: E731
    if f"path_{names[i]}" in ds:
        path.plot(ds[f"path_{names[i]}"].values, ds[f"path_{names[j]}"].values, lw=1.0)
    x0 = ds.state_at_t0.values
    path.plot([x0[i]], [x0[j]], "o", color="k", ms=5, label=f"t0 = {ds.attrs.get('t0', 0):g}")
    path.set_xlabel(axis(i))
    path.set_ylabel(axis(j))
    path.legend(fontsize=7)
    path.set_title(
        f"period-{ds.attrs.get('period_multiple', 1)} orbit, period {ds.attrs.get('period', float('nan')):.6g}",
        fontsize=9,
    )
    a = np.linspace(0, 2 * np.pi, 361)
    circle.plot(np.cos(a), np.sin(a), color="0.6", lw=0.8)
    z = ds.multipliers.values
    trivial = int(ds.attrs.get("trivial", -1))
    others = [k for k in range(len(z)) if k != trivial]
    circle.plot(z[others, 0], z[others, 1], "x", color="C3", ms=8, mew=1.6, label="multipliers")
    if trivial >= 0:
        circle.plot([z[trivial, 0]], [z[trivial, 1]], "+", color="k", ms=9, label="trivial (along the flow)")
    circle.set_aspect("equal", adjustable="datalim")
    circle.set_xlabel("Re μ")
    circle.set_ylabel("Im μ")
    circle.legend(fontsize=7)
    circle.set_title(f"Floquet multipliers: {ds.attrs.get('verdict', '')}", fontsize=9)
    if "harmonics" in ds:
        H = ds.harmonics.values
        width = 0.8 / len(names)
        for k, s in enumerate(names):
            bars.bar(np.arange(H.shape[1]) + k * width, H[k], width, label=s)
        bars.set_xlabel(f"harmonic j (j/{ds.attrs.get('period_multiple', 1)} of the forcing frequency)")
        bars.set_ylabel("amplitude")
        bars.set_yscale("symlog", linthresh=1e-6)
        bars.legend(fontsize=7)
        bars.set_title("harmonic amplitudes", fontsize=9)
    else:
        bars.set_axis_off()
    fig.suptitle(
        f"{ds.attrs.get('system', '')}: {ds.attrs.get('status', '')} ({ds.attrs.get('message', '')})", fontsize=10
    )
    return fig
