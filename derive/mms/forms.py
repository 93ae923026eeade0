"""From complex amplitude equations to named coefficients and a real slow flow (eq. 24-28).

Each amplitude equation A_k' = sum_mu c_mu mu (mu a monomial in the amplitudes, their
conjugates and the detuning exponentials) gets its coefficients named by the problem's `naming`
(derive/mms/naming.py; by default the paper's convention c_mu = -J_a + i J_b, eq. 24:
A1(-J121 + i J122) ...). In the rotating frame
A_k = (x_k + i y_k) exp(i theta_k tau), with theta chosen so that every exponential cancels, the
slow flow is autonomous (eq. 27, 28); it is returned as a `System`, so the same templates,
build and numerics serve it as the full equations.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..system import System
from .engine import MMSResult
from .harmonic import by_monomial, split_j
from .problem import MMSError


@dataclass(frozen=True)
class Coefficient:
    """One named real coefficient: J = sign * Re or Im of the coefficient of `monomial` in mode k's equation."""

    name: str
    mode: int
    monomial: sp.Expr
    part: str  # "re" or "im"
    expression: sp.Expr


def name_coefficients(res: MMSResult) -> tuple[list[Coefficient], list]:
    """Named real coefficients of every amplitude equation, and the equations rewritten in them."""
    slow = [x for x, _, _ in res.detunings] + [xb for _, xb, _ in res.detunings]
    gens = [*res.amplitudes, *res.conjugates, *slow]
    naming = res.problem.naming
    coeffs, rewritten = [], []
    for k, eq in enumerate(res.amplitude_equations):
        terms = by_monomial(res.symbols.to_engine(eq), [res.symbols.to_engine(g) for g in gens])
        total = sp.Integer(0)
        for monom, c in sorted(terms.items(), key=lambda t: str(t[0])):
            mono = sp.Mul(*[g**e for g, e in zip(gens, monom)])
            re, im = (res.symbols.to_sympy(part) for part in split_j(c))
            names = naming.names(k, mono, res)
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
            cr, ci = res.symbols.real_imag(sp.Mul(*[f for f in sp.Mul.make_args(term) if f not in phases]))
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
        rhs += list(res.symbols.real_imag(eq.xreplace(sub) - sp.I * theta_syms[k] * W[k]))
    states = tuple(v for pair in zip(xs, ys) for v in pair)  # (x1, y1, x2, y2): the paper's (x, y, z, w)
    derived = (
        tuple(p.derived)
        + tuple(res.intermediates)
        + tuple(zip(theta_syms, thetas))
        + tuple((sp.Symbol(c.name, real=True), c.expression) for c in coeffs)
        + tuple(p.naming.extra_terms(res))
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
        amplitudes=tuple((f"a{k + 1}", (x, y)) for k, (x, y) in enumerate(zip(xs, ys))),  # eq. 26's a_k = |A_k|
    )
    return system, coeffs
