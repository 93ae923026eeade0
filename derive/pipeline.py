"""What `make derive` runs: the built-in systems, a user's file or `System` object, and the cache.

The symbolic work is cached by a hash of every source it depends on (derive/, templates/, the
sympy and symengine versions) and of the system it derives: a rerun with nothing changed only
copies.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import sys
import time
from importlib import import_module
from pathlib import Path

import symengine
import sympy as sp

from ..base.locks import exclusive
from ..base.paths import INDEX_FILE, cache_root
from . import builtin
from .codegen import KernelSource, derive_kernels, equations_of, input_hash, kernel_hash
from .load import load_problem_file, load_system_file, require_file
from .render import MANIFEST_FILE, templates_dir, write_system
from .system import System, SystemDefinitionError

DERIVATION_FILE = "derivation.md"


def sources_hash() -> str:
    """Everything the generated files depend on: the derive/ sources, the templates, the versions."""
    h = hashlib.sha256(f"sympy {sp.__version__} symengine {symengine.__version__}".encode())
    here = Path(__file__).resolve().parent
    for path in sorted([*here.rglob("*.py"), here.parent / "base" / "roots.py", *templates_dir().glob("*.j2")]):
        h.update(str(path.relative_to(path.parents[1])).encode() + b"\0" + path.read_bytes())
    return h.hexdigest()


DIGESTS = ".digests.json"  # in each cache folder: every file's sha256, checked before the folder is used


def _digests(folder: Path) -> dict:
    files = [f for f in sorted(folder.iterdir()) if f.is_file() and f.name != DIGESTS]  # not a __pycache__
    return {f.name: hashlib.sha256(f.read_bytes()).hexdigest() for f in files}


def _intact(folder: Path) -> bool:
    """Whether a cache folder holds exactly the files its digests name, with those bytes."""
    try:
        return json.loads((folder / DIGESTS).read_text()) == _digests(folder)
    except (OSError, ValueError):
        return False


def _cached(key: str, build, label: str) -> Path:
    """The cache folder for `key`, filled by `build(folder)` first if it is not there or is damaged
    (a file truncated, emptied or removed since it was written: derived again, with a line saying so)."""
    cached = cache_root() / "derive" / hashlib.sha256(key.encode()).hexdigest()[:32]
    if cached.is_dir() and _intact(cached):
        return cached
    with exclusive(cached.with_name(cached.name + ".lock")):  # another process deriving it: wait for it
        if cached.is_dir() and not _intact(cached):
            print(
                f"robochaos: the cached derivation of {label} ({cached}) is damaged or incomplete; deriving it again",
                file=sys.stderr,
                flush=True,
            )
            dead = cached.with_name(cached.name + f".damaged{os.getpid()}")
            with contextlib.suppress(OSError):
                os.replace(cached, dead)
            shutil.rmtree(dead, ignore_errors=True)
        if not cached.is_dir():
            print(f"robochaos: deriving {label} (sympy; cached in {cached.parent})", file=sys.stderr, flush=True)
            tmp = cached.with_name(cached.name + f".tmp{os.getpid()}")
            shutil.rmtree(tmp, ignore_errors=True)
            build(tmp)
            (tmp / DIGESTS).write_text(json.dumps(_digests(tmp), indent=1) + "\n")
            os.replace(tmp, cached)
    return cached


class Stages:
    """Progress lines of a derivation on stderr, one per stage with its time: `robochaos:   lorenz:
    Jacobian (0.2 s)`."""

    def __init__(self, label: str):
        self.label, self.t = label, time.perf_counter()

    def __call__(self, text: str):
        now = time.perf_counter()
        print(f"robochaos:   {self.label}: {text} ({now - self.t:.1f} s)", file=sys.stderr, flush=True)
        self.t = now


EQUATIONS_FILE = "equations.json"


def derived_kernels(system: System) -> KernelSource:
    """`derive_kernels(system)` with its expensive stage (the derived constants, rhs, Jacobian,
    variational equations and errors) cached by the equations alone (kernel_hash): editing a
    default, bound, description, label, unit or start of a file derives only what changed."""
    stage, built = Stages(system.name), []

    def build(folder):
        folder.mkdir(parents=True)
        (folder / EQUATIONS_FILE).write_text(json.dumps(equations_of(derive_kernels(system, stage)), indent=1) + "\n")
        built.append(folder)

    cached = _cached(f"{sources_hash()}|equations|{kernel_hash(system)}", build, f"the equations of {system.name}")
    return derive_kernels(system, None if built else stage, json.loads((cached / EQUATIONS_FILE).read_text()))


def copy_into(cached: Path, outdir: Path) -> list[Path]:
    """Copy a cache folder into outdir; the files that changed."""
    outdir.mkdir(parents=True, exist_ok=True)
    changed = []
    for f in sorted(cached.iterdir()):
        if f.name == DIGESTS or not f.is_file():
            continue
        target = outdir / f.name
        if not target.exists() or target.read_bytes() != f.read_bytes():
            shutil.copyfile(f, target)
            changed.append(target)
    return changed


def write_slow_flow(system, coeffs, res, folder, source) -> list[Path]:
    """The slow flow's kernels, manifest and derivation document."""
    from .mms.report import derivation_markdown

    for w in res.warnings:  # in the derivation document too
        print(f"robochaos: warning ({system.name}): {w}", file=sys.stderr)
    kernels = derive_kernels(system, Stages(system.name))
    changed = write_system(kernels, folder, source)
    doc = folder / DERIVATION_FILE
    text = derivation_markdown(res, system, coeffs, source, kernels.input_hash)
    if not doc.exists() or doc.read_text() != text:
        doc.write_text(text)
        changed.append(doc)
    return changed


def _full(module):
    def build(folder):
        system = import_module(f"robochaos.derive.models.{module}").system
        write_system(derive_kernels(system), folder, f"derive/models/{module}.py")

    return build


def _slow(module, variant):
    def build(folder):
        system, coeffs, res = import_module(f"robochaos.derive.models.{module}").slow_flow(variant)
        write_slow_flow(system, coeffs, res, folder, f"derive/models/{module}.py (variant {variant})")

    return build


def _problem(problem, source):
    def build(folder):
        from .mms.engine import solve
        from .mms.forms import slow_flow_system

        res = solve(problem)
        system, coeffs = slow_flow_system(res, problem.name, problem.description)
        write_slow_flow(system, coeffs, res, folder, source)

    return build


def derived_file(path, kind: str) -> Path:
    """The derived folder of a user's file, `system` (its `system`) or `slowflow` (the slow flow of
    its `problem`), cached by the file's bytes and the derive sources like the built-in systems
    (a module the file imports is not part of the key)."""
    if kind not in ("system", "slowflow"):
        raise ValueError(f"kind must be 'system' or 'slowflow', got {kind!r}")
    digest = hashlib.sha256(require_file(path).read_bytes()).hexdigest()
    if kind == "system":

        def build(folder):
            write_system(derived_kernels(load_system_file(path)), folder, str(path))
    else:

        def build(folder):
            _problem(load_problem_file(path), str(path))(folder)

    return _cached(f"{sources_hash()}|{kind}|{digest}", build, f"{kind} of {path}")


def derived_system(system: System) -> Path:
    """The derived folder of a `System` built in the session, cached by its content."""
    if not isinstance(system, System):
        raise SystemDefinitionError(f"expected a robochaos System, got {type(system).__name__}")

    def build(folder):
        write_system(derived_kernels(system), folder, f"System object {system.name!r}")

    return _cached(f"{sources_hash()}|object|{input_hash(system)}", build, f"system {system.name}")


def derived_problem(problem) -> Path:
    """The derived slow-flow folder of an `MMSProblem` built in the session, cached by its content
    (its printed form, which names every expression)."""
    from .mms.problem import MMSProblem

    if not isinstance(problem, MMSProblem):
        raise SystemDefinitionError(f"expected a robochaos MMSProblem, got {type(problem).__name__}")
    digest = hashlib.sha256(repr(problem).encode()).hexdigest()
    return _cached(
        f"{sources_hash()}|problem|{digest}",
        _problem(problem, f"MMSProblem object {problem.name!r}"),
        f"slow flow {problem.name}",
    )


def derive_builtin(outdir: Path) -> list[Path]:
    """Every built-in system into outdir, and the registry outdir/index.json."""
    base = sources_hash()
    jobs = [(name, _full(module)) for name, module, _ in builtin.FULL]
    jobs += [(folder, _slow(module, variant)) for folder, _, module, variant in builtin.SLOW_FLOWS]
    changed, descriptions = [], {}
    for name, build in jobs:
        t0 = time.perf_counter()
        changed += copy_into(_cached(f"{base}|{name}", build, name), outdir / name)
        descriptions[name] = json.loads((outdir / name / MANIFEST_FILE).read_text())["description"]
        print(f"derived {name} in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    index = outdir / INDEX_FILE
    text = json.dumps(builtin.index(descriptions), indent=2) + "\n"
    if not index.exists() or index.read_text() != text:
        index.write_text(text)
        changed.append(index)
    return changed
