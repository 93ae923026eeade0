"""A basin image's picture: the slice of starts coloured by the attractor each ends on (grey for
none: undecided, escaped, failed), each attractor's section points inside the slice on it, the
basin fractions in the legend and the entropies in the title."""

from __future__ import annotations

import json

import numpy as np

from .style import figure, flags, short

KIND = "basins"
GREYS = {"undecided": "0.75", "escaped": "0.35", "failed": "black"}


def draw(ds):
    """The basins file's Figure."""
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    where = json.loads(ds.attrs["slice"])
    x, y = where["x"], where["y"]
    xs, ys = ds[f"slice_{x}"], ds[f"slice_{y}"]
    values, meanings = flags(ds.basin)
    labels = ds.basin.values
    present = [(v, m) for v, m in zip(values, meanings) if np.any(labels == v)]
    tab = lambda a: f"C{a % 10}"  # noqa: E731
    colours = [GREYS.get(m) or tab(int(m.rsplit("_", 1)[1])) for _, m in present]
    index = np.full(labels.shape, np.nan)
    for k, (v, _) in enumerate(present):
        index[labels == v] = k
    fig, (ax,) = figure(1, width=6.4, height=5.6)
    ax.imshow(
        index,
        origin="lower",
        extent=(float(xs[0]), float(xs[-1]), float(ys[0]), float(ys[-1])),
        aspect="auto",
        cmap=ListedColormap(colours),
        vmin=-0.5,
        vmax=len(present) - 0.5,
        interpolation="nearest",
    )
    states = [str(s) for s in ds.state.values]
    i, j = states.index(x), states.index(y)
    handles = []
    for (v, m), colour in zip(present, colours):
        share = float(np.mean(labels == v))
        if m in GREYS:
            handles.append(Patch(color=colour, label=f"{m} ({share:.3f})"))
            continue
        a = int(m.rsplit("_", 1)[1])
        kind = flags(ds.kind)[1][int(ds.kind.values[a])]
        what = f"period-{int(ds.period_multiple.values[a])}" if kind == "periodic" else kind
        handles.append(Patch(color=colour, label=f"#{a} {what} ({float(ds.fraction.values[a]):.3f})"))
        pts = ds.points.values[a]
        pts = pts[np.isfinite(pts[:, i])]
        inside = (
            (pts[:, i] >= xs[0].item())
            & (pts[:, i] <= xs[-1].item())
            & (pts[:, j] >= ys[0].item())
            & (pts[:, j] <= ys[-1].item())
        )
        pts = pts[inside]
        ax.plot(pts[:, i], pts[:, j], "o", ms=3 if len(pts) > 20 else 6, mfc="white", mec="black", mew=0.8)
    ax.set_xlabel(short(xs, x))
    ax.set_ylabel(short(ys, y))
    ax.set_xlim(float(xs[0]), float(xs[-1]))
    ax.set_ylim(float(ys[0]), float(ys[-1]))
    parameters = ", ".join(f"{k} = {v:.4g}" for k, v in json.loads(ds.attrs.get("parameters", "{}")).items())
    ax.set_title(
        f"{ds.attrs.get('system', '')}: basins at {parameters}\n"
        f"S_b = {ds.attrs['basin_entropy']:.3f}, S_bb = {ds.attrs['boundary_basin_entropy']:.3f}, "
        f"alpha = {ds.attrs['uncertainty_exponent']:.2f}"
        + (": fractal" if ds.attrs.get("fractal") == "yes" else ": not shown fractal"),
        fontsize=10,
    )
    ax.legend(handles=handles, loc="upper right", fontsize=8, framealpha=0.85)
    return fig
