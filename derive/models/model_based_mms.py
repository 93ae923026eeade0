"""The computed-torque 2R robot for the multiple-scales engine (eq. 28); variants in robot_mms.

Under the paper's ordering the parametric terms (cos(theta2) - 1) theta_d'' of the computed
torque are of order eps^2 and secular there: D1 A_k is not zero for model-based control
(eq. 20 does not carry over), which the engine finds and carries into the third order.
"""
from . import model_based
from . import robot2r as r
from . import robot_mms


def problem(variant: str = "paper"):
    """E1 = (1 - Kpn)/2 (appendix, terms in eq. 28)."""
    return robot_mms.problem("model", "slow flow of the computed-torque 2R robot", model_based.torque(),
                             model_based.system.parameters, model_based.system.derived, (1 - r.Kpn) / 2, variant,
                             ("Q", "R"))


def slow_flow(variant: str = "paper"):
    return robot_mms.slow_flow(problem(variant))
