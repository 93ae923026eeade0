"""Serial arms from their descriptions: the rigid-body dynamics M(q) q'' + c(q, q') + g(q) = tau of
an n-joint chain of revolute and prismatic joints given by a Denavit-Hartenberg table (standard
or modified convention), or placed joint by joint as in a URDF file (the "urdf" convention;
derive/urdf.py reads the file), with each link's mass, centre of mass and inertia tensor.

The recursive Newton-Euler equations in sympy, each body's vectors in its own frame
(`inverse_dynamics`, which says why): M's column j is the torque that q''_j = 1 needs at rest
without gravity, c + g the torque at q'' = 0 (the base-frame recursion and the Jacobians' M held
absolute angles whose trigonometry cancels only numerically: the DH 2R's kernels ran twice as
slow). A motor's rotor
inertia J_m behind a gear of ratio N adds N^2 J_m to its joint's diagonal entry (its own spin
only: the rotor's gyroscopic coupling with the links is left out, as in most arm models). The
Lagrangian way stays as a reference: c from M's Christoffel symbols (`coriolis`), g = dV/dq
(`gravity_torques`).

Conventions (Craig, Introduction to Robotics, ch. 3; Spong, Robot Modeling and Control, ch. 3):
standard DH puts frame i at the far end of link i, T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
joint i turning about z_(i-1); modified DH puts frame i at joint i, T_i = Rx(alpha_(i-1))
Tx(a_(i-1)) Rz(theta_i) Tz(d_i), joint i turning about z_i. A link's centre of mass and inertia
tensor (about its centre of mass) are given in its own frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

from .system import Parameter, Sampling, Symmetry, System, SystemDefinitionError, _distinct_nodes

CONVENTIONS = ("standard", "modified", "urdf")
JOINTS = ("revolute", "prismatic")


@dataclass(frozen=True)
class Link:
    """One joint and the link it moves: its DH row (`a`, `alpha`, `d`, `theta`; the joint variable
    adds to `theta` of a revolute joint, to `d` of a prismatic one), its mass, centre of mass
    (x, y, z in the link's frame), inertia tensor about the centre of mass in the link's frame
    (a 3 x 3 matrix, or (Ixx, Iyy, Izz, Ixy, Ixz, Iyz)) and its motor's rotor inertia and gear
    ratio. Numbers or sympy expressions (parameters) throughout. In the "urdf" convention a joint
    is placed by `origin` (its frame in the parent link's frame, 4 x 4; default the identity) and
    turns about, or slides along, its `axis` (a unit vector in that frame), as a URDF joint: the DH
    row is not used."""

    a: object = 0
    alpha: object = 0
    d: object = 0
    theta: object = 0
    mass: object = 0
    com: tuple = (0, 0, 0)
    inertia: object = (0, 0, 0, 0, 0, 0)
    joint: str = "revolute"
    motor_inertia: object = 0
    gear_ratio: object = 1
    origin: object = None  # convention "urdf": the joint's frame in the parent link's (4 x 4)
    axis: tuple = (0, 0, 1)  # convention "urdf": the joint's axis in its own frame

    def inertia_matrix(self) -> sp.Matrix:
        value = self.inertia
        if isinstance(value, sp.MatrixBase) or (len(value) == 3 and all(hasattr(r, "__len__") for r in value)):
            matrix = sp.Matrix(value)
        elif len(value) == 6:
            xx, yy, zz, xy, xz, yz = value
            matrix = sp.Matrix([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
        else:
            raise SystemDefinitionError(f"a link's inertia is a 3 x 3 matrix or six numbers, got {value!r}")
        if matrix.shape != (3, 3) or matrix != matrix.T:
            raise SystemDefinitionError(f"a link's inertia tensor must be a symmetric 3 x 3 matrix, got {matrix}")
        return matrix


def _rot(axis: str, angle) -> sp.Matrix:
    c, s = sp.cos(angle), sp.sin(angle)
    r = {"x": [[1, 0, 0], [0, c, -s], [0, s, c]], "z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]
    out = sp.eye(4)
    out[:3, :3] = sp.Matrix(r)
    return out


def _angle(x):
    """A DH angle for sympy: a float within 1e-12 of a multiple of pi/2 as that multiple exactly
    (cos(math.pi / 2) is 6e-17, not 0: kept, it carries dead terms through every expression; the
    PUMA 560's twists made its kernels twice as slow)."""
    if isinstance(x, (int, float, sp.Float)) and not isinstance(x, bool):
        k = round(float(x) / (math.pi / 2))
        if abs(float(x) - k * math.pi / 2) < 1e-12:
            return k * sp.pi / 2
    return x


def _trans(axis: str, length) -> sp.Matrix:
    out = sp.eye(4)
    out["xyz".index(axis), 3] = length
    return out


def _origin(link: Link) -> sp.Matrix:
    if link.origin is None:
        return sp.eye(4)
    T = sp.Matrix(link.origin)
    if T.shape != (4, 4):
        raise SystemDefinitionError(f"a joint's origin is a 4 x 4 transform, got shape {T.shape}")
    return T


def _unit(axis) -> sp.Matrix:
    k = sp.Matrix(axis)
    if k.shape != (3, 1):
        raise SystemDefinitionError(f"a joint's axis is a 3-vector, got {axis!r}")
    return k


def _motion(link: Link, q) -> sp.Matrix:
    """The joint's motion in its own frame: a turn by q about its axis (Rodrigues), or a slide by q."""
    k, T = _unit(link.axis), sp.eye(4)
    if link.joint == "prismatic":
        T[:3, 3] = k * q
        return T
    K = sp.Matrix([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    T[:3, :3] = sp.eye(3) + sp.sin(q) * K + (1 - sp.cos(q)) * K * K
    return T


class SerialArm:
    """An n-joint serial arm: `links` (Link each) in the `convention`'s DH table (or placed as
    URDF joints: derive/urdf.py), `gravity` the gravitational acceleration as a vector in the
    base frame (default none), the joint variables `q` (sympy symbols, one per joint; default
    q1..qn) and their rates `dq`, and the joints' names (default 1..n; a URDF's own)."""

    def __init__(self, links, convention: str = "standard", gravity=(0, 0, 0), q=None, dq=None, joint_names=None):
        self.links = tuple(links)
        n = len(self.links)
        if n < 1:
            raise SystemDefinitionError("a serial arm needs at least one link")
        if convention not in CONVENTIONS:
            raise SystemDefinitionError(f"convention must be one of {', '.join(CONVENTIONS)}, got {convention!r}")
        for k, link in enumerate(self.links, 1):
            if link.joint not in JOINTS:
                raise SystemDefinitionError(f"joint {k} must be one of {', '.join(JOINTS)}, got {link.joint!r}")
        self.convention = convention
        self.gravity = sp.Matrix(gravity)
        if self.gravity.shape != (3, 1):
            raise SystemDefinitionError(f"gravity is a 3-vector in the base frame, got {gravity!r}")
        self.q = tuple(q) if q is not None else sp.symbols(f"q1:{n + 1}", real=True)
        self.dq = tuple(dq) if dq is not None else sp.symbols(f"dq1:{n + 1}", real=True)
        if len(self.q) != n or len(self.dq) != n:
            raise SystemDefinitionError(f"{n} joints need {n} joint variables and {n} rates")
        self.joint_names = tuple(joint_names) if joint_names is not None else tuple(str(k) for k in range(1, n + 1))
        if len(self.joint_names) != n:
            raise SystemDefinitionError(f"{n} joints need {n} names, got {len(self.joint_names)}")

    @property
    def n(self) -> int:
        return len(self.links)

    def transforms(self) -> list[sp.Matrix]:
        """The base-to-frame-i transforms T_0i, i = 1..n (4 x 4)."""
        out, T = [], sp.eye(4)
        for step, *_ in self._steps():
            T = T * step
            out.append(T)
        return out

    def _centres(self, transforms) -> list[sp.Matrix]:
        return [(T * sp.Matrix([*link.com, 1]))[:3, 0] for T, link in zip(transforms, self.links)]

    def mass_matrix(self) -> sp.Matrix:
        """M(q), n x n, symmetric: column j is the torque the recursion of `inverse_dynamics`
        needs for q''_j = 1 at rest without gravity (the entries below the diagonal, mirrored
        above it; each column's bodies before joint j stay at rest and drop out)."""
        n = self.n
        M = sp.zeros(n, n)
        for j in range(n):
            column = self.inverse_dynamics([int(i == j) for i in range(n)], dq=[0] * n, gravity=False)
            for i in range(j, n):
                M[i, j] = M[j, i] = column[i]
        return M

    def coriolis(self, M: sp.Matrix | None = None) -> sp.Matrix:
        """c(q, q') = C(q, q') q', from M's Christoffel symbols (n-vector)."""
        M = self.mass_matrix() if M is None else M
        n, q, dq = self.n, self.q, self.dq
        c = sp.zeros(n, 1)
        for k in range(n):
            total = 0
            for i in range(n):
                for j in range(n):
                    gamma = (sp.diff(M[k, j], q[i]) + sp.diff(M[k, i], q[j]) - sp.diff(M[i, j], q[k])) / 2
                    total += gamma * dq[i] * dq[j]
            c[k] = sp.expand(total)
        return c

    def _steps(self) -> list[tuple]:
        """Per joint, frame i in frame i - 1 (4 x 4, the joint's motion included) and the joint's
        axis: its direction k and a point o on it in frame i's coordinates, that point r in frame
        i - 1's (closed forms: no R^T R left for sympy to cancel)."""
        out = []
        for link, qi in zip(self.links, self.q):
            alpha, theta = _angle(link.alpha), _angle(link.theta) + (qi if link.joint == "revolute" else 0)
            d = link.d + (qi if link.joint == "prismatic" else 0)
            zero = sp.zeros(3, 1)
            if self.convention == "standard":  # about z_(i-1) through frame i - 1's origin
                step = _rot("z", theta) * _trans("z", d) * _trans("x", link.a) * _rot("x", alpha)
                sa, ca = sp.sin(alpha), sp.cos(alpha)
                k, o, r = sp.Matrix([0, sa, ca]), -sp.Matrix([link.a, d * sa, d * ca]), zero
            else:
                if self.convention == "modified":
                    step = _rot("x", alpha) * _trans("x", link.a) * _rot("z", theta) * _trans("z", d)
                    k = sp.Matrix([0, 0, 1])
                else:
                    step = _origin(link) * _motion(link, qi)
                    k = _unit(link.axis)
                o, r = zero, step[:3, 3]
            out.append((step, k, o, r))
        return out

    def inverse_dynamics(self, ddq, dq=None, gravity: bool = True) -> sp.Matrix:
        """tau = M(q) q'' + c(q, q') + g(q) for the joint accelerations `ddq` (symbols or numbers)
        and rates `dq` (default the arm's), by the recursive Newton-Euler equations (Luh, Walker
        and Paul 1980) with each body's quantities in its own frame: angular velocity and
        acceleration and the frame's origin's acceleration outward (gravity as the base's
        acceleration -gravity, unless `gravity` is False), forces and moments inward, each joint's
        torque their moment about its axis (a force along it for a prismatic joint), plus the
        motors' N^2 J_m q''. In its own frame a body's inertia is constant and only the joint
        between two frames turns vectors from one to the other, so the expressions hold relative
        angles (a planar arm's first angle appears only with gravity) and grow with the chain."""
        dq = self.dq if dq is None else dq
        steps = self._steps()
        w, dw = sp.zeros(3, 1), sp.zeros(3, 1)
        a = -self.gravity if gravity else sp.zeros(3, 1)  # the acceleration of frame i's origin
        loads = []
        for (step, k, o, r), link, rate, acc in zip(steps, self.links, dq, ddq):
            Rt, p = step[:3, :3].T, step[:3, 3]
            if link.joint == "revolute":  # the axis's point r is on both bodies
                a_axis = Rt * (a + dw.cross(r) + w.cross(w.cross(r)))
                w_in = Rt * w
                w, dw = w_in + k * rate, Rt * dw + k * acc + w_in.cross(k * rate)
                a = a_axis - dw.cross(o) - w.cross(w.cross(o))
            else:  # sliding along k, which turns with the body before: its Coriolis term
                a = Rt * (a + dw.cross(p) + w.cross(w.cross(p)))
                w, dw = Rt * w, Rt * dw
                a = a + k * acc + 2 * w.cross(k * rate)
            c, inertia = sp.Matrix(link.com), link.inertia_matrix()
            a_c = a + dw.cross(c) + w.cross(w.cross(c))
            loads.append((link.mass * a_c, inertia * dw + w.cross(inertia * w) + c.cross(link.mass * a_c)))
        tau = [sp.Integer(0)] * self.n
        force, moment = sp.zeros(3, 1), sp.zeros(3, 1)  # on body i + 1 from body i, in frame i + 1
        for i in reversed(range(self.n)):
            F, N = loads[i]
            if i + 1 < self.n:  # body i + 1's load, its moment taken about its axis's point r
                step, _, _, r = steps[i + 1]
                R = step[:3, :3]
                force, moment = R * force, R * moment + r.cross(R * force)
            force, moment = F + force, N + moment
            link, (_, k, o, _) = self.links[i], steps[i]
            moment = moment - o.cross(force)  # about the axis's point o
            tau[i] = k.dot(force) if link.joint == "prismatic" else k.dot(moment)
            tau[i] += link.gear_ratio**2 * link.motor_inertia * ddq[i]
        return sp.Matrix(tau)

    def gravity_torques(self) -> sp.Matrix:
        """g(q) = dV/dq, V = -sum_i m_i gravity . p_i (n-vector)."""
        V = -sum(link.mass * (self.gravity.T * p)[0] for link, p in zip(self.links, self._centres(self.transforms())))
        return sp.Matrix([sp.expand(sp.diff(V, qi)) for qi in self.q])


CONTROLLERS = ("pd", "pid", "computed_torque")
SOLVES = ("numeric", "symbolic")
SAMPLINGS = (None, "zoh", "zoh_delay")
CLIPS = ("smooth", "exact")


@dataclass(frozen=True)
class Friction:
    """One joint's friction law (arm_system takes one for all joints or one per joint): viscous
    b q', Coulomb Fc sign(q') and the Stribeck excess (Fs - Fc) exp(-(q'/vs)^2) sign(q'), with
    sign(v) smoothed as tanh(v/eps) so that the flow stays smooth (its Jacobian exists): eps is
    the rate below which the friction fades linearly to zero (a stated regularisation; the exact
    law is eps -> 0)."""

    viscous: float = 0.0
    coulomb: float = 0.0
    static: float | None = None  # Fs (None: no Stribeck excess, Fs = Fc)
    stribeck_rate: float = 0.1  # vs
    eps: float = 1e-3

    def torque(self, v):
        sign = sp.tanh(v / self.eps)
        out = self.viscous * v + self.coulomb * sign
        if self.static is not None:
            out += (self.static - self.coulomb) * sp.exp(-((v / self.stribeck_rate) ** 2)) * sign
        return out


def arm_system(
    arm: SerialArm,
    name: str,
    parameters=(),
    *,
    controller: str = "pd",
    gains=(54.0, 1.0, 10.0),
    amplitudes=None,
    frequency: float = 2.0,
    feedforward: bool = False,
    friction: Friction | list | tuple | None = None,
    saturation=None,
    mismatch=(),
    symmetric: bool = False,
    description: str = "",
    solve: str = "numeric",
    clip: str = "smooth",
    sampling: str | None = None,
    sample_period: float | None = None,
    shared_gains: bool = False,
    escape_rate: float | None = None,
) -> System:
    """The arm tracking q_d,i = A_i sin(Omega t) under `controller`, as a `System` in the physical
    time t (s) with states (q, q') (and the integrals z of the errors for PID), its tracking
    errors e = q_d - q, and the parameters Kp_i, Kv_i (Ki_i for PID; defaults `gains`), A_i
    (default pi/2, pi/4, ...), Omega, and the arm's own symbols (`parameters`: a Parameter for
    each symbol the links use). `shared_gains`: one Kp, Kv (Ki) for every joint, as the paper's
    maps vary them.

    - pd: tau = Kp e + Kv e' (+ q_d'' with `feedforward`, the paper's eq. 2).
    - pid: tau = Kp e + Kv e' + Ki z, z' = e.
    - computed_torque: tau = M^(q) (q_d'' + Kv e' + Kp e) + c^(q, q') + g^(q), the model M^, c^, g^
      the arm's with each symbol s in `mismatch` read as s (1 + e_s), e_s a parameter (default 0:
      a perfect model, for which e'' + Kv e' + Kp e = 0 exactly).
    - `friction` (a Friction, or one per joint) opposes each joint's motion; `saturation` (a
      torque limit per joint, or one for all) clips the controller's torque: `clip` "smooth",
      tau_max tanh(tau / tau_max), or "exact", min(max(tau, -tau_max), tau_max) (continuous, its
      derivative 0 or 1: the integrator's error control shortens the steps that cross a kink,
      unless the control is sampled, where the clip acts in the sample's update only).
    - `sampling`: digital control. "zoh": the torque is computed from the state at t = k h and
      held until the next sample (states u_i, the held torques); "zoh_delay": computed at k h and
      applied from (k + 1) h (one sample's computation delay: states p_i, the torque waiting to be
      applied, as well). h is the parameter `h` (default `sample_period`, else a hundredth of the
      desired motion's period). Under PID the integral is the sum z_(k+1) = z_k + h e_k (rectangle
      rule; u uses z_(k+1)). The system is periodic where 2 pi / Omega is a multiple of h.
    - `escape_rate`: a run whose joint rate passes it has escaped (System.escape: it ends
      `unbounded`, the arm whirling away, where it would run out of steps); default a thousand
      times the desired motion's fastest rate at the defaults, max_i |A_i| Omega (or 1 if
      slower), as the built-in robots' (bounded chaotic motions reach a hundred times); math.inf:
      no bound.
    - `symmetric`: declare (q, t) -> (-q, t + T/2), which holds where M(q) is even in q and there
      is no gravity (planar arms; a DH offset breaks it), friction being odd.

    - `solve`: "numeric" (the default) gives the System its mass matrix, diag(I, M(q), I), and
      the kernels solve M q'' = tau - c - g - friction at every evaluation (System.mass); "symbolic"
      solves it once in sympy (LU), which grows past use beyond three joints."""
    if controller not in CONTROLLERS:
        raise SystemDefinitionError(f"controller must be one of {', '.join(CONTROLLERS)}, got {controller!r}")
    n = arm.n
    t, Omega = sp.Symbol("t", real=True), sp.Symbol("Omega", positive=True)
    if shared_gains:  # one symbol repeated: Kp, Kv (Ki) for every joint
        kp, kv, ki = ((sp.Symbol(k, real=True),) * n for k in ("Kp", "Kv", "Ki"))
    else:
        kp, kv, ki = (sp.symbols(f"{k}1:{n + 1}", real=True) for k in ("Kp", "Kv", "Ki"))
    joints = range(1) if shared_gains else range(n)
    whose = (lambda i: "every joint") if shared_gains else (lambda i: f"joint {i + 1}")
    A = sp.symbols(f"A1:{n + 1}", real=True)
    z = sp.symbols(f"z1:{n + 1}", real=True)
    defaults = amplitudes if amplitudes is not None else [float(sp.pi / 2**k) for k in range(1, n + 1)]
    q, dq = sp.Matrix(arm.q), sp.Matrix(arm.dq)
    qd = sp.Matrix([a * sp.sin(Omega * t) for a in A])
    e, de, dd = qd - q, qd.diff(t) - dq, qd.diff(t, 2)
    inertia = arm.mass_matrix()
    M = _compact(inertia)
    bias = _compact(arm.inverse_dynamics([0] * n))  # c + g, by Newton-Euler: compact where Christoffel sums are not
    own = [
        *(Parameter(kp[i], float(gains[0]), f"proportional gain of {whose(i)}") for i in joints),
        *(Parameter(kv[i], float(gains[1]), f"derivative gain of {whose(i)}") for i in joints),
    ]
    if controller == "computed_torque":
        errors_of = {s: sp.Symbol(f"e_{s}", real=True) for s in mismatch}
        model = {s: s * (1 + err) for s, err in errors_of.items()}
        command = dd + sp.Matrix([kv[i] * de[i] + kp[i] * e[i] for i in range(n)])
        tau = M.subs(model) * command + bias.subs(model)
        own += [Parameter(v, 0.0, f"relative error of the model's {k} (computed torque)") for k, v in errors_of.items()]
    else:
        tau = sp.Matrix([kp[i] * e[i] + kv[i] * de[i] for i in range(n)])
        if controller == "pid":
            tau += sp.Matrix([ki[i] * z[i] for i in range(n)])
            own += [Parameter(ki[i], float(gains[2]), f"integral gain of {whose(i)}") for i in joints]
        if feedforward:
            tau += dd
    if sampling not in SAMPLINGS:
        raise SystemDefinitionError(f"sampling must be one of {', '.join(map(str, SAMPLINGS))}, got {sampling!r}")
    h = sp.Symbol("h", positive=True)
    if sampling and controller == "pid":  # the rectangle rule's sum, updated at the sample
        tau += sp.Matrix([ki[i] * h * e[i] for i in range(n)])
    if saturation is not None:
        tau = _clipped(tau, saturation, clip)
    if solve not in SOLVES:
        raise SystemDefinitionError(f"solve must be one of {', '.join(SOLVES)}, got {solve!r}")
    laws = list(friction) if isinstance(friction, (list, tuple)) else [friction] * n
    if len(laws) != n:
        raise SystemDefinitionError(f"{n} joints need one friction law each (or one for all), got {len(laws)}")
    resist = sp.Matrix([law.torque(v) if law is not None else 0 for law, v in zip(laws, arm.dq)])
    held, update = (), ()
    if sampling:
        u = sp.symbols(f"u1:{n + 1}", real=True)
        held, update = u, tuple(zip(u, tau))
        if sampling == "zoh_delay":
            pending = sp.symbols(f"p1:{n + 1}", real=True)
            held, update = (*u, *pending), (*zip(u, pending), *zip(pending, tau))
        if controller == "pid":
            update += tuple((z[i], z[i] + h * e[i]) for i in range(n))
        tau = sp.Matrix(u)
    force = tau - bias - resist
    acc = M.LUsolve(force) if solve == "symbolic" else force
    own += [Parameter(A[i], float(defaults[i]), f"amplitude of joint {i + 1}'s desired motion") for i in range(n)]
    own.append(
        Parameter(Omega, float(frequency), "frequency of the desired motion", 0, "a frequency is positive", "rad/s")
    )
    if sampling:
        h_default = sample_period if sample_period is not None else 2 * float(sp.pi) / frequency / 100
        own.append(Parameter(h, float(h_default), "sample period of the digital controller", 0,
                             "a sample period is positive", "s"))  # fmt: skip
    units = {"t": "s", **{str(x): "rad" for x in arm.q}, **{str(v): "rad/s" for v in arm.dq}}
    for i, (link, x, v) in enumerate(zip(arm.links, arm.q, arm.dq)):
        if link.joint == "prismatic":
            units[str(x)], units[str(v)] = "m", "m/s"
        units[f"e{i + 1}"] = units[str(x)]
    for x in held:
        units[str(x)] = "N m"  # a torque (a force, N, on a prismatic joint: not told apart here)
    integral = controller == "pid"
    states = (*arm.q, *arm.dq, *(z if integral else ()), *held)
    zero = [sp.Integer(0)] * len(held)
    rates = [sp.Integer(0)] * n if integral and sampling else list(e) if integral else []
    mass, residual = (), ()
    if solve == "numeric":  # diag(I, M, I): the rates, the accelerations, the integrals, the held torques
        full = sp.eye(len(states))
        full[n : 2 * n, n : 2 * n] = M
        mass = full
    if solve == "numeric" and M is inertia:  # a large arm (M not expanded): the Jacobian from one recursion
        ddq = [sp.Symbol(f"d{v}", real=True) for v in arm.dq]
        residual = tuple(zip(ddq, tau - resist - arm.inverse_dynamics(ddq)))
    fastest = max(1.0, max(abs(float(a)) for a in defaults) * frequency)
    rate_bound = 1000 * fastest if escape_rate is None else escape_rate
    if not rate_bound > 0:
        raise SystemDefinitionError(f"escape_rate must be positive (math.inf: no bound), got {escape_rate!r}")
    escape = tuple((v, rate_bound) for v in arm.dq) if math.isfinite(rate_bound) else ()
    return System(
        name=name,
        description=description or f"{n}-joint serial arm under {controller.replace('_', ' ')} control",
        time=t,
        states=states,
        parameters=(*parameters, *own),
        rhs=(*arm.dq, *acc, *rates, *zero),
        errors=tuple((f"e{i + 1}", e[i]) for i in range(n)),
        period=2 * sp.pi / Omega,
        symmetry=Symmetry((-1,) * len(states), 0.5) if symmetric else None,
        units=tuple(units.items()),
        mass=mass,
        residual=residual,
        sampling=Sampling(h, update) if sampling else None,
        escape=escape,
    )


EXPAND_NODES = 200  # entries of more distinct subexpressions are left as the recursion gives them


def _compact(matrix: sp.Matrix) -> sp.Matrix:
    """The matrix with its small entries (at most EXPAND_NODES distinct subexpressions) expanded,
    where that leaves the matrix fewer distinct subexpressions: a centre of mass measured from the
    far end of its link enters as r - l, whose terms cancel only when expanded (l2 w + (r2 - l2) w
    is r2 w; the DH 2R's kernels 7 % faster, benchmarks/bench_arms.py). A six-joint arm's entries
    share nested products that expanding would unshare (the PUMA 560's M: 399 distinct
    subexpressions, 506 expanded, its spectrum 5 % slower): left alone."""
    expanded = matrix.applyfunc(lambda e: sp.expand(e) if len(_distinct_nodes(e)) <= EXPAND_NODES else e)
    return expanded if len(_distinct_nodes(sp.Tuple(*expanded))) < len(_distinct_nodes(sp.Tuple(*matrix))) else matrix


def _clipped(tau: sp.Matrix, saturation, clip: str) -> sp.Matrix:
    """The torques limited to +-tau_max per joint, smoothly or exactly (`clip`)."""
    if clip not in CLIPS:
        raise SystemDefinitionError(f"clip must be one of {', '.join(CLIPS)}, got {clip!r}")
    n = tau.rows
    limits = [saturation] * n if not hasattr(saturation, "__len__") else list(saturation)
    if len(limits) != n:
        raise SystemDefinitionError(f"{n} joints need one torque limit each (or one for all), got {len(limits)}")
    if clip == "smooth":
        return sp.Matrix([limits[i] * sp.tanh(tau[i] / limits[i]) for i in range(n)])
    return sp.Matrix([sp.Min(sp.Max(tau[i], -limits[i]), limits[i]) for i in range(n)])
