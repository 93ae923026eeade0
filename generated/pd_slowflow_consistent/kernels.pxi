# GENERATED FILE - DO NOT EDIT. Rewritten by `make derive` (robochaos.derive).
# system: pd_slowflow_consistent - slow flow of the PD-controlled 2R robot (consistent variant)
# source: derive/models/pd_mms.py (variant consistent)
# inputs sha256: 81c671594a5b8acedb70057bab001b8e28ca4745392c55b9a9ba4a61c63d13c1
# sympy 1.14.0, templates sha256: ffadd7fdaaf223d66f09ffa95d09e8623d34aeb98b61178710023fa1d1189cbb
#
# Kernels over slots: t the time, y[0..N-1] the states (x1, y1, x2, y2),
# c[0..NC-1] the constants: NP parameters (m1, m2, l1, r1, r2, I1, I2, Af1, Af2, Kp, Kv, Omega),
# then the derived constants, time_rate and forcing_period (0: autonomous). Included by the
# runtime's engine.

from libc.math cimport sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, sqrt, pow, fabs, M_PI, M_E

cdef enum:
    N = 4
    NP = 12
    NC = 44
    NERR = 0
    NSTART = 1
    TIME_RATE_SLOT = 42
    PERIOD_SLOT = 43

cdef inline void _derived(double *c) noexcept nogil:
    """Fill the derived constants c[NP:] from the parameters c[:NP]."""
    c[12] = (c[5] + c[0]*(c[3]*c[3]))/(c[6] + c[1]*(c[4]*c[4]))
    c[13] = (c[2]*c[2])*c[1]/(c[6] + c[1]*(c[4]*c[4]))
    c[14] = c[4]/c[2]
    c[15] = 1.0/(c[6] + c[1]*(c[4]*c[4]))
    c[16] = c[9]/((c[11]*c[11])*(c[6] + c[1]*(c[4]*c[4])))
    c[17] = c[10]/(c[11]*(c[6] + c[1]*(c[4]*c[4])))
    c[18] = -1.0/2.0*c[16] + (1.0/2.0)*c[15]
    c[19] = (1.0/2.0)*c[17]
    c[20] = c[12] - (c[13]*c[13])*(c[14]*c[14]) + c[13]
    c[21] = c[16]*c[12] + 2*c[16]*c[13]*c[14] + c[16]*c[13] + 2*c[16]
    c[22] = (c[16]*c[16])*(c[12]*c[12]) + 4*(c[16]*c[16])*c[12]*c[13]*c[14] + 2*(c[16]*c[16])*c[12]*c[13] + 8*(c[16]*c[16])*(c[13]*c[13])*(c[14]*c[14]) + 4*(c[16]*c[16])*(c[13]*c[13])*c[14] + (c[16]*c[16])*(c[13]*c[13]) + 8*(c[16]*c[16])*c[13]*c[14] + 4*(c[16]*c[16])
    c[23] = (1.0/2.0)*sqrt(2)*sqrt((sqrt(c[22]) + c[21])/c[20])
    c[24] = (1.0/2.0)*sqrt(2)*sqrt((-sqrt(c[22]) + c[21])/c[20])
    c[25] = -(-c[16] + (c[23]*c[23])*(c[12] + 2*c[13]*c[14] + c[13] + 1))/((c[23]*c[23])*(c[13]*c[14] + 1))
    c[26] = -(-c[16] + (c[24]*c[24])*(c[12] + 2*c[13]*c[14] + c[13] + 1))/((c[24]*c[24])*(c[13]*c[14] + 1))
    c[27] = (c[16]*c[16]) - c[16]*c[12] - 2*c[16]*c[13]*c[14] - c[16]*c[13] - 2*c[16] + c[12] - (c[13]*c[13])*(c[14]*c[14]) + c[13]
    c[28] = (c[7]*c[16] - c[7] + c[8]*c[13]*c[14] + c[8])/c[27]
    c[29] = (c[7]*c[13]*c[14] + c[7] + c[8]*c[16] - c[8]*c[12] - 2*c[8]*c[13]*c[14] - c[8]*c[13] - c[8])/c[27]
    c[30] = 3 - c[23]
    c[31] = c[30]
    c[32] = 0
    c[33] = (c[18]*c[18]*c[18])*(c[28]*c[28])*c[29]*c[13]*c[14]*c[25]/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23]) - 1.0/2.0*(c[18]*c[18]*c[18])*c[28]*(c[29]*c[29])*c[13]*c[14]*c[25]/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23]) - 3*(c[18]*c[18]*c[18])*c[28]*(c[29]*c[29])*c[13]*c[14]/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23]) - 3.0/2.0*(c[18]*c[18]*c[18])*(c[29]*c[29]*c[29])*c[13]*c[14]/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23])
    c[34] = c[17]*(c[25]*c[25])*c[23]/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23]) + c[17]*c[23]/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23])
    c[35] = 2*(c[18]*c[18])*(c[28]*c[28])*c[13]*c[14]*(c[25]*c[25])/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23]) + 2*(c[18]*c[18])*c[28]*c[29]*c[13]*c[14]*(c[25]*c[25])/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23]) + 2*(c[18]*c[18])*(c[29]*c[29])*c[13]*c[14]*c[25]*(c[23]*c[23])/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23]) + 2*(c[18]*c[18])*(c[29]*c[29])*c[13]*c[14]*(c[23]*c[23])/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23])
    c[36] = 2*c[13]*c[14]*(c[25]*c[25])*c[26]*(c[24]*c[24])/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23]) + 2*c[13]*c[14]*(c[25]*c[25])*(c[24]*c[24])/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23]) + 2*c[13]*c[14]*c[25]*(c[26]*c[26])*(c[23]*c[23])/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23]) + 2*c[13]*c[14]*(c[26]*c[26])*(c[23]*c[23])/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23])
    c[37] = 2*c[13]*c[14]*(c[25]*c[25]*c[25])*(c[23]*c[23])/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23]) + 2*c[13]*c[14]*(c[25]*c[25])*(c[23]*c[23])/(2*c[12]*c[23] + 4*c[13]*c[14]*c[25]*c[23] + 4*c[13]*c[14]*c[23] + 2*c[13]*c[23] + 2*(c[25]*c[25])*c[23] + 4*c[25]*c[23] + 2*c[23])
    c[38] = c[17]*(c[26]*c[26])*c[24]/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24]) + c[17]*c[24]/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24])
    c[39] = 2*(c[18]*c[18])*(c[28]*c[28])*c[13]*c[14]*(c[26]*c[26])/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24]) + 2*(c[18]*c[18])*c[28]*c[29]*c[13]*c[14]*(c[26]*c[26])/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24]) + 2*(c[18]*c[18])*(c[29]*c[29])*c[13]*c[14]*c[26]*(c[24]*c[24])/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24]) + 2*(c[18]*c[18])*(c[29]*c[29])*c[13]*c[14]*(c[24]*c[24])/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24])
    c[40] = 2*c[13]*c[14]*(c[26]*c[26]*c[26])*(c[24]*c[24])/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24]) + 2*c[13]*c[14]*(c[26]*c[26])*(c[24]*c[24])/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24])
    c[41] = 2*c[13]*c[14]*(c[25]*c[25])*c[26]*(c[24]*c[24])/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24]) + 2*c[13]*c[14]*(c[25]*c[25])*(c[24]*c[24])/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24]) + 2*c[13]*c[14]*c[25]*(c[26]*c[26])*(c[23]*c[23])/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24]) + 2*c[13]*c[14]*(c[26]*c[26])*(c[23]*c[23])/(2*c[12]*c[24] + 4*c[13]*c[14]*c[26]*c[24] + 4*c[13]*c[14]*c[24] + 2*c[13]*c[24] + 2*(c[26]*c[26])*c[24] + 4*c[26]*c[24] + 2*c[24])
    c[42] = c[11]
    c[43] = 0


cdef inline void _rhs(double t, const double *y, const double *c, double *dy) noexcept nogil:
    """dy = f(t, y)."""
    cdef double w0 = (y[0]*y[0])
    cdef double w1 = (y[2]*y[2])
    cdef double w2 = c[36]*y[1]
    cdef double w3 = (y[3]*y[3])
    cdef double w4 = (y[1]*y[1])
    cdef double w5 = c[36]*y[0]
    cdef double w6 = c[41]*y[3]
    cdef double w7 = c[41]*y[2]
    dy[0] = -c[34]*y[0] - c[35]*y[1] - c[37]*w0*y[1] - c[37]*(y[1]*y[1]*y[1]) - c[33] + c[31]*y[1] - w1*w2 - w2*w3
    dy[1] = -c[34]*y[1] + c[35]*y[0] + c[37]*w4*y[0] + c[37]*(y[0]*y[0]*y[0]) - c[31]*y[0] + w1*w5 + w3*w5
    dy[2] = -c[38]*y[2] - c[39]*y[3] - c[40]*w1*y[3] - c[40]*(y[3]*y[3]*y[3]) + c[32]*y[3] - w0*w6 - w4*w6
    dy[3] = -c[38]*y[3] + c[39]*y[2] + c[40]*w3*y[2] + c[40]*(y[2]*y[2]*y[2]) - c[32]*y[2] + w0*w7 + w4*w7


cdef inline void _jacobian(double t, const double *y, const double *c, double *jac) noexcept nogil:
    """jac[i*N + j] = d f_i / d y_j."""
    cdef double w0 = 2*y[1]
    cdef double w1 = c[37]*w0*y[0]
    cdef double w2 = (y[0]*y[0])
    cdef double w3 = c[37]*w2
    cdef double w4 = (y[1]*y[1])
    cdef double w5 = c[37]*w4
    cdef double w6 = (y[2]*y[2])
    cdef double w7 = (y[3]*y[3])
    cdef double w8 = c[35] + c[36]*w6 + c[36]*w7 - c[31]
    cdef double w9 = c[36]*w0
    cdef double w10 = 2*y[0]
    cdef double w11 = c[36]*w10
    cdef double w12 = c[41]*y[3]
    cdef double w13 = 2*c[40]*y[2]*y[3]
    cdef double w14 = c[40]*w6
    cdef double w15 = c[40]*w7
    cdef double w16 = c[39] + c[41]*w2 + c[41]*w4 - c[32]
    cdef double w17 = c[41]*y[2]
    jac[0] = -c[34] - w1
    jac[1] = -w3 - 3*w5 - w8
    jac[2] = -w9*y[2]
    jac[3] = -w9*y[3]
    jac[4] = 3*w3 + w5 + w8
    jac[5] = -c[34] + w1
    jac[6] = w11*y[2]
    jac[7] = w11*y[3]
    jac[8] = -w10*w12
    jac[9] = -w0*w12
    jac[10] = -c[38] - w13
    jac[11] = -w14 - 3*w15 - w16
    jac[12] = w10*w17
    jac[13] = w0*w17
    jac[14] = 3*w14 + w15 + w16
    jac[15] = -c[38] + w13


cdef inline void _variational(double t, const double *y, const double *V, int m, const double *c,
                              double *dy, double *dV) noexcept nogil:
    """dy = f(t, y) and dV = J(t, y) V for m tangent vectors, V[j*m + k] = component j of vector k."""
    cdef int k
    cdef double w0 = (y[0]*y[0])
    cdef double w1 = c[37]*w0
    cdef double w2 = (y[2]*y[2])
    cdef double w3 = c[36]*w2
    cdef double w4 = (y[3]*y[3])
    cdef double w5 = c[36]*w4
    cdef double w6 = (y[1]*y[1])
    cdef double w7 = c[37]*w6
    cdef double w8 = c[41]*w0
    cdef double w9 = c[41]*w6
    cdef double w10 = c[40]*w2
    cdef double w11 = c[40]*w4
    cdef double w12 = 2*y[1]
    cdef double w13 = c[37]*w12*y[0]
    cdef double w14 = c[35] - c[31] + w3 + w5
    cdef double w15 = c[36]*w12
    cdef double w16 = 2*y[0]
    cdef double w17 = c[36]*w16
    cdef double w18 = c[41]*y[3]
    cdef double w19 = 2*c[40]*y[2]*y[3]
    cdef double w20 = c[39] - c[32] + w8 + w9
    cdef double w21 = c[41]*y[2]
    cdef double J_0_0 = -c[34] - w13
    cdef double J_0_1 = -w1 - w14 - 3*w7
    cdef double J_0_2 = -w15*y[2]
    cdef double J_0_3 = -w15*y[3]
    cdef double J_1_0 = 3*w1 + w14 + w7
    cdef double J_1_1 = -c[34] + w13
    cdef double J_1_2 = w17*y[2]
    cdef double J_1_3 = w17*y[3]
    cdef double J_2_0 = -w16*w18
    cdef double J_2_1 = -w12*w18
    cdef double J_2_2 = -c[38] - w19
    cdef double J_2_3 = -w10 - 3*w11 - w20
    cdef double J_3_0 = w16*w21
    cdef double J_3_1 = w12*w21
    cdef double J_3_2 = 3*w10 + w11 + w20
    cdef double J_3_3 = -c[38] + w19
    dy[0] = -c[34]*y[0] - c[35]*y[1] - c[37]*(y[1]*y[1]*y[1]) - c[33] + c[31]*y[1] - w1*y[1] - w3*y[1] - w5*y[1]
    dy[1] = -c[34]*y[1] + c[35]*y[0] + c[37]*(y[0]*y[0]*y[0]) - c[31]*y[0] + w3*y[0] + w5*y[0] + w7*y[0]
    dy[2] = -c[38]*y[2] - c[39]*y[3] - c[40]*(y[3]*y[3]*y[3]) + c[32]*y[3] - w10*y[3] - w8*y[3] - w9*y[3]
    dy[3] = -c[38]*y[3] + c[39]*y[2] + c[40]*(y[2]*y[2]*y[2]) - c[32]*y[2] + w11*y[2] + w8*y[2] + w9*y[2]

    for k in range(m):
        dV[0*m + k] = J_0_0*V[0*m + k] + J_0_1*V[1*m + k] + J_0_2*V[2*m + k] + J_0_3*V[3*m + k]
        dV[1*m + k] = J_1_0*V[0*m + k] + J_1_1*V[1*m + k] + J_1_2*V[2*m + k] + J_1_3*V[3*m + k]
        dV[2*m + k] = J_2_0*V[0*m + k] + J_2_1*V[1*m + k] + J_2_2*V[2*m + k] + J_2_3*V[3*m + k]
        dV[3*m + k] = J_3_0*V[0*m + k] + J_3_1*V[1*m + k] + J_3_2*V[2*m + k] + J_3_3*V[3*m + k]

cdef inline double _divergence(double t, const double *y, const double *c) noexcept nogil:
    """The trace of the Jacobian: the local rate of phase-space volume change."""
    cdef double div
    div = -2*c[34] - 2*c[38]

    return div

cdef inline void _errors(double t, const double *y, const double *c, double *err) noexcept nogil:
    """The tracking errors (none)."""

    pass

cdef inline void _starts(const double *c, double *out) noexcept nogil:
    """The named starting states (small), out[s*N + i]."""
    out[0] = 1.0/100.0
    out[1] = 1.0/100.0
    out[2] = 1.0/100.0
    out[3] = 1.0/100.0

    pass
