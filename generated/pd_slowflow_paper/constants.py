# GENERATED FILE - DO NOT EDIT. Written by `make derive` (robochaos.derive) from derive/models/pd_mms.py (variant paper); sympy 1.14.0.
"""The derived constants of `pd_slowflow_paper` in plain Python, the same expressions as the
kernels' _derived, on numpy scalars (IEEE arithmetic, as the kernels': a NaN, not an exception):
coefficients without a compiler (robochaos.runtime.constants); and its named starts, which only
Python reads (so that editing one compiles nothing)."""

import numpy as np
from numpy import arccos as acos, arcsin as asin, arctan as atan, arctan2 as atan2  # noqa: F401
from numpy import cos, cosh, e, exp, fabs, log, pi, sin, sinh, sqrt, tan, tanh  # noqa: F401
from numpy import power as pow  # noqa: F401

N = 4
NP = 12
NC = 92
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
C_J14 = 34
C_J131 = 35
C_J132 = 36
C_J121 = 37
C_J122 = 38
C_J124 = 39
C_J123 = 40
C_J221 = 41
C_J222 = 42
C_J224 = 43
C_J231 = 44
C_J232 = 45
C_J223 = 46
C_D11 = 47
C_D12 = 48
C_R11 = 49
C_R21 = 50
C_R121 = 51
C_R221 = 52
C_R122 = 53
C_R222 = 54
C_R123 = 55
C_R223 = 56
C_R124 = 57
C_R224 = 58
C_R13 = 59
C_R23 = 60
C_R14 = 61
C_R24 = 62
C_L11 = 63
C_L121 = 64
C_L122 = 65
C_L123 = 66
C_L124 = 67
C_L13 = 68
C_L14 = 69
C_D21 = 70
C_D22 = 71
C_S11 = 72
C_S21 = 73
C_S121 = 74
C_S221 = 75
C_S122 = 76
C_S222 = 77
C_S123 = 78
C_S223 = 79
C_S124 = 80
C_S224 = 81
C_S13 = 82
C_S23 = 83
C_L21 = 84
C_L221 = 85
C_L222 = 86
C_L223 = 87
C_L224 = 88
C_L23 = 89
C_time_rate = 90
C_forcing_period = 91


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
    w9 = 2*c[C_P1]
    w10 = 8*w7
    c[C_Lq1] = (
        (c[C_P1]*c[C_P1])*w7 + c[C_P1]*w5*w8 + c[C_P2]*w7*w9 + c[C_P3]*w1*w8 + w1*w7 + w10*w2
        + w10*w5 + w8
    )
    w11 = 1.0/c[C_Lq3]
    w12 = sqrt(c[C_Lq1])
    w13 = (1.0/2.0)*sqrt(2)
    c[C_omega1] = w13*sqrt(w11*(c[C_Lq2] + w12))
    c[C_omega2] = w13*sqrt(w11*(c[C_Lq2] - w12))
    w14 = (c[C_omega1]*c[C_omega1])
    w15 = 1.0/(w5 + 1)
    w16 = 2*w5
    w17 = w16 + w3 + 1
    c[C_c21] = -w15*(-c[C_Kpn] + w14*w17)/w14
    w18 = (c[C_omega2]*c[C_omega2])
    c[C_c22] = -w15*(-c[C_Kpn] + w17*w18)/w18
    c[C_E_f] = c[C_P1] + c[C_P2] - w2 - w6 + w7
    w19 = 1.0/c[C_E_f]
    w20 = -c[C_Af1] + c[C_Af2]
    c[C_F1] = w19*(c[C_Af1]*c[C_Kpn] + c[C_Af2]*w5 + w20)
    c[C_F2] = (
        w19*(c[C_Af1]*c[C_P2]*c[C_P3] + c[C_Af2]*c[C_Kpn] - c[C_Af2]*c[C_P1] - c[C_Af2]*c[C_P2]
        - c[C_Af2]*w16 - w20)
    )
    c[C_sigma1] = 1 - 1.0/3.0*c[C_omega1]
    c[C_theta1] = 3*c[C_sigma1]
    c[C_theta2] = c[C_sigma1]
    w21 = 2*c[C_omega1]
    w22 = 4*c[C_omega1]
    w23 = c[C_c21]*w22
    w24 = w22*w5
    w25 = (c[C_c21]*c[C_c21])
    w26 = 1.0/(c[C_P1]*w21 + c[C_P2]*w21 + w21*w25 + w21 + w23*w5 + w23 + w24)
    w27 = (c[C_E1]*c[C_E1]*c[C_E1])*w26
    w28 = (c[C_F2]*c[C_F2]*c[C_F2])*w5
    w29 = (3.0/2.0)*w28
    w30 = (9.0/2.0)*w28
    w31 = (c[C_E2]*c[C_E2])
    w32 = w26*w31
    w33 = c[C_E1]*w32
    w34 = (c[C_F2]*c[C_F2])
    w35 = w34*w5
    w36 = c[C_F1]*w35
    w37 = 3*w36
    w38 = (c[C_F1]*c[C_F1])
    w39 = w38*w5
    w40 = c[C_F2]*w39
    w41 = c[C_c21]*w40
    w42 = 9*w36
    w43 = (1.0/2.0)*c[C_c21]
    w44 = w36*w43
    w45 = (3.0/2.0)*c[C_c21]*w36
    w46 = 3*w41
    c[C_J14r] = -w27*w29 - w27*w37 + w27*w41 - w27*w44 + w30*w33 + w33*w42 + w33*w45 - w33*w46
    w47 = (c[C_E2]*c[C_E2]*c[C_E2])*w26
    w48 = (c[C_E1]*c[C_E1])
    w49 = w26*w48
    w50 = c[C_E2]*w49
    c[C_J14] = w29*w47 - w30*w50 + w37*w47 - w41*w47 - w42*w50 + w44*w47 - w45*w50 + w46*w50
    w51 = c[C_F1]*c[C_F2]
    w52 = w5*w51
    w53 = c[C_c22]*w52
    w54 = c[C_E1]*c[C_E2]
    w55 = w26*w54
    w56 = w34*w55
    w57 = 4*w5
    w58 = c[C_c22]*w57
    w59 = 4*c[C_omega2]
    w60 = w5*w59
    w61 = 2*c[C_c21]
    w62 = w5*w61
    w63 = w51*w62
    w64 = c[C_c22]*w55
    w65 = c[C_c21]*w55
    w66 = c[C_c22]*w59
    w67 = w5*w66
    w68 = w38*w62
    w69 = w16*w18
    w70 = w34*w69
    w71 = w18*w5
    w72 = w34*w71
    w73 = c[C_c22]*w71
    w74 = w34*w73
    c[C_J131] = (
        w51*w55*w67 - w51*w60*w65 + 8*w53*w55 + w55*w70 + w55*w74 + w56*w58 + w56*w60 + w56*w67
        + w63*w64 - w64*w68 + w65*w72
    )
    w75 = w51*w58
    w76 = c[C_c21]*w53
    w77 = 2*c[C_c22]
    w78 = w5*w77
    w79 = w34*w78
    w80 = 2*c[C_omega2]
    w81 = w35*w80
    w82 = w49*w81
    w83 = w32*w81
    w84 = c[C_c22]*w39
    w85 = c[C_c21]*w84
    w86 = c[C_c21]*w52
    w87 = w80*w86
    w88 = w53*w80
    w89 = w31*w72
    w90 = w26*w89
    w91 = w48*w72
    w92 = w26*w91
    w93 = w48*w74
    w94 = (1.0/2.0)*w26
    w95 = w31*w74
    c[C_J132] = (
        -c[C_c22]*w82 + c[C_c22]*w83 + w32*w75 + w32*w76 + w32*w79 - w32*w85 - w32*w87 + w32*w88
        + w43*w90 - w43*w92 - w49*w75 - w49*w76 - w49*w79 + w49*w85 + w49*w87 - w49*w88 - w82 + w83
        + w90 - w92 - w93*w94 + w94*w95
    )
    w96 = c[C_Kvn]*c[C_omega1]
    w97 = w26*w96
    c[C_J121] = w25*w97 + w97
    w98 = w16*w51
    w99 = w25*w98
    w100 = w16*w38
    w101 = w100*w25
    w102 = w14*w16
    w103 = w102*w26
    w104 = w103*w34
    w105 = w14*w5
    w106 = w105*w34
    w107 = w106*w48
    w108 = w26*w61
    w109 = w106*w31
    c[C_J122] = (
        w101*w32 + w101*w49 + w104*w31 + w104*w48 + w107*w108 + w108*w109 + w32*w99 + w49*w99
    )
    w110 = w25*w69
    w111 = (c[C_c22]*c[C_c22])
    w112 = w102*w111
    w113 = w105*w111
    w114 = w113*w61
    w115 = w25*w71
    w116 = w115*w77
    c[C_J124] = w110*w26 + w112*w26 + w114*w26 + w116*w26
    w117 = (c[C_c21]*c[C_c21]*c[C_c21])
    c[C_J123] = w103*w117 + w103*w25
    w118 = 1.0/(c[C_P1]*w80 + c[C_P2]*w80 + w111*w80 + w60 + w66 + w67 + w80)
    w119 = c[C_Kvn]*c[C_omega2]
    w120 = w118*w119
    c[C_J221] = w111*w120 + w120
    w121 = w118*w48
    w122 = w111*w98
    w123 = w118*w31
    w124 = w100*w111
    w125 = w118*w69
    w126 = w125*w34
    w127 = w118*w77
    c[C_J222] = (
        w121*w122 + w121*w124 + w122*w123 + w123*w124 + w126*w31 + w126*w48 + w127*w89 + w127*w91
    )
    w128 = (c[C_c22]*c[C_c22]*c[C_c22])
    c[C_J224] = w111*w125 + w125*w128
    w129 = w118*w54
    w130 = 8*w86
    w131 = c[C_c21]*w57
    w132 = c[C_c22]*w129
    w133 = w102*w34
    w134 = c[C_c21]*w105
    w135 = w134*w34
    c[C_J231] = (
        4*c[C_E1]*c[C_E2]*c[C_F1]*c[C_F2]*c[C_P2]*c[C_P3]*c[C_c21]*c[C_omega1]*w118
        + 2*c[C_E1]*c[C_E2]*c[C_P2]*c[C_P3]*c[C_c21]*c[C_c22]*w118*w38
        + 4*c[C_E1]*c[C_E2]*c[C_P2]*c[C_P3]*c[C_c21]*c[C_omega1]*w118*w34
        + 4*c[C_E1]*c[C_E2]*c[C_P2]*c[C_P3]*c[C_omega1]*w118*w34 - w106*w132 - w129*w130
        - w129*w131*w34 - w129*w133 - w129*w135 - w132*w24*w51 - w132*w63
    )
    w136 = w131*w51
    w137 = w34*w62
    w138 = w21*w35
    w139 = w121*w138
    w140 = w123*w138
    w141 = w21*w86
    w142 = w21*w53
    w143 = w109*w118
    w144 = w107*w118
    w145 = w135*w48
    w146 = (1.0/2.0)*w118
    w147 = (1.0/2.0)*c[C_c22]
    w148 = w135*w31
    c[C_J232] = (
        c[C_c21]*w139 - c[C_c21]*w140 - w121*w136 - w121*w137 + w121*w141 - w121*w142 - w121*w76
        + w121*w85 + w123*w136 + w123*w137 - w123*w141 + w123*w142 + w123*w76 - w123*w85 + w139
        - w140 + w143*w147 + w143 - w144*w147 - w144 - w145*w146 + w146*w148
    )
    c[C_J223] = w110*w118 + w112*w118 + w114*w118 + w116*w118
    c[C_D11] = c[C_Kpn] - w14
    c[C_D12] = w105 + w14
    w149 = 2*c[C_P2] + w57 + w9 + 2
    c[C_R11] = -w149 - w61 - w62
    w150 = w16 + 2
    c[C_R21] = -w150 - w61
    c[C_R121] = -w96
    c[C_R221] = -c[C_c21]*w96
    c[C_R122] = -w133*w31 - w133*w48 - w145 - w148
    c[C_R222] = -w107 - w109 - w31*w63 - w31*w68 - w48*w63 - w48*w68
    w151 = w105*w25
    c[C_R123] = -1.0/2.0*w105*w117 - w151
    c[C_R223] = -w134 - 3.0/2.0*w151
    c[C_R124] = -w111*w134 - w112
    c[C_R224] = -w113 - w61*w71 - w61*w73
    w152 = (c[C_E1]*c[C_E1]*c[C_E1]*c[C_E1])
    w153 = (c[C_E2]*c[C_E2]*c[C_E2]*c[C_E2])
    w154 = w31*w48
    w155 = 1.0/(w152 + w153 + 2*w154)
    w156 = w152*w155
    w157 = w153*w155
    w158 = 2*w152
    w159 = c[C_c22]*w155
    w160 = w159*w35
    w161 = w156*w81
    w162 = 2*w153
    w163 = w157*w81
    w164 = w156*w53
    w165 = w157*w53
    w166 = w155*w72
    w167 = w154*w159
    w168 = w154*w155
    w169 = w168*w34
    w170 = w168*w51
    w171 = 1.0/(4*w154 + w158 + w162)
    w172 = w171*w74
    c[C_R13] = (
        -c[C_c22]*w161 - c[C_c22]*w163 - w152*w166 - w152*w172 - w153*w166 - w153*w172 - w156*w75
        - w157*w75 - w158*w160 - w160*w162 - w161 - w163 - w164*w80 - w165*w80 - w167*w34*w57
        - 8*w167*w52 - w168*w70 - w168*w74 - w169*w60 - w169*w67 - w170*w67
    )
    w173 = w52*w80
    w174 = w51*w78
    w175 = w38*w78
    w176 = w171*w72
    c[C_R23] = (
        -w152*w176 - w153*w176 - w154*w166 + w156*w173 + w156*w84 + w157*w173 + w157*w84 - w164
        - w165 - w168*w174 + w168*w175 + w170*w60
    )
    w177 = pow(c[C_E1], 6.0)
    w178 = pow(c[C_E2], 6.0)
    w179 = w153*w48
    w180 = 3*w179
    w181 = w152*w31
    w182 = 3*w181
    w183 = 1.0/(w177 + w178 + w180 + w182)
    w184 = w177*w183
    w185 = w178*w183
    w186 = 1.0/(2*w177 + 2*w178 + 6*w179 + 6*w181)
    w187 = w177*w186
    w188 = 3*w28
    w189 = w178*w186
    w190 = 9*w179
    w191 = w183*w36
    w192 = 9*w181
    w193 = w186*w28
    c[C_R14] = (
        -w184*w37 - w185*w37 - w187*w188 - w188*w189 - w190*w191 - w190*w193 - w191*w192 - w192*w193
    )
    w194 = w183*w40
    w195 = w186*w36
    c[C_R24] = (
        w180*w194 - w180*w195 + w182*w194 - w182*w195 + w184*w40 + w185*w40 - w187*w36 - w189*w36
    )
    c[C_L11] = c[C_D11]*(c[C_R11] + c[C_R21]*c[C_c21])
    c[C_L121] = c[C_D11]*(c[C_R121] + c[C_R221]*c[C_c21])
    c[C_L122] = c[C_D11]*(c[C_R122] + c[C_R222]*c[C_c21])
    c[C_L123] = c[C_D11]*(c[C_R123] + c[C_R223]*c[C_c21])
    c[C_L124] = c[C_D11]*(c[C_R124] + c[C_R224]*c[C_c21])
    c[C_L13] = c[C_D11]*(c[C_R13] + c[C_R23]*c[C_c21])
    c[C_L14] = c[C_D11]*(c[C_R14] + c[C_R24]*c[C_c21])
    c[C_D21] = c[C_Kpn] - w18
    c[C_D22] = w18 + w71
    c[C_S11] = -w149 - w77 - w78
    c[C_S21] = -w150 - w77
    c[C_S121] = -w119
    c[C_S221] = -c[C_c22]*w119
    c[C_S122] = -w31*w70 - w48*w70 - w93 - w95
    c[C_S222] = -w174*w31 - w174*w48 - w175*w31 - w175*w48 - w89 - w91
    c[C_S123] = -c[C_c22]*w115 - w110
    c[C_S223] = -c[C_c22]*w105*w61 - w105*w77 - w115
    w196 = w111*w71
    c[C_S124] = -1.0/2.0*w128*w71 - w196
    c[C_S224] = -3.0/2.0*w196 - w73
    w197 = w135*w171
    c[C_S13] = (
        2*c[C_F1]*c[C_F2]*c[C_P2]*c[C_P3]*c[C_c21]*c[C_omega1]*w152*w155
        + 2*c[C_F1]*c[C_F2]*c[C_P2]*c[C_P3]*c[C_c21]*c[C_omega1]*w153*w155
        + 4*c[C_F1]*c[C_F2]*c[C_P2]*c[C_P3]*c[C_c21]*c[C_omega1]*w155*w31*w48
        + 2*c[C_P2]*c[C_P3]*c[C_c21]*c[C_omega1]*w152*w155*w34
        + 2*c[C_P2]*c[C_P3]*c[C_c21]*c[C_omega1]*w153*w155*w34
        + 4*c[C_P2]*c[C_P3]*c[C_c21]*c[C_omega1]*w155*w31*w34*w48
        + 2*c[C_P2]*c[C_P3]*c[C_omega1]*w152*w155*w34 + 2*c[C_P2]*c[C_P3]*c[C_omega1]*w153*w155*w34
        + 4*c[C_P2]*c[C_P3]*c[C_omega1]*w155*w31*w34*w48 - w106*w156 - w106*w157 - w130*w168
        - w131*w169 - w133*w168 - w135*w168 - w136*w156 - w136*w157 - w137*w156 - w137*w157
        - w152*w197 - w153*w197
    )
    w198 = w21*w52
    w199 = w106*w171
    c[C_S23] = (
        c[C_P2]*c[C_P3]*c[C_c21]*w152*w155*w38 + c[C_P2]*c[C_P3]*c[C_c21]*w153*w155*w38
        + 2*c[C_P2]*c[C_P3]*c[C_c21]*w155*w31*w38*w48 - w106*w168 - w152*w199 - w153*w199
        - w156*w198 - w156*w86 - w157*w198 - w157*w86 - w168*w63 - w170*w24
    )
    c[C_L21] = c[C_D21]*(c[C_S11] + c[C_S21]*c[C_c22])
    c[C_L221] = c[C_D21]*(c[C_S121] + c[C_S221]*c[C_c22])
    c[C_L222] = c[C_D21]*(c[C_S122] + c[C_S222]*c[C_c22])
    c[C_L223] = c[C_D21]*(c[C_S123] + c[C_S223]*c[C_c22])
    c[C_L224] = c[C_D21]*(c[C_S124] + c[C_S224]*c[C_c22])
    c[C_L23] = c[C_D21]*(c[C_S13] + c[C_S23]*c[C_c22])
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
