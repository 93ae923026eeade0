"""The one base of every expected failure: bad input, an output that cannot be used, a build.

The command line prints such an error's message and exits non-zero; anything else is a bug and
gets a traceback with a line asking to report it. It is a ValueError, so callers of the Python API
that catch ValueError keep working.
"""


class RobochaosError(ValueError):
    """An expected failure whose message names the thing and what is allowed."""


class OutputError(RobochaosError):
    """An output that cannot be written (a folder that cannot be made or written, a wrong suffix);
    raised before any work starts."""


class ParameterError(RobochaosError):
    """A parameter, start or setting that is not allowed."""
