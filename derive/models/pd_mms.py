"""The PD-controlled 2R robot for the multiple-scales engine (eq. 15-27); variants in robot_mms."""

import sympy as sp

from . import pd, robot_mms
from . import robot2r as r


def _torque():
    th, dth, ddth = r.desired()
    return (
        r.Sn * ddth + r.Kvn * (dth - sp.Matrix([r.dtheta1, r.dtheta2])) + r.Kpn * (th - sp.Matrix([r.theta1, r.theta2]))
    )


def problem(variant: str = "paper"):
    """E1 = (Sn - Kpn)/2 (eq. 15)."""
    return robot_mms.problem(
        "pd",
        "slow flow of the PD-controlled 2R robot",
        _torque(),
        pd.system.parameters,
        pd.system.derived,
        (r.Sn - r.Kpn) / 2,
        variant,
        ("R", "S"),
    )


def slow_flow(variant: str = "paper"):
    return robot_mms.slow_flow(problem(variant))
