# The numerical engine, part 2 of 6: the tangent space. The Lyapunov spectrum by Benettin's
# method: tangent vectors of the variational equations, re-orthonormalised by modified
# Gram-Schmidt whenever their growth or conditioning passes QR_BOUND (and at least every
# qr_interval), log |R_kk| summed per block of the window; with the full spectrum, the divergence
# integrated along the trajectory as one more component (the sum rule's reference).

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


