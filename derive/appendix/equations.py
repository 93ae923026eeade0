"""The paper's equations as printed (eq. 1, 8, 11 and 19), for the audit and the model tests."""

import sympy as sp

from ..models import model_based as mbm
from ..models import robot2r as r

th1, th2, d1, d2 = r.STATES
ddq = sp.Matrix(sp.symbols("ddtheta1 ddtheta2"))

EQ1_TEXT = (
    r"[I_1 + m_2(l_1^2 + r_2^2) + m_1r_1^2 + 2m_2l_1r_2 \cos \theta_2] \ddot{\theta}_1 + [m_2r_2^2 + I_2 + "
    r"m_2l_1r_2 \cos \theta_2] \ddot{\theta}_2 - m_2l_1r_2 \sin \theta_2 [2\dot{\theta}_1 + \dot{\theta}_2] "
    r"\dot{\theta}_2 = \Gamma_1, \ldots"
)
EQ8_TEXT = (
    r"[P_1 + 1 + P_2 + 2P_2P_3\cos\theta_2]\theta_1'' + [1 + P_2P_3\cos\theta_2]\theta_2'' "
    r"- P_2P_3\sin\theta_2[2\theta_1' + \theta_2']\theta_2' = \ldots, "
    r"[1 + P_2P_3\cos\theta_2]\theta_1'' + \theta_2'' + P_2P_3\sin\theta_2\theta_1'^2 = \ldots"
)
EQ11_TEXT = (
    r"row 2: \alpha_2(\cos\theta_2 u_1 + \theta_2\theta_1'^2) + \alpha_3(u_1 + u_2), "
    r"u_i = \theta_{di}'' + K_{pn}(\theta_{di} - \theta_i) + K_{vn}(\theta_{di}' - \theta_i')"
)

EQ19_TEXT = (
    r"-2(P_1 + 1 + P_2 + 2P_2P_3) \partial A_1/\partial T_1 - 2(1 + P_2P_3) \partial A_2/\partial T_1 = 0, "
    r"-2(1 + P_2P_3) \partial A_1/\partial T_1 - 2 \partial A_2/\partial T_1 = 0"
)


def eq19_matrix():
    """Eq. 19 as printed: row i's coefficients of dA_1/dT_1 and dA_2/dT_1."""
    P1, P2, P3 = r.P1, r.P2, r.P3
    return sp.Matrix([[-2 * (P1 + 1 + P2 + 2 * P2 * P3), -2 * (1 + P2 * P3)], [-2 * (1 + P2 * P3), -2]])


def eq1_lhs():
    """Inertia and Coriolis terms of eq. 1 as printed, in the physical parameters."""
    m1, m2, l1, r1, r2, I1, I2 = r.m1, r.m2, r.l1, r.r1, r.r2, r.I1, r.I2
    c, s = sp.cos(th2), sp.sin(th2)
    return sp.Matrix(
        [
            (I1 + m2 * (l1**2 + r2**2) + m1 * r1**2 + 2 * m2 * l1 * r2 * c) * ddq[0]
            + (m2 * r2**2 + I2 + m2 * l1 * r2 * c) * ddq[1]
            - m2 * l1 * r2 * s * (2 * d1 + d2) * d2,
            (m2 * r2**2 + I2 + m2 * l1 * r2 * c) * ddq[0] + (m2 * r2**2 + I2) * ddq[1] + m2 * l1 * r2 * s * d1**2,
        ]
    )


def eq8_lhs():
    """Inertia and Coriolis terms of eq. 8 as printed (the torque is on the right)."""
    P1, P2, P3 = r.P1, r.P2, r.P3
    return sp.Matrix(
        [
            (P1 + 1 + P2 + 2 * P2 * P3 * sp.cos(th2)) * ddq[0]
            + (1 + P2 * P3 * sp.cos(th2)) * ddq[1]
            - P2 * P3 * sp.sin(th2) * (2 * d1 + d2) * d2,
            (1 + P2 * P3 * sp.cos(th2)) * ddq[0] + ddq[1] + P2 * P3 * sp.sin(th2) * d1**2,
        ]
    )


def eq11_torque():
    """The computed torque of eq. 11 as printed: row 2 has theta2 where sin(theta2) belongs."""
    a1, a2, a3, kpn, kvn = mbm.alpha1, mbm.alpha2, mbm.alpha3, r.Kpn, r.Kvn
    th, dth, ddth = r.desired()
    u = lambda i: ddth[i] + kpn * (th[i] - (th1, th2)[i]) + kvn * (dth[i] - (d1, d2)[i])  # noqa: E731
    row1 = a1 * u(0) + a3 * u(1) + a2 * (sp.cos(th2) * (2 * u(0) + u(1)) - sp.sin(th2) * (2 * d1 + d2) * d2)
    row2 = a2 * (sp.cos(th2) * u(0) + th2 * d1**2) + a3 * (u(0) + u(1))
    return sp.Matrix([row1, row2])
