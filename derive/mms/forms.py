"""From complex amplitude equations to named coefficients and a real slow flow (eq. 24-28).

Each amplitude equation A_k' = sum_mu c_mu mu (mu a monomial in the amplitudes, their
conjugates and the detuning exponentials) gets its coefficients named with the paper's
convention c_mu = -J_a + i J_b (eq. 24: A1(-J121 + i J122) ...). In the rotating frame
A_k = (x_k + i y_k) exp(i theta_k tau), with theta chosen so that every exponential cancels, the
slow flow is autonomous (eq. 27, 28); it is returned as a `System`, so the same templates,
build and numerics serve it as the full equations.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..system import System
from .engine import MMSResult
from .harmonic import by_monomial, real_imag, split_j, to_engine, to_sympy
from .problem import FORCING, MMSError


@dataclass(frozen=True)
class Coefficient:
    """One named real coefficient: J = sign * Re or Im of the coefficient of `monomial` in mode k's equation."""

    name: str
    mode: int
    monomial: sp.Expr
    part: str  # "re" or "im"
    expression: sp.Expr


def _label(monomial, res: MMSResult):
    """A short label of a monomial: A1^2 Ab1 -> 'A1^2Ab1'."""
    parts = []
    for s in (*res.amplitudes, *res.conjugates, *[x for x, _, _ in res.detunings], *[xb for _, xb, _ in res.detunings]):
        d = sp.degree(monomial, s)
        if d:
            parts.append(f"{s}" + (f"^{d}" if d > 1 else ""))
    return "".join(parts) or "1"


def _paper_index(k, monomial, res: MMSResult):
    """The paper's second index for a monomial of mode k's equation (eq. 24-25), or None."""
    A, Ab = res.amplitudes, res.conjugates
    n = len(A)
    if monomial == A[k]:
        return "2", ("1", "2")  # A_k(-J_k21 + i J_k22)
    for l in range(
        n
    ):  # i J_k2(3+l) |A_(l+1)|^2 A_k: J123 |A1|^2, J124 |A2|^2 in A1' and J223 |A1|^2, J224 |A2|^2 in A2'
        if monomial == A[k] * A[l] * Ab[l]:
            return "2", (None, str(3 + l))
    slow = [x for x, _, _ in res.detunings] + [xb for _, xb, _ in res.detunings]
    amp_free = monomial.free_symbols.isdisjoint(set(A) | set(Ab))
    if amp_free and monomial.free_symbols <= set(slow):
        return "", ("4r", "4")  # the direct forcing term, i J_k4 (...)
    for l in range(n):
        if l != k and sp.degree(monomial, A[l]) == 1 and (monomial / A[l]).free_symbols <= set(slow):
            return "3", ("1", "2")  # A_l (-J_k31 + i J_k32) exp(...)
    return None


def name_coefficients(res: MMSResult) -> tuple[list[Coefficient], list]:
    """Named real coefficients of every amplitude equation, and the equations rewritten in them."""
    slow = [x for x, _, _ in res.detunings] + [xb for _, xb, _ in res.detunings]
    gens = [*res.amplitudes, *res.conjugates, *slow]
    coeffs, rewritten = [], []
    for k, eq in enumerate(res.amplitude_equations):
        terms = by_monomial(to_engine(eq), [to_engine(g) for g in gens])
        total = sp.Integer(0)
        for monom, c in sorted(terms.items(), key=lambda t: str(t[0])):
            mono = sp.Mul(*[g**e for g, e in zip(gens, monom)])
            re, im = (to_sympy(part) for part in split_j(c))
            paper = _paper_index(k, mono, res)
            if paper is None:
                label = _label(mono, res)
                names = (f"Jr{k + 1}_{label}", f"Ji{k + 1}_{label}")
            else:
                mid, (a, b) = paper
                names = (f"J{k + 1}{mid}{a}" if a else f"Jr{k + 1}_{_label(mono, res)}", f"J{k + 1}{mid}{b}")
            value = sp.Integer(0)
            for name, part, expr, sign in ((names[0], "re", re, -1), (names[1], "im", im, 1)):
                if expr == 0:
                    continue
                sym = sp.Symbol(name, real=True)
                coeffs.append(Coefficient(name, k + 1, mono, part, sign * expr))
                value += (sign * sym) if part == "re" else sp.I * sym
            total += value * mono
        rewritten.append(total)
    return coeffs, rewritten


def _forcing_power(monomial, res: MMSResult) -> int:
    """How many forcing harmonics a detuning monomial stands for (X1 of 3 Omega = omega1: 3; Xb: negative)."""
    total = 0
    for (x, xb, _), r in zip(res.detunings, res.problem.resonances):
        m = int(sp.expand(r.relation.lhs - r.relation.rhs).coeff(FORCING))
        total += m * (sp.degree(monomial, x) - sp.degree(monomial, xb))
    return total


def _row_tags(k, mono, res: MMSResult) -> list[tuple[str, str]]:
    """(tag, part) naming row coefficient b of `mono` in mode k as the appendix does: part `im`/`re`
    of b, or `fre`/`fim` of b divided by the forcing factor's power (the paper's R13, R14)."""
    paper = _paper_index(k, mono, res)
    if paper is None:
        label = _label(mono, res)
        return [(f"r_{label}", "im"), (f"i_{label}", "re")]
    mid, (a, b) = paper
    if mid == "2":
        return ([(f"2{a}", "im")] if a else []) + [(f"2{b}", "re")]
    tag = "3" if mid == "3" else "4"
    return [(tag, "fre"), (f"{tag}i", "fim")]


def row_terms(res: MMSResult) -> list[tuple]:
    """The paper's intermediate terms (appendix): per mode k and equation row i the secular
    coefficients before projection (R_i.. for mode 1 and S_i.. for mode 2 under PD), the weights
    D_k1, D_k2 of the left eigenvector and the projections L_k.. = D_k1 (R_1.. + c2k R_2..).

    With row i's secular part a_i D A_k + sum_m b_im m (signed as the paper's right-hand sides),
    J = L/(omega_k L_k1) (appendix) means R_i1 = a_i/(i omega_k) and b_im = R_i,b + i R_i,a for the
    pair (-J_a + i J_b); a detuned term is divided by the forcing factor to the power of the forcing
    harmonics it stands for ((i E1 + E2)^3 for e^{3 i sigma1 T1}, eq. 24). Two degrees of freedom only.
    """
    p = res.problem
    if not p.row_letters or len(res.amplitudes) != 2:
        return []
    slow = [x for x, _, _ in res.detunings] + [xb for _, xb, _ in res.detunings]
    last = res.records[-1]
    defs = {s.name: s for s, _ in res.intermediates}
    out = []
    for k, letter in enumerate(p.row_letters):
        w, c2 = defs[f"omega{k + 1}"], defs[f"c2{k + 1}"]
        D = res.linear["K0"] - w**2 * res.linear["M0"]
        d1 = sp.Symbol(f"D{k + 1}1", real=True)
        out += [(d1, sp.expand(D[1, 1])), (sp.Symbol(f"D{k + 1}2", real=True), sp.expand(-D[1, 0]))]
        du = sp.Symbol(f"D{last.order - 1}A{k + 1}")
        gens = [*res.amplitudes, *res.conjugates, *slow, du]
        rows = {}
        for i in range(2):
            for monom, b in sp.Poly(-sp.expand(to_sympy(last.secular[k][i])), *gens).terms():
                mono = sp.Mul(*[g**e for g, e in zip(gens, monom)])
                if mono == du:
                    rows[("1", i)] = sp.expand(-sp.I * b / w)
                    continue
                power = _forcing_power(mono, res)
                if power and p.forcing_factor is not None:
                    f = p.forcing_factor if power > 0 else p.forcing_factor.xreplace({sp.I: -sp.I})
                    fb = f.xreplace({sp.I: -sp.I})
                    b = sp.expand(b * fb ** abs(power)) / sp.expand(f * fb) ** abs(power)
                re, im = real_imag(sp.expand(b))
                for tag, part in _row_tags(k, mono, res):
                    value = {"re": re, "im": im, "fre": re, "fim": im}[part]
                    if value != 0:
                        rows[(tag, i)] = value
        for (tag, i), value in sorted(rows.items()):
            out.append((sp.Symbol(f"{letter}{i + 1}{tag}", real=True), value))
        for tag in sorted({t for t, _ in rows}):
            r = [sp.Symbol(f"{letter}{i + 1}{tag}", real=True) if (tag, i) in rows else 0 for i in range(2)]
            out.append((sp.Symbol(f"L{k + 1}{tag}", real=True), d1 * (r[0] + c2 * r[1])))
    return out


def polar_form(res: MMSResult, equations) -> list:
    """(a_k', b_k') with A_k = a_k exp(i b_k) (eq. 26), in the named coefficients."""
    n = len(res.amplitudes)
    a = sp.symbols(f"a1:{n + 1}", positive=True)
    b = sp.symbols(f"b1:{n + 1}", real=True)
    tau = res.problem.time
    sub = {A: ak * sp.exp(sp.I * bk) for A, ak, bk in zip(res.amplitudes, a, b)}
    sub |= {Ab: ak * sp.exp(-sp.I * bk) for Ab, ak, bk in zip(res.conjugates, a, b)}
    sub |= {X: sp.exp(sp.I * r * tau) for X, _, r in res.detunings}
    sub |= {Xb: sp.exp(-sp.I * r * tau) for _, Xb, r in res.detunings}
    out = []
    for k, eq in enumerate(equations):
        rotated = sp.expand(sp.powsimp(sp.expand(eq.xreplace(sub) * sp.exp(-sp.I * b[k]))))
        re = im = sp.Integer(0)
        for term in sp.Add.make_args(rotated):  # c e^{i phi}: Re = cr cos phi - ci sin phi, ...
            phases = [f for f in sp.Mul.make_args(term) if isinstance(f, sp.exp)]
            phi = sp.expand(sum((f.args[0] for f in phases), sp.Integer(0)) / sp.I)
            cr, ci = real_imag(sp.Mul(*[f for f in sp.Mul.make_args(term) if f not in phases]))
            re += cr * sp.cos(phi) - ci * sp.sin(phi)
            im += cr * sp.sin(phi) + ci * sp.cos(phi)
        out.append((re, sp.expand(im / a[k])))  # a' + i a b' = exp(-i b) A'
    return out


def frame_frequencies(res: MMSResult, equations) -> list:
    """theta_k of the rotating frame that makes the amplitude equations autonomous."""
    n = len(res.amplitudes)
    theta = sp.symbols(f"theta1:{n + 1}")
    slow = [x for x, _, _ in res.detunings]
    slowb = [xb for _, xb, _ in res.detunings]
    rates = [r for _, _, r in res.detunings]
    gens = [*res.amplitudes, *res.conjugates, *slow, *slowb]
    conditions = []
    for k, eq in enumerate(equations):
        for monom, _ in sp.Poly(eq, *gens, domain="EX").terms():
            a, b = monom[:n], monom[n : 2 * n]
            c, d = monom[2 * n : 2 * n + len(slow)], monom[2 * n + len(slow) :]
            conditions.append(
                sum((ai - bi) * t for ai, bi, t in zip(a, b, theta))
                + sum((ci - di) * r for ci, di, r in zip(c, d, rates))
                - theta[k]
            )
    sol = sp.linsolve(conditions, theta)
    if sol == sp.S.EmptySet:
        raise MMSError("no rotating frame makes the slow flow autonomous: the resonance conditions are inconsistent")
    (values,) = sol
    free = set().union(*[v.free_symbols for v in values]) & set(theta)
    return [sp.expand(v.xreplace({f: 0 for f in free})) for v in values]


def slow_flow_system(res: MMSResult, name: str, description: str) -> tuple[System, list]:
    """The Cartesian slow flow x_k + i y_k = A_k exp(-i theta_k tau) as a System, and its coefficients."""
    p = res.problem
    coeffs, equations = name_coefficients(res)
    thetas = frame_frequencies(res, equations)
    n = len(res.amplitudes)
    xs = sp.symbols(f"x1:{n + 1}", real=True)
    ys = sp.symbols(f"y1:{n + 1}", real=True)
    theta_syms = [sp.Symbol(f"theta{k + 1}", real=True) for k in range(n)]
    W = [x + sp.I * y for x, y in zip(xs, ys)]
    sub = {a: w for a, w in zip(res.amplitudes, W)}
    sub |= {ab: sp.conjugate(w) for ab, w in zip(res.conjugates, W)}
    sub |= {x: 1 for x, _, _ in res.detunings} | {xb: 1 for _, xb, _ in res.detunings}
    rhs = []
    for k, eq in enumerate(equations):  # (x_k + i y_k)' = exp(-i theta_k tau) A_k' - i theta_k (x_k + i y_k)
        rhs += list(real_imag(eq.xreplace(sub) - sp.I * theta_syms[k] * W[k]))
    states = tuple(v for pair in zip(xs, ys) for v in pair)  # (x1, y1, x2, y2): the paper's (x, y, z, w)
    derived = (
        tuple(p.derived)
        + tuple(res.intermediates)
        + tuple(zip(theta_syms, thetas))
        + tuple((sp.Symbol(c.name, real=True), c.expression) for c in coeffs)
        + tuple(row_terms(res))
    )
    labels = ("x", "y", "z", "w") if n == 2 else tuple(map(str, states))
    system = System(
        name=name,
        description=description,
        time=p.time,
        states=states,
        state_labels=labels,
        parameters=p.parameters,
        derived=derived,
        rhs=tuple(rhs),
        time_rate=p.time_rate,
        starts={"small": tuple(sp.Rational(1, 100) for _ in states)},
    )
    return system, coeffs
