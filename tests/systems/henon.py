"""The Henon map x -> 1 - a x^2 + y, y -> b x as a sampled system: both states held (rate 0), the
map applied at every t = k h, h = 1."""

import sympy as sp

from robochaos.derive.system import Parameter, Sampling, System

t, x, y = sp.symbols("t x y", real=True)
a, b, h = sp.symbols("a b h", real=True)
system = System(
    name="henon",
    time=t,
    states=(x, y),
    parameters=(
        Parameter(a, 0.2, "the quadratic coefficient"),
        Parameter(b, -0.5, "the contraction (det = -b)"),
        Parameter(h, 1.0, "the map's period", 0, "a period is positive"),
    ),
    rhs=(0, 0),
    period=h,
    sampling=Sampling(h, ((x, 1 - a * x**2 + y), (y, b * x))),
)
