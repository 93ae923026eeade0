"""`make bench`: serial arms (issue 30), in this process, one thread.

- The paper's 2R built from its DH table (arm_system, PD with the feed-forward, mass-matrix form:
  the kernels solve M q'' = f at every evaluation; and with `solve="symbolic"`, M solved once in
  sympy) against the built-in `pd` model (its accelerations in closed form), the same orbit and
  window: Kp 54, Kv 4 (a stable orbit) and Kv 1 (chaotic), Omega 2, t 100 to 1100 s against tau
  200 to 2200, a chaotic window continued for 10000 s against tau 20000 (issue 30 asks within
  1.2x).
- The PUMA 560 (examples/puma560.py, 12 states) against that 2R arm, a spectrum over the same
  window in seconds, 100 to 1100 (issue 30 asks within 20x).
The first compile of each is not timed (the PUMA's: about 8 s of derivation and 22-34 s of
compile at -O3, its kernels being large, on 2 cores); each spectrum is the best of five, the
runs of each comparison alternated."""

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


def dh2r(solve="numeric"):
    m1, m2, l1, l2, r1, r2, I1, I2 = sp.symbols("m1 m2 l1 l2 r1 r2 I1 I2", positive=True)
    table = {m1: 20.15, m2: 8.25, l1: 0.5, l2: 0.7, r1: 0.18, r2: 0.26, I1: 6.3, I2: 1.64}
    arm = SerialArm(
        [
            Link(a=l1, mass=m1, com=(r1 - l1, 0, 0), inertia=(0, 0, I1, 0, 0, 0)),
            Link(a=l2, mass=m2, com=(r2 - l2, 0, 0), inertia=(0, 0, I2, 0, 0, 0)),
        ]
    )
    parameters = [Parameter(s, v) for s, v in table.items()]
    return arm_system(arm, f"bench_dh2r_{solve}", parameters, feedforward=True, solve=solve)


def best(*runs, times=5) -> list[float]:
    """The best of `times` of each run, the runs alternated (this machine's speed drifts by a
    third within a minute: a ratio of two runs timed minutes apart says more of the drift)."""
    out: list[list[float]] = [[] for _ in runs]
    for _ in range(times):
        for run, spent in zip(runs, out):
            t0 = time.perf_counter()
            run()
            spent.append(time.perf_counter() - t0)
    return [min(spent) for spent in out]


def main():
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, python {platform.python_version()}"
    )
    arm, symbolic = robochaos.load(dh2r()), robochaos.load(dh2r("symbolic"))
    pd = robochaos.load("pd")
    puma = robochaos.load(str(ROOT / "examples" / "puma560.py"))
    for model in (arm, symbolic, pd, puma):
        model.kernels.info()  # compiled (or found in the cache) before any timing
    window = {"t_end": 1100.0, "transient": 100.0, "settle_time": 10000.0}  # in s: the pd model's tau = 2 t
    for kv in (4.0, 1.0):
        gains = {"Kp1": 54.0, "Kp2": 54.0, "Kv1": kv, "Kv2": kv}
        t_pd, t_arm, t_sym = best(
            lambda: robochaos.lyapunov(pd, {"Kp": 54.0, "Kv": kv, "Omega": 2.0}),
            lambda: robochaos.lyapunov(arm, gains, **window),
            lambda: robochaos.lyapunov(symbolic, gains, **window),
        )
        print(
            f"Kv {kv:g}: built-in pd {t_pd:.3f} s; 2R from its DH table, mass-matrix form {t_arm:.3f} s, "
            f"solved in sympy {t_sym:.3f} s"
        )
        print(f"  ratios {t_arm / t_pd:.2f} and {t_sym / t_pd:.2f} (issue 30 asks within 1.2)")
    gains = {"Kp1": 54.0, "Kp2": 54.0, "Kv1": 4.0, "Kv2": 4.0}
    t_arm, t_puma = best(lambda: robochaos.lyapunov(arm, gains, **window), lambda: robochaos.lyapunov(puma, **window))
    print(f"PUMA 560, 12 states, all 12 exponents: {t_puma:.3f} s; the DH 2R at Kv 4 beside it {t_arm:.3f} s")
    print(f"  ratio (both on a stable orbit) {t_puma / t_arm:.1f} (issue 30 asks within 20)")


if __name__ == "__main__":
    main()
