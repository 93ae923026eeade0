"""Load a system description from a user's Python file: it must define `system`, a `System`
(or `problem`, an `MMSProblem`).

A system file is Python and is run, as an import would run it: only files ending in `.py` are
loaded, always as source (a compiled extension is never loaded as a system), with what the file
prints sent to stderr, at the file-descriptor level too (so `--json` output stays clean), and a
`sys.exit()` in the file reported as an error, not obeyed.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib.machinery
import importlib.util
import os
import sys
from pathlib import Path

from .system import System, SystemDefinitionError


def load_system_file(path) -> System:
    return _load(path, "system", System, "system = System(...)", "from robochaos import System")


def load_problem_file(path):
    """A multiple-scales problem: the file must define `problem`, an `MMSProblem`."""
    from .mms.problem import MMSProblem

    return _load(path, "problem", MMSProblem, "problem = MMSProblem(...)", "from robochaos import MMSProblem")


def require_file(path) -> Path:
    """`path` as a Path, or a SystemDefinitionError naming it if it is not a Python file."""
    path = Path(path)
    if not path.is_file():
        raise SystemDefinitionError(f"system file {str(path)!r} does not exist")
    if path.suffix != ".py":
        raise SystemDefinitionError(
            f"system file {str(path)!r} is not a Python file: a system is described in a "
            "file ending in .py (docs/systems.md)"
        )
    return path


@contextlib.contextmanager
def _stdout_to_stderr():
    """What runs inside goes to stderr, Python's print and the file descriptor alike (os.write(1, ...)
    or a C library's printf), so that `--json` output stays clean."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        os.dup2(2, 1)
        with contextlib.redirect_stdout(sys.stderr):
            yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


def _load(path, attr, kind, example, how):
    path = require_file(path)
    name = "robochaos_user_system_" + hashlib.sha256(path.read_bytes()).hexdigest()[:16]
    loader = importlib.machinery.SourceFileLoader(name, str(path))
    spec = importlib.util.spec_from_loader(name, loader)
    module = importlib.util.module_from_spec(spec)
    try:
        with _stdout_to_stderr():
            loader.exec_module(module)
    except SystemDefinitionError:
        raise
    except SystemExit as exc:
        raise SystemDefinitionError(
            f"system file {str(path)!r} called sys.exit({exc.code!r}) while it was "
            "loaded; a system file must only define the system"
        ) from None
    except Exception as exc:
        raise SystemDefinitionError(f"system file {str(path)!r} failed to run: {type(exc).__name__}: {exc}") from exc
    value = getattr(module, attr, None)
    if not isinstance(value, kind):
        raise SystemDefinitionError(
            f"system file {str(path)!r} must define `{example}` ({how}); found {type(value).__name__}"
        )
    return value
