"""The method of multiple scales, order by order (paper sec. 3, eq. 12-25).

q = sum_k eps^(k+1) q_k(T0, T1, ...) (eq. 12), d/dtau = D0 + eps D1 + ... (eq. 13). At order eps
the linear conservative problem gives the natural frequencies, the mode shapes and the forced
response (eq. 16-17); at each higher order the terms at exp(i omega_k T0), including the ones
made near-resonant by the declared resonance conditions, are secular and are removed by the
solvability condition (projection on the left eigenvector of mode k), which fixes D_p A_k. The
rest gives the particular solution carried to the next order. After the last order the
amplitude equations are reconstituted (eps = 1): A_k' = sum_p D_p A_k.

`solve` runs four stages, each a function from frozen data to frozen data with the derivation's
`SymbolTable` passed explicitly (so two derivations can run side by side):

1. `modal_analysis`: the linear part at order eps, frequencies, mode shapes, forced response;
2. `detunings`: the resonance conditions as slow exponentials X_j, with their detunings;
3. `order_by_order`: orders 2..K, secular terms removed, particular solutions carried on;
4. the amplitude equations, reconstituted.

Each stage returns the quantities it names (`Definition`s, in evaluation order) and its warnings.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
import symengine as se
import sympy as sp

from ..realroot import RealRoot
from .expand import Term, expand_problem
from .harmonic import J, Series, SlowCalculus, SymbolTable, by_monomial, conjugate, reduce_j, split_j
from .problem import FORCING, MMSError, MMSProblem, omega


@dataclass
class OrderRecord:
    """What one order of the expansion found, for the derivation document (symengine coefficients;
    `MMSResult.symbols` turns them into sympy)."""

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
    symbols: SymbolTable = field(default_factory=SymbolTable)  # the derivation's, for its records


PROBES = 3  # numeric points at which a row choice is checked
FAR_FROM_RESONANCE = 0.25  # a declared relation off by more than this share of its largest term
NEAR_RESONANCE = 0.05  # an undeclared relation within this share of its largest term


class Definitions:
    """The quantities a stage names, in evaluation order (real unless told otherwise)."""

    def __init__(self):
        self.items: list = []

    def define(self, name, expr, **assumptions):
        sym = sp.Symbol(name, **(assumptions or {"real": True}))
        self.items.append((sym, expr))
        return sym


def evaluate_at(problem: MMSProblem, definitions, point: dict) -> dict:
    """`point` (parameter -> number) with the problem's derived quantities and `definitions`, in order."""
    point = dict(point)
    for sym, expr in (*problem.derived, *definitions):
        point[sym] = sp.sympify(expr).xreplace(point).evalf()
    return point


# ---------------------------------------------------------------- the resonance lattice


@dataclass(frozen=True)
class Lattice:
    """The declared resonance conditions as integer vectors r_j over (omega_1..omega_N, Omega_f): a
    harmonic nu is secular for mode k when nu = e_k + sum_j c_j r_j."""

    n: int
    order: int
    relations: tuple  # r_j
    combine: bool  # whether combinations of several conditions count

    @classmethod
    def of(cls, problem: MMSProblem) -> Lattice:
        n = len(problem.coordinates)
        syms = [*(omega(k + 1) for k in range(n)), FORCING]
        vectors = []
        for r in problem.resonances:
            expr = sp.expand(r.relation.lhs - r.relation.rhs)
            vec = []
            for s in syms:
                c = expr.coeff(s)
                if not c.is_Integer:
                    raise MMSError(
                        f"resonance condition {r.relation}: the coefficient of {s} must be an integer, got {c}"
                    )
                vec.append(int(c))
            if sp.expand(expr - sum(c * s for c, s in zip(vec, syms))) != 0:
                raise MMSError(
                    f"resonance condition {r.relation} must be an integer combination of {', '.join(map(str, syms))}"
                )
            vectors.append(tuple(vec))
        return cls(n, problem.order, tuple(vectors), problem.combine_resonances)

    def unit(self, k):
        return tuple(1 if i == k else 0 for i in range(self.n + 1))

    def shift(self, nu, k, combine=None):
        """c with nu = e_k + sum_j c_j r_j (c = 0: exactly secular), or None."""
        combine = self.combine if combine is None else combine
        target = tuple(a - b for a, b in zip(nu, self.unit(k)))
        if not any(target):
            return (0,) * len(self.relations)
        if not self.relations:
            return None
        rng = range(-self.order, self.order + 1)
        for c in itertools.product(rng, repeat=len(self.relations)):
            if not combine and sum(1 for x in c if x) != 1:
                continue
            if tuple(sum(cj * r[i] for cj, r in zip(c, self.relations)) for i in range(self.n + 1)) == target:
                return c
        return None


# ---------------------------------------------------------------- stage 1: modal analysis


@dataclass(frozen=True)
class Modes:
    """Order eps: the linear part, natural frequencies, right (phi) and left (psi) mode shapes, each
    mode's pivot (the coordinate it is normalised on, the rows kept), the forced response by harmonic."""

    M0: sp.Matrix
    K0: sp.Matrix
    forcing: dict  # harmonic m -> forcing vector at order 1
    omegas: tuple
    phi: tuple
    psi: tuple
    pivots: tuple  # per mode: (p, rows) of K0 - omega_k^2 M0
    forced: dict  # harmonic m (both signs) -> response vector
    definitions: tuple
    probes: tuple  # numeric points near the defaults (parameters, definitions)
    warnings: tuple


def linear_part(terms, problem):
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


def _regular(matrix) -> bool:
    """A numeric square matrix far from singular: |det| against Hadamard's bound."""
    m = np.array(matrix.tolist(), dtype=float)
    bound = np.prod(np.linalg.norm(m, axis=1))
    return bool(bound > 0 and abs(np.linalg.det(m)) > 1e-8 * bound)


def probe_points(problem: MMSProblem, definitions) -> tuple:
    """Seeded numeric points near the parameters' defaults (each moved by up to 2%, a zero one off
    zero) with the derived quantities and the natural frequencies: where a choice of rows is checked
    at the roots omega_k (no closed form for N > 2). Close to the defaults, so that nearly equal
    frequencies keep their order; points where a frequency is not real are left out."""
    rng = np.random.default_rng(0)
    points = []
    for _ in range(PROBES):
        point = {}
        for par in problem.parameters:
            d = par.default * rng.uniform(0.98, 1.02) if par.default else rng.uniform(0.05, 0.2)
            d = max(d, par.greater_than + 0.1) if par.greater_than is not None else d
            point[par.symbol] = sp.Float(d)
        point = evaluate_at(problem, definitions, point)
        if all(v.is_finite and v.is_real for v in point.values()):
            points.append(point)
    return tuple(points)


def pivot(D, k, probes):
    """(p, rows): the coordinate p a mode is normalised on (its component 1) and the rows of the
    singular D = K0 - omega_k^2 M0 kept to solve for the others: all rows but one, with the kept
    rows' columns other than p invertible at the root. Checked at the probe points (symbolically
    alone where there are none), since a choice can be singular at omega_k for every parameter
    value. Preferred: p = 1, the paper's (1, c2k), and the last row dropped; a mode that leaves the
    first coordinate at rest is normalised on the next one it moves."""
    n = D.shape[0]
    for p, drop in itertools.product(range(n), reversed(range(n))):
        rows = [i for i in range(n) if i != drop]
        minor = D.extract(rows, [j for j in range(n) if j != p])
        if sp.expand(minor.det()) != 0 and all(_regular(minor.xreplace(pt).evalf()) for pt in probes):
            return p, rows
    raise MMSError(
        f"omega{k + 1} is a multiple root of det(K0 - omega^2 M0) = 0 (K0 - omega{k + 1}^2 "
        f"M0 = {D.tolist()} has rank below {n - 1} at the root): its modes are not "
        "separable. The engine needs distinct natural frequencies; near a double one the "
        "modes are in 1:1 internal resonance (declare it, Eq(omega(k), omega(l)), on a "
        "system whose frequencies differ)"
    )


def solve_kept(D, piv, rhs, convert=lambda x: x):
    """Q with Q_p = 0 and the kept rows of D Q = rhs (Cramer's rule), as (the other coordinates,
    their numerators, the denominator); `convert` maps the sympy cofactors to the type of rhs."""
    p, rows = piv
    n = D.shape[0]
    cols = [j for j in range(n) if j != p]
    minor = D.extract(rows, cols)
    if n == 2:  # a 1 x 1 minor: no cofactor, so the 2R expressions keep the paper's -D_i0 / D_i1 form
        return cols, [rhs[rows[0]]], minor[0, 0]
    adj = minor.adjugate().applyfunc(sp.expand)
    num = [sum((convert(adj[j, i]) * rhs[r] for i, r in enumerate(rows)), convert(sp.Integer(0))) for j in range(n - 1)]
    return cols, [x.expand() for x in num], sp.expand(minor.det())


def _null_vector(D, piv, defs: Definitions, letter, k):
    """The mode shape with D v = 0 and component 1 on its pivot coordinate (eq. 16's (1, c21),
    (1, c22)); the other components named <letter><coordinate><mode>."""
    n = D.shape[0]
    if n == 1:
        return sp.Matrix([1])
    cols, num, den = solve_kept(D, piv, list(-D[:, piv[0]]))
    v = [sp.Integer(1)] * n
    for j, x in zip(cols, num):
        v[j] = defs.define(f"{letter}{j + 1}{k + 1}", x / den)
    return sp.Matrix(v)


def _frequencies(M0, K0, defs: Definitions):
    """The natural frequencies, defined as omega1.. (closed form up to two degrees of freedom, named
    as in the appendix; roots of the characteristic polynomial above)."""
    n = M0.shape[0]
    w = sp.Symbol("w")
    if n == 1:
        defs.define("omega1", sp.sqrt(K0[0, 0] / M0[0, 0]), positive=True)
    elif n == 2:
        char = sp.Poly(sp.expand((K0 - w * M0).det()), w)
        a, b, c = (char.coeff_monomial(w**k) for k in (2, 1, 0))
        Lq3 = defs.define("Lq3", a)
        Lq2 = defs.define("Lq2", -b)
        Lq1 = defs.define("Lq1", sp.expand(b**2 - 4 * a * c))
        defs.define("omega1", sp.sqrt((Lq2 + sp.sqrt(Lq1)) / (2 * Lq3)), positive=True)
        defs.define("omega2", sp.sqrt((Lq2 - sp.sqrt(Lq1)) / (2 * Lq3)), positive=True)
    else:  # no usable closed form: omega_k^2 is the k-th largest root, found by the kernels
        char = sp.Poly(sp.expand((K0 - w * M0).det()), w)
        chi = [defs.define(f"Lc{j}", char.coeff_monomial(w**j)) for j in range(n + 1)]
        for k in range(n):
            defs.define(f"omega{k + 1}", sp.sqrt(RealRoot(k + 1, *chi)), positive=True)


def _first_order_resonances(problem, lattice: Lattice, m) -> list[str]:
    """A warning per mode the resonance conditions together make the order-1 forcing at harmonic m
    primarily resonant with (kept, the paper's choice); an error where they are to be combined."""
    nu = (0,) * lattice.n + (m,)
    out = []
    for k in range(lattice.n):
        c = lattice.shift(nu, k, combine=True)
        if c is None or not any(c):
            continue
        if not problem.combine_resonances:
            out.append(
                f"the resonance conditions together imply {m}*Omega_f = omega{k + 1} (primary resonance of "
                f"mode {k + 1}) under forcing ordered at eps^1: the first-order response is singular there. "
                "Kept, because this problem does not combine its resonance conditions (the paper's choice)."
            )
            continue
        raise MMSError(
            f"the resonance conditions imply {m}*Omega_f = omega{k + 1} (primary resonance of mode {k + 1}) "
            "while the forcing is ordered at eps^1 (hard excitation): the first-order response "
            "(F, E_f -> 0) is singular. Order the forcing softer, or drop a condition "
            "(the paper's choice is available with combine_resonances=False)"
        )
    return out


def _forced_response(problem, M0, K0, m, vec, defs: Definitions, symbols: SymbolTable):
    """(F, conj F): the order-1 response to the forcing vector `vec` at harmonic m > 0 (L q0 = -forcing)."""
    n = M0.shape[0]
    D = K0 - (m * problem.forcing_frequency) ** 2 * M0
    Ef = defs.define("E_f" if m == 1 else f"E_f{m}", sp.expand(D.det()))
    rhs, factor = -vec, None
    if m == 1 and problem.forcing_factor is not None:
        expr = problem.forcing_factor
        ratio = (rhs / expr.xreplace(dict(problem.derived))).applyfunc(sp.simplify)
        if any(r.has(sp.I) for r in ratio):
            raise MMSError(f"the order-1 forcing {list(rhs)} is not a real vector times {expr}")
        rhs, factor = ratio, expr  # q0 carries the factor in its real symbols (E1, E2)
    sol = D.adjugate() * rhs
    suffix = "" if m == 1 else f"_{m}"
    if factor is not None or all(not s.has(sp.I) for s in sol):
        F = sp.Matrix([defs.define(f"F{j + 1}{suffix}", sp.expand(sol[j]) / Ef) for j in range(n)])
        Fc = F
    else:
        re_im = [symbols.real_imag(s) for s in sol]
        Fr = [defs.define(f"F{j + 1}{suffix}r", re / Ef) for j, (re, _) in enumerate(re_im)]
        Fi = [defs.define(f"F{j + 1}{suffix}i", im / Ef) for j, (_, im) in enumerate(re_im)]
        F = sp.Matrix([r + sp.I * i for r, i in zip(Fr, Fi)])
        Fc = sp.Matrix([r - sp.I * i for r, i in zip(Fr, Fi)])
    if factor is not None:
        F, Fc = F * factor, Fc * factor.xreplace({sp.I: -sp.I})
    return F, Fc


def modal_analysis(problem: MMSProblem, terms, lattice: Lattice, symbols: SymbolTable) -> Modes:
    """Stage 1: natural frequencies, mode shapes (right and left) and the forced response."""
    M0, K0, forcing = linear_part(terms, problem)
    n = len(problem.coordinates)
    defs = Definitions()
    _frequencies(M0, K0, defs)
    probes = probe_points(problem, defs.items)
    omegas = tuple(omega(k + 1) for k in range(n))
    symmetric = sp.simplify(M0 - M0.T) == sp.zeros(n, n) and sp.simplify(K0 - K0.T) == sp.zeros(n, n)
    phi, psi, pivots = [], [], []
    for k, om in enumerate(omegas):
        D = K0 - om**2 * M0
        pivots.append(pivot(D, k, probes) if n > 1 else (0, []))
        phi.append(_null_vector(D, pivots[-1], defs, "c", k))
        psi.append(phi[-1] if symmetric else _null_vector(D.T, pivot(D.T, k, probes), defs, "d", k))
    forced, warnings = {}, []
    for m, vec in sorted(forcing.items()):
        if m <= 0:
            continue
        warnings += _first_order_resonances(problem, lattice, m)
        forced[m], forced[-m] = _forced_response(problem, M0, K0, m, vec, defs, symbols)
    return Modes(
        M0,
        K0,
        forcing,
        omegas,
        tuple(phi),
        tuple(psi),
        tuple(pivots),
        forced,
        tuple(defs.items),
        probes,
        tuple(warnings),
    )


# ---------------------------------------------------------------- stage 2: detunings


@dataclass(frozen=True)
class Detunings:
    """Each resonance condition's slow exponential X_j = exp(i sigma_j T_p) and its conjugate, with
    their rates, the detunings' definitions, and the frequencies at the defaults (None where one is
    not real there) for the warnings."""

    X: tuple
    Xb: tuple
    rates: tuple  # (X_j, Xb_j, frequency of X_j in tau)
    definitions: tuple
    frequencies: tuple | None  # omega_1..omega_N, Omega_f at the parameters' defaults
    warnings: tuple


def relation_text(vec, omegas) -> str:
    return sp.sstr(sum((c * s for c, s in zip(vec, [*omegas, FORCING])), sp.Integer(0)))


def detunings(problem: MMSProblem, modes: Modes, lattice: Lattice) -> Detunings:
    """Stage 2: the slow exponentials of the resonance conditions and their detunings (a shared
    detuning defined by its first relation); a warning, with the numbers at the parameters'
    defaults, for a declared resonance far from holding (a detuning of order one: modes numbered
    the wrong way round gave sigma = -8)."""
    freqs = [*modes.omegas, problem.forcing_frequency]
    X, Xb, rates, defs = [], [], [], []
    for j, (r, vec) in enumerate(zip(problem.resonances, lattice.relations)):
        X.append(sp.Symbol(f"X{j + 1}"))
        Xb.append(sp.Symbol(f"Xb{j + 1}"))
        rates.append((X[-1], Xb[-1], r.scale * r.detuning))
        if r.detuning not in {s for s, _ in defs}:
            defs.append((r.detuning, sum((c * f for c, f in zip(vec, freqs)), sp.Integer(0)) / r.scale))
    point = evaluate_at(
        problem, (*modes.definitions, *defs), {par.symbol: sp.Float(par.default) for par in problem.parameters}
    )
    want = [*modes.omegas, *(r.detuning for r in problem.resonances)]
    values = {s: point.get(s) for s in want}
    values[FORCING] = sp.sympify(problem.forcing_frequency).xreplace(point).evalf()
    if not all(v is not None and v.is_number and v.is_real and v.is_finite for v in values.values()):
        return Detunings(tuple(X), tuple(Xb), tuple(rates), tuple(defs), None, ())
    v = {s: float(x) for s, x in values.items()}
    f = tuple(v[w] for w in modes.omegas) + (v[FORCING],)
    warnings = []
    for r, vec in zip(problem.resonances, lattice.relations):
        size = max(abs(c * x) for c, x in zip(vec, f))
        miss = sum(c * x for c, x in zip(vec, f))
        if size > 0 and abs(miss) > FAR_FROM_RESONANCE * size:
            warnings.append(
                f"the declared resonance {r.relation} is far from holding at the parameters' defaults: "
                f"{relation_text(vec, modes.omegas)} = {miss:.4g} against terms of {size:.4g} ({r.detuning} = "
                f"{v[r.detuning]:.4g}, a detuning of order one where the expansion assumes a small one). "
                "Modes are numbered by decreasing natural frequency (omega1 the largest): check the "
                "numbering and the relation"
            )
    return Detunings(tuple(X), tuple(Xb), tuple(rates), tuple(defs), f, tuple(warnings))


# ---------------------------------------------------------------- stage 3: order by order


@dataclass(frozen=True)
class Orders:
    """Orders 2..K: what each found, D_p A_k solved (symengine, by unknown), the coefficients it
    named and its warnings."""

    records: tuple
    solved: dict
    unknowns: dict  # (k, p) -> (D_p A_k, D_p Ab_k)
    definitions: tuple
    warnings: tuple


def _divide(num, den):
    """num / den (symengine) with a real denominator, so the result stays polynomial in J."""
    re, im = split_j(den)
    if re == 0:
        return reduce_j(-J * num) / im
    if im == 0:
        return num / re
    return se.expand(num * (re - J * im)) / se.expand(re**2 + im**2)


class _Namer:
    """Names the constant coefficients an order carries on: <prefix><order>_<n>r + J <...>i."""

    def __init__(self, order, defs: Definitions, symbols: SymbolTable):
        self.order, self.defs, self.symbols, self.count = order, defs, symbols, {}

    def __call__(self, prefix, re, im, scale=1):
        self.count[prefix] = self.count.get(prefix, 0) + 1
        tag = f"{prefix}{self.order}_{self.count[prefix]}"
        out = se.Integer(0)
        to_engine, to_sympy = self.symbols.to_engine, self.symbols.to_sympy
        if re != 0:
            out += to_engine(self.defs.define(tag + "r", to_sympy(re) / scale))
        if im != 0:
            out += J * to_engine(self.defs.define(tag + "i", to_sympy(im) / scale))
        return out

    def by_monomial(self, expr, gens, prefix):
        """expr (symengine) with each constant coefficient of its amplitude monomials named."""
        out = se.Integer(0)
        for monom, c in sorted(by_monomial(expr, gens).items()):
            mono = se.Integer(1)
            for g, e in zip(gens, monom):
                mono *= g**e
            out += self(prefix, *split_j(c)) * mono
        return out


class _Expansion:
    """The fixed context of stage 3: the problem's terms, the earlier stages' data, the amplitude
    symbols and the slow calculus (whose D_p rules the orders fill in)."""

    def __init__(self, problem, terms, lattice, modes, tunings, symbols):
        self.p, self.terms, self.lattice, self.modes, self.tunings = problem, terms, lattice, modes, tunings
        self.symbols = symbols
        self.n, self.K = len(problem.coordinates), problem.order
        self.A = tuple(sp.Symbol(f"A{k + 1}") for k in range(self.n))
        self.Ab = tuple(sp.Symbol(f"Ab{k + 1}") for k in range(self.n))
        self.calc = SlowCalculus([*modes.omegas, problem.forcing_frequency], self.K, symbols)
        self.conj = {}  # symbol -> conjugate symbol, both ways
        for a, b in (*zip(self.A, self.Ab), *zip(tunings.X, tunings.Xb)):
            self.conj[a], self.conj[b] = b, a
        self.gens = [symbols.to_engine(g) for g in (*self.A, *self.Ab, *tunings.X, *tunings.Xb)]

    def swap(self):
        e = self.symbols.to_engine
        return {e(a): e(b) for a, b in self.conj.items()}

    def detuning_factor(self, c):
        out = sp.Integer(1)
        for cj, X, Xb in zip(c, self.tunings.X, self.tunings.Xb):
            out *= X**cj if cj >= 0 else Xb ** (-cj)
        return out

    def near_resonant(self, nu) -> list[int]:
        """The modes whose frequency the non-secular harmonic nu comes within NEAR_RESONANCE of at the
        defaults (a small divisor that no declared resonance accounts for)."""
        f = self.tunings.frequencies
        if f is None:
            return []
        x = sum(c * w for c, w in zip(nu, f))
        return [k for k in range(self.n) if abs(x - f[k]) <= NEAR_RESONANCE * f[k]]

    def q0(self):
        e, unit, qs = self.symbols.to_engine, self.lattice.unit, []
        for j in range(self.n):
            terms = {}
            for k in range(self.n):
                terms[(1, unit(k))] = e(self.modes.phi[k][j] * self.A[k])
                terms[(1, tuple(-x for x in unit(k)))] = e(self.modes.phi[k][j] * self.Ab[k])
            for m, F in self.modes.forced.items():
                terms[(1, (0,) * self.n + (m,))] = e(F[j])
            qs.append(Series(terms, self.K))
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
                c = self.symbols.to_engine(t.coefficient)
                s = Series.constant(c, order, t.order - sum(t.powers), (0,) * self.n + (t.m,))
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

    def add_resonant_remainder(self, qs, secular, solved, order, name, shared=()):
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
        swap, unit, m = self.swap(), self.lattice.unit, self.modes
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
            D = m.K0 - m.omegas[k] ** 2 * m.M0
            cols, num, den = solve_kept(D, m.pivots[k], r, self.symbols.to_engine)
            for j, x in zip(cols, num):
                value = name.by_monomial(se.expand(x) / self.symbols.to_engine(den), self.gens, f"H{k + 1}_")
                if value == 0:
                    continue
                for key, v in (
                    ((order, unit(k)), value),
                    ((order, tuple(-u for u in unit(k))), conjugate(value, swap)),
                ):
                    new[j][key] = new[j].get(key, se.Integer(0)) + v
        return [Series(t, self.K) for t in new]

    def add_particular(self, qs, rest, order, name):
        """q_{order-1} from the non-secular harmonics: (K0 - (nu.f)^2 M0) Q = -R.

        The constant coefficients of R (per amplitude monomial, real and imaginary parts) are
        named R<order>_<n>, those of Q G<order>_<n>: the next order then works with symbols,
        and the kernels evaluate each once, instead of one expanded fraction per term.
        """
        harmonics = sorted({nu for eq in rest for nu in eq})
        new = [dict(q.terms) for q in qs]
        gens, M0, K0 = self.gens, self.modes.M0, self.modes.K0
        for nu in harmonics:
            w = self.calc.omega(nu)
            D = K0 - w**2 * M0
            det = sp.expand(D.det())
            if det == 0:
                raise MMSError(
                    f"order {order}: the harmonic {nu} is resonant but not declared; add a resonance condition"
                )
            adj = D.adjugate().applyfunc(self.symbols.to_engine)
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


def order_by_order(
    problem: MMSProblem, terms, lattice: Lattice, modes: Modes, tunings: Detunings, symbols: SymbolTable
) -> Orders:
    """Stage 3: at each order 2..K the secular terms, their solvability conditions solved for
    D_{order-1} A_k, and the particular solution carried to the next order."""
    x = _Expansion(problem, terms, lattice, modes, tunings, symbols)
    e, n, K = symbols.to_engine, x.n, x.K
    unknowns = {}  # (k, p) -> (D_p A_k, D_p Ab_k)
    for k in range(n):
        for p in range(1, K):
            u, ub = sp.Symbol(f"D{p}A{k + 1}"), sp.Symbol(f"D{p}Ab{k + 1}")
            unknowns[(k, p)] = (u, ub)
            x.conj[u], x.conj[ub] = ub, u
            x.calc.set_rule(x.A[k], p, u)
            x.calc.set_rule(x.Ab[k], p, ub)
    for (X, Xb, rate), r in zip(tunings.rates, problem.resonances):
        x.calc.set_rule(X, r.order, sp.I * rate * X)
        x.calc.set_rule(Xb, r.order, -sp.I * rate * Xb)
    psi = [[e(v) for v in modes.psi[k]] for k in range(n)]
    defs = Definitions()
    qs = x.q0()
    solved = {}  # symengine: D_p A_k -> its solution
    records = []
    near = set()  # (harmonic, mode): near-resonant, but secular under no declared condition
    for order in range(2, K + 1):
        R = x.evaluate(qs, order, solved)
        p = order - 1
        secular = {k: [se.Integer(0)] * n for k in range(n)}
        rest = [dict() for _ in range(n)]
        combined = {k: {} for k in range(n)}  # k -> {nu: [coefficient per equation]}
        shared = set()
        for i, eq in enumerate(R):
            for nu, c in eq.items():
                hit = [(k, lattice.shift(nu, k)) for k in range(n)]
                hit = [(k, cvec) for k, cvec in hit if cvec is not None]
                for k, cvec in hit:  # in an internal resonance a harmonic is secular for several modes
                    secular[k][i] += c * e(x.detuning_factor(cvec))
                if len(hit) > 1:
                    shared.add(nu)
                if not hit and not any(lattice.shift(tuple(-v for v in nu), k) is not None for k in range(n)):
                    rest[i][nu] = c
                    for k in range(n) if not problem.combine_resonances else ():
                        if lattice.shift(nu, k, combine=True) is not None:
                            combined[k].setdefault(nu, [se.Integer(0)] * n)[i] += c
                    near.update((nu, k) for k in x.near_resonant(nu) if nu not in combined[k])
        swap = x.swap()
        name = _Namer(order, defs, symbols)
        solvability, solution, left_out = {}, {}, {}
        for k in range(n):
            u, ub = (e(s) for s in unknowns[(k, p)])
            cond = se.expand(sum((psi[k][i] * secular[k][i] for i in range(n)), se.Integer(0)))
            # another mode's D_p A_l enters as 2 i omega_l M0 phi_l, and psi_k M0 phi_l = 0 for distinct
            # frequencies (biorthogonality); exact, but not visible in the named mode shapes
            others_now = {e(s): 0 for l in range(n) if l != k for s in unknowns[(l, p)]}
            cond = se.expand(cond.subs(others_now)) if others_now else cond
            a = cond.coeff(u)
            if a == 0:
                raise MMSError(
                    f"order {order}: the solvability condition of mode {k + 1} does not contain D{p}A{k + 1}"
                )
            others = se.expand(cond - a * u)
            if others.has(u):
                raise MMSError(f"order {order}: D{p}A{k + 1} enters the solvability condition non-linearly")
            sol = _divide(-others, a)
            if order < K:  # carried into the next orders: name its coefficients (S<order>_<n>)
                sol = name.by_monomial(sol, x.gens, f"S{k + 1}_")
            solvability[k], solution[k] = cond, sol
            left_out[k] = {
                nu: _divide(-se.expand(sum((psi[k][i] * cs[i] for i in range(n)), se.Integer(0))), a)
                for nu, cs in combined[k].items()
            }
            solved[u], solved[ub] = sol, conjugate(sol, swap)
            x.calc.rules[e(x.A[k])][p] = sol
            x.calc.rules[e(x.Ab[k])][p] = solved[ub]
        records.append(OrderRecord(order, R, secular, solvability, solution, left_out))
        if order < K:
            qs = x.add_particular(qs, rest, order, name)
            qs = x.add_resonant_remainder(qs, secular, solved, order, name, shared)
    return Orders(
        tuple(records), solved, unknowns, tuple(defs.items), tuple(_near_warnings(near, lattice, modes, tunings))
    )


def _near_warnings(near, lattice: Lattice, modes: Modes, tunings: Detunings) -> list[str]:
    """One warning per near relation (nu - e_k, up to sign) with the harmonics it affects."""
    relations = {}
    for nu, k in sorted(near):
        rel = tuple(a - b for a, b in zip(nu, lattice.unit(k)))
        rel = max(rel, tuple(-a for a in rel))
        relations.setdefault(rel, []).append((nu, k))
    out = []
    f = tunings.frequencies
    for rel, hits in relations.items():
        size = max(abs(c * x) for c, x in zip(rel, f))
        miss = sum(c * x for c, x in zip(rel, f))
        out.append(
            f"a near resonance no declared condition covers: {relation_text(rel, modes.omegas)} = "
            f"{miss:.3g} at the parameters' defaults "
            f"({', '.join(f'{w} = {x:.4g}' for w, x in zip([*modes.omegas, 'Omega_f'], f))}), "
            f"{abs(miss) / size:.1%} of its largest term. The expansion keeps "
            + ", ".join(f"the harmonic {relation_text(nu, modes.omegas)} (near omega{k + 1})" for nu, k in hits)
            + " in the particular solution with a small divisor; declare the resonance if it is meant"
        )
    return out


# ---------------------------------------------------------------- the stages together


def solve(problem: MMSProblem) -> MMSResult:
    """Carry the expansion of `problem` to its order and return the amplitude equations."""
    symbols = SymbolTable()
    terms, dropped = expand_problem(problem)
    lattice = Lattice.of(problem)
    modes = modal_analysis(problem, terms, lattice, symbols)
    tunings = detunings(problem, modes, lattice)
    orders = order_by_order(problem, terms, lattice, modes, tunings, symbols)
    n = len(problem.coordinates)
    e = symbols.to_engine
    equations = tuple(
        symbols.to_sympy(
            se.expand(
                sum((orders.solved[e(orders.unknowns[(k, p)][0])] for p in range(1, problem.order)), se.Integer(0))
            )
        )
        for k in range(n)
    )
    return MMSResult(
        problem,
        [*modes.definitions, *tunings.definitions, *orders.definitions],
        tuple(sp.Symbol(f"A{k + 1}") for k in range(n)),
        tuple(sp.Symbol(f"Ab{k + 1}") for k in range(n)),
        list(tunings.rates),
        equations,
        list(orders.records),
        {"M0": modes.M0, "K0": modes.K0, "forcing": modes.forcing},
        [*dropped, *modes.warnings, *tunings.warnings, *orders.warnings],
        symbols,
    )


__all__ = ["solve", "MMSResult", "OrderRecord", "Term"]
