# The numerical engine, part 5 of 6: a periodic orbit continued along a line of parameter
# points with a polynomial predictor (`_continue_line`, the Floquet map's), and the corrector of
# pseudo-arclength continuation (`_arclength_correct`, runtime/continuation/arclength.py's), by
# single or multiple shooting.
from libc.stdlib cimport malloc, free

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




cdef bint _arclength_correct(double *c, double *cp, int ip, double p_above, double t0, int k, int segments,
                             double *z, const double *zp, const double *v, const double *starts, double rtol,
                             double atol, double max_norm, long max_steps, double tol, double noise_share,
                             int max_iter, double fd_step, int ns, double *R, double *Phi, double *w, double *X,
                             double *P, double *W, double *S, int *iterations, int *status,
                             long *nsteps) noexcept nogil:
    """Newton on (G(x; p), v.(z - zp)) = 0 for z = (x, p) (N + 1, from z: overwritten with the last
    iterate), G = phi(t0 + kT(p); t0, x) - x a period-k orbit's residual, p the parameter in slot ip
    of the constants c (which it sets, with the derived constants; cp: room for those at p + h),
    by multiple shooting over `segments` equal spans of kT (`_segments_correct`; 1: single
    shooting) from `starts` (segments x N, the first row unused; NULL: one run from x). Into R
    the segments' residuals (segments x N), into Phi and w the monodromy matrix and G_p of the
    whole span at the last iterate, into X, P, W the segments' starts, flow maps' derivatives and
    derivatives in p, and with ns > 0 into S the orbit at ns equally spaced times of each segment
    (segments * ns x N, from its start: the orbit's samples for its harmonics). Returns whether
    it converged."""
    cdef int n1 = segments * N + 1
    cdef double *work = <double *> malloc(sizeof(double) * (segments * N + n1 * n1 + n1))
    cdef int *piv = <int *> malloc(sizeof(int) * n1)
    cdef bint ok = False
    status[0] = ST_OK
    if work != NULL and piv != NULL:
        ok = _segments_correct(c, cp, ip, p_above, t0, k, segments, z, zp, v, starts, rtol, atol, max_norm,
                               max_steps, tol, noise_share, max_iter, fd_step, ns, R, Phi, w, X, P, W, S,
                               iterations, status, nsteps, work, piv)
    free(work)
    free(piv)
    return ok


cdef bint _segments_correct(double *c, double *cp, int ip, double p_above, double t0, int k, int s,
                            double *z, const double *zp, const double *v, const double *starts, double rtol,
                            double atol, double max_norm, long max_steps, double tol, double noise_share,
                            int max_iter, double fd_step, int ns, double *R, double *Phi, double *w, double *X,
                            double *P, double *W, double *S, int *iterations, int *status, long *nsteps,
                            double *work, int *piv) noexcept nogil:
    """`_arclength_correct`'s Newton: the unknowns the segments' starts X_0 = x, X_1, ..., X_{s-1}
    (X_i at t0 + i kT/s; the first iterate's from one run from x) and p; the equations
    R_i = phi_i(X_i) - X_{i+1} = 0 (X_s = X_0) and v.(z - zp) = 0, each segment's flow with its
    Phi_i and its derivative in p W_i (plus the moving span's f terms where the period moves
    with p). Converged where max|R| <= tol max(1, max|X|), or where the last step moved the
    unknowns by less than that and max|R| is within noise_share of it; given up where p is not
    above p_above (the parameter's bound), a flow fails (its status), the residual grows after
    the second iteration, the bordered matrix is singular, or after max_iter iterations. Each
    flow samples its segment ns times into S (ns > 0): the last iterate's are the orbit's."""
    cdef int nx_all = s * N, n1 = s * N + 1
    cdef double *Y = work
    cdef double *M = work + nx_all
    cdef double *b = M + n1 * n1
    cdef double f[N]
    cdef double p, h, T, Th, dt, ts, size, tl, d, t_stop, e, last = INFINITY, step = INFINITY
    cdef int it, i, j, r, q, nx
    for j in range(N):
        X[j] = z[j]
    if starts != NULL:
        for j in range(N, nx_all):
            X[j] = starts[j]
    for it in range(max_iter + 1):
        iterations[0] = it
        p = z[N]
        if not (isfinite(p) and p > p_above):
            return False
        h = fd_step * fmax(1.0, fabs(p))
        c[ip] = p
        _derived(c)
        for j in range(NP):
            cp[j] = c[j]
        cp[ip] = p + h
        _derived(cp)
        T = c[PERIOD_SLOT]
        Th = cp[PERIOD_SLOT]
        dt = k * T / s
        for i in range(s):
            ts = t0 + i * dt
            if it == 0 and i > 0 and starts == NULL:   # the first iterate's segments: one run from x
                for j in range(N):
                    X[i * N + j] = Y[(i - 1) * N + j]
            status[0] = _tangent_flow(c, X + i * N, ts, ts + dt, rtol, atol, max_norm, max_steps, NULL, Y + i * N,
                                      P + i * N * N, &t_stop, nsteps, ns, (S + i * ns * N) if ns > 0 else NULL,
                                      cp, h, W + i * N)
            if status[0] != ST_OK:
                return False
            if Th != T:   # the span moves with p: its end adds f (i + 1) k dT/dp / s, its start -Phi f i k dT/dp / s
                _rhs(ts + dt, Y + i * N, c, f)
                for j in range(N):
                    W[i * N + j] = W[i * N + j] + f[j] * (i + 1) * k * (Th - T) / (s * h)
                if i > 0:
                    _rhs(ts, X + i * N, c, f)
                    for r in range(N):
                        e = 0.0
                        for j in range(N):
                            e += P[i * N * N + r * N + j] * f[j]
                        W[i * N + r] = W[i * N + r] - e * i * k * (Th - T) / (s * h)
        size = 0.0
        tl = 1.0
        for i in range(s):
            nx = ((i + 1) % s) * N
            for j in range(N):
                R[i * N + j] = Y[i * N + j] - X[nx + j]
            size = fmax(size, _maxabs(R + i * N))
            tl = fmax(tl, _scale(X + i * N))
        tl = tol * tl
        if size <= tl or (step <= tl and size <= noise_share * tl):
            _condense(s, P, W, Phi, w)
            return True
        if it == max_iter or (it >= 2 and size > last):
            return False
        last = size
        d = 0.0
        for j in range(N + 1):
            d += v[j] * (z[j] - zp[j])
        for j in range(n1 * n1):
            M[j] = 0.0
        for i in range(s):
            nx = ((i + 1) % s) * N
            for r in range(N):
                q = (i * N + r) * n1
                for j in range(N):
                    M[q + i * N + j] = P[i * N * N + r * N + j]
                M[q + nx + r] = M[q + nx + r] - 1.0
                M[q + nx_all] = W[i * N + r]
                b[i * N + r] = -R[i * N + r]
        for j in range(N):
            M[nx_all * n1 + j] = v[j]
        M[nx_all * n1 + nx_all] = v[N]
        b[nx_all] = -d
        if _mass_factor(M, n1, piv):
            return False
        _mass_apply(M, n1, piv, b, 1)
        step = 0.0
        for j in range(nx_all):
            X[j] = X[j] + b[j]
            step = fmax(step, fabs(b[j]))
        z[N] = z[N] + b[nx_all]
        step = fmax(step, fabs(b[nx_all]))
        for j in range(N):
            z[j] = X[j]
        for j in range(nx_all + 1):
            if not isfinite(b[j]):
                return False
    return False


cdef void _condense(int s, const double *P, const double *W, double *Phi, double *w) noexcept nogil:
    """The whole span's monodromy matrix Phi = P_{s-1} ... P_0 and G_p w = sum_i P_{s-1} ... P_{i+1} W_i
    from the segments' (single shooting: P_0 and W_0 themselves)."""
    cdef double acc[N * N]
    cdef double accw[N]
    cdef int i, r, j, q
    cdef double e
    for j in range(N * N):
        Phi[j] = P[j]
    for j in range(N):
        w[j] = W[j]
    for i in range(1, s):
        for r in range(N):
            for j in range(N):
                e = 0.0
                for q in range(N):
                    e += P[i * N * N + r * N + q] * Phi[q * N + j]
                acc[r * N + j] = e
            e = 0.0
            for q in range(N):
                e += P[i * N * N + r * N + q] * w[q]
            accw[r] = e + W[i * N + r]
        for j in range(N * N):
            Phi[j] = acc[j]
        for j in range(N):
            w[j] = accw[j]
