"""A chaos map's picture: one panel per variable over the map's first two axes (a class as
coloured cells with a legend, a number on a colour bar: an exponent on a scale centred at zero),
or along its one axis; further axes are held at one value each, named in the title."""

from __future__ import annotations

import numpy as np

from .. import keys
from ..model import ParameterError
from .style import class_image, class_strip, exponent_norm, figure, is_flags, short, title

KIND = "map"


def default_variables(ds) -> list[str]:
    """Each method's verdict (`*_class`) and largest exponent (`*_lambda1`, not an orbit's)."""
    names = [str(v) for v in ds.data_vars if ds[v].dims == tuple(keys.grid_dims(ds))]
    classes = [v for v in names if v.endswith("_class")]
    exponents = [v for v in names if v.endswith("_lambda1") and "orbit" not in v]
    return classes + exponents or names[:1]


def held(ds, select: dict | None):
    """`ds` at one value of each axis past the second (`select`'s, nearest, or the first), and
    the text naming those values."""
    dims = keys.grid_dims(ds)
    select = dict(select or {})
    unknown = sorted(set(select) - set(dims))
    if unknown:
        raise ParameterError(f"select: {', '.join(unknown)} is not an axis of the map; its axes: {', '.join(dims)}")
    at = {d: select.get(d, ds[d].values[0]) for d in dims[2:]} | {d: v for d, v in select.items() if d in dims[:2]}
    ds = ds.sel(at, method="nearest")
    return ds, ", ".join(f"{d} = {float(ds[d]):g}" for d in at)


def draw(ds, variables=None, select: dict | None = None, state: str | None = None, branches=None):
    """The map's Figure: panels of `variables` (default_variables) with the axes past the second
    held at `select`'s values; a strobe map over one axis is a bifurcation diagram (diagram.py:
    `state` and `branches` are its)."""
    if ds.attrs.get("method") == "strobe" and len(keys.grid_dims(ds)) == 1 and not variables:
        from . import diagram

        return diagram.draw(ds, state, branches)
    names = list(variables or default_variables(ds))
    missing = [v for v in names if v not in ds.data_vars]
    if missing:
        raise ParameterError(
            f"variables: {', '.join(missing)} not in the map; its variables: {', '.join(map(str, ds.data_vars))}"
        )
    ds, where = held(ds, select)
    dims = keys.grid_dims(ds)
    fig, axes = figure(len(names), width=6.0 if len(dims) == 2 else 6.4, height=5.2 if len(dims) == 2 else 3.0)
    for ax, name in zip(axes, names):
        da = ds[name]
        if len(dims) == 2:
            x, y = dims
            z = da.transpose(y, x)
            xlabel, ylabel = short(ds[x], x), short(ds[y], y)
            if is_flags(da):
                class_image(ax, ds[x].values, ds[y].values, z, xlabel, ylabel)
            else:
                values = np.asarray(z.values, dtype=float)
                diverging = name.endswith("lambda1")
                image = ax.pcolormesh(
                    ds[x].values,
                    ds[y].values,
                    values,
                    shading="nearest",
                    cmap="RdBu_r" if diverging else "viridis",
                    norm=exponent_norm(values) if diverging else None,
                )
                fig.colorbar(image, ax=ax, label=short(da, name))
                ax.set_xlabel(xlabel)
                ax.set_ylabel(ylabel)
        else:
            (x,) = dims
            if is_flags(da):
                class_strip(ax, ds[x].values, da, short(ds[x], x))
            else:
                ax.plot(ds[x].values, da.values, ".-", lw=0.8, ms=3)
                if name.endswith("lambda1"):
                    ax.axhline(0.0, color="0.5", lw=0.6)
                ax.set_xlabel(short(ds[x], x))
                ax.set_ylabel(short(da, name))
        title(ax, f"{name}: {da.attrs.get('long_name', name)}")
    heading = ds.attrs.get("title", "robochaos map").removeprefix("robochaos ")
    fig.suptitle(heading + (f" ({where})" if where else ""), fontsize=10)
    return fig
