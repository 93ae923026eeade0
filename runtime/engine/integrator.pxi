# The numerical engine, part 1 of 6: the integrator. The engine is compiled together with one
# system's generated kernels.pxi (which defines N, NP, NC, NERR, TIME_RATE_SLOT,
# PERIOD_SLOT and the _rhs, _jacobian, _variational (with the divergence), _errors, _starts, _derived
# kernels), its parts included in order by runtime/build.py (ENGINE_PARTS): integrator,
# tangent space (QR, Lyapunov), small dense linear algebra (LU, Newton), orbits (shooting,
# symmetry, harmonics), continuation along a line, and the Python wrappers. Everything below the
# wrappers is nogil C, so sweeps can run it on all cores.
#
# An adaptive Dormand-Prince 5(4) integrator (Dormand and Prince 1980; step control and starting
# step as in Hairer, Norsett and Wanner, Solving ODEs I, sec. II.4), FSAL, error control on every
# integrated component (state and tangent vectors), RMS norm; samples of the state between steps
# from its continuous extension of order 4 (sec. II.6), at no step's cost.
import numpy as np
from libc.math cimport isfinite, fabs, fmax, fmin, sqrt, log, pow, cos, sin, hypot, floor, INFINITY, M_PI

cdef enum:
    NV = N * (N + 2) + 1   # the state, at most N + 1 tangent vectors and the divergence integral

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
# The step budget is max_steps per BUDGET_TIME of the run's span (at least max_steps: the prelude,
# from runtime/settings.py), so that a longer window gets proportionally more. It is spread over
# the run: by time t at most budget * max(BUDGET_FLOOR,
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
    double hs, t_sample      # a sampled system's sample period and next sample time (INFINITY: none)
    long k_sample            # t_sample = k_sample * hs
    double rtol, atol, max_norm, h_fixed
    long max_steps, nsteps, nrejected, nfev
    const double *cp  # not NULL: the last tangent vector is d y / d p, p moved by dp to the constants cp
    double inv_dp     # 1 / dp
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
    cdef double fp[N]
    cdef int i
    if s.m == 0:
        _rhs(t, Y, c, dY)
    elif s.div:   # the divergence, the trace of J, from the variational kernel's own entries
        _variational(t, Y, Y + N, s.m, c, dY, dY + N, dY + s.n - 1)
    else:
        _variational(t, Y, Y + N, s.m, c, dY, dY + N, NULL)
    if s.cp != NULL:  # the parameter's tangent: w' = J w + df/dp, df/dp by a forward difference
        _rhs(t, Y, s.cp, fp)
        for i in range(N):
            dY[N + i * s.m + s.m - 1] += (fp[i] - dY[i]) * s.inv_dp
    s.nfev += 1


cdef inline double _norm(DP *s, const double *v, const double *ref) noexcept nogil:
    """RMS norm of v scaled by atol + rtol |ref|."""
    cdef double acc = 0.0, sc
    cdef int i
    for i in range(s.n):
        sc = s.atol + s.rtol * fabs(ref[i])
        acc += (v[i] / sc) * (v[i] / sc)
    return sqrt(acc / s.n)


cdef inline double _sample_tol(double t) noexcept nogil:
    """How close to a sample time a time counts as on it (a few rounding errors)."""
    return 16 * EPS * fmax(fabs(t), 1.0)


cdef void _sample_start(DP *s, const double *c) noexcept nogil:
    """A sampled system's first sample time at or after s.t (the samples are at k h, h the sample
    period); INFINITY where the system is not sampled (or h is not positive: refused before any
    run by the parameter's bound)."""
    cdef double hs = c[SAMPLE_SLOT]
    s.t_sample = INFINITY
    if not SAMPLED or not (hs > 0 and isfinite(hs)):
        return
    s.hs = hs
    s.k_sample = <long>floor(s.t / hs)
    while s.k_sample * hs < s.t - _sample_tol(s.t):
        s.k_sample += 1
    while (s.k_sample - 1) * hs >= s.t - _sample_tol(s.t):
        s.k_sample -= 1
    s.t_sample = s.k_sample * hs


cdef bint _sample_due(DP *s, const double *c) noexcept nogil:
    """Apply the sample at s.t if one is due (the state and the tangent vectors jump by the sample's
    map and its derivative, taken at the state before it); whether one was (FSAL's k1 is then stale)."""
    cdef double ynew[N]
    cdef int i
    if not SAMPLED or s.t < s.t_sample - _sample_tol(s.t_sample):
        return False
    if s.m > 0:
        _sample_tangent(s.t, s.y, s.y + N, s.m, c)
    _sample(s.t, s.y, c, ynew)
    for i in range(N):
        s.y[i] = ynew[i]
    s.k_sample += 1
    s.t_sample = s.k_sample * s.hs
    return True


cdef void _dp_start(DP *s, const double *c) noexcept nogil:
    """Derivative at the start and, unless fixed, the starting step (Hairer's algorithm); a sample
    due at the start is applied first."""
    cdef double d0, d1, d2, h0, h1
    cdef int i
    _sample_start(s, c)
    _sample_due(s, c)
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
    """Advance by one accepted step, never past t_stop nor past a sample time (a sample due at
    the step's start is applied first); return a status code."""
    cdef int i, n = s.n
    cdef double h, err, fac, h_min
    cdef bint clamped, rejected = False, nonfinite = False, state_bad = False
    if SAMPLED:
        if _sample_due(s, c):
            _f(s, s.t, s.y, c, s.k1)
        t_stop = fmin(t_stop, s.t_sample)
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
        if _escaped(s.y):  # past a bound the system declares (System.escape)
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
    s.max_steps = <long>fmin(max_steps * fmax(1.0, (t_last - t0) / BUDGET_TIME), 1e18)
    s.nsteps = 0
    s.nrejected = 0
    s.nfev = 0
    s.cp = NULL
    s.inv_dp = 0.0
    for i in range(N):
        s.y[i] = y0[i]


cdef int _integrate_to(DP *s, const double *c, double t_stop) noexcept nogil:
    cdef int status
    while s.t < t_stop:
        status = _dp_step(s, c, t_stop)
        if status != ST_OK:
            return status
    return ST_OK


