"""The derivation's side of every audited quantity, as numbers at a parameter point.

The first-order terms and the named coefficients come from the multiple-scales engine (the
paper variant, derive/models/pd_mms.py). The paper's R and S terms are the coefficients of each
equation row's secular terms before the projection on the left eigenvector: with the row-i
secular part a_i D2A_k + sum_m b_im m, the paper's J = L/(omega_k L_k1), L = psi . R (appendix)
means R_i1 = a_i/(i omega_k) (each row's sign as the paper's, R11 = -2 (M0 phi1)_1), and per monomial b_im = R_i,b + i R_i,a where (-J_a + i J_b) is the
coefficient's pair (eq. 24); the A2, A1 and forcing terms carry the factors i (i E1 + E2)^2,
i (-i E1 + E2)^2 and i (i E1 + E2)^3 of eq. 24-27.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from robochaos.derive.mms.engine import solve
from robochaos.derive.mms.forms import name_coefficients
from robochaos.derive.mms.harmonic import to_sympy
from robochaos.derive.models import pd_mms

# paper name -> (mode, monomial, part) of the row secular coefficients; part "a" = Im b, "b" = Re b,
# "1" = the D2A_k coefficient / (i omega_k), "c2"/"c3" = b / (i E1 + E2)^2 or ^3, "c2b" = b / (-i E1 + E2)^2
_ROW_TERMS = {
    1: {"1": ("D2A1", "1"), "21": ("A1", "a"), "22": ("A1", "b"), "23": ("A1**2*Ab1", "b"), "24": ("A1*A2*Ab2", "b"),
        "3": ("A2*X2", "c2"), "4": ("X1", "c3")},
    2: {"1": ("D2A2", "1"), "21": ("A2", "a"), "22": ("A2", "b"), "23": ("A1*Ab1*A2", "b"), "24": ("A2**2*Ab2", "b"),
        "3": ("A1*Xb2", "c2b")},
}


@lru_cache(maxsize=2)
def derivation(variant: str = "paper"):
    """(MMSResult, [(symbol, expression)] of every derived quantity in evaluation order)."""
    res = solve(pd_mms.problem(variant))
    prob = res.problem
    chain = list(prob.derived) + list(res.intermediates)
    coeffs, _ = name_coefficients(res)
    chain += [(sp.Symbol(c.name, real=True), c.expression) for c in coeffs]
    E1, E2 = pd_mms.robot_mms.E1, pd_mms.robot_mms.E2
    for k, table in _ROW_TERMS.items():
        letter = "R" if k == 1 else "S"
        w = [s for s, _ in res.intermediates if s.name == f"omega{k}"][0]
        for row in (0, 1):
            sec = sp.expand(to_sympy(res.records[-1].secular[k - 1][row]))
            gens = [sp.Symbol(n) for n in ("A1", "A2", "Ab1", "Ab2", "X1", "X2", "Xb1", "Xb2", f"D2A{k}")]
            gens = [g for g in sec.free_symbols if g.name in {x.name for x in gens}]
            poly = sp.Poly(sec, *gens)
            for idx, (mono_text, part) in table.items():
                mono = sp.sympify(mono_text, locals={g.name: g for g in gens})
                b = -poly.coeff_monomial(mono)   # the paper's sign: R11 = -2 (M0 phi1)_1
                value = {"1": b / (sp.I * w), "a": sp.im(b), "b": sp.re(b),
                         "c2": b / (sp.I * E1 + E2)**2, "c3": b / (sp.I * E1 + E2)**3,
                         "c2b": b / (-sp.I * E1 + E2)**2}[part]
                chain.append((sp.Symbol(f"{letter}{row + 1}{idx}", real=True), value))
        # the projection on the derivation's own left eigenvector (1, c2k), scaled as the paper's
        # weights (Kpn - omega_k^2, (1 + P2 P3) omega_k^2): L = (Kpn - omega_k^2)(R_1 + c2k R_2)
        c2 = [s for s, _ in res.intermediates if s.name == f"c2{k}"][0]
        kpn = [p for p, _ in prob.derived if p.name == "Kpn"][0]
        for idx in table:
            r1, r2 = sp.Symbol(f"{letter}1{idx}", real=True), sp.Symbol(f"{letter}2{idx}", real=True)
            chain.append((sp.Symbol(f"L{k}{idx}", real=True), (kpn - w**2) * (r1 + c2 * r2)))
    return res, chain


def evaluate(chain, params: dict) -> dict:
    """Every quantity of the chain at `params` (the model's physical parameters), as Python numbers."""
    values = {sp.Symbol(k, real=True) if not isinstance(k, sp.Symbol) else k: v for k, v in params.items()}
    by_name = {s.name: v for s, v in values.items()}
    for s, expr in chain:
        subs = {f: by_name[f.name] for f in expr.free_symbols}
        v = complex(expr.xreplace(subs).evalf(30))
        by_name[s.name] = v.real if abs(v.imag) <= 1e-13 * max(1.0, abs(v)) else v
    return by_name


_MONOMIAL_TEXT = {"A1": "A1", "A2": "A2", "A1**2*Ab1": "|A1|^2 A1", "A1*A2*Ab2": "|A2|^2 A1", "A1*Ab1*A2": "|A1|^2 A2",
                  "A2**2*Ab2": "|A2|^2 A2", "A2*X2": "A2 e^{2 i sigma1 T1}", "A1*Xb2": "A1 e^{-2 i sigma1 T1}",
                  "X1": "e^{3 i sigma1 T1}", "D2A1": "D2 A1", "D2A2": "D2 A2"}


def derived_form(name: str) -> str:
    """What the derivation's counterpart of a printed name is, in words."""
    for k, table in _ROW_TERMS.items():
        letter = "R" if k == 1 else "S"
        for row in (1, 2):
            for idx, (mono, part) in table.items():
                if name == f"{letter}{row}{idx}":
                    what = {"1": "coefficient / (i omega{k})", "a": "Im of the coefficient", "b": "Re of the coefficient",
                            "c2": "coefficient / (i E1 + E2)^2", "c3": "coefficient / (i E1 + E2)^3",
                            "c2b": "coefficient / (-i E1 + E2)^2"}[part].format(k=k)
                    return f"row {row}, mode {k} secular terms at order eps^3: {what} of {_MONOMIAL_TEXT[mono]}"
        for idx in table:
            if name == f"L{k}{idx}":
                return f"(Kpn - omega{k}^2)({letter}1{idx} + c2{k} {letter}2{idx}): the left-eigenvector projection"
    return ""
