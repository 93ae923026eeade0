"""A forced system in a frame turning once a period (tests/test_normal_forms.py): X = R(t) (u, w)
with u' = alpha + a u^2 and w' = -k w in the frame, so the map over 2 pi is the frame's flow,
u -> u + 2 pi (alpha + a u^2) + ...: orbits u = +-sqrt(-alpha / a) meet in a fold at alpha = 0,
u = 0, whose coefficient is 2 pi a exactly (u(2 pi) = u / (1 - 2 pi a u) at alpha = 0).

With beta u + b u^3 added (tests/test_codim2.py), f(u) = alpha + beta u + a u^2 + b u^3: the
orbits are f's zeros, folds where f' = 0 too, and at a fold the map's coefficient is
pi f''(u) = pi (2 a + 6 b u) (the second variation over 2 pi of a constant solution); at a = 0
the fold curve is (alpha, beta) = (2 b u^3, -3 b u^2), its cusp at the origin."""

import sympy as sp

from robochaos.derive.system import Parameter, System

t, x, y = sp.symbols("t x y", real=True)
alpha, beta, a, b, k = sp.symbols("alpha beta a b k", real=True)
c, s = sp.cos(t), sp.sin(t)
u, w = c * x + s * y, -s * x + c * y
F, G = alpha + beta * u + a * u**2 + b * u**3, -k * w
system = System(
    name="foldmap",
    time=t,
    states=(x, y),
    parameters=(
        Parameter(alpha, -0.01, "the unfolding parameter"),
        Parameter(beta, 0.0, "the linear coefficient"),
        Parameter(a, 1.0, "the quadratic coefficient"),
        Parameter(b, 0.0, "the cubic coefficient"),
        Parameter(k, 0.3, "the transverse decay rate", 0),
    ),
    rhs=(-y + c * F - s * G, x + s * F + c * G),
    period=2 * sp.pi,
)
