"""Derive and compile the systems the test suite loads into the normal caches, one process per core.

conftest.py starts it beside a whole-suite run: on a fresh machine most of the first run is
compiling kernel modules one at a time as tests first ask for them; here they are built in
parallel ahead of the tests, and a test that asks for a module being built waits on the cache's
lock (runtime/build.py, derive/pipeline.py) instead of building it again. A system that fails to
load is left for the test that loads it to report. SIGTERM stops it after the modules in progress.
"""

from __future__ import annotations

import os
import signal
import sys
from concurrent.futures import ProcessPoolExecutor, wait
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SYSTEMS = Path(__file__).with_name("systems")
# in about the order the suite first needs them (test files run alphabetically)
JOBS = [
    ("system", "pd"),
    ("system", "model"),
    ("slow", ("pd", "paper")),
    ("slow", ("pd", "consistent")),
    ("slow", ("model", "paper")),
    ("slow", ("model", "consistent")),
    ("system", ROOT / "examples" / "lorenz.py"),
    ("system", SYSTEMS / "chatty.py"),
    ("slow", (ROOT / "examples" / "chain3.py", None)),
    ("system", ROOT / "examples" / "chain3.py"),
    ("system", ROOT / "examples" / "duffing.py"),
    ("slow", (ROOT / "examples" / "duffing.py", None)),
    ("system", ROOT / "examples" / "robot3r.py"),
    ("slow", (ROOT / "examples" / "robot3r.py", None)),
    ("system", ROOT / "examples" / "rossler_hyper.py"),
    *[("system", SYSTEMS / f"{n}.py") for n in ("blowup", "settles", "stiff", "kink", "ramp", "subharmonic")],
    *[("system", SYSTEMS / f"{n}.py") for n in ("pendulum", "brusselator")],
    ("slow", ("pd", "printed")),
    ("slow", ("model", "printed")),
]


def build(job):
    import robochaos

    kind, what = job
    try:
        model = robochaos.load(what) if kind == "system" else robochaos.load_slow_flow(*what)
        model.kernels.info()  # compiled (and loaded once, which checks it)
    except Exception:  # reported by the test that loads it
        pass


def main():
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(True))
    with ProcessPoolExecutor(os.cpu_count() or 1) as pool:
        pending = {pool.submit(build, job) for job in JOBS}
        while pending and not stop:
            _, pending = wait(pending, timeout=0.5)
        pool.shutdown(wait=True, cancel_futures=True)


if __name__ == "__main__":
    sys.exit(main())
