# The numerical engine, part 3 of 6: small dense linear algebra (an N x N LU solve, the largest
# magnitude) and damped Newton on f(y) = 0 for the fixed points of autonomous systems.

cdef int _lu_solve(double *A, double *b) noexcept nogil:
    """Solve A x = b (N x N, row-major) by Gaussian elimination with partial pivoting
    (runtime/solve.pxi's factor and solve); x into b, 1 where a pivot is zero or not finite."""
    cdef int piv[N]
    if _mass_factor(A, N, piv):
        return 1
    _mass_apply(A, N, piv, b, 1)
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


