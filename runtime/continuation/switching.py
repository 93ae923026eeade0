"""Branch switching at a period doubling (the period-2k branch) or a pitchfork (the asymmetric
branch), from a located Event: the arclength stepper's corrector finds the new branch's first
point, and the stepper continues it from there."""

from __future__ import annotations

import numpy as np

from ..model import ParameterError
from ..orbit import state_scale
from .arclength import PseudoArclength
from .problem import Branch, Event, Known


def _is_new(kind, base, x, p) -> bool:
    """Whether a solution found from a switch is off the old branch: not of the old period (period
    doubling), or not symmetric (pitchfork)."""
    if kind == "period_doubling":
        G = base.g_only(x, p)
        return G is not None and float(np.max(np.abs(G))) > 1e3 * base.tol(x)
    return base.describe(x, p)["symmetric"] is False


# A switched branch starts from the bifurcation point offset by SWITCH_FIRST x the state's size along
# the critical eigenvector, doubled until Newton converges onto the new branch (SWITCH_TRIES times):
# the new branch's parameter moves by about the square of the offset, so its first point lies within
# ~1e-8 of its birth and no bifurcation between them is missed (a period-8 orbit's stable interval
# in the PD robot's cascade is 2e-3 wide; an offset of 1e-2 started the branch past it).
SWITCH_FIRST, SWITCH_TRIES = 1e-4, 14


def switchable(event: Event) -> bool:
    """Whether a branch is born at `event` (a period doubling or a pitchfork)."""
    return event.kind in ("period_doubling", "pitchfork")


def switch_branch(problem_factory, branch: Branch, event: Event, end_value: float, watch=None, **settings) -> Branch:
    """Continue the branch born at a period doubling (period 2k) or a pitchfork (the asymmetric
    branch) from `event`: the new branch leaves the event point along the critical eigenvector.
    Of `branch` only its period multiple and parameter are read (it may still be continued).
    `watch`: the stepper's (PseudoArclength.watch)."""
    if not switchable(event):
        raise ParameterError(f"branch switching needs a period_doubling or pitchfork event, got {event.kind!r}")
    k = branch.period_multiple * (2 if event.kind == "period_doubling" else 1)
    problem = problem_factory(k)
    cont = PseudoArclength(problem, settings)
    cont.watch = watch
    n = len(event.state)
    v = np.append(np.real(event.vector), 0.0)
    v /= np.linalg.norm(v)
    h = SWITCH_FIRST * state_scale(event.state)
    z_event = np.append(event.state, event.value)
    base = problem_factory(branch.period_multiple)
    out = None
    for _ in range(SWITCH_TRIES):
        out = cont.correct(z_event + h * v, v)
        if out is not None and _is_new(event.kind, base, out[0][:n], out[0][n]):
            break
        h *= 2
        out = None
    if out is None:
        new = Branch.of(problem)
        new.status, new.message = "failed", f"no {event.kind} branch found near {branch.parameter} = {event.value:.6g}"
        return new
    z1 = out[0]
    return cont.run([Known(z1[:n], float(z1[n]), direction=z1 - z_event)], [end_value])
