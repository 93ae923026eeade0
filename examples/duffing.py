"""A forced, damped Duffing oscillator x'' + 2 mu x' + w0^2 x + alpha x^3 = F cos(Omega t).

Explicit in time like the robot models; the tracking "error" here is the displacement itself.

    robochaos lyap --system examples/duffing.py --param F=40 --exponents 2
"""

import sympy as sp

from robochaos.derive.system import Parameter, Symmetry, System

t = sp.Symbol("t", real=True)
x, v = sp.symbols("x v", real=True)
mu, w0, alpha, F, Omega = sp.symbols("mu w0 alpha F Omega", real=True)

system = System(
    name="duffing",
    description="forced, damped Duffing oscillator",
    time=t,
    states=(x, v),
    state_labels=("x", "x'"),
    parameters=(
        Parameter(mu, 0.05, "damping ratio times w0"),
        Parameter(w0, 1.0, "linear natural frequency", 0, "a frequency is positive"),
        Parameter(alpha, 1.0, "cubic stiffness"),
        Parameter(F, 7.5, "forcing amplitude"),
        Parameter(Omega, 1.0, "forcing frequency", 0, "a frequency is positive"),
    ),
    rhs=(v, -2 * mu * v - w0**2 * x - alpha * x**3 + F * sp.cos(Omega * t)),
    errors={"x": x},
    period=2 * sp.pi / Omega,
    symmetry=Symmetry((-1, -1), 0.5),  # (x, t) -> (-x, t + T/2)
)

# The same oscillator for the multiple-scales engine (python -m robochaos.derive --slowflow
# examples/duffing.py): weak damping and soft forcing near primary resonance,
# Omega = w0 + eps^2 sigma; its slow flow is Nayfeh and Mook's (Nonlinear Oscillations, 4.1.1).
from robochaos.derive.mms.problem import FORCING, MMSProblem, Ordering, Resonance, omega  # noqa: E402

dx, ddx = sp.symbols("dx ddx", real=True)
sigma = sp.Symbol("sigma", real=True)
problem = MMSProblem(
    name="duffing_slowflow",
    description="slow flow of the Duffing oscillator near primary resonance",
    time=t,
    coordinates=(x,),
    velocities=(dx,),
    accelerations=(ddx,),
    equations=(ddx + 2 * mu * dx + w0**2 * x + alpha * x**3 - F * sp.cos(Omega * t),),
    parameters=system.parameters,
    derived=(),
    forcing_frequency=Omega,
    ordering=Ordering("soft", {mu: 2, F: 3}, description="damping at eps^2, forcing at eps^3 (soft)"),
    resonances=(Resonance(sp.Eq(FORCING, omega(1)), sigma),),
)
