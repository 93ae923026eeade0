"""Shared fixtures: compiled models (built once per session into the normal kernel cache)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from robochaos.base.seeds import SEED
from robochaos.derive.codegen import derive_kernels
from robochaos.derive.load import load_system_file
from robochaos.derive.render import write_system
from robochaos.runtime.model import Model, load_model

ROOT = Path(__file__).resolve().parents[1]
SYSTEMS = Path(__file__).with_name("systems")


@pytest.fixture(scope="session")
def pd():
    return load_model("pd")


@pytest.fixture(scope="session")
def mb():
    return load_model("model")


def derive_file(path, outdir) -> Model:
    system = load_system_file(path)
    return Model(write_system_dir(system, outdir))


def write_system_dir(system, outdir):
    out = Path(outdir) / system.name
    write_system(derive_kernels(system), out, str(system.name))
    return out


@pytest.fixture(scope="session")
def user_model(tmp_path_factory):
    """Derive and compile a system file from examples/ or tests/systems/ by name."""
    cache = {}

    def get(name):
        if name not in cache:
            path = ROOT / "examples" / f"{name}.py"
            if not path.exists():
                path = SYSTEMS / f"{name}.py"
            cache[name] = derive_file(path, tmp_path_factory.mktemp(name))
        return cache[name]

    return get


@pytest.fixture
def rng():
    return np.random.default_rng(SEED)
