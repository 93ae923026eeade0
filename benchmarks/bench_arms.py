"""`make bench`: serial arms (issue 30), in this process, one thread.

- The paper's 2R built from its DH table (arm_system, PD with the feed-forward, mass-matrix form:
  the kernels solve M q'' = f at every evaluation) against the built-in `pd` model (its
  accelerations in closed form), the same orbit and window: Kp 54, Kv 4, Omega 2, t 100 to 1100 s
  against tau 200 to 2200 (issue 30 asks within 1.2x).
- The PUMA 560 (examples/puma560.py, 12 states) against that 2R arm, a spectrum over the same
  window in seconds, 100 to 1100 (issue 30 asks within 20x).
The first compile of each is not timed (the PUMA's: about 25 s of derivation and 70 s of compile
on 2 cores); each spectrum is the best of three."""

from __future__ import annotations

import os
import platform
import time
from pathlib import Path

import sympy as sp

import robochaos
from robochaos.derive.arms import Link, SerialArm, arm_system
from robochaos.derive.system import Parameter

ROOT = Path(__file__).resolve().parents[1]


def dh2r():
    m1, m2, l1, l2, r1, r2, I1, I2 = sp.symbols("m1 m2 l1 l2 r1 r2 I1 I2", positive=True)
    table = {m1: 20.15, m2: 8.25, l1: 0.5, l2: 0.7, r1: 0.18, r2: 0.26, I1: 6.3, I2: 1.64}
    arm = SerialArm(
        [
            Link(a=l1, mass=m1, com=(r1 - l1, 0, 0), inertia=(0, 0, I1, 0, 0, 0)),
            Link(a=l2, mass=m2, com=(r2 - l2, 0, 0), inertia=(0, 0, I2, 0, 0, 0)),
        ]
    )
    return arm_system(arm, "bench_dh2r", [Parameter(s, v) for s, v in table.items()], feedforward=True)


def best(run, times=3) -> float:
    out = []
    for _ in range(times):
        t0 = time.perf_counter()
        run()
        out.append(time.perf_counter() - t0)
    return min(out)


def main():
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, python {platform.python_version()}"
    )
    gains = {"Kp1": 54.0, "Kp2": 54.0, "Kv1": 4.0, "Kv2": 4.0}
    arm = robochaos.load(dh2r())
    pd = robochaos.load("pd")
    puma = robochaos.load(str(ROOT / "examples" / "puma560.py"))
    for model in (arm, pd, puma):
        model.kernels.info()  # compiled (or found in the cache) before any timing
    t_arm = best(lambda: robochaos.lyapunov(arm, gains, t_end=1100.0, transient=100.0))
    t_pd = best(lambda: robochaos.lyapunov(pd, {"Kp": 54.0, "Kv": 4.0, "Omega": 2.0}))
    print(f"2R from its DH table, mass-matrix form: {t_arm:.3f} s; built-in pd: {t_pd:.3f} s")
    print(f"  ratio {t_arm / t_pd:.2f} (issue 30 asks within 1.2)")
    t_puma = best(lambda: robochaos.lyapunov(puma, t_end=1100.0, transient=100.0))
    print(f"PUMA 560, 12 states, all 12 exponents: {t_puma:.3f} s")
    print(f"  ratio to the DH 2R's {t_puma / t_arm:.1f} (issue 30 asks within 20)")


if __name__ == "__main__":
    main()
