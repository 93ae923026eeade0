"""A forced linear saddle x'' = lam^2 x + cos t: its one periodic orbit, x = -cos t / (1 + lam^2),
has the multipliers exp(+-2 pi lam) (Floquet: the homogeneous flow over the period), e^31 at
lam = 5. A single shot over the period carries the flow's error times that multiplier (Ascher,
Mattheij and Russell, Numerical Solution of Boundary Value Problems for ODEs, 4.1): shooting
cannot hold the orbit; shots over a sixteenth of it can."""

import sympy as sp

from robochaos.derive.system import Parameter, System

t, x, v = sp.symbols("t x v", real=True)
lam = sp.symbols("lam", positive=True)
system = System(
    name="saddle",
    description="forced linear saddle",
    time=t,
    states=(x, v),
    parameters=(Parameter(lam, 5.0, "the saddle's rate", 0, "a rate is positive"),),
    rhs=(v, lam**2 * x + sp.cos(t)),
    period=2 * sp.pi,
)
