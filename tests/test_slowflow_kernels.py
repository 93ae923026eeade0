"""The generated slow-flow kernels against plain sympy evaluation of the derived System."""
import numpy as np
import pytest

from robochaos.derive.codegen import derive_kernels
from robochaos.derive.models import model_based_mms, pd_mms
from robochaos.runtime.model import load_slow_flow
from test_kernels import sympy_functions

CASES = [("pd", "paper", pd_mms), ("pd", "consistent", pd_mms), ("model", "consistent", model_based_mms)]


@pytest.mark.parametrize("controller, variant, module", CASES)
def test_slow_flow_kernels_match_sympy(controller, variant, module, rng):
    system, _, _ = module.slow_flow(variant)
    ref = sympy_functions(system)
    model = load_slow_flow(controller, variant)
    # the committed generated/ folder is this derivation (same inputs hash)
    assert model.manifest["inputs_sha256"] == derive_kernels(system).input_hash
    for _ in range(5):
        values = {"Kp": rng.uniform(20, 90), "Kv": rng.uniform(0.5, 8), "Omega": rng.uniform(1, 4)}
        if controller == "model":  # at e = 0 the two natural frequencies coincide (docs/mms.md)
            values["e"] = rng.uniform(-0.9, -0.3)
        p = model.parameter_vector(values)
        c = model.kernels.derived(p)
        np.testing.assert_allclose(c[len(p):], ref["derived"](p), rtol=1e-9, atol=1e-12)
        y = rng.uniform(-0.5, 0.5, 4)
        np.testing.assert_allclose(model.kernels.rhs(0.0, y, c), ref["rhs"](0.0, y, p), rtol=1e-9, atol=1e-10)
        np.testing.assert_allclose(model.kernels.jacobian(0.0, y, c), np.array(ref["jac"](0.0, y, p), float),
                                   rtol=1e-9, atol=1e-10)
