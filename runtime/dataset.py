"""A sweep's results as an `xarray.Dataset` following CF, and the files written from it.

Every coordinate and variable has `units` and `long_name`; classes and statuses are CF flag
variables; the failure reasons an index into a list kept in the variable's `reasons` attribute;
fixed parameter values are scalar coordinates; `history` records the robochaos version, the git
commit, the kernels' digests and the command. NetCDF-3 (64-bit offset) through xarray's scipy
engine; xarray opens it with `xr.open_dataset(path, engine="scipy")`.
"""

from __future__ import annotations

import csv
import json
from datetime import UTC, datetime

import numpy as np
import xarray as xr

from . import keys
from .methods import FLAGS


def assemble(sweep, done: dict) -> dict:
    """Per-field arrays of the grid's shape, and the reasons as an index into a list per method."""
    shape = sweep.grid.shape
    data: dict = {}
    for f in sweep.fields:
        arr = np.array([done[i][f.name] for i in range(sweep.grid.size)], dtype=float if f.kind == "f" else np.int32)
        data[f.name] = arr.reshape(shape)
    for prefix in sweep.prefixes:
        texts = [done[i].get(keys.field(prefix, "reason"), "") for i in range(sweep.grid.size)]
        table = sorted(set(texts))
        data[keys.field(prefix, "reason")] = np.array([table.index(t) for t in texts], dtype=np.int32).reshape(shape)
        data[keys.field(prefix, "reasons")] = table
    return data


def history(meta: dict) -> str:
    v = meta["versions"]
    when = datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    kernels = ", ".join(f"{k} {d[:16]}" for k, d in meta["kernels"].items())
    return (
        f"{when} robochaos {v['robochaos']} (git {v['git_commit'] or 'none'}; kernels {kernels}): "
        f"{meta.get('command') or 'robochaos.chaos_map'}"
    )


def vectors(fields, data: dict) -> dict:
    """The vector families of `fields` (keys.VECTORS) as one array each, the grid's dimensions first:
    name -> (its own dimensions, their coordinate values, the array, its attributes). Units: the
    elements' one unit, or "1" with `units_by_element` where they differ (angles and rates)."""
    groups: dict = {}
    for f in fields:
        if f.vector:
            groups.setdefault(f.vector, []).append(f)
    out = {}
    for name, members in groups.items():
        own, description = keys.VECTORS[name]
        coordinates = [list(dict.fromkeys(f.at[d] for f in members)) for d in range(len(own))]
        shape = data[members[0].name].shape
        array = np.full((*(len(c) for c in coordinates), *shape), np.nan)  # the vector's dimensions first
        for f in members:
            array[tuple(c.index(v) for c, v in zip(coordinates, f.at))] = data[f.name]
        array = np.moveaxis(array, range(len(own)), range(len(shape), len(shape) + len(own)))
        units = {f.units for f in members}
        attrs = {
            "long_name": description,
            "units": next(iter(units)) if len(units) == 1 else "1",
            "elements": json.dumps({f.name: list(f.at) for f in members}),  # the CSV's columns
        }
        if len(units) > 1:
            attrs["units_by_element"] = json.dumps({f.name: f.units for f in members})
        out[name] = (own, coordinates, array, attrs)
    return out


def flat(ds: xr.Dataset) -> xr.Dataset:
    """`ds` with each vector (keys.VECTORS) split into its elements, one variable each named as its
    CSV column (the vector's `elements`), and the vectors' dimensions gone: for scripts written
    against the flat names."""
    out = ds
    for name in [v for v in ds.data_vars if "elements" in ds[v].attrs]:
        v, own = ds[name], keys.VECTORS[name][0]
        units = json.loads(v.attrs.get("units_by_element", "{}"))
        for key, at in json.loads(v.attrs["elements"]).items():
            one = v.sel(dict(zip(own, at)), drop=True)
            long_name = f"{v.attrs['long_name']}: {', '.join(map(str, at))}"
            out = out.assign({key: one.assign_attrs(long_name=long_name, units=units.get(key, v.attrs["units"]))})
        out = out.drop_vars(name)
    return out.drop_dims([d for d in keys.reserved() if d in out.dims])


def to_dataset(sweep, data: dict, meta: dict) -> xr.Dataset:
    """The Dataset of a finished sweep: what the NetCDF file holds."""
    dims = sweep.grid.names
    ref = sweep.reference_model

    def attrs_of(name, **extra):
        p = ref.parameter(name)
        return {"units": p.get("units") or "1", "long_name": p["description"] or name, **extra}

    coords = {name: (name, np.array(values), attrs_of(name)) for name, values in sweep.grid.axes}
    coords.update(
        {name: ((), value, attrs_of(name, comment="fixed for the whole map")) for name, value in sweep.grid.fixed}
    )
    variables = {}
    for f in sweep.fields:
        if f.vector:
            continue
        attrs = {"long_name": f.description, "units": f.units}
        if f.kind in FLAGS:
            names = FLAGS[f.kind]
            attrs.update(flag_values=np.arange(len(names), dtype=np.int32), flag_meanings=" ".join(names))
        variables[f.name] = (dims, data[f.name], attrs)
    for name, (own, coordinates, array, attrs) in vectors(sweep.fields, data).items():
        variables[name] = ((*dims, *own), array, attrs)
        for dim, values in zip(own, coordinates):
            coords.setdefault(dim, (dim, np.array(values), {"long_name": dim, "units": "1"}))
    for prefix in sweep.prefixes:
        variables[keys.field(prefix, "reason")] = (
            dims,
            data[keys.field(prefix, "reason")],
            {
                "long_name": "why the point failed: index into the attribute `reasons` (0 = none)",
                "units": "1",
                "reasons": json.dumps(data[keys.field(prefix, "reasons")]),
            },
        )
    attrs = {
        "title": f"robochaos chaos map: {sweep.system_name}, method {sweep.method}",
        "robochaos_result": "map",
        "Conventions": "CF-1.8",
        "institution": "robochaos",
        "source": f"robochaos map (runtime/sweep.py): {meta['systems_text']}",
        "history": history(meta),
        "system": sweep.system_name,
        "method": sweep.method,
        "key": meta["key"],
        "time": ref.manifest["time"],
        "time_rate": ref.manifest["time_rate"],
        "start": json.dumps(meta["start"]),
        "parameters": json.dumps(meta["parameters"]),
        "settings": json.dumps(meta["settings"]),
        "versions": json.dumps(meta["versions"]),
        "kernels": json.dumps(meta["kernels"]),
        **{k: meta["settings"][k] for k in ("rh_rtol", "fp_starts") if k in meta["settings"]},
    }
    return xr.Dataset(variables, coords=coords, attrs=attrs)


def netcdf(ds: xr.Dataset):
    """A writer of `ds` as NetCDF-3 (64-bit offset), for FileSet.add."""
    return lambda tmp: ds.to_netcdf(tmp, engine="scipy", format="NETCDF3_64BIT")


def csv_rows(rows):
    """A writer of `rows` as CSV, for FileSet.add."""

    def write(tmp):
        with open(tmp, "w", newline="") as fh:
            csv.writer(fh).writerows(rows)

    return write


def map_rows(data: dict, sweep) -> list[list]:
    """The map's CSV from the assembled fields (`assemble`): one row per point with the axes, every
    field by its flat name (classes and statuses by name, a vector's elements as columns of their
    own, fl_mult1_re, ...) and the reasons."""
    kinds = {f.name: f.kind for f in sweep.fields}
    reasons = {p: data[f"{p}_reasons"] for p in sweep.prefixes}
    codes = {p: data[f"{p}_reason"] for p in sweep.prefixes}
    rows = [[*sweep.grid.names, *kinds, *(f"{p}_reason" for p in reasons)]]
    for i in range(sweep.grid.size):
        idx = np.unravel_index(i, sweep.grid.shape)
        row = [sweep.grid.axes[k][1][j] for k, j in enumerate(idx)]
        for n, kind in kinds.items():
            v = data[n][idx]
            row.append(FLAGS[kind][v] if kind in FLAGS else int(v) if kind == "i" else repr(float(v)))
        rows.append(row + [reasons[p][codes[p][idx]] for p in reasons])
    return rows
