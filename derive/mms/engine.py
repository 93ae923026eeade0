"""The method of multiple scales, order by order (paper sec. 3, eq. 12-25).

q = sum_k eps^(k+1) q_k(T0, T1, ...) (eq. 12), d/dtau = D0 + eps D1 + ... (eq. 13). At order eps
the linear conservative problem gives the natural frequencies, the mode shapes and the forced
response (eq. 16-17); at each higher order the terms at exp(i omega_k T0), including the ones
made near-resonant by the declared resonance conditions, are secular and are removed by the
solvability condition (projection on the left eigenvector of mode k), which fixes D_p A_k. The
rest gives the particular solution carried to the next order. After the last order the
amplitude equations are reconstituted (eps = 1): A_k' = sum_p D_p A_k.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
import symengine as se
import sympy as sp

from ..realroot import RealRoot
from .expand import Term, expand_problem
from .harmonic import (
    J,
    Series,
    SlowCalculus,
    by_monomial,
    conjugate,
    real_imag,
    reduce_j,
    reset_symbols,
    split_j,
    to_engine,
    to_sympy,
)
from .problem import FORCING, MMSError, MMSProblem, omega


@dataclass
class OrderRecord:
    """What one order of the expansion found, for the derivation document."""

    order: int
    rhs: list  # per equation: {nu: coefficient} of L q_{order-1} = rhs
    secular: dict  # mode k -> per equation: coefficient of exp(i omega_k T0), detuning included
    solvability: dict  # mode k -> expression = 0
    solution: dict  # mode k -> D_{order-1} A_k
    # mode k -> {harmonic: its term in D_{order-1} A_k had it counted}: resonant only under the combined
    # resonance conditions, left in the particular solution (combine_resonances=False, the paper's choice)
    left_out: dict = field(default_factory=dict)


@dataclass
class MMSResult:
    problem: MMSProblem
    intermediates: list  # (symbol, expression) in evaluation order: omega, mode shapes, forced response
    amplitudes: tuple  # A_k
    conjugates: tuple  # Ab_k
    detunings: list  # (X_j, Xb_j, frequency of X_j in tau)
    amplitude_equations: tuple  # A_k' (reconstituted)
    records: list = field(default_factory=list)
    linear: dict = field(default_factory=dict)  # M0, K0 and the forcing vectors at order 1
    warnings: list = field(default_factory=list)


def _linear_part(terms, problem):
    """M0, C0, K0 from the order-1 terms of degree one; forcing vectors by harmonic."""
    n = len(problem.coordinates)
    M0, C0, K0 = (sp.zeros(n, n) for _ in range(3))
    forcing = {}
    for i, eq in enumerate(terms):
        for t in eq:
            if t.order != 1:
                continue
            deg = sum(t.powers)
            if deg == 0:
                forcing.setdefault(t.m, sp.zeros(n, 1))[i] += t.coefficient
                continue
            j = t.powers.index(1)
            if t.m != 0:
                raise MMSError(
                    f"equation {i + 1}: a time-varying linear term ({problem.states[j]} at harmonic {t.m}) "
                    "is ordered at eps^1; parametric excitation must be ordered at a higher order"
                )
            (K0, C0, M0)[j // n][i, j % n] += t.coefficient
    if C0 != sp.zeros(n, n):
        raise MMSError(
            f"velocity terms {list(C0)} are ordered at eps^1: the first order must be undamped; "
            "order the damping at eps^2 (eq. 15)"
        )
    if M0.det() == 0:
        raise MMSError("the inertia matrix at the origin is singular")
    return M0, K0, forcing


PROBES = 3  # numeric points at which a row choice is checked


def _regular(matrix) -> bool:
    """A numeric square matrix far from singular: |det| against Hadamard's bound."""
    m = np.array(matrix.tolist(), dtype=float)
    bound = np.prod(np.linalg.norm(m, axis=1))
    return bool(bound > 0 and abs(np.linalg.det(m)) > 1e-8 * bound)


FAR_FROM_RESONANCE = 0.25  # a declared relation off by more than this share of its largest term
NEAR_RESONANCE = 0.05  # an undeclared relation within this share of its largest term


class _Engine:
    def __init__(self, problem: MMSProblem):
        reset_symbols()
        self.p = problem
        self.n = len(problem.coordinates)
        self.K = problem.order
        self.terms, dropped = expand_problem(problem)
        self.M0, self.K0, self.forcing = _linear_part(self.terms, problem)
        self.omegas = [omega(k + 1) for k in range(self.n)]
        self.freqs = [*self.omegas, problem.forcing_frequency]
        self.A = tuple(sp.Symbol(f"A{k + 1}") for k in range(self.n))
        self.Ab = tuple(sp.Symbol(f"Ab{k + 1}") for k in range(self.n))
        self.intermediates = []
        self.conj = {}  # symbol -> conjugate symbol, both ways
        self.rvecs = [self.relation_vector(r.relation) for r in problem.resonances]
        self.warnings = list(dropped)
        self._pivots = {}  # pivot by matrix
        for a, b in zip(self.A, self.Ab):
            self.conj[a], self.conj[b] = b, a

    # ---------------------------------------------------------------- helpers
    def define(self, name, expr, **assumptions):
        sym = sp.Symbol(name, **(assumptions or {"real": True}))
        self.intermediates.append((sym, expr))
        return sym

    @staticmethod
    def divide(num, den):
        """num / den (symengine) with a real denominator, so the result stays polynomial in J."""
        re, im = split_j(den)
        if re == 0:
            return reduce_j(-J * num) / im
        if im == 0:
            return num / re
        return se.expand(num * (re - J * im)) / se.expand(re**2 + im**2)

    def unit(self, k):
        return tuple(1 if i == k else 0 for i in range(self.n + 1))

    def relation_vector(self, rel):
        expr = sp.expand(rel.lhs - rel.rhs)
        syms = [*self.omegas, FORCING]
        vec = []
        for s in syms:
            c = expr.coeff(s)
            if not c.is_Integer:
                raise MMSError(f"resonance condition {rel}: the coefficient of {s} must be an integer, got {c}")
            vec.append(int(c))
        if sp.expand(expr - sum(c * s for c, s in zip(vec, syms))) != 0:
            raise MMSError(f"resonance condition {rel} must be an integer combination of {', '.join(map(str, syms))}")
        return tuple(vec)

    def probe_points(self):
        """Seeded numeric points near the parameters' defaults (each moved by up to 2%, a zero one
        off zero) with the derived quantities and the natural frequencies: where a choice of rows
        is checked at the roots omega_k (no closed form for N > 2). Close to the defaults, so that
        nearly equal frequencies keep their order; points where a frequency is not real are left
        out."""
        rng = np.random.default_rng(0)
        points = []
        for _ in range(PROBES):
            point = {}
            for par in self.p.parameters:
                d = par.default * rng.uniform(0.98, 1.02) if par.default else rng.uniform(0.05, 0.2)
                d = max(d, par.greater_than + 0.1) if par.greater_than is not None else d
                point[par.symbol] = sp.Float(d)
            point = self.evaluate_at(point)
            if all(v.is_finite and v.is_real for v in point.values()):
                points.append(point)
        return points

    def pivot(self, D, k):
        """(p, rows): the coordinate p a mode is normalised on (its component 1) and the rows of the
        singular D = K0 - omega_k^2 M0 kept to solve for the others: all rows but one, with the
        kept rows' columns other than p invertible at the root. Checked at the probe points
        (symbolically alone where there are none), since a choice can be singular at omega_k for
        every parameter value. Preferred: p = 1, the paper's (1, c2k), and the last row dropped; a
        mode that leaves the first coordinate at rest is normalised on the next one it moves."""
        n = D.shape[0]
        key = sp.srepr(D)
        if key not in self._pivots:
            for p, drop in itertools.product(range(n), reversed(range(n))):
                rows = [i for i in range(n) if i != drop]
                minor = D.extract(rows, [j for j in range(n) if j != p])
                if sp.expand(minor.det()) != 0 and all(_regular(minor.xreplace(pt).evalf()) for pt in self.probes):
                    self._pivots[key] = (p, rows)
                    break
            else:
                raise MMSError(
                    f"omega{k + 1} is a multiple root of det(K0 - omega^2 M0) = 0 (K0 - omega{k + 1}^2 "
                    f"M0 = {D.tolist()} has rank below {n - 1} at the root): its modes are not "
                    "separable. The engine needs distinct natural frequencies; near a double one the "
                    "modes are in 1:1 internal resonance (declare it, Eq(omega(k), omega(l)), on a "
                    "system whose frequencies differ)"
                )
        return self._pivots[key]

    def solve_kept(self, D, k, rhs, convert=lambda x: x):
        """Q with Q_p = 0 and the kept rows of D Q = rhs (Cramer's rule), as (the other coordinates,
        their numerators, the denominator); `convert` maps the sympy cofactors to the type of rhs."""
        p, rows = self.pivot(D, k)
        cols = [j for j in range(self.n) if j != p]
        minor = D.extract(rows, cols)
        if self.n == 2:  # a 1 x 1 minor: no cofactor, so the 2R expressions keep the paper's -D_i0 / D_i1 form
            return cols, [rhs[rows[0]]], minor[0, 0]
        adj = minor.adjugate().applyfunc(sp.expand)
        num = [
            sum((convert(adj[j, i]) * rhs[r] for i, r in enumerate(rows)), convert(sp.Integer(0)))
            for j in range(self.n - 1)
        ]
        return cols, [x.expand() for x in num], sp.expand(minor.det())

    def null_vector(self, D, letter, k):
        """The mode shape with D v = 0 and component 1 on its pivot coordinate (eq. 16's (1, c21),
        (1, c22)); the other components named <letter><coordinate><mode>."""
        if self.n == 1:
            return sp.Matrix([1])
        p, _ = self.pivot(D, k)
        cols, num, den = self.solve_kept(D, k, list(-D[:, p]))
        v = [sp.Integer(1)] * self.n
        for j, x in zip(cols, num):
            v[j] = self.define(f"{letter}{j + 1}{k + 1}", x / den)
        return sp.Matrix(v)

    # ---------------------------------------------------------------- order 1
    def first_order(self):
        """Natural frequencies, mode shapes (right and left) and the forced response."""
        M0, K0, n = self.M0, self.K0, self.n
        w = sp.Symbol("w")
        if n == 1:
            self.define("omega1", sp.sqrt(K0[0, 0] / M0[0, 0]), positive=True)
        elif n == 2:  # closed form, named as in the appendix
            char = sp.Poly(sp.expand((K0 - w * M0).det()), w)
            a, b, c = (char.coeff_monomial(w**k) for k in (2, 1, 0))
            Lq3 = self.define("Lq3", a)
            Lq2 = self.define("Lq2", -b)
            Lq1 = self.define("Lq1", sp.expand(b**2 - 4 * a * c))
            self.define("omega1", sp.sqrt((Lq2 + sp.sqrt(Lq1)) / (2 * Lq3)), positive=True)
            self.define("omega2", sp.sqrt((Lq2 - sp.sqrt(Lq1)) / (2 * Lq3)), positive=True)
        else:  # no usable closed form: omega_k^2 is the k-th largest root, found by the kernels
            char = sp.Poly(sp.expand((K0 - w * M0).det()), w)
            chi = [self.define(f"Lc{j}", char.coeff_monomial(w**j)) for j in range(n + 1)]
            for k in range(n):
                self.define(f"omega{k + 1}", sp.sqrt(RealRoot(k + 1, *chi)), positive=True)
        self.probes = self.probe_points()
        self.phi, self.psi = [], []
        symmetric = sp.simplify(M0 - M0.T) == sp.zeros(n, n) and sp.simplify(K0 - K0.T) == sp.zeros(n, n)
        for k, om in enumerate(self.omegas):
            D = K0 - om**2 * M0
            self.phi.append(self.null_vector(D, "c", k))
            self.psi.append(self.phi[-1] if symmetric else self.null_vector(D.T, "d", k))
        # forced response at each harmonic m of the order-1 forcing (L q0 = -forcing)
        self.forced = {}
        for m, vec in sorted(self.forcing.items()):
            if m <= 0:
                continue
            self._check_not_resonant_at_first_order(m)
            D = K0 - (m * self.p.forcing_frequency) ** 2 * M0
            Ef = self.define("E_f" if m == 1 else f"E_f{m}", sp.expand(D.det()))
            rhs = -vec
            factor = None
            if m == 1 and self.p.forcing_factor is not None:
                expr = self.p.forcing_factor
                ratio = (rhs / expr.xreplace(dict(self.p.derived))).applyfunc(sp.simplify)
                if any(r.has(sp.I) for r in ratio):
                    raise MMSError(f"the order-1 forcing {list(rhs)} is not a real vector times {expr}")
                rhs, factor = ratio, expr  # q0 carries the factor in its real symbols (E1, E2)
            adj = D.adjugate()
            sol = adj * rhs
            suffix = "" if m == 1 else f"_{m}"
            if factor is not None or all(not s.has(sp.I) for s in sol):
                F = sp.Matrix([self.define(f"F{j + 1}{suffix}", sp.expand(sol[j]) / Ef) for j in range(n)])
                Fc = F
            else:
                re_im = [real_imag(s) for s in sol]
                Fr = [self.define(f"F{j + 1}{suffix}r", re / Ef) for j, (re, _) in enumerate(re_im)]
                Fi = [self.define(f"F{j + 1}{suffix}i", im / Ef) for j, (_, im) in enumerate(re_im)]
                F = sp.Matrix([r + sp.I * i for r, i in zip(Fr, Fi)])
                Fc = sp.Matrix([r - sp.I * i for r, i in zip(Fr, Fi)])
            if factor is not None:
                F, Fc = F * factor, Fc * factor.xreplace({sp.I: -sp.I})
            self.forced[m], self.forced[-m] = F, Fc

    def _check_not_resonant_at_first_order(self, m):
        nu = tuple(0 for _ in range(self.n)) + (m,)
        for k in range(self.n):
            c = self.lattice(nu, k, combine=True)
            if c is None or not any(c):
                continue
            if not self.p.combine_resonances:
                self.warnings.append(
                    f"the resonance conditions together imply {m}*Omega_f = omega{k + 1} (primary resonance of "
                    f"mode {k + 1}) under forcing ordered at eps^1: the first-order response is singular there. "
                    "Kept, because this problem does not combine its resonance conditions (the paper's choice)."
                )
            else:
                raise MMSError(
                    f"the resonance conditions imply {m}*Omega_f = omega{k + 1} (primary resonance of mode {k + 1}) "
                    "while the forcing is ordered at eps^1 (hard excitation): the first-order response "
                    "(F, E_f -> 0) is singular. Order the forcing softer, or drop a condition "
                    "(the paper's choice is available with combine_resonances=False)"
                )

    # ---------------------------------------------------------------- resonances
    def setup_resonances(self):
        self.X, self.Xb, self.detunings = [], [], []
        sigma_defs = {}
        for j, (r, vec) in enumerate(zip(self.p.resonances, self.rvecs)):
            p = r.order
            X, Xb = sp.Symbol(f"X{j + 1}"), sp.Symbol(f"Xb{j + 1}")
            self.conj[X], self.conj[Xb] = Xb, X
            rate = r.scale * r.detuning
            self.calc.set_rule(X, p, sp.I * rate * X)
            self.calc.set_rule(Xb, p, -sp.I * rate * Xb)
            if r.detuning not in sigma_defs:  # a shared detuning is defined by its first relation
                freq = sum((c * f for c, f in zip(vec, self.freqs)), sp.Integer(0))
                sigma_defs[r.detuning] = freq / r.scale
                self.intermediates.append((r.detuning, freq / r.scale))
            self.X.append(X)
            self.Xb.append(Xb)
            self.detunings.append((X, Xb, rate))

    def evaluate_at(self, point: dict) -> dict:
        """`point` (parameter -> number) with every derived quantity defined so far, in order."""
        point = dict(point)
        for sym, expr in (*self.p.derived, *self.intermediates):
            point[sym] = sp.sympify(expr).xreplace(point).evalf()
        return point

    def at_defaults(self) -> dict | None:
        """The natural frequencies, the forcing's and the detunings at the parameters' defaults, or
        None where one is not a real number there."""
        point = self.evaluate_at({par.symbol: sp.Float(par.default) for par in self.p.parameters})
        want = [*self.omegas, *(r.detuning for r in self.p.resonances)]
        values = {s: point.get(s) for s in want}
        values[FORCING] = sp.sympify(self.p.forcing_frequency).xreplace(point).evalf()
        if not all(v is not None and v.is_number and v.is_real and v.is_finite for v in values.values()):
            return None
        return {s: float(v) for s, v in values.items()}

    def check_frequencies(self):
        """A warning, with the numbers at the parameters' defaults, for a declared resonance that is
        far from holding: a detuning of order one (modes numbered the wrong way round gave
        sigma = -8). Keeps the frequencies for `near_resonant`."""
        v = self.at_defaults()
        self.numeric_freqs = None if v is None else [v[w] for w in self.omegas] + [v[FORCING]]
        if v is None:
            return
        f = self.numeric_freqs
        for r, vec in zip(self.p.resonances, self.rvecs):
            size = max(abs(c * x) for c, x in zip(vec, f))
            miss = sum(c * x for c, x in zip(vec, f))
            if size > 0 and abs(miss) > FAR_FROM_RESONANCE * size:
                self.warnings.append(
                    f"the declared resonance {r.relation} is far from holding at the parameters' defaults: "
                    f"{self.relation_text(vec)} = {miss:.4g} against terms of {size:.4g} ({r.detuning} = "
                    f"{v[r.detuning]:.4g}, a detuning of order one where the expansion assumes a small one). "
                    "Modes are numbered by decreasing natural frequency (omega1 the largest): check the "
                    "numbering and the relation"
                )

    def relation_text(self, vec) -> str:
        return sp.sstr(sum((c * s for c, s in zip(vec, [*self.omegas, FORCING])), sp.Integer(0)))

    def near_resonant(self, nu) -> list[int]:
        """The modes whose frequency the non-secular harmonic nu comes within NEAR_RESONANCE of at the
        defaults (a small divisor that no declared resonance accounts for)."""
        if self.numeric_freqs is None:
            return []
        f = self.numeric_freqs
        x = sum(c * w for c, w in zip(nu, f))
        return [k for k in range(self.n) if abs(x - f[k]) <= NEAR_RESONANCE * f[k]]

    def lattice(self, nu, k, combine=None):
        """c with nu = e_k + sum_j c_j r_j (c = 0: exactly secular), or None."""
        combine = self.p.combine_resonances if combine is None else combine
        target = tuple(a - b for a, b in zip(nu, self.unit(k)))
        if not any(target):
            return (0,) * len(self.rvecs)
        J = len(self.rvecs)
        if J == 0:
            return None
        rng = range(-self.K, self.K + 1)
        for c in itertools.product(rng, repeat=J):
            if not combine and sum(1 for x in c if x) != 1:
                continue
            if tuple(sum(cj * r[i] for cj, r in zip(c, self.rvecs)) for i in range(self.n + 1)) == target:
                return c
        return None

    def detuning_factor(self, c):
        out = sp.Integer(1)
        for cj, X, Xb in zip(c, self.X, self.Xb):
            out *= X**cj if cj >= 0 else Xb ** (-cj)
        return out

    # ---------------------------------------------------------------- higher orders
    def q0(self):
        qs = []
        for j in range(self.n):
            terms = {}
            for k in range(self.n):
                terms[(1, self.unit(k))] = self.phi[k][j] * self.A[k]
                terms[(1, tuple(-x for x in self.unit(k)))] = self.phi[k][j] * self.Ab[k]
            for m, F in self.forced.items():
                terms[(1, (0,) * self.n + (m,))] = F[j]
            qs.append(Series.from_sympy(terms, self.K))
        return qs

    def evaluate(self, qs, order, solved):
        """The eps^order part of every equation with q = qs (lower orders only), solved D_p A substituted."""
        qs = [Series(q.terms, order) for q in qs]
        dqs = [q.d_dtau(self.calc) for q in qs]
        ddqs = [d.d_dtau(self.calc) for d in dqs]
        states = [*qs, *dqs, *ddqs]
        powers = {}

        def power(i, p):
            if (i, p) not in powers:
                powers[(i, p)] = states[i] if p == 1 else power(i, p - 1) * states[i]
            return powers[(i, p)]

        out = []
        for eq in self.terms:
            total = {}
            for t in eq:
                if t.order > order:
                    continue
                # the states carry their own eps; the rest of the term's order is the coefficient's
                s = Series.constant(t.coefficient, order, t.order - sum(t.powers), (0,) * self.n + (t.m,))
                for i, p in enumerate(t.powers):
                    if p:
                        s = s * power(i, p)
                for nu, c in s.at_order(order).items():
                    total[nu] = total.get(nu, se.Integer(0)) + c
            eq_out = {}
            for nu, c in total.items():
                c = se.expand(c.subs(solved) if solved else c)
                if c != 0:
                    eq_out[nu] = c
            out.append(eq_out)
        return out

    def engine_conj(self):
        return {to_engine(a): to_engine(b) for a, b in self.conj.items()}

    def solve(self) -> MMSResult:
        self.first_order()
        self.calc = SlowCalculus(self.freqs, self.K)
        dA = {}  # (k, p) -> unknown symbols (D_p A_k, D_p Ab_k)
        for k in range(self.n):
            for p in range(1, self.K):
                u, ub = sp.Symbol(f"D{p}A{k + 1}"), sp.Symbol(f"D{p}Ab{k + 1}")
                dA[(k, p)] = (u, ub)
                self.conj[u], self.conj[ub] = ub, u
                self.calc.set_rule(self.A[k], p, u)
                self.calc.set_rule(self.Ab[k], p, ub)
        self.setup_resonances()
        self.check_frequencies()
        psi = [[to_engine(v) for v in self.psi[k]] for k in range(self.n)]
        qs = self.q0()
        solved = {}  # symengine: D_p A_k -> its solution
        records = []
        near = set()  # (harmonic, mode): near-resonant, but secular under no declared condition
        for order in range(2, self.K + 1):
            R = self.evaluate(qs, order, solved)
            p = order - 1
            secular = {k: [se.Integer(0)] * self.n for k in range(self.n)}
            rest = [dict() for _ in range(self.n)]
            combined = {k: {} for k in range(self.n)}  # k -> {nu: [coefficient per equation]}
            shared = set()
            for i, eq in enumerate(R):
                for nu, c in eq.items():
                    hit = [(k, self.lattice(nu, k)) for k in range(self.n)]
                    hit = [(k, cvec) for k, cvec in hit if cvec is not None]
                    for k, cvec in hit:  # in an internal resonance a harmonic is secular for several modes
                        secular[k][i] += c * to_engine(self.detuning_factor(cvec))
                    if len(hit) > 1:
                        shared.add(nu)
                    if not hit and not any(self.lattice(tuple(-x for x in nu), k) is not None for k in range(self.n)):
                        rest[i][nu] = c
                        for k in range(self.n) if not self.p.combine_resonances else ():
                            if self.lattice(nu, k, combine=True) is not None:
                                combined[k].setdefault(nu, [se.Integer(0)] * self.n)[i] += c
                        near.update((nu, k) for k in self.near_resonant(nu) if nu not in combined[k])
            swap = self.engine_conj()
            solvability, solution, left_out = {}, {}, {}
            for k in range(self.n):
                u, ub = (to_engine(x) for x in dA[(k, p)])
                cond = se.expand(sum((psi[k][i] * secular[k][i] for i in range(self.n)), se.Integer(0)))
                # another mode's D_p A_l enters as 2 i omega_l M0 phi_l, and psi_k M0 phi_l = 0 for distinct
                # frequencies (biorthogonality); exact, but not visible in the named mode shapes
                others_now = {to_engine(x): 0 for l in range(self.n) if l != k for x in dA[(l, p)]}
                cond = se.expand(cond.subs(others_now)) if others_now else cond
                a = cond.coeff(u)
                if a == 0:
                    raise MMSError(
                        f"order {order}: the solvability condition of mode {k + 1} does not contain D{p}A{k + 1}"
                    )
                others = se.expand(cond - a * u)
                if others.has(u):
                    raise MMSError(f"order {order}: D{p}A{k + 1} enters the solvability condition non-linearly")
                sol = self.divide(-others, a)
                if order < self.K:  # carried into the next orders: name its coefficients (S<order>_<n>)
                    sol = self.named_by_monomial(sol, self.namer(order), f"S{k + 1}_")
                solvability[k], solution[k] = cond, sol
                left_out[k] = {
                    nu: self.divide(-se.expand(sum((psi[k][i] * cs[i] for i in range(self.n)), se.Integer(0))), a)
                    for nu, cs in combined[k].items()
                }
                solved[u], solved[ub] = sol, conjugate(sol, swap)
                self.calc.rules[to_engine(self.A[k])][p] = sol
                self.calc.rules[to_engine(self.Ab[k])][p] = solved[ub]
            records.append(OrderRecord(order, R, secular, solvability, solution, left_out))
            if order < self.K:
                qs = self.add_particular(qs, rest, order)
                qs = self.add_resonant_remainder(qs, secular, solved, order, shared)
        relations = {}  # one warning per near relation (nu - e_k, up to sign) with the harmonics it affects
        for nu, k in sorted(near):
            rel = tuple(a - b for a, b in zip(nu, self.unit(k)))
            rel = max(rel, tuple(-a for a in rel))
            relations.setdefault(rel, []).append((nu, k))
        for rel, hits in relations.items():
            f = self.numeric_freqs
            size = max(abs(c * x) for c, x in zip(rel, f))
            self.warnings.append(
                f"a near resonance no declared condition covers: {self.relation_text(rel)} = "
                f"{sum(c * x for c, x in zip(rel, f)):.3g} at the parameters' defaults "
                f"({', '.join(f'{w} = {x:.4g}' for w, x in zip([*self.omegas, 'Omega_f'], f))}), "
                f"{abs(sum(c * x for c, x in zip(rel, f))) / size:.1%} of its largest term. The expansion keeps "
                + ", ".join(f"the harmonic {self.relation_text(nu)} (near omega{k + 1})" for nu, k in hits)
                + " in the particular solution with a small divisor; declare the resonance if it is meant"
            )
        eqs = tuple(
            to_sympy(se.expand(sum((solved[to_engine(dA[(k, p)][0])] for p in range(1, self.K)), se.Integer(0))))
            for k in range(self.n)
        )
        return MMSResult(
            self.p,
            self.intermediates,
            self.A,
            self.Ab,
            self.detunings,
            eqs,
            records,
            {"M0": self.M0, "K0": self.K0, "forcing": self.forcing},
            self.warnings,
        )

    def namer(self, order):
        """name(prefix, re, im, scale): a new intermediate <prefix><order>_<n>r + J <...>i, as symengine."""
        count = {}

        def name(prefix, re, im, scale=1):
            count[prefix] = count.get(prefix, 0) + 1
            tag = f"{prefix}{order}_{count[prefix]}"
            out = se.Integer(0)
            if re != 0:
                out += to_engine(self.define(tag + "r", to_sympy(re) / scale))
            if im != 0:
                out += J * to_engine(self.define(tag + "i", to_sympy(im) / scale))
            return out

        return name

    def named_by_monomial(self, expr, name, prefix):
        """expr (symengine) with each constant coefficient of its amplitude monomials named."""
        gens = [to_engine(g) for g in (*self.A, *self.Ab, *self.X, *self.Xb)]
        out = se.Integer(0)
        for monom, c in sorted(by_monomial(expr, gens).items()):
            mono = se.Integer(1)
            for g, e in zip(gens, monom):
                mono *= g**e
            out += name(prefix, *split_j(c)) * mono
        return out

    def add_resonant_remainder(self, qs, secular, solved, order, shared=()):
        """The part of q_{order-1} at exp(i omega_k T0) left after the solvability condition.

        (K0 - omega_k^2 M0) Q = r with psi_k . r = 0 is solvable but singular; Q is fixed by
        Q_p = 0 on the mode's pivot coordinate (Q_1 = 0 for the robot: the amplitude of mode k is
        carried by A_k alone). One degree of freedom has no remainder. A harmonic secular for
        several modes (an internal resonance) would be counted once per mode: refused if its
        remainder is not zero.
        """
        if self.n == 1:
            return qs
        new = [dict(q.terms) for q in qs]
        name = self.namer(order)
        swap = self.engine_conj()
        for k in range(self.n):
            r = [se.expand(secular[k][i].subs(solved)) for i in range(self.n)]
            if all(x == 0 for x in r):
                continue
            if shared:
                raise MMSError(
                    f"order {order}: the harmonics {sorted(shared)} are secular for several modes (an "
                    f"internal resonance) and leave a remainder for mode {k + 1}; carrying it to order "
                    f"{order + 1} is not derived yet"
                )
            D = self.K0 - self.omegas[k] ** 2 * self.M0
            cols, num, den = self.solve_kept(D, k, r, to_engine)
            for j, x in zip(cols, num):
                value = self.named_by_monomial(se.expand(x) / to_engine(den), name, f"H{k + 1}_")
                if value == 0:
                    continue
                for key, v in (
                    ((order, self.unit(k)), value),
                    ((order, tuple(-u for u in self.unit(k))), conjugate(value, swap)),
                ):
                    new[j][key] = new[j].get(key, se.Integer(0)) + v
        return [Series(t, self.K) for t in new]

    def add_particular(self, qs, rest, order):
        """q_{order-1} from the non-secular harmonics: (K0 - (nu.f)^2 M0) Q = -R.

        The constant coefficients of R (per amplitude monomial, real and imaginary parts) are
        named R<order>_<n>, those of Q G<order>_<n>: the next order then works with symbols,
        and the kernels evaluate each once, instead of one expanded fraction per term.
        """
        harmonics = sorted({nu for eq in rest for nu in eq})
        new = [dict(q.terms) for q in qs]
        gens = [to_engine(g) for g in (*self.A, *self.Ab, *self.X, *self.Xb)]
        name = self.namer(order)
        for nu in harmonics:
            w = self.calc.omega(nu)
            D = self.K0 - w**2 * self.M0
            det = sp.expand(D.det())
            if det == 0:
                raise MMSError(
                    f"order {order}: the harmonic {nu} is resonant but not declared; add a resonance condition"
                )
            adj = D.adjugate().applyfunc(to_engine)
            # -R per equation, by amplitude monomial, with named coefficients
            r = [
                {
                    m: name("R", *split_j(-c))
                    for m, c in sorted(by_monomial(rest[i].get(nu, se.Integer(0)), gens).items())
                    if c != 0
                }
                for i in range(self.n)
            ]
            for j in range(self.n):
                value = se.Integer(0)
                for monom in sorted(set().union(*r)):
                    num = reduce_j(
                        sum((adj[j, i] * r[i].get(monom, se.Integer(0)) for i in range(self.n)), se.Integer(0))
                    )
                    if num == 0:
                        continue
                    mono = se.Integer(1)
                    for g, e in zip(gens, monom):
                        mono *= g**e
                    value += name("G", *split_j(num), scale=det) * mono
                if value != 0:
                    key = (order, nu)
                    new[j][key] = new[j].get(key, se.Integer(0)) + value
        return [Series(t, self.K) for t in new]


def solve(problem: MMSProblem) -> MMSResult:
    """Carry the expansion of `problem` to its order and return the amplitude equations."""
    return _Engine(problem).solve()


__all__ = ["solve", "MMSResult", "OrderRecord", "Term"]
