"""Fixed points and the Routh-Hurwitz verdict (eq. 29-35) against eigenvalues and re-evaluation."""

import numpy as np
import pytest

from robochaos.runtime.model import load_slow_flow
from robochaos.runtime.stability import fixed_points, routh_hurwitz


@pytest.mark.parametrize("n", [4, 1, 2, 3, 6, 8])
def test_routh_hurwitz_agrees_with_the_eigenvalues(n, rng):
    """Hurwitz's theorem: all minors positive iff every eigenvalue has a negative real part (eq. 35
    for the robot's n = 4; slow flows of one to four modes)."""
    agree = 0
    for _ in range(300 if n <= 4 else 60):
        J = rng.normal(size=(n, n)) - rng.uniform(-1, 3) * np.eye(n)
        re = np.linalg.eigvals(J).real.max()
        if abs(re) < 1e-6:
            continue
        verdict = routh_hurwitz(J).verdict
        assert verdict == ("asymptotically stable" if re < 0 else "unstable"), (J, re, verdict)
        agree += 1
    assert agree > (250 if n <= 4 else 50)


def test_the_paper_hurwitz_quantities_for_four_states(rng):
    """For n = 4, Delta_2 and Delta_3 are eq. 35's h2 = a2 a3 - a4 a1, h3 = a1 a2 a3 - a4 a1^2 - a3^2 a0."""
    J = rng.normal(size=(4, 4))
    a4, a3, a2, a1, a0 = np.poly(J)
    rh = routh_hurwitz(J)
    assert rh.h2 == pytest.approx(a2 * a3 - a4 * a1, rel=1e-12)
    assert rh.h3 == pytest.approx(a1 * a2 * a3 - a4 * a1**2 - a3**2 * a0, rel=1e-12)


def test_marginal_cases_are_indeterminate():
    """A purely imaginary pair makes h3 = Delta_3 = 0; a zero eigenvalue makes a0 = 0 (eq. 35)."""
    oscillatory = np.block(
        [
            [np.array([[0.0, 2.0], [-2.0, 0.0]]), np.zeros((2, 2))],
            [np.zeros((2, 2)), np.array([[-1.0, 0.5], [-0.5, -1.0]])],
        ]
    )
    aperiodic = np.diag([0.0, -1.0, -2.0, -3.0])
    for J in (oscillatory, aperiodic):
        assert routh_hurwitz(J).verdict == "indeterminate"
    assert routh_hurwitz(oscillatory + 1e-3 * np.diag([-1, -1, 0, 0])).verdict == "asymptotically stable"
    with pytest.raises(ValueError, match=r"square Jacobian of size 1..12, got shape \(3, 4\)"):
        routh_hurwitz(np.ones((3, 4)))


@pytest.mark.parametrize("variant", ["paper", "consistent"])
def test_fixed_points_are_zeros_found_again_from_other_starts(variant):
    model = load_slow_flow("pd", variant)
    params = {"Kp": 54.0, "Kv": 1.0, "Omega": 2.0}
    first = fixed_points(model, params, seed=1)
    second = fixed_points(model, params, seed=2, starts=600)
    assert len(first) >= 1 and len(first) == len(second)
    c = model.constants(params)
    for a, b in zip(first, second):
        np.testing.assert_allclose(a.state, b.state, atol=1e-8)
        assert np.abs(model.kernels.rhs(0.0, np.array(a.state), c)).max() < 1e-8
        stable = max(e.real for e in a.eigenvalues) < 0
        assert (a.routh_hurwitz.verdict == "asymptotically stable") == stable
    with pytest.raises(ValueError, match="`starts` must be a positive integer"):
        fixed_points(model, params, starts=0)


def test_compiled_newton_finds_the_closed_form_fixed_points_of_lorenz(user_model, rng):
    """Lorenz: the origin and (+-sqrt(beta (rho - 1)), +-sqrt(beta (rho - 1)), rho - 1)."""
    lorenz = user_model("lorenz")
    c = lorenz.constants({})
    p = dict(zip(lorenz.parameter_names, c))
    q = np.sqrt(p["beta"] * (p["rho"] - 1))
    exact = np.array([[0, 0, 0], [q, q, p["rho"] - 1], [-q, -q, p["rho"] - 1]])
    Y, res, ok = lorenz.kernels.newton(c, rng.normal(scale=10, size=(60, 3)), 1e-10)
    assert ok.sum() > 40 and (res[ok] < 1e-10).all()
    dist = np.abs(Y[ok][:, None, :] - exact[None]).max(axis=2).min(axis=1)
    assert dist.max() < 1e-9
    assert {int(np.argmin(np.abs(y - exact).max(axis=1))) for y in Y[ok]} == {0, 1, 2}
    with pytest.raises(ValueError, match=r"shape \(k, 3\)"):
        lorenz.kernels.newton(c, np.zeros((2, 4)), 1e-10)


def test_symmetric_fixed_points_are_listed_once_with_their_symmetry(user_model):
    """The 1/3 subharmonic's slow flow commutes with A -> e^{2 pi i/3} A: each nonzero fixed point is
    listed once with its two images and the rotation named, and the amplitudes are the closed form's
    roots of mu^2 + (sigma + alpha a^2)^2 = kappa^2 a^2."""
    model = user_model("subharmonic")
    p = dict(zip(model.parameter_names, model.constants({})))
    fps = fixed_points(model)
    b = 2 * p["sigma"] * p["alpha"] - p["kappa"] ** 2
    disc = np.sqrt(b * b - 4 * p["alpha"] ** 2 * (p["sigma"] ** 2 + p["mu"] ** 2))
    exact = sorted(np.sqrt([(-b - disc) / (2 * p["alpha"] ** 2), (-b + disc) / (2 * p["alpha"] ** 2)]))
    assert [float(np.hypot(*f.state)) for f in fps] == pytest.approx([0.0, *exact], abs=1e-12)
    assert [len(f.images) for f in fps] == [0, 2, 2]
    for f in fps[1:]:
        assert "rotation of x1 + i y1 by 2 pi 1/3" in f.symmetry
        A = complex(*f.state)
        turned = sorted(np.angle([complex(*z) / A for z in f.images]) % (2 * np.pi))
        assert turned == pytest.approx([2 * np.pi / 3, 4 * np.pi / 3], abs=1e-9)


def test_an_uncoupled_mode_comes_out_as_zero():
    """The consistent PD slow flow's mode 2 is not forced: at every fixed point it is zero to
    rounding of its own terms (the search's tolerance, relative to the largest constant, left
    6.5e-9), and the residual is at rounding level."""
    model = load_slow_flow("pd", "consistent")
    for f in fixed_points(model, {"Kp": 54.0, "Kv": 1.0, "Omega": 2.0}):
        assert max(abs(v) for v in f.state[2:]) < 1e-20
        assert f.residual < 1e-12
