# The numerical engine, part 5 of 6: a periodic orbit continued along a line of parameter
# points with a polynomial predictor (`_continue_line`, the Floquet map's), and the corrector of
# pseudo-arclength continuation (`_arclength_correct`, runtime/continuation/arclength.py's).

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




cdef bint _arclength_correct(double *c, double *cp, int ip, double p_above, double t0, int k, double *z,
                             const double *zp, const double *v, double rtol, double atol, double max_norm,
                             long max_steps, double tol, double noise_share, int max_iter, double fd_step,
                             double *G, double *Phi, double *w, int *iterations, int *status,
                             long *nsteps) noexcept nogil:
    """Newton on (G(x; p), v.(z - zp)) = 0 for z = (x, p) (N + 1, from z: overwritten with the last
    iterate), G = phi(t0 + kT(p); t0, x) - x a period-k orbit's residual, p the parameter in slot ip
    of the constants c (which it sets, with the derived constants; cp: room for those at p + h).
    Each iterate's flow gives G, Phi and G_p = w (engine `_tangent_flow` with the parameter's
    tangent, h = fd_step max(1, |p|), plus f k dT/dp where the period moves with p). Converged
    where max|G| <= tol max(1, max|x|), or where the last step moved z by less than that and max|G|
    is within noise_share of it; given up where p is not above p_above (the parameter's bound),
    a flow fails (its status), the residual grows after the second iteration, the bordered
    matrix [Phi - I, w; v] is singular, or after max_iter iterations. Returns whether it
    converged; G, Phi and w are the last iterate's."""
    cdef double y[N]
    cdef double f[N]
    cdef double M[(N + 1) * (N + 1)]
    cdef double b[N + 1]
    cdef int piv[N + 1]
    cdef double p, h, T, Th, size, tl, d, t_stop, last = INFINITY, step = INFINITY
    cdef int it, i, j
    status[0] = ST_OK
    for it in range(max_iter + 1):
        iterations[0] = it
        p = z[N]
        if not (isfinite(p) and p > p_above):
            return False
        h = fd_step * fmax(1.0, fabs(p))
        c[ip] = p
        _derived(c)
        for i in range(NP):
            cp[i] = c[i]
        cp[ip] = p + h
        _derived(cp)
        T = c[PERIOD_SLOT]
        Th = cp[PERIOD_SLOT]
        status[0] = _tangent_flow(c, z, t0, t0 + k * T, rtol, atol, max_norm, max_steps, NULL, y, Phi, &t_stop,
                                  nsteps, 0, NULL, cp, h, w)
        if status[0] != ST_OK:
            return False
        if Th != T:   # the span moves with p: d/dp phi(t0 + kT(p)) adds f k dT/dp
            _rhs(t0 + k * T, y, c, f)
            for i in range(N):
                w[i] = w[i] + f[i] * k * (Th - T) / h
        for i in range(N):
            G[i] = y[i] - z[i]
        size = _maxabs(G)
        tl = tol * _scale(z)
        if size <= tl or (step <= tl and size <= noise_share * tl):
            return True
        if it == max_iter or (it >= 2 and size > last):
            return False
        last = size
        d = 0.0
        for j in range(N + 1):
            d += v[j] * (z[j] - zp[j])
        for i in range(N):
            for j in range(N):
                M[i * (N + 1) + j] = Phi[i * N + j] - (1.0 if i == j else 0.0)
            M[i * (N + 1) + N] = w[i]
            b[i] = -G[i]
        for j in range(N + 1):
            M[N * (N + 1) + j] = v[j]
        b[N] = -d
        if _mass_factor(M, N + 1, piv):
            return False
        _mass_apply(M, N + 1, piv, b, 1)
        step = 0.0
        for j in range(N + 1):
            z[j] = z[j] + b[j]
            if not isfinite(z[j]):
                return False
            step = fmax(step, fabs(b[j]))
    return False
