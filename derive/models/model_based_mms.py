"""The computed-torque 2R robot as an instance of the multiple-scales engine (eq. 28).

The same two variants as `pd_mms` (see there): `paper` orders the terms "as in the case for PD
control" (forcing amplitudes at eps in the state-free terms only, Kvn at eps^2 in state terms
only, both resonance conditions of eq. 22 with one detuning, not combined); `consistent` scales
Af and Kvn in every term and keeps only the superharmonic resonance. Under the paper's
ordering the parametric terms (cos(theta2) - 1) theta_d'' of the computed torque are of order
eps^2 and are secular there: D1 A_k is not zero for model-based control (eq. 20 does not carry
over), which the engine finds and carries into the third order.
"""
import sympy as sp

from ..mms.engine import solve
from ..mms.forms import slow_flow_system
from ..mms.problem import FORCING, MMSProblem, Ordering, Resonance, omega
from . import model_based
from . import robot2r as r

E1, E2 = sp.symbols("E1 E2", real=True)
sigma1 = sp.Symbol("sigma1", real=True)


def problem(variant: str = "paper") -> MMSProblem:
    if variant == "paper":
        ordering = Ordering("paper", {r.Af1: 1, r.Af2: 1, r.Kvn: 2}, forcing_only=frozenset({r.Af1, r.Af2}),
                            state_only=frozenset({r.Kvn}),
                            description="as for PD (eq. 15): forcing at eps, Kvn at eps^2 in state terms only")
        resonances = (Resonance(sp.Eq(3 * FORCING, omega(1)), sigma1, 3),
                      Resonance(sp.Eq(2 * FORCING, omega(1) - omega(2)), sigma1, 2))
        factor, combine = sp.I * E1 + E2, False  # the paper's Ew1
    elif variant == "consistent":
        ordering = Ordering("consistent", {r.Af1: 1, r.Af2: 1, r.Kvn: 2},
                            description="Af at eps and Kvn at eps^2 in every term")
        resonances = (Resonance(sp.Eq(3 * FORCING, omega(1)), sigma1),)
        factor, combine = sp.I * E1, True
    else:
        raise ValueError(f"unknown variant {variant!r}; allowed: paper, consistent")
    return MMSProblem(
        name=f"model_slowflow_{variant}",
        description=f"slow flow of the computed-torque 2R robot ({variant} variant)",
        time=r.tau, coordinates=(r.theta1, r.theta2), velocities=(r.dtheta1, r.dtheta2),
        accelerations=(r.ddtheta1, r.ddtheta2), equations=r.second_order(model_based.torque()),
        parameters=model_based.system.parameters,
        derived=model_based.system.derived + ((E1, (1 - r.Kpn) / 2), (E2, r.Kvn / 2)),
        forcing_frequency=sp.Integer(1), ordering=ordering, resonances=resonances,
        combine_resonances=combine, forcing_factor=factor, time_rate=r.Omega,
    )


def slow_flow(variant: str = "paper"):
    """(System of the Cartesian slow flow, named coefficients, MMSResult) for a variant."""
    prob = problem(variant)
    res = solve(prob)
    system, coeffs = slow_flow_system(res, prob.name, prob.description, {})
    return system, coeffs, res
