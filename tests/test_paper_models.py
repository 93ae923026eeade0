"""The models built from the physics against the paper's printed eq. 8, 9 and 11.

Eq. 8 and 9 agree exactly. Eq. 11 as printed differs in one term (docs/models.md): its second
row has alpha2 theta2 theta1'^2 where the estimated centripetal torque is alpha2 sin(theta2)
theta1'^2. With e = 0 the computed torque cancels the dynamics (theta'' = Gamma_p) exactly.
"""

import numpy as np
import sympy as sp

from robochaos.derive.appendix import equations as printed
from robochaos.derive.models import model_based as mbm
from robochaos.derive.models import robot2r as r

th1, th2, d1, d2 = r.STATES
P1, P2, P3 = r.P1, r.P2, r.P3
ddq = sp.Matrix(sp.symbols("ddtheta1 ddtheta2"))


def ours_lhs_minus_rhs(torque):
    return r.robot_inertia() * ddq + r.robot_coriolis() - torque


def test_eq8_inertia_and_coriolis_as_printed():
    assert sp.simplify(r.robot_inertia() * ddq + r.robot_coriolis() - printed.eq8_lhs()) == sp.zeros(2, 1)


def test_model_equations_solve_eq8():
    """The first-order rhs really is theta'' = M^-1 (torque - C)."""
    from robochaos.derive.models import pd

    torque = sp.Matrix(sp.symbols("G1 G2"))
    f = r.first_order(torque)
    residual = ours_lhs_minus_rhs(torque).subs({ddq[0]: f[2], ddq[1]: f[3]})
    assert sp.simplify(residual) == sp.zeros(2, 1)
    assert pd.system.rhs[:2] == (d1, d2)


def test_eq11_differs_only_in_the_centripetal_term():
    diff = sp.simplify(mbm.torque() - printed.eq11_torque())
    assert diff[0] == 0
    assert sp.simplify(diff[1] - mbm.alpha2 * (sp.sin(th2) - th2) * d1**2) == 0


def test_alphas_reduce_to_the_true_robot_at_e0():
    alphas = dict(mbm.alphas())
    groups = dict(r.nondimensional_groups())
    e0 = {mbm.e: 0}
    assert sp.simplify(alphas[mbm.alpha1].subs(e0) - (groups[P1] + 1 + groups[P2])) == 0
    assert sp.simplify(alphas[mbm.alpha2].subs(e0) - groups[P2] * groups[P3]) == 0
    assert sp.simplify(alphas[mbm.alpha3].subs(e0) - 1) == 0


def test_perfect_model_cancels_the_dynamics():
    e0 = {mbm.alpha1: P1 + 1 + P2, mbm.alpha2: P2 * P3, mbm.alpha3: 1}
    f = sp.Matrix(mbm.system.rhs).subs(e0)
    servo = mbm.servo()
    assert sp.simplify(f[2] - servo[0]) == 0 and sp.simplify(f[3] - servo[1]) == 0


def test_pd_gains_enter_only_through_kpn_and_kvn():
    """study/zoom.py follows the Omega = 2 chaotic band to lower Omega by scaling Kp by (Omega/2)^2 and
    Kv by Omega/2: the PD equations in tau are then the same, so the same run gives the same
    orbit and exponent (at Omega = 2 and at 0.2, a stable point: to 1e-9), and the zoom's windows
    are those scalings of one window."""
    import robochaos
    from robochaos.study import zoom

    a = robochaos.orbit("pd", {"Kp": 54.0, "Kv": 4.0, "Omega": 2.0})
    b = robochaos.orbit("pd", {"Kp": 0.54, "Kv": 0.4, "Omega": 0.2})
    np.testing.assert_allclose(a.state, b.state, atol=1e-9)
    np.testing.assert_allclose(np.abs(a.multipliers), np.abs(b.multipliers), atol=1e-9)
    kp2, kv2 = zoom.window(2.0, "default")
    kp, kv = zoom.window(0.2, "default")
    np.testing.assert_allclose(kp, kp2 * 0.01)
    np.testing.assert_allclose(kv, kv2 * 0.1)
