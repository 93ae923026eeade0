"""A system file that prints while it is loaded: --json output must stay clean."""

import os

import sympy as sp

from robochaos import Parameter, System

print("hello from a chatty system file")
os.write(1, b"and straight to the file descriptor\n")
t, x, a = sp.symbols("t x a", real=True)
system = System(
    name="chatty", time=t, states=(x,), parameters=(Parameter(a, -1.0, "rate"),), rhs=(a * x,), starts={"one": (1,)}
)
