"""Lyapunov spectra against published values, closed forms and the divergence of the flow."""

import numpy as np
import pytest

from robochaos.runtime.lyapunov import lyapunov_spectrum
from robochaos.runtime.model import ParameterError

LORENZ = (0.9056, 0.0, -14.5723)  # Sprott, Chaos and Time-Series Analysis (2003), table A.1


def test_lorenz_spectrum_within_its_own_error(user_model):
    res = lyapunov_spectrum(
        user_model("lorenz"), start="off_origin", t_end=5100, transient=100, rtol=1e-9, atol=1e-9, blocks=20
    )
    assert res.status == "ok"
    for lam, err, ref in zip(res.exponents, res.stderr, LORENZ):
        assert abs(lam - ref) < 4 * err + 2e-3, (res.exponents, res.stderr)
    assert res.stderr[0] < 0.02 and res.stderr[2] < 0.02
    # Lorenz's divergence is -(sigma + 1 + beta) everywhere
    assert sum(res.exponents) == pytest.approx(-(10 + 1 + 8 / 3), abs=1e-3)
    assert res.divergence_mean == pytest.approx(-(10 + 1 + 8 / 3), rel=1e-12)
    assert res.chaotic


def test_perfect_computed_torque_has_the_closed_form_spectrum(mb):
    """e = 0: linear error dynamics, every exponent is -Kvn/2 = -Kv/(2 Omega) per tau."""
    res = lyapunov_spectrum(
        mb,
        {"e": 0.0, "Kp": 46.0, "Kv": 1.0, "Omega": 2.0},
        start="rest",
        t_end=600,
        transient=100,
        rtol=1e-10,
        atol=1e-10,
    )
    np.testing.assert_allclose(res.exponents, -0.25, atol=2e-3)
    np.testing.assert_allclose(res.exponents_per_second, -0.5, atol=4e-3)
    assert max(res.tracking_error.values()) < 1e-8  # it tracks: e^{-0.25 * 100} is tiny
    assert not res.chaotic


def test_sum_of_exponents_is_the_mean_divergence_on_a_chaotic_robot(pd):
    res = lyapunov_spectrum(pd, {"Kp": 54, "Kv": 1, "Omega": 2}, t_end=700, transient=100, rtol=1e-9, atol=1e-9)
    assert res.status == "ok"
    assert sum(res.exponents) == pytest.approx(res.divergence_mean, rel=2e-3, abs=2e-4)


def test_blocks_expose_a_finite_time_exponent(user_model):
    """x' = (1 - 2t/T) x, T = 40, four blocks of 10: exact block exponents 0.75, 0.25, -0.25, -0.75."""
    res = lyapunov_spectrum(
        user_model("ramp"), start="one", t_end=40, transient=0, blocks=4, rtol=1e-10, atol=1e-12, record=True
    )
    assert res.largest_first_block == pytest.approx(0.75, abs=1e-6)
    assert res.largest_last_block == pytest.approx(-0.75, abs=1e-6)
    assert res.exponents[0] == pytest.approx(0.0, abs=1e-6)
    assert not res.chaotic
    # the running exponent at time s is (s - s^2/T)/s = 1 - s/T
    t = np.array(res.running_t)
    np.testing.assert_allclose(np.array(res.running)[:, 0], 1 - t / 40, atol=1e-6)


def test_a_diverging_run_reports_status_not_nan(user_model):
    res = lyapunov_spectrum(user_model("blowup"), start="one", t_end=5, transient=0.5)
    assert res.status == "unbounded" and 0.99 < res.t_stop < 1.001
    assert "diverges), at t = 1" in res.message and np.isnan(res.exponents).all()


@pytest.mark.parametrize(
    "settings, match",
    [
        (dict(t_end=100, transient=200), "`t_end` must be greater than `transient`"),
        (dict(rtol=0), "`rtol` must be a finite number > 0"),
        (dict(blocks=1), "`blocks` must be an integer >= 2"),
        (dict(exponents=5), "`exponents` must be an integer from 1 to 4"),
        (dict(step=3), "unknown setting step"),
    ],
)
def test_bad_settings_are_refused(pd, settings, match):
    with pytest.raises(ParameterError, match=match):
        lyapunov_spectrum(pd, **settings)
