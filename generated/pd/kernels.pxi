# GENERATED FILE - DO NOT EDIT. Rewritten by `make derive` (robochaos.derive).
# system: pd - 2R planar robot under PD control (Reddy and Ghosal, eq. 8-9)
# source: derive/models/pd.py
# inputs sha256: 252b503390cf612455f81188a9282a25b9b4b18682161c2f18dc731d05ab7b3c
# sympy 1.14.0, templates sha256: ffadd7fdaaf223d66f09ffa95d09e8623d34aeb98b61178710023fa1d1189cbb
#
# Kernels over slots: t the time, y[0..N-1] the states (theta1, theta2, dtheta1, dtheta2),
# c[0..NC-1] the constants: NP parameters (m1, m2, l1, r1, r2, I1, I2, Af1, Af2, Kp, Kv, Omega),
# then the derived constants, time_rate and forcing_period (0: autonomous). Included by the
# runtime's engine.

from libc.math cimport sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, sqrt, pow, fabs, M_PI, M_E

cdef enum:
    N = 4
    NP = 12
    NC = 20
    NERR = 2
    NSTART = 2
    TIME_RATE_SLOT = 18
    PERIOD_SLOT = 19

cdef inline void _derived(double *c) noexcept nogil:
    """Fill the derived constants c[NP:] from the parameters c[:NP]."""
    c[12] = (c[5] + c[0]*(c[3]*c[3]))/(c[6] + c[1]*(c[4]*c[4]))
    c[13] = (c[2]*c[2])*c[1]/(c[6] + c[1]*(c[4]*c[4]))
    c[14] = c[4]/c[2]
    c[15] = 1.0/(c[6] + c[1]*(c[4]*c[4]))
    c[16] = c[9]/((c[11]*c[11])*(c[6] + c[1]*(c[4]*c[4])))
    c[17] = c[10]/(c[11]*(c[6] + c[1]*(c[4]*c[4])))
    c[18] = c[11]
    c[19] = 2*M_PI


cdef inline void _rhs(double t, const double *y, const double *c, double *dy) noexcept nogil:
    """dy = f(t, y)."""
    cdef double w0 = cos(y[1])
    cdef double w1 = c[12] + c[13]
    cdef double w2 = 1.0/(-(c[13]*c[13])*(c[14]*c[14])*(w0*w0) + w1)
    cdef double w3 = c[13]*c[14]
    cdef double w4 = w0*w3
    cdef double w5 = -w4 - 1
    cdef double w6 = sin(t)
    cdef double w7 = c[8]*w6
    cdef double w8 = w3*sin(y[1])
    cdef double w9 = cos(t)
    cdef double w10 = c[16]*(-y[1] + w7) + c[17]*(c[8]*w9 - y[3]) - c[15]*w7 - (y[2]*y[2])*w8
    cdef double w11 = c[7]*w6
    cdef double w12 = c[16]*(-y[0] + w11) + c[17]*(c[7]*w9 - y[2]) - c[15]*w11 + y[3]*w8*(2*y[2] + y[3])
    dy[0] = y[2]
    dy[1] = y[3]
    dy[2] = w2*(w10*w5 + w12)
    dy[3] = w2*(w10*(w1 + 2*w4 + 1) + w12*w5)


cdef inline void _jacobian(double t, const double *y, const double *c, double *jac) noexcept nogil:
    """jac[i*N + j] = d f_i / d y_j."""
    cdef double w0 = cos(y[1])
    cdef double w1 = (c[13]*c[13])*(c[14]*c[14])
    cdef double w2 = c[12] + c[13]
    cdef double w3 = -(w0*w0)*w1 + w2
    cdef double w4 = 1.0/w3
    cdef double w5 = c[16]*w4
    cdef double w6 = 2*y[2]
    cdef double w7 = y[3] + w6
    cdef double w8 = c[13]*c[14]
    cdef double w9 = w0*w8
    cdef double w10 = y[3]*w7*w9
    cdef double w11 = -w9 - 1
    cdef double w12 = (y[2]*y[2])
    cdef double w13 = -c[16] - w12*w9
    cdef double w14 = sin(t)
    cdef double w15 = c[8]*w14
    cdef double w16 = sin(y[1])
    cdef double w17 = w16*w8
    cdef double w18 = cos(t)
    cdef double w19 = c[16]*(-y[1] + w15) + c[17]*(c[8]*w18 - y[3]) - c[15]*w15 - w12*w17
    cdef double w20 = w17*w19
    cdef double w21 = c[7]*w14
    cdef double w22 = y[3]*w17
    cdef double w23 = c[16]*(-y[0] + w21) + c[17]*(c[7]*w18 - y[2]) - c[15]*w21 + w22*w7
    cdef double w24 = 2*w0*w1*w16/(w3*w3)
    cdef double w25 = w17*w6
    cdef double w26 = c[17] - 2*c[13]*c[14]*y[3]*w16
    cdef double w27 = w17*w7 + w22
    cdef double w28 = w2 + 2*w9 + 1
    jac[0] = 0
    jac[1] = 0
    jac[2] = 1
    jac[3] = 0
    jac[4] = 0
    jac[5] = 0
    jac[6] = 0
    jac[7] = 1
    jac[8] = -w5
    jac[9] = -w24*(w11*w19 + w23) + w4*(w10 + w11*w13 + w20)
    jac[10] = w4*(-w11*w25 - w26)
    jac[11] = w4*(-c[17]*w11 + w27)
    jac[12] = -w11*w5
    jac[13] = -w24*(w11*w23 + w19*w28) + w4*(w10*w11 + w13*w28 + w17*w23 - 2*w20)
    jac[14] = w4*(-w11*w26 - w25*w28)
    jac[15] = w4*(-c[17]*w28 + w11*w27)


cdef inline void _variational(double t, const double *y, const double *V, int m, const double *c,
                              double *dy, double *dV) noexcept nogil:
    """dy = f(t, y) and dV = J(t, y) V for m tangent vectors, V[j*m + k] = component j of vector k."""
    cdef int k
    cdef double w0 = cos(y[1])
    cdef double w1 = (c[13]*c[13])*(c[14]*c[14])
    cdef double w2 = c[12] + c[13]
    cdef double w3 = -(w0*w0)*w1 + w2
    cdef double w4 = 1.0/w3
    cdef double w5 = c[13]*c[14]
    cdef double w6 = w0*w5
    cdef double w7 = -w6 - 1
    cdef double w8 = sin(t)
    cdef double w9 = c[8]*w8
    cdef double w10 = (y[2]*y[2])
    cdef double w11 = sin(y[1])
    cdef double w12 = w11*w5
    cdef double w13 = cos(t)
    cdef double w14 = c[16]*(-y[1] + w9) + c[17]*(c[8]*w13 - y[3]) - c[15]*w9 - w10*w12
    cdef double w15 = c[7]*w8
    cdef double w16 = 2*y[2]
    cdef double w17 = y[3] + w16
    cdef double w18 = y[3]*w12
    cdef double w19 = c[16]*(-y[0] + w15) + c[17]*(c[7]*w13 - y[2]) - c[15]*w15 + w17*w18
    cdef double w20 = w14*w7 + w19
    cdef double w21 = w2 + 2*w6 + 1
    cdef double w22 = w14*w21 + w19*w7
    cdef double w23 = c[16]*w4
    cdef double w24 = y[3]*w17*w6
    cdef double w25 = -c[16] - w10*w6
    cdef double w26 = w12*w14
    cdef double w27 = 2*w0*w1*w11/(w3*w3)
    cdef double w28 = w12*w16
    cdef double w29 = c[17] - 2*c[13]*c[14]*y[3]*w11
    cdef double w30 = w12*w17 + w18
    cdef double J_2_0 = -w23
    cdef double J_2_1 = -w20*w27 + w4*(w24 + w25*w7 + w26)
    cdef double J_2_2 = w4*(-w28*w7 - w29)
    cdef double J_2_3 = w4*(-c[17]*w7 + w30)
    cdef double J_3_0 = -w23*w7
    cdef double J_3_1 = -w22*w27 + w4*(w12*w19 + w21*w25 + w24*w7 - 2*w26)
    cdef double J_3_2 = w4*(-w21*w28 - w29*w7)
    cdef double J_3_3 = w4*(-c[17]*w21 + w30*w7)
    dy[0] = y[2]
    dy[1] = y[3]
    dy[2] = w20*w4
    dy[3] = w22*w4

    for k in range(m):
        dV[0*m + k] = V[2*m + k]
        dV[1*m + k] = V[3*m + k]
        dV[2*m + k] = J_2_0*V[0*m + k] + J_2_1*V[1*m + k] + J_2_2*V[2*m + k] + J_2_3*V[3*m + k]
        dV[3*m + k] = J_3_0*V[0*m + k] + J_3_1*V[1*m + k] + J_3_2*V[2*m + k] + J_3_3*V[3*m + k]

cdef inline double _divergence(double t, const double *y, const double *c) noexcept nogil:
    """The trace of the Jacobian: the local rate of phase-space volume change."""
    cdef double div
    cdef double w0 = cos(y[1])
    cdef double w1 = c[12] + c[13]
    cdef double w2 = 1.0/(-(c[13]*c[13])*(c[14]*c[14])*(w0*w0) + w1)
    cdef double w3 = sin(y[1])
    cdef double w4 = c[13]*c[14]
    cdef double w5 = w0*w4
    cdef double w6 = -w5 - 1
    cdef double w7 = 2*y[2]
    cdef double w8 = w3*w4
    div = w2*(-c[17]*(w1 + 2*w5 + 1) + w6*(y[3]*w8 + w8*(y[3] + w7))) + w2*(-c[17] + 2*c[13]*c[14]*y[3]*w3 - w6*w7*w8)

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
