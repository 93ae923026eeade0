"""Truncated epsilon-series of harmonic sums: the bookkeeping of the method of multiple scales.

A `Series` is sum over (n, nu) of eps^n c_{n,nu} exp(i nu.f T0), with nu an integer vector over
the fast frequencies f = (omega_1, ..., omega_M, Omega_f) and coefficients c that depend on the
slow times only through amplitude symbols (A_k, their conjugates Ab_k) and detuning
exponentials X_j = exp(i sigma_j T_p). d/dtau = D0 + eps D1 + eps^2 D2 + ... (eq. 13) acts on it
through a `SlowCalculus`, which knows D0 (multiply by i nu.f) and the chain rule for D_p.
"""
from __future__ import annotations

from collections import defaultdict

import sympy as sp


class SlowCalculus:
    """The derivative rules: fast frequencies and D_p of each slow symbol."""

    def __init__(self, frequencies, order):
        self.frequencies = tuple(frequencies)
        self.order = order
        self.rules = {}  # symbol -> {p: D_p symbol}

    def set_rule(self, symbol, p, value):
        self.rules.setdefault(symbol, {})[p] = value

    def slow_derivative(self, c, p):
        """D_p c by the chain rule over the slow symbols in c."""
        out = sp.Integer(0)
        for s in c.free_symbols & set(self.rules):
            d = self.rules[s].get(p)
            if d is not None and d != 0:
                out += sp.diff(c, s) * d
        return out

    def omega(self, nu):
        return sum((k * f for k, f in zip(nu, self.frequencies)), sp.Integer(0))


class Series:
    """eps^n exp(i nu.f T0) terms up to eps^order."""

    def __init__(self, terms=None, order=3):
        self.order = order
        self.terms = {k: v for k, v in (terms or {}).items() if v != 0 and k[0] <= order}

    @classmethod
    def constant(cls, value, dim, order, n=0, nu=None):
        nu = tuple(nu) if nu is not None else (0,) * dim
        return cls({(n, nu): sp.sympify(value)}, order)

    def __add__(self, other):
        out = defaultdict(lambda: sp.Integer(0), self.terms)
        for k, v in other.terms.items():
            out[k] += v
        return Series(dict(out), self.order)

    def scale(self, factor, shift=0):
        """factor * eps^shift * self."""
        return Series({(n + shift, nu): factor * c for (n, nu), c in self.terms.items()}, self.order)

    def __mul__(self, other):
        out = defaultdict(lambda: sp.Integer(0))
        for (n1, nu1), c1 in self.terms.items():
            for (n2, nu2), c2 in other.terms.items():
                if n1 + n2 <= self.order:
                    out[(n1 + n2, tuple(a + b for a, b in zip(nu1, nu2)))] += c1 * c2
        return Series({k: sp.expand(v) for k, v in out.items()}, self.order)

    def d_dtau(self, calc: SlowCalculus):
        """(D0 + eps D1 + eps^2 D2 + ...) applied term by term."""
        out = defaultdict(lambda: sp.Integer(0))
        for (n, nu), c in self.terms.items():
            out[(n, nu)] += sp.I * calc.omega(nu) * c
            for p in range(1, self.order - n + 1):
                d = calc.slow_derivative(c, p)
                if d != 0:
                    out[(n + p, nu)] += d
        return Series({k: sp.expand(v) for k, v in out.items()}, self.order)

    def at_order(self, n):
        """{nu: coefficient} of the eps^n terms."""
        return {nu: c for (m, nu), c in self.terms.items() if m == n}
