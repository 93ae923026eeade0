"""Rossler's hyperchaotic system (1979), four states, two positive exponents and one strongly
contracting direction: a test of the re-orthonormalisation (lambda4 ~ -25 per unit time).

    robochaos lyap --system examples/rossler_hyper.py --start start --t-end 20100 --transient 100

At a = 0.25, b = 3, c = 0.5, d = 0.05 the published spectrum is about 0.112, 0.019, 0, -25.188
(Sprott, Chaos and Time-Series Analysis, 2003, table A.1: "hyperchaotic Rossler").
"""

import sympy as sp

from robochaos import Parameter, System

t = sp.Symbol("t", real=True)
x, y, z, w = sp.symbols("x y z w", real=True)
a, b, c, d = sp.symbols("a b c d", real=True)

system = System(
    name="rossler_hyper",
    description="Rossler (1979) hyperchaos",
    time=t,
    states=(x, y, z, w),
    parameters=(
        Parameter(a, 0.25, "y feedback"),
        Parameter(b, 3.0, "z offset"),
        Parameter(c, 0.5, "w coupling"),
        Parameter(d, 0.05, "w growth"),
    ),
    rhs=(-y - z, x + a * y + w, b + x * z, -c * z + d * w),
    starts={"start": (-10, -6, 0, 10)},
)
