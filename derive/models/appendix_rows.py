"""The appendix's naming of the robots' slow flows: the default coefficient names
(derive/mms/naming.py) and, added to the constants, the appendix's intermediate terms per equation
row (R, S for PD; Q, R for computed torque), the left eigenvector's weights and the projections.
Two degrees of freedom only: the paper's own bookkeeping, supplied by the robot models as their
problems' `naming`."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..mms.engine import MMSResult
from ..mms.naming import Naming, label
from ..mms.problem import FORCING, MMSError


def _forcing_power(monomial, res: MMSResult) -> int:
    """How many forcing harmonics a detuning monomial stands for (X1 of 3 Omega = omega1: 3; Xb: negative)."""
    total = 0
    for (x, xb, _), r in zip(res.detunings, res.problem.resonances):
        m = int(sp.expand(r.relation.lhs - r.relation.rhs).coeff(FORCING))
        total += m * (sp.degree(monomial, x) - sp.degree(monomial, xb))
    return total


def _row_tags(naming: Naming, k, mono, res: MMSResult) -> list[tuple[str, str]]:
    """(tag, part) naming row coefficient b of `mono` in mode k as the appendix does: part `im`/`re`
    of b, or `fre`/`fim` of b divided by the forcing factor's power (the paper's R13, R14)."""
    paper = naming.index(k, mono, res)
    if paper is None:
        tag = label(mono, res)
        return [(f"r_{tag}", "im"), (f"i_{tag}", "re")]
    mid, (a, b) = paper
    if mid == "2":
        return ([(f"2{a}", "im")] if a else []) + [(f"2{b}", "re")]
    tag = "3" if mid == "3" else "4"
    return [(tag, "fre"), (f"{tag}i", "fim")]


@dataclass(frozen=True)
class AppendixRows(Naming):
    """The default names, and the appendix's per-row terms with the given letters, one per mode."""

    letters: tuple = ("R", "S")

    def extra_terms(self, res: MMSResult) -> list[tuple]:
        """The paper's intermediate terms (appendix): per mode k and equation row i the secular
        coefficients before projection (R_i.. for mode 1 and S_i.. for mode 2 under PD), the weights
        D_k1, D_k2 of the left eigenvector and the projections L_k.. = D_k1 (R_1.. + c2k R_2..).

        With row i's secular part a_i D A_k + sum_m b_im m (signed as the paper's right-hand sides),
        J = L/(omega_k L_k1) (appendix) means R_i1 = a_i/(i omega_k) and b_im = R_i,b + i R_i,a for the
        pair (-J_a + i J_b); a detuned term is divided by the forcing factor to the power of the forcing
        harmonics it stands for ((i E1 + E2)^3 for e^{3 i sigma1 T1}, eq. 24). Two degrees of freedom only.
        """
        p = res.problem
        if len(res.amplitudes) != 2:
            raise MMSError(
                f"the appendix's row terms are defined for two degrees of freedom, not {len(res.amplitudes)}"
            )
        slow = [x for x, _, _ in res.detunings] + [xb for _, xb, _ in res.detunings]
        last = res.records[-1]
        defs = {s.name: s for s, _ in res.intermediates}
        out = []
        for k, letter in enumerate(self.letters):
            w, c2 = defs[f"omega{k + 1}"], defs[f"c2{k + 1}"]
            D = res.linear["K0"] - w**2 * res.linear["M0"]
            d1 = sp.Symbol(f"D{k + 1}1", real=True)
            out += [(d1, sp.expand(D[1, 1])), (sp.Symbol(f"D{k + 1}2", real=True), sp.expand(-D[1, 0]))]
            du = sp.Symbol(f"D{last.order - 1}A{k + 1}")
            gens = [*res.amplitudes, *res.conjugates, *slow, du]
            rows = {}
            for i in range(2):
                for monom, b in sp.Poly(-sp.expand(res.symbols.to_sympy(last.secular[k][i])), *gens).terms():
                    mono = sp.Mul(*[g**e for g, e in zip(gens, monom)])
                    if mono == du:
                        rows[("1", i)] = sp.expand(-sp.I * b / w)
                        continue
                    power = _forcing_power(mono, res)
                    if power and p.forcing_factor is not None:
                        f = p.forcing_factor if power > 0 else p.forcing_factor.xreplace({sp.I: -sp.I})
                        fb = f.xreplace({sp.I: -sp.I})
                        b = sp.expand(b * fb ** abs(power)) / sp.expand(f * fb) ** abs(power)
                    re, im = res.symbols.real_imag(sp.expand(b))
                    for tag, part in _row_tags(self, k, mono, res):
                        value = {"re": re, "im": im, "fre": re, "fim": im}[part]
                        if value != 0:
                            rows[(tag, i)] = value
            for (tag, i), value in sorted(rows.items()):
                out.append((sp.Symbol(f"{letter}{i + 1}{tag}", real=True), value))
            for tag in sorted({t for t, _ in rows}):
                r = [sp.Symbol(f"{letter}{i + 1}{tag}", real=True) if (tag, i) in rows else 0 for i in range(2)]
                out.append((sp.Symbol(f"L{k + 1}{tag}", real=True), d1 * (r[0] + c2 * r[1])))
        return out
