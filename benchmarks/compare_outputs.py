"""Compare two output folders of the main job (`make figures`) array by array: every NetCDF file's
variables (NaN equal to NaN; vectors compared element by element under their flat names, so that
files from before the vectors became dimensions compare with files after), and every CSV byte for
byte. For checking that a change moved no number, or which it moved.

    .venv/bin/python benchmarks/compare_outputs.py OLD_OUT NEW_OUT
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import xarray as xr

import robochaos


def differences(a: xr.Dataset, b: xr.Dataset) -> list[str]:
    """What differs between two Datasets, variable by variable."""
    out = []
    for v in sorted(set(a.variables) | set(b.variables)):
        if v not in a.variables or v not in b.variables:
            out.append(f"{v}: only in {'the old' if v in a.variables else 'the new'}")
            continue
        x, y = a[v].values, b[v].values
        if x.shape != y.shape:
            out.append(f"{v}: shape {x.shape} against {y.shape}")
        elif not np.array_equal(x, y, equal_nan=x.dtype.kind in "fc"):
            where = ~((x == y) | (np.isnan(x) & np.isnan(y))) if x.dtype.kind in "fc" else x != y
            out.append(f"{v}: {int(where.sum())} of {x.size} differ")
    return out


def main(old: Path, new: Path) -> int:
    same, changed = 0, 0
    for rel in sorted(p.relative_to(old) for p in old.rglob("*.nc")):
        if not (new / rel).exists():
            print(f"{rel}: missing in {new}")
            changed += 1
            continue
        with xr.open_dataset(old / rel, engine="scipy") as a, xr.open_dataset(new / rel, engine="scipy") as b:
            diff = differences(robochaos.flatten(a), robochaos.flatten(b))
        same, changed = (same, changed + 1) if diff else (same + 1, changed)
        for line in diff[:8]:
            print(f"{rel}: {line}")
    csvs = sorted(p.relative_to(old) for p in old.rglob("*.csv"))
    moved = [rel for rel in csvs if not (new / rel).exists() or (old / rel).read_bytes() != (new / rel).read_bytes()]
    for rel in moved:
        print(f"{rel}: differs")
    print(
        f"NetCDF: {same} equal array by array, {changed} differ; CSV: {len(csvs) - len(moved)} equal, {len(moved)} differ"
    )
    return 1 if changed or moved else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(Path(sys.argv[1]), Path(sys.argv[2])))
