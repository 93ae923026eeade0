"""Bifurcation curves in two parameters as files: a CF NetCDF (xarray), a CSV of the points and a
plot of the curves in the parameter plane (solid where every other multiplier is inside the unit
circle, so the curve bounds stable orbits there), with the settings and versions beside them."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import xarray as xr

from ..base.provenance import versions
from .branches import MARKERS, cell, point_variables
from .dataset import csv_rows, netcdf
from .fileset import FileSet

LABELS = {kind: label for kind, (_, label) in MARKERS.items()}  # the curves are of the events a branch names
CODIM2 = {  # another multiplier reaching +1 or -1, a complex pair through the unit circle, a strong resonance
    "fold_flip": ("s", "fold-flip (LPPD)"),
    "resonance_1_1": ("^", "1:1 resonance (R1)"),
    "resonance_1_2": ("v", "1:2 resonance (R2)"),
    "fold_neimark_sacker": ("D", "fold-Neimark-Sacker (LPNS)"),
    "flip_neimark_sacker": ("D", "flip-Neimark-Sacker (PDNS)"),
    "pitchfork_flip": ("s", "pitchfork-flip"),
    "pitchfork_neimark_sacker": ("D", "pitchfork-Neimark-Sacker"),
    "double_neimark_sacker": ("D", "double Neimark-Sacker"),
    "resonance_1_3": ("P", "1:3 resonance (R3)"),
    "resonance_1_4": ("X", "1:4 resonance (R4)"),
    # the curve's own normal-form coefficient through zero: the criticality changes
    "cusp": ("<", "cusp (CP)"),
    "generalised_period_doubling": (">", "generalised period doubling (GPD)"),
    "degenerate_pitchfork": (">", "degenerate pitchfork"),
    "chenciner": ("*", "Chenciner (CH)"),
    "bautin": ("*", "Bautin (GH)"),
    # of a slow flow's equilibria
    "bogdanov_takens": ("p", "Bogdanov-Takens (BT)"),
    "fold_hopf": ("h", "fold-Hopf (ZH)"),
    "double_hopf": ("H", "double Hopf (HH)"),
}


class Curves(list):
    """One call's bifurcation curves (a list of `Curve`) with the model and the settings that made
    them, so that `to_xarray()` is the Dataset its file holds."""

    def __init__(self, curves=(), model=None, settings: dict | None = None):
        super().__init__(curves)
        self.model, self.settings = model, dict(settings or {})

    def to_xarray(self) -> xr.Dataset:
        return to_dataset(list(self), self.model, self.settings)


def to_dataset(curves: list, model, settings: dict, command: str = "") -> xr.Dataset:
    """All curves in one Dataset along `point`, `curve` numbering them; each curve's kind, origin
    and status along `curve`."""
    c0 = curves[0]
    rows = [(i, j) for i, c in enumerate(curves) for j in range(len(c.values))]
    take = lambda f: np.array([f(curves[i], j) for i, j in rows])  # noqa: E731
    n = model.n
    spectra = take(lambda c, j: c.spectra[j]) if rows else np.zeros((0, n), complex)

    def units(name):
        return model.parameter(name).get("units") or "1"

    def long(name):
        return model.parameter(name)["description"] or name

    data = {
        "curve": ("point", np.array([i for i, _ in rows], dtype=np.int32), {"long_name": "curve number", "units": "1"}),
        c0.parameter: (
            "point",
            take(lambda c, j: c.values[j]),
            {"long_name": long(c0.parameter), "units": units(c0.parameter)},
        ),
        c0.free: ("point", take(lambda c, j: c.free_values[j]), {"long_name": long(c0.free), "units": units(c0.free)}),
        "stable": (
            "point",
            take(lambda c, j: c.stable[j]).astype(np.int8),
            {
                "long_name": "1 where every multiplier but the critical one is inside the unit circle (orbits), every "
                "eigenvalue but the critical ones in the left half plane (fixed points)",
                "units": "1",
            },
        ),
        "residual": (
            "point",
            take(lambda c, j: c.residuals[j]),
            {"long_name": "max |(G, g)| at the point", "units": "1"},
        ),
        **point_variables(
            model,
            take,
            spectra,
            "Floquet multiplier" if c0.period_multiple else "eigenvalue of the Jacobian",
            "at the phase t0" if c0.period_multiple else "at the fixed point",
        ),
        "curve_kind": (
            "curve",
            np.array([c.kind for c in curves], dtype=str),
            {"long_name": "bifurcation: " + ", ".join(LABELS), "units": "1"},
        ),
        "curve_period_multiple": (
            "curve",
            np.array([c.period_multiple for c in curves], dtype=np.int32),
            {"long_name": "period of the orbit in forcing periods", "units": "1"},
        ),
        "curve_status": (
            "curve",
            np.array([c.status for c in curves], dtype=str),
            {"long_name": "why the curve stopped", "units": "1"},
        ),
    }
    for name in (c0.parameter, c0.free):
        data[f"origin_{name}"] = (
            "curve",
            np.array([c.origin[name] for c in curves], dtype=float),
            {"long_name": f"{name} at the event the curve started from", "units": units(name)},
        )
    events = [(i, e) for i, c in enumerate(curves) for e in c.events]
    data["event_kind"] = (
        "event",
        np.array([e["kind"] for _, e in events], dtype=str),
        {"long_name": "codimension-2 point: " + ", ".join(CODIM2), "units": "1"},
    )
    data["event_curve"] = (
        "event",
        np.array([i for i, _ in events], dtype=np.int32),
        {"long_name": "the curve it lies on", "units": "1"},
    )
    for name in (c0.parameter, c0.free):
        data[f"event_{name}"] = (
            "event",
            np.array([e[name] for _, e in events], dtype=float),
            {"long_name": f"{name} at the point", "units": units(name)},
        )
    data["event_accuracy"] = (
        "event",
        np.array([e["accuracy"] for _, e in events], dtype=float),
        {
            "long_name": "where located: the other multiplier's or eigenvalue's distance from its crossing, or "
            "(a cusp, generalised period doubling, degenerate pitchfork, Chenciner or Bautin point) the curve's "
            "normal-form coefficient relative to its size at the step's ends",
            "units": "1",
        },
    )
    attrs = {
        "title": f"robochaos bifurcation curves: {model.name} in ({c0.parameter}, {c0.free})",
        "robochaos_result": "curves",
        "Conventions": "CF-1.8",
        "institution": "robochaos",
        "system": model.name,
        "parameter": c0.parameter,
        "free_parameter": c0.free,
        "fixed": json.dumps(c0.fixed),
        "settings": json.dumps(settings),
        "versions": json.dumps(versions()),
        "history": command or "robochaos.bifurcation_curves",
        "curve_messages": json.dumps([c.message for c in curves]),
    }
    return xr.Dataset(data, attrs=attrs)


def write(curves: list, model, settings: dict, out: Path, command: str = "") -> list:
    """`out` (.nc), out.csv (the points), out.events.csv (the codimension-2 points), out.png and
    out.meta.json, written as one set; the paths."""
    from . import plots

    out = Path(out)
    ds = to_dataset(curves, model, settings, command)
    names = [v for v in ds.data_vars if ds[v].dims == ("point",)]
    rows = [names] + [[cell(ds[v].values[j]) for v in names] for j in range(ds.sizes["point"])]
    p, f = ds.attrs["parameter"], ds.attrs["free_parameter"]
    ev = [["curve", "kind", p, f, "accuracy"]] + [
        [int(ds.event_curve[i]), str(ds.event_kind.values[i])]
        + [repr(float(ds[v].values[i])) for v in (f"event_{p}", f"event_{f}", "event_accuracy")]
        for i in range(ds.sizes["event"])
    ]
    meta = {
        "system": model.name,
        "parameters": [p, f],
        "fixed": curves[0].fixed,
        "settings": settings,
        "versions": versions(),
        "command": command or "robochaos.bifurcation_curves",
        "curves": [{"kind": c.kind, "origin": c.origin, "status": c.status, "message": c.message} for c in curves],
    }
    with FileSet() as files:
        files.add(out, netcdf(ds))
        files.add(out.with_suffix(".csv"), csv_rows(rows))
        files.add(out.with_suffix(".events.csv"), csv_rows(ev))
        files.add(out.with_suffix(".png"), lambda tmp: plots.save(plots.curves.draw(ds), tmp))
        files.record(out.with_suffix(".meta.json"), meta)
    return files.paths
