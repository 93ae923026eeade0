# The root finder the generated kernels call for RealRoot (derive/realroot.py): the k-th largest
# root of a real-rooted polynomial whose coefficients are consecutive constants. Hand-written, so it
# lives in the runtime; the build includes it before the kernels, with MAX_ROOT_DEGREE
# (base/roots.py) in its prelude.

from libc.math cimport NAN, sqrt, fabs


cdef double _laguerre(const double *a, int m, double x) noexcept nogil:
    """Laguerre's iteration for a root of a[0] + ... + a[m] x^m from x (monotone from above every
    root of a real-rooted polynomial; cubic near a simple root, linear near a multiple one)."""
    cdef double p, dp, ddp, g, h, disc, den, dx
    cdef int i, it
    for it in range(100):
        p = a[m]
        dp = 0.0
        ddp = 0.0
        for i in range(m - 1, -1, -1):
            ddp = ddp * x + 2.0 * dp
            dp = dp * x + p
            p = p * x + a[i]
        if p == 0.0:
            break
        g = dp / p
        h = g * g - ddp / p
        disc = (m - 1) * (m * h - g * g)
        if disc < 0.0:
            disc = 0.0
        den = g + sqrt(disc) if g >= 0.0 else g - sqrt(disc)
        if den == 0.0:
            return NAN
        dx = m / den
        x = x - dx
        if fabs(dx) <= 1e-15 * (1.0 + fabs(x)):
            break
    return x


cdef double _value(const double *a, int m, double x) noexcept nogil:
    cdef double p = a[m]
    cdef int i
    for i in range(m - 1, -1, -1):
        p = p * x + a[i]
    return p


cdef bint _is_root(const double *a, int m, double x, double tol) noexcept nogil:
    """|p(x)| within tol of the size of p on the disc of radius max(1, |x|) (sum |a_i| r^i): x is
    a root to rounding, a multiple one or one at zero included; a complex pair is off by ~Im^2."""
    cdef double p = a[m], size = fabs(a[m]), r = max(1.0, fabs(x))
    cdef int i
    for i in range(m - 1, -1, -1):
        p = p * x + a[i]
        size = size * r + fabs(a[i])
    return fabs(p) <= tol * size


cdef double _real_root(const double *c, int n, int k) noexcept nogil:
    """The k-th largest root (k = 1 the largest) of c[0] + c[1] x + ... + c[n] x^n, all n real.

    Laguerre's method started above every root (Cauchy's bound) converges to the largest root of a
    real-rooted polynomial; that root is deflated and the next found, each polished by Laguerre on
    the original polynomial where that lowers its residual, and the n roots sorted. NaN unless all n are real (whatever k): a
    deflated polynomial without a real root is caught before its iterate is polished onto a root
    found before.
    """
    cdef double a[MAX_ROOT_DEGREE + 1]
    cdef double full[MAX_ROOT_DEGREE + 1]
    cdef double roots[MAX_ROOT_DEGREE]
    cdef double x, y, b, t, bound
    cdef int m, i, j, r
    if n < 1 or k < 1 or k > n or n > MAX_ROOT_DEGREE or c[n] == 0.0:
        return NAN
    bound = 0.0
    for i in range(n + 1):
        full[i] = c[i] / c[n]
        a[i] = full[i]
        if i < n and fabs(a[i]) > bound:
            bound = fabs(a[i])
    x = 1.0 + bound
    m = n
    for r in range(n):
        x = _laguerre(a, m, x + 1e-9 * (1.0 + fabs(x)))   # from just above the last root found
        if not _is_root(a, m, x, 1e-6):   # the deflated polynomial has no real root (or NaN)
            return NAN
        y = _laguerre(full, n, x)   # polish, kept only where better (it wanders near a multiple root)
        if fabs(_value(full, n, y)) <= fabs(_value(full, n, x)):
            x = y
        roots[r] = x
        b = a[m]   # deflate: a / (x - root), highest coefficient first
        for i in range(m - 1, -1, -1):
            t = a[i]
            a[i] = b
            b = t + b * x
        m -= 1
    for i in range(1, n):   # insertion sort, largest first
        x = roots[i]
        j = i - 1
        while j >= 0 and roots[j] < x:
            roots[j + 1] = roots[j]
            j -= 1
        roots[j + 1] = x
    return roots[k - 1]
