"""A system file that calls sys.exit while it is loaded: an error, not an exit of robochaos."""

import sys

sys.exit(3)
