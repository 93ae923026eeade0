"""The 2R robot under PD control, eq. 8-9: Gamma_in = Sn theta_d'' + Kvn e' + Kpn e.

Kpn = Kp / (Omega^2 (m2 r2^2 + I2)) and Kvn = Kv / (Omega (m2 r2^2 + I2)) as in eq. 9.
The feed-forward Sn theta_d'' is the paper's (eq. 2 adds the bare desired acceleration to the
torque, unscaled by the inertia), so even perfect gains do not cancel the dynamics.
"""

import sympy as sp

from . import robot2r as r

_inertia2 = r.m2 * r.r2**2 + r.I2
_th, _dth, _ddth = r.desired()
_torque = (
    r.Sn * _ddth + r.Kvn * (_dth - sp.Matrix([r.dtheta1, r.dtheta2])) + r.Kpn * (_th - sp.Matrix([r.theta1, r.theta2]))
)

system = r.robot_system(
    "pd",
    "2R planar robot under PD control (Reddy and Ghosal, eq. 8-9)",
    _torque,
    parameters=r.physical_parameters(r.PD_GAIN_UNITS),
    derived=r.nondimensional_groups()
    + (
        (r.Kpn, r.Kp / (r.Omega**2 * _inertia2)),
        (r.Kvn, r.Kv / (r.Omega * _inertia2)),
    ),
)
