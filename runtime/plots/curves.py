"""Bifurcation curves in a parameter plane: the continued parameter across, the free one up (so
that they lie over a map of the same plane), each kind in a colour of its own, solid where the
orbit is stable but for the critical multiplier, the events they started from and their
codimension-2 points marked. From `Curve`s or from a curves file's Dataset alike."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..curves import CODIM2, LABELS
from .style import figure, short

KIND = "curves"


@dataclass(frozen=True)
class Line:
    """What a drawing needs of one curve."""

    kind: str
    period_multiple: int
    x: np.ndarray
    y: np.ndarray
    stable: np.ndarray
    origin: tuple
    events: list  # (kind, x, y)


def lines(source) -> list[Line]:
    """The curves of a Dataset (a curves file) or of a list of `Curve`s."""
    if hasattr(source, "data_vars"):
        ds = source
        p, f = ds.attrs["parameter"], ds.attrs["free_parameter"]
        out = []
        for i in range(ds.sizes["curve"]):
            on = ds.curve.values == i
            at = ds.event_curve.values == i
            events = [
                (str(k), float(a), float(b))
                for k, a, b in zip(ds.event_kind.values[at], ds[f"event_{p}"].values[at], ds[f"event_{f}"].values[at])
            ]
            out.append(
                Line(
                    str(ds.curve_kind.values[i]),
                    int(ds.curve_period_multiple.values[i]),
                    ds[p].values[on],
                    ds[f].values[on],
                    ds.stable.values[on].astype(bool),
                    (float(ds[f"origin_{p}"].values[i]), float(ds[f"origin_{f}"].values[i])),
                    events,
                )
            )
        return out
    return [
        Line(
            c.kind,
            c.period_multiple,
            np.array(c.values),
            np.array(c.free_values),
            np.array(c.stable, dtype=bool),
            (c.origin[c.parameter], c.origin[c.free]),
            [(e["kind"], e[c.parameter], e[c.free]) for e in c.events],
        )
        for c in source
    ]


def draw_on(ax, source, colours: dict | None = None, lw: float = 1.6) -> None:
    """The curves of `source` (a Dataset or `Curve`s) on `ax`, in colours by kind (`colours` over
    matplotlib's cycle)."""
    colours = {**{kind: f"C{i + 1}" for i, kind in enumerate(LABELS)}, **(colours or {})}
    seen = set()
    for c in lines(source):
        for mask, line in ((c.stable, "-"), (~c.stable, "--")):
            label = f"{LABELS[c.kind]}, period {c.period_multiple}" if line == "-" else None
            ax.plot(
                c.x,
                np.where(mask, c.y, np.nan),
                line,
                color=colours[c.kind],
                lw=lw,
                label=None if label in seen else label,
            )
            seen.add(label)
        ax.plot([c.origin[0]], [c.origin[1]], "o", color="k", ms=4, mfc="none")
        for kind, x, y in c.events:
            marker, name = CODIM2[kind]
            ax.plot([x], [y], marker, color="k", ms=7, label=None if name in seen else name)
            seen.add(name)


def draw(ds):
    """A curves file's Figure."""
    fig, (ax,) = figure(1, width=7.5, height=4.8)
    draw_on(ax, ds)
    p, f = ds.attrs["parameter"], ds.attrs["free_parameter"]
    ax.set_xlabel(short(ds[p], p))
    ax.set_ylabel(short(ds[f], f))
    ax.set_title(
        f"{ds.attrs.get('system', '')}: bifurcation curves (solid: stable but for the critical multiplier or "
        "eigenvalues; o: the event each started from)",
        fontsize=8,
    )
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1), borderaxespad=0)
    return fig
