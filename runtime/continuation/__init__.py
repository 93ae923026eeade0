"""Continuation of a branch of solutions in one parameter, with the bifurcations on it detected
and located, for any problem that meets one contract.

- problem.py: the contract, `BranchProblem` (residual, Jacobian, stability spectrum, test
  functions, critical eigenvalue, classification, description), and what continuation makes of
  it: a `Branch` with its `Event`s. Implemented by periodic orbits (orbits.py) and by fixed points
  of an autonomous system such as a slow flow (fixed_points.py).
- the steppers, one contract (`Stepper`, problem.py: built from a problem and its settings,
  `run(start, values) -> Branch` from known solutions), in one registry (STEPPERS): `arclength`
  (arclength.py, pseudo-arclength with events located by events.py: `continue`, `diagram`) and
  `line` (line.py, natural-parameter continuation along given parameter values with a polynomial
  predictor, compiled for orbits: the Floquet map's lines).
- switching.py: the branches born at period doublings and pitchforks; pool.py: those branches at
  once on threads, each started as its event is located (`threads`).
- limit_cycles.py: an autonomous system's limit cycles (the period among the unknowns, a phase
  condition), and the switch at a Hopf point onto the born cycle.
- curve.py: bifurcation curves in two parameters (folds, period doublings and pitchforks of
  orbits, minimally augmented), a BranchProblem run by the arclength stepper, started from a
  branch's events (`bifurcation_curves`); torus_curve.py (Neimark-Sacker curves) and
  equilibrium_curve.py (slow flows' folds and Hopf points) specialise it, on wedge.py's matrices.

A new problem (an augmented system for a bifurcation curve in two parameters, say) implements
BranchProblem; a new stepper goes in a module of its own and a line of STEPPERS.
"""

from __future__ import annotations

import dataclasses
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from .. import stability
from ..backends import Threads
from ..model import Model, ParameterError
from ..orbit import ORBIT_DEFAULTS, check_settings, periodic_orbit
from ..progress import Progress
from .arclength import CONTINUATION_DEFAULTS, ContinuationSettings, PseudoArclength, _check
from .curve import CURVES, Curve, CurveProblem, continue_curve
from .equilibrium_curve import CURVES as EQUILIBRIUM_CURVES
from .equilibrium_curve import EquilibriumCurveProblem
from .fixed_points import FixedPointProblem
from .limit_cycles import CycleProblem, hopf_start
from .line import LineStepper
from .orbits import OrbitProblem
from .pool import BranchPool
from .problem import EVENTS, Branch, BranchProblem, Event, Known, Stepper
from .switching import switch_branch, switchable
from .torus_curve import NeimarkSackerCurveProblem

STEPPERS: dict[str, type[Stepper]] = {stepper.name: stepper for stepper in (PseudoArclength, LineStepper)}


def continue_branch(
    problem: BranchProblem,
    start_state,
    start_value: float,
    end_value: float,
    stepper: str = "arclength",
    watch=None,
    **settings,
) -> Branch:
    """Continue `problem`'s branch from a solution at start_value towards end_value with the stepper
    of that name (its settings); `watch` the arclength stepper's (PseudoArclength.watch)."""
    if stepper not in STEPPERS:
        raise ParameterError(f"unknown stepper {stepper!r}; allowed: {', '.join(STEPPERS)}")
    start = Known(np.asarray(start_state, dtype=float), float(start_value))
    walker = STEPPERS[stepper](problem, settings)
    if watch is not None:
        walker.watch = watch  # type: ignore[attr-defined]
    return walker.run([start], [float(end_value)])


def split_settings(settings: dict, kind: str = "orbit") -> tuple[dict, dict]:
    """(the problem's settings, the continuation's) from one dict: for orbits the orbit settings
    (anything else not a continuation setting is an error), for fixed points Newton's `tol`."""
    if kind == "fixed_point":
        return {k: v for k, v in settings.items() if k == "tol"}, {k: v for k, v in settings.items() if k != "tol"}
    unknown = sorted(set(settings) - set(ORBIT_DEFAULTS) - set(CONTINUATION_DEFAULTS))
    if unknown:
        raise ParameterError(
            f"unknown setting {', '.join(unknown)}; allowed: {', '.join([*ORBIT_DEFAULTS, *CONTINUATION_DEFAULTS])}"
        )
    return (
        {k: v for k, v in settings.items() if k in ORBIT_DEFAULTS},
        {k: v for k, v in settings.items() if k in CONTINUATION_DEFAULTS},
    )


def check(settings: dict, kind: str = "orbit"):
    """Raise ParameterError naming the first setting not allowed for a continuation of `kind`
    (orbit: the orbit and continuation settings and `max_branches`; fixed_point: the continuation's
    and `tol`)."""
    if kind == "orbit":
        settings = dict(settings)
        k = settings.pop("max_branches", 1)
        if isinstance(k, bool) or not isinstance(k, int) or k < 1:
            raise ParameterError(f"`max_branches` must be an integer >= 1, got {k!r}")
        orbit_s, cont_s = split_settings(settings)
        check_settings(orbit_s)
        _check(cont_s)
    else:
        _check(split_settings(settings, kind)[1])


def _failed(model, name, kind, fixed, k, message) -> Branch:
    return Branch(
        model.name,
        name,
        kind,
        tuple(model.state_labels),
        fixed,
        period_multiple=k,
        status="failed",
        message=message,
        model=model,
    )


def continue_orbits(
    model: Model,
    name: str,
    start_value: float,
    end_value: float,
    params: dict | None = None,
    start="rest",
    *,
    period_multiple: int = 1,
    switch: bool = True,
    max_branches: int = 6,
    progress: bool = False,
    threads: int | None = None,
    **settings,
) -> list[Branch]:
    """The branch of period-k orbits through the one reached from `start` at name = start_value,
    continued to end_value; with `switch`, the branches born at its period doublings and pitchforks
    too (and theirs), up to max_branches in all, in breadth-first order (a branch's in the order of
    its events, before the next branch's). Branch 0 is the first. `progress`: a line on stderr as
    each branch is done. With `threads` above 1 (None: every core) a branch born at an event
    starts as soon as the event is located, on a thread pool, while its parent goes on (the
    compiled corrector releases the GIL): the same branches, bit for bit, as on one thread."""
    check(settings, "orbit")
    orbit_s, cont_s = split_settings(settings)
    model.parameter(name)
    fixed = {k: v for k, v in (params or {}).items() if k != name}
    if model.period(model.constants({**fixed, name: start_value})) is None:
        raise ParameterError(
            f"system `{model.name}` declares no forcing period (System.period): continuation follows the orbits "
            "of a periodically forced system (an autonomous system's cycle is found by `orbit`, not yet continued)"
        )
    orb = periodic_orbit(model, {**fixed, name: start_value}, start, period_multiple=period_multiple, **orbit_s)
    if orb.status in ("no_period", "invalid_multiple"):
        raise ParameterError(orb.message)
    if not orb.ok:
        return [
            _failed(
                model,
                name,
                "orbit",
                fixed,
                period_multiple,
                f"no periodic orbit at {name} = {start_value:g} to start from: {orb.message}",
            )
        ]
    factory = lambda k: OrbitProblem(model, name, fixed, k, orbit_s)  # noqa: E731
    t0 = time.perf_counter()

    def done(branch: Branch) -> Branch:
        if progress:
            span = f"{branch.values[0]:.6g} to {branch.values[-1]:.6g}" if branch.values else "no points"
            print(
                f"robochaos: continuation of {model.name} in {name}: branch {len(branches)} (period "
                f"{branch.period_multiple}), {len(branch.values)} points, {span}, {branch.status}; "
                f"{len(branch.events)} events ({time.perf_counter() - t0:.1f} s)",
                file=sys.stderr,
                flush=True,
            )
        return branch

    def continue_first(watch) -> Branch:
        return continue_branch(factory(period_multiple), orb.state, start_value, end_value, watch=watch, **cont_s)

    branches: list[Branch] = []
    workers = Threads(threads).workers if switch and max_branches > 1 else 1
    with BranchPool(workers, max_branches, factory, end_value, cont_s) as pool:
        branches.append(done(pool.first(continue_first)))
        todo: list[tuple[Branch, tuple]] = [(branches[0], ())] if switch else []
        while todo and len(branches) < max_branches:
            branch, key = todo.pop(0)
            for i, event in enumerate(branch.events):
                if switchable(event) and len(branches) < max_branches:
                    new = done(pool.switched(key + (i,), branch, event))
                    branches.append(new)
                    todo.append((new, key + (i,)))
    return branches


def continue_fixed_points(
    model: Model, name: str, start_value: float, end_value: float, params: dict | None = None, state=None, **settings
) -> list[Branch]:
    """The branch of fixed points of an autonomous system (a slow flow) through `state` (default:
    the one of smallest amplitude found by seeded Newton starts) at name = start_value, continued to
    end_value, with its folds and Hopf points."""
    model.parameter(name)
    fixed = {k: v for k, v in (params or {}).items() if k != name}
    check(settings, "fixed_point")
    tol, settings = split_settings(settings, "fixed_point")
    if state is None:
        fps = stability.fixed_points(model, {**fixed, name: start_value})
        if not fps:
            return [_failed(model, name, "fixed_point", fixed, 0, f"no fixed point found at {name} = {start_value:g}")]
        state = fps[0].state
    problem = FixedPointProblem(model, name, fixed, tol)
    return [continue_branch(problem, state, start_value, end_value, **settings)]


def continue_cycles(
    model: Model, name: str, start_value: float, end_value: float, params: dict | None = None, start="rest", **settings
) -> list[Branch]:
    """The branch of limit cycles of an autonomous system (limit_cycles.py) through the cycle
    reached from `start` at name = start_value, or, where `start` is a Hopf Event of a fixed-point
    branch of the same system, the cycle born there (from the event's value), continued to
    end_value, with its folds, period doublings and Neimark-Sacker points."""
    check(settings, "orbit")
    settings = {k: v for k, v in settings.items() if k != "max_branches"}
    orbit_s, cont_s = split_settings(settings)
    model.parameter(name)
    fixed = {k: v for k, v in (params or {}).items() if k != name}
    problem = CycleProblem(model, name, fixed, orbit_s)
    stepper = PseudoArclength(problem, cont_s)
    if isinstance(start, Event):
        known = hopf_start(problem, stepper, start)
        if known is None:
            return [
                _failed(
                    model, name, "cycle", fixed, 1, f"no cycle found near the Hopf point {name} = {start.value:.6g}"
                )
            ]
        return [stepper.run([known], [end_value])]
    orb = periodic_orbit(model, {**fixed, name: start_value}, start, **orbit_s)
    if not orb.ok:
        return [
            _failed(
                model,
                name,
                "cycle",
                fixed,
                1,
                f"no limit cycle at {name} = {start_value:g} to start from: {orb.message}",
            )
        ]
    return [continue_branch(problem, np.append(orb.state, orb.period), start_value, end_value, **cont_s)]


def _curve_problem(model: Model, branch: Branch, event: Event, name: str, settings: dict, fd_step: float):
    """The augmented problem of the event's curve: a slow flow's fold or Hopf curve, an orbit's
    Neimark-Sacker curve, or its fold, period-doubling or pitchfork curve."""
    if branch.kind == "fixed_point":
        return EquilibriumCurveProblem(model, event.kind, branch.parameter, name, branch.fixed, settings, fd_step)
    if event.kind == "neimark_sacker":
        return NeimarkSackerCurveProblem(
            model, branch.parameter, name, branch.fixed, branch.period_multiple, settings, fd_step
        )
    return CurveProblem(
        model,
        event.kind,
        branch.parameter,
        name,
        branch.fixed,
        branch.period_multiple,
        settings,
        fd_step,
        codim2=event.criticality != "degenerate",
    )


def bifurcation_curves(
    model: Model,
    branches: list[Branch],
    name: str,
    span: tuple[float, float],
    kinds=None,
    free_span: tuple[float, float] | None = None,
    progress: bool = False,
    threads: int | None = None,
    scheduler: str | None = None,
    **settings,
) -> list[Curve]:
    """The curve of each fold, period doubling, pitchfork and Neimark-Sacker point of orbits, or
    fold and Hopf point of equilibria, on `branches` (of kinds `kinds`, default all), in the branch's parameter and
    `name`: from the event's point, `name` continued towards both ends of `span` with the branch's
    parameter free, each way until one of them leaves its span (`free_span`: the free parameter's,
    default unbounded). `ds_max` defaults to a hundredth of the span (the arclength counts both
    parameters and the state). Several curves run at once: on a thread pool with `threads` above 1
    (None: every core; the compiled flows release the GIL), or on Dask's workers with `scheduler`
    (tcp://HOST:PORT or local:N, as the maps: each worker loads the system from its spec); an
    event on a curve already followed starts none either way (in the events' order), so the curves
    are the same whatever the thread count or backend."""
    what = {b.kind for b in branches}
    if len(what) > 1:
        raise ParameterError(f"the branches must be of one kind, got {', '.join(sorted(what))}")
    if "cycle" in what:
        raise ParameterError(
            "no bifurcation curves of limit cycles yet (issue 28); curves follow orbits and fixed points"
        )
    orbits = what != {"fixed_point"}
    allowed = (*CURVES, "neimark_sacker") if orbits else EQUILIBRIUM_CURVES
    kinds = allowed if kinds is None else tuple(kinds)
    bad = sorted(set(kinds) - set(allowed))
    if bad:
        raise ParameterError(f"no curve of {', '.join(bad)} yet; allowed: {', '.join(allowed)}")
    workers = Threads(threads).workers
    if scheduler is not None:  # its address checked before any work
        from ..distributed import Dask

        dask = Dask(scheduler)
    lo, hi = min(span), max(span)
    settings = {"ds_max": max(CONTINUATION_DEFAULTS["ds_max"], (hi - lo) / 100), **settings}
    check(settings, "orbit" if orbits else "fixed_point")
    orbit_s, cont_s = split_settings(settings, "orbit" if orbits else "fixed_point")
    cont = {**CONTINUATION_DEFAULTS, **cont_s}
    ats: list[float] = []
    for branch in branches:
        ats.append(float(branch.fixed.get(name, model.parameter(name)["default"])))
        if not lo <= ats[-1] <= hi:
            raise ParameterError(f"the span {name} = {lo:g}:{hi:g} must hold the branches' {name} = {ats[-1]:g}")
    todo = [(i, b, e) for i, b in enumerate(branches) for e in b.events if e.kind in kinds]
    bar = Progress(len(todo), 0, f"bifurcation curves of {model.name} in {name}", progress, unit="curves")

    def job(i, branch, event) -> tuple:
        """follow_curve's arguments after the model for the event's curve."""
        origin = {"branch": i, "kind": event.kind, branch.parameter: event.value, name: ats[i]}
        forms = bool(cont["normal_forms"])
        return branch, event, name, ats[i], (lo, hi), free_span, orbit_s, cont_s, cont["fd_step"], forms, origin

    def follow(args) -> Curve:
        curve = follow_curve(model, *args)
        bar.step(force=True)
        return curve

    results = None  # every event's curve, where they run at once
    if scheduler is not None and len(todo) > 1:
        results = _curves_on_dask(dask, model, [job(*t) for t in todo], bar)
    elif workers > 1 and len(todo) > 1:
        with ThreadPoolExecutor(min(workers, len(todo))) as pool:
            results = list(pool.map(follow, [job(*t) for t in todo]))
    curves: list[Curve] = []
    for j, (i, branch, event) in enumerate(todo):
        known = next((c for c in curves if _passes(c, branch, event, ats[i], (lo, hi))), None)
        if known is not None:  # another event on a curve already followed (a closed curve meets a line twice)
            known.message += f"; it passes the {event.kind} at {branch.parameter} = {event.value:.6g} too"
            if results is None:
                bar.step(force=True)
        else:
            curves.append(follow(job(i, branch, event)) if results is None else results[j])
    return curves


def follow_curve(
    model: Model, branch, event, name, at, span, free_span, orbit_s, cont_s, fd_step, forms, origin
) -> Curve:
    """The curve of `event` (on `branch`) in the branch's parameter and `name`, from `at` (module
    doc: bifurcation_curves)."""
    problem = _curve_problem(model, branch, event, name, orbit_s, fd_step)
    problem.forms = forms
    stepper = PseudoArclength(problem, cont_s)
    return continue_curve(problem, stepper, event.state, event.value, at, span, origin, free_span)


_MODELS: dict = {}  # per Dask worker process: a system's digest -> its Model (kernels loaded once)


def _remote_curve(spec: dict, *args) -> Curve:
    """On a Dask worker: follow_curve with the system loaded from its spec; the curve without its
    model (a compiled module does not pickle: the client puts its own back)."""
    model = _MODELS.get(spec["digest"])
    if model is None:
        model = _MODELS[spec["digest"]] = Model.from_spec(spec)
    return dataclasses.replace(follow_curve(model, *args), model=None)


def _curves_on_dask(backend, model: Model, jobs: list[tuple], bar) -> list[Curve]:
    """Each job's curve (follow_curve's arguments after the model), computed on the Dask backend's
    workers, in the jobs' order; the branches go without their model, as the curves come back."""
    from ..distributed import RETRIES

    spec = model.spec(portable=True)
    with backend.connect():
        assert backend.client is not None
        futures = [
            backend.client.submit(
                _remote_curve, spec, dataclasses.replace(args[0], model=None), *args[1:], pure=False, retries=RETRIES
            )
            for args in jobs
        ]
        curves = []
        for fut in futures:
            curves.append(dataclasses.replace(fut.result(), model=model))
            bar.step(force=True)
    return curves


PASSES = 5e-3  # how near (a share of each parameter's span) an event must lie to a curve to be on it


def _passes(curve: Curve, branch: Branch, event: Event, at: float, span) -> bool:
    """Whether `curve` (of the event's kind and period) passes through the event's point: within
    PASSES of the span of either parameter of a chord between two of its points (the chords cut
    corners by up to ds_max^2 / (8 r)), its orbit there within 5 % of the event's."""
    if curve.kind != event.kind or curve.period_multiple != branch.period_multiple or len(curve.values) < 2:
        return False
    scale = np.array([max(abs(span[1] - span[0]), 1e-12), max(float(np.ptp(curve.free_values)), 1e-12)])
    (gap,), (j,), (t,) = curve.nearest([(at, event.value)], scale)
    state = curve.states[j] + t * (curve.states[j + 1] - curve.states[j])
    near = np.max(np.abs(state - event.state)) <= 0.05 * max(1.0, float(np.max(np.abs(event.state))))
    return bool(gap < PASSES and near)


__all__ = [
    "CONTINUATION_DEFAULTS",
    "CURVES",
    "Curve",
    "CurveProblem",
    "CycleProblem",
    "EquilibriumCurveProblem",
    "NeimarkSackerCurveProblem",
    "EVENTS",
    "STEPPERS",
    "Branch",
    "BranchProblem",
    "ContinuationSettings",
    "Event",
    "FixedPointProblem",
    "Known",
    "LineStepper",
    "OrbitProblem",
    "PseudoArclength",
    "Stepper",
    "bifurcation_curves",
    "check",
    "continue_branch",
    "continue_curve",
    "continue_cycles",
    "continue_fixed_points",
    "continue_orbits",
    "split_settings",
    "switch_branch",
]
