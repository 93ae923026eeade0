"""Shared fixtures: compiled models (built once per session into the normal kernel cache)."""

from __future__ import annotations

import os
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
    caches as a user's file is (robochaos.load), so tests/prebuild.py can have it ready."""
    import robochaos

    return lambda name: robochaos.load(system_file(name))


PREBUILD_FROM = 100  # tests collected: a run of the suite, not of one file, prebuilds


@pytest.fixture(scope="session", autouse=True)
def prebuild(request):
    """Derive and compile the systems the suite loads, one process per core, beside the first tests
    (tests/prebuild.py); a test that needs a module being built waits on the cache's lock for it.
    Only for a run of the suite (a run of a few tests builds what they need), and once for all of
    pytest-xdist's workers."""
    import subprocess
    import sys

    worker = os.environ.get("PYTEST_XDIST_WORKER", "gw0")  # one prebuild for all of xdist's workers
    if len(request.session.items) < PREBUILD_FROM or worker != "gw0":
        yield None
        return
    proc = subprocess.Popen(
        [sys.executable, str(Path(__file__).with_name("prebuild.py"))],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    yield proc
    proc.terminate()  # it finishes the modules in progress
    proc.wait(timeout=300)


@pytest.fixture
def rng():
    return np.random.default_rng(SEED)
