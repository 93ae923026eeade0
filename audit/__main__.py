"""`make audit`: python -m robochaos.audit [--out out], the same as `robochaos audit`."""

import sys

from robochaos.cli import main

if __name__ == "__main__":
    sys.exit(main(["audit", *sys.argv[1:]]))
