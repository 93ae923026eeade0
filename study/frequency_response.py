"""Beyond the paper: a frequency response. Over the trajectory's frequency Omega, at gains where
both slow flows hold at Omega = 2 (study/validity.py: Kp = 36, Kv = 1), each slow-flow variant's
continued fixed points, as the first-order response at the forcing frequency and at 3 tau (mode 1's
superharmonic resonance), against the full equations' continued period-1 orbit (through its fold)
and the Floquet map's orbits along the same line. On the public API only."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import robochaos

from . import clock, plotting
from .validity import HARMONICS, JOINTS, VARIANTS, first_order_response

POINT = {"Kp": 36.0, "Kv": 1.0}
# From the stable high-frequency end down to just above mode 2's primary resonance (omega2 = Omega,
# E_f = 0 near Omega = 1.58), where the first order is singular.
SPAN = (2.6, 1.62)
MAX_POINTS = 250  # the full branch: past its first fold (~180 points), into the unstable part
LINE = {"default": "1.2:2.6:57", "quick": "1.2:2.6:15"}  # the Floquet map's line, below the span too


def resonance(span, variant: str = "consistent") -> float | None:
    """Omega where omega1 = 3 (3 Omega = omega1 in tau) within `span`, by bisection; None if not there."""
    slow = robochaos.load_slow_flow("pd", variant)
    sigma = lambda om: 3 - robochaos.coefficients(slow, {**POINT, "Omega": om})["omega1"]  # noqa: E731
    a, b = sorted(span)
    if sigma(a) * sigma(b) > 0:
        return None
    for _ in range(60):
        m = (a + b) / 2
        a, b = (m, b) if sigma(a) * sigma(m) > 0 else (a, m)
    return (a + b) / 2


def predicted(variant: str, branch) -> np.ndarray:
    """(point, harmonic, joint): the first-order response along a slow-flow branch."""
    return np.array(
        [
            [first_order_response(variant, {**POINT, "Omega": w}, x)[h] for h in HARMONICS]
            for w, x in zip(branch.values, branch.states)
        ]
    )


def main(out: Path, quick: bool = False, threads=None) -> list[str]:
    """frequency_response.png, the branches' files and the report's section."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out)
    resolution = "quick" if quick else "default"
    clock.stage("frequency response: PD, Kp = 36, Kv = 1 over Omega")
    slow = {
        v: robochaos.continuation(
            "pd", "Omega", SPAN, POINT, kind="fixed_point", variant=v, out=out / f"frequency_response_{v}.nc"
        )[0]
        for v in VARIANTS
    }
    full = robochaos.continuation(
        "pd",
        "Omega",
        SPAN,
        POINT,
        switch=False,
        max_points=MAX_POINTS,
        out=out / "frequency_response_full.nc",
    )[0]
    line = robochaos.chaos_map(
        "pd",
        {"Omega": LINE[resolution]},
        POINT,
        method="floquet",
        out=out / "frequency_response_floquet.nc",
        threads=threads,
    )
    om3 = resonance(SPAN)
    values, stable = np.array(full.values), np.array(full.stable)
    H = np.array(full.harmonics)  # (point, joint, harmonic - 1)
    preds = {v: predicted(v, slow[v]) for v in VARIANTS}
    found = line.fl_status.values == 0
    line_stable = found & (line.fl_class.values == robochaos.FLOQUET_CLASSES.index("stable"))
    fig, axes = plt.subplots(len(HARMONICS), len(JOINTS), figsize=(11, 3.8 * len(HARMONICS)), layout="constrained")
    for r, h in enumerate(HARMONICS):
        for j, s in enumerate(JOINTS):
            ax = axes[r, j]
            y = H[:, j, h - 1]
            ax.semilogy(values, np.where(stable, y, np.nan), "k-", lw=1.8, label="full equations, continued orbit")
            ax.semilogy(values, np.where(stable, np.nan, y), "k:", lw=1.4, label="  (unstable)")
            yl = line.fl_harmonic.sel(harmonic=h, state=s).values
            om = line.Omega.values
            ax.semilogy(om[line_stable], yl[line_stable], "ko", ms=3.5, mfc="none", label="full, Floquet map: stable")
            for v, c in zip(VARIANTS, ("C0", "C1")):
                b, p = slow[v], preds[v][:, r, j]
                ok = np.array(b.stable)
                ax.semilogy(b.values, np.where(ok, p, np.nan), c + "--", label=f"{v} slow flow, first order")
                ax.semilogy(b.values, np.where(ok, np.nan, p), c + ":", lw=1)
            for e in full.events:
                ax.axvline(e.value, color="0.6", lw=0.8)
            if om3 is not None:
                ax.axvline(om3, color="C3", lw=0.8, ls="--", label="3 Ω = ω1")
            ax.set_title(f"{s} at {h} x the forcing, Kp = {POINT['Kp']:g}, Kv = {POINT['Kv']:g}", fontsize=8)
            ax.set_xlabel("Ω (rad/s)")
            ax.set_ylabel("peak amplitude (rad)")
            ax.legend(fontsize=6)
    plotting.save(fig, out / "frequency_response.png")
    plt.close(fig)
    return report(full, slow, preds, om3)


def report(full, slow, preds, om3) -> list[str]:
    values, H = np.array(full.values), np.array(full.harmonics)
    folds = [e.value for e in full.events if e.kind == "fold"]
    # the first pass, from the stable end to the first fold, where Omega decreases monotonically
    end = next((i for i in range(1, len(values)) if values[i] > values[i - 1]), len(values))
    om = values[:end]
    rows = []
    for v in VARIANTS:
        w = np.array(slow[v].values)
        order = np.argsort(w)
        for r, h in enumerate(HARMONICS):
            errs = []
            for j in range(len(JOINTS)):
                p = np.interp(om, w[order], preds[v][order, r, j])
                errs.append(np.abs(p - H[:end, j, h - 1]) / H[:end, j, h - 1])
            e = np.max(errs, axis=0)
            bifurcations = ", ".join(f"{ev.kind} at {ev.value:.4g}" for ev in slow[v].events) or "none"
            rows.append(f"| {v} | {h} | {np.max(e[om >= 2.0]):.3g} | {np.median(e):.3g} | {bifurcations} |")
    return [
        "### A frequency response (PD, Kp = 36, Kv = 1)",
        "",
        "`frequency_response.png`: over the trajectory's frequency Ω from "
        f"{SPAN[0]:g} down to {SPAN[1]:g}, each slow-flow variant's continued fixed points as the first-order "
        "response at the forcing frequency and at 3 τ, against the full equations' continued period-1 orbit and "
        "the Floquet map's orbits along the line (`frequency_response_*.nc`/`.csv`). The gains are where both "
        "slow flows hold at Ω = 2 (above). "
        + (f"Mode 1's superharmonic resonance 3 Ω = ω1 is at Ω = {om3:.4g}. " if om3 else "")
        + (
            "The full orbit folds at Ω = " + ", ".join(f"{f:.5g}" for f in folds) + " (the branch turns back, "
            "unstable; below the first fold the stable response from rest is elsewhere)."
            if folds
            else "The full orbit has no fold on the span."
        ),
        "",
        "| slow flow | harmonic | max error for Ω ≥ 2 | median error to the fold | the slow flow's own bifurcations |",
        "|---|---|---|---|---|",
        *rows,
        "",
    ]
