"""One printed formula: where it is, its text, and its readings as sympy expressions.

A reading is one way to parse the printed text (`1/2L_q3` is 1/(2 Lq3) or Lq3/2); the first one
is the literal reading. Expressions use the paper's symbols (`sym`): the model's P1, P2, P3, Kpn,
Kvn, Af1, Af2 and the names of the other printed terms, so that a recipe (J = L/(omega L11),
L = R (...) + R (...)) can be evaluated from its printed parts.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..models import robot2r as r

_BASE = {s.name: s for s in (r.P1, r.P2, r.P3, r.Kpn, r.Kvn, r.Af1, r.Af2, r.Sn)}


def sym(names: str):
    """Symbols by name: the model's base parameters, or real symbols for the paper's other terms."""
    out = [_BASE.get(n) or sp.Symbol(n, real=True) for n in names.split()]
    return out[0] if len(out) == 1 else out


@dataclass(frozen=True)
class Printed:
    name: str  # the paper's name: J121, R11, omega1, ...
    where: str  # equation or appendix block
    text: str  # as printed (the paper's LaTeX, typos kept)
    readings: dict  # reading -> expression; the first is the literal one
    compare: str = ""  # what the derivation's counterpart is, when not the quantity of the same name
    note: str = ""
    edits: dict = field(default_factory=dict)  # label -> expression: candidate corrections to test

    @property
    def literal(self) -> sp.Expr:
        return next(iter(self.readings.values()))
