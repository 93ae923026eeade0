"""x' = r(t) sin x from x = 0, with r going smoothly from +a to -b around t = ts: x stays at 0 and
its exponent is r(t), positive and then settled negative (the closed form of a window whose blocks
look like a chaotic transient that settles). A second state y' = -y + cos t, decoupled, exponent
-1, keeps the run off an equilibrium (a run at rest is an equilibrium, never a transient), without
a forcing period, so that the verdict is the blocks' own."""

import sympy as sp

from robochaos.derive.system import Parameter, System

t, x, y, a, b, ts = sp.symbols("t x y a b ts", real=True)
rate = a - (a + b) * (1 + sp.tanh(t - ts)) / 2
system = System(
    name="settles",
    time=t,
    states=(x, y),
    parameters=(Parameter(a, 0.5, "early rate"), Parameter(b, 0.2, "late rate"), Parameter(ts, 300.0, "settling time")),
    rhs=(rate * sp.sin(x), -y + sp.cos(t)),
)
