"""The derivation's side of every audited quantity, as numbers at a parameter point.

Everything comes from the multiple-scales engine's paper variant (derive/models/pd_mms.py): the
first-order terms, the named coefficients J, and the appendix's intermediate terms R, S (each
equation row's secular coefficients before the projection), L (the projections) and D (the
weights of the left eigenvector), named by derive/mms/forms.py `row_terms`.
"""
from __future__ import annotations

import re
from functools import lru_cache

import sympy as sp

from robochaos.derive.models import pd_mms


@lru_cache(maxsize=2)
def derivation(variant: str = "paper"):
    """(MMSResult, [(symbol, expression)] of every derived quantity in evaluation order)."""
    system, _, res = pd_mms.slow_flow(variant)
    return res, list(system.derived)


def evaluate(chain, params: dict) -> dict:
    """Every quantity of the chain at `params` (the model's physical parameters), as Python numbers."""
    by_name = dict(params)
    for s, expr in chain:
        expr = sp.sympify(expr)
        v = complex(expr.xreplace({f: sp.sympify(by_name[f.name]) for f in expr.free_symbols}).evalf(30))
        by_name[s.name] = v.real if abs(v.imag) <= 1e-13 * max(1.0, abs(v)) else v
    return by_name


_PART = {"1": "the D2 A_k coefficient / (i omega_k)", "21": "Im of the A_k coefficient", "22": "Re of the A_k coefficient",
         "23": "Re of the |A1|^2 A_k coefficient", "24": "Re of the |A2|^2 A_k coefficient",
         "3": "the cross-mode coefficient / (i E1 + E2)^2 (mode 1) or (-i E1 + E2)^2 (mode 2)",
         "4": "the forcing coefficient / (i E1 + E2)^3"}


def derived_form(name: str) -> str:
    """What the derivation's counterpart of a printed intermediate name is, in words."""
    m = re.fullmatch(r"([RS])([12])(\d+)", name)
    if m:
        mode = 1 if m.group(1) == "R" else 2
        return f"row {m.group(2)} of mode {mode}'s secular terms at order eps^3: {_PART.get(m.group(3), m.group(3))}"
    m = re.fullmatch(r"L([12])(\d+)", name)
    if m:
        k, letter = m.group(1), "R" if m.group(1) == "1" else "S"
        return f"D{k}1 ({letter}1{m.group(2)} + c2{k} {letter}2{m.group(2)}): the left-eigenvector projection"
    return ""
