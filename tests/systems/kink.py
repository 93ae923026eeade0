"""x' = -sqrt(x^2 + c) + sqrt(c) from x = 0 with c = 0: the state stays at 0, but the Jacobian
-x / sqrt(x^2 + c) is 0/0 there, so the tangent vector (not the state) becomes NaN."""

import sympy as sp

from robochaos.derive.system import Parameter, System

t, x, c = sp.symbols("t x c", real=True)
system = System(
    name="kink",
    time=t,
    states=(x,),
    parameters=(Parameter(c, 0.0, "smoothing"),),
    rhs=(-sp.sqrt(x**2 + c) + sp.sqrt(c),),
)
