"""The names of a map's per-point fields (the NetCDF variables and CSV columns), one function per
family: the fields' definitions (runtime/methods/), the records that fill them and the readers
(the study, the plots) spell a name in one place. Public as `robochaos.keys`."""

from __future__ import annotations


def field(prefix: str, name: str) -> str:
    """A method's own field: field("full", "lambda1") is full_lambda1 (prefixes sf, full, fl, st)."""
    return f"{prefix}_{name}"


def frequency(name: str) -> str:
    """A natural frequency of the slow flow's linear part: sf_omega1."""
    return f"sf_{name}"


def fixed_point(label: str) -> str:
    """A coordinate of the slow flow's fixed point nearest the desired motion: sf_fp_x."""
    return f"sf_fp_{label}"


def characteristic(k: int) -> str:
    """Coefficient a_k of the characteristic polynomial there (eq. 30-31): sf_a4."""
    return f"sf_a{k}"


def hurwitz(k: int) -> str:
    """Hurwitz determinant Delta_k (h_k of eq. 35): sf_h2."""
    return f"sf_h{k}"


def tracking(error: str) -> str:
    """The largest |error| after the transient (a robot's tracking error): full_track_e1."""
    return f"full_track_{error}"


def multiplier(k: int, part: str) -> str:
    """Floquet multiplier k (largest modulus first), part "re" or "im": fl_mult1_re."""
    return f"fl_mult{k}_{part}"


def orbit_state(state: str) -> str:
    """The period-1 orbit's state at t0: fl_state_theta1."""
    return f"fl_state_{state}"


def harmonic(j: int, state: str) -> str:
    """The period-1 orbit's amplitude of `state` at j times the forcing frequency: fl_harmonic1_theta1."""
    return f"fl_harmonic{j}_{state}"


def strobe(state: str, k: int) -> str:
    """`state` at the k-th stroboscopic sample after the transient: st_theta1_0."""
    return f"{_strobe_head(state)}{k}"


def _strobe_head(state: str) -> str:
    return f"st_{state}_"


def strobe_samples(names, state: str) -> list[str]:
    """The stroboscopic samples of `state` among `names` (a dataset's variables), in time order."""
    head = _strobe_head(state)
    return sorted(
        (v for v in names if v.startswith(head) and v[len(head) :].isdigit()), key=lambda v: int(v[len(head) :])
    )


def trackings(names) -> list[str]:
    """The tracking-error fields among `names`."""
    head = tracking("")
    return [v for v in names if v.startswith(head)]
