# The numerical engine, part 4 of 6: periodic orbits. Damped Newton on the flow map or the
# half-period map (`_shoot`), the symmetry test, and the harmonics by a DFT of the orbit's samples.

# Newton's line search: the step, then halved: 1, 1/2, 1/4, 1/8 of it
cdef int LINE_SEARCH_TRIES = 4


cdef int _tangent_flow(const double *c, const double *x, double t0, double t1, double rtol, double atol,
                       double max_norm, long max_steps, const double *signs, double *y1, double *Phi,
                       double *t_stop, long *nsteps, int ns=0, double *Y=NULL, const double *cp=NULL,
                       double dp=0.0, double *dydp=NULL) noexcept nogil:
    """The flow map from t0 to t1 and its derivative (N x N, row-major) into y1 and Phi; with
    `signs` (not NULL) both times S = diag(signs), the half-period map; with ns > 0 the state at
    ns equally spaced times from t0 into Y (`_integrate_sampled`); with `cp` (the constants at a
    parameter moved by dp) the flow's derivative in that parameter into dydp, one more tangent
    vector under the same error control (w' = J w + df/dp, w(t0) = 0). Returns the status."""
    cdef DP s
    cdef int status, i, j, m = N + (cp != NULL)
    cdef double sg
    _dp_init(&s, x, t0, t1, rtol, atol, 0.0, max_norm, max_steps)
    s.m = m
    s.n = N + N * m
    if cp != NULL:
        s.cp = cp
        s.inv_dp = 1.0 / dp
    for i in range(N):
        for j in range(m):
            s.y[N + i * m + j] = 1.0 if i == j else 0.0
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
                Phi[i * N + j] = sg * s.y[N + i * m + j]
            if cp != NULL:
                dydp[i] = sg * s.y[N + i * m + N]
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

