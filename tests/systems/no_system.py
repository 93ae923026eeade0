"""A file that defines no `system`: the CLI must refuse it."""

import sympy as sp

x = sp.Symbol("x")
