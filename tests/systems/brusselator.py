"""The Brusselator x' = a - (b + 1) x + x^2 y, y' = b x - x^2 y: one fixed point (a, b/a), which
loses stability in a Hopf bifurcation at b = 1 + a^2 (Strogatz, Nonlinear Dynamics and Chaos,
exercise 8.3.1)."""

import sympy as sp

from robochaos.derive.system import Parameter, System

t, x, y, a, b = sp.symbols("t x y a b", real=True)
system = System(
    name="brusselator",
    time=t,
    states=(x, y),
    parameters=(Parameter(a, 1.0, "feed"), Parameter(b, 1.5, "control")),
    rhs=(a - (b + 1) * x + x**2 * y, b * x - x**2 * y),
)
