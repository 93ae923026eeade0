"""The 2R robot as an instance of the multiple-scales engine: what both controllers share.

Two variants (docs/mms.md):

- `paper`: the paper's choices (eq. 15, 22): the forcing amplitudes Af at eps wherever they appear
  (for computed torque also in the parametric (cos theta2 - 1) theta_d'' terms: the reading under
  which the paper's eq. 20 holds and its appendix's J15, J16 terms appear, docs/audit.md), Kvn at
  eps^2 in the state terms only (E2 = Kvn/2 stays in the forcing), and both
  resonance conditions 3 Omega = omega1 + 3 eps sigma1 and Omega = (omega1 - omega2)/2 + eps sigma1
  with one shared detuning, not combined. Together they imply omega2 = Omega - eps sigma1, a
  primary resonance of mode 2 under hard forcing, where the first-order response is singular;
  kept so the paper's equations can be reproduced.
- `consistent`: Af at eps and Kvn at eps^2 in every term, only the superharmonic resonance
  3 Omega = omega1 + eps^2 sigma1, all combinations checked.
"""

import sympy as sp

from ..mms.engine import solve
from ..mms.forms import slow_flow_system
from ..mms.naming import Naming
from ..mms.problem import FORCING, MMSProblem, Ordering, Resonance, omega
from . import robot2r as r
from .appendix_rows import AppendixRows

VARIANTS = ("paper", "consistent")
E1, E2 = sp.symbols("E1 E2", real=True)  # the forcing is Af (i E1 + E2) e^{i tau} + c.c. (eq. 15, the paper's Ew1)
sigma1 = sp.Symbol("sigma1", real=True)


def problem(name, description, torque, parameters, derived, E1_value, variant, row_letters=()) -> MMSProblem:
    """The robot's MMS problem for `variant`; E1_value defines E1 (E2 = Kvn/2 for both controllers);
    row_letters name the appendix's per-row terms of the paper variant (PD: R, S; computed torque: Q, R)."""
    if variant == "paper":
        ordering = Ordering(
            "paper",
            {r.Af1: 1, r.Af2: 1, r.Kvn: 2},
            state_only=frozenset({r.Kvn}),
            description="eq. 15: forcing amplitudes Af at eps wherever they appear, damping Kvn at "
            "eps^2, Kvn kept at eps^0 in the forcing",
        )
        resonances = (
            Resonance(sp.Eq(3 * FORCING, omega(1)), sigma1, 3),
            Resonance(sp.Eq(2 * FORCING, omega(1) - omega(2)), sigma1, 2),
        )
        factor, combine = sp.I * E1 + E2, False
    elif variant == "consistent":
        ordering = Ordering(
            "consistent", {r.Af1: 1, r.Af2: 1, r.Kvn: 2}, description="Af at eps and Kvn at eps^2 in every term"
        )
        resonances = (Resonance(sp.Eq(3 * FORCING, omega(1)), sigma1),)
        factor, combine = sp.I * E1, True
    else:
        raise ValueError(f"unknown variant {variant!r}; allowed: {', '.join(VARIANTS)}")
    return MMSProblem(
        name=f"{name}_slowflow_{variant}",
        description=f"{description} ({variant} variant)",
        time=r.tau,
        coordinates=(r.theta1, r.theta2),
        velocities=(r.dtheta1, r.dtheta2),
        accelerations=(r.ddtheta1, r.ddtheta2),
        equations=r.second_order(torque),
        parameters=parameters,
        derived=derived + ((E1, E1_value), (E2, r.Kvn / 2)),
        forcing_frequency=sp.Integer(1),
        ordering=ordering,
        resonances=resonances,
        combine_resonances=combine,
        forcing_factor=factor,
        time_rate=r.Omega,
        naming=AppendixRows(row_letters) if variant == "paper" and row_letters else Naming(),
    )


def slow_flow(prob: MMSProblem):
    """(System of the Cartesian slow flow, named coefficients, MMSResult)."""
    res = solve(prob)
    system, coeffs = slow_flow_system(res, prob.name, prob.description)
    return system, coeffs, res
