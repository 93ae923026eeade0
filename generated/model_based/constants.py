# GENERATED FILE - DO NOT EDIT. Written by `make derive` (robochaos.derive) from derive/models/model_based.py; sympy 1.14.0.
"""The derived constants of `model_based` in plain Python, the same expressions as the
kernels' _derived, on numpy scalars (IEEE arithmetic, as the kernels': a NaN, not an exception):
coefficients without a compiler (robochaos.runtime.constants); and its named starts, which only
Python reads (so that editing one compiles nothing)."""

import numpy as np
from numpy import arccos as acos, arcsin as asin, arctan as atan, arctan2 as atan2  # noqa: F401
from numpy import cos, cosh, e, exp, fabs, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from numpy import power as pow  # noqa: F401

N = 4
NP = 13
NC = 24
NSTART = 2
# the slots of c: parameters 0..NP-1, then the derived constants
C_m1 = 0
C_m2 = 1
C_l1 = 2
C_r1 = 3
C_r2 = 4
C_I1 = 5
C_I2 = 6
C_Af1 = 7
C_Af2 = 8
C_Kp = 9
C_Kv = 10
C_Omega = 11
C_e = 12
C_P1 = 13
C_P2 = 14
C_P3 = 15
C_Sn = 16
C_alpha1 = 17
C_alpha2 = 18
C_alpha3 = 19
C_Kpn = 20
C_Kvn = 21
C_time_rate = 22
C_forcing_period = 23


def derived(parameters, real_root=None):
    """The constant vector (parameters, derived constants, time_rate, forcing_period); `real_root`
    finds the k-th largest real root of a polynomial whose coefficients are consecutive constants."""
    c = np.zeros(NC)
    c[:NP] = parameters
    w0 = c[C_m1]*(c[C_r1]*c[C_r1])
    w1 = c[C_m2]*(c[C_r2]*c[C_r2])
    w2 = 1.0/(c[C_I2] + w1)
    c[C_P1] = w2*(c[C_I1] + w0)
    w3 = (c[C_l1]*c[C_l1])*c[C_m2]
    c[C_P2] = w2*w3
    c[C_P3] = c[C_r2]/c[C_l1]
    c[C_Sn] = w2
    w4 = c[C_e] + 1
    w5 = (w4*w4*w4)
    w6 = c[C_I2]*w4 + w1*w5
    c[C_alpha1] = w2*(c[C_I1]*w4 + w0*w5 + w3*w5 + w6)
    c[C_alpha2] = c[C_l1]*c[C_m2]*c[C_r2]*w2*w5
    c[C_alpha3] = w2*w6
    c[C_Kpn] = c[C_Kp]/(c[C_Omega]*c[C_Omega])
    c[C_Kvn] = c[C_Kv]/c[C_Omega]
    c[C_time_rate] = c[C_Omega]
    c[C_forcing_period] = 2*pi
    return c


def starts(c):
    """The named starting states (rest, desired) at the
    constant vector c, shape (NSTART, N): plain Python, so that editing a start compiles nothing."""
    out = np.zeros(NSTART * N)
    out[0] = 0
    out[1] = 0
    out[2] = 0
    out[3] = 0
    out[4] = 0
    out[5] = 0
    out[6] = c[C_Af1]
    out[7] = c[C_Af2]
    return out.reshape(NSTART, N)
