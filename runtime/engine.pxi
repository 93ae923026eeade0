# The numerical engine, compiled together with one system's generated kernels.pxi (which
# defines N, NP, NC, NERR, NSTART, TIME_RATE_SLOT, PERIOD_SLOT and the _rhs, _jacobian, _variational,
# _divergence, _errors, _starts, _derived kernels). Everything below the Python wrappers is
# nogil C, so sweeps can run it on all cores.
#
# - An adaptive Dormand-Prince 5(4) integrator (Dormand and Prince 1980; step control and
#   starting step as in Hairer, Norsett and Wanner, Solving ODEs I, sec. II.4), FSAL, error
#   control on every integrated component (state and tangent vectors), RMS norm; samples of the
#   state between steps from its continuous extension of order 4 (sec. II.6), at no step's cost.
# - Periodic orbits: damped Newton on the flow map or the half-period map (`shoot`), continued
#   along a line of parameter points with a polynomial predictor (`continue_line`), harmonics by
#   a DFT of the orbit's samples.
# - The Lyapunov spectrum by Benettin's method: tangent vectors of the variational equations,
#   re-orthonormalised by modified Gram-Schmidt whenever their growth or conditioning passes
#   QR_BOUND (and at least every qr_interval), log |R_kk| summed per block of the window; with the
#   full spectrum, the divergence integrated along the trajectory as one more component (the sum
#   rule's reference).

import numpy as np
from libc.math cimport isfinite, fabs, fmax, fmin, sqrt, log, pow, cos, sin, hypot, INFINITY, M_PI

cdef enum:
    NV = N * (N + 1) + 1   # the state, at most N tangent vectors and the divergence integral

# status codes ST_*: written from runtime/status.py (the one table, with the messages) into
# prelude.pxi by runtime/build.py, included before this file

# Dormand-Prince 5(4) tableau
cdef double C2 = 1.0/5, C3 = 3.0/10, C4 = 4.0/5, C5 = 8.0/9
cdef double A21 = 1.0/5
cdef double A31 = 3.0/40, A32 = 9.0/40
cdef double A41 = 44.0/45, A42 = -56.0/15, A43 = 32.0/9
cdef double A51 = 19372.0/6561, A52 = -25360.0/2187, A53 = 64448.0/6561, A54 = -212.0/729
cdef double A61 = 9017.0/3168, A62 = -355.0/33, A63 = 46732.0/5247, A64 = 49.0/176, A65 = -5103.0/18656
cdef double A71 = 35.0/384, A73 = 500.0/1113, A74 = 125.0/192, A75 = -2187.0/6784, A76 = 11.0/84
cdef double E1 = 71.0/57600, E3 = -71.0/16695, E4 = 71.0/1920, E5 = -17253.0/339200
cdef double E6 = 22.0/525, E7 = -1.0/40
# its continuous extension of order 4 (Hairer, Norsett and Wanner, sec. II.6; DOPRI5's CONTD5)
cdef double D1 = -12715105075.0/11282082432, D3 = 87487479700.0/32700410799
cdef double D4 = -10690763975.0/1880347072, D5 = 701980252875.0/199316789632
cdef double D6 = -1453857185.0/822651844, D7 = 69997945.0/29380423

# step-size control (Hairer's DOPRI5 defaults): safety factor, and the bounds on the change
cdef double SAFETY = 0.9, FAC_MIN = 0.2, FAC_MAX = 10.0
cdef double EPS = 2.220446049250313e-16
# Re-orthonormalise as soon as a tangent vector's norm leaves [1/QR_BOUND, QR_BOUND] or its part
# orthogonal to the vectors before it falls below 1/QR_BOUND of its norm: the QR then loses at most
# a factor QR_BOUND of precision (~1e-13 left), however strongly the flow contracts, and the
# integrator's tolerance still resolves the contracting direction.
cdef double QR_BOUND = 1e3
# The step budget is spread over the run: by time t at most max_steps * max(BUDGET_FLOOR,
# BUDGET_PACE * (t - t_first) / (t_last - t_first)) steps, so a run stiff throughout, which would
# spend max_steps and still not finish, stops as soon as that is clear (a stiff start may
# spend up to BUDGET_FLOOR of it at once).
cdef double BUDGET_PACE = 2.0, BUDGET_FLOOR = 1.0 / 16


cdef struct DP:
    int n             # integrated components: N, or N + N*m with tangent vectors (+1 with the divergence)
    int m             # tangent vectors (0: state only)
    int div           # 1: the last component integrates the divergence
    bint dense        # keep each accepted step's interpolant of the state (cont, t_prev, h_prev)
    double t_prev, h_prev
    double cont[5 * N]
    double t, h       # time and the next step to try
    double t_first, t_last   # the run's span, for the step budget's pace
    double rtol, atol, max_norm, h_fixed
    long max_steps, nsteps, nrejected, nfev
    double y[NV]
    double k1[NV]
    double k2[NV]
    double k3[NV]
    double k4[NV]
    double k5[NV]
    double k6[NV]
    double k7[NV]
    double yt[NV]
    double ynew[NV]


cdef inline void _f(DP *s, double t, const double *Y, const double *c, double *dY) noexcept nogil:
    if s.m == 0:
        _rhs(t, Y, c, dY)
    else:
        _variational(t, Y, Y + N, s.m, c, dY, dY + N)
    if s.div:
        dY[s.n - 1] = _divergence(t, Y, c)
    s.nfev += 1


cdef inline double _norm(DP *s, const double *v, const double *ref) noexcept nogil:
    """RMS norm of v scaled by atol + rtol |ref|."""
    cdef double acc = 0.0, sc
    cdef int i
    for i in range(s.n):
        sc = s.atol + s.rtol * fabs(ref[i])
        acc += (v[i] / sc) * (v[i] / sc)
    return sqrt(acc / s.n)


cdef void _dp_start(DP *s, const double *c) noexcept nogil:
    """Derivative at the start and, unless fixed, the starting step (Hairer's algorithm)."""
    cdef double d0, d1, d2, h0, h1
    cdef int i
    _f(s, s.t, s.y, c, s.k1)
    if s.h_fixed > 0:
        s.h = s.h_fixed
        return
    d0 = _norm(s, s.y, s.y)
    d1 = _norm(s, s.k1, s.y)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    for i in range(s.n):
        s.yt[i] = s.y[i] + h0 * s.k1[i]
    _f(s, s.t + h0, s.yt, c, s.k2)
    for i in range(s.n):
        s.k3[i] = s.k2[i] - s.k1[i]
    d2 = _norm(s, s.k3, s.y) / h0
    if fmax(d1, d2) <= 1e-15:
        h1 = fmax(1e-6, h0 * 1e-3)
    else:
        h1 = pow(0.01 / fmax(d1, d2), 0.2)
    s.h = fmin(100 * h0, h1)
    if not isfinite(s.h) or s.h <= 0:
        s.h = 1e-6


cdef inline int _nonfinite(bint state_bad) noexcept nogil:
    """The status of a step that cannot be made finite: the state's fault, or the tangent vectors'."""
    return ST_NONFINITE if state_bad else ST_TANGENT_COLLAPSE


cdef inline bint _over_budget(DP *s) noexcept nogil:
    cdef double share = 1.0
    if s.t_last > s.t_first:
        share = fmax(BUDGET_FLOOR, fmin(1.0, BUDGET_PACE * (s.t - s.t_first) / (s.t_last - s.t_first)))
    return s.nsteps >= s.max_steps * share


cdef int _dp_step(DP *s, const double *c, double t_stop) noexcept nogil:
    """Advance by one accepted step, never past t_stop; return a status code."""
    cdef int i, n = s.n
    cdef double h, err, fac, h_min
    cdef bint clamped, rejected = False, nonfinite = False, state_bad = False
    while True:
        if _over_budget(s):
            return ST_MAX_STEPS
        h = s.h
        clamped = s.t + h >= t_stop - 4 * EPS * fabs(t_stop)
        if clamped:
            h = t_stop - s.t
        h_min = 16 * EPS * fmax(fabs(s.t), 1.0)
        if h < h_min and not clamped:
            return _nonfinite(state_bad) if nonfinite else ST_STEP_TOO_SMALL
        for i in range(n):
            s.yt[i] = s.y[i] + h * A21 * s.k1[i]
        _f(s, s.t + C2 * h, s.yt, c, s.k2)
        for i in range(n):
            s.yt[i] = s.y[i] + h * (A31 * s.k1[i] + A32 * s.k2[i])
        _f(s, s.t + C3 * h, s.yt, c, s.k3)
        for i in range(n):
            s.yt[i] = s.y[i] + h * (A41 * s.k1[i] + A42 * s.k2[i] + A43 * s.k3[i])
        _f(s, s.t + C4 * h, s.yt, c, s.k4)
        for i in range(n):
            s.yt[i] = s.y[i] + h * (A51 * s.k1[i] + A52 * s.k2[i] + A53 * s.k3[i] + A54 * s.k4[i])
        _f(s, s.t + C5 * h, s.yt, c, s.k5)
        for i in range(n):
            s.yt[i] = s.y[i] + h * (A61 * s.k1[i] + A62 * s.k2[i] + A63 * s.k3[i] + A64 * s.k4[i]
                                    + A65 * s.k5[i])
        _f(s, s.t + h, s.yt, c, s.k6)
        for i in range(n):
            s.ynew[i] = s.y[i] + h * (A71 * s.k1[i] + A73 * s.k3[i] + A74 * s.k4[i] + A75 * s.k5[i]
                                      + A76 * s.k6[i])
        _f(s, s.t + h, s.ynew, c, s.k7)
        s.nsteps += 1
        for i in range(n):   # the embedded error estimate, into yt
            s.yt[i] = h * (E1 * s.k1[i] + E3 * s.k3[i] + E4 * s.k4[i] + E5 * s.k5[i] + E6 * s.k6[i]
                           + E7 * s.k7[i])
        for i in range(n):
            s.k2[i] = fmax(fabs(s.y[i]), fabs(s.ynew[i]))
        err = _norm(s, s.yt, s.k2)
        state_bad = False
        for i in range(n):
            if not isfinite(s.ynew[i]) or not isfinite(s.k7[i]):
                err = INFINITY   # reject and shrink: a too-long step may overflow
                state_bad = state_bad or i < N
        nonfinite = not isfinite(err)
        if s.h_fixed > 0:
            if nonfinite:
                return _nonfinite(state_bad)
        elif err > 1.0:
            s.nrejected += 1
            rejected = True
            fac = FAC_MIN if nonfinite else fmax(FAC_MIN, SAFETY * pow(err, -0.2))
            s.h = h * fac
            continue
        else:
            fac = FAC_MAX if err == 0.0 else fmin(FAC_MAX, fmax(FAC_MIN, SAFETY * pow(err, -0.2)))
            if rejected:
                fac = fmin(fac, 1.0)
            s.h = fmax(s.h, h * fac) if clamped else h * fac
        if s.dense:
            _keep_interpolant(s, h)
        s.t = t_stop if clamped else s.t + h
        for i in range(n):
            s.y[i] = s.ynew[i]
            s.k1[i] = s.k7[i]
        for i in range(N):
            if fabs(s.y[i]) > s.max_norm:
                return ST_UNBOUNDED
        return ST_OK


cdef inline void _keep_interpolant(DP *s, double h) noexcept nogil:
    """The accepted step's continuous extension of the state (from y, ynew, k1..k7), as CONTD5."""
    cdef int i
    cdef double ydiff, bspl
    for i in range(N):
        ydiff = s.ynew[i] - s.y[i]
        bspl = h * s.k1[i] - ydiff
        s.cont[i] = s.y[i]
        s.cont[N + i] = ydiff
        s.cont[2 * N + i] = bspl
        s.cont[3 * N + i] = ydiff - h * s.k7[i] - bspl
        s.cont[4 * N + i] = h * (D1 * s.k1[i] + D3 * s.k3[i] + D4 * s.k4[i] + D5 * s.k5[i] + D6 * s.k6[i]
                                 + D7 * s.k7[i])
    s.t_prev = s.t
    s.h_prev = h


cdef int _integrate_sampled(DP *s, const double *c, double t_stop, double dt, int ns, double *Y) noexcept nogil:
    """Integrate to t_stop, the state at t + j dt (j = 0..ns-1, before t_stop; t the start) into Y
    from the steps' interpolants: the samples cost no steps. Returns the status."""
    cdef int i, j = 1, status
    cdef double t0 = s.t, th, th1
    for i in range(N):
        Y[i] = s.y[i]
    s.dense = True
    while s.t < t_stop:
        status = _dp_step(s, c, t_stop)
        if status != ST_OK:
            return status
        while j < ns and t0 + dt * j <= s.t:
            th = (t0 + dt * j - s.t_prev) / s.h_prev
            th1 = 1.0 - th
            for i in range(N):
                Y[j * N + i] = s.cont[i] + th * (s.cont[N + i] + th1 * (s.cont[2 * N + i] + th * (
                    s.cont[3 * N + i] + th1 * s.cont[4 * N + i])))
            j += 1
    return ST_OK


cdef void _dp_init(DP *s, const double *y0, double t0, double t_last, double rtol, double atol,
                   double h_fixed, double max_norm, long max_steps) noexcept nogil:
    cdef int i
    s.n = N
    s.m = 0
    s.div = 0
    s.dense = False
    s.t = t0
    s.t_first = t0
    s.t_last = t_last
    s.rtol = rtol
    s.atol = atol
    s.h_fixed = h_fixed
    s.max_norm = max_norm
    s.max_steps = max_steps
    s.nsteps = 0
    s.nrejected = 0
    s.nfev = 0
    for i in range(N):
        s.y[i] = y0[i]


cdef int _integrate_to(DP *s, const double *c, double t_stop) noexcept nogil:
    cdef int status
    while s.t < t_stop:
        status = _dp_step(s, c, t_stop)
        if status != ST_OK:
            return status
    return ST_OK


cdef int _gram_schmidt(double *V, int m, double *logs) noexcept nogil:
    """Modified Gram-Schmidt on the m columns of V (N x m); add log |R_kk| to logs[k]."""
    cdef int j, k, p
    cdef double r, nrm
    for k in range(m):
        for p in range(k):
            r = 0.0
            for j in range(N):
                r += V[j * m + p] * V[j * m + k]
            for j in range(N):
                V[j * m + k] -= r * V[j * m + p]
        nrm = 0.0
        for j in range(N):
            nrm += V[j * m + k] * V[j * m + k]
        nrm = sqrt(nrm)
        if not (nrm > 0.0 and isfinite(nrm)):
            return ST_TANGENT_COLLAPSE
        logs[k] += log(nrm)
        for j in range(N):
            V[j * m + k] /= nrm
    return ST_OK


cdef bint _needs_qr(const double *V, int m) noexcept nogil:
    """Whether the tangent vectors need re-orthonormalising now: a norm left [1/QR_BOUND, QR_BOUND]
    (growth), or a vector's part orthogonal to the ones before it fell below 1/QR_BOUND of its norm
    (conditioning: the R_kk of a QR from the Cholesky factor of the Gram matrix V^T V)."""
    cdef double G[N * N]
    cdef double L[N * N]
    cdef double acc, b2 = QR_BOUND * QR_BOUND
    cdef int j, k, p, q
    for k in range(m):
        for p in range(k + 1):
            acc = 0.0
            for j in range(N):
                acc += V[j * m + p] * V[j * m + k]
            G[p * N + k] = acc
        if G[k * N + k] > b2 or G[k * N + k] * b2 < 1.0:
            return True
    for k in range(m):      # Cholesky G = L L^T, column by column: L_kk^2 = |v_k orthogonal part|^2
        acc = G[k * N + k]
        for q in range(k):
            acc -= L[k * N + q] * L[k * N + q]
        if acc * b2 < G[k * N + k]:
            return True
        L[k * N + k] = sqrt(acc)
        for p in range(k + 1, m):
            acc = G[k * N + p]
            for q in range(k):
                acc -= L[p * N + q] * L[k * N + q]
            L[p * N + k] = acc / L[k * N + k]
    return False


cdef struct LyapOut:
    int status
    double t_stop        # where the run ended (t_end, or where it failed)
    double div_integral  # integral of the divergence over the averaging window (an integrated component)
    long rec_n           # records written
    long n_qr            # re-orthonormalisations
    int blocks_done      # blocks of the window computed (fewer than nblocks where the run stopped early)
    long nsteps, nrejected, nfev


cdef void _track(const double *c, DP *s, double *err_max) noexcept nogil:
    cdef double err[NERR + 1]
    cdef int i
    _errors(s.t, s.y, c, err)
    for i in range(NERR):
        err_max[i] = fmax(err_max[i], fabs(err[i]))


cdef bint _settled(const double *block_sums, int nb, int m, double length, double k, double delta) noexcept nogil:
    """The sequential stopping rule after nb blocks: the largest exponent's block mean beyond +-delta
    by k standard errors, with its last block on the same side."""
    cdef double mean = 0.0, var = 0.0, se, last
    cdef int b
    for b in range(nb):
        mean += block_sums[b * m] / length
    mean /= nb
    for b in range(nb):
        var += (block_sums[b * m] / length - mean) * (block_sums[b * m] / length - mean)
    se = sqrt(var / (nb - 1) / nb)
    last = block_sums[(nb - 1) * m] / length
    return (mean - k * se > delta and last > 0) or (mean + k * se < -delta and last < 0)


cdef void _lyapunov(const double *c, const double *y0, double t0, double transient, double t_end,
                    int m, double rtol, double atol, double qr_interval, int nblocks,
                    double max_norm, long max_steps,
                    double *block_sums, double *err_max, double *y_end,
                    double *rec_t, double *rec_sum, long rec_cap,
                    int stop_min, double stop_k, double stop_delta, LyapOut *out) noexcept nogil:
    """Benettin's method: transient on the state alone, then the state with m tangent vectors.

    block_sums[b*m + k] gets the sum of log |R_kk| over block b of the window
    (t0 + transient, t_end]; err_max[i] the largest |error_i| over the window; rec_* the running
    sums at every re-orthonormalisation (at most rec_cap of them). With stop_min >= 2 the run stops
    after any block from the stop_min-th on where _settled holds (out.blocks_done says how many).
    """
    cdef DP s
    cdef int i, j, k, b, status
    cdef double ta = t0 + transient, tb, last_qr
    cdef double cum[N]
    _dp_init(&s, y0, t0, t_end, rtol, atol, 0.0, max_norm, max_steps)
    out.rec_n = 0
    out.n_qr = 0
    out.blocks_done = 0
    out.div_integral = 0.0
    for i in range(NERR):
        err_max[i] = 0.0
    for k in range(m):
        cum[k] = 0.0
    for i in range(nblocks * m):
        block_sums[i] = 0.0
    status = ST_OK
    if transient > 0:
        _dp_start(&s, c)
        status = _integrate_to(&s, c, ta)
    if status == ST_OK:
        s.m = m
        s.div = m == N     # the divergence is the sum rule's reference: integrated with the full spectrum only
        s.n = N + N * m + s.div
        for j in range(N):
            for k in range(m):
                s.y[N + j * m + k] = 1.0 if j == k else 0.0
        if s.div:
            s.y[s.n - 1] = 0.0
        if transient > 0:
            _f(&s, s.t, s.y, c, s.k1)
        else:
            _dp_start(&s, c)
        _track(c, &s, err_max)
        for b in range(nblocks):
            tb = t_end if b == nblocks - 1 else ta + (t_end - ta) * (b + 1) / nblocks
            last_qr = s.t
            while s.t < tb and status == ST_OK:
                status = _dp_step(&s, c, tb)
                if status != ST_OK:
                    break
                _track(c, &s, err_max)
                if s.t - last_qr >= qr_interval or s.t >= tb or _needs_qr(s.y + N, m):
                    status = _gram_schmidt(s.y + N, m, block_sums + b * m)
                    if status != ST_OK:
                        break
                    _f(&s, s.t, s.y, c, s.k1)   # the tangent part of the FSAL derivative changed
                    last_qr = s.t
                    out.n_qr += 1
                    if out.rec_n < rec_cap:
                        rec_t[out.rec_n] = s.t
                        for k in range(m):
                            rec_sum[out.rec_n * m + k] = cum[k] + block_sums[b * m + k]
                        out.rec_n += 1
            if status != ST_OK:
                break
            for k in range(m):
                cum[k] += block_sums[b * m + k]
            out.blocks_done = b + 1
            if stop_min >= 2 and b + 1 >= stop_min and b + 1 < nblocks and \
                    _settled(block_sums, b + 1, m, (t_end - ta) / nblocks, stop_k, stop_delta):
                break
    out.status = status
    out.t_stop = s.t
    if s.div:
        out.div_integral = s.y[s.n - 1]
    out.nsteps = s.nsteps
    out.nrejected = s.nrejected
    out.nfev = s.nfev
    for i in range(N):
        y_end[i] = s.y[i]


cdef int _lu_solve(double *A, double *b) noexcept nogil:
    """Solve A x = b (N x N, row-major) by Gaussian elimination with partial pivoting; x into b."""
    cdef int i, j, k, p
    cdef double big, tmp, f
    for k in range(N):
        p = k
        big = fabs(A[k * N + k])
        for i in range(k + 1, N):
            if fabs(A[i * N + k]) > big:
                big = fabs(A[i * N + k])
                p = i
        if not (big > 0.0 and isfinite(big)):
            return 1
        if p != k:
            for j in range(N):
                tmp = A[k * N + j]
                A[k * N + j] = A[p * N + j]
                A[p * N + j] = tmp
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
        for i in range(k + 1, N):
            f = A[i * N + k] / A[k * N + k]
            for j in range(k, N):
                A[i * N + j] -= f * A[k * N + j]
            b[i] -= f * b[k]
    for i in range(N - 1, -1, -1):
        for j in range(i + 1, N):
            b[i] -= A[i * N + j] * b[j]
        b[i] /= A[i * N + i]
    return 0


cdef double _maxabs(const double *v) noexcept nogil:
    cdef double r = 0.0
    cdef int i
    for i in range(N):
        if not isfinite(v[i]):
            return INFINITY
        r = fmax(r, fabs(v[i]))
    return r


cdef bint _newton(const double *c, double *y, double tol, int max_iter, double *residual) noexcept nogil:
    """Damped Newton on rhs(0, y) = 0 from y (overwritten); halves the step until |f| falls."""
    cdef double f[N]
    cdef double fn[N]
    cdef double yn[N]
    cdef double step[N]
    cdef double J[N * N]
    cdef double r, rn, lam
    cdef int it, i
    _rhs(0.0, y, c, f)
    r = _maxabs(f)
    for it in range(max_iter):
        if not isfinite(r):
            break
        if r < tol:
            break
        _jacobian(0.0, y, c, J)
        for i in range(N):
            step[i] = -f[i]
        if _lu_solve(J, step):
            break
        lam = 1.0
        rn = INFINITY
        while lam > 1e-4:
            for i in range(N):
                yn[i] = y[i] + lam * step[i]
            _rhs(0.0, yn, c, fn)
            rn = _maxabs(fn)
            if rn < r:
                break
            lam /= 2
        if not rn < r:
            break
        r = rn
        for i in range(N):
            y[i] = yn[i]
            f[i] = fn[i]
    residual[0] = r
    return r < tol


# ---------------------------------------------------------------- shooting

# Newton's line search: the step, then halved: 1, 1/2, 1/4, 1/8 of it
cdef int LINE_SEARCH_TRIES = 4


cdef int _tangent_flow(const double *c, const double *x, double t0, double t1, double rtol, double atol,
                       double max_norm, long max_steps, const double *signs, double *y1, double *Phi,
                       double *t_stop, long *nsteps, int ns=0, double *Y=NULL) noexcept nogil:
    """The flow map from t0 to t1 and its derivative (N x N, row-major) into y1 and Phi; with
    `signs` (not NULL) both times S = diag(signs), the half-period map; with ns > 0 the state at
    ns equally spaced times from t0 into Y (`_integrate_sampled`). Returns the status."""
    cdef DP s
    cdef int status, i, j
    cdef double sg
    _dp_init(&s, x, t0, t1, rtol, atol, 0.0, max_norm, max_steps)
    s.m = N
    s.n = N + N * N
    for i in range(N):
        for j in range(N):
            s.y[N + i * N + j] = 1.0 if i == j else 0.0
    _dp_start(&s, c)
    if ns > 0:
        status = _integrate_sampled(&s, c, t1, (t1 - t0) / ns, ns, Y)
    else:
        status = _integrate_to(&s, c, t1)
    t_stop[0] = s.t
    nsteps[0] += s.nsteps
    if status == ST_OK:
        for i in range(N):
            sg = 1.0 if signs == NULL else signs[i]
            y1[i] = sg * s.y[i]
            for j in range(N):
                Phi[i * N + j] = sg * s.y[N + i * N + j]
    return status


cdef inline double _scale(const double *x) noexcept nogil:
    """max(1, max|x|): the scale of tolerances on a state (absolute below 1, relative above)."""
    return fmax(1.0, _maxabs(x))


cdef struct ShootOut:
    double residual
    int iterations
    int status
    double t_stop
    long nsteps


cdef void _shoot(const double *c, double *x, double t0, double duration, const double *signs,
                 double rtol, double atol, double max_norm, long max_steps, double tol, int max_iter,
                 double max_start, double *Phi, ShootOut *out, int ns=0, double *Ys=NULL) noexcept nogil:
    """Damped Newton on P(x) - x, P the flow map over `duration` (the half-period map with
    `signs`), from x (overwritten with the last iterate, Phi with DP there); not tried where
    max_start > 0 and the start's residual exceeds max_start * max(1, max|x|); with ns > 0, the last
    iterate's flow sampled ns times into Ys (room for 2 ns states). A step is never
    longer than the state's scale, and is halved until the residual falls (LINE_SEARCH_TRIES)."""
    cdef double y[N]
    cdef double yn[N]
    cdef double xn[N]
    cdef double G[N]
    cdef double dx[N]
    cdef double A[N * N]
    cdef double Pn[N * N]
    cdef double r, rn, lam
    cdef int it, i, j, tries, code
    out.nsteps = 0
    out.iterations = 0
    out.residual = INFINITY
    out.status = _tangent_flow(c, x, t0, t0 + duration, rtol, atol, max_norm, max_steps, signs, y, Phi,
                               &out.t_stop, &out.nsteps, ns, Ys)
    if out.status != ST_OK:
        return
    for i in range(N):
        G[i] = y[i] - x[i]
    r = _maxabs(G)
    if max_start > 0 and r > max_start * _scale(x):
        out.residual = r
        return
    for it in range(max_iter):
        out.iterations = it
        out.residual = r
        if r <= tol * _scale(x):
            return
        for i in range(N):
            dx[i] = -G[i]
            for j in range(N):
                A[i * N + j] = Phi[i * N + j] - (1.0 if i == j else 0.0)
        if _lu_solve(A, dx):
            return
        lam = fmin(1.0, _scale(x) / fmax(_maxabs(dx), 1e-300))
        rn = INFINITY
        for tries in range(LINE_SEARCH_TRIES):
            for i in range(N):
                xn[i] = x[i] + lam * dx[i]
            code = _tangent_flow(c, xn, t0, t0 + duration, rtol, atol, max_norm, max_steps, signs, yn, Pn,
                                 &out.t_stop, &out.nsteps, ns, Ys + ns * N)
            rn = INFINITY
            if code == ST_OK:
                for i in range(N):
                    G[i] = yn[i] - xn[i]
                rn = _maxabs(G)
            if rn < r:
                break
            lam /= 2
        if not rn < r:
            out.iterations = it + 1
            return
        r = rn
        for i in range(N):
            x[i] = xn[i]
            for j in range(N):
                Phi[i * N + j] = Pn[i * N + j]
        for i in range(ns * N):
            Ys[i] = Ys[ns * N + i]
    out.iterations = max_iter
    out.residual = r


cdef unsigned char _symmetry(const double *c, const double *x, double t0, double half_duration,
                            const double *signs, double rtol, double atol, double max_norm, long max_steps,
                            double sym_tol, double *DH, long *nsteps) noexcept nogil:
    """Whether the orbit through x is symmetric: 1 where its half-period map S phi(t0, t0 +
    half_duration, .) returns x within sym_tol * max(1, max|x|), 0 where it does not, 2 where the
    flow fails; the map's derivative into DH, its steps added to nsteps."""
    cdef double y[N]
    cdef double t_stop, d = 0.0
    cdef int i
    if _tangent_flow(c, x, t0, t0 + half_duration, rtol, atol, max_norm, max_steps, signs, y, DH, &t_stop,
                     nsteps) != ST_OK:
        return 2
    for i in range(N):
        d = fmax(d, fabs(y[i] - x[i]))
    return d <= sym_tol * _scale(x)


cdef void _dft(double *Y, int m, int nh, const double *signs, double *twiddle, double *F,
               double *amp) noexcept nogil:
    """From the orbit's m samples over its period in Y (m x N; with `signs`, only the first m/2,
    the second half being S times them: a symmetric orbit) the amplitudes of its harmonics 0..nh
    by a DFT (`twiddle`: 2m doubles of room) into F (N x (nh + 1): the mean, then twice the
    modulus) and max|x_i| into amp."""
    cdef int i, j, q
    cdef double re, im
    cdef long w
    if signs != NULL:
        for j in range(m // 2):
            for i in range(N):
                Y[(j + m // 2) * N + i] = signs[i] * Y[j * N + i]
    for j in range(m):
        twiddle[2 * j] = cos(2.0 * M_PI * j / m)
        twiddle[2 * j + 1] = sin(2.0 * M_PI * j / m)
    for i in range(N):
        amp[i] = 0.0
        for j in range(m):
            amp[i] = fmax(amp[i], fabs(Y[j * N + i]))
        for q in range(nh + 1):
            re = 0.0
            im = 0.0
            for j in range(m):
                w = (<long>q * j) % m
                re += Y[j * N + i] * twiddle[2 * w]
                im -= Y[j * N + i] * twiddle[2 * w + 1]
            F[i * (nh + 1) + q] = hypot(re, im) / m * (2.0 if q > 0 else 1.0)


cdef int _harmonics(const double *c, const double *x, double t0, double duration, int m, int nh,
                    const double *signs, double rtol, double atol, double max_norm, long max_steps,
                    double *Y, double *twiddle, double *F, double *amp, long *nsteps) noexcept nogil:
    """The orbit through x sampled m times over `duration` (its period) into Y, from the steps'
    interpolants (with `signs` and m even, m/2 over the first half: a symmetric orbit), and its
    harmonics 0..nh and max|x_i| (`_dft`); the steps taken into nsteps. Returns the status."""
    cdef DP s
    cdef int status, ns = m // 2 if signs != NULL else m
    _dp_init(&s, x, t0, t0 + duration * ns / m, rtol, atol, 0.0, max_norm, max_steps)
    _dp_start(&s, c)
    status = _integrate_sampled(&s, c, t0 + duration * ns / m, duration / m, ns, Y)
    nsteps[0] = s.nsteps
    if status != ST_OK:
        return status
    _dft(Y, m, nh, signs, twiddle, F, amp)
    return ST_OK


cdef enum:
    HISTORY = 3   # the predictor's orbits: quadratic extrapolation from the last three


cdef void _predict(const double *hist, const double *hp, int nhist, double p, double *x) noexcept nogil:
    """The state at parameter p extrapolated from the last nhist orbits (hist, at parameters hp,
    nearest first) by the Lagrange polynomial through them: constant, linear, quadratic."""
    cdef int a, b, i
    cdef double w
    for i in range(N):
        x[i] = 0.0
    for a in range(nhist):
        w = 1.0
        for b in range(nhist):
            if b != a:
                w *= (p - hp[b]) / (hp[a] - hp[b])
        for i in range(N):
            x[i] += w * hist[a * N + i]


cdef int _continue_line(const double *C, const double *pv, int nrows, double *hist, double *hp, int nhist,
                        double t0, int k, const double *signs, bint half, double rtol, double atol,
                        double tol, int max_iter, int m, int nh, double sym_tol, double max_norm,
                        long max_steps, double *X, double *P, double *DH, double *R, int *IT, long *NS,
                        unsigned char *SYM, double *F, double *A, double *Y, double *W,
                        bint *failed) noexcept nogil:
    """A periodic orbit continued along a line of parameter points (row j of C: its constants, pv[j]
    its value of the line's parameter). Newton at each row from the state extrapolated from the
    last orbits (`hist`, at `hp`, nearest first; then from the nearest itself where that fails),
    on the half-period map where `half`, else over the period kT; the orbit's harmonics from the
    samples of Newton's last flow (`Y`: room for 2m states).
    With `signs` and not `half`, the half-period map at the orbit tells whether it is symmetric
    (SYM 1, 0, or 2 where its flow failed; DH), and a symmetric orbit ends the run (the next row
    continues it on the half-period map). Row j's outcome into X, P (DP), R, IT, NS, F, A.
    Returns the number of rows that converged; `failed`: the row after them did not."""
    cdef ShootOut out
    cdef int j, i, attempt
    cdef int ns = (m // 2 if m % 2 == 0 else 0) if half else m   # samples of each Newton flow
    cdef long hsteps
    cdef double T
    cdef double x[N]
    cdef const double *hsigns
    failed[0] = False
    for j in range(nrows):
        T = k * C[j * NC + PERIOD_SLOT]
        NS[j] = 0
        for attempt in range(2 if nhist > 1 else 1):   # the prediction, then the nearest orbit
            if attempt == 0:
                _predict(hist, hp, nhist, pv[j], x)
            else:
                for i in range(N):
                    x[i] = hist[i]
            _shoot(C + j * NC, x, t0, T / 2 if half else T, signs if half else NULL, rtol, atol, max_norm,
                   max_steps, tol, max_iter, 0.0, P + j * N * N, &out, ns, Y)
            NS[j] += out.nsteps
            if out.status == ST_OK and out.residual <= tol * _scale(x):
                break
        R[j] = out.residual
        IT[j] = out.iterations
        for i in range(N):
            X[j * N + i] = x[i]
        if out.status != ST_OK or not out.residual <= tol * _scale(x):
            failed[0] = True
            return j
        SYM[j] = half
        if signs != NULL and not half:
            SYM[j] = _symmetry(C + j * NC, x, t0, T / 2, signs, rtol, atol, max_norm, max_steps, sym_tol,
                               DH + j * N * N, &NS[j])
        if ns > 0:   # the harmonics from the samples of Newton's last flow
            _dft(Y, m, nh, signs if half else NULL, W, F + j * N * (nh + 1), A + j * N)
        else:
            hsteps = 0
            _harmonics(C + j * NC, x, t0, T, m, nh, NULL, rtol, atol, max_norm, max_steps, Y, W,
                       F + j * N * (nh + 1), A + j * N, &hsteps)   # NaN (as set) where it fails
            NS[j] += hsteps
        if SYM[j] == 1 and not half:
            return j + 1
        for i in range(N * (HISTORY - 1) - 1, -1, -1):   # the new orbit first
            hist[i + N] = hist[i]
        for i in range(HISTORY - 1, 0, -1):
            hp[i] = hp[i - 1]
        for i in range(N):
            hist[i] = x[i]
        hp[0] = pv[j]
        nhist = min(nhist + 1, <int>HISTORY)
    return nrows


# ---------------------------------------------------------------- Python wrappers

def _vec(x, int n, name):
    a = np.ascontiguousarray(x, dtype=np.float64)
    if a.shape != (n,):
        raise ValueError(f"`{name}` must have shape ({n},), got {a.shape}")
    return a


def info():
    """Sizes of this system's kernels."""
    return {"N": N, "NP": NP, "NC": NC, "NERR": NERR, "NSTART": NSTART, "TIME_RATE_SLOT": TIME_RATE_SLOT,
            "PERIOD_SLOT": PERIOD_SLOT}


def derived(p):
    """The constant vector: the NP parameters followed by the derived constants."""
    c = np.zeros(NC)
    c[:NP] = _vec(p, NP, "parameters")
    cdef double[::1] cv = c
    _derived(&cv[0])
    return c


def rhs(double t, y, c):
    cdef double[::1] yv = _vec(y, N, "y"), cv = _vec(c, NC, "c")
    out = np.empty(N)
    cdef double[::1] ov = out
    _rhs(t, &yv[0], &cv[0], &ov[0])
    return out


def jacobian(double t, y, c):
    cdef double[::1] yv = _vec(y, N, "y"), cv = _vec(c, NC, "c")
    out = np.empty(N * N)
    cdef double[::1] ov = out
    _jacobian(t, &yv[0], &cv[0], &ov[0])
    return out.reshape(N, N)


def variational(double t, y, V, c):
    """(f(t, y), J(t, y) @ V) for V of shape (N, m)."""
    V = np.ascontiguousarray(V, dtype=np.float64)
    if V.ndim != 2 or V.shape[0] != N or not 1 <= V.shape[1] <= N:
        raise ValueError(f"`V` must have shape ({N}, m) with 1 <= m <= {N}, got {V.shape}")
    cdef int m = V.shape[1]
    cdef double[::1] yv = _vec(y, N, "y"), cv = _vec(c, NC, "c"), Vv = V.ravel()
    dy = np.empty(N)
    dV = np.empty(N * m)
    cdef double[::1] dyv = dy, dVv = dV
    _variational(t, &yv[0], &Vv[0], m, &cv[0], &dyv[0], &dVv[0])
    return dy, dV.reshape(N, m)


def divergence(double t, y, c):
    cdef double[::1] yv = _vec(y, N, "y"), cv = _vec(c, NC, "c")
    return _divergence(t, &yv[0], &cv[0])


def errors(double t, y, c):
    cdef double[::1] yv = _vec(y, N, "y"), cv = _vec(c, NC, "c")
    out = np.zeros(NERR + 1)
    cdef double[::1] ov = out
    _errors(t, &yv[0], &cv[0], &ov[0])
    return out[:NERR]


def starts(c):
    """The named starting states, shape (NSTART, N)."""
    cdef double[::1] cv = _vec(c, NC, "c")
    out = np.zeros(NSTART * N + 1)
    cdef double[::1] ov = out
    _starts(&cv[0], &ov[0])
    return out[:NSTART * N].reshape(NSTART, N)


def integrate(c, y0, times, double rtol, double atol, double h_fixed=0.0,
              double max_norm=1e8, long max_steps=100_000_000):
    """The state at each of `times` (increasing; times[0] is the start) and the run's status.

    Returns (Y, status, t_stop, nsteps, nrejected, nfev); rows of Y past a failure are NaN.
    """
    cdef double[::1] cv = _vec(c, NC, "c"), yv = _vec(y0, N, "y0")
    tv_ = np.ascontiguousarray(times, dtype=np.float64)
    if tv_.ndim != 1 or tv_.size < 1 or np.any(np.diff(tv_) < 0):
        raise ValueError("`times` must be a non-empty increasing 1-d sequence")
    cdef double[::1] tv = tv_
    Y = np.full((tv_.size, N), np.nan)
    cdef double[:, ::1] Yv = Y
    cdef DP s
    cdef int status = ST_OK, i, j
    with nogil:
        _dp_init(&s, &yv[0], tv[0], tv[tv.shape[0] - 1], rtol, atol, h_fixed, max_norm, max_steps)
        _dp_start(&s, &cv[0])
        for j in range(N):
            Yv[0, j] = s.y[j]
        for i in range(1, tv.shape[0]):
            status = _integrate_to(&s, &cv[0], tv[i])
            if status != ST_OK:
                break
            for j in range(N):
                Yv[i, j] = s.y[j]
    return Y, status, s.t, s.nsteps, s.nrejected, s.nfev


def flow(c, y0, double t0, double t1, double rtol, double atol, double max_norm=1e8,
         long max_steps=4_000_000):
    """The flow map from t0 to t1 and its derivative: (y(t1), Phi (N x N, the monodromy matrix
    over a period), status, t_stop, nsteps). Phi integrates the variational equations from the
    identity under the same error control as the state, never re-orthonormalised."""
    cdef double[::1] cv = _vec(c, NC, "c"), yv = _vec(y0, N, "y0")
    cdef int status
    cdef double t_stop
    cdef long nsteps = 0
    y1 = np.full(N, np.nan)
    Phi = np.full((N, N), np.nan)
    cdef double[::1] y1v = y1
    cdef double[:, ::1] Pv = Phi
    with nogil:
        status = _tangent_flow(&cv[0], &yv[0], t0, t1, rtol, atol, max_norm, max_steps, NULL, &y1v[0],
                               &Pv[0, 0], &t_stop, &nsteps)
    return y1, Phi, status, t_stop, nsteps


def shoot(c, x0, double t0, double duration, signs, double rtol, double atol, double tol, int max_iter,
          double max_start=0.0, double max_norm=1e8, long max_steps=4_000_000):
    """Damped Newton on P(x) - x for a periodic orbit, P the flow map from t0 over `duration`, or
    with `signs` (the diagonal of a symmetry's S; None for none) the half-period map S P:
    (x, DP at x or None where the first flow failed, residual max|P(x) - x|, iterations, status of
    the first flow, t_stop, nsteps). Converged where residual <= tol * max(1, max|x|); not tried
    (0 iterations) where max_start > 0 and the start's residual exceeds max_start * max(1, max|x|)."""
    cdef double[::1] cv = _vec(c, NC, "c")
    x = np.array(_vec(x0, N, "x0"))
    cdef double[::1] xv = x
    cdef double[::1] sv
    cdef const double *sp = NULL
    if signs is not None:
        sv = _vec(signs, N, "signs")
        sp = &sv[0]
    Phi = np.full((N, N), np.nan)
    cdef double[:, ::1] Pv = Phi
    cdef ShootOut out
    with nogil:
        _shoot(&cv[0], &xv[0], t0, duration, sp, rtol, atol, max_norm, max_steps, tol, max_iter, max_start,
               &Pv[0, 0], &out)
    return x, (Phi if out.status == ST_OK else None), out.residual, out.iterations, out.status, out.t_stop, out.nsteps


def harmonics(c, x0, double t0, double duration, int m, int nh, signs, double rtol, double atol,
              double max_norm=1e8, long max_steps=4_000_000):
    """Amplitudes of harmonics 0..nh (of 1 / duration) of the orbit through x0 from m samples over
    one `duration`; with `signs` (a symmetric orbit, m even) the second half is S times the first
    (half the integration): (F (N x (nh + 1)), max|x_i| over the samples, status, nsteps); NaN
    past a failure. Harmonics above m / 2 alias: nh is cut to m // 2, as numpy's rfft would."""
    if m < 2 or (signs is not None and m % 2):
        raise ValueError(f"harmonics need m >= 2 samples (even for a symmetric orbit), got {m}")
    nh = min(nh, m // 2)
    cdef double[::1] cv = _vec(c, NC, "c"), xv = _vec(x0, N, "x0")
    cdef double[::1] sv
    cdef const double *sp = NULL
    if signs is not None:
        sv = _vec(signs, N, "signs")
        sp = &sv[0]
    Y = np.empty(m * N)
    twiddle = np.empty(2 * m)
    F = np.full((N, nh + 1), np.nan)
    amp = np.full(N, np.nan)
    cdef double[::1] Yv = Y, Av = amp, Wv = twiddle
    cdef double[:, ::1] Fv = F
    cdef int status
    cdef long nsteps = 0
    with nogil:
        status = _harmonics(&cv[0], &xv[0], t0, duration, m, nh, sp, rtol, atol, max_norm, max_steps, &Yv[0],
                            &Wv[0], &Fv[0, 0], &Av[0], &nsteps)
    if status != ST_OK:
        F[:] = np.nan
        amp[:] = np.nan
    return F, amp, status, nsteps


def mismatches(c, times, states, double T, double shift, signs):
    """How far the rhs is from the declared period T and symmetry (y, t) -> (S y, t + shift T) at
    each (times[k], states[k]): rows of max|f(t + T, y) - f(t, y)| and max|f(t + shift T, S y) -
    S f(t, y)| (0 without `signs`), each over 1 + max|f(t, y)|."""
    cdef double[::1] cv = _vec(c, NC, "c"), tv = np.ascontiguousarray(times, dtype=np.float64)
    cdef double[:, ::1] Yv = np.ascontiguousarray(states, dtype=np.float64)
    if Yv.shape[0] != tv.shape[0] or Yv.shape[1] != N:
        raise ValueError(f"`states` must have shape ({tv.shape[0]}, {N})")
    cdef double[::1] sv
    if signs is not None:
        sv = _vec(signs, N, "signs")
    out = np.zeros((tv.shape[0], 2))
    cdef double[:, ::1] ov = out
    cdef double f0[N]
    cdef double f1[N]
    cdef double ys[N]
    cdef double ref
    cdef int k, i
    for k in range(tv.shape[0]):
        _rhs(tv[k], &Yv[k, 0], &cv[0], f0)
        _rhs(tv[k] + T, &Yv[k, 0], &cv[0], f1)
        ref = 1.0 + _maxabs(f0)
        for i in range(N):
            ov[k, 0] = fmax(ov[k, 0], fabs(f1[i] - f0[i]) / ref)
        if signs is not None:
            for i in range(N):
                ys[i] = sv[i] * Yv[k, i]
            _rhs(tv[k] + shift * T, ys, &cv[0], f1)
            for i in range(N):
                ov[k, 1] = fmax(ov[k, 1], fabs(f1[i] - sv[i] * f0[i]) / ref)
    return out


def symmetry(c, x0, double t0, double half_duration, signs, double rtol, double atol, double sym_tol,
             double max_norm=1e8, long max_steps=4_000_000):
    """Whether the orbit through x0 is symmetric under the symmetry with diagonal `signs`: (1 where
    its half-period map returns it within sym_tol * max(1, max|x|), 0 where not, 2 where the flow
    fails; the half-period map's derivative DH; nsteps)."""
    cdef double[::1] cv = _vec(c, NC, "c"), xv = _vec(x0, N, "x0"), sv = _vec(signs, N, "signs")
    DH = np.full((N, N), np.nan)
    cdef double[:, ::1] Dv = DH
    cdef long nsteps = 0
    cdef unsigned char flag
    with nogil:
        flag = _symmetry(&cv[0], &xv[0], t0, half_duration, &sv[0], rtol, atol, max_norm, max_steps, sym_tol,
                         &Dv[0, 0], &nsteps)
    return flag, DH, nsteps


def continue_line(C, pv, history, hp, double t0, int k, signs, bint half, double rtol, double atol, double tol,
                  int max_iter, int m, int nh, double sym_tol, double max_norm=1e8, long max_steps=4_000_000):
    """A period-k orbit continued along the rows of C (constants; pv: each row's value of the line's
    parameter): each row's Newton from the state extrapolated from the last orbits (`history`, up
    to three states at parameters `hp`, nearest first; quadratic through three), then from the
    nearest where that fails, on the half-period map where `half` (with `signs`), else over kT;
    where `signs` is given and not `half`, whether each orbit is symmetric ("symmetric": 1, 0, 2
    where the half-period flow failed; "DH" its derivative), a symmetric one ending the run. A
    dict of per-row arrays: "n" the rows that converged, "failed" whether the next did not (its
    residual and iterations are set; rows after are not)."""
    if PERIOD_SLOT < 0:
        raise ValueError("this system declares no forcing period")
    if half and signs is None:
        raise ValueError("the half-period map needs the symmetry's signs")
    if m < 2:
        raise ValueError(f"harmonics need m >= 2 samples, got {m}")
    nh = min(nh, m // 2)
    Cm = np.ascontiguousarray(C, dtype=np.float64)
    if Cm.ndim != 2 or Cm.shape[1] != NC:
        raise ValueError(f"`C` must have shape (rows, {NC}), got {Cm.shape}")
    cdef int rows = Cm.shape[0]
    cdef double[:, ::1] Cv = Cm
    cdef double[::1] Pv_ = _vec(pv, rows, "pv")
    H = np.zeros((HISTORY, N))
    Hp = np.zeros(HISTORY)
    cdef int nhist = len(history)
    if not 1 <= nhist <= HISTORY or len(hp) != nhist:
        raise ValueError(f"`history` must hold 1 to {HISTORY} states, with as many parameter values")
    H[:nhist] = np.asarray(history, dtype=np.float64).reshape(nhist, N)
    Hp[:nhist] = np.asarray(hp, dtype=np.float64)
    cdef double[:, ::1] Hv = H
    cdef double[::1] Hpv = Hp
    cdef double[::1] sv
    cdef const double *sp = NULL
    if signs is not None:
        sv = _vec(signs, N, "signs")
        sp = &sv[0]
    out = {
        "state": np.full((rows, N), np.nan), "Phi": np.full((rows, N, N), np.nan),
        "DH": np.full((rows, N, N), np.nan), "residual": np.full(rows, np.nan),
        "iterations": np.zeros(rows, dtype=np.intc), "nsteps": np.zeros(rows, dtype="l"),
        "symmetric": np.zeros(rows, dtype=np.uint8), "harmonics": np.full((rows, N, nh + 1), np.nan),
        "amplitude": np.full((rows, N), np.nan),
    }
    Y = np.empty(2 * m * N)
    twiddle = np.empty(2 * m)
    cdef double[:, ::1] Xv = out["state"], Av = out["amplitude"]
    cdef double[:, :, ::1] Pv = out["Phi"], Dv = out["DH"], Fv = out["harmonics"]
    cdef double[::1] Rv = out["residual"], Yv = Y, Wv = twiddle
    cdef int[::1] Iv = out["iterations"]
    cdef long[::1] Nv = out["nsteps"]
    cdef unsigned char[::1] Sv = out["symmetric"]
    cdef int n = 0
    cdef bint failed = False
    if rows:
        with nogil:
            n = _continue_line(&Cv[0, 0], &Pv_[0], rows, &Hv[0, 0], &Hpv[0], nhist, t0, k, sp, half, rtol, atol, tol,
                               max_iter, m, nh, sym_tol, max_norm, max_steps, &Xv[0, 0], &Pv[0, 0, 0], &Dv[0, 0, 0],
                               &Rv[0], &Iv[0], &Nv[0], &Sv[0], &Fv[0, 0, 0], &Av[0, 0], &Yv[0], &Wv[0], &failed)
    out["n"] = n
    out["failed"] = bool(failed)
    return out


def lyapunov(c, y0, double t0, double transient, double t_end, int m, double rtol, double atol,
             double qr_interval, int nblocks, double max_norm, long max_steps, long record,
             int stop_min=0, double stop_k=4.0, double stop_delta=0.0):
    """Raw Benettin run; runtime/lyapunov.py turns it into exponents with errors."""
    if not 1 <= m <= N:
        raise ValueError(f"the number of exponents must be between 1 and {N}, got {m}")
    cdef double[::1] cv = _vec(c, NC, "c"), yv = _vec(y0, N, "y0")
    blocks = np.zeros(nblocks * m)
    err_max = np.zeros(NERR + 1)
    y_end = np.zeros(N)
    rec_t = np.zeros(max(record, 1))
    rec_sum = np.zeros(max(record, 1) * m)
    cdef double[::1] bv = blocks, ev = err_max, yev = y_end, rtv = rec_t, rsv = rec_sum
    cdef LyapOut out
    with nogil:
        _lyapunov(&cv[0], &yv[0], t0, transient, t_end, m, rtol, atol, qr_interval, nblocks,
                  max_norm, max_steps, &bv[0], &ev[0], &yev[0], &rtv[0], &rsv[0], record,
                  stop_min, stop_k, stop_delta, &out)
    n = out.rec_n
    return {
        "status": out.status, "t_stop": out.t_stop, "block_sums": blocks.reshape(nblocks, m),
        "err_max": err_max[:NERR], "div_integral": out.div_integral, "y_end": y_end,
        "rec_t": rec_t[:n].copy(), "rec_sum": rec_sum[:n * m].reshape(n, m).copy(),
        "nsteps": out.nsteps, "nrejected": out.nrejected, "nfev": out.nfev, "n_qr": out.n_qr,
        "blocks_done": out.blocks_done,
    }


def newton(c, starts, double tol, int max_iter=60):
    """Damped Newton on rhs(0, y) = 0 from each row of `starts` (autonomous systems, such as slow
    flows): (states, residuals, converged)."""
    cdef double[::1] cv = _vec(c, NC, "c")
    Y = np.array(starts, dtype=np.float64, order="C", ndmin=2, copy=True)
    if Y.ndim != 2 or Y.shape[1] != N:
        raise ValueError(f"`starts` must have shape (k, {N}), got {Y.shape}")
    res = np.full(Y.shape[0], np.nan)
    ok = np.zeros(Y.shape[0], dtype=np.uint8)
    cdef double[:, ::1] Yv = Y
    cdef double[::1] rv = res
    cdef unsigned char[::1] okv = ok
    cdef Py_ssize_t k
    with nogil:
        for k in range(Yv.shape[0]):
            okv[k] = _newton(&cv[0], &Yv[k, 0], tol, max_iter, &rv[k])
    return Y, res, ok.astype(bool)
