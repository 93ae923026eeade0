"""A forced Van der Pol oscillator x'' - mu (1 - x^2) x' + x = F cos(Omega t): weakly forced off
its resonances (Omega irrational against the limit cycle's frequency, about 1), its motion is on
a torus, quasi-periodic (one exponent zero besides the forcing's time direction, the other about
-mu); forced near 1 within the locking tongue (F large enough), it locks onto a stable orbit of
the forcing period (Guckenheimer and Holmes, Nonlinear Oscillations, 2.1)."""

import sympy as sp

from robochaos.derive.system import Parameter, Symmetry, System

t, x, v = sp.symbols("t x v", real=True)
mu, F, Omega = sp.symbols("mu F Omega", real=True)
system = System(
    name="vanderpol",
    description="forced Van der Pol oscillator",
    time=t,
    states=(x, v),
    parameters=(
        Parameter(mu, 0.2, "negative damping"),
        Parameter(F, 0.1, "forcing amplitude"),
        Parameter(Omega, 1.618034, "forcing frequency", 0, "a frequency is positive"),
    ),
    rhs=(v, mu * (1 - x**2) * v - x + F * sp.cos(Omega * t)),
    period=2 * sp.pi / Omega,
    symmetry=Symmetry((-1, -1), 0.5),
)

# Its slow flow near primary resonance for the multiple-scales engine (tests/test_codim2.py), the
# nonlinear damping's coefficient nu a parameter of its own so that it can be ordered at eps^0
# against mu at eps^2 (x itself is O(eps)): x'' - (mu - nu x^2) x' + x = F cos(Omega t), the
# oscillator above at nu = mu. Its averaged equations are Holmes and Rand's (Q. Appl. Math. 35,
# 495, 1978; Guckenheimer and Holmes, Nonlinear Oscillations, section 2.1).
from robochaos.derive.mms.problem import FORCING, MMSProblem, Ordering, Resonance, omega  # noqa: E402

dx, ddx = sp.symbols("dx ddx", real=True)
nu, sigma = sp.symbols("nu sigma", real=True)
problem = MMSProblem(
    name="vanderpol_slowflow",
    description="slow flow of the forced Van der Pol oscillator near primary resonance",
    time=t,
    coordinates=(x,),
    velocities=(dx,),
    accelerations=(ddx,),
    equations=(ddx - (mu - nu * x**2) * dx + x - F * sp.cos(Omega * t),),
    parameters=(
        Parameter(mu, 0.2, "negative damping"),
        Parameter(nu, 0.2, "nonlinear damping (nu = mu: the oscillator above)"),
        Parameter(F, 0.1, "forcing amplitude"),
        Parameter(Omega, 1.0, "forcing frequency", 0, "a frequency is positive"),
    ),
    derived=(),
    forcing_frequency=Omega,
    ordering=Ordering("soft", {mu: 2, F: 3}, description="negative damping at eps^2, forcing at eps^3 (soft)"),
    resonances=(Resonance(sp.Eq(FORCING, omega(1)), sigma),),
)
