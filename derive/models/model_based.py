"""The 2R robot under model-based computed-torque control, eq. 4, 5, 10, 11.

Built from the physics, not transcribed: the torque is Gamma = M_hat(theta) Gamma_p + C_hat,
with the estimated inertia matrix and Coriolis/centripetal terms of eq. 1 written with the
estimated parameters of eq. 5 (masses, lengths, centres of mass and inertias times 1 + e) and
the servo part Gamma_p = theta_d'' + Kvn e' + Kpn e, Kpn = Kp / Omega^2, Kvn = Kv / Omega.
Divided by Omega^2 (m2 r2^2 + I2), M_hat has entries alpha1 + 2 alpha2 cos(theta2),
alpha3 + alpha2 cos(theta2), alpha3 with the alpha of eq. 10.

Where eq. 11 as printed differs (docs/models.md has the term-by-term list): its second row
has alpha2 theta2 theta1'^2 where the estimated centripetal term is alpha2 sin(theta2) theta1'^2.
"""

import sympy as sp

from ..system import Parameter
from . import robot2r as r

e = sp.Symbol("e", real=True)
alpha1, alpha2, alpha3 = sp.symbols("alpha1 alpha2 alpha3", real=True)


def alphas():
    """alpha1, alpha2, alpha3 of eq. 10 from the estimates of eq. 5 (every estimate times 1 + e)."""
    k = 1 + e
    m1h, m2h, l1h, r1h, r2h, I1h, I2h = (k * s for s in (r.m1, r.m2, r.l1, r.r1, r.r2, r.I1, r.I2))
    inertia2 = r.m2 * r.r2**2 + r.I2
    return (
        (alpha1, (m1h * r1h**2 + I1h + m2h * r2h**2 + I2h + m2h * l1h**2) / inertia2),
        (alpha2, m2h * l1h * r2h / inertia2),
        (alpha3, (m2h * r2h**2 + I2h) / inertia2),
    )


def servo():
    """Gamma_p of eq. 2 in tau: theta_d'' + Kvn (theta_d' - theta') + Kpn (theta_d - theta)."""
    th, dth, ddth = r.desired()
    return ddth + r.Kvn * (dth - sp.Matrix([r.dtheta1, r.dtheta2])) + r.Kpn * (th - sp.Matrix([r.theta1, r.theta2]))


def torque():
    M_hat = r.inertia_matrix(alpha1, alpha2, alpha3, r.theta2)
    C_hat = r.coriolis(alpha2, r.theta2, r.dtheta1, r.dtheta2)
    return M_hat * servo() + C_hat


system = r.robot_system(
    "model_based",
    "2R planar robot under model-based computed-torque control (Reddy and Ghosal, eq. 4-5, 10-11)",
    torque(),
    parameters=r.physical_parameters(r.COMPUTED_TORQUE_GAIN_UNITS)
    + (
        Parameter(
            e,
            0.0,
            "model mismatch: every estimated parameter is (1 + e) times the true one",
            -1,
            "masses cannot be negative",
            "1",
        ),
    ),
    derived=r.nondimensional_groups()
    + alphas()
    + (
        (r.Kpn, r.Kp / r.Omega**2),
        (r.Kvn, r.Kv / r.Omega),
    ),
)
