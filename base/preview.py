"""Whether the kernels run compiled or in the preview (plain Python, no compiler): one switch for
the process, kept in the environment ($ROBOCHAOS_PREVIEW) so that the processes it starts (a Dask
cluster's workers on this machine) inherit it."""

from __future__ import annotations

import os

ENV = "ROBOCHAOS_PREVIEW"


def previewing() -> bool:
    """Whether the preview is on: $ROBOCHAOS_PREVIEW set to anything but empty or 0."""
    return os.environ.get(ENV, "") not in ("", "0")


def engine() -> str:
    """The engine results are computed with, as recorded beside them: "compiled" or "preview"."""
    return "preview" if previewing() else "compiled"


class preview:
    """Run everything through the preview's plain-Python kernels: nothing compiled, the same
    numbers, about 200 times slower (docs/runtime.md, "The preview").

    Parameters
    ----------
    on : bool
        True for the preview, False for the compiled kernels: from now on, or as a context
        manager until its block ends.

    Examples
    --------
    >>> import robochaos
    >>> with robochaos.preview():
    ...     res = robochaos.lyapunov("pd", {"Kp": 54, "Kv": 1}, t_end=300.0, transient=50.0)
    """

    def __init__(self, on: bool = True):
        self._before = os.environ.get(ENV)
        os.environ[ENV] = "1" if on else "0"

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self._before is None:
            os.environ.pop(ENV, None)
        else:
            os.environ[ENV] = self._before
