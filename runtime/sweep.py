"""Chaos maps: every point of an (Omega, e, Kp, Kv) grid analysed by the slow flow and/or the full
equations, on all cores, journaled as points finish so that an interrupted sweep resumes.

slowflow, the paper's method (sec. 4-5): the fixed points of the slow flow (eq. 27/28) and the
Routh-Hurwitz verdict (eq. 35) at the one nearest the desired motion (smallest amplitude); where
that verdict is not "asymptotically stable", the largest Lyapunov exponent of the slow flow from
the `small` start decides. full: the largest Lyapunov exponent of the full equations (eq. 8/11)
from rest, and the tracking error on the attractor.

Each point is computed on its own with fixed seeds, so the numbers do not depend on the number of
threads or on the order in which points finish. The compiled integrations release the GIL.
"""
from __future__ import annotations

import csv
import hashlib
import itertools
import json
import math
import os
import platform
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from .. import __version__
from .lyapunov import DEFAULTS, check_settings, lyapunov_spectrum
from .model import load_model, load_slow_flow, SLOW_FLOW_VARIANTS
from .stability import RH_RTOL, fixed_points

AXES = ("Omega", "e", "Kp", "Kv")
METHODS = ("slowflow", "full", "both")
CONTROLLERS = ("pd", "model")
# Map classes, in the paper's marker scheme (Fig. 2, 4): small dots, circles, black dots.
CLASSES = ("stable_routh_hurwitz", "stable_lyapunov", "chaotic", "marginal", "failed")
STATUSES = ("ok", "unbounded", "not_converged", "failed")
_STATUS_OF = {"ok": 0, "nonfinite": 1, "unbounded": 1, "step_too_small": 2, "max_steps": 2}
_CLASS_OF = {"stable": 1, "chaotic": 2, "marginal": 3}

# The paper's map settings (issue 5): tau 2000 after a transient of 200, rtol = atol = 1e-8. A
# step budget per run: a regular point needs at most ~1e6 steps; near the paper variant's singular
# first order (omega2 -> Omega, E_f -> 0) the slow flow's coefficients reach 1e5 and it turns so
# stiff that an unbounded budget would take minutes per point; there the point is "not_converged".
MAP_DEFAULTS = dict(t_end=2200.0, transient=200.0, rtol=1e-8, atol=1e-8, qr_interval=1.0, blocks=10,
                    max_steps=4_000_000)
FP_STARTS = 64        # Newton starts per map point (a single point uses 400: runtime/stability.py)
FP_SEED = 20261213


class SweepError(ValueError):
    """A grid, an output path or a journal that cannot be used; raised before any work starts."""


def parse_axis(text: str, name: str) -> tuple:
    """`start:stop:count` (inclusive, evenly spaced), one number, or comma-separated numbers."""
    what = f"--{name.lower()} {text!r}"
    try:
        if ":" in text:
            parts = text.split(":")
            if len(parts) != 3:
                raise SweepError(f"{what}: a range is start:stop:count (for example 0:100:51), got {len(parts)} "
                                 f"field{'s' if len(parts) != 1 else ''}")
            start, stop, count = float(parts[0]), float(parts[1]), parts[2]
            if not count.strip().lstrip("-").isdigit():
                raise SweepError(f"{what}: the count must be a whole number, got {count!r}")
            count = int(count)
            if count < 1:
                raise SweepError(f"{what}: the count must be at least 1, got {count}")
            if start > stop:
                raise SweepError(f"{what}: start {start:g} is greater than stop {stop:g}")
            if count == 1 and start != stop:
                raise SweepError(f"{what}: one point needs start == stop; give a count of at least 2")
            values = np.linspace(start, stop, count)
        else:
            values = np.array([float(v) for v in text.split(",")])
    except ValueError as exc:
        if isinstance(exc, SweepError):
            raise
        raise SweepError(f"{what}: not a number, a list or a range start:stop:count") from None
    if not np.all(np.isfinite(values)):
        raise SweepError(f"{what}: values must be finite")
    if len(set(values.tolist())) != values.size:
        raise SweepError(f"{what}: values repeat")
    return tuple(float(v) for v in values)


@dataclass(frozen=True)
class Grid:
    controller: str
    Omega: tuple
    e: tuple
    Kp: tuple
    Kv: tuple

    def __post_init__(self):
        if self.controller not in CONTROLLERS:
            raise SweepError(f"unknown controller {self.controller!r}; allowed: {', '.join(CONTROLLERS)}")
        for axis in AXES:
            if not getattr(self, axis):
                raise SweepError(f"the {axis} axis is empty")
        if self.controller == "pd" and self.e != (0.0,):
            raise SweepError(f"e is the model mismatch of model-based control; PD has none (got e = {self.e})")
        bad = [v for v in self.Omega if not v > 0]
        if bad:
            raise SweepError(f"Omega must be > 0 (the time scale tau = Omega t), got {bad[0]:g}")
        bad = [v for v in self.e if not v > -1]
        if bad:
            raise SweepError(f"e must be > -1 (estimated masses cannot be negative), got {bad[0]:g}")
        for gain in ("Kp", "Kv"):
            bad = [v for v in getattr(self, gain) if v < 0]
            if bad:
                raise SweepError(f"{gain} must be >= 0 (the paper's maps: Kp 0-100, Kv 0-20), got {bad[0]:g}")

    @property
    def shape(self) -> tuple:
        return tuple(len(getattr(self, a)) for a in AXES)

    @property
    def size(self) -> int:
        return math.prod(self.shape)

    def params(self, i: int) -> dict:
        """The parameters of flat point i (C order over AXES)."""
        idx = np.unravel_index(i, self.shape)
        p = {a: getattr(self, a)[k] for a, k in zip(AXES, idx)}
        if self.controller == "pd":
            p.pop("e")
        return p


def _fields(slow, full) -> list[tuple]:
    """(name, kind, description) of every per-point result: kind f (float), i (int), c (class), s (status)."""
    out = []
    if slow is not None:
        fp = [(f"sf_fp_{n}", "f", f"slow-flow fixed point nearest the desired motion: {n}") for n in slow.state_labels]
        out += [("sf_class", "c", "slow-flow verdict (the paper's method)"),
                ("sf_status", "s", "slow-flow outcome"),
                ("sf_omega1", "f", "natural frequency omega1 of the slow flow's linear part (per unit tau; 1 = Omega)"),
                ("sf_omega2", "f", "natural frequency omega2 (the paper variant is singular at omega2 = 1)"),
                ("sf_n_fixed", "i", "fixed points found"),
                ("sf_n_stable", "i", "of them asymptotically stable (Routh-Hurwitz)"), *fp,
                ("sf_fp_residual", "f", "max |rhs| at that fixed point"),
                *[(f"sf_a{k}", "f", f"characteristic polynomial coefficient a{k} (eq. 30-31)") for k in range(4, -1, -1)],
                ("sf_h1", "f", "h1 = min a_i (eq. 35)"), ("sf_h2", "f", "h2 = a2 a3 - a4 a1 (eq. 35)"),
                ("sf_h3", "f", "h3 = a1 a2 a3 - a4 a1^2 - a3^2 a0 (eq. 35)"),
                ("sf_lambda1", "f", "largest Lyapunov exponent of the slow flow (per unit tau; NaN where RH decided)"),
                ("sf_stderr", "f", "its standard error over blocks"),
                ("sf_last_block", "f", "its estimate over the last block")]
    if full is not None:
        out += [("full_class", "c", "full-equation verdict"),
                ("full_status", "s", "full-equation outcome"),
                ("full_lambda1", "f", "largest Lyapunov exponent of the full equations (per unit tau)"),
                ("full_stderr", "f", "its standard error over blocks"),
                ("full_last_block", "f", "its estimate over the last block"),
                *[(f"full_track_{n}", "f", f"largest |{n}_d - {n}| after the transient (rad)") for n in full.error_names]]
    return out


def _blank(fields) -> dict:
    return {name: (math.nan if kind == "f" else 0) for name, kind, _ in fields}


def _failed(rec: dict, prefix: str, reason: str) -> dict:
    rec[f"{prefix}_class"] = CLASSES.index("failed")
    rec[f"{prefix}_status"] = STATUSES.index("failed")
    rec[f"{prefix}_reason"] = reason
    return rec


def _lyapunov_into(rec: dict, prefix: str, model, params, start, settings):
    res = lyapunov_spectrum(model, params, start, exponents=1, **settings)
    rec[f"{prefix}_status"] = _STATUS_OF[res.status]
    rec[f"{prefix}_reason"] = "" if res.status == "ok" else res.message
    rec[f"{prefix}_class"] = _CLASS_OF.get(res.verdict, CLASSES.index("failed"))
    rec[f"{prefix}_lambda1"], rec[f"{prefix}_stderr"] = res.exponents[0], res.stderr[0]
    rec[f"{prefix}_last_block"] = res.largest_last_block
    return res


def slowflow_point(slow, params, settings, rh_rtol, fps=None) -> dict:
    """The paper's decision at one point: Routh-Hurwitz at the smallest fixed point, else the slow
    flow's largest Lyapunov exponent (a record of sf_* fields). `fps`: fixed points already found
    (default: FP_STARTS seeded Newton starts)."""
    c = slow.constants(params)
    rec = {f"sf_{n}": v for n, v in zip(slow.manifest["constants"], c) if n in ("omega1", "omega2")}
    if not np.all(np.isfinite(c)):
        bad = [n for n, v in zip(slow.manifest["constants"], c) if not math.isfinite(v)]
        return _failed(rec, "sf", f"slow-flow coefficients not finite ({', '.join(bad[:3])}"
                                  f"{', ...' if len(bad) > 3 else ''}): a zero or double natural frequency")
    if fps is None:
        fps = fixed_points(slow, params, starts=FP_STARTS, seed=FP_SEED, rtol=rh_rtol)
    rec["sf_n_fixed"] = len(fps)
    rec["sf_n_stable"] = sum(f.routh_hurwitz.verdict == "asymptotically stable" for f in fps)
    if fps:
        f = fps[0]   # sorted by amplitude: the response nearest the desired motion
        rh = f.routh_hurwitz
        rec.update({f"sf_fp_{n}": v for n, v in zip(slow.state_labels, f.state)})
        rec["sf_fp_residual"] = f.residual
        rec.update({f"sf_a{k}": v for k, v in zip(range(len(rh.a) - 1, -1, -1), rh.a)})
        rec.update(sf_h1=rh.h1, sf_h2=rh.h2, sf_h3=rh.h3)
        if rh.verdict == "asymptotically stable":
            rec.update(sf_class=CLASSES.index("stable_routh_hurwitz"), sf_status=0, sf_reason="")
            return rec
    _lyapunov_into(rec, "sf", slow, params, "small", settings)
    return rec


def _full_point(full, params, settings) -> dict:
    rec = {}
    res = _lyapunov_into(rec, "full", full, params, "rest", settings)
    rec.update({f"full_track_{n}": v for n, v in res.tracking_error.items()} if res.status == "ok" else {})
    return rec


@dataclass
class Sweep:
    """A grid, the method and its settings: what a sweep computes, and the key its journal carries."""
    grid: Grid
    method: str = "both"
    variant: str = "paper"
    settings: dict = None
    rh_rtol: float = RH_RTOL

    def __post_init__(self):
        if self.method not in METHODS:
            raise SweepError(f"unknown method {self.method!r}; allowed: {', '.join(METHODS)}")
        if self.variant not in SLOW_FLOW_VARIANTS:
            raise SweepError(f"unknown slow-flow variant {self.variant!r}; allowed: {', '.join(SLOW_FLOW_VARIANTS)}")
        unknown = sorted(set(self.settings or {}) - set(MAP_DEFAULTS))
        if unknown:
            raise SweepError(f"unknown setting {', '.join(unknown)}; allowed: {', '.join(MAP_DEFAULTS)}")
        self.settings = {**MAP_DEFAULTS, **(self.settings or {})}
        if not self.rh_rtol >= 0:
            raise SweepError(f"the Routh-Hurwitz tolerance must be >= 0, got {self.rh_rtol}")
        self.full = load_model(self.grid.controller) if self.method in ("full", "both") else None
        self.slow = load_slow_flow(self.grid.controller, self.variant) if self.method in ("slowflow", "both") else None
        self.fields = _fields(self.slow, self.full)
        check_settings({**DEFAULTS, **self.settings, "exponents": 1}, 4)   # before any work starts

    def describe(self) -> dict:
        kernels = {m.directory.name: hashlib.sha256((m.directory / "kernels.pxi").read_bytes()).hexdigest()[:16]
                   for m in (self.full, self.slow) if m is not None}   # what was computed, not how it was built
        return {"grid": asdict(self.grid), "method": self.method, "variant": self.variant,
                "settings": self.settings, "rh_rtol": self.rh_rtol, "fp_starts": FP_STARTS, "fp_seed": FP_SEED,
                "kernels": kernels}

    @classmethod
    def from_description(cls, d: dict) -> "Sweep":
        """The sweep that describe() described (on a Dask worker: its kernels from its own cache)."""
        g = d["grid"]
        grid = Grid(g["controller"], *(tuple(g[a]) for a in AXES))
        return cls(grid, d["method"], d["variant"], dict(d["settings"]), d["rh_rtol"])

    @property
    def key(self) -> str:
        return hashlib.sha256(json.dumps(self.describe(), sort_keys=True).encode()).hexdigest()

    def point(self, i: int) -> dict:
        """Everything computed at flat point i; never raises (a failure is a status with a reason)."""
        params = self.grid.params(i)
        rec = {"i": i, **_blank(self.fields)}
        for prefix, model, job in (("sf", self.slow, lambda: slowflow_point(self.slow, params, self.settings, self.rh_rtol)),
                                   ("full", self.full, lambda: _full_point(self.full, params, self.settings))):
            if model is None:
                continue
            try:
                rec.update(job())
            except Exception as exc:   # a bad point never stops the sweep
                _failed(rec, prefix, f"{type(exc).__name__}: {exc}")
        return rec


def journal_path(out: Path) -> Path:
    return out.with_name(out.name + ".journal")


def _open_journal(sweep: Sweep, out: Path, replace_stale: bool) -> tuple[dict, object]:
    """Finished points from an earlier run of the same sweep, and the journal opened for appending.

    A journal of a different sweep is refused, or, with replace_stale (the figures job, which owns
    its folder), renamed to *.journal.stale and started afresh.
    """
    path = journal_path(out)
    header = json.loads(json.dumps({"robochaos_map_journal": 1, "key": sweep.key, **sweep.describe()}))
    done = {}
    if path.exists():
        lines = path.read_text().splitlines()
        try:
            old = json.loads(lines[0])
        except (IndexError, json.JSONDecodeError):
            raise SweepError(f"{path} is not a robochaos map journal; delete it or choose another --out") from None
        if old.get("key") != sweep.key:
            diff = [k for k in ("grid", "method", "variant", "settings", "rh_rtol", "kernels") if old.get(k) != header[k]]
            if not replace_stale:
                raise SweepError(f"{path} holds a different sweep (its {', '.join(diff) or 'version'} differ); "
                                 f"delete it, or choose another --out, to start this one")
            print(f"{path}: an earlier sweep with other {', '.join(diff) or 'versions'}; kept as "
                  f"{path.name}.stale, starting afresh", file=sys.stderr)
            os.replace(path, path.with_name(path.name + ".stale"))
            return _open_journal(sweep, out, False)
        for line in lines[1:]:
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                continue   # the last line of a killed run may be cut short
            done[rec["i"]] = rec
        # rewrite without a torn last line, so that appends start on a fresh line
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text("\n".join([lines[0]] + [json.dumps(done[i]) for i in sorted(done)]) + "\n")
        os.replace(tmp, path)
        fh = open(path, "a")
    else:
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            fh = open(path, "w")
        except OSError as exc:
            raise SweepError(f"cannot write the output {out}: {exc.strerror or exc}") from None
        fh.write(json.dumps(header) + "\n")
        fh.flush()
    return done, fh


class Progress:
    """One line on stderr: points done, rate and time left, refreshed at most every half second."""

    def __init__(self, total: int, done: int, label: str, enabled: bool = True):
        self.total, self.start_done, self.done, self.label = total, done, done, label
        self.enabled, self.t0, self.last = enabled, time.perf_counter(), 0.0
        self.tty = sys.stderr.isatty()

    def step(self, force=False):
        self.done += 1
        now = time.perf_counter()
        if not self.enabled or (not force and now - self.last < (0.5 if self.tty else 10.0) and self.done < self.total):
            return
        self.last = now
        rate = (self.done - self.start_done) / max(now - self.t0, 1e-9)
        left = (self.total - self.done) / rate if rate > 0 else math.inf
        msg = (f"{self.label}: {self.done}/{self.total} points ({100 * self.done / self.total:.0f}%), "
               f"{rate:.1f} points/s, about {_duration(left)} left")
        print(("\r" + msg + "\033[K") if self.tty else msg, end="" if self.tty else "\n", file=sys.stderr, flush=True)
        if self.tty and self.done == self.total:
            print(file=sys.stderr)


def _duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "?"
    return f"{seconds:.0f} s" if seconds < 120 else f"{seconds / 60:.1f} min"


def local_records(sweep: Sweep, todo: list[int], workers: int):
    """Finished records, as they finish, from a thread pool (the kernels release the GIL)."""
    pool = ThreadPoolExecutor(workers)
    try:
        queue = iter(todo)
        pending = {pool.submit(sweep.point, i) for i in itertools.islice(queue, 2 * workers)}
        while pending:   # 2 points per thread in flight, so an interrupt loses few
            finished, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in finished:
                yield fut.result()
                nxt = next(queue, None)
                if nxt is not None:
                    pending.add(pool.submit(sweep.point, nxt))
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def run(sweep: Sweep, out, *, workers: int | None = None, progress: bool = True, replace_stale=False,
        scheduler: str | None = None) -> dict:
    """Compute every point not already in the journal, then write out (.nc), .csv and .meta.json.

    `scheduler` (tcp://HOST:PORT or local:N) sends the points to Dask (runtime/distributed.py);
    without it they run on `workers` threads here.
    """
    out = Path(out)
    if out.suffix != ".nc":
        raise SweepError(f"the output must be a NetCDF file ending in .nc, got {out}")
    workers = workers or os.cpu_count() or 1
    if not (isinstance(workers, int) and workers >= 1):
        raise SweepError(f"the number of threads must be a positive integer, got {workers!r}")
    if scheduler is not None:
        from . import distributed
        distributed.check_address(scheduler)
    done, fh = _open_journal(sweep, out, replace_stale)
    todo = [i for i in range(sweep.grid.size) if i not in done]
    label = f"map {sweep.grid.controller} ({sweep.method})"
    if done and progress:
        print(f"{label}: resuming, {len(done)} of {sweep.grid.size} points already in {journal_path(out)}",
              file=sys.stderr)
    bar = Progress(sweep.grid.size, len(done), label, progress and bool(todo))
    t0 = time.perf_counter()
    try:
        if scheduler is None:
            records, backend = local_records(sweep, todo, workers), {"backend": "threads", "threads": workers}
        else:
            records, backend = distributed.records(sweep, todo, scheduler, progress), {"backend": "dask",
                                                                                       "scheduler": scheduler}
        for rec in records:
            fh.write(json.dumps(rec) + "\n")
            fh.flush()
            done[rec["i"]] = rec
            bar.step()
    finally:
        fh.close()
    elapsed = time.perf_counter() - t0
    data = assemble(sweep, done)
    meta = {**sweep.describe(), "key": sweep.key, **backend, "points": sweep.grid.size,
            "computed_this_run": len(todo), "wall_seconds_this_run": elapsed, "versions": versions(),
            "classes": list(CLASSES), "statuses": list(STATUSES)}
    write_netcdf(out, sweep, data, meta)
    write_csv(out.with_suffix(".csv"), sweep, data)
    out.with_suffix(".meta.json").write_text(json.dumps(meta, indent=1) + "\n")
    return {"data": data, "meta": meta}


def versions() -> dict:
    import scipy

    return {"robochaos": __version__, "python": platform.python_version(), "numpy": np.__version__,
            "scipy": scipy.__version__}


def assemble(sweep: Sweep, done: dict) -> dict:
    """Per-field arrays of the grid's shape, and the reasons as an index into a list per method."""
    shape = sweep.grid.shape
    data = {}
    for name, kind, _ in sweep.fields:
        arr = np.array([done[i][name] for i in range(sweep.grid.size)], dtype=float if kind == "f" else np.int32)
        data[name] = arr.reshape(shape)
    for prefix in ("sf", "full"):
        if f"{prefix}_class" in data:
            texts = [done[i].get(f"{prefix}_reason", "") for i in range(sweep.grid.size)]
            table = sorted(set(texts))
            data[f"{prefix}_reason"] = np.array([table.index(t) for t in texts], dtype=np.int32).reshape(shape)
            data[f"{prefix}_reasons"] = table
    return data


def write_netcdf(out: Path, sweep: Sweep, data: dict, meta: dict):
    """NetCDF-3 (64-bit offset) via scipy, CF-style flags; xarray opens it with engine="scipy"."""
    from scipy.io import netcdf_file

    tmp = out.with_name(out.name + ".tmp")
    with netcdf_file(tmp, "w", version=2) as nc:
        nc.title = f"robochaos chaos map: {sweep.grid.controller}, method {sweep.method}"
        nc.source = "robochaos map (runtime/sweep.py); Reddy and Ghosal, 2R robot chaos maps (Fig. 2, 4)"
        nc.Conventions = "CF-1.8"
        for k in ("method", "variant", "key"):
            setattr(nc, k, str(meta[k]))
        nc.controller = sweep.grid.controller
        nc.settings = json.dumps(meta["settings"])
        nc.versions = json.dumps(meta["versions"])
        nc.kernels = json.dumps(meta["kernels"])
        nc.rh_rtol = sweep.rh_rtol
        nc.fixed_point_starts = FP_STARTS
        for axis in AXES:
            nc.createDimension(axis, len(getattr(sweep.grid, axis)))
            v = nc.createVariable(axis, "d", (axis,))
            v[:] = getattr(sweep.grid, axis)
            v.long_name = {"Omega": "frequency of the desired trajectory (rad/s)", "e": "model mismatch",
                           "Kp": "proportional gain", "Kv": "derivative gain"}[axis]
        if sweep.grid.controller == "pd":
            nc.variables["e"].comment = "PD uses no model: e is fixed at 0 and means nothing"
        for name, kind, desc in sweep.fields:
            v = nc.createVariable(name, "d" if kind == "f" else "i", AXES)
            v[:] = data[name]
            v.long_name = desc
            if kind in "cs":
                names = CLASSES if kind == "c" else STATUSES
                v.flag_values = np.arange(len(names), dtype=np.int32)
                v.flag_meanings = " ".join(names)
        for prefix in ("sf", "full"):
            if f"{prefix}_reason" in data:
                v = nc.createVariable(f"{prefix}_reason", "i", AXES)
                v[:] = data[f"{prefix}_reason"]
                v.long_name = "why the point failed: index into the attribute `reasons` (0 = none)"
                v.reasons = json.dumps(data[f"{prefix}_reasons"])
    os.replace(tmp, out)


def write_csv(path: Path, sweep: Sweep, data: dict):
    """One row per point: the coordinates, every field (classes and statuses by name) and the reasons."""
    cols = [*AXES] + [n for n, _, _ in sweep.fields]
    reasons = [p for p in ("sf", "full") if f"{p}_reason" in data]
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(cols + [f"{p}_reason" for p in reasons])
        kinds = {n: k for n, k, _ in sweep.fields}
        for i in range(sweep.grid.size):
            idx = np.unravel_index(i, sweep.grid.shape)
            row = [getattr(sweep.grid, a)[k] for a, k in zip(AXES, idx)]
            for n in cols[len(AXES):]:
                v = data[n][idx]
                row.append(CLASSES[v] if kinds[n] == "c" else STATUSES[v] if kinds[n] == "s" else
                           int(v) if kinds[n] == "i" else repr(float(v)))
            row += [data[f"{p}_reasons"][data[f"{p}_reason"][idx]] for p in reasons]
            w.writerow(row)
    os.replace(tmp, path)
