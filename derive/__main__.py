"""`make derive`: regenerate generated/ for every built-in system, or one user system file.

Built-in systems: the full equations (derive/models/pd.py, model_based.py) and the slow flows
of the multiple-scales engine (derive/models/pd_mms.py, model_based_mms.py, variants paper and
consistent). The symbolic work is cached by a hash of every source it depends on (derive/,
templates/, the sympy and symengine versions): a rerun with nothing changed only copies.
"""
from __future__ import annotations

import argparse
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

from ..paths import cache_root, generated_dir
from .codegen import derive_kernels
from .load import load_problem_file, load_system_file, require_file
from .render import MANIFEST_FILE, templates_dir, write_system
from .system import SystemDefinitionError

FULL = ("pd", "model_based")                        # modules defining `system`
SLOW = (("pd_slowflow_paper", "pd_mms", "paper"),  # (folder, module defining slow_flow(variant), variant)
        ("pd_slowflow_consistent", "pd_mms", "consistent"),
        ("model_slowflow_paper", "model_based_mms", "paper"),
        ("model_slowflow_consistent", "model_based_mms", "consistent"))
DERIVATION_FILE = "derivation.md"


def sources_hash() -> str:
    """Everything the generated files depend on: the derive/ sources, the templates, the versions."""
    h = hashlib.sha256(f"sympy {sp.__version__} symengine {symengine.__version__}".encode())
    here = Path(__file__).resolve().parent
    for path in sorted([*here.rglob("*.py"), *templates_dir().glob("*.j2")]):
        h.update(str(path.relative_to(path.parents[1])).encode() + b"\0" + path.read_bytes())
    return h.hexdigest()


def _cached(key: str, build) -> Path:
    """The cache folder for `key`, filled by `build(folder)` first if it is not there."""
    cached = cache_root() / "derive" / hashlib.sha256(key.encode()).hexdigest()[:32]
    if not cached.is_dir():
        tmp = cached.with_name(cached.name + f".tmp{os.getpid()}")
        shutil.rmtree(tmp, ignore_errors=True)
        build(tmp)
        try:
            os.replace(tmp, cached)
        except OSError:  # another process filled the cache first: same bytes
            shutil.rmtree(tmp, ignore_errors=True)
    return cached


def _copy_into(cached: Path, outdir: Path) -> list[Path]:
    """Copy a cache folder into outdir; the files that changed."""
    outdir.mkdir(parents=True, exist_ok=True)
    changed = []
    for f in sorted(cached.iterdir()):
        target = outdir / f.name
        if not target.exists() or target.read_bytes() != f.read_bytes():
            shutil.copyfile(f, target)
            changed.append(target)
    return changed


def _full(name):
    def build(folder):
        system = import_module(f"robochaos.derive.models.{name}").system
        write_system(derive_kernels(system), folder, f"derive/models/{name}.py")
    return build


def write_slow_flow(system, coeffs, res, folder, source) -> list[Path]:
    """The slow flow's kernels, manifest and derivation document."""
    from .mms.report import derivation_markdown
    kernels = derive_kernels(system)
    changed = write_system(kernels, folder, source)
    doc = folder / DERIVATION_FILE
    text = derivation_markdown(res, system, coeffs, source, kernels.input_hash)
    if not doc.exists() or doc.read_text() != text:
        doc.write_text(text)
        changed.append(doc)
    return changed


def _slow(module, variant):
    def build(folder):
        system, coeffs, res = import_module(f"robochaos.derive.models.{module}").slow_flow(variant)
        write_slow_flow(system, coeffs, res, folder, f"derive/models/{module}.py (variant {variant})")
    return build


def _system_file(path):
    def build(folder):
        write_system(derive_kernels(load_system_file(path)), folder, str(path))
    return build


def _slow_flow_file(path):
    def build(folder):
        from .mms.engine import solve
        from .mms.forms import slow_flow_system
        prob = load_problem_file(path)
        res = solve(prob)
        system, coeffs = slow_flow_system(res, prob.name, prob.description)
        write_slow_flow(system, coeffs, res, folder, str(path))
    return build


USER_FILES = {"system": _system_file, "slowflow": _slow_flow_file}


def derived_file(path, kind: str) -> Path:
    """The derived folder of a user's file, `system` (its `system`) or `slowflow` (the slow flow of
    its `problem`), cached by the file's bytes and the derive sources like the built-in systems
    (a module the file imports is not part of the key)."""
    digest = hashlib.sha256(require_file(path).read_bytes()).hexdigest()
    return _cached(f"{sources_hash()}|{kind}|{digest}", USER_FILES[kind](path))


def derive_builtin(outdir: Path) -> list[Path]:
    base = sources_hash()
    jobs = [(name, _full(name)) for name in FULL]
    jobs += [(folder, _slow(module, variant)) for folder, module, variant in SLOW]
    changed = []
    for name, build in jobs:
        t0 = time.perf_counter()
        changed += _copy_into(_cached(f"{base}|{name}", build), outdir / name)
        print(f"derived {name} in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    return changed


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m robochaos.derive", description=__doc__.splitlines()[0])
    ap.add_argument("--system", help="a user system file (defines `system = System(...)`)")
    ap.add_argument("--slowflow", help="a user file defining `problem = MMSProblem(...)`: derive its slow flow")
    ap.add_argument("--out", type=Path, help="output folder (default: generated/, or generated/<name> for a file)")
    args = ap.parse_args(argv)
    try:
        if args.slowflow or args.system:
            kind, path = ("slowflow", args.slowflow) if args.slowflow else ("system", args.system)
            folder = derived_file(path, kind)
            name = json.loads((folder / MANIFEST_FILE).read_text())["name"]
            changed = _copy_into(folder, args.out or generated_dir() / name)
        else:
            changed = derive_builtin(args.out or generated_dir())
    except (SystemDefinitionError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    for path in changed:
        print(f"wrote {path}", file=sys.stderr)
    if not changed:
        print("generated/ is up to date", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
