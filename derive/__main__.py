"""`make derive`: regenerate generated/ for every built-in model, or one user system file."""
from __future__ import annotations

import argparse
import sys
import time
from importlib import import_module, resources
from pathlib import Path

from .codegen import derive_kernels
from .load import load_system_file
from .render import write_system
from .system import SystemDefinitionError

BUILTIN_MODELS = ("pd", "model_based")  # modules of robochaos.derive.models, each defining `system`


def generated_dir() -> Path:
    return Path(str(resources.files("robochaos.generated")))


def derive_builtin(outdir: Path) -> list[Path]:
    changed = []
    for name in BUILTIN_MODELS:
        t0 = time.perf_counter()
        system = import_module(f"robochaos.derive.models.{name}").system
        changed += write_system(derive_kernels(system), outdir / system.name, f"derive/models/{name}.py")
        print(f"derived {system.name} in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    return changed


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m robochaos.derive", description=__doc__)
    ap.add_argument("--system", help="a user system file (defines `system = System(...)`)")
    ap.add_argument("--out", type=Path, help="output folder (default: generated/, or generated/<name> for --system)")
    args = ap.parse_args(argv)
    try:
        if args.system:
            system = load_system_file(args.system)
            out = args.out or generated_dir() / system.name
            changed = write_system(derive_kernels(system), out, str(args.system))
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
