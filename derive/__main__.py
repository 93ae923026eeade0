"""`make derive`: regenerate generated/ for every built-in system, or one user system file.

Built-in systems (derive/builtin.py): the full equations (derive/models/pd.py, model_based.py)
and the slow flows of the multiple-scales engine (derive/models/pd_mms.py, model_based_mms.py,
variants paper and consistent), and the registry generated/index.json. The work is cached
(derive/pipeline.py): a rerun with nothing changed only copies.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..base.paths import generated_dir
from .pipeline import copy_into, derive_builtin, derived_file
from .render import MANIFEST_FILE
from .system import SystemDefinitionError


def _outside_generated(out: Path) -> Path:
    """out, unless it lies in the project's generated/ (the built-in systems, rewritten only by
    `make derive`): a user file's kernels never go there."""
    if out.resolve().is_relative_to(generated_dir().resolve()):
        raise SystemDefinitionError(
            f"--out {out}: generated/ holds the built-in systems and is rewritten only by "
            "`make derive`; write a user file's kernels elsewhere"
        )
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m robochaos.derive", description=__doc__.splitlines()[0])
    ap.add_argument("--system", help="a user system file (defines `system = System(...)`)")
    ap.add_argument("--slowflow", help="a user file defining `problem = MMSProblem(...)`: derive its slow flow")
    ap.add_argument(
        "--out",
        type=Path,
        help="output folder (default: generated/ for the built-in systems; "
        "derived/<name> in the current folder for a file)",
    )
    args = ap.parse_args(argv)
    try:
        if args.slowflow or args.system:
            kind, path = ("slowflow", args.slowflow) if args.slowflow else ("system", args.system)
            if args.out:
                _outside_generated(args.out)
            folder = derived_file(path, kind)
            name = json.loads((folder / MANIFEST_FILE).read_text())["name"]
            changed = copy_into(folder, _outside_generated(args.out or Path("derived") / name))
        else:
            changed = derive_builtin(args.out or generated_dir())
    except (SystemDefinitionError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    for path in changed:
        print(f"wrote {path}", file=sys.stderr)
    if not changed:
        print(f"{'the output' if args.slowflow or args.system else 'generated/'} is up to date", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
