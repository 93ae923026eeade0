"""Three unit masses in a chain between two walls: a three-degree-of-freedom test of the engine.

Springs k wall-m1-m2-m3-wall, a cubic spring alpha x1^3 on the first one, one dashpot c from m3
to the wall (non-proportional damping: the projection needs the mode shapes), a force F cos(Omega t)
on m1. Natural frequencies omega^2 = (2 + sqrt 2) k, 2 k, (2 - sqrt 2) k, modes (1, -sqrt 2, 1),
(1, 0, -1), (1, sqrt 2, 1): the engine does not see these closed forms, it finds omega_k^2 as
roots of the characteristic polynomial at run time (N > 2, docs/mms.md).

    robochaos lyap --system examples/chain3.py --param F=2
    python -m robochaos.derive --slowflow examples/chain3.py --out /tmp/chain3_slowflow
"""

import sympy as sp

from robochaos.derive.mms.problem import FORCING, MMSProblem, Ordering, Resonance, omega
from robochaos.derive.system import Parameter, Symmetry, System

t = sp.Symbol("t", real=True)
x = sp.symbols("x1:4", real=True)
v = sp.symbols("v1:4", real=True)
acc = sp.symbols("a1:4", real=True)
k, alpha, c, F, Omega = sp.symbols("k alpha c F Omega", real=True)
sigma = sp.Symbol("sigma", real=True)

PARAMETERS = (
    Parameter(k, 1.0, "spring stiffness", 0, "a stiffness is positive"),
    Parameter(alpha, 1.0, "cubic stiffness of the first spring"),
    Parameter(c, 0.05, "dashpot from m3 to the wall"),
    Parameter(F, 0.5, "forcing amplitude on m1"),
    Parameter(Omega, 2**0.5, "forcing frequency", 0, "a frequency is positive"),
)


def _restoring(q, dq):
    """Spring, cubic and dashpot forces on each mass (moved to the left-hand side)."""
    x1, x2, x3 = q
    return (k * (2 * x1 - x2) + alpha * x1**3, k * (2 * x2 - x1 - x3), k * (2 * x3 - x2) + c * dq[2])


system = System(
    name="chain3",
    description="three masses in a chain, cubic first spring, one dashpot",
    time=t,
    states=(*x, *v),
    state_labels=("x1", "x2", "x3", "x1'", "x2'", "x3'"),
    parameters=PARAMETERS,
    rhs=(*v, *[-f + (F * sp.cos(Omega * t) if i == 0 else 0) for i, f in enumerate(_restoring(x, v))]),
    errors={"x1": x[0]},
    period=2 * sp.pi / Omega,
    symmetry=Symmetry((-1,) * 6, 0.5),
)

# Weak damping and soft forcing near the primary resonance of the middle mode, Omega = omega2 + eps^2 sigma.
problem = MMSProblem(
    name="chain3_slowflow",
    description="slow flow of the three-mass chain near omega2",
    time=t,
    coordinates=x,
    velocities=v,
    accelerations=acc,
    equations=tuple(
        a + f - (F * sp.cos(Omega * t) if i == 0 else 0) for i, (a, f) in enumerate(zip(acc, _restoring(x, v)))
    ),
    parameters=PARAMETERS,
    derived=(),
    forcing_frequency=Omega,
    ordering=Ordering("soft", {c: 2, F: 3}, description="damping at eps^2, forcing at eps^3 (soft)"),
    resonances=(Resonance(sp.Eq(FORCING, omega(2)), sigma),),
)
