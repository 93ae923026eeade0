"""Truncated epsilon-series of harmonic sums: the bookkeeping of the method of multiple scales.

A `Series` is sum over (n, nu) of eps^n c_{n,nu} exp(i nu.f T0), with nu an integer vector over
the fast frequencies f = (omega_1, ..., omega_M, Omega_f) and coefficients c that depend on the
slow times only through amplitude symbols (A_k, their conjugates Ab_k) and detuning
exponentials X_j = exp(i sigma_j T_p). d/dtau = D0 + eps D1 + eps^2 D2 + ... (eq. 13) acts on it
through a `SlowCalculus`, which knows D0 (multiply by i nu.f) and the chain rule for D_p.

The coefficients are symengine expressions: the expansion is the hot loop of `make derive`
and symengine expands products far faster than sympy. They enter and leave as sympy through the
derivation's `SymbolTable` (symengine keeps a symbol's name, not its assumptions).
"""

from __future__ import annotations

from collections import defaultdict

import symengine as se
import sympy as sp

from ..system import SystemDefinitionError

_j = sp.Symbol("imaginary_unit", real=True)
J = se.Symbol("imaginary_unit")  # i, as a symbol: symengine cannot substitute I -> -I
_J_POWERS = 7  # products of three factors linear in J, times D0's J, stay below J^7


class SymbolTable:
    """The sympy symbols of one derivation by name, with their assumptions: symengine keeps names
    only, so every conversion back goes through the table of the derivation it belongs to (one per
    derivation, so two can run side by side)."""

    def __init__(self):
        self._by_name: dict = {}

    def to_engine(self, expr):
        """sympy -> symengine, with i as the symbol J."""
        expr = sp.sympify(expr)
        for s in expr.free_symbols:
            old = self._by_name.setdefault(s.name, s)
            if old != s:
                raise SystemDefinitionError(
                    f"two different symbols are named `{s.name}` ({old.assumptions0} and {s.assumptions0})"
                )
        return se.sympify(expr.xreplace({sp.I: _j}))

    def to_sympy(self, expr):
        """symengine -> sympy, J back to I and every symbol with its assumptions."""
        out = sp.sympify(expr._sympy_() if hasattr(expr, "_sympy_") else expr)
        table = {s: self._by_name.get(s.name, s) for s in out.free_symbols}
        table[sp.Symbol("imaginary_unit")] = sp.I
        return out.xreplace(table)

    def real_imag(self, expr):
        """(Re, Im) of a sympy expression polynomial in I over real symbols."""
        re, im = split_j(self.to_engine(expr))
        return self.to_sympy(re), self.to_sympy(im)


def split_j(e):
    """(re, im) of an expanded symengine expression polynomial in J (J^2 = -1)."""
    e = se.expand(e)
    re = im = se.Integer(0)
    for n in range(_J_POWERS):
        c = e.coeff(J, n) if n else e.coeff(J, 0)
        if c == 0:
            continue
        sign = -1 if (n // 2) % 2 else 1
        if n % 2:
            im += sign * c
        else:
            re += sign * c
    return se.expand(re), se.expand(im)


def reduce_j(e):
    re, im = split_j(e)
    return re + J * im


def conjugate(e, swap):
    """Complex conjugate: J -> -J and each complex symbol to its conjugate symbol."""
    return reduce_j(e.subs({J: -J, **swap}))


def by_monomial(e, gens):
    """{exponent tuple: coefficient} of an expanded symengine expression in the generators."""
    out = {}
    gens = list(gens)
    index = {g: i for i, g in enumerate(gens)}
    terms = se.expand(e)
    for term in terms.args if isinstance(terms, se.Add) else [terms]:
        if term == 0:
            continue
        exps = [0] * len(gens)
        coeff = se.Integer(1)
        for f in term.args if isinstance(term, se.Mul) else [term]:
            base, ex = f.args if isinstance(f, se.Pow) else (f, 1)
            if base in index and (isinstance(ex, int) or ex.is_Integer):
                exps[index[base]] += int(ex)
            else:
                coeff *= f
        key = tuple(exps)
        out[key] = out.get(key, se.Integer(0)) + coeff
    return out


class SlowCalculus:
    """The derivative rules: fast frequencies and D_p of each slow symbol (symengine)."""

    def __init__(self, frequencies, order, symbols: SymbolTable):
        self.frequencies = tuple(frequencies)
        self.order = order
        self.rules = {}  # symbol -> {p: D_p symbol}
        self._engine_omega = {}
        self._symbols = symbols

    def set_rule(self, symbol, p, value):
        self.rules.setdefault(self._symbols.to_engine(symbol), {})[p] = self._symbols.to_engine(value)

    def slow_derivative(self, c, p):
        """D_p c by the chain rule over the slow symbols in c (symengine in and out)."""
        out = se.Integer(0)
        for s in c.free_symbols & set(self.rules):
            d = self.rules[s].get(p)
            if d is not None and d != 0:
                out += se.diff(c, s) * d
        return out

    def omega(self, nu):
        return sum((k * f for k, f in zip(nu, self.frequencies)), sp.Integer(0))

    def engine_omega(self, nu):
        if nu not in self._engine_omega:
            self._engine_omega[nu] = self._symbols.to_engine(self.omega(nu))
        return self._engine_omega[nu]


class Series:
    """eps^n exp(i nu.f T0) terms up to eps^order, symengine coefficients."""

    def __init__(self, terms=None, order=3):
        self.order = order
        self.terms = {k: v for k, v in (terms or {}).items() if v != 0 and k[0] <= order}

    @classmethod
    def constant(cls, value, order, n, nu):
        """value (symengine) * eps^n * exp(i nu.f T0)."""
        return cls({(n, tuple(nu)): value}, order)

    def __mul__(self, other):
        out = defaultdict(lambda: se.Integer(0))
        for (n1, nu1), c1 in self.terms.items():
            for (n2, nu2), c2 in other.terms.items():
                if n1 + n2 <= self.order:
                    out[(n1 + n2, tuple(a + b for a, b in zip(nu1, nu2)))] += c1 * c2
        return Series({k: reduce_j(v) for k, v in out.items()}, self.order)

    def d_dtau(self, calc: SlowCalculus):
        """(D0 + eps D1 + eps^2 D2 + ...) applied term by term."""
        out = defaultdict(lambda: se.Integer(0))
        for (n, nu), c in self.terms.items():
            out[(n, nu)] += J * calc.engine_omega(nu) * c
            for p in range(1, self.order - n + 1):
                d = calc.slow_derivative(c, p)
                if d != 0:
                    out[(n + p, nu)] += d
        return Series({k: reduce_j(v) for k, v in out.items()}, self.order)

    def at_order(self, n):
        """{nu: coefficient} of the eps^n terms (symengine)."""
        return {nu: c for (m, nu), c in self.terms.items() if m == n}
