"""One continuation's switched branches at once (continue_orbits with `threads` above 1): each
branch born at a period doubling or a pitchfork starts on its own thread as soon as its event is
located, while its parent goes on, and the events' normal forms are computed beside them. A
`Gate` of `threads` slots lets that many corrections run at a time, the deepest branch first:
a parent's long unstable tail waits between its points while the cascade's next branches are
born (on the PD robot's cascade the period-16 branch, the longest, otherwise waited for its
ancestors' tails). Each branch depends only on its event, so the branches are one thread's, bit
for bit, whatever the order the threads ran in."""

from __future__ import annotations

import contextlib
import heapq
import itertools
import threading
from concurrent.futures import Future, ThreadPoolExecutor

from .events import with_normal_form
from .problem import Branch, Event
from .switching import switch_branch, switchable

FORMS = -1  # the normal forms' priority in the gate: after every branch's corrections


class Stopped(Exception):
    """The continuation was given up (an interrupt, an error): a branch on the pool stops at its next correction."""


class Gate:
    """`slots` turns at a time, handed to the waiting caller of highest priority (the earliest
    among equals); once closed, every turn asked for or waited on raises Stopped."""

    def __init__(self, slots: int):
        self.free = slots
        self.closed = False
        self.waiting: list[tuple[int, int]] = []
        self.order = itertools.count()
        self.cv = threading.Condition()

    def close(self) -> None:
        with self.cv:
            self.closed = True
            self.cv.notify_all()

    @contextlib.contextmanager
    def turn(self, priority: int):
        with self.cv:
            ticket = (-priority, next(self.order))
            heapq.heappush(self.waiting, ticket)
            while not self.closed and not (self.free > 0 and self.waiting[0] == ticket):
                self.cv.wait()
            if self.closed:
                self.waiting.remove(ticket)
                heapq.heapify(self.waiting)
                raise Stopped("the continuation was given up")
            heapq.heappop(self.waiting)
            self.free -= 1
            self.cv.notify_all()  # the next waiter may have a slot too
        try:
            yield
        finally:
            with self.cv:
                self.free += 1
                self.cv.notify_all()


class Watch:
    """A branch's link to its BranchPool (the arclength stepper's `watch`): `located` as each
    event is found, `turn` around each correction."""

    def __init__(self, pool: BranchPool, key: tuple):
        self.pool, self.key = pool, key

    def located(self, branch: Branch, i: int, event: Event, forms) -> bool:
        """Start the branch born at `event` (where switchable and there is room) and its normal
        form (`forms()`) on the pool; True: the normal form is the pool's to fill in."""
        return self.pool.located(self.key, branch, i, event, forms)

    def turn(self):
        return self.pool.gate.turn(len(self.key))


class BranchPool:
    """The switched branches of one continuation on `workers` slots of a Gate, keyed by their path
    of event indices from the first branch (at most max_branches - 1 started ahead: a
    breadth-first order that takes fewer leaves the rest unused), and the events' normal forms
    (filled in as each branch is handed out, in the calling thread: the pool's threads never
    wait for each other's results); on one worker none are started ahead and `switched`
    continues each when it is asked for."""

    def __init__(self, workers: int, max_branches: int, factory, end_value: float, settings: dict):
        self.room = max_branches - 1
        self.factory, self.end_value, self.settings = factory, end_value, settings
        self.futures: dict[tuple, Future] = {}
        self.forms: dict[tuple, list] = {}
        self.lock = threading.Lock()
        self.gate = Gate(workers)
        # a thread for every branch and normal form in flight: the gate bounds the work, not the threads
        self.pool = ThreadPoolExecutor(4 * max_branches) if workers > 1 else None

    def __enter__(self) -> BranchPool:
        return self

    def __exit__(self, kind, *exc) -> None:
        if kind is not None:  # an interrupt or an error here: the branches on the pool stop at their next correction
            self.gate.close()
        if self.pool is not None:
            self.pool.shutdown(wait=True, cancel_futures=True)

    def watch(self, key: tuple) -> Watch | None:
        """The stepper's watch for the branch at `key` (None on one worker)."""
        return None if self.pool is None else Watch(self, key)

    def located(self, key: tuple, branch: Branch, i: int, event: Event, forms) -> bool:
        pool = self.pool
        assert pool is not None
        with self.lock:
            if switchable(event) and len(self.futures) < self.room:
                self.futures[key + (i,)] = pool.submit(self._continue, key + (i,), branch, event)
            self.forms.setdefault(key, []).append((i, pool.submit(self._forms, forms)))
        return True

    def _forms(self, forms) -> tuple:
        with self.gate.turn(FORMS):
            return forms()

    def _continue(self, key: tuple, branch: Branch, event: Event) -> Branch:
        return switch_branch(self.factory, branch, event, self.end_value, watch=self.watch(key), **self.settings)

    def _handed(self, key: tuple, branch: Branch) -> Branch:
        """`branch` (at key) with its events' normal forms filled in."""
        with self.lock:
            forms = self.forms.pop(key, [])
        for i, future in forms:
            branch.events[i] = with_normal_form(branch.events[i], future.result())
        return branch

    def first(self, run) -> Branch:
        """The first branch: run(its watch), on the pool where there is one."""
        return run(None) if self.pool is None else self._handed((), self.pool.submit(run, self.watch(())).result())

    def switched(self, key: tuple, branch: Branch, event: Event) -> Branch:
        """The branch born at `event` of `branch` (the one at key[:-1]): started ahead, or now."""
        with self.lock:
            future = self.futures.get(key)
        return self._handed(key, future.result() if future is not None else self._continue(key, branch, event))
