"""`make bench`: one shooting solve of the PD robot's period-1 orbit (issue 12: within 50 ms), and
its cost against the baseline a map pays at the same point, one largest Lyapunov exponent at the
defaults, run in this process; and the 51 x 21 Floquet map (`map --method floquet`) against the
full-equation Lyapunov map of the same grid (issue 12 asks for 5x), on all cores: at the map
defaults (the early stop, and the exponent from the orbit's multipliers where a run has settled on
a stable period-1 orbit: there the Lyapunov map does what the Floquet map does), with Benettin at
every point, and over whole windows; each map the median of MAP_REPEATS runs.

The solve: 40 forcing periods of transient from rest, then damped Newton with the monodromy matrix
from the compiled variational equations, the multipliers, the symmetry check and the harmonics
(everything `robochaos orbit` reports)."""

from __future__ import annotations

import platform
import statistics
import time

import robochaos

POINT = {"Kp": 54.0, "Kv": 4.0, "Omega": 2.0}
MAP_REPEATS = 3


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
    print(
        f"  baseline, the largest Lyapunov exponent at the point by Benettin's method, stopping after 3 of 10 "
        f"blocks as a map does (median of 3): {lyap * 1e3:.0f} ms"
    )
    print(f"  ratio: the orbit and its multipliers cost {shoot / lyap:.3f} of the exponent")
    grid = {"Kp": "0:100:51", "Kv": "0:20:21"}
    for method in ("floquet", "full"):  # the first map in a process imports xarray (and Dask): not timed
        robochaos.chaos_map("pd", {"Kp": [54.0], "Kv": [4.0]}, {"Omega": 2.0}, method=method)
    runs = (
        ("the Floquet map", dict(method="floquet")),
        ("the Lyapunov map at the map defaults", dict(method="full")),
        ("the Lyapunov map, Benettin at every point (stop_orbit 0)", dict(method="full", stop_orbit=0)),
        ("the Lyapunov map over whole windows", dict(method="full", stop_min_blocks=0, stop_orbit=0)),
    )
    timed = {
        name: best_of(lambda kw=kw: robochaos.chaos_map("pd", grid, {"Omega": 2.0}, **kw), MAP_REPEATS)
        for name, kw in runs
    }
    base = timed[runs[0][0]]
    print(f"PD 51 x 21 map at Omega = 2, all cores (median of {MAP_REPEATS}):")
    for name, _ in runs:
        print(f"  {name}: {timed[name]:.2f} s ({timed[name] / base:.1f}x the Floquet map)")


if __name__ == "__main__":
    main()
