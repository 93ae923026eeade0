"""The preview's engine: every function of a compiled kernel module (runtime/engine/*.pxi's
wrappers) in Python, over the generated equations.py, with the same arguments, results and status
codes. Each mirrors its engine part, named in its docstring; numpy does the small linear algebra."""

from __future__ import annotations

import functools
import math

import numpy as np

from ..settings import MAX_NORM, MAX_STEPS
from .integrator import DP, ST
from .solve import mass_apply, mass_factor

HELPERS = {"_mass_factor": mass_factor, "_mass_apply": mass_apply}  # the generated code's solve

OK = ST["OK"]
QR_BOUND = 1e3  # tangent.pxi's
LINE_SEARCH_TRIES = 4  # orbits.pxi's
HISTORY = 3  # continuation.pxi's


def _quiet(method):
    """Run `method` under np.errstate(all="ignore"): an overflow is a rejected step or a NaN, as
    in the engine, not a warning."""

    @functools.wraps(method)
    def run(*args, **kwargs):
        with np.errstate(all="ignore"):
            return method(*args, **kwargs)

    return run


def _vec(x, n, name):
    a = np.array(x, dtype=np.float64)
    if a.shape != (n,):
        raise ValueError(f"`{name}` must have shape ({n},), got {a.shape}")
    return a


def _maxabs(v) -> float:
    """linalg.pxi's: infinite where any entry is not finite."""
    return float(np.max(np.abs(v))) if np.all(np.isfinite(v)) else math.inf


def _scale(x) -> float:
    return max(1.0, _maxabs(x))


def _solve(A, b):
    """A x = b as linalg.pxi's _lu_solve (solve.py's factor and solve, the engine's operations in
    its order); None where a pivot is zero or not finite."""
    n, A, x, piv = len(b), A.ravel().tolist(), b.tolist(), [0] * len(b)
    if mass_factor(A, n, piv):
        return None
    mass_apply(A, n, piv, x, 1)
    return np.array(x)


class Engine:
    """One system's kernels run in Python: `eq` its generated equations.py, `derived_of` its
    constants' function (the parameter vector to the constant vector, constants.py's)."""

    def __init__(self, eq, derived_of, n_parameters: int, name: str):
        self.eq, self.derived_of, self.__name__ = eq, derived_of, name
        self.N, self.NP, self.NC, self.NERR = eq.N, n_parameters, eq.NC, eq.NERR

    # -- the kernels' own evaluations (wrappers.pxi) --

    def info(self):
        return {
            "N": self.N,
            "NP": self.NP,
            "NC": self.NC,
            "NERR": self.NERR,
            "TIME_RATE_SLOT": self.NC - 2,
            "PERIOD_SLOT": self.NC - 1,
            "SAMPLED": self.eq.SAMPLED,
            "SAMPLE_SLOT": self.eq.SAMPLE_SLOT,
        }

    def derived(self, p):
        return self.derived_of(_vec(p, self.NP, "parameters"))

    def _call(self, fn, n, t, y, c, **helpers):
        """fn(t, y, c) as an array of n, NaN where math raised (C would give a NaN or an infinity)."""
        try:
            return np.array(fn(float(t), y, c, **helpers), dtype=float)
        except (ArithmeticError, ValueError):
            return np.full(n, np.nan)

    def rhs(self, t, y, c):
        y, c = _vec(y, self.N, "y").tolist(), _vec(c, self.NC, "c").tolist()
        return self._call(self.eq.rhs, self.N, t, y, c, **HELPERS)

    def jacobian(self, t, y, c):
        y, c = _vec(y, self.N, "y").tolist(), _vec(c, self.NC, "c").tolist()
        return self._call(self.eq.jacobian, self.N * self.N, t, y, c, **HELPERS).reshape(self.N, self.N)

    def _tangent(self, t, y, V, m, c, want_div):
        """(f, J V (N x m), the trace of J) from the variational kernel, NaN where math raised."""
        try:
            dy, dV, div = self.eq.variational(float(t), y, V, m, c, want_div, **HELPERS)
        except (ArithmeticError, ValueError):
            dy, dV, div = [math.nan] * self.N, [math.nan] * (self.N * m), math.nan
        return np.array(dy), np.array(dV).reshape(self.N, m), div

    def variational(self, t, y, V, c):
        """(f(t, y), J(t, y) @ V) for V of shape (N, m)."""
        V = np.asarray(V, dtype=np.float64)
        if V.ndim != 2 or V.shape[0] != self.N or not 1 <= V.shape[1] <= self.N:
            raise ValueError(f"`V` must have shape ({self.N}, m) with 1 <= m <= {self.N}, got {V.shape}")
        y, c = _vec(y, self.N, "y").tolist(), _vec(c, self.NC, "c").tolist()
        return self._tangent(t, y, V.ravel().tolist(), V.shape[1], c, False)[:2]

    def divergence(self, t, y, c):
        """The trace of the Jacobian at (t, y), as the engine integrates it (the variational kernel's)."""
        y, c = _vec(y, self.N, "y").tolist(), _vec(c, self.NC, "c").tolist()
        return float(self._tangent(t, y, np.eye(self.N).ravel().tolist(), self.N, c, True)[2])

    def errors(self, t, y, c):
        y, c = _vec(y, self.N, "y").tolist(), _vec(c, self.NC, "c").tolist()
        return self._call(self.eq.errors, self.NERR, t, y, c)

    def _field(self, c, cp=None, inv_dp=0.0):
        """The integrated vector field at constants c: the state, m tangent vectors, the divergence;
        with cp (the constants at a parameter moved by 1 / inv_dp) the last tangent vector is the
        flow's derivative in it (integrator.pxi's _f)."""
        N, cl, rhs, tangent = self.N, list(map(float, c)), self.eq.rhs, self._tangent
        cpl = None if cp is None else list(map(float, cp))

        def field(t, Y, m, div):
            y = Y[:N].tolist()
            if m == 0:
                return self._call(rhs, N, t, y, cl, **HELPERS)
            dy, dV, trace = tangent(t, y, Y[N : N + N * m].tolist(), m, cl, div)
            out = np.empty(Y.shape[0])
            out[:N] = dy
            out[N : N + N * m] = dV.ravel()
            if cpl is not None:
                fp = self._call(rhs, N, t, y, cpl, **HELPERS)
                for i in range(N):
                    out[N + i * m + m - 1] += (fp[i] - out[i]) * inv_dp
            if div:
                out[-1] = trace
            return out

        return field

    def _jump(self, c):
        """A sampled system's jump at a sample (integrator.pxi's _sample_due): the state and the m
        tangent vectors just after it, from those just before; None for a system not sampled."""
        if not self.eq.SAMPLED:
            return None
        N, cl, eq = self.N, list(map(float, c)), self.eq

        def jump(t, Y, m):
            out, y = Y.copy(), Y[:N].tolist()
            try:
                if m > 0:
                    V = Y[N : N + N * m].tolist()
                    eq.sample_tangent(t, y, V, m, cl)
                    out[N : N + N * m] = V
                out[:N] = eq.sample(t, y, cl)
            except (ArithmeticError, ValueError):
                out[: N + N * m] = math.nan
            return out

        return jump

    def _dp(self, c, y0, t0, t_last, rtol, atol, h_fixed=0.0, max_norm=MAX_NORM, max_steps=MAX_STEPS, cp=None, dp=0.0):
        field = self._field(c, cp, 1.0 / dp if cp is not None else 0.0)
        s = DP(field, self.N, y0, t0, t_last, rtol, atol, h_fixed, max_norm, max_steps)
        s.jump, s.hs, s.escaped = self._jump(c), float(c[self.eq.SAMPLE_SLOT]), self.eq.escaped
        return s

    # -- integration (integrator.pxi) --

    @_quiet
    def integrate(self, c, y0, times, rtol, atol, *, h_fixed=0.0, max_norm=MAX_NORM, max_steps=MAX_STEPS):
        """As the compiled `integrate`: (Y, status, t_stop, nsteps, nrejected, nfev)."""
        c, y0 = _vec(c, self.NC, "c"), _vec(y0, self.N, "y0")
        times = np.asarray(times, dtype=np.float64)
        if times.ndim != 1 or times.size < 1 or np.any(np.diff(times) < 0):
            raise ValueError("`times` must be a non-empty increasing 1-d sequence")
        Y = np.full((times.size, self.N), np.nan)
        s = self._dp(c, y0, times[0], times[-1], rtol, atol, h_fixed, max_norm, max_steps)
        s.start()
        Y[0] = y0  # the start itself (a sample due there is applied after it, in s.y)
        status = OK
        for i in range(1, times.size):
            status = s.integrate_to(times[i])
            if status != OK:
                break
            Y[i] = s.y
        return Y, status, s.t, s.nsteps, s.nrejected, s.nfev

    def _tangent_flow(self, c, x, t0, t1, rtol, atol, max_norm, max_steps, signs, ns=0, cp=None, dp=0.0):
        """orbits.pxi's: (status, y1, Phi, t_stop, nsteps, samples, dy/dp) of the flow map from t0 to
        t1 (S times it with `signs`), its derivative, with ns > 0 the state at ns times, and with cp
        its derivative in the parameter moved by dp (else None)."""
        s = self._dp(c, x, t0, t1, rtol, atol, 0.0, max_norm, max_steps, cp, dp)
        m = self.N + (cp is not None)
        s.with_tangents(m, False)
        s.start()
        Y = np.empty((ns, self.N)) if ns > 0 else None
        status = s.integrate_sampled(t1, (t1 - t0) / ns, ns, Y) if ns > 0 else s.integrate_to(t1)
        y1 = Phi = dydp = None
        if status == OK:
            sg = np.ones(self.N) if signs is None else np.asarray(signs, dtype=float)
            y1 = sg * s.y[: self.N]
            V = s.y[self.N : self.N + self.N * m].reshape(self.N, m)
            Phi = sg[:, None] * V[:, : self.N]
            dydp = sg * V[:, self.N] if cp is not None else None
        return status, y1, Phi, s.t, s.nsteps, Y, dydp

    @_quiet
    def flow(self, c, y0, t0, t1, *, rtol, atol, max_norm=MAX_NORM, max_steps=MAX_STEPS):
        """As the compiled `flow`: (y(t1), Phi, status, t_stop, nsteps)."""
        status, y1, Phi, t_stop, nsteps, _, _ = self._tangent_flow(
            _vec(c, self.NC, "c"), _vec(y0, self.N, "y0"), t0, t1, rtol, atol, max_norm, max_steps, None
        )
        if status != OK:
            y1, Phi = np.full(self.N, np.nan), np.full((self.N, self.N), np.nan)
        return y1, Phi, status, t_stop, nsteps

    @_quiet
    def flow_p(self, c, cp, dp, y0, t0, t1, *, rtol, atol, max_norm=MAX_NORM, max_steps=MAX_STEPS):
        """As the compiled `flow_p`: (y(t1), Phi, dy(t1)/dp, status, t_stop, nsteps)."""
        if dp == 0.0:
            raise ValueError("`dp` must not be 0")
        if self.eq.SAMPLED:
            raise ValueError(
                "flow_p: a sampled system's derivative in a parameter needs its samples' too, not computed"
            )
        cp = _vec(cp, self.NC, "cp")
        status, y1, Phi, t_stop, nsteps, _, dydp = self._tangent_flow(
            _vec(c, self.NC, "c"), _vec(y0, self.N, "y0"), t0, t1, rtol, atol, max_norm, max_steps, None, 0, cp, dp
        )
        if status != OK:
            y1, Phi, dydp = np.full(self.N, np.nan), np.full((self.N, self.N), np.nan), np.full(self.N, np.nan)
        return y1, Phi, dydp, status, t_stop, nsteps

    # -- periodic orbits (orbits.pxi) --

    def _shoot(self, c, x, t0, duration, signs, rtol, atol, max_norm, max_steps, tol, max_iter, max_start, ns=0):
        """Damped Newton on P(x) - x (orbits.pxi's _shoot): (x, Phi, residual, iterations, status,
        t_stop, nsteps, samples of the last iterate's flow)."""
        flow = self._tangent_flow
        status, y, Phi, t_stop, nsteps, Ys, _ = flow(
            c, x, t0, t0 + duration, rtol, atol, max_norm, max_steps, signs, ns
        )
        res = [x, Phi, math.inf, 0, status, t_stop, nsteps, Ys]
        if status != OK:
            return res
        G = y - x
        r = _maxabs(G)
        if max_start > 0 and r > max_start * _scale(x):
            res[2] = r
            return res
        for it in range(max_iter):
            res[2], res[3] = r, it
            if r <= tol * _scale(x):
                return res
            dx = _solve(Phi - np.eye(self.N), -G)
            if dx is None:
                return res
            lam = min(1.0, _scale(x) / max(_maxabs(dx), 1e-300))
            rn = math.inf
            for _ in range(LINE_SEARCH_TRIES):
                xn = x + lam * dx
                code, yn, Pn, t_stop, steps, Yn, _ = flow(
                    c, xn, t0, t0 + duration, rtol, atol, max_norm, max_steps, signs, ns
                )
                res[5], nsteps = t_stop, nsteps + steps
                res[6] = nsteps
                rn = math.inf
                if code == OK:
                    G = yn - xn
                    rn = _maxabs(G)
                if rn < r:
                    break
                lam /= 2
            if not rn < r:
                res[3] = it + 1
                return res
            r, x, Phi, Ys = rn, xn, Pn, Yn
            res[0], res[1], res[7] = x, Phi, Ys
        res[2], res[3] = r, max_iter
        return res

    @_quiet
    def shoot(
        self,
        c,
        x0,
        t0,
        duration,
        signs,
        *,
        rtol,
        atol,
        tol,
        max_iter,
        max_start,
        max_norm=MAX_NORM,
        max_steps=MAX_STEPS,
    ):
        """As the compiled `shoot`: (x, DP or None, residual, iterations, status, t_stop, nsteps)."""
        signs = None if signs is None else _vec(signs, self.N, "signs")
        x, Phi, r, it, status, t_stop, nsteps, _ = self._shoot(
            _vec(c, self.NC, "c"),
            _vec(x0, self.N, "x0"),
            t0,
            duration,
            signs,
            rtol,
            atol,
            max_norm,
            max_steps,
            tol,
            max_iter,
            max_start,
        )
        return x.copy(), (Phi if status == OK else None), r, it, status, t_stop, nsteps

    def _symmetry(self, c, x, t0, half_duration, signs, rtol, atol, max_norm, max_steps, sym_tol):
        """(1 symmetric, 0 not, 2 the flow failed; DH; nsteps), as orbits.pxi's _symmetry."""
        status, y, DH, _, nsteps, _, _ = self._tangent_flow(
            c, x, t0, t0 + half_duration, rtol, atol, max_norm, max_steps, signs
        )
        if status != OK:
            return 2, np.full((self.N, self.N), np.nan), nsteps
        return int(float(np.max(np.abs(y - x))) <= sym_tol * _scale(x)), DH, nsteps

    @_quiet
    def symmetry(self, c, x0, t0, half_duration, signs, *, rtol, atol, sym_tol, max_norm=MAX_NORM, max_steps=MAX_STEPS):
        return self._symmetry(
            _vec(c, self.NC, "c"),
            _vec(x0, self.N, "x0"),
            t0,
            half_duration,
            _vec(signs, self.N, "signs"),
            rtol,
            atol,
            max_norm,
            max_steps,
            sym_tol,
        )

    def _dft(self, Y, m, nh, signs):
        """The harmonics 0..nh of m samples (with `signs`, the first m/2 and S times them), and max|x_i|."""
        if signs is not None:
            Y = np.concatenate([Y[: m // 2], Y[: m // 2] * signs])
        F = np.abs(np.fft.fft(Y[:m], axis=0)[: nh + 1]).T / m
        F[:, 1:] *= 2.0
        return F, np.max(np.abs(Y[:m]), axis=0)

    def _harmonics(self, c, x, t0, duration, m, nh, signs, rtol, atol, max_norm, max_steps):
        ns = m // 2 if signs is not None else m
        s = self._dp(c, x, t0, t0 + duration * ns / m, rtol, atol, 0.0, max_norm, max_steps)
        s.start()
        Y = np.empty((ns, self.N))
        status = s.integrate_sampled(t0 + duration * ns / m, duration / m, ns, Y)
        if status != OK:
            return np.full((self.N, nh + 1), np.nan), np.full(self.N, np.nan), status, s.nsteps
        return (*self._dft(Y, m, nh, signs), status, s.nsteps)

    @_quiet
    def harmonics(self, c, x0, t0, duration, m, nh, signs, *, rtol, atol, max_norm=MAX_NORM, max_steps=MAX_STEPS):
        """As the compiled `harmonics`: (F, max|x_i|, status, nsteps)."""
        if m < 2 or (signs is not None and m % 2):
            raise ValueError(f"harmonics need m >= 2 samples (even for a symmetric orbit), got {m}")
        signs = None if signs is None else _vec(signs, self.N, "signs")
        return self._harmonics(
            _vec(c, self.NC, "c"),
            _vec(x0, self.N, "x0"),
            t0,
            duration,
            m,
            min(nh, m // 2),
            signs,
            rtol,
            atol,
            max_norm,
            max_steps,
        )

    def mismatches(self, c, times, states, T, shift, signs):
        """As the compiled `mismatches`: how far the rhs is from the declared period and symmetry."""
        c, times = _vec(c, self.NC, "c"), np.asarray(times, dtype=np.float64)
        states = np.asarray(states, dtype=np.float64)
        if states.shape != (times.shape[0], self.N):
            raise ValueError(f"`states` must have shape ({times.shape[0]}, {self.N})")
        sg = None if signs is None else _vec(signs, self.N, "signs")
        out = np.zeros((times.shape[0], 2))
        for k, (t, y) in enumerate(zip(times, states)):
            f0 = self.rhs(t, y, c)
            ref = 1.0 + _maxabs(f0)
            out[k, 0] = np.max(np.abs(self.rhs(t + T, y, c) - f0)) / ref
            if sg is not None:
                out[k, 1] = np.max(np.abs(self.rhs(t + shift * T, sg * y, c) - sg * f0)) / ref
        return out

    # -- continuation along a line (continuation.pxi) --

    @_quiet
    def continue_line(
        self,
        C,
        pv,
        history,
        hp,
        *,
        t0,
        k,
        signs,
        half,
        rtol,
        atol,
        tol,
        max_iter,
        m,
        nh,
        sym_tol,
        max_norm=MAX_NORM,
        max_steps=MAX_STEPS,
    ):
        """As the compiled `continue_line` (continuation.pxi's _continue_line): a period-k orbit
        continued along the rows of C from the orbits in `history`."""
        N = self.N
        if half and signs is None:
            raise ValueError("the half-period map needs the symmetry's signs")
        if m < 2:
            raise ValueError(f"harmonics need m >= 2 samples, got {m}")
        nh = min(nh, m // 2)
        C = np.asarray(C, dtype=np.float64)
        if C.ndim != 2 or C.shape[1] != self.NC:
            raise ValueError(f"`C` must have shape (rows, {self.NC}), got {C.shape}")
        rows = C.shape[0]
        pv = _vec(pv, rows, "pv")
        if not 1 <= len(history) <= HISTORY or len(hp) != len(history):
            raise ValueError(f"`history` must hold 1 to {HISTORY} states, with as many parameter values")
        hist = [np.asarray(h, dtype=float).reshape(N) for h in history]
        hpar = [float(p) for p in hp]
        sg = None if signs is None else _vec(signs, N, "signs")
        out = {
            "state": np.full((rows, N), np.nan),
            "Phi": np.full((rows, N, N), np.nan),
            "DH": np.full((rows, N, N), np.nan),
            "residual": np.full(rows, np.nan),
            "iterations": np.zeros(rows, dtype=np.intc),
            "nsteps": np.zeros(rows, dtype="l"),
            "symmetric": np.zeros(rows, dtype=np.uint8),
            "harmonics": np.full((rows, N, nh + 1), np.nan),
            "amplitude": np.full((rows, N), np.nan),
            "n": rows,
            "failed": False,
        }
        ns = (m // 2 if m % 2 == 0 else 0) if half else m
        for j in range(rows):
            T = k * C[j, self.NC - 1]
            for attempt in range(2 if len(hist) > 1 else 1):  # the prediction, then the nearest orbit
                x = _predict(hist, hpar, pv[j]) if attempt == 0 else hist[0].copy()
                x, Phi, r, it, status, _, steps, Y = self._shoot(
                    C[j],
                    x,
                    t0,
                    T / 2 if half else T,
                    sg if half else None,
                    rtol,
                    atol,
                    max_norm,
                    max_steps,
                    tol,
                    max_iter,
                    0.0,
                    ns,
                )
                out["nsteps"][j] += steps
                if status == OK and r <= tol * _scale(x):
                    break
            out["residual"][j], out["iterations"][j], out["state"][j] = r, it, x
            if Phi is not None:
                out["Phi"][j] = Phi
            if status != OK or not r <= tol * _scale(x):
                out["n"], out["failed"] = j, True
                return out
            sym = int(half)
            if sg is not None and not half:
                sym, out["DH"][j], steps = self._symmetry(
                    C[j], x, t0, T / 2, sg, rtol, atol, max_norm, max_steps, sym_tol
                )
                out["nsteps"][j] += steps
            out["symmetric"][j] = sym
            if ns > 0:  # the harmonics from the samples of Newton's last flow
                F, A = self._dft(Y, m, nh, sg if half else None)
            else:
                F, A, _, steps = self._harmonics(C[j], x, t0, T, m, nh, None, rtol, atol, max_norm, max_steps)
                out["nsteps"][j] += steps
            out["harmonics"][j], out["amplitude"][j] = F, A
            if sym == 1 and not half:
                out["n"] = j + 1
                return out
            hist, hpar = [x, *hist][:HISTORY], [float(pv[j]), *hpar][:HISTORY]
        return out

    @_quiet
    def arclength_correct(
        self,
        c,
        ip,
        p_above,
        t0,
        k,
        z_pred,
        v,
        *,
        rtol,
        atol,
        tol,
        noise_share,
        max_iter,
        fd_step,
        segments,
        starts=None,
        samples=0,
        max_norm=MAX_NORM,
        max_steps=MAX_STEPS,
    ):
        """As the compiled `arclength_correct` (continuation.pxi's _arclength_correct and
        _segments_correct): (z, R, Phi, G_p, iterations, converged, status, nsteps, X, P, W, S)."""
        if self.eq.SAMPLED or not 0 <= ip < self.NP or segments < 1 or samples < 0:
            raise ValueError(
                f"arclength_correct: not for a sampled system (SAMPLED {self.eq.SAMPLED}); `ip` a parameter's slot, "
                f"0 to {self.NP - 1}, got {ip}; `segments` at least 1, got {segments}; `samples` >= 0, got {samples}"
            )
        n, s = self.N, segments
        c, z, zp, v = (
            _vec(c, self.NC, "c"),
            _vec(z_pred, n + 1, "z_pred"),
            _vec(z_pred, n + 1, "z_pred"),
            _vec(v, n + 1, "v"),
        )
        if starts is not None:
            starts = _vec(np.ravel(starts), s * n, "starts (segments x N)").reshape(s, n)
        X, Y, W = np.full((s, n), np.nan), np.zeros((s, n)), np.full((s, n), np.nan)
        P, S = np.full((s, n, n), np.nan), np.full((max(s * samples, 1), n), np.nan)
        R, Phi, w = np.full((s, n), np.nan), np.full((n, n), np.nan), np.full(n, np.nan)
        X[0] = z[:n]
        if starts is not None:
            X[1:] = starts[1:]
        last = step = math.inf
        status, nsteps, it, converged = OK, 0, 0, False
        for it in range(max_iter + 1):
            p = float(z[n])
            if not (math.isfinite(p) and p > p_above):
                break
            h = fd_step * max(1.0, abs(p))
            c[ip] = p
            c = self.derived_of(c[: self.NP])
            cp = c[: self.NP].copy()
            cp[ip] = p + h
            cp = self.derived_of(cp)
            T, Th = float(c[self.NC - 1]), float(cp[self.NC - 1])  # the period slot
            dt = k * T / s
            for i in range(s):
                ts = t0 + i * dt
                if it == 0 and i > 0 and starts is None:  # the first iterate's segments: one run from x
                    X[i] = Y[i - 1]
                status, y, Pi, _, steps, Ys, dydp = self._tangent_flow(
                    c, X[i], ts, ts + dt, rtol, atol, max_norm, max_steps, None, samples, cp, h
                )
                nsteps += steps
                if status != OK:
                    break
                Y[i], P[i], W[i] = y, Pi, dydp
                if Ys is not None:
                    S[i * samples : (i + 1) * samples] = Ys
                if Th != T:  # the span moves with p (continuation.pxi's terms, in its order)
                    W[i] = W[i] + self.rhs(ts + dt, Y[i], c) * (i + 1) * k * (Th - T) / (s * h)
                    if i > 0:
                        f = self.rhs(ts, X[i], c)
                        for r in range(n):
                            e = 0.0
                            for j in range(n):
                                e += P[i, r, j] * f[j]
                            W[i, r] = W[i, r] - e * i * k * (Th - T) / (s * h)
            if status != OK:
                break
            size, tl = 0.0, 1.0
            for i in range(s):
                R[i] = Y[i] - X[(i + 1) % s]
                size = max(size, _maxabs(R[i]))
                tl = max(tl, _scale(X[i]))
            tl = tol * tl
            if size <= tl or (step <= tl and size <= noise_share * tl):
                Phi, w = _condense(P, W)
                converged = True
                break
            if it == max_iter or (it >= 2 and size > last):
                break
            last = size
            d = 0.0
            for j in range(n + 1):
                d += v[j] * (z[j] - zp[j])
            ns = s * n
            M = np.zeros((ns + 1, ns + 1))
            for i in range(s):
                nx = ((i + 1) % s) * n
                for r in range(n):
                    q = i * n + r
                    M[q, i * n : i * n + n] = P[i, r]
                    M[q, nx + r] = M[q, nx + r] - 1.0
                    M[q, ns] = W[i, r]
            M[ns, :n] = v[:n]
            M[ns, ns] = v[n]
            dz = _solve(M, np.append(-R.ravel(), -d))
            if dz is None:
                break
            X = X + dz[:ns].reshape(s, n)
            z[n] = z[n] + dz[ns]
            step = _maxabs(dz) if np.all(np.isfinite(dz)) else math.inf
            z[:n] = X[0]
            if not np.all(np.isfinite(dz)):
                break
        return z, R, Phi, w, it, converged, status, nsteps, X, P, W, S if samples else None

    # -- the tangent space (tangent.pxi) --

    @_quiet
    def lyapunov(
        self,
        c,
        y0,
        *,
        t0,
        transient,
        t_end,
        m,
        rtol,
        atol,
        qr_interval,
        nblocks,
        max_norm,
        max_steps,
        record,
        stop_min,
        stop_k,
        stop_delta,
    ):
        """As the compiled `lyapunov` (tangent.pxi's _lyapunov): Benettin's method, raw."""
        N = self.N
        if not 1 <= m <= N:
            raise ValueError(f"the number of exponents must be between 1 and {N}, got {m}")
        c, y0 = _vec(c, self.NC, "c"), _vec(y0, N, "y0")
        s = self._dp(c, y0, t0, t_end, rtol, atol, 0.0, max_norm, max_steps)
        blocks, err_max, cum = np.zeros((nblocks, m)), np.zeros(self.NERR), np.zeros(m)
        rec_t: list[float] = []
        rec_sum: list[np.ndarray] = []
        n_qr = blocks_done = 0
        cl = list(map(float, c))

        def track():
            err = self._call(self.eq.errors, self.NERR, s.t, s.y[:N].tolist(), cl)
            np.maximum(err_max, np.abs(err), out=err_max)

        ta = t0 + transient
        status = OK
        if transient > 0:
            s.start()
            status = s.integrate_to(ta)
        if status == OK:
            s.with_tangents(m, m == N)
            if transient > 0:
                s.k1 = s.f(s.t, s.y)
            else:
                s.start()
            track()
            for b in range(nblocks):
                tb = t_end if b == nblocks - 1 else ta + (t_end - ta) * (b + 1) / nblocks
                last_qr = s.t
                while s.t < tb and status == OK:
                    status = s.step(tb)
                    if status != OK:
                        break
                    track()
                    V = s.y[N : N + N * m].reshape(N, m)
                    if s.t - last_qr >= qr_interval or s.t >= tb or _needs_qr(V):
                        status = _gram_schmidt(V, blocks[b])
                        if status != OK:
                            break
                        s.k1 = s.f(s.t, s.y)  # the tangent part of the FSAL derivative changed
                        last_qr = s.t
                        n_qr += 1
                        if len(rec_t) < record:
                            rec_t.append(s.t)
                            rec_sum.append(cum + blocks[b])
                if status != OK:
                    break
                cum += blocks[b]
                blocks_done = b + 1
                if 2 <= stop_min <= b + 1 < nblocks and _settled(
                    blocks[: b + 1, 0], (t_end - ta) / nblocks, stop_k, stop_delta
                ):
                    break
        return {
            "status": status,
            "t_stop": s.t,
            "block_sums": blocks,
            "err_max": err_max,
            "div_integral": float(s.y[-1]) if s.div else 0.0,
            "y_end": s.y[:N].copy(),
            "rec_t": np.array(rec_t),
            "rec_sum": np.array(rec_sum).reshape(len(rec_t), m),
            "nsteps": s.nsteps,
            "nrejected": s.nrejected,
            "nfev": s.nfev,
            "n_qr": n_qr,
            "blocks_done": blocks_done,
        }

    # -- fixed points (linalg.pxi) --

    @_quiet
    def newton(self, c, starts, tol, max_iter=60):
        """As the compiled `newton`: damped Newton on rhs(0, y) = 0 from each row of `starts`."""
        c = _vec(c, self.NC, "c")
        Y = np.array(starts, dtype=np.float64, ndmin=2)
        if Y.ndim != 2 or Y.shape[1] != self.N:
            raise ValueError(f"`starts` must have shape (k, {self.N}), got {Y.shape}")
        res, ok = np.full(Y.shape[0], np.nan), np.zeros(Y.shape[0], dtype=bool)
        for k in range(Y.shape[0]):
            y = Y[k]
            f = self.rhs(0.0, y, c)
            r = _maxabs(f)
            for _ in range(max_iter):
                if not math.isfinite(r) or r < tol:
                    break
                step = _solve(self.jacobian(0.0, y, c), -f)
                if step is None:
                    break
                lam, rn = 1.0, math.inf
                while lam > 1e-4:
                    yn = y + lam * step
                    fn = self.rhs(0.0, yn, c)
                    rn = _maxabs(fn)
                    if rn < r:
                        break
                    lam /= 2
                if not rn < r:
                    break
                r, y, f = rn, yn, fn
            Y[k], res[k], ok[k] = y, r, r < tol
        return Y, res, ok


def _condense(P, W):
    """continuation.pxi's _condense: the whole span's Phi = P_{s-1} ... P_0 and G_p from the segments'."""
    Phi, w = P[0].copy(), W[0].copy()
    n = len(w)
    for i in range(1, len(P)):
        acc, accw = np.zeros((n, n)), np.zeros(n)
        for r in range(n):
            for j in range(n):
                e = 0.0
                for q in range(n):
                    e += P[i, r, q] * Phi[q, j]
                acc[r, j] = e
            e = 0.0
            for q in range(n):
                e += P[i, r, q] * w[q]
            accw[r] = e + W[i, r]
        Phi, w = acc, accw
    return Phi, w


def _predict(hist, hp, p):
    """The state at parameter p from the Lagrange polynomial through the last orbits (continuation.pxi)."""
    x = np.zeros_like(hist[0])
    for a, ha in enumerate(hist):
        w = 1.0
        for b in range(len(hist)):
            if b != a:
                w *= (p - hp[b]) / (hp[a] - hp[b])
        x += w * ha
    return x


def _gram_schmidt(V, logs) -> int:
    """Modified Gram-Schmidt on V's columns in place, log |R_kk| added to logs (tangent.pxi)."""
    for k in range(V.shape[1]):
        for p in range(k):
            V[:, k] -= np.sum(V[:, p] * V[:, k]) * V[:, p]
        nrm = math.sqrt(float(np.sum(V[:, k] * V[:, k])))
        if not (nrm > 0.0 and math.isfinite(nrm)):
            return ST["TANGENT_COLLAPSE"]
        logs[k] += math.log(nrm)
        V[:, k] /= nrm
    return OK


def _needs_qr(V) -> bool:
    """Whether the tangent vectors need re-orthonormalising (tangent.pxi's _needs_qr)."""
    b2 = QR_BOUND * QR_BOUND
    G = np.add.reduce(V[:, :, None] * V[:, None, :], axis=0)  # V^T V summed in the engine's order
    d = G.diagonal()
    if (d > b2).any() or (d * b2 < 1.0).any():
        return True
    m = V.shape[1]
    L = np.zeros((m, m))
    for k in range(m):
        acc = G[k, k] - L[k, :k] @ L[k, :k]
        if acc * b2 < G[k, k]:
            return True
        L[k, k] = math.sqrt(acc)
        for p in range(k + 1, m):
            L[p, k] = (G[k, p] - L[p, :k] @ L[k, :k]) / L[k, k]
    return False


def _settled(largest, length, k, delta) -> bool:
    """tangent.pxi's sequential stopping rule on the largest exponent's block sums."""
    means = largest / length
    nb = means.size
    mean = float(np.mean(means))
    se = math.sqrt(float(np.sum((means - mean) ** 2)) / (nb - 1) / nb)
    last = means[-1]
    return (mean - k * se > delta and last > 0) or (mean + k * se < -delta and last < 0)
