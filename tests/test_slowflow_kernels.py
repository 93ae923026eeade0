"""The generated slow-flow kernels against plain sympy evaluation of the derived System."""

import pytest
from references import assert_matches_sympy, sympy_functions

from robochaos.derive.codegen import derive_kernels
from robochaos.derive.models import model_based_mms, pd_mms
from robochaos.runtime.model import load_slow_flow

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
        assert_matches_sympy(model, ref, values, rng, atol=1e-10)


@pytest.mark.parametrize(
    "controller, params",
    [("pd", {"Kp": 54.0, "Kv": 1.0, "Omega": 2.0}), ("model", {"Kp": 46.0, "Kv": 1.0, "Omega": 2.0, "e": -0.9})],
)
def test_the_appendix_intermediates_recombine_into_the_coefficients(controller, params, rng):
    """The paper's recipe J_k2j = L_k2j / (omega_k L_k1), with the engine's row terms (R, S / Q, R),
    gives back the coefficients the engine named from the projected equations."""
    model = load_slow_flow(controller, "paper")
    for _ in range(3):
        p = {**params, "Kp": params["Kp"] * rng.uniform(0.8, 1.2), "Kv": params["Kv"] * rng.uniform(0.5, 2)}
        v = dict(zip(model.manifest["constants"], model.constants(p)))
        for k in (1, 2):
            for j in (1, 2, 3, 4):
                assert v[f"J{k}2{j}"] == pytest.approx(v[f"L{k}2{j}"] / (v[f"omega{k}"] * v[f"L{k}1"]), rel=1e-9)
        Ew = 1j * v["E1"] + v["E2"]
        c14 = 1j * complex(v["L14"], v.get("L14i", 0.0)) / (v["omega1"] * v["L11"]) * Ew**3
        assert complex(-v["J14r"], v["J14"]) == pytest.approx(c14, rel=1e-9)
