# The numerical engine, part 3 of 6: small dense linear algebra (an N x N LU solve, the largest
# magnitude) and damped Newton on f(y) = 0 for the fixed points of autonomous systems.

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


