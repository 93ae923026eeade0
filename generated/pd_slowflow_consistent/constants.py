# GENERATED FILE - DO NOT EDIT. Written by `make derive` (robochaos.derive) from derive/models/pd_mms.py (variant consistent); sympy 1.14.0.
"""The derived constants of `pd_slowflow_consistent` in plain Python, the same expressions as the
kernels' _derived, on numpy scalars (IEEE arithmetic, as the kernels': a NaN, not an exception):
coefficients without a compiler (robochaos.runtime.constants); and its named starts, which only
Python reads (so that editing one compiles nothing)."""

import numpy as np
from numpy import arccos as acos, arcsin as asin, arctan as atan, arctan2 as atan2  # noqa: F401
from numpy import cos, cosh, e, exp, fabs, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from numpy import power as pow  # noqa: F401

N = 4
NP = 12
NC = 44
NSTART = 1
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
C_P1 = 12
C_P2 = 13
C_P3 = 14
C_Sn = 15
C_Kpn = 16
C_Kvn = 17
C_E1 = 18
C_E2 = 19
C_Lq3 = 20
C_Lq2 = 21
C_Lq1 = 22
C_omega1 = 23
C_omega2 = 24
C_c21 = 25
C_c22 = 26
C_E_f = 27
C_F1 = 28
C_F2 = 29
C_sigma1 = 30
C_theta1 = 31
C_theta2 = 32
C_J14r = 33
C_J121 = 34
C_J122 = 35
C_J124 = 36
C_J123 = 37
C_J221 = 38
C_J222 = 39
C_J224 = 40
C_J223 = 41
C_time_rate = 42
C_forcing_period = 43


def derived(parameters, real_root=None):
    """The constant vector (parameters, derived constants, time_rate, forcing_period); `real_root`
    finds the k-th largest real root of a polynomial whose coefficients are consecutive constants."""
    c = np.zeros(NC)
    c[:NP] = parameters
    w0 = 1.0/(c[C_I2] + c[C_m2]*(c[C_r2]*c[C_r2]))
    c[C_P1] = w0*(c[C_I1] + c[C_m1]*(c[C_r1]*c[C_r1]))
    c[C_P2] = (c[C_l1]*c[C_l1])*c[C_m2]*w0
    c[C_P3] = c[C_r2]/c[C_l1]
    c[C_Sn] = w0
    c[C_Kpn] = c[C_Kp]*w0/(c[C_Omega]*c[C_Omega])
    c[C_Kvn] = c[C_Kv]*w0/c[C_Omega]
    c[C_E1] = -1.0/2.0*c[C_Kpn] + (1.0/2.0)*c[C_Sn]
    c[C_E2] = (1.0/2.0)*c[C_Kvn]
    w1 = (c[C_P2]*c[C_P2])
    w2 = (c[C_P3]*c[C_P3])*w1
    w3 = c[C_P1] + c[C_P2]
    c[C_Lq3] = -w2 + w3
    w4 = 2*c[C_Kpn]
    w5 = c[C_P2]*c[C_P3]
    w6 = c[C_Kpn]*c[C_P1] + c[C_Kpn]*c[C_P2] + w4*w5 + w4
    c[C_Lq2] = w6
    w7 = (c[C_Kpn]*c[C_Kpn])
    w8 = 4*w7
    w9 = 8*w7
    c[C_Lq1] = (
        (c[C_P1]*c[C_P1])*w7 + 2*c[C_P1]*c[C_P2]*w7 + c[C_P1]*w5*w8 + c[C_P3]*w1*w8 + w1*w7 + w2*w9
        + w5*w9 + w8
    )
    w10 = 1.0/c[C_Lq3]
    w11 = sqrt(c[C_Lq1])
    w12 = (1.0/2.0)*sqrt(2)
    c[C_omega1] = w12*sqrt(w10*(c[C_Lq2] + w11))
    c[C_omega2] = w12*sqrt(w10*(c[C_Lq2] - w11))
    w13 = (c[C_omega1]*c[C_omega1])
    w14 = 1.0/(w5 + 1)
    w15 = 2*w5
    w16 = w15 + w3 + 1
    c[C_c21] = -w14*(-c[C_Kpn] + w13*w16)/w13
    w17 = (c[C_omega2]*c[C_omega2])
    c[C_c22] = -w14*(-c[C_Kpn] + w16*w17)/w17
    c[C_E_f] = c[C_P1] + c[C_P2] - w2 - w6 + w7
    w18 = 1.0/c[C_E_f]
    w19 = -c[C_Af1] + c[C_Af2]
    c[C_F1] = w18*(c[C_Af1]*c[C_Kpn] + c[C_Af2]*w5 + w19)
    c[C_F2] = (
        w18*(c[C_Af1]*c[C_P2]*c[C_P3] + c[C_Af2]*c[C_Kpn] - c[C_Af2]*c[C_P1] - c[C_Af2]*c[C_P2]
        - c[C_Af2]*w15 - w19)
    )
    c[C_sigma1] = 3 - c[C_omega1]
    c[C_theta1] = c[C_sigma1]
    c[C_theta2] = 0
    w20 = 2*c[C_omega1]
    w21 = 4*c[C_omega1]
    w22 = c[C_c21]*w21
    w23 = (c[C_c21]*c[C_c21])
    w24 = 1.0/(c[C_P1]*w20 + c[C_P2]*w20 + w20*w23 + w20 + w21*w5 + w22*w5 + w22)
    w25 = (c[C_E1]*c[C_E1]*c[C_E1])
    w26 = w24*w25*w5
    w27 = (c[C_F2]*c[C_F2])
    w28 = c[C_F1]*w26*w27
    w29 = (c[C_F1]*c[C_F1])
    c[C_J14r] = (
        -3.0/2.0*(c[C_F2]*c[C_F2]*c[C_F2])*w26 + c[C_F2]*c[C_P2]*c[C_P3]*c[C_c21]*w24*w25*w29
        - 1.0/2.0*c[C_c21]*w28 - 3*w28
    )
    w30 = c[C_Kvn]*c[C_omega1]*w24
    c[C_J121] = w23*w30 + w30
    w31 = w15*w24
    w32 = w23*w31
    w33 = (c[C_E1]*c[C_E1])
    w34 = c[C_F1]*c[C_F2]*w33
    w35 = w29*w33
    w36 = w13*w31
    w37 = w27*w33
    w38 = w36*w37
    c[C_J122] = c[C_c21]*w38 + w32*w34 + w32*w35 + w38
    w39 = w17*w32
    w40 = (c[C_c22]*c[C_c22])
    w41 = w36*w40
    c[C_J124] = c[C_c21]*w41 + c[C_c22]*w39 + w39 + w41
    c[C_J123] = (c[C_c21]*c[C_c21]*c[C_c21])*w36 + w13*w32
    w42 = 2*c[C_omega2]
    w43 = 4*c[C_omega2]
    w44 = c[C_c22]*w43
    w45 = 1.0/(c[C_P1]*w42 + c[C_P2]*w42 + w40*w42 + w42 + w43*w5 + w44*w5 + w44)
    w46 = c[C_Kvn]*c[C_omega2]*w45
    c[C_J221] = w40*w46 + w46
    w47 = w15*w40*w45
    w48 = w15*w17*w45
    w49 = w37*w48
    c[C_J222] = c[C_c22]*w49 + w34*w47 + w35*w47 + w49
    c[C_J224] = (c[C_c22]*c[C_c22]*c[C_c22])*w48 + w40*w48
    w50 = w23*w48
    w51 = w13*w47
    c[C_J223] = c[C_c21]*w51 + c[C_c22]*w50 + w50 + w51
    c[C_time_rate] = c[C_Omega]
    c[C_forcing_period] = 0
    return c


def starts(c):
    """The named starting states (small) at the
    constant vector c, shape (NSTART, N): plain Python, so that editing a start compiles nothing."""
    out = np.zeros(NSTART * N)
    out[0] = 1.0/100.0
    out[1] = 1.0/100.0
    out[2] = 1.0/100.0
    out[3] = 1.0/100.0
    return out.reshape(NSTART, N)
