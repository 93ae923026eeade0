"""`make bench`: one-parameter continuation of the PD robot's cascade (issue 28 asks 3x): Kv from 4
to 0.5 at Kp 54, Omega 2, the period-1 branch and the five switched ones (the pitchfork's
asymmetric branch and the period doublings to period 16), at today's defaults against the
stepper as issue 28 found it (`predictor="tangent"`, `parameter_derivative="difference"`,
`corrector="python"`), and today's with the corrector in Python (single shooting), alternated in
this process, best of REPEATS. All find the same events (printed)."""

from __future__ import annotations

import platform
import time

import robochaos

FIXED = {"Kp": 54.0, "Omega": 2.0}
RANGE = (4.0, 0.5)
REPEATS = 3
RUNS = {
    "before (tangent predictor, G_p by a second flow, Newton in Python)": {
        "predictor": "tangent",
        "parameter_derivative": "difference",
        "corrector": "python",
    },
    "today's defaults, Newton in Python": {"corrector": "python"},
    "today's defaults (Newton compiled, period-k branches by multiple shooting)": {},
}


def main():
    model = robochaos.load("pd")
    print(f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}")
    robochaos.continuation(model, "Kv", (4.0, 3.9), FIXED)  # the kernels loaded before any timing
    times: dict = {name: [] for name in RUNS}
    found = {}
    for _ in range(REPEATS):
        for name, settings in RUNS.items():
            t0 = time.perf_counter()
            branches = robochaos.continuation(model, "Kv", RANGE, FIXED, max_branches=6, **settings)
            times[name].append(time.perf_counter() - t0)
            found[name] = branches
    print(f"PD cascade, Kv {RANGE[0]:g} to {RANGE[1]:g} at {FIXED}, six branches (best of {REPEATS}):")
    for name, branches in found.items():
        points = sum(len(b.values) for b in branches)
        newton = sum(sum(b.iterations) for b in branches)
        per_k = ", ".join(f"k{b.period_multiple} {len(b.values)}/{sum(b.iterations)}" for b in branches)
        print(f"  {name}: {min(times[name]):.2f} s, {points} points, {newton} Newton iterations ({per_k})")
        print("    events: " + ", ".join(f"{e.kind} {e.value:.6f}" for b in branches for e in b.events))
    before, python, today = (min(times[name]) for name in RUNS)
    print(f"  ratio: {before / today:.2f}x faster (issue 28 asks 3x); the compiled corrector {python / today:.2f}x")


if __name__ == "__main__":
    main()
