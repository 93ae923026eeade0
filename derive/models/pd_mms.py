"""The PD-controlled 2R robot as an instance of the multiple-scales engine (eq. 15-27).

Two variants:

- `paper`: the paper's choices, reproducing eq. 24-27. Forcing amplitudes at eps (state-free
  terms only), Kvn at eps^2 in the damping term but at eps^0 inside the forcing (E2 = Kvn/2,
  eq. 15), and both resonance conditions of eq. 22 (3 Omega = omega1 + 3 eps sigma1 and
  Omega = (omega1 - omega2)/2 + eps sigma1) with one shared detuning and without their
  combination. Together the two conditions imply omega2 = Omega - eps sigma1: a primary resonance
  of mode 2 under hard (order-eps) forcing, where the first-order response F = .../E_f is singular.
  The paper does not notice; this variant keeps its choice so its equations can be reproduced.
- `consistent`: Kvn at eps^2 everywhere (its share of the forcing, Af Kvn cos tau, moves to
  eps^3 where it is non-resonant), Af at eps everywhere, and only the superharmonic resonance
  3 Omega = omega1 + eps^2 sigma1 with its combinations checked.
"""
import sympy as sp

from ..mms.engine import solve
from ..mms.forms import slow_flow_system
from ..mms.problem import FORCING, MMSProblem, Ordering, Resonance, omega
from . import pd
from . import robot2r as r

E1, E2 = sp.symbols("E1 E2", real=True)
sigma1 = sp.Symbol("sigma1", real=True)


def _torque():
    th, dth, ddth = r.desired()
    return r.Sn * ddth + r.Kvn * (dth - sp.Matrix([r.dtheta1, r.dtheta2])) \
        + r.Kpn * (th - sp.Matrix([r.theta1, r.theta2]))


def problem(variant: str = "paper") -> MMSProblem:
    if variant == "paper":
        ordering = Ordering("paper", {r.Af1: 1, r.Af2: 1, r.Kvn: 2}, forcing_only=frozenset({r.Af1, r.Af2}),
                            state_only=frozenset({r.Kvn}),
                            description="eq. 15: forcing at eps, damping Kvn at eps^2, Kvn kept at eps^0 in the forcing")
        resonances = (Resonance(sp.Eq(3 * FORCING, omega(1)), sigma1, 3),
                      Resonance(sp.Eq(2 * FORCING, omega(1) - omega(2)), sigma1, 2))
        factor = sp.I * E1 + E2  # the paper's Ew1
        combine = False
    elif variant == "consistent":
        ordering = Ordering("consistent", {r.Af1: 1, r.Af2: 1, r.Kvn: 2},
                            description="Af at eps and Kvn at eps^2 in every term")
        resonances = (Resonance(sp.Eq(3 * FORCING, omega(1)), sigma1),)
        factor = sp.I * E1
        combine = True
    else:
        raise ValueError(f"unknown variant {variant!r}; allowed: paper, consistent")
    return MMSProblem(
        name=f"pd_slowflow_{variant}", description=f"slow flow of the PD-controlled 2R robot ({variant} variant)",
        time=r.tau, coordinates=(r.theta1, r.theta2), velocities=(r.dtheta1, r.dtheta2),
        accelerations=(r.ddtheta1, r.ddtheta2), equations=r.second_order(_torque()),
        parameters=pd.system.parameters,
        derived=pd.system.derived + ((E1, (r.Sn - r.Kpn) / 2), (E2, r.Kvn / 2)),
        forcing_frequency=sp.Integer(1), ordering=ordering, resonances=resonances,
        combine_resonances=combine, forcing_factor=factor, time_rate=r.Omega,
    )


def slow_flow(variant: str = "paper"):
    """(System of the Cartesian slow flow, named coefficients, MMSResult) for a variant."""
    prob = problem(variant)
    res = solve(prob)
    system, coeffs = slow_flow_system(res, prob.name, prob.description, {})
    return system, coeffs, res
