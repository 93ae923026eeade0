"""One progress line on stderr for long work: done, rate and time left."""

from __future__ import annotations

import math
import sys
import time


class Progress:
    """Points (or other units: `unit`) done, rate and time left, refreshed at most every half second
    (every 10 s off a terminal)."""

    def __init__(self, total: int, done: int, label: str, enabled: bool = True, unit: str = "points"):
        self.total, self.start_done, self.done, self.label, self.unit = total, done, done, label, unit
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
        msg = (
            f"{self.label}: {self.done}/{self.total} {self.unit} ({100 * self.done / self.total:.0f}%), "
            f"{rate:.1f} {self.unit}/s, about {duration(left)} left"
        )
        print(("\r" + msg + "\033[K") if self.tty else msg, end="" if self.tty else "\n", file=sys.stderr, flush=True)
        if self.tty and self.done == self.total:
            print(file=sys.stderr)


def duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "?"
    return f"{seconds:.0f} s" if seconds < 120 else f"{seconds / 60:.1f} min"
