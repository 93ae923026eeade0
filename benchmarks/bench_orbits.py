"""`make bench`: one shooting solve of the PD robot's period-1 orbit (issue 12: within 50 ms), and
its cost against the baseline a map pays at the same point, one largest Lyapunov exponent at the
defaults, run in this process.

The solve: 40 forcing periods of transient from rest, then damped Newton with the monodromy matrix
from the compiled variational equations, the multipliers, the symmetry check and the harmonics
(everything `robochaos orbit` reports)."""
from __future__ import annotations

import platform
import statistics
import time

import robochaos

POINT = {"Kp": 54.0, "Kv": 4.0, "Omega": 2.0}


def best_of(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    model = robochaos.load("pd")
    orb = robochaos.orbit(model, POINT)
    assert orb.ok, orb.message
    shoot = best_of(lambda: robochaos.orbit(model, POINT), 20)
    lyap = best_of(lambda: robochaos.lyapunov(model, POINT, exponents=1, stop_min_blocks=3), 3)
    print(f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}")
    print(f"PD period-1 orbit at {POINT}: {orb.iterations} Newton iterations, residual {orb.residual:.1e}")
    print(f"  shooting solve (median of 20): {shoot * 1e3:.1f} ms  (issue 12's bound: 50 ms)")
    print(f"  baseline, the map's largest Lyapunov exponent at the point (median of 3): {lyap * 1e3:.0f} ms")
    print(f"  ratio: the orbit and its multipliers cost {shoot / lyap:.3f} of the exponent")


if __name__ == "__main__":
    main()
