"""The slow flow of a subharmonic resonance of order 1/3 (Nayfeh and Mook, sec. 4.1.3, in normal
form): A' = (-mu + i sigma) A + i alpha |A|^2 A + i kappa conj(A)^2, A = x1 + i y1. It commutes with
A -> e^{2 pi i/3} A, so its nonzero fixed points come in threes, with |A| = a solving
mu^2 + (sigma + alpha a^2)^2 = kappa^2 a^2."""

import sympy as sp

from robochaos.derive.system import Parameter, System

t, x1, y1 = sp.symbols("t x1 y1", real=True)
mu, sigma, alpha, kappa = sp.symbols("mu sigma alpha kappa", real=True)
r2 = x1**2 + y1**2
system = System(
    name="subharmonic",
    time=t,
    states=(x1, y1),
    parameters=(
        Parameter(mu, 0.1, "damping"),
        Parameter(sigma, -1.0, "detuning"),
        Parameter(alpha, 1.0, "cubic coefficient"),
        Parameter(kappa, 1.0, "subharmonic forcing"),
    ),
    rhs=(
        -mu * x1 - sigma * y1 - alpha * r2 * y1 + 2 * kappa * x1 * y1,
        sigma * x1 - mu * y1 + alpha * r2 * x1 + kappa * (x1**2 - y1**2),
    ),
)
