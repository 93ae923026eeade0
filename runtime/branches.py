"""Continued branches as files: a CF NetCDF (xarray), a CSV of the points, a CSV of the
bifurcation points and a plot (amplitude against the parameter, stable solid, unstable dashed,
the bifurcations marked), with the settings and versions beside them."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import xarray as xr

from ..base.provenance import versions
from .dataset import csv_rows, netcdf
from .fileset import FileSet

MARKERS = {
    "fold": ("o", "fold (LP)"),
    "period_doubling": ("s", "period doubling (PD)"),
    "neimark_sacker": ("D", "Neimark-Sacker (NS)"),
    "pitchfork": ("^", "symmetry-breaking pitchfork (BP)"),
    "hopf": ("*", "Hopf (H)"),
}


class Branches(list):
    """One continuation's branches (a list of `Branch`, branch 0 first) with the model and the
    settings that made them, so that `to_xarray()` is the Dataset its file holds."""

    def __init__(self, branches=(), model=None, settings: dict | None = None):
        super().__init__(branches)
        self.model, self.settings = model, dict(settings or {})

    def to_xarray(self) -> xr.Dataset:
        return to_dataset(list(self), self.model, self.settings)


def to_dataset(branches: list, model, settings: dict, command: str = "") -> xr.Dataset:
    """All branches in one Dataset along `point`, with `branch` numbering them; events along `event`."""
    b0 = branches[0]
    labels = list(b0.state_labels)
    n = len(labels)
    rows = [(i, j) for i, b in enumerate(branches) for j in range(len(b.values))]
    take = lambda f: np.array([f(branches[i], j) for i, j in rows])  # noqa: E731
    p = model.parameter(b0.parameter)
    spectra = take(lambda b, j: b.spectra[j]) if rows else np.zeros((0, n), complex)
    what = {"orbit": "Floquet multiplier", "cycle": "Floquet multiplier but the trivial one"}.get(
        b0.kind, "eigenvalue of the Jacobian"
    )
    data = {
        "branch": (
            "point",
            take(lambda b, j: i_of(branches, b)).astype(np.int32),
            {"long_name": "branch number (0: the branch continued from the start)", "units": "1"},
        ),
        "period_multiple": (
            "point",
            take(lambda b, j: b.period_multiple).astype(np.int32),
            {"long_name": "period of the orbit in forcing periods (0: a fixed point)", "units": "1"},
        ),
        b0.parameter: (
            "point",
            take(lambda b, j: b.values[j]),
            {"long_name": p["description"] or b0.parameter, "units": p.get("units") or "1"},
        ),
        "stable": (
            "point",
            take(lambda b, j: b.stable[j]).astype(np.int8),
            {
                "long_name": "1 where every multiplier is inside the unit circle (orbits) or every eigenvalue "
                "in the left half plane (fixed points)",
                "units": "1",
            },
        ),
        "symmetric": (
            "point",
            take(lambda b, j: -1 if b.symmetric[j] is None else int(b.symmetric[j])).astype(np.int8),
            {"long_name": "1: a symmetric orbit, 0: asymmetric, -1: no symmetry analysed", "units": "1"},
        ),
        **point_variables(model, take, spectra, what, "at the phase t0 (orbits) or the fixed point"),
    }
    units = model.units
    for i, (s, lab) in enumerate(zip(model.states, labels)):
        u = units.get(s, "1")
        for h in range(1, max((b.harmonics[0].shape[1] for b in branches if b.harmonics), default=0) + 1):
            data[f"harmonic{h}_{s}"] = (
                "point",
                take(lambda b, j: b.harmonics[j][i, h - 1] if b.harmonics[j].shape[1] >= h else np.nan),
                {
                    "long_name": f"amplitude of {lab} at {h} x the {'cycle' if b0.kind == 'cycle' else 'forcing'} frequency",
                    "units": u,
                },
            )
    if b0.kind == "cycle":  # its states end with the period, an unknown
        data["period"] = (
            "point",
            take(lambda b, j: b.states[j][-1]),
            {"long_name": "period of the limit cycle", "units": units.get(model.manifest.get("time", ""), "1")},
        )
    events = [(i, e) for i, b in enumerate(branches) for e in b.events]
    data["event_kind"] = (
        "event",
        np.array([e.kind for _, e in events], dtype=str),
        {"long_name": "bifurcation: " + ", ".join(MARKERS), "units": "1"},
    )
    data["event_branch"] = (
        "event",
        np.array([i for i, _ in events], dtype=np.int32),
        {"long_name": "the branch it lies on", "units": "1"},
    )
    data["event_value"] = (
        "event",
        np.array([e.value for _, e in events], dtype=float),
        {"long_name": f"{b0.parameter} at the bifurcation", "units": p.get("units") or "1"},
    )
    data["event_point"] = (
        "event",
        np.array([e.index for _, e in events], dtype=np.int32),
        {"long_name": "the point of its branch after which it lies (counted within the branch)", "units": "1"},
    )
    for i, (s, lab) in enumerate(zip(model.states, labels)):
        data[f"event_state_{s}"] = (
            "event",
            np.array([e.state[i] for _, e in events], dtype=float),
            {"long_name": f"{lab} at the bifurcation", "units": model.units.get(s, "1")},
        )
    data["event_accuracy"] = (
        "event",
        np.array([e.accuracy for _, e in events], dtype=float),
        {
            "long_name": "|test function| where located (the critical multiplier's distance "
            "from +1, -1 or the unit circle; an eigenvalue's real part)",
            "units": "1",
        },
    )
    data["event_coefficient"] = (
        "event",
        np.array([e.coefficient for _, e in events], dtype=float),
        {
            "long_name": "normal-form coefficient (fold: a of x -> x + a x^2; period doubling and a half-period "
            "pitchfork: c of x -> -x + c x^3; a spatial pitchfork: c of x -> x + c x^3; Neimark-Sacker: the first "
            "Lyapunov coefficient d), NaN where not computed",
            "units": "1",
        },
    )
    data["event_coefficient_accuracy"] = (
        "event",
        np.array([e.coefficient_accuracy for _, e in events], dtype=float),
        {"long_name": "estimated error of the normal-form coefficient", "units": "1"},
    )
    data["event_criticality"] = (
        "event",
        np.array([e.criticality for _, e in events], dtype=str),
        {"long_name": "supercritical, subcritical, nondegenerate (a fold); empty where not computed", "units": "1"},
    )
    attrs = {
        "title": f"robochaos continuation: {model.name}, {b0.kind} branches in {b0.parameter}",
        "robochaos_result": "continuation",
        "kind": b0.kind,
        "Conventions": "CF-1.8",
        "institution": "robochaos",
        "system": model.name,
        "parameter": b0.parameter,
        "fixed": json.dumps(b0.fixed),
        "settings": json.dumps(settings),
        "versions": json.dumps(versions()),
        "history": command or "robochaos.continuation",
        "branch_status": json.dumps([[b.status, b.message] for b in branches]),
    }
    return xr.Dataset(data, attrs=attrs)


def point_variables(model, take, spectra, what: str, where: str) -> dict:
    """Per point: the spectrum's real and imaginary parts and moduli, each state and its max |value|
    (`take(f)` gathers f(result, j) over the points; shared by branches and curves)."""
    data: dict[str, tuple] = {
        "spectrum_real": (("point", "k"), spectra.real, {"long_name": f"{what}, real part", "units": "1"}),
        "spectrum_imag": (("point", "k"), spectra.imag, {"long_name": f"{what}, imaginary part", "units": "1"}),
        "spectrum_modulus": (("point", "k"), np.abs(spectra), {"long_name": f"{what}, modulus", "units": "1"}),
    }
    for name, (x, y) in model.manifest.get("amplitudes", {}).items():  # a slow flow's modes
        i, k = model.states.index(x), model.states.index(y)
        data[f"mode_amplitude_{name}"] = (
            "point",
            take(lambda r, j: float(np.hypot(r.states[j][i], r.states[j][k]))),
            {
                "long_name": f"{name} = |{x} + i {y}| {where} (the mode's coordinate swings by 2 {name})",
                "units": "1",
                "states": f"{x} {y}",  # the two states it is the modulus of
            },
        )
    units = model.units
    for i, (s, lab) in enumerate(zip(model.states, model.state_labels)):
        u = units.get(s, "1")
        data[f"state_{s}"] = ("point", take(lambda r, j: r.states[j][i]), {"long_name": f"{lab} {where}", "units": u})
        data[f"amplitude_{s}"] = (
            "point",
            take(lambda r, j: r.amplitude[j][i]),
            {"long_name": f"max |{lab}| over the orbit", "units": u},
        )
    return data


def i_of(branches, b) -> int:
    return next(i for i, x in enumerate(branches) if x is b)


def write(branches: list, model, settings: dict, out: Path, command: str = "", plot_state: str | None = None) -> list:
    """`out` (.nc), out.csv (points), out.events.csv, out.png and out.meta.json (the settings,
    versions and each file's sha256), written as one set (runtime/fileset.py); the paths."""
    from . import plots

    out = Path(out)
    ds = to_dataset(branches, model, settings, command)
    names = [v for v in ds.data_vars if ds[v].dims == ("point",)]
    rows = [names] + [[cell(ds[v].values[j]) for v in names] for j in range(ds.sizes["point"])]
    ev = [
        ["branch", "kind", ds.attrs["parameter"], "accuracy", "criticality", "coefficient", "coefficient_accuracy"]
    ] + [
        [
            int(ds.event_branch[i]),
            str(ds.event_kind.values[i]),
            repr(float(ds.event_value[i])),
            repr(float(ds.event_accuracy[i])),
            str(ds.event_criticality.values[i]),
            repr(float(ds.event_coefficient[i])),
            repr(float(ds.event_coefficient_accuracy[i])),
        ]
        for i in range(ds.sizes["event"])
    ]
    meta = {
        "system": model.name,
        "parameter": ds.attrs["parameter"],
        "fixed": branches[0].fixed,
        "settings": settings,
        "versions": versions(),
        "command": command or "robochaos.continuation",
        "branch_status": [[b.status, b.message] for b in branches],
    }
    with FileSet() as files:
        files.add(out, netcdf(ds))
        files.add(out.with_suffix(".csv"), csv_rows(rows))
        files.add(out.with_suffix(".events.csv"), csv_rows(ev))
        files.add(out.with_suffix(".png"), lambda tmp: plots.save(plots.branches.draw(ds, plot_state), tmp))
        files.record(out.with_suffix(".meta.json"), meta)
    return files.paths


def cell(v):
    return repr(float(v)) if isinstance(v, (float, np.floating)) else int(v) if isinstance(v, (np.integer, int)) else v
