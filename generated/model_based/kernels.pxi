# GENERATED FILE - DO NOT EDIT. Rewritten by `make derive` (robochaos.derive).
# system: model_based - 2R planar robot under model-based computed-torque control (Reddy and Ghosal, eq. 4-5, 10-11)
# source: derive/models/model_based.py
# inputs sha256: ff7cb08e6010b9a9c11dfc46f23b8b43401578658d4baf654bb6057a82095fcb
# sympy 1.14.0, templates sha256: ffadd7fdaaf223d66f09ffa95d09e8623d34aeb98b61178710023fa1d1189cbb
#
# Kernels over slots: t the time, y[0..N-1] the states (theta1, theta2, dtheta1, dtheta2),
# c[0..NC-1] the constants: NP parameters (m1, m2, l1, r1, r2, I1, I2, Af1, Af2, Kp, Kv, Omega, e),
# then the derived constants, time_rate and forcing_period (0: autonomous). Included by the
# runtime's engine.

from libc.math cimport sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, sqrt, pow, fabs, M_PI, M_E

cdef enum:
    N = 4
    NP = 13
    NC = 24
    NERR = 2
    NSTART = 2
    TIME_RATE_SLOT = 22
    PERIOD_SLOT = 23

cdef inline void _derived(double *c) noexcept nogil:
    """Fill the derived constants c[NP:] from the parameters c[:NP]."""
    c[13] = (c[5] + c[0]*(c[3]*c[3]))/(c[6] + c[1]*(c[4]*c[4]))
    c[14] = (c[2]*c[2])*c[1]/(c[6] + c[1]*(c[4]*c[4]))
    c[15] = c[4]/c[2]
    c[16] = 1.0/(c[6] + c[1]*(c[4]*c[4]))
    c[17] = (c[5]*(c[12] + 1) + c[6]*(c[12] + 1) + (c[2]*c[2])*c[1]*((c[12] + 1)*(c[12] + 1)*(c[12] + 1)) + c[0]*(c[3]*c[3])*((c[12] + 1)*(c[12] + 1)*(c[12] + 1)) + c[1]*(c[4]*c[4])*((c[12] + 1)*(c[12] + 1)*(c[12] + 1)))/(c[6] + c[1]*(c[4]*c[4]))
    c[18] = c[2]*c[1]*c[4]*((c[12] + 1)*(c[12] + 1)*(c[12] + 1))/(c[6] + c[1]*(c[4]*c[4]))
    c[19] = (c[6]*(c[12] + 1) + c[1]*(c[4]*c[4])*((c[12] + 1)*(c[12] + 1)*(c[12] + 1)))/(c[6] + c[1]*(c[4]*c[4]))
    c[20] = c[9]/(c[11]*c[11])
    c[21] = c[10]/c[11]
    c[22] = c[11]
    c[23] = 2*M_PI


cdef inline void _rhs(double t, const double *y, const double *c, double *dy) noexcept nogil:
    """dy = f(t, y)."""
    cdef double w0 = cos(y[1])
    cdef double w1 = c[13] + c[14]
    cdef double w2 = 1.0/(-(c[14]*c[14])*(c[15]*c[15])*(w0*w0) + w1)
    cdef double w3 = c[14]*c[15]
    cdef double w4 = w0*w3
    cdef double w5 = -w4 - 1
    cdef double w6 = sin(y[1])
    cdef double w7 = (y[2]*y[2])*w6
    cdef double w8 = sin(t)
    cdef double w9 = c[8]*w8
    cdef double w10 = cos(t)
    cdef double w11 = c[20]*(-y[1] + w9) + c[21]*(c[8]*w10 - y[3]) - w9
    cdef double w12 = c[18]*w0
    cdef double w13 = c[19] + w12
    cdef double w14 = c[7]*w8
    cdef double w15 = c[20]*(-y[0] + w14) + c[21]*(c[7]*w10 - y[2]) - w14
    cdef double w16 = c[18]*w7 + c[19]*w11 + w13*w15 - w3*w7
    cdef double w17 = y[3]*w6*(2*y[2] + y[3])
    cdef double w18 = -c[18]*w17 + w11*w13 + w15*(c[17] + 2*w12) + w17*w3
    dy[0] = y[2]
    dy[1] = y[3]
    dy[2] = w2*(w16*w5 + w18)
    dy[3] = w2*(w16*(w1 + 2*w4 + 1) + w18*w5)


cdef inline void _jacobian(double t, const double *y, const double *c, double *jac) noexcept nogil:
    """jac[i*N + j] = d f_i / d y_j."""
    cdef double w0 = cos(y[1])
    cdef double w1 = (c[14]*c[14])*(c[15]*c[15])
    cdef double w2 = c[13] + c[14]
    cdef double w3 = -(w0*w0)*w1 + w2
    cdef double w4 = 1.0/w3
    cdef double w5 = c[18]*w0
    cdef double w6 = c[17] + 2*w5
    cdef double w7 = c[20]*w6
    cdef double w8 = c[14]*c[15]
    cdef double w9 = w0*w8
    cdef double w10 = -w9 - 1
    cdef double w11 = c[19] + w5
    cdef double w12 = c[20]*w11
    cdef double w13 = (y[2]*y[2])
    cdef double w14 = sin(y[1])
    cdef double w15 = c[18]*w14
    cdef double w16 = w14*w8
    cdef double w17 = sin(t)
    cdef double w18 = c[8]*w17
    cdef double w19 = cos(t)
    cdef double w20 = c[20]*(-y[1] + w18) + c[21]*(c[8]*w19 - y[3]) - w18
    cdef double w21 = c[7]*w17
    cdef double w22 = c[20]*(-y[0] + w21) + c[21]*(c[7]*w19 - y[2]) - w21
    cdef double w23 = c[19]*w20 + w11*w22 + w13*w15 - w13*w16
    cdef double w24 = 2*y[2]
    cdef double w25 = y[3] + w24
    cdef double w26 = y[3]*w15
    cdef double w27 = y[3]*w25
    cdef double w28 = w11*w20 + w16*w27 + w22*w6 - w25*w26
    cdef double w29 = 2*w0*w1*w14/(w3*w3)
    cdef double w30 = w15*w22
    cdef double w31 = -c[20]*c[19] + c[18]*w0*w13 - w13*w9 - w30
    cdef double w32 = -c[14]*c[15]*y[3]*w0*w25 + w12 + w15*w20 + w27*w5 + 2*w30
    cdef double w33 = c[21]*w11
    cdef double w34 = 2*c[18]*y[2]*w14 - w16*w24 - w33
    cdef double w35 = c[21]*w6 - 2*c[14]*c[15]*y[3]*w14 + 2*w26
    cdef double w36 = c[21]*c[19]
    cdef double w37 = -c[14]*c[15]*y[3]*w14 - c[14]*c[15]*w14*w25 + w15*w25 + w26 + w33
    cdef double w38 = w2 + 2*w9 + 1
    jac[0] = 0
    jac[1] = 0
    jac[2] = 1
    jac[3] = 0
    jac[4] = 0
    jac[5] = 0
    jac[6] = 0
    jac[7] = 1
    jac[8] = w4*(-w10*w12 - w7)
    jac[9] = -w29*(w10*w23 + w28) + w4*(c[14]*c[15]*w14*w23 + w10*w31 - w32)
    jac[10] = w4*(w10*w34 - w35)
    jac[11] = w4*(-w10*w36 - w37)
    jac[12] = w4*(-w10*w7 - w12*w38)
    jac[13] = -w29*(w10*w28 + w23*w38) + w4*(-w10*w32 - 2*w16*w23 + w16*w28 + w31*w38)
    jac[14] = w4*(-w10*w35 + w34*w38)
    jac[15] = w4*(-w10*w37 - w36*w38)


cdef inline void _variational(double t, const double *y, const double *V, int m, const double *c,
                              double *dy, double *dV) noexcept nogil:
    """dy = f(t, y) and dV = J(t, y) V for m tangent vectors, V[j*m + k] = component j of vector k."""
    cdef int k
    cdef double w0 = cos(y[1])
    cdef double w1 = (c[14]*c[14])*(c[15]*c[15])
    cdef double w2 = c[13] + c[14]
    cdef double w3 = -(w0*w0)*w1 + w2
    cdef double w4 = 1.0/w3
    cdef double w5 = c[14]*c[15]
    cdef double w6 = w0*w5
    cdef double w7 = -w6 - 1
    cdef double w8 = (y[2]*y[2])
    cdef double w9 = sin(y[1])
    cdef double w10 = c[18]*w9
    cdef double w11 = w5*w9
    cdef double w12 = sin(t)
    cdef double w13 = c[8]*w12
    cdef double w14 = cos(t)
    cdef double w15 = c[20]*(-y[1] + w13) + c[21]*(c[8]*w14 - y[3]) - w13
    cdef double w16 = c[18]*w0
    cdef double w17 = c[19] + w16
    cdef double w18 = c[7]*w12
    cdef double w19 = c[20]*(-y[0] + w18) + c[21]*(c[7]*w14 - y[2]) - w18
    cdef double w20 = c[19]*w15 + w10*w8 - w11*w8 + w17*w19
    cdef double w21 = 2*y[2]
    cdef double w22 = y[3] + w21
    cdef double w23 = y[3]*w10
    cdef double w24 = y[3]*w22
    cdef double w25 = c[17] + 2*w16
    cdef double w26 = w11*w24 + w15*w17 + w19*w25 - w22*w23
    cdef double w27 = w20*w7 + w26
    cdef double w28 = w2 + 2*w6 + 1
    cdef double w29 = w20*w28 + w26*w7
    cdef double w30 = c[20]*w25
    cdef double w31 = c[20]*w17
    cdef double w32 = 2*w0*w1*w9/(w3*w3)
    cdef double w33 = w10*w19
    cdef double w34 = -c[20]*c[19] + c[18]*w0*w8 - w33 - w6*w8
    cdef double w35 = -c[14]*c[15]*y[3]*w0*w22 + w10*w15 + w16*w24 + w31 + 2*w33
    cdef double w36 = c[21]*w17
    cdef double w37 = 2*c[18]*y[2]*w9 - w11*w21 - w36
    cdef double w38 = c[21]*w25 - 2*c[14]*c[15]*y[3]*w9 + 2*w23
    cdef double w39 = c[21]*c[19]
    cdef double w40 = -c[14]*c[15]*y[3]*w9 - c[14]*c[15]*w22*w9 + w10*w22 + w23 + w36
    cdef double J_2_0 = w4*(-w30 - w31*w7)
    cdef double J_2_1 = -w27*w32 + w4*(c[14]*c[15]*w20*w9 + w34*w7 - w35)
    cdef double J_2_2 = w4*(w37*w7 - w38)
    cdef double J_2_3 = w4*(-w39*w7 - w40)
    cdef double J_3_0 = w4*(-w28*w31 - w30*w7)
    cdef double J_3_1 = -w29*w32 + w4*(-2*w11*w20 + w11*w26 + w28*w34 - w35*w7)
    cdef double J_3_2 = w4*(w28*w37 - w38*w7)
    cdef double J_3_3 = w4*(-w28*w39 - w40*w7)
    dy[0] = y[2]
    dy[1] = y[3]
    dy[2] = w27*w4
    dy[3] = w29*w4

    for k in range(m):
        dV[0*m + k] = V[2*m + k]
        dV[1*m + k] = V[3*m + k]
        dV[2*m + k] = J_2_0*V[0*m + k] + J_2_1*V[1*m + k] + J_2_2*V[2*m + k] + J_2_3*V[3*m + k]
        dV[3*m + k] = J_3_0*V[0*m + k] + J_3_1*V[1*m + k] + J_3_2*V[2*m + k] + J_3_3*V[3*m + k]

cdef inline double _divergence(double t, const double *y, const double *c) noexcept nogil:
    """The trace of the Jacobian: the local rate of phase-space volume change."""
    cdef double div
    cdef double w0 = cos(y[1])
    cdef double w1 = c[13] + c[14]
    cdef double w2 = 1.0/(-(c[14]*c[14])*(c[15]*c[15])*(w0*w0) + w1)
    cdef double w3 = sin(y[1])
    cdef double w4 = c[18]*w3
    cdef double w5 = y[3]*w4
    cdef double w6 = c[18]*w0
    cdef double w7 = c[14]*c[15]
    cdef double w8 = w0*w7
    cdef double w9 = -w8 - 1
    cdef double w10 = 2*y[2]
    cdef double w11 = c[21]*(c[19] + w6)
    cdef double w12 = y[3] + w10
    div = w2*(-c[21]*c[19]*(w1 + 2*w8 + 1) + w9*(c[14]*c[15]*y[3]*w3 + c[14]*c[15]*w12*w3 - w11 - w12*w4 - w5)) + w2*(-c[21]*(c[17] + 2*w6) + 2*c[14]*c[15]*y[3]*w3 - 2*w5 + w9*(2*c[18]*y[2]*w3 - w10*w3*w7 - w11))

    return div

cdef inline void _errors(double t, const double *y, const double *c, double *err) noexcept nogil:
    """The tracking errors (theta1, theta2)."""
    cdef double w0 = sin(t)
    err[0] = c[7]*w0 - y[0]
    err[1] = c[8]*w0 - y[1]

    pass

cdef inline void _starts(const double *c, double *out) noexcept nogil:
    """The named starting states (rest, desired), out[s*N + i]."""
    out[0] = 0
    out[1] = 0
    out[2] = 0
    out[3] = 0
    out[4] = 0
    out[5] = 0
    out[6] = c[7]
    out[7] = c[8]

    pass
