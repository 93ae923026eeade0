"""`make bench`: one-parameter continuation of the PD robot's cascade (issue 28 asks 3x): Kv from 4
to 0.5 at Kp 54, Omega 2, the period-1 branch and the five switched ones (the pitchfork's
asymmetric branch and the period doublings to period 16), at today's defaults against the
stepper as issue 28 found it (`predictor="tangent"`, `parameter_derivative="difference"`,
`corrector="python"`, one branch after another: `threads=1`), today's with the corrector in
Python (single shooting) and today's on one thread, alternated in this process, best of
REPEATS. All find the same events (printed); the threads' branches are one thread's, bit for bit."""

from __future__ import annotations

import platform
import time

import robochaos

FIXED = {"Kp": 54.0, "Omega": 2.0}
RANGE = (4.0, 0.5)
REPEATS = 3
RUNS = {
    "before (tangent predictor, G_p by a second flow, Newton in Python, one thread)": {
        "predictor": "tangent",
        "parameter_derivative": "difference",
        "corrector": "python",
        "threads": 1,
    },
    "today's defaults, Newton in Python, one thread": {"corrector": "python", "threads": 1},
    "today's defaults on one thread (Newton compiled, period-k branches by multiple shooting)": {"threads": 1},
    f"today's defaults (the switched branches at once, on {robochaos.thread_count()} threads)": {},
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
        runs = ", ".join(f"{t:.2f}" for t in times[name])
        print(
            f"  {name}: {min(times[name]):.2f} s (runs {runs}), {points} points, {newton} Newton iterations ({per_k})"
        )
        print("    events: " + ", ".join(f"{e.kind} {e.value:.6f}" for b in branches for e in b.events))
    before, python, one, today = (min(times[name]) for name in RUNS)
    print(
        f"  ratio: {before / today:.2f}x faster (issue 28 asks 3x), {before / one:.2f}x on one thread; the compiled "
        f"corrector {python / one:.2f}x; the branches at once {one / today:.2f}x ({robochaos.thread_count()} cores)"
    )


if __name__ == "__main__":
    main()
