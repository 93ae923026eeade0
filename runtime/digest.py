"""The digest of the Python code that computes a result: the sources of some robochaos modules and
of every robochaos module they import, transitively, found by reading their import statements
(nothing is run). Part of a sweep's journal key, so that a resume after a change to any module
that computes a point is refused rather than mixed with the points computed before it."""

from __future__ import annotations

import ast
import hashlib
import importlib.util
from functools import cache
from pathlib import Path

PACKAGE = "robochaos"


@cache
def _spec(name: str):
    try:
        return importlib.util.find_spec(name)
    except (ImportError, ValueError):
        return None


def _is_submodule(package: str, name: str) -> bool:
    """Whether `package` is a package with a module `name` (looked up on disk, nothing imported)."""
    spec = _spec(package)
    locations = (spec.submodule_search_locations or []) if spec else []
    return any((Path(d) / f"{name}.py").is_file() or (Path(d) / name / "__init__.py").is_file() for d in locations)


def _imports(name: str, path: str, is_package: bool) -> set[str]:
    """The robochaos modules that module `name` (source at `path`) imports."""
    package = name if is_package else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(open(path, "rb").read(), path)):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = (
                importlib.util.resolve_name("." * node.level + (node.module or ""), package)
                if node.level
                else node.module or ""
            )
            found.add(base)
            found.update(f"{base}.{a.name}" for a in node.names if _is_submodule(base, a.name))
    return {m for m in found if m == PACKAGE or m.startswith(PACKAGE + ".")}


@cache
def closure(*roots: str) -> dict[str, str]:
    """Module name -> source file, for `roots` and every robochaos module they import."""
    todo, files = list(roots), {}
    while todo:
        name = todo.pop()
        if name in files:
            continue
        spec = _spec(name)
        if spec is None or not spec.origin or not spec.origin.endswith(".py"):
            continue
        files[name] = spec.origin
        todo.extend(_imports(name, spec.origin, spec.submodule_search_locations is not None))
    return files


@cache
def source_digest(*roots: str) -> str:
    """The sha256 over the names and sources of `closure(*roots)`."""
    h = hashlib.sha256()
    for name, path in sorted(closure(*roots).items()):
        h.update(name.encode() + b"\0" + open(path, "rb").read() + b"\0")
    return h.hexdigest()
