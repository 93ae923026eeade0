"""x' = (1 - 2 t / T) x: its exponent over [a, b] is the mean of 1 - 2t/T there (closed form)."""

import sympy as sp

from robochaos.derive.system import Parameter, System

t, x, T = sp.symbols("t x T", real=True)
system = System(
    name="ramp",
    time=t,
    states=(x,),
    parameters=(Parameter(T, 40.0, "ramp length", 0),),
    rhs=((1 - 2 * t / T) * x,),
    starts={"one": (1,)},
)
