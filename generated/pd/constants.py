# GENERATED FILE - DO NOT EDIT. Written by `make derive` (robochaos.derive) from derive/models/pd.py; sympy 1.14.0.
"""The derived constants of `pd` in plain Python, the same expressions as the
kernels' _derived, on numpy scalars (IEEE arithmetic, as the kernels': a NaN, not an exception):
coefficients without a compiler (robochaos.runtime.constants)."""

import numpy as np
from numpy import arccos as acos, arcsin as asin, arctan as atan, arctan2 as atan2  # noqa: F401
from numpy import cos, cosh, e, exp, fabs, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from numpy import power as pow  # noqa: F401

NP = 12
NC = 20


def derived(parameters, real_root=None):
    """The constant vector (parameters, derived constants, time_rate, forcing_period); `real_root`
    finds the k-th largest real root of a polynomial whose coefficients are consecutive constants."""
    c = np.zeros(NC)
    c[:NP] = parameters
    c[12] = (c[5] + c[0]*(c[3]*c[3]))/(c[6] + c[1]*(c[4]*c[4]))
    c[13] = (c[2]*c[2])*c[1]/(c[6] + c[1]*(c[4]*c[4]))
    c[14] = c[4]/c[2]
    c[15] = 1.0/(c[6] + c[1]*(c[4]*c[4]))
    c[16] = c[9]/((c[11]*c[11])*(c[6] + c[1]*(c[4]*c[4])))
    c[17] = c[10]/(c[11]*(c[6] + c[1]*(c[4]*c[4])))
    c[18] = c[11]
    c[19] = 2*pi
    return c
