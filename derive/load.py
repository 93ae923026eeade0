"""Load a system description from a user's Python file: it must define `system`, a `System`."""
from __future__ import annotations

import hashlib
import importlib.util
from pathlib import Path

from .system import System, SystemDefinitionError


def load_system_file(path) -> System:
    path = Path(path)
    if not path.is_file():
        raise SystemDefinitionError(f"system file {str(path)!r} does not exist")
    name = "robochaos_user_system_" + hashlib.sha256(path.read_bytes()).hexdigest()[:16]
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(module)
    except SystemDefinitionError:
        raise
    except Exception as exc:
        raise SystemDefinitionError(f"system file {str(path)!r} failed to run: {type(exc).__name__}: {exc}") from exc
    system = getattr(module, "system", None)
    if not isinstance(system, System):
        raise SystemDefinitionError(
            f"system file {str(path)!r} must define `system = System(...)` "
            f"(from robochaos.derive.system import System); found {type(system).__name__}")
    return system
