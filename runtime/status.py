"""Outcome codes of an integration: the one table. The engine gets them as a Cython enum
(`ST_<NAME>`, `engine_enum`) that runtime/build.py writes beside engine.pxi for every build."""

OK = 0
CODES = {
    0: ("ok", "finished"),
    1: ("nonfinite", "the state or its derivative became NaN or infinite"),
    2: ("unbounded", "a state left the bound |y_i| <= max_norm (the trajectory diverges)"),
    3: ("step_too_small", "the step size fell below the resolution of the time (stiff or singular)"),
    4: (
        "max_steps",
        "the step budget ran out before the end time (or would: spent at more than "
        "twice the pace that fits the run into it)",
    ),
    5: (
        "tangent_collapse",
        "a tangent vector became zero, infinite or NaN while the state stayed finite "
        "(the Jacobian is infinite or undefined on the trajectory)",
    ),
}


def describe(code: int, t_stop: float) -> tuple[str, str]:
    """(status name, message with the time it happened)."""
    name, what = CODES[code]
    return name, ("finished" if code == OK else f"{what}, at t = {t_stop:.6g}")


def engine_enum() -> str:
    """The codes as the engine's Cython enum, ST_OK = 0, ST_NONFINITE = 1, ..."""
    return "cdef enum:\n" + "".join(f"    ST_{name.upper()} = {code}\n" for code, (name, _) in sorted(CODES.items()))
