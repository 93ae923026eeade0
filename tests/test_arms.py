"""Serial arms from a DH table (derive/arms.py): the planar 2R robot in both DH conventions is the
paper's (eq. 1 with the physics' I2, Table 1's symbols), and a spatial three-joint arm with a
prismatic joint, gravity and a geared motor matches an independent recursive Newton-Euler
(Luh, Walker and Paul's, written below in numpy on the same DH transforms) at random states."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from references import I1, I2, TABLE, l1, l2, m1, m2, planar_2r, r1, r2

from robochaos.derive.arms import Link, SerialArm, arm_system
from robochaos.derive.system import Parameter, SystemDefinitionError


@pytest.mark.parametrize("convention", ["standard", "modified"])
def test_the_planar_2r_arm_is_the_papers(convention):
    arm = planar_2r(convention)
    q1, q2 = arm.q
    dq1, dq2 = arm.dq
    c = sp.cos(q2)
    expected = sp.Matrix(
        [
            [m1 * r1**2 + I1 + m2 * (l1**2 + r2**2 + 2 * l1 * r2 * c) + I2, m2 * (r2**2 + l1 * r2 * c) + I2],
            [m2 * (r2**2 + l1 * r2 * c) + I2, m2 * r2**2 + I2],
        ]
    )
    M = arm.mass_matrix()
    assert sp.simplify(M - expected) == sp.zeros(2, 2)
    h = m2 * l1 * r2 * sp.sin(q2)  # eq. 1's Coriolis and centripetal terms
    assert sp.simplify(arm.coriolis(M) - sp.Matrix([-h * (2 * dq1 + dq2) * dq2, h * dq1**2])) == sp.zeros(2, 1)
    assert arm.gravity_torques() == sp.zeros(2, 1)  # the horizontal plane


@pytest.mark.parametrize("convention", ["standard", "modified"])
def test_the_recursion_holds_relative_angles(convention):
    """In each body's own frame the planar arm's first angle drops out of M and of c (it turns the
    whole arm in its plane): the expressions the kernels evaluate hold q2 alone, where a
    base-frame recursion holds cos(q1) and sin(q1) that cancel only numerically."""
    arm = planar_2r(convention)
    assert arm.q[0] not in arm.mass_matrix().free_symbols | arm.inverse_dynamics([0, 0]).free_symbols
    assert arm.q[1] in arm.mass_matrix().free_symbols


def test_arm_system_cancels_a_centre_of_mass_measured_from_the_link_s_far_end():
    """Standard DH puts link i's centre at r_i - l_i in its frame: expanded, the terms in l2 cancel
    (derive/arms.py _compact), so arm_system's mass block and bias are the textbook's terms, as
    the kernels then evaluate them (l2 appears nowhere)."""
    arm = planar_2r("standard")
    system = arm_system(arm, "compact2r", [Parameter(s, v) for s, v in TABLE.items()])
    (q2,), (dq1, dq2) = arm.q[1:], arm.dq
    M = sp.Matrix(system.mass)[2:4, 2:4]
    assert M[1, 1] == I2 + m2 * r2**2 and M[0, 1] == sp.expand(I2 + m2 * r2**2 + l1 * m2 * r2 * sp.cos(q2))
    assert l2 not in sp.Matrix(system.mass).free_symbols | sp.Matrix(system.rhs).free_symbols
    h = m2 * l1 * r2 * sp.sin(q2)
    tau = sp.Matrix(system.rhs[2:4]) + sp.Matrix([-h * (2 * dq1 + dq2) * dq2, h * dq1**2])  # (tau - c) + c
    assert not sp.expand(tau).has(sp.sin(q2))


def test_a_float_right_angle_is_exact():
    """cos(math.pi / 2) is 6e-17, not 0: a DH twist or offset within 1e-12 of a multiple of pi/2
    is taken as that multiple exactly, so no dead term rides through the expressions; any other
    angle stays as given."""
    bodies = [
        {"a": 0.1, "d": 0.3, "mass": 1.0, "com": (0.05, 0.01, 0), "inertia": (0.1, 0.2, 0.3, 0, 0, 0)},
        {"a": 0.2, "mass": 2.0, "com": (0.1, 0, 0.02), "inertia": (0.1, 0.1, 0.2, 0.01, 0, 0)},
    ]

    def arm(right, theta):
        return SerialArm(
            [Link(alpha=right, theta=theta, **bodies[0]), Link(alpha=-right, theta=-2 * theta, **bodies[1])],
            gravity=(0, 0, -9.81),
        )

    floats, exact = arm(math.pi / 2, -math.pi), arm(sp.pi / 2, -sp.pi)
    accelerations = sp.symbols("a1:3")
    assert floats.mass_matrix() == exact.mass_matrix()
    assert floats.inverse_dynamics(accelerations) == exact.inverse_dynamics(accelerations)
    assert not floats.mass_matrix().atoms(sp.Float) & {sp.Float(math.cos(math.pi / 2))}
    skew = arm(0.3, 0.0)
    assert sp.Float(math.cos(0.3)) in skew.mass_matrix().atoms(sp.Float) | skew.inverse_dynamics([0, 0]).atoms(sp.Float)


def _dh(a, alpha, d, theta):
    ca, sa, ct, st = np.cos(alpha), np.sin(alpha), np.cos(theta), np.sin(theta)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])


def rnea(rows, q, dq, ddq, gravity):
    """Joint torques of a standard-DH arm by the recursive Newton-Euler algorithm, in base-frame
    vectors: rows of (a, alpha, d, theta, joint, mass, com, inertia, rotor N^2 J_m)."""
    n = len(rows)
    T, frames = np.eye(4), [np.eye(4)]
    for (a, alpha, d, theta, joint, *_), qi in zip(rows, q):
        T = T @ _dh(a, alpha, d + (qi if joint == "prismatic" else 0), theta + (qi if joint == "revolute" else 0))
        frames.append(T)
    w, dw, acc = np.zeros(3), np.zeros(3), -np.asarray(gravity, float)  # the base accelerates against gravity
    kinematics = []
    for i, (_, _, _, _, joint, mass, com, inertia, _) in enumerate(rows):
        z, o0, o1 = frames[i][:3, 2], frames[i][:3, 3], frames[i + 1][:3, 3]
        if joint == "revolute":
            dw = dw + z * ddq[i] + np.cross(w, z * dq[i])
            w = w + z * dq[i]
        r = o1 - o0
        acc = acc + np.cross(dw, r) + np.cross(w, np.cross(w, r))
        if joint == "prismatic":
            acc = acc + 2 * np.cross(w, z * dq[i]) + z * ddq[i]
        R = frames[i + 1][:3, :3]
        pc = (frames[i + 1] @ np.array([*com, 1.0]))[:3]
        ac = acc + np.cross(dw, pc - o1) + np.cross(w, np.cross(w, pc - o1))
        kinematics.append((z, o0, o1, pc, ac, w.copy(), dw.copy(), R @ inertia @ R.T, mass))
    f_next, n_next, tau = np.zeros(3), np.zeros(3), np.zeros(n)
    for i in reversed(range(n)):
        z, o0, o1, pc, ac, w, dw, Ib, mass = kinematics[i]
        f = f_next + mass * ac
        moment = n_next - np.cross(o0 - pc, f) + np.cross(o1 - pc, f_next) + Ib @ dw + np.cross(w, Ib @ w)
        tau[i] = z @ (moment if rows[i][4] == "revolute" else f) + rows[i][8] * ddq[i]
        f_next, n_next = f, moment
    return tau


def spatial_rows(rng):
    """A spatial three-joint arm (revolute, prismatic, revolute; standard DH) with random masses,
    centres of mass and inertia tensors, and a geared motor on joint 3 (N = 50, J_m = 2e-5)."""
    rows = []
    for a, alpha, d, theta, joint in ((0.1, np.pi / 2, 0.3, 0.0, "revolute"), (0.0, -np.pi / 2, 0.2, 0.4, "prismatic"),
                                      (0.25, 0.3, 0.05, 0.0, "revolute")):  # fmt: skip
        A = rng.normal(size=(3, 3))
        inertia = A @ A.T * 0.05 + 0.01 * np.eye(3)  # symmetric positive definite
        rows.append([a, alpha, d, theta, joint, rng.uniform(0.5, 3), rng.uniform(-0.1, 0.1, 3), inertia, 0.0])
    rows[2][8] = 50.0**2 * 2e-5  # a geared motor on joint 3: N = 50, J_m = 2e-5 kg m^2
    return rows


def spatial_arm(rows, gravity) -> SerialArm:
    links = [
        Link(a=a, alpha=alpha, d=d, theta=theta, joint=joint, mass=mass, com=tuple(com),
             inertia=sp.Matrix(inertia), motor_inertia=2e-5 if k == 2 else 0, gear_ratio=50 if k == 2 else 1)
        for k, (a, alpha, d, theta, joint, mass, com, inertia, _) in enumerate(rows)
    ]  # fmt: skip
    return SerialArm(links, "standard", gravity)


def _pinocchio(rows, gravity):
    """The arm of DH `rows` (spatial_rows' layout) built in Pinocchio: each joint about (or along)
    z of the frame before, the body in its own DH frame, the motor as the joint's armature."""
    import pinocchio as pin

    model, parent, placement = pin.Model(), 0, pin.SE3.Identity()
    for k, (a, alpha, d, theta, joint, mass, com, inertia, armature) in enumerate(rows):
        joint_model = pin.JointModelRZ() if joint == "revolute" else pin.JointModelPZ()
        jid = model.addJoint(parent, joint_model, placement, f"j{k + 1}")
        post = pin.SE3(_dh(a, alpha, d, theta))
        model.appendBodyToJoint(jid, pin.Inertia(mass, np.asarray(com), inertia), post)
        model.armature[k] = armature
        parent, placement = jid, post
    model.gravity.linear = np.array(gravity)
    return model


def test_a_spatial_arm_matches_recursive_newton_euler():
    rng = np.random.default_rng(7)
    gravity = (0.0, 0.0, -9.81)
    rows = spatial_rows(rng)
    arm = spatial_arm(rows, gravity)
    M = arm.mass_matrix()
    args = (*arm.q, *arm.dq)
    fM = sp.lambdify(arm.q, M, "numpy")
    fc = sp.lambdify(args, arm.coriolis(M), "numpy")
    fg = sp.lambdify(arm.q, arm.gravity_torques(), "numpy")
    for _ in range(5):
        q, dq, ddq = rng.uniform(-1.5, 1.5, 3), rng.uniform(-2, 2, 3), rng.uniform(-3, 3, 3)
        Mq = np.array(fM(*q), float)
        np.testing.assert_allclose(Mq, Mq.T, rtol=1e-13, atol=1e-13)
        assert np.all(np.linalg.eigvalsh(Mq) > 0)
        lagrange = Mq @ ddq + np.ravel(fc(*q, *dq)) + np.ravel(fg(*q))
        np.testing.assert_allclose(lagrange, rnea(rows, q, dq, ddq, gravity), rtol=1e-10, atol=1e-10)


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda: SerialArm([]), "at least one link"),
        (lambda: SerialArm([Link()], convention="craig"), "convention must be one of standard, modified"),
        (lambda: SerialArm([Link(joint="spherical")]), "joint 1 must be one of revolute, prismatic"),
        (lambda: SerialArm([Link(inertia=(1, 2))]).mass_matrix(), "a 3 x 3 matrix or six numbers"),
        (lambda: SerialArm([Link()], gravity=(0, -9.81)), "gravity is a 3-vector"),
        (lambda: _arm(saturation=10.0, clip="hard"), "clip must be one of smooth, exact, got 'hard'"),
        (lambda: _arm(sampling="foh"), "sampling must be one of None, zoh, zoh_delay, got 'foh'"),
        (lambda: _arm(friction=[None]), "2 joints need one friction law each"),
        (lambda: _arm(saturation=(1.0, 2.0, 3.0)), "2 joints need one torque limit each"),
        (lambda: _arm(escape_rate=0.0), r"escape_rate must be positive \(math.inf: no bound\), got 0.0"),
    ],
)
def test_bad_arm_descriptions_are_named(make, message):
    with pytest.raises(SystemDefinitionError, match=message):
        make()


def test_the_dh_built_2r_under_pd_is_the_papers_pd_model(rng):
    """arm_system (PD) of the 2R arm from its DH table, with the paper's feed-forward and one gain pair
    for both joints, against the built-in `pd` model (non-dimensional, tau = Omega t, torques over
    Omega^2 (m2 r2^2 + I2)): q'' = Omega^2 theta'' at q = theta, q' = Omega theta', t = tau / Omega."""
    from robochaos.derive.arms import arm_system
    from robochaos.derive.models import pd as pd_model
    from robochaos.derive.system import Parameter

    arm = planar_2r("standard")
    system = arm_system(arm, "dh2r", [Parameter(s, v) for s, v in TABLE.items()], feedforward=True, symmetric=True)
    builtin = pd_model.system
    rhs = sp.Matrix(builtin.rhs)
    for symbol, expr in reversed(builtin.derived):  # the derived constants into the equations
        rhs = rhs.subs(symbol, expr)
    values = {str(k): v for k, v in TABLE.items()}
    for _ in range(5):
        Kp, Kv, Omega = rng.uniform(10, 80), rng.uniform(0.2, 5), rng.uniform(0.5, 3)
        t = rng.uniform(0, 10)
        state = rng.uniform(-2, 2, 4)
        mine = {**values, "Kp1": Kp, "Kp2": Kp, "Kv1": Kv, "Kv2": Kv, "A1": np.pi / 2, "A2": np.pi / 4, "Omega": Omega}
        mine.update({"t": t, **{str(s): v for s, v in zip(system.states, state)}})
        dh = np.array([float(e.subs({s: mine[str(s)] for s in e.free_symbols})) for e in system.explicit_rhs()])
        theirs = {**{str(k): v for k, v in TABLE.items()}, "Kp": Kp, "Kv": Kv, "Omega": Omega, "Af1": np.pi / 2,
                  "Af2": np.pi / 4, "tau": Omega * t, "theta1": state[0], "theta2": state[1],
                  "dtheta1": state[2] / Omega, "dtheta2": state[3] / Omega}  # fmt: skip
        sub = {s: theirs[str(s)] for s in rhs.free_symbols}
        paper = np.array([float(e.subs(sub).evalf()) for e in rhs])
        np.testing.assert_allclose(dh[:2], state[2:], rtol=1e-14)
        np.testing.assert_allclose(dh[2:], Omega**2 * paper[2:], rtol=1e-10)


def test_every_command_runs_on_the_dh_built_arm():
    """The DH-built 2R under PD compiles and runs like any system: its period-1 orbit's Floquet
    multipliers are the built-in model's (a time scaling leaves a period map's multipliers as they
    are), its largest Lyapunov exponent Omega times the built-in's (per second against per tau)."""
    import robochaos
    from robochaos.derive.arms import arm_system
    from robochaos.derive.system import Parameter

    arm = planar_2r("standard")
    system = arm_system(arm, "dh2r_pd", [Parameter(s, v) for s, v in TABLE.items()], feedforward=True, symmetric=True)
    gains = {"Kp1": 54.0, "Kp2": 54.0, "Kv1": 4.0, "Kv2": 4.0}
    mine, theirs = robochaos.orbit(system, gains), robochaos.orbit("pd", {"Kp": 54, "Kv": 4})
    assert mine.ok and mine.symmetric and mine.period == pytest.approx(np.pi)  # 2 pi / Omega, Omega = 2
    np.testing.assert_allclose(np.sort_complex(mine.multipliers), np.sort_complex(theirs.multipliers), atol=1e-7)
    np.testing.assert_allclose(mine.state[:2], theirs.state[:2], atol=1e-7)  # the same angles at t0 = 0
    np.testing.assert_allclose(mine.state[2:], 2.0 * theirs.state[2:], atol=1e-6)  # q' = Omega theta'
    fast = robochaos.lyapunov(system, gains, t_end=1100.0, transient=100.0)  # seconds: 2200 and 200 tau
    slow = robochaos.lyapunov("pd", {"Kp": 54, "Kv": 4})
    assert fast.verdict == slow.verdict == "stable"  # both end on the orbit: its Floquet exponents
    np.testing.assert_allclose(fast.exponents, 2.0 * np.array(slow.exponents), rtol=1e-5, atol=1e-7)


def _numeric(system, values):
    """The System's rhs as a function of (t, state) at the parameter values (by name)."""
    symbols = [p.symbol for p in system.parameters]
    f = sp.lambdify((system.time, system.states, symbols), list(system.explicit_rhs()), "numpy")
    vector = [values.get(str(s), p.default) for s, p in zip(symbols, system.parameters)]
    return lambda t, y: np.array(f(t, y, vector), dtype=float)


def test_computed_torque_with_an_exact_model_makes_the_error_linear(rng):
    """tau = M^(q'' _d + Kv e' + Kp e) + c^ + g^ with M^ = M: e'' + Kv e' + Kp e = 0 exactly (the
    closed form), here with gravity in the plane of motion; a 30 % error in m2's estimate breaks it."""
    from robochaos.derive.arms import arm_system
    from robochaos.derive.system import Parameter

    arm = planar_2r("standard")
    arm = SerialArm(arm.links, "standard", gravity=(0, -9.81, 0))  # a vertical plane
    system = arm_system(arm, "ct2r", [Parameter(s, v) for s, v in TABLE.items()], controller="computed_torque",
                        mismatch=[m2])  # fmt: skip
    Kp, Kv, A, Om = 30.0, 4.0, (np.pi / 2, np.pi / 4), 2.0
    values = {"Kp1": Kp, "Kp2": Kp, "Kv1": Kv, "Kv2": Kv, "Omega": Om}
    exact, wrong = _numeric(system, values), _numeric(system, {**values, "e_m2": 0.3})
    for _ in range(5):
        t, y = rng.uniform(0, 5), rng.uniform(-2, 2, 4)
        qd = np.array(A) * np.sin(Om * t)
        dqd, ddqd = np.array(A) * Om * np.cos(Om * t), -np.array(A) * Om**2 * np.sin(Om * t)
        e, de = qd - y[:2], dqd - y[2:]
        np.testing.assert_allclose(ddqd - exact(t, y)[2:], -(Kv * de + Kp * e), rtol=1e-10, atol=1e-10)
        assert np.max(np.abs(ddqd - wrong(t, y)[2:] + (Kv * de + Kp * e))) > 1e-3


def test_pid_adds_the_errors_integrals_and_saturation_bounds_the_torque(rng):
    from robochaos.derive.arms import arm_system
    from robochaos.derive.system import Parameter

    arm = planar_2r("standard")
    params = [Parameter(s, v) for s, v in TABLE.items()]
    pid = arm_system(arm, "pid2r", params, controller="pid", saturation=(40.0, 15.0))
    assert [str(s) for s in pid.states[4:]] == ["z1", "z2"]
    f = _numeric(pid, {})
    M = sp.lambdify(arm.q, arm.mass_matrix().subs(TABLE), "numpy")
    cor = sp.lambdify((*arm.q, *arm.dq), arm.coriolis().subs(TABLE), "numpy")
    for _ in range(5):
        t, y = rng.uniform(0, 5), rng.uniform(-3, 3, 6) * np.array([1, 1, 1, 1, 10, 10])  # errors large
        dy = f(t, y)
        e = np.array([np.pi / 2, np.pi / 4]) * np.sin(2 * t) - y[:2]
        np.testing.assert_allclose(dy[4:], e, rtol=1e-14)  # z' = e
        tau = np.array(M(*y[:2]), float) @ dy[2:4] + np.ravel(cor(*y[:4]))  # the torque applied
        assert np.all(np.abs(tau) <= np.array([40.0, 15.0]) * (1 + 1e-12))  # tanh reaches the limit in floats


def _arm(**options):
    from robochaos.derive.arms import arm_system
    from robochaos.derive.system import Parameter

    return arm_system(planar_2r("standard"), "arm2r", [Parameter(s, v) for s, v in TABLE.items()], **options)


def test_an_arm_escapes_past_a_hundred_times_its_fastest_desired_rate():
    """The default escape bound on each joint rate: 1000 max_i |A_i| Omega at the defaults (pi/2 at
    2 rad/s: 1000 pi), at least 1000; a number overrides it, math.inf declares none."""
    dq1, dq2 = planar_2r("standard").dq
    assert dict(_arm().escape) == pytest.approx({str(dq1): 1000 * np.pi, str(dq2): 1000 * np.pi})
    assert dict(_arm(frequency=0.1).escape) == pytest.approx({str(dq1): 1000.0, str(dq2): 1000.0})
    assert dict(_arm(escape_rate=40.0).escape) == {str(dq1): 40.0, str(dq2): 40.0}
    assert _arm(escape_rate=math.inf).escape == ()


def test_an_exact_clip_and_a_friction_law_per_joint(rng):
    """clip="exact": the torque applied is min(max(Kp e + Kv e', -L), L) itself (tanh's would be
    below it); friction on joint 1 only where the list says so."""
    from robochaos.derive.arms import Friction

    system = _arm(saturation=(40.0, 15.0), clip="exact", friction=[Friction(viscous=0.5), None])
    f = _numeric(system, {})
    arm = planar_2r("standard")
    M = sp.lambdify(arm.q, arm.mass_matrix().subs(TABLE), "numpy")
    cor = sp.lambdify((*arm.q, *arm.dq), arm.coriolis().subs(TABLE), "numpy")
    saturated = 0
    for _ in range(10):
        t, y = rng.uniform(0, 5), rng.uniform(-3, 3, 4)
        e = np.array([np.pi / 2, np.pi / 4]) * np.sin(2 * t) - y[:2]
        de = np.array([np.pi / 2, np.pi / 4]) * 2 * np.cos(2 * t) - y[2:]
        law = 54.0 * e + 1.0 * de
        applied = np.array(M(*y[:2]), float) @ f(t, y)[2:] + np.ravel(cor(*y)) + [0.5 * y[2], 0.0]
        np.testing.assert_allclose(applied, np.clip(law, [-40.0, -15.0], [40.0, 15.0]), rtol=1e-11, atol=1e-11)
        saturated += int(np.any(np.abs(law) > [40.0, 15.0]))
    assert saturated >= 3


def test_shared_gains_are_one_parameter_for_every_joint(rng):
    """shared_gains: the parameters Kp, Kv (Ki) once, and the same dynamics as per-joint gains
    set equal."""
    shared, each = _arm(controller="pid", shared_gains=True), _arm(controller="pid")
    names = [str(p.symbol) for p in shared.parameters]
    assert {"Kp", "Kv", "Ki"} <= set(names) and not {"Kp1", "Kv2", "Ki1"} & set(names)
    f = _numeric(shared, {"Kp": 30.0, "Kv": 2.0, "Ki": 5.0})
    g = _numeric(each, {"Kp1": 30.0, "Kp2": 30.0, "Kv1": 2.0, "Kv2": 2.0, "Ki1": 5.0, "Ki2": 5.0})
    for _ in range(3):
        t, y = rng.uniform(0, 5), rng.uniform(-2, 2, 6)
        np.testing.assert_allclose(f(t, y), g(t, y), rtol=1e-12)


def test_sampled_pid_holds_the_torque_and_sums_the_errors():
    """sampling="zoh_delay" under PID: states (q, q', z, u, p); at a sample u takes the waiting p,
    p the law (Kp e + Kv e' + Ki (z + h e)), z the rectangle rule's z + h e; between samples all
    three hold (rate 0) and the arm moves under u."""
    system = _arm(controller="pid", sampling="zoh_delay", sample_period=0.01)
    names = [str(s) for s in system.states]
    assert names == ["q1", "q2", "dq1", "dq2", "z1", "z2", "u1", "u2", "p1", "p2"]
    assert all(r == 0 for r in system.rhs[4:])
    update = {str(s): e for s, e in system.sampling.update}
    sym = {str(s): s for s in system.states} | {str(p.symbol): p.symbol for p in system.parameters}
    e1 = sym["A1"] * sp.sin(sym["Omega"] * system.time) - sym["q1"]
    de1 = sp.diff(e1, system.time) - sym["dq1"]  # q1's rate is the state dq1
    law = sym["Kp1"] * e1 + sym["Kv1"] * de1 + sym["Ki1"] * (sym["z1"] + sym["h"] * e1)
    assert sp.simplify(update["u1"] - sym["p1"]) == 0 and sp.simplify(update["p1"] - law) == 0
    assert sp.simplify(update["z1"] - (sym["z1"] + sym["h"] * e1)) == 0
    assert system.sampling.discarded() == tuple(sym[k] for k in ("u1", "u2"))
    assert next(p.default for p in system.parameters if str(p.symbol) == "h") == 0.01


def test_friction_dissipates_what_the_work_balance_says():
    """Over one period of a PD-driven planar arm with viscous, Coulomb and Stribeck friction: the
    kinetic energy's change equals the controller's work less the friction's (the Coriolis terms
    do none), each integral by Simpson's rule on the compiled run's dense samples."""
    from scipy.integrate import simpson

    import robochaos
    from robochaos.derive.arms import Friction, arm_system
    from robochaos.derive.system import Parameter

    arm = planar_2r("standard")
    friction = Friction(viscous=0.5, coulomb=2.0, static=3.0, stribeck_rate=0.2, eps=1e-2)
    system = arm_system(arm, "fric2r", [Parameter(s, v) for s, v in TABLE.items()], friction=friction)
    T = np.pi  # Omega = 2
    t = np.linspace(0, T, 20001)
    run = robochaos.trajectory(system, t, {"Kp1": 54, "Kp2": 54, "Kv1": 1, "Kv2": 1}, rtol=1e-11, atol=1e-12)
    q, dq = run.y[:, :2], run.y[:, 2:]
    M = sp.lambdify(arm.q, arm.mass_matrix().subs(TABLE), "numpy")
    energy = [0.5 * v @ np.array(M(*x), float) @ v for x, v in zip(q, dq)]
    e, de = (
        np.array([np.pi / 2, np.pi / 4]) * np.sin(2 * t)[:, None] - q,
        np.array([np.pi / 2, np.pi / 4]) * 2 * np.cos(2 * t)[:, None] - dq,
    )
    tau = 54 * e + 1 * de
    v = sp.Symbol("v", real=True)
    lost = sp.lambdify(v, friction.torque(v), "numpy")(dq)
    work = simpson(np.sum(tau * dq, axis=1), x=t)
    dissipated = simpson(np.sum(lost * dq, axis=1), x=t)
    assert dissipated > 0.1  # friction takes energy out
    assert energy[-1] - energy[0] == pytest.approx(work - dissipated, rel=1e-6, abs=1e-6)


def test_the_planar_3r_from_its_dh_table_is_the_examples():
    """examples/robot3r.py writes its 3R arm's kinetic energy by hand in coordinates (repeated
    here without its sp.simplify, whose time depends on sympy's cache: minutes in one test run);
    the same arm from a modified DH table (frame i at joint i) has the same M(q) and Coriolis
    torques at random states and arms."""
    q = sp.symbols("theta1:4", real=True)
    dq = sp.symbols("dtheta1:4", real=True)
    m, r, inertia = (
        sp.symbols("m1:4", positive=True),
        sp.symbols("r1:4", positive=True),
        sp.symbols("I1:4", positive=True),
    )
    l = sp.symbols("l1:3", positive=True)
    phi = [sum(q[: i + 1]) for i in range(3)]  # the example's absolute link angles
    dphi = [sum(dq[: i + 1]) for i in range(3)]
    T = sp.Integer(0)
    for i in range(3):
        x = sum(l[j] * sp.cos(phi[j]) for j in range(i)) + r[i] * sp.cos(phi[i])
        y = sum(l[j] * sp.sin(phi[j]) for j in range(i)) + r[i] * sp.sin(phi[i])
        vx = sum(sp.diff(x, qj) * dqj for qj, dqj in zip(q, dq))
        vy = sum(sp.diff(y, qj) * dqj for qj, dqj in zip(q, dq))
        T += m[i] * (vx**2 + vy**2) / 2 + inertia[i] * dphi[i] ** 2 / 2
    hand_M = sp.Matrix(3, 3, lambda i, j: sp.diff(T, dq[i], dq[j]))
    hand_C = sp.Matrix(
        [
            sum(
                (sp.diff(hand_M[i, j], q[k]) - sp.diff(hand_M[j, k], q[i]) / 2) * dq[j] * dq[k]
                for j in range(3)
                for k in range(3)
            )
            for i in range(3)
        ]
    )
    links = [Link(a=([0, *l])[i], mass=m[i], com=(r[i], 0, 0), inertia=(0, 0, inertia[i], 0, 0, 0)) for i in range(3)]
    arm = SerialArm(links, "modified", q=q, dq=dq)
    M = arm.mass_matrix()

    symbols = (*q, *dq, *m, *l, *r, *inertia)
    mine = sp.lambdify(symbols, [M, arm.coriolis(M)], "numpy")
    theirs = sp.lambdify(symbols, [hand_M, hand_C], "numpy")
    rng = np.random.default_rng(3)
    for _ in range(20):  # random states and arms
        point = [*rng.uniform(-3, 3, 6), *rng.uniform(0.5, 5, 3), *rng.uniform(0.2, 1, 2), *rng.uniform(0.1, 0.5, 3),
                 *rng.uniform(0.1, 2, 3)]  # fmt: skip
        for a, b in zip(mine(*point), theirs(*point)):
            np.testing.assert_allclose(np.array(a, float), np.array(b, float), rtol=1e-12, atol=1e-12)


def test_a_spatial_arm_matches_pinocchio():
    """The same arm built in Pinocchio (a joint about z, or along it, at each DH frame k - 1, the
    DH frame k as the body's placement; the motor as the joint's armature): the mass matrix
    (CRBA), gravity and the nonlinear effects c + g (RNEA), and the forward dynamics (ABA) of the
    arm under PD control against the System's accelerations, at random states, to 1e-10."""
    import pinocchio as pin

    from robochaos.derive.arms import arm_system

    rng = np.random.default_rng(11)
    gravity = (0.0, 0.0, -9.81)
    rows = spatial_rows(rng)
    arm = spatial_arm(rows, gravity)
    model = _pinocchio(rows, gravity)
    data = model.createData()
    M = arm.mass_matrix()
    fM = sp.lambdify(arm.q, M, "numpy")
    fc = sp.lambdify((*arm.q, *arm.dq), arm.coriolis(M), "numpy")
    fg = sp.lambdify(arm.q, arm.gravity_torques(), "numpy")
    system = arm_system(arm, "spatial3", gains=(30.0, 3.0))
    rhs = sp.lambdify(
        (system.time, system.states, [p.symbol for p in system.parameters]), list(system.explicit_rhs()), "numpy"
    )
    defaults = [p.default for p in system.parameters]
    for _ in range(5):
        q, v, t = rng.uniform(-1.5, 1.5, 3), rng.uniform(-2, 2, 3), rng.uniform(0, 3)
        upper = pin.crba(model, data, q)
        np.testing.assert_allclose(
            np.triu(upper) + np.triu(upper, 1).T, np.array(fM(*q), float), rtol=1e-10, atol=1e-12
        )
        g = np.ravel(fg(*q))
        np.testing.assert_allclose(pin.computeGeneralizedGravity(model, data, q), g, rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(
            pin.nonLinearEffects(model, data, q, v), np.ravel(fc(*q, *v)) + g, rtol=1e-10, atol=1e-12
        )
        qd = np.array([np.pi / 2, np.pi / 4, np.pi / 8]) * np.sin(2 * t)
        dqd = np.array([np.pi / 2, np.pi / 4, np.pi / 8]) * 2 * np.cos(2 * t)
        tau = 30.0 * (qd - q) + 3.0 * (dqd - v)
        acc = np.array(rhs(t, [*q, *v], defaults), float)[3:]
        np.testing.assert_allclose(pin.aba(model, data, q, v, tau), acc, rtol=1e-10, atol=1e-10)


URDF = Path(__file__).with_name("systems") / "spatial3.urdf"


def test_a_urdf_arm_matches_pinocchio_reading_the_same_file():
    """tests/systems/spatial3.urdf read by robochaos (urdf_parser_py, fixed links merged) and by
    Pinocchio's own URDF parser (urdfdom, fixed links merged its way): the mass matrix, gravity,
    the nonlinear effects (the Lagrangian's) and the inverse dynamics (the Newton-Euler
    recursion's) at random states, to 1e-10. Pinocchio's continuous joint is a
    (cos, sin) pair; its copy of the file says revolute, the same motion."""
    import pinocchio as pin

    from robochaos.derive.urdf import urdf_arm

    gravity = (0.0, -1.0, -9.81)
    arm = urdf_arm(URDF, gravity=gravity)
    assert arm.joint_names == ("shoulder", "elbow", "extend")
    assert [link.joint for link in arm.links] == ["revolute", "revolute", "prismatic"]
    text = URDF.read_text().replace('type="continuous"', 'type="revolute"')
    text = text.replace(
        '<axis xyz="0 0.6 0.8"/>', '<axis xyz="0 0.6 0.8"/><limit effort="1" velocity="1" lower="-4" upper="4"/>'
    )
    model = pin.buildModelFromXML(text)
    assert [model.names[i] for i in range(1, model.njoints)] == list(arm.joint_names)
    model.gravity.linear = np.array(gravity)
    data = model.createData()
    M = arm.mass_matrix()
    fM = sp.lambdify(arm.q, M, "numpy")
    fc = sp.lambdify((*arm.q, *arm.dq), arm.coriolis(M), "numpy")
    fg = sp.lambdify(arm.q, arm.gravity_torques(), "numpy")
    accelerations = sp.symbols("a1:4")
    fid = sp.lambdify((*arm.q, *arm.dq, *accelerations), arm.inverse_dynamics(accelerations), "numpy")
    rng = np.random.default_rng(5)
    for _ in range(5):
        q, v = rng.uniform(-1.5, 1.5, 3), rng.uniform(-2, 2, 3)
        upper = pin.crba(model, data, q)
        np.testing.assert_allclose(
            np.array(fM(*q), float), np.triu(upper) + np.triu(upper, 1).T, rtol=1e-10, atol=1e-12
        )
        g = np.ravel(fg(*q))
        np.testing.assert_allclose(g, pin.computeGeneralizedGravity(model, data, q), rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(np.ravel(fc(*q, *v)) + g, pin.nonLinearEffects(model, data, q, v), rtol=1e-10,
                                   atol=1e-12)  # fmt: skip
        a = rng.normal(size=3)
        np.testing.assert_allclose(np.ravel(fid(*q, *v, *a)), pin.rnea(model, data, q, v, a), rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda t: t.replace('type="prismatic"', 'type="planar"'), "joint `extend` is planar"),
        (
            lambda t: t.replace(
                '<link name="camera">',
                '<link name="camera2"/><joint name="pan" type="revolute"><parent '
                'link="fore"/><child link="camera2"/><limit effort="1" velocity="1" lower="-1" upper="1"/>'
                '</joint><link name="camera">',
            ),
            "link `fore` has 2 moving joints",
        ),  # fmt: skip
        (lambda t: t.replace("<robot", "<robbot"), "cannot read the URDF"),
    ],
)
def test_a_urdf_that_is_not_a_serial_arm_is_named(change, message):
    from robochaos.derive.urdf import urdf_arm

    with pytest.raises(SystemDefinitionError, match=message):
        urdf_arm(change(URDF.read_text()))


def test_a_urdf_tip_picks_the_chain_and_motors_go_on_named_joints():
    """With two moving branches, `tip` picks one; a motor's N^2 J_m lands on its joint's diagonal."""
    from robochaos.derive.urdf import urdf_arm

    branched = URDF.read_text().replace(
        '<link name="camera">',
        '<link name="camera2"/><joint name="pan" type="revolute"><parent link="fore"/><child link="camera2"/>'
        '<limit effort="1" velocity="1" lower="-1" upper="1"/></joint><link name="camera">',
    )
    assert urdf_arm(branched, tip="tool").joint_names == ("shoulder", "elbow", "extend")
    assert urdf_arm(branched, tip="camera2").joint_names == ("shoulder", "elbow", "pan")
    plain, motor = urdf_arm(URDF), urdf_arm(URDF, motors={"elbow": (2e-4, 50)})
    difference = (motor.mass_matrix() - plain.mass_matrix()).subs({q: 0.3 for q in plain.q})
    assert sp.Matrix(difference).evalf() == sp.diag(0, 0.5, 0)
    with pytest.raises(SystemDefinitionError, match="motors given for joints not on the arm: wrist"):
        urdf_arm(URDF, motors={"wrist": (1e-4, 10)})


def test_newton_euler_is_the_lagrangian():
    """SerialArm.inverse_dynamics (the recursion arm_system uses for c + g) against M q'' +
    c + g of the Lagrangian way (M from the Jacobians, c from M's Christoffel symbols), on the
    spatial DH arm with its prismatic joint, gravity and geared motor, at random states."""
    rng = np.random.default_rng(29)
    arm = spatial_arm(spatial_rows(rng), (0.0, 0.0, -9.81))
    accelerations = sp.symbols("a1:4")
    M = arm.mass_matrix()
    lagrange = M * sp.Matrix(accelerations) + arm.coriolis(M) + arm.gravity_torques()
    args = (*arm.q, *arm.dq, *accelerations)
    ours, theirs = sp.lambdify(args, arm.inverse_dynamics(accelerations)), sp.lambdify(args, lagrange)
    for _ in range(5):
        x = rng.uniform(-1.5, 1.5, 9)
        np.testing.assert_allclose(np.ravel(ours(*x)), np.ravel(theirs(*x)), rtol=1e-12, atol=1e-12)


def test_fixed_links_merge_by_the_parallel_axis_theorem():
    """examples/elbow3.urdf's forearm (4 kg, centre 0.18 m out, Iyy 0.045) and the tool bolted 0.36
    m out (1 kg, Iyy 0.001) are one link: 5 kg, centre (4 0.18 + 0.36) / 5 = 0.216 m, Iyy =
    0.045 + 4 0.036^2 + 0.001 + 1 0.144^2 = 0.07192 (Ixx unchanged: the offsets lie along x);
    the pedestal bolted to the world does not move and is dropped."""
    from robochaos.derive.urdf import urdf_arm

    arm = urdf_arm(Path(__file__).parents[1] / "examples" / "elbow3.urdf")
    assert arm.joint_names == ("waist", "shoulder", "elbow")
    fore = arm.links[2]
    assert float(fore.mass) == 5.0 and np.allclose(np.array(fore.com, float), (0.216, 0, 0), atol=1e-15)
    np.testing.assert_allclose(
        np.array(fore.inertia_matrix(), float), np.diag([0.006, 0.07192, 0.07192]), rtol=1e-14, atol=1e-15
    )
    assert [float(link.mass) for link in arm.links] == [6.0, 8.0, 5.0]


def test_the_kernels_solve_the_mass_matrix_numerically(tmp_path):
    """The spatial three-joint arm under PID control in mass-matrix form (System.mass: the
    kernels LU-solve M q'' = f at every evaluation, and its derivative for the variational
    equations): the compiled rhs against Pinocchio's forward dynamics (ABA), the Jacobian against
    central differences of the rhs, the tangent products and divergence against the Jacobian, at
    random states; the preview's twin of the solve gives the compiled numbers bit for bit. (The
    planar arm's kernels against sympy's symbolic solve: the next test.)"""
    import pinocchio as pin
    from conftest import write_system_dir

    from robochaos.derive.arms import arm_system
    from robochaos.runtime import preview
    from robochaos.runtime.model import Model

    rng = np.random.default_rng(17)
    gravity = (0.0, 0.0, -9.81)
    rows = spatial_rows(rng)
    arm = spatial_arm(rows, gravity)
    system = arm_system(arm, "spatial3_mass", controller="pid", gains=(30.0, 3.0, 5.0))
    block = sp.lambdify(arm.q, sp.Matrix(system.mass)[3:6, 3:6] - arm.mass_matrix(), "numpy")
    assert system.mass and all(np.max(np.abs(block(*q))) < 1e-12 for q in rng.uniform(-3, 3, (3, 3)))
    model = Model(write_system_dir(system, tmp_path))
    k = model._compiled
    python = preview.load(model.directory, len(model.params), model.name)
    pinocchio = _pinocchio(rows, gravity)
    data = pinocchio.createData()
    p = model.parameter_vector()
    c = k.derived(p)
    for _ in range(5):
        t, y = rng.uniform(0, 3), np.concatenate([rng.uniform(-1.5, 1.5, 3), rng.uniform(-2, 2, 3), rng.normal(size=3)])
        f = k.rhs(t, y, c)
        J = k.jacobian(t, y, c)
        h = 1e-6
        fd = np.column_stack([(k.rhs(t, y + h * e, c) - k.rhs(t, y - h * e, c)) / (2 * h) for e in np.eye(9)])
        np.testing.assert_allclose(J, fd, rtol=1e-6, atol=1e-6)
        V = rng.normal(size=(9, 4))
        dy, dV = k.variational(t, y, V, c)
        np.testing.assert_allclose(dV, J @ V, rtol=1e-10, atol=1e-10)
        assert k.divergence(t, y, c) == pytest.approx(np.trace(J), rel=1e-10, abs=1e-10)
        q, v = y[:3], y[3:6]
        qd = np.array([np.pi / 2, np.pi / 4, np.pi / 8]) * np.sin(2 * t)
        dqd = np.array([np.pi / 2, np.pi / 4, np.pi / 8]) * 2 * np.cos(2 * t)
        tau = 30.0 * (qd - q) + 3.0 * (dqd - v) + 5.0 * y[6:]
        np.testing.assert_allclose(f[3:6], pin.aba(pinocchio, data, q, v, tau), rtol=1e-10, atol=1e-10)
        for name in ("rhs", "jacobian", "divergence"):
            np.testing.assert_array_equal(getattr(python, name)(t, y, c), getattr(k, name)(t, y, c))
        for a, b in zip(python.variational(t, y, V, c), (dy, dV)):
            np.testing.assert_array_equal(a, b)
    a = k.flow(c, y, 0.0, 0.5, rtol=1e-8, atol=1e-10)
    b = python.flow(c, y, 0.0, 0.5, rtol=1e-8, atol=1e-10)
    for x, z in zip(a, b):
        np.testing.assert_array_equal(x, z)


def _with_residual(system, arm, extra=0):
    """`system` (an arm's, in mass form) given the residual tau - friction - ID(q, q', q''), the
    recursion with q'' as symbols, written as rhs_R + ID(q, q', 0) - ID(q, q', q'') (`extra` added
    to its first row: a wrong one)."""
    import dataclasses

    n = arm.n
    ddq = sp.symbols(f"ddq1:{n + 1}", real=True)
    rows = sp.Matrix(system.rhs[n : 2 * n]) + arm.inverse_dynamics([0] * n) - arm.inverse_dynamics(ddq)
    rows[0] += extra
    return dataclasses.replace(system, residual=tuple(zip(ddq, rows)))


def test_a_residual_gives_the_mass_forms_jacobian(tmp_path):
    """The spatial three-joint arm under PID, its Jacobian from the residual tau - friction -
    ID(q, q', q'') (System.residual: one recursion's derivatives at the solved q'') and from M and
    the rhs apart (the default): the same Jacobian, tangent products and divergence to 1e-11 at
    random states, both against central differences of the rhs, whose kernel the residual leaves
    as it was (bit for bit). The preview's Python: the same text as the compiled kernels."""
    from conftest import write_system_dir

    from robochaos.runtime import preview

    rng = np.random.default_rng(41)
    arm = spatial_arm(spatial_rows(rng), (0.0, 0.0, -9.81))
    plain = arm_system(arm, "spatial3_residual", controller="pid", gains=(30.0, 3.0, 5.0))
    assert not plain.residual  # a small arm's M is expanded (derive/arms.py _compact): no residual by default
    engines = []
    for k, system in enumerate((plain, _with_residual(plain, arm))):
        directory = write_system_dir(system, tmp_path / str(k))
        engines.append(preview.load(directory, len(system.parameters), system.name))
    a, b = engines
    c = a.derived(np.array([p.default for p in plain.parameters]))
    for _ in range(4):
        t, y = rng.uniform(0, 3), np.concatenate([rng.uniform(-1.5, 1.5, 3), rng.uniform(-2, 2, 3), rng.normal(size=3)])
        np.testing.assert_array_equal(a.rhs(t, y, c), b.rhs(t, y, c))
        J = b.jacobian(t, y, c)
        np.testing.assert_allclose(J, a.jacobian(t, y, c), rtol=1e-11, atol=1e-11)
        h = 1e-6
        fd = np.column_stack([(b.rhs(t, y + h * e, c) - b.rhs(t, y - h * e, c)) / (2 * h) for e in np.eye(9)])
        np.testing.assert_allclose(J, fd, rtol=1e-6, atol=1e-6)
        V = rng.normal(size=(9, 3))
        np.testing.assert_allclose(b.variational(t, y, V, c)[1], J @ V, rtol=1e-11, atol=1e-11)
        assert b.divergence(t, y, c) == pytest.approx(np.trace(J), rel=1e-11, abs=1e-11)


def test_a_residual_must_be_the_mass_forms(tmp_path):
    """A residual that is not rhs - M y' (a stray term), one without a mass matrix, with a row
    too few or a rate named as a state: each refused, naming what is wrong."""
    import dataclasses

    from conftest import write_system_dir

    arm = spatial_arm(spatial_rows(np.random.default_rng(43)), (0.0, 0.0, -9.81))
    plain = arm_system(arm, "spatial3_wrong", gains=(30.0, 3.0))
    wrong = _with_residual(plain, arm, extra=sp.Rational(1, 10) * arm.dq[1])
    with pytest.raises(SystemDefinitionError, match="residual row 0 is .* where rhs - M y' is"):
        write_system_dir(wrong, tmp_path)
    right = _with_residual(plain, arm).residual
    with pytest.raises(SystemDefinitionError, match="`residual` needs a mass matrix"):
        dataclasses.replace(plain, mass=(), residual=right)
    with pytest.raises(SystemDefinitionError, match="`residual` has 2 rows for the mass matrix's 3 solved rows"):
        dataclasses.replace(plain, residual=right[:2])
    with pytest.raises(SystemDefinitionError, match="a residual's rate must be a new sympy Symbol.*q1"):
        dataclasses.replace(plain, residual=((arm.q[0], right[0][1]), *right[1:]))


def test_the_planar_arms_mass_kernels_are_sympys_solve(tmp_path):
    """The DH 2R arm under PD with the paper's feed-forward, in mass-matrix form: the compiled rhs
    and Jacobian against plain sympy evaluation of M^-1 f (System.explicit_rhs) at random points."""
    from conftest import write_system_dir
    from references import sympy_functions

    from robochaos.derive.arms import arm_system
    from robochaos.derive.system import Parameter
    from robochaos.runtime.model import Model

    parameters = [Parameter(s, v) for s, v in TABLE.items()]
    system = arm_system(planar_2r("standard"), "dh2r_mass", parameters, feedforward=True)
    model = Model(write_system_dir(system, tmp_path))
    k, ref = model.kernels, sympy_functions(system)
    rng = np.random.default_rng(23)
    for _ in range(10):
        p = model.parameter_vector() * rng.uniform(0.7, 1.3, len(model.params))
        t, y, c = rng.uniform(0, 10), rng.uniform(-3, 3, 4), k.derived(p)
        np.testing.assert_allclose(k.rhs(t, y, c), ref["rhs"](t, y, p), rtol=1e-11, atol=1e-12)
        np.testing.assert_allclose(k.jacobian(t, y, c), np.array(ref["jac"](t, y, p), float), rtol=1e-10, atol=1e-11)


def test_a_singular_mass_matrix_is_a_nonfinite_value(tmp_path):
    """M = x at x = 0: no pivot; the solve gives NaN (compiled and previewed alike), and a run
    into it fails as non-finite, not with a number."""
    from conftest import write_system_dir

    from robochaos.derive.system import System
    from robochaos.runtime import preview
    from robochaos.runtime.model import Model

    t, x, v = sp.symbols("t x v", real=True)
    system = System(name="singular_mass", time=t, states=(x, v), parameters=(), rhs=(v, -1), mass=((1, 0), (0, x)))
    model = Model(write_system_dir(system, tmp_path))
    k = model._compiled
    python = preview.load(model.directory, 0, model.name)
    c = k.derived([])
    assert k.rhs(0.0, [2.0, 0.0], c)[1] == -0.5 and np.isnan(k.rhs(0.0, [0.0, 1.0], c)[1])
    np.testing.assert_array_equal(python.rhs(0.0, [0.0, 1.0], c), k.rhs(0.0, [0.0, 1.0], c))
    run = k.integrate(c, [1.0, -1.0], [0.0, 5.0], 1e-8, 1e-10)
    assert run[1] != 0 and np.isnan(run[0][-1]).all()  # x reaches 0 before t = 1
    with pytest.raises(SystemDefinitionError, match="`mass` must be 2 x 2"):
        System(name="bad", time=t, states=(x, v), parameters=(), rhs=(v, -1), mass=((1, 0, 0), (0, x, 0)))


def _puma():
    """examples/puma560.py's arm and the same arm built in Pinocchio from its DH table (each
    joint about z of the frame before, the body in its DH frame, the motors as armature)."""
    import runpy

    example = runpy.run_path(str(Path(__file__).parents[1] / "examples" / "puma560.py"))
    rows = [(a, alpha, d, 0.0, "revolute", mass, com, np.diag(inertia), gear**2 * jm)
            for d, a, alpha, inertia, com, mass, jm, gear in example["TABLE"]]  # fmt: skip
    return example, _pinocchio(rows, (0.0, 0.0, -9.81))


def test_the_puma_560_is_pinocchios():
    """The six-joint PUMA 560 of examples/puma560.py (the Robotics Toolbox's parameters): its mass
    matrix (the Lagrangian's) and its inverse dynamics (Newton-Euler) against Pinocchio's CRBA
    and RNEA on the same DH table, at random states, to 1e-10."""
    import pinocchio as pin

    example, model = _puma()
    arm = example["arm"]
    data = model.createData()
    accelerations = sp.symbols("a1:7")
    fM = sp.lambdify(arm.q, arm.mass_matrix(), "numpy", cse=True)
    fid = sp.lambdify((*arm.q, *arm.dq, *accelerations), arm.inverse_dynamics(accelerations), "numpy", cse=True)
    rng = np.random.default_rng(31)
    for _ in range(5):
        q, v, a = rng.uniform(-2, 2, 6), rng.uniform(-2, 2, 6), rng.normal(size=6)
        upper = pin.crba(model, data, q)
        np.testing.assert_allclose(
            np.array(fM(*q), float), np.triu(upper) + np.triu(upper, 1).T, rtol=1e-10, atol=1e-12
        )
        np.testing.assert_allclose(np.ravel(fid(*q, *v, *a)), pin.rnea(model, data, q, v, a), rtol=1e-10, atol=1e-10)


@pytest.mark.slow
def test_the_puma_560_kernels_are_pinocchios_forward_dynamics():
    """The compiled kernels of examples/puma560.py (about 4 minutes to derive and compile on 2
    cores): the accelerations they solve from M q'' = tau - c - g against Pinocchio's ABA under
    the same PD torques, and their Jacobian against central differences, at random states."""
    import pinocchio as pin

    import robochaos

    example, model = _puma()
    data = model.createData()
    puma = robochaos.load(str(Path(__file__).parents[1] / "examples" / "puma560.py"))
    k = puma.kernels
    c = k.derived(puma.parameter_vector())
    values = dict(zip(puma.parameter_names, puma.parameter_vector()))
    A = np.array([values[f"A{i}"] for i in range(1, 7)])
    rng = np.random.default_rng(37)
    for _ in range(3):
        t, y = rng.uniform(0, 3), np.concatenate([rng.uniform(-2, 2, 6), rng.uniform(-2, 2, 6)])
        q, v = y[:6], y[6:]
        w = values["Omega"]
        tau = values["Kp1"] * (A * np.sin(w * t) - q) + values["Kv1"] * (A * w * np.cos(w * t) - v)
        f = k.rhs(t, y, c)
        np.testing.assert_allclose(f[:6], v, rtol=0, atol=0)
        np.testing.assert_allclose(f[6:], pin.aba(model, data, q, v, tau), rtol=1e-9, atol=1e-9)
        h = 1e-6
        fd = np.column_stack([(k.rhs(t, y + h * e, c) - k.rhs(t, y - h * e, c)) / (2 * h) for e in np.eye(12)])
        np.testing.assert_allclose(k.jacobian(t, y, c), fd, rtol=1e-5, atol=1e-5)


def test_the_mass_solve_pivots(tmp_path, rng):
    """A mass matrix whose elimination swaps rows at every step (a tiny leading pivot, the largest
    entries below the diagonal): the kernels' y' against numpy's solve of M y' = f, their Jacobian
    against central differences, the preview's the same bits; the engine's Newton uses the same
    solver (runtime/solve.pxi)."""
    from conftest import write_system_dir

    from robochaos.derive.system import System
    from robochaos.runtime import preview
    from robochaos.runtime.model import Model

    t, x, y, z = sp.symbols("t x y z", real=True)
    M = sp.Matrix([[1e-3, 1, 0], [1, 0.5, 2], [3, 1, 1 + x**2]])
    f = (sp.sin(y), x * z, y + z**2 + sp.cos(t))
    model = Model(write_system_dir(System(name="pivots", time=t, states=(x, y, z), parameters=(), rhs=f, mass=M),
                                   tmp_path))  # fmt: skip
    k = model._compiled
    python = preview.load(model.directory, 0, model.name)
    c = k.derived([])
    fM = sp.lambdify((x,), M, "numpy")
    ff = sp.lambdify((t, x, y, z), f, "numpy")
    for _ in range(5):
        s, state = rng.uniform(0, 3), rng.normal(size=3)
        np.testing.assert_allclose(
            k.rhs(s, state, c), np.linalg.solve(np.array(fM(state[0]), float), ff(s, *state)), rtol=1e-12, atol=1e-12
        )
        h = 1e-6
        fd = np.column_stack([(k.rhs(s, state + h * e, c) - k.rhs(s, state - h * e, c)) / (2 * h) for e in np.eye(3)])
        np.testing.assert_allclose(k.jacobian(s, state, c), fd, rtol=1e-6, atol=1e-6)
        for name in ("rhs", "jacobian"):
            np.testing.assert_array_equal(getattr(python, name)(s, state, c), getattr(k, name)(s, state, c))


def test_a_mass_matrix_equal_to_the_identity_is_the_explicit_system(tmp_path, rng):
    """No row to solve: the kernels are the explicit ones (this failed to compile: a solve of
    size 0)."""
    from conftest import write_system_dir

    from robochaos.derive.system import System
    from robochaos.runtime.model import Model

    t, x, v = sp.symbols("t x v", real=True)
    rhs = (v, -sp.sin(x) + sp.cos(t))
    kernels = [
        Model(
            write_system_dir(System(name=f"eye{k}", time=t, states=(x, v), parameters=(), rhs=rhs, mass=mass), tmp_path)
        )._compiled
        for k, mass in enumerate((sp.eye(2), ()))
    ]
    c = kernels[0].derived([])
    for _ in range(3):
        s, y = rng.uniform(0, 3), rng.normal(size=2)
        np.testing.assert_array_equal(kernels[0].rhs(s, y, c), kernels[1].rhs(s, y, c))
        np.testing.assert_array_equal(kernels[0].jacobian(s, y, c), kernels[1].jacobian(s, y, c))


def test_a_symmetric_mass_matrix_is_factored_without_pivots_and_falls_back_on_them(tmp_path, rng):
    """A symmetric M is factored as L D L^T, unrolled (derive/codegen.py), where its leading minors
    are not zero, else by the pivoting LU: y' against numpy's solve of M y' = f, the variational
    kernel's J V against the Jacobian kernel's (the LU's) times V, at an SPD M, at an indefinite one
    (a negative pivot) and where the first pivot is 0 (M = [[0, 1], [1, 0]] at x = 0, nonsingular);
    the preview's the same bits."""
    from conftest import write_system_dir

    from robochaos.derive.system import System
    from robochaos.runtime import preview
    from robochaos.runtime.model import Model

    t, x, y, z = sp.symbols("t x y z", real=True)
    f = (sp.sin(y) + t, x * z, y + z**2)
    cases = {
        "spd": (sp.Matrix([[2 + x**2, 1, 0.5], [1, 3, sp.tanh(y)], [0.5, sp.tanh(y), 4]]), rng.normal(size=(4, 3))),
        "pivots": (sp.Matrix([[x, 1, 0], [1, 0, 0], [0, 0, 1]]), [[0.0, 0.3, -1.0], [1.0, 0.3, -1.0]]),
    }
    for name, (M, states) in cases.items():
        model = Model(
            write_system_dir(System(name=name, time=t, states=(x, y, z), parameters=(), rhs=f, mass=M), tmp_path)
        )
        k, python = model._compiled, preview.load(model.directory, 0, model.name)
        c = k.derived([])
        fM, ff = sp.lambdify((x, y), M, "numpy"), sp.lambdify((t, x, y, z), f, "numpy")
        V = rng.normal(size=(3, 3))
        for state in states:
            want = np.linalg.solve(np.array(fM(state[0], state[1]), float), ff(0.5, *state))
            np.testing.assert_allclose(k.rhs(0.5, state, c), want, rtol=1e-12, atol=1e-12)
            dy, dV = k.variational(0.5, state, V, c)
            np.testing.assert_allclose(dy, want, rtol=1e-12, atol=1e-12)
            np.testing.assert_allclose(dV, k.jacobian(0.5, state, c) @ V, rtol=1e-11, atol=1e-11)
            np.testing.assert_array_equal(python.rhs(0.5, list(state), c), k.rhs(0.5, state, c))
            np.testing.assert_array_equal(python.variational(0.5, state, V, c)[1], dV)
