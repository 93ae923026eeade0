"""RealRoot(k, c0, ..., cn): the k-th largest root of c0 + c1 x + ... + cn x^n, all roots real.

Natural frequencies of more than two degrees of freedom have no usable closed form: the engine
names the characteristic polynomial's coefficients and leaves omega_k^2 as this root, which the
kernels compute numerically (runtime/roots.pxi, Laguerre's method from above) and sympy
evaluates with numpy (lambdify) or exactly for rational coefficients. NaN where the roots are not
all real or the leading coefficient is zero.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp
from mpmath.libmp import prec_to_dps

from .system import SystemDefinitionError

_REAL = 1e-4  # |Im| / (1 + |root|) below this: a multiple real root split by rounding (eps^(1/3) if triple)


def real_root(k, *coefficients) -> float:
    """The numeric value (numpy), for lambdify and tests: the same contract as the kernels'."""
    c = np.array(coefficients, dtype=float)
    if c[-1] == 0 or not np.all(np.isfinite(c)) or not 1 <= k < len(c):
        return math.nan
    roots = np.roots(c[::-1])
    if np.any(np.abs(roots.imag) > _REAL * (1 + np.abs(roots))):
        return math.nan
    return float(np.sort(roots.real)[::-1][int(k) - 1])


class RealRoot(sp.Function):
    """RealRoot(k, c0, ..., cn): the k-th largest (k = 1 the largest) root of sum_j c_j x^j."""

    is_real = True
    _imp_ = staticmethod(real_root)  # lambdify's numeric implementation

    @classmethod
    def eval(cls, k, *coefficients):
        if not (k.is_Integer and 1 <= k <= len(coefficients) - 1):
            raise SystemDefinitionError(
                f"RealRoot({k}, ...): k must be an integer in 1..{len(coefficients) - 1} "
                f"(the polynomial has degree {len(coefficients) - 1})"
            )
        if all(c.is_Rational for c in coefficients) and coefficients[-1] != 0:
            x = sp.Dummy("x")
            roots = sp.Poly(sum(c * x**j for j, c in enumerate(coefficients)), x).real_roots()
            if len(roots) == len(coefficients) - 1:
                return sorted(roots, key=lambda r: -r.evalf(30))[int(k) - 1]
        return None

    def _eval_evalf(self, prec):
        if all(a.is_number for a in self.args):
            return sp.Float(real_root(*(float(a) for a in self.args)), prec_to_dps(prec))
        return None

    def _latex(self, printer):
        k, *c = self.args
        x = sp.Symbol("lambda")
        poly = printer._print(sp.Add(*[ci * x**j for j, ci in enumerate(c)], evaluate=False))
        return f"\\lambda_{{{printer._print(k)}}}\\left[{poly}\\right]"
