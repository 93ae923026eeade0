# The baseline of `make bench`'s engine comparison: Benettin's method as a plain compiled loop, the
# same algorithm as the engine and nothing else. Dormand-Prince 5(4) with FSAL and the engine's step
# control (Hairer's starting step, safety 0.9, factors within [0.2, 10], no growth right after a
# rejection, the RMS error norm over every component), the variational equations of the same
# generated kernels, and modified Gram-Schmidt after the first step past each `qr` of time (as the
# engine's qr_interval), the window's end reached exactly.
# None of the engine's extras: no step budget, no finite checks, no error tracking, no blocks, no
# re-orthonormalisation on growth or conditioning, no divergence integral. Included after a
# system's kernels.pxi by benchmarks/bench_lyapunov.py.

from libc.math cimport fabs, fmax, fmin, sqrt, log, pow

cdef enum:
    PN = N * (N + 1)

cdef double B21 = 1.0/5
cdef double B31 = 3.0/40, B32 = 9.0/40
cdef double B41 = 44.0/45, B42 = -56.0/15, B43 = 32.0/9
cdef double B51 = 19372.0/6561, B52 = -25360.0/2187, B53 = 64448.0/6561, B54 = -212.0/729
cdef double B61 = 9017.0/3168, B62 = -355.0/33, B63 = 46732.0/5247, B64 = 49.0/176, B65 = -5103.0/18656
cdef double B71 = 35.0/384, B73 = 500.0/1113, B74 = 125.0/192, B75 = -2187.0/6784, B76 = 11.0/84
cdef double F1 = 71.0/57600, F3 = -71.0/16695, F4 = 71.0/1920, F5 = -17253.0/339200
cdef double F6 = 22.0/525, F7 = -1.0/40


cdef inline void _pf(double t, const double *Y, int n, const double *c, double *dY) noexcept nogil:
    if n == N:
        _rhs(t, Y, c, dY)
    else:
        _variational(t, Y, Y + N, N, c, dY, dY + N, NULL)


cdef inline double _pnorm(const double *v, const double *ref, int n, double rtol, double atol) noexcept nogil:
    cdef double acc = 0.0, sc
    cdef int i
    for i in range(n):
        sc = atol + rtol * fabs(ref[i])
        acc += (v[i] / sc) * (v[i] / sc)
    return sqrt(acc / n)


cdef double _pstart(double t, const double *y, int n, const double *c, double rtol, double atol,
                    double *k1, double *yt, double *k2) noexcept nogil:
    """Hairer's starting step from (t, y); k1 gets f(t, y)."""
    cdef double d0, d1, d2, h0, h1
    cdef int i
    _pf(t, y, n, c, k1)
    d0 = _pnorm(y, y, n, rtol, atol)
    d1 = _pnorm(k1, y, n, rtol, atol)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    for i in range(n):
        yt[i] = y[i] + h0 * k1[i]
    _pf(t + h0, yt, n, c, k2)
    for i in range(n):
        k2[i] = k2[i] - k1[i]
    d2 = _pnorm(k2, y, n, rtol, atol) / h0
    h1 = fmax(1e-6, h0 * 1e-3) if fmax(d1, d2) <= 1e-15 else pow(0.01 / fmax(d1, d2), 0.2)
    return fmin(100 * h0, h1)


cdef long _pstep(double *t, double t_stop, double *y, int n, const double *c, double rtol,
                 double atol, double *h, double *k1) noexcept nogil:
    """One accepted Dormand-Prince step from t, clamped at t_stop; the steps tried."""
    cdef double k2[PN]
    cdef double k3[PN]
    cdef double k4[PN]
    cdef double k5[PN]
    cdef double k6[PN]
    cdef double k7[PN]
    cdef double yt[PN]
    cdef double yn[PN]
    cdef double hh, err, fac, sc, acc
    cdef bint clamped, rejected
    cdef long steps = 0
    cdef int i
    rejected = False
    while True:
        hh = h[0]
        clamped = t[0] + hh >= t_stop
        if clamped:
            hh = t_stop - t[0]
        for i in range(n):
            yt[i] = y[i] + hh * B21 * k1[i]
        _pf(t[0] + hh / 5, yt, n, c, k2)
        for i in range(n):
            yt[i] = y[i] + hh * (B31 * k1[i] + B32 * k2[i])
        _pf(t[0] + 3 * hh / 10, yt, n, c, k3)
        for i in range(n):
            yt[i] = y[i] + hh * (B41 * k1[i] + B42 * k2[i] + B43 * k3[i])
        _pf(t[0] + 4 * hh / 5, yt, n, c, k4)
        for i in range(n):
            yt[i] = y[i] + hh * (B51 * k1[i] + B52 * k2[i] + B53 * k3[i] + B54 * k4[i])
        _pf(t[0] + 8 * hh / 9, yt, n, c, k5)
        for i in range(n):
            yt[i] = y[i] + hh * (B61 * k1[i] + B62 * k2[i] + B63 * k3[i] + B64 * k4[i] + B65 * k5[i])
        _pf(t[0] + hh, yt, n, c, k6)
        for i in range(n):
            yn[i] = y[i] + hh * (B71 * k1[i] + B73 * k3[i] + B74 * k4[i] + B75 * k5[i] + B76 * k6[i])
        _pf(t[0] + hh, yn, n, c, k7)
        steps += 1
        acc = 0.0
        for i in range(n):
            err = hh * (F1 * k1[i] + F3 * k3[i] + F4 * k4[i] + F5 * k5[i] + F6 * k6[i] + F7 * k7[i])
            sc = atol + rtol * fmax(fabs(y[i]), fabs(yn[i]))
            acc += (err / sc) * (err / sc)
        err = sqrt(acc / n)
        if err > 1.0:
            h[0] = hh * fmax(0.2, 0.9 * pow(err, -0.2))
            rejected = True
            continue
        fac = 10.0 if err == 0.0 else fmin(10.0, fmax(0.2, 0.9 * pow(err, -0.2)))
        if rejected:
            fac = fmin(fac, 1.0)
        h[0] = fmax(h[0], hh * fac) if clamped else hh * fac
        break
    t[0] = t_stop if clamped else t[0] + hh
    for i in range(n):
        y[i] = yn[i]
        k1[i] = k7[i]
    return steps


cdef long _plain_spectrum(const double *c, double transient, double window, double qr, double rtol,
                          double atol, double *lam) noexcept nogil:
    """Benettin from rest: the transient on the state, then the state and N tangent vectors, modified
    Gram-Schmidt every qr; lam gets the spectrum (unsorted, as the QR gives it). Returns the steps."""
    cdef double y[PN]
    cdef double k1[PN]
    cdef double yt[PN]
    cdef double k2[PN]
    cdef double t = 0.0, h, r, nrm, last_qr, t_end = transient + window
    cdef long steps = 0
    cdef int i, j, k, p
    for i in range(PN):
        y[i] = 0.0
    h = _pstart(t, y, N, c, rtol, atol, k1, yt, k2)
    while t < transient:
        steps += _pstep(&t, transient, y, N, c, rtol, atol, &h, k1)
    for j in range(N):
        for k in range(N):
            y[N + j * N + k] = 1.0 if j == k else 0.0
        lam[j] = 0.0
    _pf(t, y, PN, c, k1)     # the derivative with the tangent vectors; the step goes on
    last_qr = t
    while t < t_end:
        steps += _pstep(&t, t_end, y, PN, c, rtol, atol, &h, k1)
        if t - last_qr < qr and t < t_end:
            continue
        last_qr = t
        for k in range(N):       # modified Gram-Schmidt on the columns
            for p in range(k):
                r = 0.0
                for j in range(N):
                    r += y[N + j * N + p] * y[N + j * N + k]
                for j in range(N):
                    y[N + j * N + k] -= r * y[N + j * N + p]
            nrm = 0.0
            for j in range(N):
                nrm += y[N + j * N + k] * y[N + j * N + k]
            nrm = sqrt(nrm)
            lam[k] += log(nrm)
            for j in range(N):
                y[N + j * N + k] /= nrm
        _pf(t, y, PN, c, k1)     # the FSAL derivative of the new tangent vectors
    for k in range(N):
        lam[k] /= window
    return steps


def plain_spectrum(c, double transient, double window, double qr, double rtol, double atol):
    """(the spectrum, largest first; steps) of the plain loop at the constant vector c."""
    import numpy as np

    cdef double[::1] cv = np.ascontiguousarray(c, dtype=np.float64)
    lam = np.zeros(N)
    cdef double[::1] lv = lam
    cdef long steps
    with nogil:
        steps = _plain_spectrum(&cv[0], transient, window, qr, rtol, atol, &lv[0])
    return np.sort(lam)[::-1], steps
