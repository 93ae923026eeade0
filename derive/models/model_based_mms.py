"""The computed-torque 2R robot for the multiple-scales engine (eq. 28); variants in robot_mms.

With the forcing amplitudes ordered at eps wherever they appear (the paper variant, robot_mms),
the parametric terms (cos(theta2) - 1) theta_d'' of the computed torque are of order eps^3, D1 A_k
is zero (eq. 20 holds) and they give the appendix's J15, J16 terms.
"""

from . import model_based, robot_mms
from . import robot2r as r


def problem(variant: str = "paper"):
    """E1 = (1 - Kpn)/2 (appendix, terms in eq. 28)."""
    return robot_mms.problem(
        "model",
        "slow flow of the computed-torque 2R robot",
        model_based.torque(),
        model_based.system.parameters,
        model_based.system.derived,
        (1 - r.Kpn) / 2,
        variant,
        ("Q", "R"),
    )


def slow_flow(variant: str = "paper"):
    return robot_mms.slow_flow(problem(variant))
