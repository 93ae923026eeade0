"""Expand and order the equations (eq. 14-15): polynomial in the states, powers of epsilon,
and the forcing as exponentials exp(i m Omega_f tau).

The states are scaled by epsilon (q = eps q0 + ..., eq. 12) and the trigonometric functions of
the states expanded by Taylor series to the order of the expansion (which the paper does by
hand in eq. 14: cos -> 1 - q^2/2, sin -> q); declared symbols get their powers of epsilon.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .problem import MMSError, MMSProblem

eps = sp.Symbol("epsilon", positive=True)
Z = sp.Symbol("Z")  # exp(i Omega_f tau)
Zi = sp.Symbol("Zi")  # exp(-i Omega_f tau)


@dataclass(frozen=True)
class Term:
    """coefficient * eps^order * prod(state_j^powers_j) * exp(i m Omega_f tau)."""

    order: int
    powers: tuple
    m: int
    coefficient: sp.Expr


def _scale(expr, powers, symbols):
    return expr.xreplace({s: eps ** powers[s] * s for s in symbols})


def _exponential_form(expr, problem: MMSProblem, where: str):
    """Replace sin/cos(k Omega_f tau) by exponentials in Z; refuse any other time dependence."""
    tau = problem.time
    subs = {}
    for f in expr.atoms(sp.sin, sp.cos):
        if tau not in f.free_symbols:
            continue
        k = sp.simplify(f.args[0] / (problem.forcing_frequency * tau))
        if not (k.is_Integer):
            raise MMSError(
                f"{where}: `{f}` is not a sine or cosine of an integer multiple of the forcing "
                f"frequency {problem.forcing_frequency} times {tau}"
            )
        k = int(k)
        zk, zik = (Z**k, Zi**k) if k >= 0 else (Zi**-k, Z**-k)
        subs[f] = (zk - zik) / (2 * sp.I) if isinstance(f, sp.sin) else (zk + zik) / 2
    out = sp.expand(expr.xreplace(subs))
    if tau in out.free_symbols:
        bad = [
            a
            for a in sp.preorder_traversal(out)
            if getattr(a, "free_symbols", set()) and tau in a.free_symbols and not a.is_Add and not a.is_Mul
        ]
        raise MMSError(f"{where}: the time {tau} enters other than through sin/cos of the forcing, in `{bad[0]}`")
    return out


def _non_polynomial_atom(expr, states):
    """The first sub-expression of `expr` that is not analytic at the origin of the states."""
    zero = {x: 0 for x in states}
    for a in sp.preorder_traversal(expr):
        if not (getattr(a, "free_symbols", set()) & set(states)) or a.is_Symbol or a.is_Add or a.is_Mul:
            continue
        if isinstance(a, sp.Pow):
            if not a.exp.is_Integer and a.base.xreplace(zero) == 0:
                return a
            if a.exp.is_Integer and a.exp < 0 and a.base.xreplace(zero) == 0:
                return a
        elif isinstance(a, (sp.Abs, sp.sign, sp.Piecewise, sp.Min, sp.Max, sp.floor, sp.ceiling, sp.Heaviside)):
            return a
        elif isinstance(a, sp.Function) and not a.xreplace(zero).is_finite:
            return a
    return None


def expand_problem(problem: MMSProblem) -> tuple[list[list[Term]], list[str]]:
    """Each equation as a list of ordered terms, up to eps^problem.order; and a warning per
    equation naming the terms that the states alone would keep but the ordering's powers of
    epsilon push past that order (they are left out, never silently)."""
    K = problem.order
    states = problem.states
    ordering = problem.ordering
    state_syms = [s for s in ordering.powers if s not in ordering.forcing_only]
    free_syms = [s for s in ordering.powers if s not in ordering.state_only]
    zero = {s: 0 for s in states}
    out, warnings = [], []
    for i, E in enumerate(problem.equations, 1):
        where = f"equation {i}"
        bad = _non_polynomial_atom(E, states)
        if bad is not None:
            raise MMSError(
                f"{where}: `{bad}` has no Taylor expansion in the states; the engine needs "
                "expressions analytic at the origin"
            )
        for s in ordering.powers:
            if not E.is_polynomial(s):
                raise MMSError(
                    f"{where}: the ordered symbol `{s}` enters non-polynomially; it cannot carry a power of epsilon"
                )
        free = E.xreplace(zero)
        state_part = E - free
        scaled = state_part.xreplace({s: eps * s for s in states})
        series = sp.series(scaled, eps, 0, K + 1).removeO()
        total = sp.expand(
            _scale(sp.expand(series), ordering.powers, state_syms) + _scale(sp.expand(free), ordering.powers, free_syms)
        )
        total = _exponential_form(total, problem, where)
        poly = sp.Poly(total, eps, *states, Z, Zi, domain="EX")
        terms, pushed = [], []
        for monom, coeff in poly.terms():
            n, powers, a, b = monom[0], monom[1:-2], monom[-2], monom[-1]
            if n > K:
                if sum(powers) <= K:  # within the expansion by its states: the ordering pushed it out
                    harmonic = f"*exp({a - b}*I*Omega_f*tau)" if a != b else ""
                    pushed.append(
                        f"{sp.sstr(coeff * sp.Mul(*[s**p for s, p in zip(states, powers)]))}{harmonic} (at eps^{n})"
                    )
                continue
            if n == 0:
                term = coeff * sp.Mul(*[s**p for s, p in zip(states, powers)])
                raise MMSError(
                    f"{where}: the term `{term}` is left unordered (order eps^0); give one of its symbols "
                    f"a power of epsilon in the ordering (ordered: {', '.join(map(str, ordering.powers))})"
                )
            terms.append(Term(n, tuple(powers), a - b, sp.expand(coeff)))
        if any(not c.coefficient.is_polynomial(*states) for c in terms):
            raise MMSError(f"{where}: the expansion is not polynomial in the states")
        out.append(sorted(terms, key=lambda t: (t.order, t.powers, t.m, str(t.coefficient))))
        if pushed:
            warnings.append(
                f"{where}: {len(pushed)} term(s) left out of the expansion to eps^{K}, pushed past it by the "
                f"ordering's powers of epsilon: {'; '.join(sorted(pushed))}. If that is not meant: the states "
                "already carry eps here (q = eps q0 + ...), so an ordering taken over from Nayfeh's convention "
                "(u = O(1), the cubic coefficient at eps) is too high (docs/mms.md has the translation)"
            )
    return out, warnings
