"""`make bench`: chaos-map throughput, on 1 thread and on all, in one process.

Problem (issue 5): PD at Omega = 2 on the paper's grid, Kp 0-100 (51 values) x Kv 0-20 (21 values),
tau = 2000 after a transient of 200, rtol = atol = 1e-8 (the issue's, not the defaults: so the
scipy baseline runs at the same tolerances), the largest exponent per point (full
equations) or fixed points + Routh-Hurwitz + the slow flow's largest exponent (slow flow).

Two ratios, each against a baseline run in this process:
- the generic map (robochaos.chaos_map: grid over any parameters, journal, NetCDF/CSV through
  xarray) against the bare per-point work on the same thread pool (the per-point calls alone, no
  journal, no files): the cost of the generic path (issue 11: no slower than before);
- the full-equation map per point against the scipy baseline of bench_lyapunov.py (one
  four-exponent spectrum by solve_ivp at the same point and tolerances), run here on a shortened
  window and scaled to the full one.
"""

from __future__ import annotations

import argparse
import os
import platform
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
from bench_lyapunov import TOL, TRANSIENT, WINDOW, bench_scipy, numeric_system

import robochaos
from robochaos import MAP_DEFAULTS
from robochaos.runtime import methods

# issue 5's problem: whole windows at rtol = atol = 1e-8, as the scipy baseline runs (Benettin at
# every point: no early stop, no exponent from a settled orbit)
PROBLEM = dict(rtol=TOL, atol=TOL, stop_min_blocks=0, stop_orbit=0)


def timed_map(method: str, threads: int, kp: str, kv: str, folder: Path, **settings) -> tuple[float, object]:
    t0 = time.perf_counter()
    ds = robochaos.chaos_map(
        "pd",
        {"Kp": kp, "Kv": kv},
        method=method,
        threads=threads,
        out=folder / f"{method}_{threads}_{len(settings)}.nc",
        **{**PROBLEM, **settings},
    )
    return time.perf_counter() - t0, ds


def timed_bare(method: str, threads: int, kp: str, kv: str) -> tuple[float, dict]:
    """The same points by the per-point functions on a thread pool: no grid object, journal or files."""
    job = robochaos.sweep("pd", {"Kp": kp, "Kv": kv}, method=method, **PROBLEM)
    settings = job.settings

    def one(i):
        params = job.grid.params(i)
        if method == "full":
            return methods.full_point(job.full, params, "rest", settings)
        return methods.slowflow_point(job.slow, params, settings)

    t0 = time.perf_counter()
    with ThreadPoolExecutor(threads) as pool:
        recs = list(pool.map(one, range(job.grid.size)))
    return time.perf_counter() - t0, recs


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kp", default="0:100:51")
    ap.add_argument("--kv", default="0:20:21")
    ap.add_argument("--scipy-tau", type=float, default=100.0, help="averaging window of the scipy run (scaled)")
    args = ap.parse_args()
    cores = os.cpu_count() or 1
    n = len(robochaos.grid({"Kp": args.kp, "Kv": args.kv}).values("Kp")) * len(
        robochaos.grid({"Kp": args.kp, "Kv": args.kv}).values("Kv")
    )
    print(
        f"chaos map: PD, Omega = 2, {n} points ({args.kp} x {args.kv}), tau {TRANSIENT:g} + {WINDOW:g}, "
        f"rtol = atol = {TOL:g}; {cores} cores, {platform.processor() or platform.machine()}"
    )
    per_point = {}
    with tempfile.TemporaryDirectory() as tmp:
        for method in ("full", "slowflow"):
            t1, d1 = timed_map(method, 1, args.kp, args.kv, Path(tmp))
            tn, dn = timed_map(method, cores, args.kp, args.kv, Path(tmp))
            tb, recs = timed_bare(method, cores, args.kp, args.kv)
            same = all(np.array_equal(d1[k].values, dn[k].values, equal_nan=True) for k in d1.data_vars)
            key = f"{'full' if method == 'full' else 'sf'}_lambda1"
            bare_same = np.array_equal(dn[key].values.ravel(), [r.get(key, np.nan) for r in recs], equal_nan=True)
            per_point[method] = tn / n
            print(
                f"{method:>9} map: 1 thread {t1:7.2f} s ({n / t1:6.1f} points/s); {cores} threads {tn:7.2f} s "
                f"({n / tn:6.1f} points/s); speed-up {t1 / tn:4.2f}x; identical numbers: {same}"
            )
            print(
                f"{'':>9}      generic path / bare per-point work, {cores} threads: {tn:.2f} s / {tb:.2f} s = "
                f"{tn / tb:.3f}x (same exponents: {bare_same})"
            )
            ts, ds = timed_map(
                method,
                cores,
                args.kp,
                args.kv,
                Path(tmp),
                **{k: MAP_DEFAULTS[k] for k in ("stop_min_blocks", "stop_orbit")},
            )
            agree = float((ds[f"{key.split('_')[0]}_class"].values == dn[f"{key.split('_')[0]}_class"].values).mean())
            print(
                f"{'':>9}      stopping when it knows: {ts:.2f} s, whole windows / stopping {tn / ts:.2f}x, "
                f"verdicts agree at {100 * agree:.1f} % of the points"
            )
    print(f"aim for the full-equation map: under 30 s on 2 cores; measured {per_point['full'] * n:.1f} s on {cores}")
    tau, states, rhs = numeric_system(robochaos.load("pd"))
    t_sp, _ = bench_scipy(tau, states, rhs, args.scipy_tau)
    scipy_point = t_sp * (WINDOW + TRANSIENT) / (args.scipy_tau + TRANSIENT)
    print(
        f"scipy baseline: {scipy_point:.1f} s per point (ran {args.scipy_tau:g} tau of averaging, scaled); "
        f"full-equation map per point on {cores} threads: {1e3 * per_point['full']:.1f} ms; "
        f"ratio {scipy_point / per_point['full']:.0f}x"
    )


if __name__ == "__main__":
    main()
