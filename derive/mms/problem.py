"""What the multiple-scales engine is asked to do: equations, ordering, resonances.

An `MMSProblem` is an N-degree-of-freedom system written as residuals E_i(q, q', q'', tau) = 0
(for a robot, M(q) q'' + C(q, q') - torque; any N >= 1, natural frequencies in closed form for
N <= 2 and as roots of the characteristic polynomial above), plus the declared ordering of its terms in epsilon
(eq. 15) and the resonance conditions that make terms near-secular (eq. 22).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..system import Parameter, SystemDefinitionError
from .naming import Naming

FORCING = sp.Symbol("Omega_f", positive=True)  # the forcing frequency, in resonance relations


def omega(k: int) -> sp.Symbol:
    """The k-th natural frequency (1-based, highest first), in resonance relations."""
    return sp.Symbol(f"omega{k}", positive=True)


class MMSError(SystemDefinitionError):
    """A problem the engine cannot handle; the message names the term."""


@dataclass(frozen=True)
class Ordering:
    """Powers of epsilon given to symbols (eq. 15), and where they apply.

    `forcing_only`: symbols scaled only in the state-free (forcing) terms; `state_only`: only in
    terms that contain a state. The paper orders Kvn at eps^2 in the damping term but leaves it
    at eps^0 inside the forcing (state_only), and the forcing amplitudes at eps^1 (forcing_only).
    """

    name: str
    powers: dict
    forcing_only: frozenset = frozenset()
    state_only: frozenset = frozenset()
    description: str = ""


@dataclass(frozen=True)
class Resonance:
    """relation.lhs - relation.rhs = scale * eps^order * detuning, over omega(k) and FORCING.

    `order` defaults to 2, the order of the first secular terms of a cubic system (weak damping
    and soft forcing at eps^2, eps^3): the detuning enters there and, in an expansion carried
    further, its cross terms with damping and amplitude enter the higher orders. (Tying it to the
    last order instead would, at order 5, put the detuning at eps^4 and drop those cross terms.)
    `scale` reproduces the paper's 3 eps sigma1.
    """

    relation: sp.Eq
    detuning: sp.Symbol
    scale: sp.Expr = sp.Integer(1)
    order: int = 2


@dataclass(frozen=True)
class MMSProblem:
    name: str
    description: str
    time: sp.Symbol
    coordinates: tuple
    velocities: tuple
    accelerations: tuple
    equations: tuple
    parameters: tuple
    derived: tuple
    forcing_frequency: sp.Expr
    ordering: Ordering
    resonances: tuple = ()
    combine_resonances: bool = True
    order: int = 3
    forcing_factor: sp.Expr | None = None  # a complex scalar the order-1 forcing is a real vector times
    time_rate: sp.Expr = sp.Integer(1)
    notes: str = field(default="")
    # how the slow flow's coefficients are named (derive/mms/naming.py): the paper's J convention by
    # default; the robots' paper variants add the appendix's per-row terms (derive/models/appendix_rows.py)
    naming: Naming = field(default_factory=Naming)

    def __post_init__(self):
        n = len(self.coordinates)
        if not (len(self.velocities) == len(self.accelerations) == len(self.equations) == n):
            raise MMSError("coordinates, velocities, accelerations and equations must have the same length")
        if n < 1:
            raise MMSError("a problem needs at least one degree of freedom")
        if self.order < 3:
            raise MMSError(
                f"the expansion order must be at least 3 (the first order with cubic terms), got {self.order}"
            )
        object.__setattr__(
            self, "parameters", tuple(p if isinstance(p, Parameter) else Parameter(*p) for p in self.parameters)
        )
        known = {omega(k + 1) for k in range(n)} | {FORCING}
        for r in self.resonances:
            if not isinstance(r.relation, sp.Equality):
                raise MMSError(f"a resonance condition must be a sympy Eq, got {r.relation!r}")
            unknown = sorted(str(s) for s in r.relation.free_symbols - known)
            if unknown:
                raise MMSError(
                    f"resonance condition {r.relation} names unknown frequency {', '.join(unknown)}; "
                    f"allowed: {', '.join(sorted(map(str, known)))}"
                )
            if not (isinstance(r.order, int) and 1 <= r.order < self.order):
                raise MMSError(f"resonance {r.relation}: detuning order must be in 1..{self.order - 1}, got {r.order}")

    @property
    def states(self):
        return (*self.coordinates, *self.velocities, *self.accelerations)
