"""`slowflow`, the paper's method (sec. 4-5) for a slow flow of any size: the fixed points, the
Routh-Hurwitz verdict (eq. 29-35, any n) at the one nearest the desired motion (smallest
amplitude); where that verdict is not "asymptotically stable", the largest Lyapunov exponent of
the slow flow from its `small` start decides."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from ...base.seeds import SEED
from .. import keys
from ..settings import setting
from ..stability import RH_RTOL, fixed_points
from .base import CLASSES, Field, PointMethod, element, failed, per_time, rate
from .exponent import MapLyapunovSettings, block_fields, largest_exponent

_OMEGA = re.compile(r"omega\d+")
FP_SEED = SEED


@dataclass(frozen=True)
class SlowFlowMapSettings(MapLyapunovSettings):
    """A slow-flow map point's settings: the fixed-point search, Routh-Hurwitz, then the exponent's."""

    rh_rtol: float = setting(
        RH_RTOL,
        "Routh-Hurwitz: a Hurwitz quantity below this times its terms' size counts as zero (indeterminate)",
        ge=0,
    )
    fp_starts: int = setting(64, "seeded Newton starts of the fixed-point search at each point", ge=1)


FP_STARTS = SlowFlowMapSettings.defaults()["fp_starts"]


class SlowFlow(PointMethod):
    name = "slowflow"
    prefix = "sf"
    model = "slow"
    settings = SlowFlowMapSettings
    description = "fixed points, Routh-Hurwitz, then the slow flow's Lyapunov exponent (the paper's method)"

    def fields(self, model, settings: dict) -> list[Field]:
        """The sf_* fields of a slow flow with n states: a_n..a_0 and h1, h2..h_(n-1) (eq. 35 for n = 4)."""
        n, t = model.n, per_time(model)
        omegas = [c for c in model.manifest["constants"] if _OMEGA.fullmatch(c)]
        return [
            Field("sf_class", "c", "slow-flow verdict (the paper's method)"),
            Field("sf_status", "s", "slow-flow outcome"),
            *[
                element(
                    "sf_omega",
                    (int(w[len("omega") :]),),
                    f"natural frequency {w} of the slow flow's linear part (per unit "
                    f"{model.manifest['time']}; 1 is the forcing frequency)",
                    t,
                )
                for w in omegas
            ],
            Field("sf_n_fixed", "i", "fixed points found"),
            Field("sf_n_stable", "i", "of them asymptotically stable (Routh-Hurwitz)"),
            *[
                element(
                    "sf_fp", (lab,), f"slow-flow fixed point nearest the desired motion: {lab}", model.units.get(s, "1")
                )
                for s, lab in zip(model.states, model.state_labels)
            ],
            Field("sf_fp_residual", "f", rate(model, "max |rhs| at that fixed point"), t),
            *[
                element("sf_a", (k,), f"characteristic polynomial coefficient a{k} (eq. 30-31)")
                for k in range(n, -1, -1)
            ],
            Field("sf_h1", "f", "h1 = min a_i (eq. 35)"),
            *[
                element("sf_hurwitz", (k,), f"Hurwitz determinant Delta_{k} (eq. 35's h{k} for four states)")
                for k in range(2, n)
            ],
            Field(
                "sf_lambda1",
                "f",
                rate(model, "largest Lyapunov exponent of the slow flow (NaN where Routh-Hurwitz decided)"),
                t,
            ),
            *block_fields("sf", model),
        ]

    def point(self, model, params, start, settings, **context) -> dict:
        return slowflow_point(model, params, settings)


def slow_start(slow) -> str:
    """The slow flow's start for its exponent: `small` (every amplitude 0.01) where it declares one."""
    return "small" if "small" in slow.start_names else "rest"


def _why_not_finite(omegas: dict, c) -> str:
    """The likely cause of non-finite slow-flow coefficients, from the natural frequencies."""
    w = sorted(v for v in omegas.values() if math.isfinite(v))
    if any(v == 0 for v in w) or any(math.isclose(a, b, rel_tol=1e-12) for a, b in zip(w, w[1:])):
        return "a zero or double natural frequency"
    if np.isinf(c).any():
        return "an overflow (the parameters are too large for double precision)"
    return "a singular point of the coefficients (NaN)"


def slowflow_point(slow, params, settings: dict, fps=None) -> dict:
    """The paper's decision at one point: Routh-Hurwitz at the smallest fixed point, else the slow
    flow's largest Lyapunov exponent (a record of sf_* fields; `settings`: SlowFlowMapSettings).
    `fps`: fixed points already found (default: fp_starts seeded Newton starts)."""
    s = SlowFlowMapSettings.of(settings).as_dict()
    c = slow.constants(params)
    rec = {keys.frequency(n): v for n, v in zip(slow.manifest["constants"], c) if _OMEGA.fullmatch(n)}
    if not np.all(np.isfinite(c)):
        bad = [n for n, v in zip(slow.manifest["constants"], c) if not math.isfinite(v)]
        return failed(
            rec,
            SlowFlow,
            f"slow-flow coefficients not finite ({', '.join(bad[:3])}"
            f"{', ...' if len(bad) > 3 else ''}): {_why_not_finite(rec, c)}",
        )
    if fps is None:
        fps = fixed_points(slow, params, starts=s["fp_starts"], seed=FP_SEED, rh_rtol=s["rh_rtol"])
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
    largest_exponent(rec, "sf", slow, params, slow_start(slow), s)
    return rec
