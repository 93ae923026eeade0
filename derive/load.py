"""Load a system description from a user's Python file: it must define `system`, a `System`."""
from __future__ import annotations

import hashlib
import importlib.util
from pathlib import Path

from .system import System, SystemDefinitionError


def load_system_file(path) -> System:
    return _load(path, "system", System, "system = System(...)", "from robochaos.derive.system import System")


def load_problem_file(path):
    """A multiple-scales problem: the file must define `problem`, an `MMSProblem`."""
    from .mms.problem import MMSProblem
    return _load(path, "problem", MMSProblem, "problem = MMSProblem(...)",
                 "from robochaos.derive.mms.problem import MMSProblem")


def require_file(path) -> Path:
    """`path` as a Path, or a SystemDefinitionError naming it if there is no such file."""
    path = Path(path)
    if not path.is_file():
        raise SystemDefinitionError(f"system file {str(path)!r} does not exist")
    return path


def _load(path, attr, kind, example, how):
    path = require_file(path)
    name = "robochaos_user_system_" + hashlib.sha256(path.read_bytes()).hexdigest()[:16]
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(module)
    except SystemDefinitionError:
        raise
    except Exception as exc:
        raise SystemDefinitionError(f"system file {str(path)!r} failed to run: {type(exc).__name__}: {exc}") from exc
    value = getattr(module, attr, None)
    if not isinstance(value, kind):
        raise SystemDefinitionError(
            f"system file {str(path)!r} must define `{example}` ({how}); found {type(value).__name__}")
    return value
