"""The Lorenz system, a worked example of a system of your own (not a robot).

    robochaos lyap --system examples/lorenz.py --start off_origin --t-end 1100 --transient 100
    robochaos lyap --system examples/lorenz.py --start off_origin --param rho=28 --json

(From rest, the origin, the run sits at an unstable equilibrium: verdict unstable_equilibrium.)

At sigma = 10, rho = 28, beta = 8/3 the published spectrum is about 0.9056, 0, -14.5723
(Sprott, Chaos and Time-Series Analysis, 2003, table A.1).
"""

import sympy as sp

from robochaos.derive.system import Parameter, System

t = sp.Symbol("t", real=True)
x, y, z = sp.symbols("x y z", real=True)
sigma, rho, beta = sp.symbols("sigma rho beta", real=True)

system = System(
    name="lorenz",
    description="Lorenz (1963) convection model",
    time=t,
    states=(x, y, z),
    parameters=(
        Parameter(sigma, 10.0, "Prandtl number", 0, "a diffusivity ratio is positive"),
        Parameter(rho, 28.0, "Rayleigh number ratio"),
        Parameter(beta, sp.Rational(8, 3), "aspect factor", 0, "a geometric factor is positive"),
    ),
    rhs=(sigma * (y - x), x * (rho - z) - y, x * y - beta * z),
    starts={"off_origin": (1, 1, 1)},
)
