"""`make audit`: python -m robochaos.audit [--out out], the same as `robochaos audit`."""

import argparse
import sys
from pathlib import Path

from .report import main

if __name__ == "__main__":
    ap = argparse.ArgumentParser(prog="python -m robochaos.audit", description=__doc__)
    ap.add_argument("--out", type=Path, default=Path("out"), help="output folder; default %(default)s")
    sys.exit(main(ap.parse_args().out))
