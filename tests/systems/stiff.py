"""x' = -k (x - cos t): with k = 1e5 stiff throughout for an explicit integrator (stability, not
accuracy, limits its step to ~3.3/k), so a run over t in [0, 10] needs ~3e5 steps."""

import sympy as sp

from robochaos.derive.system import Parameter, System

t, x, k = sp.symbols("t x k", real=True)
system = System(
    name="stiff", time=t, states=(x,), parameters=(Parameter(k, 1e5, "stiffness"),), rhs=(-k * (x - sp.cos(t)),)
)
