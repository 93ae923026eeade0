"""A forced linear oscillator beside an unforced Duffing one, uncoupled: x'' + c x' + x = F cos(W t),
u'' + c u' + u + u^3 = 0. Symmetric under u -> -u alone (a spatial symmetry, shift 0, with signs
+1 on x): its orbit u = 0, x the forced response of amplitude F / sqrt((1 - W^2)^2 + (c W)^2), is
symmetric (S y = y), yet x's second half period is not S times its first."""

import sympy as sp

from robochaos.derive.system import Parameter, Symmetry, System

t, x, v, u, w = sp.symbols("t x v u w", real=True)
c, F, W = sp.symbols("c F W", positive=True)
system = System(
    name="split",
    time=t,
    states=(x, v, u, w),
    parameters=(Parameter(c, 0.2, "damping"), Parameter(F, 1.0, "forcing"), Parameter(W, 0.7, "forcing frequency")),
    rhs=(v, -c * v - x + F * sp.cos(W * t), w, -c * w - u - u**3),
    period=2 * sp.pi / W,
    symmetry=Symmetry((1, 1, -1, -1), 0),
)
