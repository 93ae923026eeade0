"""`make bench`: chaos-map throughput, on 1 thread and on all, in one process.

Problem (issue 5): PD at Omega = 2 on the paper's grid, Kp 0-100 (51 values) x Kv 0-20 (21 values),
tau = 2000 after a transient of 200, rtol = atol = 1e-8, the largest exponent per point (full
equations) or fixed points + Routh-Hurwitz + the slow flow's largest exponent (slow flow).
The scipy ratio compares the seconds per point with the scipy baseline of bench_lyapunov.py (one
four-exponent spectrum by solve_ivp at the same point and tolerances), run here on a shortened
window and scaled to the full one.
"""
from __future__ import annotations

import argparse
import os
import platform
import tempfile
import time
from pathlib import Path

import numpy as np

from bench_lyapunov import TRANSIENT, WINDOW, bench_scipy, numeric_system
from robochaos.runtime import sweep as sw
from robochaos.runtime.model import load_model


def timed_map(method: str, threads: int, kp: str, kv: str, folder: Path) -> tuple[float, dict]:
    job = sw.Sweep(sw.Grid("pd", (2.0,), (0.0,), sw.parse_axis(kp, "kp"), sw.parse_axis(kv, "kv")), method)
    t0 = time.perf_counter()
    res = sw.run(job, folder / f"{method}_{threads}.nc", workers=threads, progress=False)
    return time.perf_counter() - t0, res["data"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kp", default="0:100:51")
    ap.add_argument("--kv", default="0:20:21")
    ap.add_argument("--scipy-tau", type=float, default=100.0, help="averaging window of the scipy run (scaled)")
    args = ap.parse_args()
    cores = os.cpu_count() or 1
    n = len(sw.parse_axis(args.kp, "kp")) * len(sw.parse_axis(args.kv, "kv"))
    print(f"chaos map: PD, Omega = 2, {n} points ({args.kp} x {args.kv}), tau {TRANSIENT:g} + {WINDOW:g}, "
          f"rtol = atol = 1e-8; {cores} cores, {platform.processor() or platform.machine()}")
    per_point = {}
    with tempfile.TemporaryDirectory() as tmp:
        for method in ("full", "slowflow"):
            t1, d1 = timed_map(method, 1, args.kp, args.kv, Path(tmp))
            tn, dn = timed_map(method, cores, args.kp, args.kv, Path(tmp))
            same = all(np.array_equal(d1[k], dn[k], equal_nan=True) for k in d1 if isinstance(d1[k], np.ndarray))
            per_point[method] = tn / n
            print(f"{method:>9} map: 1 thread {t1:7.2f} s ({n / t1:6.1f} points/s); {cores} threads {tn:7.2f} s "
                  f"({n / tn:6.1f} points/s); speed-up {t1 / tn:4.2f}x; identical numbers: {same}")
    print(f"aim for the full-equation map: under 30 s on 2 cores; measured {per_point['full'] * n:.1f} s "
          f"on {cores}")
    tau, states, rhs = numeric_system(load_model("pd"))
    t_sp, _ = bench_scipy(tau, states, rhs, args.scipy_tau)
    scipy_point = t_sp * (WINDOW + TRANSIENT) / (args.scipy_tau + TRANSIENT)
    print(f"scipy baseline: {scipy_point:.1f} s per point (ran {args.scipy_tau:g} tau of averaging, scaled); "
          f"full-equation map per point on {cores} threads: {1e3 * per_point['full']:.1f} ms; "
          f"ratio {scipy_point / per_point['full']:.0f}x")


if __name__ == "__main__":
    main()
