"""Shared fixtures: compiled models (built once per session into the normal kernel cache)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from robochaos.base.seeds import SEED
from robochaos.derive.codegen import derive_kernels
from robochaos.derive.render import write_system
from robochaos.runtime.model import load_model

ROOT = Path(__file__).resolve().parents[1]
SYSTEMS = Path(__file__).with_name("systems")


@pytest.fixture(scope="session")
def pd():
    return load_model("pd")


@pytest.fixture(scope="session")
def mb():
    return load_model("model")


def write_system_dir(system, outdir):
    out = Path(outdir) / system.name
    write_system(derive_kernels(system), out, str(system.name))
    return out


def system_file(name: str) -> Path:
    """A system file of examples/ or tests/systems/ by name."""
    path = ROOT / "examples" / f"{name}.py"
    return path if path.exists() else SYSTEMS / f"{name}.py"


@pytest.fixture(scope="session")
def user_model():
    """A system file from examples/ or tests/systems/ by name, derived and compiled through the
    caches as a user's file is (robochaos.load): once per machine, whichever test or pytest-xdist
    worker asks first (the others wait on the cache's lock)."""
    import robochaos

    return lambda name: robochaos.load(system_file(name))


@pytest.fixture
def rng():
    return np.random.default_rng(SEED)
