# The numerical engine, part 5 of 6: a periodic orbit continued along a line of parameter
# points with a polynomial predictor (`_continue_line`, the Floquet map's).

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


