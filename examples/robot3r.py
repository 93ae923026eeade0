"""A planar 3R robot under PD control tracking theta_d,i = Af_i sin(Omega t): the paper's setting
with a third link, for the full equations and the multiple-scales engine (N = 3, docs/mms.md).

The equations of motion come from the Lagrangian here (no hand-written inertia matrix): link i
has mass m_i, length l_i, its centre of mass r_i from joint i and inertia I_i about it; the plane
is horizontal (no gravity, as in the paper). Torque tau = Kp (theta_d - theta) + Kv (theta_d' - theta').

    robochaos lyap --system examples/robot3r.py --param Kp=54 --param Kv=1
    robochaos coefficients --system examples/robot3r.py --param Kp=54
"""

import sympy as sp

from robochaos.derive.mms.problem import FORCING, MMSProblem, Ordering, Resonance, omega
from robochaos.derive.system import Parameter, Symmetry, System

t = sp.Symbol("t", real=True)
q = sp.symbols("theta1:4", real=True)
dq = sp.symbols("dtheta1:4", real=True)
ddq = sp.symbols("ddtheta1:4", real=True)
m = sp.symbols("m1:4", positive=True)
l = sp.symbols("l1:3", positive=True)
r = sp.symbols("r1:4", positive=True)
I = sp.symbols("I1:4", positive=True)
Kp, Kv, Omega = sp.symbols("Kp Kv Omega", real=True)
Af = sp.symbols("Af1:4", real=True)
sigma = sp.Symbol("sigma", real=True)

_positive = "a mass, length or inertia must be positive"
PARAMETERS = (
    *[
        Parameter(s, v, f"mass of link {i + 1} (kg)", 0, _positive)
        for i, (s, v) in enumerate(zip(m, (20.15, 8.25, 4.0)))
    ],
    *[Parameter(s, v, f"length of link {i + 1} (m)", 0, _positive) for i, (s, v) in enumerate(zip(l, (0.5, 0.4)))],
    *[
        Parameter(s, v, f"joint {i + 1} to the centre of mass of link {i + 1} (m)", 0, _positive)
        for i, (s, v) in enumerate(zip(r, (0.18, 0.26, 0.15)))
    ],
    *[
        Parameter(s, v, f"inertia of link {i + 1} about its centre of mass (kg m^2)", 0, _positive)
        for i, (s, v) in enumerate(zip(I, (6.3, 1.64, 0.5)))
    ],
    Parameter(Kp, 54.0, "proportional gain"),
    Parameter(Kv, 1.0, "derivative gain"),
    Parameter(Omega, 2.0, "frequency of the desired trajectory (rad/s)", 0, "a frequency is positive"),
    *[
        Parameter(s, v, f"amplitude of the desired joint-{i + 1} trajectory (rad)")
        for i, (s, v) in enumerate(zip(Af, (0.5, 0.3, 0.2)))
    ],
)


def lagrangian_terms():
    """M(q) and the Coriolis/centripetal torques C(q, q') from the kinetic energy."""
    phi = [sum(q[: i + 1]) for i in range(3)]  # absolute link angles
    dphi = [sum(dq[: i + 1]) for i in range(3)]
    T = sp.Integer(0)
    for i in range(3):
        x = sum(l[j] * sp.cos(phi[j]) for j in range(i)) + r[i] * sp.cos(phi[i])
        y = sum(l[j] * sp.sin(phi[j]) for j in range(i)) + r[i] * sp.sin(phi[i])
        vx = sum(sp.diff(x, qj) * dqj for qj, dqj in zip(q, dq))
        vy = sum(sp.diff(y, qj) * dqj for qj, dqj in zip(q, dq))
        T += m[i] * (vx**2 + vy**2) / 2 + I[i] * dphi[i] ** 2 / 2
    M = sp.Matrix(3, 3, lambda i, j: sp.simplify(sp.diff(T, dq[i], dq[j])))
    C = sp.Matrix(
        [
            sum(
                (sp.diff(M[i, j], q[k]) - sp.diff(M[j, k], q[i]) / 2) * dq[j] * dq[k]
                for j in range(3)
                for k in range(3)
            )
            for i in range(3)
        ]
    )
    return M, C.applyfunc(sp.simplify)


M, C = lagrangian_terms()
desired = sp.Matrix([a * sp.sin(Omega * t) for a in Af])
torque = Kp * (desired - sp.Matrix(q)) + Kv * (desired.diff(t) - sp.Matrix(dq))
acc = M.LUsolve(torque - C)

system = System(
    name="robot3r",
    description="planar 3R robot under PD control",
    time=t,
    states=(*q, *dq),
    state_labels=("θ1", "θ2", "θ3", "θ1'", "θ2'", "θ3'"),
    parameters=PARAMETERS,
    rhs=(*dq, *acc),
    errors=tuple((f"theta{i + 1}", desired[i] - q[i]) for i in range(3)),
    period=2 * sp.pi / Omega,
    symmetry=Symmetry((-1,) * 6, 0.5),  # odd in half a period, as the 2R robot
)

# Near the superharmonic resonance 3 Omega = omega1 + eps^2 sigma (the paper's first condition),
# ordered consistently: Af at eps and Kv at eps^2 in every term (docs/mms.md).
problem = MMSProblem(
    name="robot3r_slowflow",
    description="slow flow of the PD-controlled 3R robot near 3 Omega = omega1",
    time=t,
    coordinates=q,
    velocities=dq,
    accelerations=ddq,
    equations=tuple(M * sp.Matrix(ddq) + C - torque),
    parameters=PARAMETERS,
    derived=(),
    forcing_frequency=Omega,
    ordering=Ordering("consistent", {**{a: 1 for a in Af}, Kv: 2}, description="Af at eps, Kv at eps^2"),
    resonances=(Resonance(sp.Eq(3 * FORCING, omega(1)), sigma),),
)
