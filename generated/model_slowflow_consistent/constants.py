# GENERATED FILE - DO NOT EDIT. Written by `make derive` (robochaos.derive) from derive/models/model_based_mms.py (variant consistent); sympy 1.14.0.
"""The derived constants of `model_slowflow_consistent` in plain Python, the same expressions as the
kernels' _derived, on numpy scalars (IEEE arithmetic, as the kernels': a NaN, not an exception):
coefficients without a compiler (robochaos.runtime.constants); and its named starts, which only
Python reads (so that editing one compiles nothing)."""

import numpy as np
from numpy import arccos as acos, arcsin as asin, arctan as atan, arctan2 as atan2  # noqa: F401
from numpy import cos, cosh, e, exp, fabs, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from numpy import power as pow  # noqa: F401

N = 4
NP = 13
NC = 48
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
C_E1 = 22
C_E2 = 23
C_Lq3 = 24
C_Lq2 = 25
C_Lq1 = 26
C_omega1 = 27
C_omega2 = 28
C_c21 = 29
C_c22 = 30
C_E_f = 31
C_F1 = 32
C_F2 = 33
C_sigma1 = 34
C_theta1 = 35
C_theta2 = 36
C_J14r = 37
C_J121 = 38
C_J122 = 39
C_J124 = 40
C_J123 = 41
C_J221 = 42
C_J222 = 43
C_J224 = 44
C_J223 = 45
C_time_rate = 46
C_forcing_period = 47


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
    w7 = (1.0/2.0)*c[C_Kpn]
    c[C_E1] = 1.0/2.0 - w7
    c[C_E2] = (1.0/2.0)*c[C_Kvn]
    w8 = (c[C_P2]*c[C_P2])
    w9 = (c[C_P3]*c[C_P3])*w8
    w10 = c[C_P1] + c[C_P2]
    c[C_Lq3] = w10 - w9
    w11 = c[C_Kpn]*c[C_alpha1]
    w12 = c[C_Kpn]*c[C_alpha3]
    w13 = c[C_Kpn]*c[C_alpha2]
    w14 = c[C_P2]*c[C_P3]
    w15 = 2*w14
    w16 = c[C_P1]*w12 + c[C_P2]*w12 + w11 - w12 - w13*w15
    c[C_Lq2] = w16
    w17 = (c[C_Kpn]*c[C_Kpn])
    w18 = (c[C_alpha3]*c[C_alpha3])
    w19 = w17*w18
    w20 = c[C_alpha1]*w17
    w21 = c[C_alpha3]*w20
    w22 = 2*w21
    w23 = (c[C_alpha2]*c[C_alpha2])
    w24 = w17*w23
    w25 = 4*w24
    w26 = 2*w19
    w27 = c[C_P1]*w26
    w28 = 4*c[C_alpha2]
    w29 = w14*w28
    w30 = c[C_alpha3]*w17
    w31 = w29*w30
    w32 = 4*w9
    c[C_Lq1] = (
        (c[C_P1]*c[C_P1])*w19 - c[C_P1]*w22 + c[C_P1]*w25 - c[C_P1]*w31 - c[C_P2]*w22 + c[C_P2]*w25
        + c[C_P2]*w26 + c[C_P2]*w27 - c[C_P3]*w28*w30*w8 + (c[C_alpha1]*c[C_alpha1])*w17 - w19*w32
        + w19*w8 + w19 - w20*w29 + w21*w32 - w22 + w27 + w31
    )
    w33 = 1.0/c[C_Lq3]
    w34 = sqrt(c[C_Lq1])
    w35 = (1.0/2.0)*sqrt(2)
    c[C_omega1] = w35*sqrt(w33*(c[C_Lq2] + w34))
    c[C_omega2] = w35*sqrt(w33*(c[C_Lq2] - w34))
    w36 = (c[C_omega1]*c[C_omega1])
    w37 = w14 + 1
    w38 = w12 + w13
    w39 = w10 + w15 + 1
    w40 = 2*w13
    w41 = w11 + w40
    c[C_c21] = (w36*w39 - w41)/(-w36*w37 + w38)
    w42 = (c[C_omega2]*c[C_omega2])
    c[C_c22] = (w39*w42 - w41)/(-w37*w42 + w38)
    c[C_E_f] = c[C_P1] + c[C_P2] + c[C_alpha1]*c[C_alpha3]*w17 - w16 - w19 - w24 - w9
    w43 = 1.0/c[C_E_f]
    w44 = c[C_Af1]*c[C_Kpn]
    w45 = c[C_Af1]*c[C_alpha3]
    w46 = c[C_Af1]*c[C_alpha2]
    w47 = c[C_Af2]*c[C_alpha2]
    w48 = c[C_Af2]*c[C_alpha3]
    w49 = -c[C_Af1]*c[C_alpha1] + w14*w48 + w45 - w46 - w47
    c[C_F1] = w43*(w11*w45 + w14*w45 + w14*w46 - w18*w44 - w23*w44 + w49)
    w50 = c[C_Af2]*c[C_Kpn]
    c[C_F2] = (
        w43*(c[C_Af1]*c[C_P2]*c[C_P3]*c[C_alpha1] + c[C_Af2]*c[C_Kpn]*c[C_alpha1]*c[C_alpha3]
        + c[C_Af2]*c[C_P2]*c[C_P3]*c[C_alpha2] - c[C_P1]*w45 - c[C_P1]*w46 - c[C_P1]*w48
        - c[C_P2]*w45 - c[C_P2]*w46 - c[C_P2]*w48 - w15*w45 - w18*w50 - w23*w50 - w49)
    )
    c[C_sigma1] = 3 - c[C_omega1]
    c[C_theta1] = c[C_sigma1]
    c[C_theta2] = 0
    w51 = (c[C_F2]*c[C_F2]*c[C_F2])
    w52 = (c[C_E1]*c[C_E1]*c[C_E1])
    w53 = 2*c[C_omega1]
    w54 = 4*c[C_omega1]
    w55 = c[C_c21]*w54
    w56 = (c[C_c21]*c[C_c21])
    w57 = 1.0/(c[C_P1]*w53 + c[C_P2]*w53 + w14*w54 + w14*w55 + w53*w56 + w53 + w55)
    w58 = c[C_alpha2]*w57
    w59 = w52*w58
    w60 = w51*w59
    w61 = (c[C_F2]*c[C_F2])
    w62 = (c[C_E1]*c[C_E1])
    w63 = w61*w62
    w64 = w46*w57
    w65 = w63*w64
    w66 = w47*w57
    w67 = (1.0/4.0)*w63
    w68 = c[C_F1]*w61
    w69 = w59*w68
    w70 = w52*w57
    w71 = w14*w70
    w72 = c[C_Af2]*w13
    w73 = w57*w72
    w74 = w68*w71
    w75 = (c[C_F1]*c[C_F1])
    w76 = c[C_F2]*c[C_c21]
    w77 = w75*w76
    w78 = c[C_c21]*w57
    w79 = w13*w78
    c[C_J14r] = (
        c[C_Af1]*w67*w79 - 1.0/4.0*c[C_c21]*w65 + c[C_c21]*w69*w7 - 1.0/2.0*c[C_c21]*w74
        + w13*w68*w70 - 3.0/2.0*w51*w71 - w59*w77 + w60*w7 + w60 + w65*w7 - 1.0/2.0*w65 - w66*w67
        + w67*w73 + 2*w69 + w71*w77 - 3*w74
    )
    w80 = c[C_Kvn]*c[C_alpha1]
    w81 = c[C_omega1]*w57
    w82 = c[C_Kvn]*w53
    w83 = w58*w82
    w84 = c[C_Kvn]*c[C_alpha3]
    c[C_J121] = c[C_alpha3]*w78*w82 + c[C_c21]*w83 + w56*w81*w84 + w80*w81 + w83
    w85 = c[C_E1]*w76
    w86 = w56*w57
    w87 = c[C_E1]*c[C_F2]
    w88 = w46*w87
    w89 = w40*w57
    w90 = c[C_F1]*w62
    w91 = 4*w76*w90
    w92 = 2*w58
    w93 = c[C_c21]*w92
    w94 = c[C_Af1]*w87
    w95 = w13*w94
    w96 = 4*w79
    w97 = w62*w75
    w98 = c[C_F2]*w90
    w99 = w15*w86
    w100 = w15*w57
    w101 = w15*w36
    c[C_J122] = (
        -c[C_Af1]*w85*w89 + w100*w36*w63 + w101*w63*w78 - w13*w57*w91 - w56*w89*w98 - w56*w92*w97
        + w58*w91 - w63*w89 + w63*w93 - w63*w96 + 2*w64*w85 + w66*w85 - w73*w85 + w86*w88 - w86*w95
        + w97*w99 + w98*w99
    )
    w102 = 4*c[C_c22]
    w103 = (c[C_c22]*c[C_c22])
    w104 = c[C_c22]*w56
    w105 = c[C_c21]*w102
    w106 = w42*w56
    w107 = w100*w106
    w108 = w103*w36
    w109 = w103*w42
    c[C_J124] = (
        c[C_c22]*w107 + w100*w108 - w102*w79 - w103*w89 - w103*w96 - w104*w89 + w105*w42*w58
        - w106*w92 + w107 + w108*w15*w78 + w109*w93
    )
    w110 = 3*w13
    w111 = (c[C_c21]*c[C_c21]*c[C_c21])
    w112 = w111*w57
    w113 = w36*w58
    c[C_J123] = w101*w112 + w101*w86 - w110*w112 - w110*w86 + w111*w113 + w113*w56
    w114 = 2*c[C_omega2]
    w115 = 4*c[C_omega2]
    w116 = c[C_c22]*w115
    w117 = 1.0/(c[C_P1]*w114 + c[C_P2]*w114 + w103*w114 + w114 + w115*w14 + w116*w14 + w116)
    w118 = c[C_omega2]*w117
    w119 = c[C_alpha2]*w117
    w120 = c[C_Kvn]*w114*w119
    w121 = c[C_c22]*w117
    c[C_J221] = c[C_c22]*w120 + w103*w118*w84 + w114*w121*w84 + w118*w80 + w120
    w122 = w121*w87
    w123 = w103*w117
    w124 = w117*w40
    w125 = 2*w119
    w126 = w117*w13
    w127 = w102*w126
    w128 = w103*w97
    w129 = w103*w124
    w130 = w117*w15
    w131 = w42*w63
    w132 = w121*w15
    c[C_J222] = (
        -c[C_c22]*w124*w94 + c[C_c22]*w125*w63 + w102*w119*w98 + 2*w121*w88 + w122*w47 - w122*w72
        + w123*w15*w98 + w123*w88 - w123*w95 - w124*w63 - w125*w128 - w127*w63 - w127*w98
        + w128*w130 - w129*w98 + w130*w131 + w131*w132
    )
    w133 = w110*w117
    w134 = (c[C_c22]*c[C_c22]*c[C_c22])
    w135 = w134*w42
    c[C_J224] = -w103*w133 + w109*w119 + w109*w130 + w119*w135 + w130*w135 - w133*w134
    w136 = w108*w130
    c[C_J223] = (
        -c[C_c21]*w129 + c[C_c21]*w136 + w104*w125*w36 + w105*w119*w36 - w105*w126 + w106*w130
        + w106*w132 - w108*w125 - w124*w56 - w127*w56 + w136
    )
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
