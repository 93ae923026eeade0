"""A picture of every result file the tool writes (`robochaos plot FILE`, `robochaos.plot`): each
kind of result a module of its own with `KIND` (the Dataset's `robochaos_result` attribute) and
`draw(ds, **options)`, which returns a matplotlib Figure (no pyplot state)."""

from __future__ import annotations

from pathlib import Path

from ..model import ParameterError
from . import attractors, basins, branches, curves, diagram, orbit, trajectory
from . import map as chaos_map
from .style import save

DRAWERS = {
    m.KIND: m.draw for m in (chaos_map, branches, curves, trajectory, orbit, basins, attractors)
}  # a diagram is a map
TITLES = {  # files written before the attribute: their title's beginning
    "robochaos chaos map": "map",
    "robochaos continuation": "continuation",
    "robochaos bifurcation curves": "curves",
}


def kind_of(ds) -> str:
    """Which result a Dataset holds (its `robochaos_result`, or its title's beginning)."""
    kind = ds.attrs.get("robochaos_result") or next(
        (k for t, k in TITLES.items() if str(ds.attrs.get("title", "")).startswith(t)), None
    )
    if kind not in DRAWERS:
        raise ParameterError(
            f"not a file robochaos plots (result {kind!r}, title {ds.attrs.get('title')!r}); it plots "
            + ", ".join(DRAWERS)
        )
    return str(kind)


def open_result(path):
    """A result file's Dataset (NetCDF), read whole so that the file is closed."""
    import xarray as xr

    path = Path(path)
    if not path.is_file():
        raise ParameterError(f"{path}: no such file")
    try:
        with xr.open_dataset(path, engine="scipy") as ds:
            return ds.load()
    except (OSError, ValueError, TypeError) as exc:
        raise ParameterError(f"{path}: not a NetCDF file robochaos wrote ({exc})") from None


def draw(ds, **options):
    """The Figure of a result's Dataset, by its kind."""
    return DRAWERS[kind_of(ds)](ds, **options)


__all__ = [
    "DRAWERS",
    "attractors",
    "basins",
    "branches",
    "chaos_map",
    "curves",
    "diagram",
    "draw",
    "kind_of",
    "open_result",
    "orbit",
    "save",
    "trajectory",
]
