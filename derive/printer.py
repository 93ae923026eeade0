"""Print sympy expressions as Cython/C expressions over array slots.

Each symbol prints as its slot (`y[0]`, `c[3]`, `t`); a symbol without a slot is an error at
generation time, before any compiler runs. Small integer powers become products (pow() is
slow and gcc only rewrites pow(x, 2) without -ffast-math).
"""

from __future__ import annotations

import re

import sympy as sp
from sympy.printing.c import C99CodePrinter

from .realroot import MAX_DEGREE, RealRoot
from .system import SystemDefinitionError

# The math functions the kernels may call; each is cimported from libc.math by the template.
LIBM = (
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "atan2",
    "sinh",
    "cosh",
    "tanh",
    "exp",
    "log",
    "sqrt",
    "pow",
    "fabs",
)

_MAX_UNROLLED_POWER = 4  # x**4 as three multiplications beats pow(); above that pow() is fine


class KernelPrinter(C99CodePrinter):
    """C99 printer whose symbols are slots of the kernel arrays."""

    def __init__(self, slots: dict):
        super().__init__({"full_prec": True})
        self._slots = {sp.Symbol(str(k)) if not isinstance(k, sp.Symbol) else k: v for k, v in slots.items()}

    def _print_Symbol(self, expr):
        try:
            return self._slots[expr]
        except KeyError:
            raise SystemDefinitionError(f"`{expr}` is missing from the argument sequences (no kernel slot)") from None

    def _print_Pow(self, expr):
        base, exp = expr.args
        if exp.is_Integer and 0 < abs(int(exp)) <= _MAX_UNROLLED_POWER:
            b = self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Mul"])
            prod = "*".join([b] * abs(int(exp)))
            if abs(int(exp)) > 1:  # parenthesised: the C printer may place it in a denominator
                prod = f"({prod})"
            return prod if exp > 0 else f"1.0/{prod}"
        if exp == sp.S.Half:
            return f"sqrt({self._print(base)})"
        if exp == -sp.S.Half:
            return f"1.0/sqrt({self._print(base)})"
        return f"pow({self._print(base)}, {self._print(sp.Float(exp) if exp.is_Rational else exp)})"

    def doprint(self, expr, assign_to=None):
        for f in sorted(expr.atoms(sp.Function), key=str):
            name = "fabs" if isinstance(f, sp.Abs) else type(f).__name__
            if name not in LIBM and not isinstance(f, RealRoot):
                raise SystemDefinitionError(
                    f"`{f}` uses `{name}`, which the kernels cannot compute (allowed: {', '.join(LIBM)})"
                )
        return super().doprint(expr, assign_to)

    def _root_args(self, expr) -> tuple[int, int, int]:
        """(first coefficient slot, degree, k) of a RealRoot over consecutive constant slots."""
        k, *coefficients = expr.args
        slots = [self._slots.get(c) if isinstance(c, sp.Symbol) else None for c in coefficients]
        index = [int(m.group(1)) if s and (m := re.fullmatch(r"c\[(\d+)\]", s)) else None for s in slots]
        if None in index or index != list(range(index[0], index[0] + len(index))):
            raise SystemDefinitionError(
                f"`{expr}`: the coefficients of a RealRoot must be consecutive derived constants"
            )
        if len(index) - 1 > MAX_DEGREE:
            raise SystemDefinitionError(
                f"`{expr}` has degree {len(index) - 1}; the kernels find roots up to degree {MAX_DEGREE}"
            )
        return index[0], len(index) - 1, int(k)

    def _print_RealRoot(self, expr):
        """_real_root(&c[first], degree, k) over consecutive constant slots (templates/roots.pxi.j2)."""
        first, degree, k = self._root_args(expr)
        return f"_real_root(&c[{first}], {degree}, {k})"

    def _print_Pi(self, expr):
        return "M_PI"

    def _print_Exp1(self, expr):
        return "M_E"

    def _print_Piecewise(self, expr):
        raise SystemDefinitionError(f"`{expr}` is piecewise; the kernels need smooth closed forms")

    def emptyPrinter(self, expr):
        raise SystemDefinitionError(f"`{expr}` ({type(expr).__name__}) cannot be printed as kernel code")


class PythonPrinter(KernelPrinter):
    """The same expressions as plain Python over the list c (templates/constants.py.j2): math's
    functions, and the root finder of runtime/constants.py for RealRoot."""

    def _print_RealRoot(self, expr):
        first, degree, k = self._root_args(expr)
        return f"real_root(c, {first}, {degree}, {k})"

    def _print_Pi(self, expr):
        return "pi"

    def _print_Exp1(self, expr):
        return "e"
