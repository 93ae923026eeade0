"""How a slow flow's coefficients are named: the hook a model supplies (`MMSProblem.naming`).

The default, for any system, is the convention of the paper's eq. 24-25: the coefficient c of a
monomial in A_k' is written c = -J_a + i J_b, with A_k (J_k21, J_k22), |A_l|^2 A_k (J_k2(2+l)),
a cross-mode A_l X (J_k31, J_k32), the direct forcing X (J_k4r, J_k4); other monomials by their
label (Jr1_A2Ab2X1, Ji1_...). A model that wants more (the robots name the appendix's per-row
terms, derive/models/appendix_rows.py) subclasses it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import sympy as sp

if TYPE_CHECKING:
    from .engine import MMSResult


def label(monomial, res: MMSResult) -> str:
    """A short label of a monomial: A1^2 Ab1 -> 'A1^2Ab1'."""
    parts = []
    for s in (*res.amplitudes, *res.conjugates, *[x for x, _, _ in res.detunings], *[xb for _, xb, _ in res.detunings]):
        d = sp.degree(monomial, s)
        if d:
            parts.append(f"{s}" + (f"^{d}" if d > 1 else ""))
    return "".join(parts) or "1"


@dataclass(frozen=True)
class Naming:
    """The default naming (module docstring); override `index` or `names` to rename, `extra_terms`
    to add named quantities to the slow flow's constants."""

    def index(self, k: int, monomial, res: MMSResult):
        """(middle index, (index of the real part or None, of the imaginary part)) of a monomial of
        mode k's equation, or None for a monomial named by its label."""
        A, Ab = res.amplitudes, res.conjugates
        n = len(A)
        if monomial == A[k]:
            return "2", ("1", "2")  # A_k(-J_k21 + i J_k22)
        for l in range(n):  # i J_k2(3+l) |A_(l+1)|^2 A_k: J123 |A1|^2, J124 |A2|^2 in A1'; J223, J224 in A2'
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

    def names(self, k: int, monomial, res: MMSResult) -> tuple[str, str]:
        """The names of -Re and Im of the coefficient of `monomial` in mode k's equation."""
        found = self.index(k, monomial, res)
        if found is None:
            tag = label(monomial, res)
            return f"Jr{k + 1}_{tag}", f"Ji{k + 1}_{tag}"
        mid, (a, b) = found
        return (f"J{k + 1}{mid}{a}" if a else f"Jr{k + 1}_{label(monomial, res)}", f"J{k + 1}{mid}{b}")

    def extra_terms(self, res: MMSResult) -> list[tuple]:
        """(symbol, expression) of further named quantities, in evaluation order: none by default."""
        return []
