# The numerical engine, part 6 of 6: the Python wrappers of the nogil C above: arrays checked,
# settings by keyword; the limits' defaults MAX_NORM and MAX_STEPS are runtime/settings.py's,
# written into each build's prelude.

def _vec(x, int n, name):
    a = np.ascontiguousarray(x, dtype=np.float64)
    if a.shape != (n,):
        raise ValueError(f"`{name}` must have shape ({n},), got {a.shape}")
    return a


def info():
    """Sizes of this system's kernels."""
    return {"N": N, "NP": NP, "NC": NC, "NERR": NERR, "TIME_RATE_SLOT": TIME_RATE_SLOT,
            "PERIOD_SLOT": PERIOD_SLOT, "SAMPLED": SAMPLED, "SAMPLE_SLOT": SAMPLE_SLOT}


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
    _variational(t, &yv[0], &Vv[0], m, &cv[0], &dyv[0], &dVv[0], NULL)
    return dy, dV.reshape(N, m)


def divergence(double t, y, c):
    """The trace of the Jacobian at (t, y), as the engine integrates it (the variational kernel's)."""
    cdef double[::1] yv = _vec(y, N, "y"), cv = _vec(c, NC, "c")
    cdef double dy[N]
    cdef double div
    _variational(t, &yv[0], &yv[0], 0, &cv[0], dy, dy, &div)
    return div


def errors(double t, y, c):
    cdef double[::1] yv = _vec(y, N, "y"), cv = _vec(c, NC, "c")
    out = np.zeros(NERR + 1)
    cdef double[::1] ov = out
    _errors(t, &yv[0], &cv[0], &ov[0])
    return out[:NERR]


def integrate(c, y0, times, double rtol, double atol, *, double h_fixed=0.0, double max_norm=MAX_NORM,
              long max_steps=MAX_STEPS):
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
            Yv[0, j] = yv[j]   # the start itself (a sample due there is applied after it, in s.y)
        for i in range(1, tv.shape[0]):
            status = _integrate_to(&s, &cv[0], tv[i])
            if status != ST_OK:
                break
            for j in range(N):
                Yv[i, j] = s.y[j]
    return Y, status, s.t, s.nsteps, s.nrejected, s.nfev


def flow(c, y0, double t0, double t1, *, double rtol, double atol, double max_norm=MAX_NORM,
         long max_steps=MAX_STEPS):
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


def flow_p(c, cp, double dp, y0, double t0, double t1, *, double rtol, double atol, double max_norm=MAX_NORM,
           long max_steps=MAX_STEPS):
    """`flow` and the flow map's derivative in a parameter moved by dp (cp: the constants there;
    df/dp by that forward difference, integrated with the variational equations):
    (y(t1), Phi, dy(t1)/dp, status, t_stop, nsteps). The time span is held: a period that moves
    with the parameter is the caller's term."""
    if dp == 0.0:
        raise ValueError("`dp` must not be 0")
    if SAMPLED:
        raise ValueError("flow_p: a sampled system's derivative in a parameter needs its samples' too, not computed")
    cdef double[::1] cv = _vec(c, NC, "c"), cpv = _vec(cp, NC, "cp"), yv = _vec(y0, N, "y0")
    cdef int status
    cdef double t_stop
    cdef long nsteps = 0
    y1 = np.full(N, np.nan)
    Phi = np.full((N, N), np.nan)
    dydp = np.full(N, np.nan)
    cdef double[::1] y1v = y1, dv = dydp
    cdef double[:, ::1] Pv = Phi
    with nogil:
        status = _tangent_flow(&cv[0], &yv[0], t0, t1, rtol, atol, max_norm, max_steps, NULL, &y1v[0],
                               &Pv[0, 0], &t_stop, &nsteps, 0, NULL, &cpv[0], dp, &dv[0])
    return y1, Phi, dydp, status, t_stop, nsteps


def arclength_correct(c, int ip, double p_above, double t0, int k, z_pred, v, *, double rtol, double atol,
                      double tol, double noise_share, int max_iter, double fd_step, int segments, starts=None,
                      int samples=0, double max_norm=MAX_NORM, long max_steps=MAX_STEPS):
    """Pseudo-arclength's corrector for a period-k orbit from t0 (`_arclength_correct`) from z_pred =
    (x, p) along v, p in slot ip of the constants c (> p_above), shot over `segments` spans of kT
    (1: single shooting) from `starts` (segments x N; None: one run from x): (z, R, Phi, G_p,
    iterations, converged, status, nsteps, X, P, W, S): the last iterate, its segments' residuals,
    the whole span's Phi and G_p (with the period's motion), the last flow's status, the segments'
    starts, flow maps' derivatives and derivatives in p, and the orbit sampled `samples` times a
    segment (segments * samples x N, equally spaced from t0; None for 0)."""
    if SAMPLED or not 0 <= ip < NP or segments < 1 or samples < 0:
        raise ValueError(f"arclength_correct: not for a sampled system (SAMPLED {SAMPLED}); `ip` a parameter's slot, "
                         f"0 to {NP - 1}, got {ip}; `segments` at least 1, got {segments}; `samples` >= 0, got {samples}")
    cdef double[::1] cv = np.array(_vec(c, NC, "c")), zv = np.array(_vec(z_pred, N + 1, "z_pred"))
    cdef double[::1] zpv = _vec(z_pred, N + 1, "z_pred"), vv = _vec(v, N + 1, "v")
    cp, R, w = np.empty(NC), np.full((segments, N), np.nan), np.full(N, np.nan)
    Phi, X, W = np.full((N, N), np.nan), np.full((segments, N), np.nan), np.full((segments, N), np.nan)
    P, S = np.full((segments, N, N), np.nan), np.full((max(segments * samples, 1), N), np.nan)
    cdef double[::1] cpv = cp, wv = w
    cdef double[:, ::1] Pv = Phi, Rv = R, Xv = X, Wv = W, Sv = S
    cdef double[:, :, ::1] PSv = P
    cdef double[::1] sv = None if starts is None else _vec(np.ravel(starts), segments * N, "starts (segments x N)")
    cdef const double *sp = NULL if starts is None else &sv[0]
    cdef int iterations = 0, status = ST_OK
    cdef long nsteps = 0
    cdef bint converged
    with nogil:
        converged = _arclength_correct(&cv[0], &cpv[0], ip, p_above, t0, k, segments, &zv[0], &zpv[0], &vv[0], sp,
                                       rtol, atol, max_norm, max_steps, tol, noise_share, max_iter, fd_step, samples,
                                       &Rv[0, 0], &Pv[0, 0], &wv[0], &Xv[0, 0], &PSv[0, 0, 0], &Wv[0, 0], &Sv[0, 0],
                                       &iterations, &status, &nsteps)
    return np.asarray(zv), R, Phi, w, iterations, bool(converged), status, nsteps, X, P, W, S if samples else None


def shoot(c, x0, double t0, double duration, signs, *, double rtol, double atol, double tol, int max_iter,
          double max_start, double max_norm=MAX_NORM, long max_steps=MAX_STEPS):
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


def harmonics(c, x0, double t0, double duration, int m, int nh, signs, *, double rtol, double atol,
              double max_norm=MAX_NORM, long max_steps=MAX_STEPS):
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


def symmetry(c, x0, double t0, double half_duration, signs, *, double rtol, double atol, double sym_tol,
             double max_norm=MAX_NORM, long max_steps=MAX_STEPS):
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


def continue_line(C, pv, history, hp, *, double t0, int k, signs, bint half, double rtol, double atol,
                  double tol, int max_iter, int m, int nh, double sym_tol, double max_norm=MAX_NORM,
                  long max_steps=MAX_STEPS):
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


def lyapunov(c, y0, *, double t0, double transient, double t_end, int m, double rtol, double atol,
             double qr_interval, int nblocks, double max_norm, long max_steps, long record, int stop_min,
             double stop_k, double stop_delta):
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
