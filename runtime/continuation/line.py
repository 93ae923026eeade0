"""The natural-parameter stepper (STEPPERS["line"]): periodic orbits continued along given values
of one parameter, each point's Newton from the state a polynomial through the orbits before it
predicts (the quadratic through the last three), then from the nearest orbit where that fails, on
the half-period map where that orbit is symmetric. For orbits it runs compiled, a whole line in
one call without the GIL (runtime/engine/continuation.pxi): the Floquet map's lines."""

from __future__ import annotations

import numpy as np

from ..model import Model
from ..orbit import SYMMETRY_TOL, PeriodicOrbit, check_declarations, converged, orbit_base, symmetry_verdict

HISTORY = 3  # the predictor's orbits, as the engine's HISTORY


class LineStepper:
    """Orbits of `model` continued point by point along a line of parameter values (orbit settings)."""

    name = "line"

    def __init__(self, model: Model, settings: dict):
        self.model, self.s = model, settings

    def run(self, params_list: list[dict], history: list[dict], axis: str) -> tuple[list[PeriodicOrbit], bool]:
        """The orbits at the leading points of `params_list` that the orbits before them continue to.
        `history`: up to HISTORY orbits (their parameters, state and symmetry), nearest first, each
        continued from the next. The orbits, and whether the next point was tried (its Newton
        failed; the points after it are left to the caller)."""
        model, s = self.model, self.s
        sym = model.symmetry
        halves = sym is not None and sym["shift"] == 0.5
        half = bool(history[0]["symmetric"]) and halves
        rows, bases = [], []
        for params in params_list:  # a point whose constants or declarations fail is left to the caller
            try:
                p = model.parameter_vector(params)
                c = model.kernels.derived(p)
                check_declarations(model, c)
            except Exception:
                break
            rows.append(c)
            bases.append(orbit_base(model, p, 1))
        if not rows:
            return [], False
        out = model.kernels.continue_line(
            np.array(rows),
            [float(params[axis]) for params in params_list[: len(rows)]],
            [h["state"] for h in history],
            [float(h["params"][axis]) for h in history],
            t0=0.0,
            k=1,
            signs=sym["signs"] if sym is not None and halves else None,
            half=half,
            m=s["samples"],
            nh=s["harmonics"],
            sym_tol=SYMMETRY_TOL,
            **{key: s[key] for key in ("rtol", "atol", "tol", "max_iter", "max_norm", "max_steps")},
        )
        orbits = []
        symmetric: bool | None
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
                period=model.period(rows[j]),
                residual=float(out["residual"][j]),
                iterations=int(out["iterations"][j]),
                boundary_tol=float(s["boundary_tol"]),
            )
            orbits.append(
                converged(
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
            )
        return orbits, out["failed"]
