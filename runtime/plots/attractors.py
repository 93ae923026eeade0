"""Attractors continued along a parameter: each identity's section points over the parameter (one
colour an identity), over a stroboscopic bifurcation diagram of the same parameter where one is
given (a strobe map's Dataset: one start's samples, grey); beneath, each identity's basin
fraction."""

from __future__ import annotations

import numpy as np

from ..model import ParameterError
from .diagram import strobe_samples
from .style import figure, flags

KIND = "attractors_along"


def draw(ds, state: str | None = None, diagram=None):
    """The attractors-along file's Figure; `state`: the one drawn (default the first)."""
    names = [str(s) for s in ds.state.values]
    state = state or names[0]
    if state not in names:
        raise ParameterError(f"state {state!r} is not in the file; its states: {', '.join(names)}")
    j = names.index(state)
    name = ds.attrs["parameter"]
    fig, (top, bottom) = figure(2, width=7.0, height=3.0, columns=1)
    if diagram is not None:
        if name not in diagram.dims:
            raise ParameterError(f"the diagram is over {', '.join(map(str, diagram.dims))}, not {name}")
        S = strobe_samples(diagram, state)
        x = diagram[name].values
        top.plot(np.repeat(x, S.shape[1]), S.ravel(), ",", color="0.55", label="stroboscopic diagram (rest)")
    values = ds.value.values
    kinds = dict(zip(*flags(ds.kind)))  # flag value -> kind ("absent" at -1)
    for i in range(ds.sizes["identity"]):
        colour = f"C{i % 10}"
        for v, value in enumerate(values):
            pts = ds.points.values[v, i, :, j]
            pts = pts[np.isfinite(pts)]
            top.plot(np.full(len(pts), value), pts, ".", ms=2 if len(pts) > 20 else 5, color=colour)
        seen = sorted({kinds[k] for k in ds.kind.values[:, i] if kinds[k] != "absent"})
        bottom.plot(values, ds.fraction.values[:, i], "o-", ms=3, color=colour, label=f"#{i} {'/'.join(seen)}")
    top.set_ylabel(f"{state} once a period")
    if diagram is not None:
        top.legend(fontsize=8, loc="best", markerscale=20)
    bottom.set_ylabel("basin fraction")
    bottom.set_xlabel(name)
    bottom.set_ylim(-0.02, 1.02)
    bottom.legend(fontsize=8, loc="best")
    top.set_title(f"{ds.attrs.get('system', '')}: attractors along {name}", fontsize=10)
    return fig
