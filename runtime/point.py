"""What a map computes at one point, for any system and any slow flow.

slowflow, the paper's method (sec. 4-5) for a slow flow of any size: the fixed points, the
Routh-Hurwitz verdict (eq. 29-35, any n) at the one nearest the desired motion (smallest
amplitude); where that verdict is not "asymptotically stable", the largest Lyapunov exponent of
the slow flow from its `small` start decides. full: the largest Lyapunov exponent of the full
equations from the chosen start (rest by default, as `lyap`), and the system's errors (the
tracking error of a robot) on the attractor. floquet: the period-1 orbit, continued along a line
of points from the orbits before (`continued_run`), else from a transient (`floquet_point`).

A point never raises: a failure is a status with a reason.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import partial

import numpy as np

from ..base.seeds import SEED
from . import keys
from .lyapunov import lyapunov_spectrum
from .orbit import (
    ORBIT_DEFAULTS,
    SYMMETRY_TOL,
    check_declarations,
    converged,
    orbit_base,
    periodic_orbit,
    stability,
    symmetry_verdict,
)
from .stability import fixed_points

# Map classes, in the paper's marker scheme (Fig. 2, 4): small dots, circles, black dots.
CLASSES = ("stable_routh_hurwitz", "stable_lyapunov", "chaotic", "marginal", "failed", "transient_chaos")
STATUSES = ("ok", "unbounded", "not_converged", "failed")
# The Floquet map's classes (map --method floquet): the period-1 orbit's stability and, where it is
# unstable, how its largest multiplier left the unit circle (through +1: a fold or a pitchfork;
# through -1: a period doubling; a complex pair: a torus, Neimark-Sacker), or no orbit found.
FLOQUET_CLASSES = (
    "stable",
    "unstable_real_positive",
    "unstable_real_negative",
    "unstable_complex",
    "boundary",
    "not_found",
)
FLAGS = {"c": CLASSES, "s": STATUSES, "o": FLOQUET_CLASSES}  # the categorical field kinds and their names
# A Floquet map's settings: the orbit defaults with the flow map to 1e-7 (the multipliers within 8e-8
# of rtol 1e-10's on PD, 12x inside boundary_tol 1e-6; 4x fewer steps than the single orbit's
# 1e-10), fewer Newton iterations, and Newton from a transient only where its residual is below the
# state's size (max_start_residual); continuation from the neighbours' orbits gets NEIGHBOUR_ITER.
FLOQUET_MAP_DEFAULTS = {
    **ORBIT_DEFAULTS,
    "rtol": 1e-7,
    "atol": 1e-9,
    "tol": 1e-7,
    "max_iter": 8,
    "max_start_residual": 1.0,
}
NEIGHBOUR_ITER = 5
_STATUS_OF = {"ok": 0, "nonfinite": 1, "unbounded": 1, "step_too_small": 2, "max_steps": 2, "tangent_collapse": 2}
_CLASS_OF = {"stable": 1, "chaotic": 2, "marginal": 3, "transient_chaos": 5}
FP_STARTS = 64  # Newton starts per map point (a single point uses 400: runtime/stability.py)
FP_SEED = SEED
_OMEGA = re.compile(r"omega\d+")


@dataclass(frozen=True)
class Field:
    """One per-point result: kind f (float), i (int), c (class), s (status), o (Floquet class)."""

    name: str
    kind: str
    description: str
    units: str = "1"


def slow_start(slow) -> str:
    """The slow flow's start for its exponent: `small` (every amplitude 0.01) where it declares one."""
    return "small" if "small" in slow.start_names else "rest"


def _per_time(model) -> str:
    return f"1/{model.manifest['time']}"


def slow_fields(slow) -> list[Field]:
    """The sf_* fields of a slow flow with n states: a_n..a_0 and h1, h2..h_(n-1) (eq. 35 for n = 4)."""
    n, t = slow.n, _per_time(slow)
    omegas = [c for c in slow.manifest["constants"] if _OMEGA.fullmatch(c)]
    return [
        Field("sf_class", "c", "slow-flow verdict (the paper's method)"),
        Field("sf_status", "s", "slow-flow outcome"),
        *[
            Field(
                keys.frequency(w),
                "f",
                f"natural frequency {w} of the slow flow's linear part (per unit "
                f"{slow.manifest['time']}; 1 is the forcing frequency)",
                t,
            )
            for w in omegas
        ],
        Field("sf_n_fixed", "i", "fixed points found"),
        Field("sf_n_stable", "i", "of them asymptotically stable (Routh-Hurwitz)"),
        *[
            Field(
                keys.fixed_point(lab),
                "f",
                f"slow-flow fixed point nearest the desired motion: {lab}",
                slow.units.get(s, "1"),
            )
            for s, lab in zip(slow.states, slow.state_labels)
        ],
        Field("sf_fp_residual", "f", "max |rhs| at that fixed point", t),
        *[
            Field(keys.characteristic(k), "f", f"characteristic polynomial coefficient a{k} (eq. 30-31)")
            for k in range(n, -1, -1)
        ],
        Field("sf_h1", "f", "h1 = min a_i (eq. 35)"),
        *[
            Field(keys.hurwitz(k), "f", f"Hurwitz determinant Delta_{k} (eq. 35's h{k} for four states)")
            for k in range(2, n)
        ],
        Field("sf_lambda1", "f", "largest Lyapunov exponent of the slow flow (NaN where Routh-Hurwitz decided)", t),
        *_block_fields("sf", slow),
    ]


def full_fields(full) -> list[Field]:
    t = _per_time(full)
    return [
        Field("full_class", "c", "full-equation verdict"),
        Field("full_status", "s", "full-equation outcome"),
        Field("full_lambda1", "f", "largest Lyapunov exponent of the full equations", t),
        *_block_fields("full", full),
        *[
            Field(
                keys.tracking(n),
                "f",
                f"largest |{n}| after the transient (the tracking error of a robot: {n}_d - {n})",
                full.units.get(n, "1"),
            )
            for n in full.error_names
        ],
    ]


def _block_fields(prefix: str, model) -> list[Field]:
    """The error and block statistics of the largest exponent (runtime/lyapunov.py)."""
    t = _per_time(model)
    return [
        Field(keys.field(prefix, "stderr"), "f", "its standard error over blocks", t),
        Field(keys.field(prefix, "first_block"), "f", "its estimate over the first block", t),
        Field(keys.field(prefix, "last_block"), "f", "its estimate over the last block", t),
        Field(keys.field(prefix, "positive_fraction"), "f", "the fraction of blocks where it is positive"),
        Field(
            keys.field(prefix, "settling_time"),
            "f",
            "transient_chaos: the model time where it settles (NaN otherwise)",
            model.units.get(model.manifest["time"], "1"),
        ),
        Field(
            keys.field(prefix, "stop_time"),
            "f",
            "the model time where the run ended (t_end; earlier where the "
            "sequential rule settled the verdict; transient + one forcing period "
            "where the run had settled on a stable period-1 orbit, stop_orbit)",
            model.units.get(model.manifest["time"], "1"),
        ),
    ]


def blank(fields) -> dict:
    return {f.name: (math.nan if f.kind == "f" else 0) for f in fields}


def failed(rec: dict, prefix: str, reason: str) -> dict:
    k = partial(keys.field, prefix)
    rec[k("class")] = FLOQUET_CLASSES.index("not_found") if prefix == "fl" else CLASSES.index("failed")
    rec[k("status")] = STATUSES.index("failed")
    rec[k("reason")] = reason
    return rec


def _lyapunov_into(rec: dict, prefix: str, model, params, start, settings):
    res = lyapunov_spectrum(model, params, start, exponents=1, **settings)
    values = {
        "status": _STATUS_OF[res.status],
        "reason": "" if res.status == "ok" else res.message,
        "class": _CLASS_OF.get(res.verdict, CLASSES.index("failed")),
        "lambda1": res.exponents[0],
        "stderr": res.stderr[0],
        "first_block": res.largest_first_block,
        "last_block": res.largest_last_block,
        "positive_fraction": res.positive_block_fraction,
        "settling_time": math.nan if res.settling_time is None else res.settling_time,
        "stop_time": res.t_stop,
    }
    rec.update({keys.field(prefix, name): v for name, v in values.items()})
    return res


def _why_not_finite(omegas: dict, c) -> str:
    """The likely cause of non-finite slow-flow coefficients, from the natural frequencies."""
    w = sorted(v for v in omegas.values() if math.isfinite(v))
    if any(v == 0 for v in w) or any(math.isclose(a, b, rel_tol=1e-12) for a, b in zip(w, w[1:])):
        return "a zero or double natural frequency"
    if np.isinf(c).any():
        return "an overflow (the parameters are too large for double precision)"
    return "a singular point of the coefficients (NaN)"


def slowflow_point(slow, params, settings, rh_rtol, fps=None) -> dict:
    """The paper's decision at one point: Routh-Hurwitz at the smallest fixed point, else the slow
    flow's largest Lyapunov exponent (a record of sf_* fields). `fps`: fixed points already found
    (default: FP_STARTS seeded Newton starts)."""
    c = slow.constants(params)
    rec = {keys.frequency(n): v for n, v in zip(slow.manifest["constants"], c) if _OMEGA.fullmatch(n)}
    if not np.all(np.isfinite(c)):
        bad = [n for n, v in zip(slow.manifest["constants"], c) if not math.isfinite(v)]
        return failed(
            rec,
            "sf",
            f"slow-flow coefficients not finite ({', '.join(bad[:3])}"
            f"{', ...' if len(bad) > 3 else ''}): {_why_not_finite(rec, c)}",
        )
    if fps is None:
        fps = fixed_points(slow, params, starts=FP_STARTS, seed=FP_SEED, rh_rtol=rh_rtol)
    rec["sf_n_fixed"] = len(fps)
    rec["sf_n_stable"] = sum(f.routh_hurwitz.verdict == "asymptotically stable" for f in fps)
    if fps:
        f = fps[0]  # sorted by amplitude: the response nearest the desired motion
        rh = f.routh_hurwitz
        rec.update({keys.fixed_point(n): v for n, v in zip(slow.state_labels, f.state)})
        rec["sf_fp_residual"] = f.residual
        rec.update({keys.characteristic(k): v for k, v in zip(range(len(rh.a) - 1, -1, -1), rh.a)})
        rec["sf_h1"] = rh.h1
        rec.update({keys.hurwitz(k): h for k, h in enumerate(rh.hurwitz, 2)})
        if rh.verdict == "asymptotically stable":
            rec.update(sf_class=CLASSES.index("stable_routh_hurwitz"), sf_status=0, sf_reason="")
            return rec
    _lyapunov_into(rec, "sf", slow, params, slow_start(slow), settings)
    return rec


def full_point(full, params, start, settings) -> dict:
    """The full equations' largest exponent from `start` and the errors on the attractor (full_* fields)."""
    rec = {}
    res = _lyapunov_into(rec, "full", full, params, start, settings)
    rec.update({keys.tracking(n): v for n, v in res.tracking_error.items()} if res.status == "ok" else {})
    return rec


def floquet_fields(full, settings) -> list[Field]:
    """The fl_* fields: the period-1 orbit, its multipliers, its stability class and the amplitudes of
    its harmonics 1..`harmonics` (of the forcing frequency)."""
    units = full.units
    return [
        Field("fl_class", "o", "the period-1 orbit's Floquet class"),
        Field("fl_status", "s", "shooting outcome"),
        Field("fl_max_modulus", "f", "largest Floquet multiplier modulus"),
        *[
            Field(keys.multiplier(k, part), "f", f"Floquet multiplier {k} (largest modulus first), {name} part")
            for k in range(1, full.n + 1)
            for part, name in (("re", "real"), ("im", "imaginary"))
        ],
        Field("fl_symmetric", "i", "1: a symmetric orbit, 0: asymmetric, -1: no symmetry declared or no orbit"),
        Field("fl_residual", "f", "shooting residual max|x(t0 + T) - x(t0)|"),
        Field("fl_iterations", "i", "Newton iterations"),
        Field("fl_from_neighbour", "i", "1: Newton started from the previous point's orbit, 0: from a transient"),
        *[
            Field(keys.orbit_state(s), "f", f"the orbit's {lab} at t0 = 0", units.get(s, "1"))
            for s, lab in zip(full.states, full.state_labels)
        ],
        *[
            Field(keys.harmonic(j, s), "f", f"amplitude of {lab} at {j} x the forcing frequency", units.get(s, "1"))
            for j in range(1, int(settings["harmonics"]) + 1)
            for s, lab in zip(full.states, full.state_labels)
        ],
    ]


def floquet_class(multipliers, boundary_tol: float) -> int:
    verdict = stability(multipliers, boundary_tol)
    if verdict != "unstable":
        return FLOQUET_CLASSES.index(verdict)
    mu = multipliers[0]
    if abs(mu.imag) > 1e-9 * abs(mu):
        return FLOQUET_CLASSES.index("unstable_complex")
    return FLOQUET_CLASSES.index("unstable_real_positive" if mu.real > 0 else "unstable_real_negative")


def neighbour_settings(settings: dict) -> dict:
    """The settings of Newton from the neighbour's orbit: no transient, NEIGHBOUR_ITER iterations."""
    return {
        **settings,
        "transient_periods": 0,
        "max_iter": min(NEIGHBOUR_ITER, int(settings["max_iter"])),
        "max_start_residual": 0.0,
    }


PREDICTOR_ORBITS = 3  # continuation's predictor: the quadratic through the last three orbits


def continued_run(full, params_list, history, axis: str, settings) -> tuple[list[dict], bool]:
    """The leading points of a line that the orbits before them continue to, compiled (engine.pxi
    `continue_line`, one call without the GIL). `history`: up to PREDICTOR_ORBITS orbits (their
    parameters, state and symmetry), nearest first, each continued from the next; a point's Newton
    starts from the state the polynomial through them predicts at its value of `axis`, and from
    the nearest orbit where that fails; on the half-period map where that orbit is symmetric.
    Their fl_* fields, and whether the next point was tried (its Newton failed: `floquet_point`
    takes it on)."""
    sym = full.symmetry
    halves = sym is not None and sym["shift"] == 0.5
    half = bool(history[0]["symmetric"]) and halves
    rows, bases = [], []
    for params in params_list:  # a point whose constants or declarations fail is left to floquet_point
        try:
            p = full.parameter_vector(params)
            c = full.kernels.derived(p)
            check_declarations(full, c)
        except Exception:
            break
        rows.append(c)
        bases.append(orbit_base(full, p, 1))
    if not rows:
        return [], False
    s = neighbour_settings(settings)
    out = full.kernels.continue_line(
        np.array(rows),
        [float(params[axis]) for params in params_list[: len(rows)]],
        [h["state"] for h in history],
        [float(h["params"][axis]) for h in history],
        0.0,
        1,
        sym["signs"] if halves else None,
        half,
        float(s["rtol"]),
        float(s["atol"]),
        float(s["tol"]),
        int(s["max_iter"]),
        int(s["samples"]),
        int(s["harmonics"]),
        SYMMETRY_TOL,
        float(s["max_norm"]),
        int(s["max_steps"]),
    )
    records = []
    for j in range(out["n"]):
        if half:
            symmetric, half_mult = True, None
        elif halves:
            symmetric, half_mult = symmetry_verdict(out["symmetric"][j], out["DH"][j])
        else:
            symmetric, half_mult = None, None
        common = dict(
            bases[j],
            t0=0.0,
            period=full.period(rows[j]),
            residual=float(out["residual"][j]),
            iterations=int(out["iterations"][j]),
            boundary_tol=float(s["boundary_tol"]),
        )
        orb = converged(
            common,
            out["state"][j],
            out["Phi"][j],
            half,
            symmetric,
            half_mult,
            out["harmonics"][j],
            out["amplitude"][j],
            int(out["nsteps"][j]),
        )
        records.append(floquet_record(full, orb, True))
    return records, out["failed"]


def floquet_point(full, params, start, settings, failed_neighbour=None) -> dict:
    """The period-1 orbit at a point that continuation (`continued_run`) did not reach: where the
    neighbour's orbit (`failed_neighbour`) was symmetric, so that Newton from it failed on the
    half-period map, Newton from it over the whole period; then from `start` after the transient
    (fl_* fields)."""
    orb = None
    if failed_neighbour is not None and failed_neighbour["symmetric"]:
        orb = periodic_orbit(full, params, failed_neighbour["state"], **neighbour_settings(settings))
    from_neighbour = orb is not None and orb.ok
    if not from_neighbour:
        orb = periodic_orbit(full, params, start, **settings)
    return floquet_record(full, orb, from_neighbour)


def floquet_record(full, orb, from_neighbour: bool) -> dict:
    """The fl_* fields of a PeriodicOrbit."""
    rec = {"fl_from_neighbour": int(from_neighbour), "fl_residual": orb.residual, "fl_iterations": orb.iterations}
    if not orb.ok:
        rec.update(
            fl_class=FLOQUET_CLASSES.index("not_found"),
            fl_status=STATUSES.index("not_converged" if orb.status == "not_converged" else "failed"),
            fl_reason=orb.message,
            fl_symmetric=-1,
        )
        return rec
    rec.update(
        fl_class=floquet_class(orb.multipliers, orb.boundary_tol),
        fl_status=0,
        fl_reason="",
        fl_max_modulus=float(orb.moduli[0]),
        fl_symmetric=-1 if orb.symmetric is None else int(orb.symmetric),
    )
    for k, z in enumerate(orb.multipliers, 1):
        rec[keys.multiplier(k, "re")], rec[keys.multiplier(k, "im")] = float(z.real), float(z.imag)
    rec.update({keys.orbit_state(s): float(v) for s, v in zip(full.states, orb.state)})
    rec.update(
        {
            keys.harmonic(j, s): float(orb.harmonics[i, j])
            for j in range(1, orb.harmonics.shape[1])
            for i, s in enumerate(full.states)
        }
    )
    return rec


# The stroboscopic samples of map --method strobe (a bifurcation diagram): the state once per forcing
# period, after strobe_transient periods from the start, for strobe_periods periods.
STROBE_DEFAULTS = {"strobe_transient": 150, "strobe_periods": 48}


def strobe_fields(full, settings) -> list[Field]:
    units = full.units
    return [
        Field(keys.strobe(s, k), "f", f"{lab} at t = (strobe_transient + {k}) forcing periods", units.get(s, "1"))
        for s, lab in zip(full.states, full.state_labels)
        for k in range(int(settings["strobe_periods"]))
    ]


def strobe_point(full, params, start, settings) -> dict:
    """The state sampled once per forcing period after the transient (NaN past a failure)."""
    c = full.constants(params)
    T = full.period(c)
    n0, n = int(settings["strobe_transient"]), int(settings["strobe_periods"])
    times = np.concatenate([[0.0], T * (n0 + np.arange(n))])
    Y, *_ = full.kernels.integrate(
        c,
        full.start(start, c),
        times,
        float(settings["rtol"]),
        float(settings["atol"]),
        0.0,
        float(settings.get("max_norm", 1e8)),
        int(settings["max_steps"]),
    )
    return {keys.strobe(s, k): float(Y[1 + k, i]) for i, s in enumerate(full.states) for k in range(n)}
