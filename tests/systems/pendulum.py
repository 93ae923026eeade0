"""The damped, driven pendulum of Baker and Gollub (Chaotic Dynamics: An Introduction, ch. 3):
theta'' + theta'/q + sin theta = g cos(omega_D t) with q = 2, omega_D = 2/3; period one at g = 0.9,
period two at g = 1.07, chaos at g = 1.15. Symmetric under (theta, t) -> (-theta, t + T/2)."""

import sympy as sp

from robochaos.derive.system import Parameter, Symmetry, System

t, th, w = sp.symbols("t theta omega", real=True)
c, g, Om = sp.symbols("c g omega_D", real=True)
system = System(
    name="pendulum",
    time=t,
    states=(th, w),
    parameters=(
        Parameter(c, 0.5, "damping 1/q"),
        Parameter(g, 0.9, "drive amplitude"),
        Parameter(Om, 2 / 3, "drive frequency", 0, "a frequency is positive"),
    ),
    rhs=(w, -c * w - sp.sin(th) + g * sp.cos(Om * t)),
    period=2 * sp.pi / Om,
    symmetry=Symmetry((-1, -1), 0.5),
)
