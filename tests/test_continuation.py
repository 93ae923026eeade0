"""Continuation has one contract (issue 24): periodic orbits and fixed points implement
BranchProblem, a problem written from the protocol alone is continued by the registry's
pseudo-arclength stepper with its fold located, and the Floquet map's lines go through the
registry's line stepper."""

import inspect
import math
from types import SimpleNamespace

import numpy as np
import pytest

import robochaos
from robochaos.runtime import continuation
from robochaos.runtime.continuation import (
    STEPPERS,
    BranchProblem,
    CurveProblem,
    FixedPointProblem,
    OrbitProblem,
    arclength,
)
from robochaos.runtime.model import ParameterError


def _members(cls) -> set:
    return {n for n in dir(cls) if not n.startswith("_")}


@pytest.mark.parametrize(
    "problem",
    [OrbitProblem, FixedPointProblem, CurveProblem, continuation.CycleProblem, continuation.EquilibriumCurveProblem],
)
def test_the_built_in_problems_implement_the_protocol(problem):
    wanted = {n for n, v in vars(BranchProblem).items() if inspect.isfunction(v) and not n.startswith("_")}
    assert wanted <= _members(problem), wanted - _members(problem)
    assert set(BranchProblem.__annotations__) <= _members(problem) | {"model", "name", "fixed", "k"}


class Parabola:
    """G(x; p) = x^2 + p: two branches x = +-sqrt(-p) meeting in a fold at p = 0, x = 0; the
    'spectrum' is G_x = 2x (a fixed point's, so the fold is where it crosses 0)."""

    kind, name, fixed, k = "fixed_point", "p", {}, 0
    model = SimpleNamespace(name="parabola", state_labels=("x",))

    def residual(self, x, p):
        return np.array([x[0] ** 2 + p]), np.array([[2 * x[0]]]), np.array([2 * x[0] + 0j])

    def g_only(self, x, p):
        return np.array([x[0] ** 2 + p])

    def tol(self, x):
        return 1e-12

    def describe(self, x, p):
        return {"amplitude": np.abs(x), "harmonics": np.empty((1, 0)), "symmetric": None}

    def is_stable(self, spectrum):
        return bool(spectrum.real[0] < 0)

    def tests(self, spectrum):
        return {"fold": float(spectrum.real[0])}

    def critical(self, kind, spectrum):
        return 0, float(spectrum.real[0])

    def distance(self, kind, eigenvalue):
        return abs(eigenvalue)

    def classify(self, kind, x, p, was_symmetric):
        return kind

    def matrix(self, x, p):
        return np.array([[2 * x[0]]])

    def accept(self, x, p):
        pass

    def degeneracies(self, x, p, steps=(1,)):
        return {}

    def normal_form(self, kind, x, p):
        return float("nan"), float("nan"), ""


def test_a_problem_from_the_protocol_alone_is_continued_through_its_fold():
    branch = continuation.continue_branch(Parabola(), [1.0], -1.0, 0.5, ds=0.05, ds_max=0.1)
    (fold,) = branch.events
    assert fold.kind == "fold" and abs(fold.value) < 1e-9 and abs(fold.state[0]) < 1e-4
    x, p = np.array(branch.states)[:, 0], np.array(branch.values)
    np.testing.assert_allclose(x**2 + p, 0.0, atol=1e-10)
    assert x[0] == 1.0 and x[-1] < 0 and p.max() <= 1e-9  # round the fold onto the other branch
    assert branch.stable[-1] and not branch.stable[0]


class Circle(Parabola):
    """G(x; p) = x^2 + p^2 - 1: the unit circle, folds at p = +-1 (G_x = 2x crosses 0)."""

    def residual(self, x, p):
        return np.array([x[0] ** 2 + p**2 - 1]), np.array([[2 * x[0]]]), np.array([2 * x[0] + 0j])

    def g_only(self, x, p):
        return np.array([x[0] ** 2 + p**2 - 1])


def test_the_curvature_predictor_is_third_order_and_saves_newton_iterations():
    """On the unit circle the tangent's line leaves it by ds^2/2 and the predictor with the curvature
    vector from the last step (the tangent's turn per unit arclength) by O(ds^3): halving ds divides
    the error by 4 and by 8. Continued round its fold, the curvature predictor needs fewer Newton
    iterations for the same points' accuracy."""

    def error(ds, curvature):
        a = np.arange(3) * ds  # angles of the last two points and of the predicted one
        z = np.column_stack([np.cos(a), np.sin(a)])
        v = np.column_stack([-np.sin(a), np.cos(a)])
        kappa = (v[1] - v[0]) / np.linalg.norm(z[1] - z[0]) if curvature else None
        return abs(np.linalg.norm(arclength.predict(z[1], v[1], kappa, ds)) - 1)

    assert error(0.02, False) / error(0.01, False) == pytest.approx(4, rel=0.01)
    assert error(0.02, True) / error(0.01, True) > 8 * 0.95  # (on a circle, 16: its radius's error is fourth order)
    runs = {
        how: continuation.continue_branch(Circle(), [np.sqrt(0.75)], -0.5, 1.5, predictor=how, ds=0.05, ds_max=0.1)
        for how in ("tangent", "curvature")
    }
    for branch in runs.values():
        assert branch.status == "ok" and [e.kind for e in branch.events] == ["fold"]
        x, p = np.array(branch.states)[:, 0], np.array(branch.values)
        np.testing.assert_allclose(x**2 + p**2, 1.0, atol=1e-10)
    assert sum(runs["curvature"].iterations) < 0.8 * sum(runs["tangent"].iterations)


class NoisyParabola(Parabola):
    """10 (x^2 + p) computed with an error of +-5e-12 alternating from one evaluation to the next,
    so that Newton's residual stays near 1e-11, above the tolerance 1e-12, as a strongly unstable
    orbit's G carries its flow's error times its multipliers; G_x = 20 x is large, so that a
    Newton step from the noise moves x by less than the tolerance."""

    calls = 0

    def residual(self, x, p):
        self.calls += 1
        return self.g_only(x, p), np.array([[20 * x[0]]]), np.array([20 * x[0] + 0j])

    def g_only(self, x, p):  # (G at p + h for G_p: the same evaluation's noise)
        return np.array([10 * (x[0] ** 2 + p) + 5e-12 * (-1) ** self.calls])


def test_a_point_at_the_noise_floor_of_g_is_accepted_on_its_newton_step(monkeypatch):
    """A residual that cannot reach the tolerance for noise, where the last Newton step moved the
    point by less than the tolerance: accepted (within NOISE_SHARE tolerances), with the residual
    it has; without the rule the corrector fails at every step (the PD robot's period-16 branch
    stopped so at ds_min)."""
    branch = continuation.continue_branch(NoisyParabola(), [1.0], -1.0, -0.5, ds=0.05, ds_max=0.1)
    assert branch.status == "ok" and branch.values[-1] >= -0.5
    x, p = np.array(branch.states)[:, 0], np.array(branch.values)
    np.testing.assert_allclose(x**2 + p, 0.0, atol=1e-12)
    assert 1e-12 < min(branch.residuals[1:]) and max(branch.residuals) <= arclength.NOISE_SHARE * 1e-12
    monkeypatch.setattr(arclength, "NOISE_SHARE", 1.0)
    failed = continuation.continue_branch(NoisyParabola(), [1.0], -1.0, -0.5, ds=0.05, ds_max=0.1)
    assert failed.status == "step_too_small" and len(failed.values) == 1


def test_a_corrected_point_far_from_its_predictor_or_turned_is_another_branchs():
    z, v, ds = np.zeros(3), np.array([1.0, 0.0, 0.0]), 0.1
    turned = lambda deg: np.array([math.cos(math.radians(deg)), math.sin(math.radians(deg)), 0.0])  # noqa: E731
    assert not arclength.jumped(z + [0.0, 0.04, 0.0], turned(20), z, v, ds)
    assert arclength.jumped(z + [0.0, 0.06, 0.0], turned(5), z, v, ds)  # corrected more than ds / 2 away
    assert arclength.jumped(z, turned(35), z, v, ds)  # the tangent turned past 30 degrees


def test_the_steppers_are_registered_and_the_floquet_map_walks_lines_through_the_line_stepper(monkeypatch):
    assert {"arclength", "line"} <= set(STEPPERS) and all(STEPPERS[n].name == n for n in STEPPERS)
    calls = []
    real = STEPPERS["line"]

    class Spy(real):
        def run(self, start, values):
            calls.append(len(values))
            return super().run(start, values)

    monkeypatch.setitem(STEPPERS, "line", Spy)
    ds = robochaos.chaos_map("pd", {"Kp": [50, 54], "Kv": "3:4:5"}, method="floquet", threads=1)
    assert calls and (ds.fl_status.values == 0).all()


def test_both_steppers_continue_one_problem_through_the_registry_to_the_same_orbits(user_model):
    """The Stepper contract: each registered stepper is built from a problem and its settings and
    run from known solutions; the line stepper at the values the arclength stepper visited finds
    the orbits it found (Duffing's, Omega 0.8 -> 1.1, symmetric: the half-period map)."""
    duffing = user_model("duffing")
    fixed = {"mu": 0.1, "w0": 1.0, "alpha": 0.5, "F": 0.3}
    problem = OrbitProblem(duffing, "Omega", fixed, 1, {})
    first = robochaos.orbit(duffing, {**fixed, "Omega": 0.8})
    start = continuation.Known(first.state, 0.8, first.symmetric)
    arc = STEPPERS["arclength"](problem, {"ds": 0.02}).run([start], [1.1])
    assert arc.status == "ok" and arc.values[-1] >= 1.1 - 1e-9 and len(arc.values) > 5
    line = STEPPERS["line"](problem, {}).run([start], arc.values[1:])
    assert line.status == "ok" and line.values == arc.values[1:]
    scale = max(np.max(np.abs(s)) for s in arc.states)
    np.testing.assert_allclose(np.array(line.states), np.array(arc.states[1:]), atol=1e-6 * scale)
    for a, b in zip(arc.spectra[1:], line.spectra):
        np.testing.assert_allclose(np.sort_complex(a), np.sort_complex(b), atol=1e-6)
    assert line.symmetric == [True] * len(line.values) and line.iterations and line.residuals
    with pytest.raises(ParameterError, match="period-1"):
        STEPPERS["line"](OrbitProblem(duffing, "Omega", fixed, 2, {}), {})


def test_an_event_is_kept_when_the_corrector_fails_inside_its_bracket(pd):
    """PD at Kp = 49.9883: the symmetric orbit's multiplier crosses +1 at Kv = 2.3175 (a pitchfork,
    on the curve bifurcation_curves follows), and a secant trial there lands so near the branch
    point that the corrector fails; the event was dropped. It is kept, located as well as the
    trials that converged allow, with that accuracy."""
    (branch,) = robochaos.continuation(pd, "Kv", (4.0, 2.2065), {"Kp": 49.9883, "Omega": 2.0}, max_branches=1)
    (fork,) = branch.events
    assert fork.kind == "pitchfork" and abs(fork.value - 2.3175) < 2e-3 and fork.accuracy < 1e-2
    # plain shooting at the branch's nearest point on either side: the largest multiplier below +1
    # above the event, above +1 below it
    v = np.array(branch.values)
    for above, side in ((True, -1), (False, 1)):
        j = int(np.argmin(np.where((v > fork.value) == above, np.abs(v - fork.value), np.inf)))
        p = {"Kp": 49.9883, "Kv": branch.values[j], "Omega": 2.0}
        mu = robochaos.orbit(pd, p, list(branch.states[j]), transient_periods=0).multipliers
        assert (np.max(np.abs(mu)) - 1) * side > 0, (branch.values[j], mu)


def test_the_parameter_derivative_from_one_flow_holds_on_a_strongly_unstable_orbit(pd):
    """G_p integrated with the variational equations (engine flow_p) against central differences of
    G by tight plain flows: on the PD robot's unstable symmetric orbit at Kv = 1.59 (a multiplier
    46) it is right to 1e-6, where the difference of a plain flow at p + h and the variational
    flow's G at p (parameter_derivative "difference") is off by more than 1 %: the two flows' G
    differ by their integration errors, over h = 1.6e-7."""
    from robochaos.runtime.continuation.arclength import PseudoArclength

    (branch,) = robochaos.continuation(pd, "Kv", (4.0, 1.6), {"Kp": 54.0, "Omega": 2.0}, switch=False, ds_max=0.2)
    x, p = np.asarray(branch.states[-1]), branch.values[-1]
    assert np.max(np.abs(branch.spectra[-1])) > 20
    problem = OrbitProblem(pd, "Kv", {"Kp": 54.0, "Omega": 2.0}, 1, {})

    def G(q):
        sh = problem.shooter(q)
        Y, *_ = pd.kernels.integrate(sh.c, x, [sh.t0, sh.t0 + sh.T], 1e-13, 1e-15)
        return Y[-1] - x

    H = 1e-5
    want = (G(p + H) - G(p - H)) / (2 * H)
    errors = {}
    for how in ("flow", "difference"):
        Gp = PseudoArclength(problem, {"parameter_derivative": how}).jacobian(x, p)[1][:, -1]
        errors[how] = np.max(np.abs(Gp - want)) / np.max(np.abs(want))
    assert errors["flow"] < 1e-6 and errors["difference"] > 1e-2, errors


@pytest.mark.parametrize("parameter, span", [("Kv", (4.0, 2.0)), ("Omega", (2.0, 2.6))])
def test_the_compiled_corrector_continues_the_branch_the_python_one_does(pd, parameter, span):
    """The corrector's Newton in the engine (`corrector` "compiled", the default) against the same
    iterations in Python over the flows: the same points, iterations and events on the PD robot in
    Kv (through its pitchfork) and in Omega (the period moving with the parameter); LAPACK's solve
    and the engine's LU differ in the last bits only. The compiled corrector's points are described
    from the samples of its last flow, the Python one's by their own flows: the same harmonics,
    amplitudes and symmetry."""
    fixed = {"Kp": 54.0, "Kv": 4.0, "Omega": 2.0}
    fixed.pop(parameter)
    runs = [
        robochaos.continuation(pd, parameter, span, fixed, corrector=how, max_branches=1, max_points=100)[0]
        for how in ("compiled", "python")
    ]
    compiled, python = runs
    assert len(compiled.values) == len(python.values) > 10 and compiled.iterations == python.iterations
    np.testing.assert_allclose(compiled.values, python.values, rtol=1e-9)
    np.testing.assert_allclose(np.array(compiled.states), np.array(python.states), atol=1e-8)
    assert [e.kind for e in compiled.events] == [e.kind for e in python.events]
    for a, b in zip(compiled.events, python.events):
        assert a.value == pytest.approx(b.value, rel=1e-8)
    if parameter == "Kv":
        assert [e.kind for e in compiled.events] == ["pitchfork"]
    assert compiled.symmetric == python.symmetric and all(compiled.symmetric)
    np.testing.assert_allclose(np.array(compiled.harmonics), np.array(python.harmonics), atol=1e-8)
    np.testing.assert_allclose(np.array(compiled.amplitude), np.array(python.amplitude), atol=1e-8)


def test_period_k_branches_are_shot_in_k_segments_and_find_single_shootings_events(user_model):
    """The driven pendulum's cascade (Baker and Gollub's, as in tests/test_orbits.py): the compiled
    corrector shoots its period-2, -4 and -8 branches in one segment a forcing period, the
    segments' starts predicted along the branch's tangent; the events are single shooting's
    (`corrector` "python") to 1e-7, in fewer Newton iterations, and a point of each branch is the
    orbit plain shooting finds from it, its harmonics (from the segments' samples) those of its
    own flow."""
    pendulum = user_model("pendulum")
    runs = {
        how: robochaos.continuation(pendulum, "g", (0.9, 1.09), start=[0.1, 0.0], max_branches=5, corrector=how)
        for how in ("compiled", "python")
    }
    segmented, single = runs["compiled"], runs["python"]
    assert [b.period_multiple for b in segmented] == [b.period_multiple for b in single] == [1, 1, 2, 4, 8]
    for a, b in zip(segmented, single):
        assert [e.kind for e in a.events] == [e.kind for e in b.events]
        np.testing.assert_allclose([e.value for e in a.events], [e.value for e in b.events], atol=1e-7)
    assert sum(sum(b.iterations) for b in segmented[2:]) < 0.85 * sum(sum(b.iterations) for b in single[2:])
    for b in segmented[2:]:
        i, k = len(b.values) // 2, b.period_multiple
        orbit = robochaos.orbit(pendulum, {"g": b.values[i]}, b.states[i], period_multiple=k, transient_periods=0)
        assert orbit.ok and np.max(np.abs(orbit.state - b.states[i])) < 1e-7
        own = OrbitProblem(pendulum, "g", {}, k, {}).describe(b.states[i], b.values[i])  # by its own flows
        np.testing.assert_allclose(own["harmonics"], b.harmonics[i], atol=1e-8)
        np.testing.assert_allclose(own["amplitude"], b.amplitude[i], atol=1e-8)
        assert own["symmetric"] == b.symmetric[i]


def test_the_compiled_corrector_releases_the_gil(pd):
    """While the engine's corrector runs in one thread, another runs Python: with a switch interval
    of 5 s, a call that held the GIL would leave the main thread nothing until it returned, as a
    builtin's long C loop (sum over a range) does."""
    c = pd.constants({"Kp": 54.0, "Kv": 4.0})
    orbit = robochaos.orbit(pd, {"Kp": 54.0, "Kv": 4.0})
    z, v = np.append(orbit.state, 4.0), np.append(np.zeros(4), 1.0)
    kw = dict(rtol=1e-10, atol=1e-12, tol=1e-9, noise_share=100.0, max_iter=8, fd_step=1e-7, segments=1)
    corrector = lambda: pd.kernels.arclength_correct(c, pd.parameter_names.index("Kv"), 0.0, 0.0, 40, z, v, **kw)  # noqa: E731
    assert _main_thread_count_while(corrector) > 1000
    assert _main_thread_count_while(lambda: sum(range(10**7))) < 100


def _main_thread_count_while(work) -> int:
    """How often the main thread went round a loop while `work` ran in another thread (the switch
    interval 5 s: a thread holding the GIL keeps it that long)."""
    import sys
    import threading

    entered = threading.Event()

    def run():
        entered.set()
        work()

    interval = sys.getswitchinterval()
    sys.setswitchinterval(5.0)
    try:
        worker = threading.Thread(target=run)
        worker.start()
        entered.wait()
        count = 0
        while worker.is_alive():
            count += 1
        worker.join()
    finally:
        sys.setswitchinterval(interval)
    return count


def test_the_parameter_derivative_counts_a_period_that_moves_with_the_parameter(user_model):
    """The forced Van der Pol oscillator's period 2 pi / Omega moves with Omega: G_p in Omega is the
    flow's derivative plus f times k dT/dOmega, against central differences of G, each at its own
    period (k = 2, a locked orbit); the preview's flow_p is the compiled one bit for bit."""
    from robochaos.runtime import preview

    model = user_model("vanderpol")
    fixed = {"mu": 0.2, "F": 1.0}
    orb = robochaos.orbit(model, {**fixed, "Omega": 1.0})
    assert orb.ok
    problem = OrbitProblem(model, "Omega", fixed, 2, {})
    x = orb.state

    def G(q):
        sh = problem.shooter(q)
        Y, *_ = model.kernels.integrate(sh.c, x, [sh.t0, sh.t0 + 2 * sh.T], 1e-13, 1e-15)
        return Y[-1] - x

    H, h = 1e-5, 1e-7
    want = (G(1.0 + H) - G(1.0 - H)) / (2 * H)
    got = problem.augmented(x, 1.0, h)[1][:, -1]
    assert np.max(np.abs(got - want)) < 1e-6 * np.max(np.abs(want)), (got, want)
    c, cp = model.constants({**fixed, "Omega": 1.0}), model.constants({**fixed, "Omega": 1.0 + h})
    python = preview.load(model.directory, len(model.params), model.name)
    args = (c, cp, h, x, 0.0, 4 * np.pi)
    for a, b in zip(model.kernels.flow_p(*args, rtol=1e-10, atol=1e-12), python.flow_p(*args, rtol=1e-10, atol=1e-12)):
        np.testing.assert_array_equal(a, b)


def test_switched_branches_on_threads_are_the_ones_on_one_thread(user_model):
    """The driven pendulum's cascade with each switched branch started as soon as its event is
    located, and the events' normal forms beside them, on two threads: the same branches in the
    same order with the same normal forms, bit for bit, as one thread's breadth-first run (each
    branch's continuation depends only on its event), and a cap of three branches takes the first
    three of that order."""
    pendulum = user_model("pendulum")
    runs = {
        threads: robochaos.continuation(pendulum, "g", (0.9, 1.09), start=[0.1, 0.0], max_branches=5, threads=threads)
        for threads in (1, 2)
    }
    one, two = runs[1], runs[2]
    assert [b.period_multiple for b in one] == [b.period_multiple for b in two] == [1, 1, 2, 4, 8]
    for a, b in zip(one, two):
        assert a.values == b.values and a.iterations == b.iterations
        np.testing.assert_array_equal(np.array(a.states), np.array(b.states))
        assert [(e.kind, e.value, e.coefficient, e.criticality) for e in a.events] == [
            (e.kind, e.value, e.coefficient, e.criticality) for e in b.events
        ]
        assert all(e.criticality for e in b.events)  # the normal forms computed beside the branches, filled in
    capped = robochaos.continuation(pendulum, "g", (0.9, 1.09), start=[0.1, 0.0], max_branches=3, threads=2)
    assert [b.values for b in capped] == [b.values for b in one[:3]]


def test_the_gate_hands_its_slots_to_the_deepest_waiter_first():
    """pool.Gate: with one slot held, callers of priority 0, 2, 1 (queued in that order) get their
    turns 2, 1, 0; equal priorities keep their order."""
    import threading
    import time

    from robochaos.runtime.continuation.pool import Gate

    gate, order = Gate(1), []
    release = threading.Event()

    def holder():
        with gate.turn(0):
            release.wait(5)

    def waiter(priority, name):
        with gate.turn(priority):
            order.append(name)

    first = threading.Thread(target=holder)
    first.start()
    time.sleep(0.05)
    threads = []
    for priority, name in ((0, "a"), (2, "b"), (1, "c"), (2, "d")):
        threads.append(threading.Thread(target=waiter, args=(priority, name)))
        threads[-1].start()
        time.sleep(0.05)  # queued in this order
    release.set()
    for t in [first, *threads]:
        t.join(5)
    assert order == ["b", "d", "c", "a"]


def test_an_interrupted_continuation_stops_its_branches_on_threads(user_model, monkeypatch):
    """An interrupt while the switched branches run on the pool (here as the first branch is
    handed out) closes the gate: the branches still running stop at their next correction
    (Stopped) rather than running to their ends, the interrupt reaches the caller, and a closed
    gate refuses a waiting turn too."""
    import threading

    from robochaos.runtime.continuation import pool

    gates = []
    handed = pool.BranchPool._handed

    def interrupted(self, key, branch):
        gates.append(self.gate)
        if key == ():
            raise KeyboardInterrupt
        return handed(self, key, branch)

    monkeypatch.setattr(pool.BranchPool, "_handed", interrupted)
    pendulum = user_model("pendulum")
    with pytest.raises(KeyboardInterrupt):
        robochaos.continuation(pendulum, "g", (0.9, 1.09), start=[0.1, 0.0], max_branches=5, threads=2)
    (gate,) = gates
    assert gate.closed
    with pytest.raises(pool.Stopped):
        with gate.turn(0):
            pass
    g = pool.Gate(1)
    outcome = []

    def wait():
        try:
            with g.turn(0):
                outcome.append("turn")
        except pool.Stopped:
            outcome.append("stopped")

    with g.turn(0):
        waiter = threading.Thread(target=wait)
        waiter.start()
        g.close()
        waiter.join(5)
    assert outcome == ["stopped"]
