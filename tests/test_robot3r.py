"""The planar 3R robot of examples/robot3r.py: its Lagrangian equations and its slow flow (N = 3).

Slow (`make test-all`): the two kernels take about 45 s to compile.
"""

import numpy as np
import pytest
import sympy as sp
from conftest import ROOT
from references import LONG_RUN, compiled_slow_flow, superharmonic_response

from robochaos.derive.load import load_problem_file

pytestmark = pytest.mark.slow
FILE = ROOT / "examples" / "robot3r.py"


@pytest.fixture(scope="module")
def robot(tmp_path_factory, user_model):
    """(full-equation model, slow-flow model, the example module's M(q))."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("robot3r_example", FILE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    _, _, slow = compiled_slow_flow(load_problem_file(FILE), tmp_path_factory.mktemp("robot3r"))
    return user_model("robot3r"), slow, module


def test_free_motion_conserves_the_kinetic_energy(robot):
    """With Kp = Kv = 0 the robot moves freely: T = q'^T M(q) q' / 2 stays constant, which holds only
    if the Coriolis terms belong to the inertia matrix (a check of the Lagrangian, not of the engine)."""
    full, _, module = robot
    params = [p.symbol for p in module.PARAMETERS]
    M = sp.lambdify([*params, *module.q], module.M, "numpy")
    values = {"Kp": 0.0, "Kv": 0.0}
    c = full.constants(values)
    p = full.parameter_vector(values)
    y0 = np.array([0.3, -0.7, 1.1, 1.5, -2.0, 2.5])
    times = np.linspace(0.0, 20.0, 201)
    Y, status, *_ = full.kernels.integrate(c, y0, times, 1e-12, 1e-14, max_steps=LONG_RUN)
    assert status == 0
    energy = [0.5 * y[3:] @ np.array(M(*p, *y[:3]), float) @ y[3:] for y in Y]
    assert np.ptp(energy) < 1e-9 * energy[0]
    assert np.ptp(Y[:, 1]) > 0.5  # the joints really moved


def test_frequencies_and_damping_are_the_linearised_robot_eigenvalues(robot):
    """omega_k and J_k21 against the eigenvalues of the full equations linearised at rest (numpy on
    the compiled Jacobian): J_k21 to O(Kv^2)."""
    full, slow, _ = robot
    for kv in (0.02, 0.04):
        values = {"Kp": 54.0, "Kv": kv, "Af1": 0.0, "Af2": 0.0, "Af3": 0.0}
        named = dict(zip(slow.manifest["constants"], slow.constants(values)))
        lam = np.linalg.eigvals(full.kernels.jacobian(0.0, np.zeros(6), full.constants(values)))
        lam = sorted(lam[lam.imag > 0], key=lambda z: -z.imag)
        for k in range(3):
            assert named[f"omega{k + 1}"] == pytest.approx(lam[k].imag, rel=2 * kv**2)
            assert named[f"J{k + 1}21"] == pytest.approx(-lam[k].real, rel=10 * kv**2)


def test_slow_flow_follows_the_full_robot_near_the_superharmonic_resonance(robot):
    """3 Omega = omega1 (Omega = 1, Kp set so omega1 = 3 - 0.5 eps^2), Af = eps (0.5, 0.3, 0.2),
    Kv = eps^2: the full equations' Fourier coefficient of theta1 at 3 Omega against the slow flow's
    |x1 + i y1| (relative error 7.6e-2, 5.8e-2, 1.8e-2 at eps = 0.2, 0.1, 0.05; the mode-1 response
    is 1e-5 of the forced one here, so the asymptotic eps^2 sets in late), and the coefficient at
    Omega against the forced response |F1| (eq. 17) within 1e-4."""
    full, slow, _ = robot
    w1 = dict(zip(slow.manifest["constants"], slow.constants({})))["omega1"]  # at Kp = 54; omega ~ sqrt(Kp)
    errors3, errors1 = [], []
    for eps in (0.2, 0.1, 0.05):
        values = {
            "Kp": 54.0 * ((3 - 0.5 * eps**2) / w1) ** 2,
            "Kv": eps**2,
            "Omega": 1.0,
            "Af1": 0.5 * eps,
            "Af2": 0.3 * eps,
            "Af3": 0.2 * eps,
        }
        named = dict(zip(slow.manifest["constants"], slow.constants(values)))
        settle = 30 / min(named[f"J{k}21"] for k in (1, 2, 3))  # every free mode decayed
        a_slow, c3, c1 = superharmonic_response(full, slow, values, settle)
        errors3.append(abs(c3 - a_slow) / c3)
        errors1.append(abs(c1 - abs(complex(named["F1r"], named["F1i"]))) / c1)
    assert errors3[-1] < 0.03 and errors3[0] > errors3[1] > errors3[2], errors3
    assert max(errors1) < 1e-4, errors1
