"""x' = r(t) sin x from x = 0, with r going smoothly from +a to -b around t = ts: the state stays
at 0 and its exponent is r(t), positive and then settled negative (the closed form of a chaotic
transient that settles)."""

import sympy as sp

from robochaos.derive.system import Parameter, System

t, x, a, b, ts = sp.symbols("t x a b ts", real=True)
rate = a - (a + b) * (1 + sp.tanh(t - ts)) / 2
system = System(
    name="settles",
    time=t,
    states=(x,),
    parameters=(Parameter(a, 0.5, "early rate"), Parameter(b, 0.2, "late rate"), Parameter(ts, 300.0, "settling time")),
    rhs=(rate * sp.sin(x),),
)
