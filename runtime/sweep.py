"""Chaos maps of any system: every point of a grid over its own parameters analysed by its slow
flow and/or its full equations, journaled as points finish so that an interrupted sweep resumes.

The per-point rules are in runtime/point.py, the grid in runtime/grid.py, where the points run
in runtime/backends.py (threads) and runtime/distributed.py (Dask), the files in
runtime/dataset.py. Each point is computed on its own with fixed seeds, so the numbers do not
depend on the backend, the number of threads or the order in which points finish.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import sys
import time

import numpy as np
import xarray as xr

from ..base.errors import RobochaosError
from ..base.paths import output_file
from ..base.provenance import __version__, versions
from . import build, dataset, keys
from .backends import Threads
from .digest import source_digest
from .fileset import FileSet
from .grid import MAX_VALUES, Grid
from .journal import JournalError, OutputLock, journal_path, open_journal
from .lyapunov import DEFAULTS, check_settings
from .model import Model
from .orbit import check_settings as check_orbit_settings
from .point import (
    FLAGS,
    FLOQUET_MAP_DEFAULTS,
    FP_SEED,
    FP_STARTS,
    PREDICTOR_ORBITS,
    STROBE_DEFAULTS,
    blank,
    continued_run,
    failed,
    floquet_fields,
    floquet_point,
    full_fields,
    full_point,
    slow_fields,
    slowflow_point,
    strobe_fields,
    strobe_point,
)
from .progress import Progress
from .stability import RH_RTOL

# the modules whose code computes a map's points (with every robochaos module they import): their
# sources are part of the journal's key
POINT_MODULES = ("robochaos.runtime.point", "robochaos.runtime.sweep")

METHODS = ("slowflow", "full", "both", "floquet", "strobe")
# A map's settings: the Lyapunov defaults (runtime/lyapunov.py), defined there once, but for two,
# where a single `lyap` run keeps the whole window it was asked for: a map point stops once its
# verdict is settled, from the third of its ten blocks on (600 of 2000 tau after the transient),
# and a forced run that has settled on a stable period-1 orbit by the end of its transient takes
# its exponent from the orbit's multipliers (stop_orbit). docs/maps.md has the agreement with whole
# windows on the Fig. 2/4 grids, every disagreement by kind, and the speed.
MAP_STOP_MIN_BLOCKS = 3
MAP_DEFAULTS = {
    **{
        k: DEFAULTS[k]
        for k in ("t_end", "transient", "rtol", "atol", "qr_interval", "blocks", "max_steps", "stop_k", "stop_delta")
    },
    "stop_min_blocks": MAP_STOP_MIN_BLOCKS,
    "stop_orbit": 1,
}


def _is_float(v) -> bool:
    """A JSON number that is a double (an integer too large for one is not)."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return False
    try:
        float(v)
    except OverflowError:
        return False
    return True


class SweepError(RobochaosError):
    """A method, a setting or an output that cannot be used; raised before any work starts."""


class Sweep:
    """What a sweep computes: a grid over a system's parameters, the method and its settings.

    `full` (the full equations) is needed by the methods full and both, `slow` (its slow flow) by
    slowflow and both; `start` is the full equations' starting state (a name or numbers).
    """

    def __init__(
        self,
        grid: Grid,
        method: str = "both",
        *,
        full: Model | None = None,
        slow: Model | None = None,
        settings: dict | None = None,
        rh_rtol: float = RH_RTOL,
        start="rest",
    ):
        if method not in METHODS:
            raise SweepError(f"unknown method {method!r}; allowed: {', '.join(METHODS)}")
        if method in ("full", "both", "floquet", "strobe") and full is None:
            raise SweepError(f"method {method} needs the full equations of the system")
        if method in ("slowflow", "both") and slow is None:
            raise SweepError(
                f"method {method} needs a slow flow; this system has none (a system file "
                "gets one by defining `problem = MMSProblem(...)`)"
            )
        allowed = {"floquet": FLOQUET_MAP_DEFAULTS, "strobe": {**MAP_DEFAULTS, **STROBE_DEFAULTS}}.get(
            method, MAP_DEFAULTS
        )
        unknown = sorted(set(settings or {}) - set(allowed))
        if unknown:
            raise SweepError(f"unknown setting {', '.join(unknown)} for method {method}; allowed: {', '.join(allowed)}")
        if not rh_rtol >= 0:
            raise SweepError(f"the Routh-Hurwitz tolerance must be >= 0, got {rh_rtol}")
        self.grid, self.method, self.rh_rtol = grid, method, float(rh_rtol)
        self.full = full if method in ("full", "both", "floquet", "strobe") else None
        self.slow = slow if method in ("slowflow", "both") else None
        self.settings = {**allowed, **(settings or {})}
        self.lyapunov_settings = {k: v for k, v in self.settings.items() if k not in STROBE_DEFAULTS}
        for model in (m for m in (self.full, self.slow) if m is not None):  # the full equations name it first
            grid.check(model)
            if method in ("floquet", "strobe") and model.period(model.constants(grid.params(0))) is None:
                raise SweepError(
                    f"method {method} needs a periodically forced system; `{model.name}` declares "
                    "no forcing period (System.period)"
                )
            if method == "floquet":
                check_orbit_settings(self.settings)
            else:
                check_settings({**DEFAULTS, **self.lyapunov_settings, "exponents": 1}, model.n)  # before any work
            for key in STROBE_DEFAULTS if method == "strobe" else ():
                v = self.settings[key]
                if not (isinstance(v, int) and not isinstance(v, bool) and v >= (1 if key == "strobe_periods" else 0)):
                    raise SweepError(f"`{key}` must be an integer >= {1 if key == 'strobe_periods' else 0}, got {v!r}")
        if self.full is not None:
            self.full.start(start, self.full.constants(grid.params(0)))
        self.start = start if isinstance(start, str) else [float(v) for v in start]
        self.fields = (
            (slow_fields(self.slow) if self.slow else [])
            + (
                floquet_fields(self.full, self.settings)
                if method == "floquet"
                else full_fields(self.full)
                if self.full
                else []
            )
            + (strobe_fields(self.full, self.settings) if method == "strobe" else [])
        )
        values = grid.size * len(self.fields)
        if values > MAX_VALUES:
            raise SweepError(
                f"the map would hold {values:,} values ({grid.size:,} points x {len(self.fields)} fields), more "
                f"than a map may have ({MAX_VALUES:,}: every finished point is held in memory while the files "
                "are written); split it into several maps, or ask for fewer values a point"
                + (" (strobe_periods)" if method == "strobe" else "")
            )

    @property
    def models(self) -> dict:
        return {role: m for role, m in (("slow", self.slow), ("full", self.full)) if m is not None}

    @property
    def prefixes(self) -> list[str]:
        if self.method == "floquet":
            return ["fl"]
        return [p for p, m in (("sf", self.slow), ("full", self.full)) if m is not None]

    @property
    def reference_model(self) -> Model:
        """The model whose parameters name the axes (the full equations where they are used)."""
        return self.full or self.slow

    @property
    def system_name(self) -> str:
        return self.reference_model.name

    def describe(self, portable: bool = False) -> dict:
        """Everything that can change a number (the journal's key): the grid, method, start and
        settings, each system's generated files, and how they are computed (robochaos version,
        engine source, the sources of the Python modules that compute a point, numpy's and
        scipy's versions, and the build key of each kernel: compiler, flags, Cython, Python).
        `portable` adds a user system's generated files, for a Dask worker that has not derived it."""
        return {
            "grid": self.grid.to_dict(),
            "method": self.method,
            "start": self.start,
            "settings": self.settings,
            "rh_rtol": self.rh_rtol,
            "fp_starts": FP_STARTS,
            "fp_seed": FP_SEED,
            "systems": {role: m.spec(portable) for role, m in self.models.items()},
            "engine": {
                "robochaos": __version__,
                "engine_sha256": build.engine_digest(),
                "runtime_sha256": source_digest(*POINT_MODULES),
                "numerics": {k: v for k, v in versions().items() if k in ("numpy", "scipy")},
                "builds": {
                    m.name: build.build_key((m.directory / build.KERNELS).read_text()) for m in self.models.values()
                },
            },
        }

    @property
    def key(self) -> str:
        return hashlib.sha256(json.dumps(self.describe(), sort_keys=True).encode()).hexdigest()

    @classmethod
    def from_description(cls, d: dict) -> Sweep:
        """The sweep that describe() described (on a Dask worker: its kernels from its own cache)."""
        models = {role: Model.from_spec(spec) for role, spec in d["systems"].items()}
        return cls(
            Grid.from_dict(d["grid"]),
            d["method"],
            full=models.get("full"),
            slow=models.get("slow"),
            settings=dict(d["settings"]),
            rh_rtol=d["rh_rtol"],
            start=d["start"],
        )

    def valid_record(self, rec) -> bool:
        """Whether a journal record is one of this sweep's points with every field of the right kind."""
        if not (isinstance(rec, dict) and type(rec.get("i")) is int and 0 <= rec["i"] < self.grid.size):
            return False
        for f in self.fields:
            v = rec.get(f.name)
            if f.kind == "f":
                ok = _is_float(v)
            else:
                ok = type(v) is int and (0 <= v < len(FLAGS[f.kind]) if f.kind in FLAGS else -(2**31) <= v < 2**31)
            if not ok:
                return False
        return all(isinstance(rec.get(f"{p}_reason", ""), str) for p in self.prefixes)

    def phases(self, todo: list[int]) -> list[tuple[int, list[int]]]:
        """`todo` as (axis, points) in the order they can be computed. One phase for a map by
        points; for the Floquet method, a point whose index is at the last value on every axis
        after axis q is continued along axis q from its neighbour there (the corner point starts
        from a transient), so phase q needs phase q - 1: first the line along axis 0 at the last
        values of the others (for a gain map: Kp at the most damped Kv), ..., last the lines along
        the last axis, which hold all but 1 / n_last of the points."""
        if self.method != "floquet":
            return [(-1, list(todo))]
        shape = self.grid.shape
        by_phase: list[list[int]] = [[] for _ in shape]
        for i in todo:
            idx = np.unravel_index(i, shape)
            by_phase[max((r for r, (k, n) in enumerate(zip(idx, shape)) if k < n - 1), default=0)].append(i)
        return list(enumerate(by_phase))

    def units(self, todo: list[int], done: dict, axis: int = -1) -> list[dict]:
        """The work in independent units: one point each, but for the Floquet method one line along
        `axis`, walked from its last value to its first (for a gain map the most damped end,
        where a transient settles and Newton converges, so the branch is followed into the
        unstable region instead of sought from a transient there), each point continued from the
        orbits before it. A line resumed after an interruption carries its journaled points
        (`steps`: each point from its first point to do to its last, with its record where it is
        done) and the records after it (`before`), so that each point is continued from what an
        uninterrupted run continues it from, whatever the gaps, threads or backends."""
        if self.method != "floquet":
            return [{"indices": [i]} for i in todo]
        shape = self.grid.shape
        axis %= len(shape)
        stride = int(np.prod(shape[axis + 1 :]))
        lines: dict = {}
        for i in todo:
            idx = np.unravel_index(i, shape)
            lines.setdefault(idx[:axis] + idx[axis + 1 :], []).append((int(idx[axis]), i))
        units = []
        for _, members in sorted(lines.items()):
            members.sort(reverse=True)
            (k, first), (k_last, _) = members[0], members[-1]
            steps = [first - h * stride for h in range(k - k_last + 1)]
            before = [done.get(first + h * stride) for h in range(1, PREDICTOR_ORBITS + 1) if k + h < shape[axis]]
            units.append(
                {
                    "indices": [i for _, i in members],
                    "steps": [[i, done.get(i)] for i in steps],
                    "axis": self.grid.names[axis],
                    "before": before,
                }
            )
        return units

    def _history(self, recs) -> list[dict]:
        """The orbits a point is continued from, nearest first (see `continued_run`): the records
        before it on its line while each was found, continued from the next (not reached from a
        transient) and of the same symmetry, at most PREDICTOR_ORBITS."""
        history = []
        for rec in recs:
            if rec is None or rec.get("fl_status") != 0 or len(history) == PREDICTOR_ORBITS:
                break
            orbit = {
                "params": self.grid.params(rec["i"]),
                "state": [rec[keys.orbit_state(s)] for s in self.full.states],
                "symmetric": rec["fl_symmetric"] == 1,
            }
            if history and orbit["symmetric"] != history[0]["symmetric"]:
                break
            history.append(orbit)
            if rec["fl_from_neighbour"] != 1:
                break
        return history

    def compute(self, unit: dict) -> list[dict]:
        """The records of one unit (see `units`), in order."""
        if self.method != "floquet":
            return [self.point(i) for i in unit["indices"]]
        chain = [*reversed(unit["before"])]  # the line's records so far, in walking order
        out: list[dict] = []
        steps = unit["steps"]
        j = 0
        while j < len(steps):
            if steps[j][1] is not None:  # journaled: continued from, not computed again
                chain.append(steps[j][1])
                j += 1
                continue
            m = next((q for q in range(j, len(steps)) if steps[q][1] is not None), len(steps))
            stretch = self._stretch([i for i, _ in steps[j:m]], chain, unit["axis"])
            chain += stretch
            out += stretch
            j = m
        return out

    def _stretch(self, todo: list[int], chain: list, axis: str) -> list[dict]:
        """The records of consecutive points of a line, continued from the line's records before them."""
        out: list[dict] = []
        while todo:
            history = self._history([*reversed(out), *reversed(chain)])
            tried = False
            if history:  # the points the orbits before continue to, compiled
                params = [self.grid.params(i) for i in todo]
                run, tried = continued_run(self.full, params, history, axis, self.settings)
                out += [{"i": i, **blank(self.fields), **fl} for i, fl in zip(todo, run)]
                todo = todo[len(run) :]
                if run and not tried:  # a symmetric orbit ended the run, or a point to fail alone
                    continue
            if todo:
                out.append(self.point(todo.pop(0), history[0] if tried else None))
        return out

    def point(self, i: int, failed_neighbour=None) -> dict:
        """Everything computed at flat point i; never raises (a failure is a status with a reason).
        Floquet: `failed_neighbour` is the orbit continuation did not reach this point from."""
        params = self.grid.params(i)
        rec = {"i": i, **blank(self.fields)}
        if self.method == "floquet":
            jobs = (
                (
                    "fl",
                    self.full,
                    lambda: floquet_point(self.full, params, self.start, self.settings, failed_neighbour),
                ),
            )
        else:
            lyap = self.lyapunov_settings
            jobs = (
                ("sf", self.slow, lambda: slowflow_point(self.slow, params, lyap, self.rh_rtol)),
                ("full", self.full, lambda: full_point(self.full, params, self.start, lyap)),
            )
            if self.method == "strobe":
                jobs += (("full", self.full, lambda: strobe_point(self.full, params, self.start, self.settings)),)
        for prefix, model, job in jobs:
            if model is None:
                continue
            try:
                rec.update(job())
            except Exception as exc:  # a bad point never stops the sweep
                failed(rec, prefix, f"{type(exc).__name__}: {exc}")
        return rec


def run(
    sweep: Sweep,
    out=None,
    *,
    backend=None,
    progress: bool = True,
    replace_stale: bool = False,
    fresh: bool = False,
    command: str | None = None,
    also=None,
) -> xr.Dataset:
    """Compute every point and return the map as an `xarray.Dataset`.

    With `out` (a .nc path) the output is locked for the run, finished points are journaled beside
    it and an earlier run of the same sweep resumes (`fresh` discards it instead, after every
    check, the backend's connection included); the NetCDF file, a CSV and the settings
    (.meta.json) are written at the end, as one set (runtime/fileset.py), with whatever
    `also(ds, files)` adds to it (a diagram's plot).
    `backend`: runtime.backends.Threads (the default, all cores) or runtime.distributed.Dask.
    """
    backend = backend or Threads()
    if out is None:
        with backend.connect():
            return _compute(sweep, {}, None, None, backend, progress, command, also)
    out = output_file(out, ".nc")
    with backend.connect(), OutputLock(out):
        done, fh = open_journal(sweep.describe(), sweep.key, out, replace_stale, sweep.valid_record, fresh)
        try:
            return _compute(sweep, done, fh, out, backend, progress, command, also)
        finally:
            with contextlib.suppress(OSError):  # what could not be written was said where it happened
                fh.close()


def _compute(sweep, done, fh, out, backend, progress, command, also) -> xr.Dataset:
    todo = [i for i in range(sweep.grid.size) if i not in done]
    label = f"map {sweep.system_name} ({sweep.method})"
    if done and progress:
        print(
            f"{label}: resuming, {len(done)} of {sweep.grid.size} points already in {journal_path(out)}",
            file=sys.stderr,
        )
    bar = Progress(sweep.grid.size, len(done), label, progress and bool(todo))
    t0 = time.perf_counter()

    def keep(rec):
        if fh is not None:
            fh.write(json.dumps(rec) + "\n")
            fh.flush()
        done[rec["i"]] = rec
        bar.step()

    try:
        *seeds, (axis, rest) = sweep.phases(todo)
        for q, points in seeds:  # the Floquet map's seed lines, in this process (a small share)
            for unit in sweep.units(points, done, q):
                for rec in sweep.compute(unit):
                    keep(rec)
        for rec in backend.records(sweep, sweep.units(rest, done, axis), progress):
            keep(rec)
    except OSError as exc:
        raise JournalError(
            f"cannot append to {journal_path(out)}: {exc.strerror or exc}; the points finished "
            "before it are kept: free the disk or the folder and run the same command again"
        ) from None
    ref = sweep.reference_model
    meta = {
        **sweep.describe(),
        "key": sweep.key,
        **backend.describe(),
        "points": sweep.grid.size,
        "computed_this_run": len(todo),
        "wall_seconds_this_run": time.perf_counter() - t0,
        "versions": versions(),
        "command": command,
        "kernels": {m.name: m.digest for m in sweep.models.values()},
        "systems_text": "; ".join(f"{role} {m.name} ({m.manifest['description']})" for role, m in sweep.models.items()),
        "parameters": dict(zip(ref.parameter_names, ref.parameter_vector(dict(sweep.grid.fixed)).tolist())),
        "classes": list(FLAGS["c"]),
        "statuses": list(FLAGS["s"]),
        "floquet_classes": list(FLAGS["o"]),
    }
    ds = dataset.to_dataset(sweep, dataset.assemble(sweep, done), meta)
    if out is not None:
        try:
            with FileSet() as files:
                files.add(out, dataset.netcdf(ds))
                files.add(out.with_suffix(".csv"), dataset.csv_rows(dataset.map_rows(ds, sweep)))
                if also is not None:
                    also(ds, files)
                files.record(out.with_suffix(".meta.json"), meta)
        except OSError as exc:
            raise JournalError(
                f"cannot write {exc.filename or out}: {exc.strerror or exc}; all {sweep.grid.size} "
                f"points are kept in {journal_path(out)}: make the folder writable and run the same "
                "command again (nothing is computed again)"
            ) from None
    return ds
