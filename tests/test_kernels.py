"""Tier 3: compiled kernels against plain sympy evaluation at seeded random points."""

import numpy as np
import pytest
from references import sympy_functions

from robochaos.derive.models import model_based
from robochaos.derive.models import pd as pd_model
from robochaos.runtime import constants

MODELS = {"pd": pd_model.system, "model": model_based.system}


def random_point(model, rng):
    p = model.parameter_vector()
    p = p * rng.uniform(0.7, 1.3, p.size)
    if "e" in model.parameter_names:
        p[model.parameter_names.index("e")] = rng.uniform(-0.9, 1.0)
    y = np.concatenate([rng.uniform(-np.pi, np.pi, 2), rng.uniform(-3, 3, 2)])
    return rng.uniform(0, 100), y, p


@pytest.fixture(params=list(MODELS))
def case(request, pd, mb):
    model = {"pd": pd, "model": mb}[request.param]
    return model, sympy_functions(MODELS[request.param])


def test_rhs_jacobian_errors_starts_match_sympy(case, rng):
    model, ref = case
    k = model.kernels
    for _ in range(25):
        t, y, p = random_point(model, rng)
        c = k.derived(p)
        np.testing.assert_allclose(c[len(p) :], ref["derived"](p), rtol=1e-13)
        np.testing.assert_allclose(k.rhs(t, y, c), ref["rhs"](t, y, p), rtol=1e-11, atol=1e-12)
        np.testing.assert_allclose(k.jacobian(t, y, c), np.array(ref["jac"](t, y, p), float), rtol=1e-10, atol=1e-11)
        np.testing.assert_allclose(k.errors(t, y, c), ref["errors"](t, y, p), rtol=1e-13, atol=1e-14)
        np.testing.assert_allclose(  # the starts live in constants.py (plain Python), not the kernels
            constants.starts(model.directory, c), np.array(ref["starts"](p), float).reshape(-1, model.n), rtol=1e-13
        )


def test_jacobian_matches_finite_differences(case, rng):
    model, _ = case
    k = model.kernels
    for _ in range(10):
        t, y, p = random_point(model, rng)
        c = k.derived(p)
        h = 1e-6
        fd = np.column_stack([(k.rhs(t, y + h * e, c) - k.rhs(t, y - h * e, c)) / (2 * h) for e in np.eye(4)])
        np.testing.assert_allclose(k.jacobian(t, y, c), fd, rtol=1e-6, atol=1e-6)


def test_variational_and_divergence_agree_with_the_jacobian(case, rng):
    model, _ = case
    k = model.kernels
    for m in (1, 2, 4):
        t, y, p = random_point(model, rng)
        c = k.derived(p)
        V = rng.normal(size=(4, m))
        dy, dV = k.variational(t, y, V, c)
        J = k.jacobian(t, y, c)
        np.testing.assert_allclose(dy, k.rhs(t, y, c), rtol=1e-14)
        np.testing.assert_allclose(dV, J @ V, rtol=1e-12, atol=1e-12)
        assert k.divergence(t, y, c) == pytest.approx(np.trace(J), rel=1e-12, abs=1e-12)


def test_kernel_arguments_are_checked(pd):
    with pytest.raises(ValueError, match=r"`y` must have shape \(4,\)"):
        pd.kernels.rhs(0.0, np.zeros(3), pd.constants())
    with pytest.raises(ValueError, match="1 <= m <= 4"):
        pd.kernels.variational(0.0, np.zeros(4), np.zeros((4, 5)), pd.constants())


def test_coefficients_need_no_compiler(monkeypatch):
    """`coefficients` reads the generated constants.py: the same numbers as the compiled kernels'
    (bit for bit here, and the RealRoot frequencies of a three-mode chain to 1e-12), with the
    compiler unreachable."""
    from conftest import ROOT

    import robochaos
    from robochaos.runtime import build

    params = {"Kp": 37.0, "Kv": 2.5, "Omega": 1.3}
    compiled = robochaos.load_slow_flow("pd", "paper").constants(params)
    chain = robochaos.load_slow_flow(ROOT / "examples" / "chain3.py")
    chain_compiled = chain.constants({})
    assert any(n.startswith("Lc") for n in chain.manifest["constants"])  # omega_k from the root finder

    def no_build(*a, **k):
        raise AssertionError("the kernels were loaded")

    monkeypatch.setattr(build, "load", no_build)
    got = robochaos.coefficients("pd", params, variant="paper")
    assert list(got.values()) == compiled.tolist()
    fresh = robochaos.runtime.model.Model(chain.directory)
    np.testing.assert_allclose(fresh.constants_uncompiled({}), chain_compiled, rtol=1e-12, atol=1e-14)
