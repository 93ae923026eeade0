"""Beyond the paper: where can the multiple-scales approximation be trusted? The first-order
response that a slow-flow variant predicts at the forcing frequency (eq. 17: the forced response
F_j times the forcing factor, 2 |F_j (i E1 + E2)| in the paper's variant, where Kvn stays in the
forcing, 2 |F_j i E1| in the consistent one) against the same harmonic of the full equations'
period-1 orbit (the Floquet map's fl_first_harmonic_*), as a relative error over the Omega = 2 gain
grid, with the region where it is under VALID drawn on the full equations' chaos map."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import robochaos

from . import plotting

VALID = 0.10  # "the approximation holds": relative error of the first harmonic under 10 %
VARIANTS = ("paper", "consistent")
JOINTS = (("theta1", "F1"), ("theta2", "F2"))


def first_order_response(variant: str, params: dict) -> dict:
    """Peak amplitude of each joint at the forcing frequency that the slow flow's first order predicts."""
    c = robochaos.coefficients("pd", params, variant=variant)
    factor = 1j * c["E1"] + (c["E2"] if variant == "paper" else 0.0)
    return {joint: 2 * abs(c[name] * factor) for joint, name in JOINTS}


def error_map(fl, variant: str) -> np.ndarray:
    """max over the joints of |predicted - full| / full on the Floquet map's (Kp, Kv) grid; NaN where
    no period-1 orbit was found."""
    fl = fl.transpose("Kp", "Kv")
    fixed = {k: float(fl[k]) for k in fl.coords if fl[k].ndim == 0}
    err = np.full((fl.sizes["Kp"], fl.sizes["Kv"]), np.nan)
    found = fl.fl_status.values == 0
    for i, kp in enumerate(fl.Kp.values):
        for j, kv in enumerate(fl.Kv.values):
            if not found[i, j]:
                continue
            pred = first_order_response(variant, {**fixed, "Kp": float(kp), "Kv": float(kv)})
            full = {joint: fl[f"fl_first_harmonic_{joint}"].values[i, j] for joint, _ in JOINTS}
            if all(full[joint] > 0 for joint in full):
                err[i, j] = max(abs(pred[joint] - full[joint]) / full[joint] for joint in full)
    return err


def main(out: Path, maps_file: Path, floquet_file: Path) -> list[str]:
    """validity_pd.png and the report's section, from the Fig. 2 map and the PD Floquet map (Omega = 2)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr
    from matplotlib.colors import LogNorm

    with xr.open_dataset(floquet_file, engine="scipy") as fl, xr.open_dataset(maps_file, engine="scipy") as mp:
        fl = fl.load()
        panel = (
            mp.sel(Omega=2.0).transpose("Kp", "Kv").load() if "Omega" in mp.dims else mp.transpose("Kp", "Kv").load()
        )
    kp, kv = fl.Kp.values, fl.Kv.values
    errors = {v: error_map(fl, v) for v in VARIANTS}
    chaotic = panel.full_class.values == robochaos.CLASSES.index("chaotic")
    KP, KV = np.meshgrid(kp, kv, indexing="ij")
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6), layout="constrained")
    for ax, v in zip(axes, VARIANTS):
        e = errors[v]
        im = ax.pcolormesh(kp, kv, e.T, cmap="magma_r", norm=LogNorm(1e-3, max(1.0, np.nanmax(e))), shading="nearest")
        if np.nanmin(e) < VALID < np.nanmax(e):
            ax.contour(kp, kv, e.T, levels=[VALID], colors="c", linewidths=1.6)
        ax.scatter(KP[chaotic], KV[chaotic], s=6, c="k", label="chaotic (full equations, from rest)")
        ax.set_title(f"{v} slow flow: first-harmonic error of the first-order response (cyan: {VALID:.0%})", fontsize=8)
        ax.set_xlabel("Kp (N m/rad)")
        ax.set_ylabel("Kv (N m s/rad)")
        ax.legend(fontsize=7, loc="upper right")
    fig.colorbar(im, ax=axes, label="max over the joints of |predicted - full| / full")
    plotting.save(fig, out / "validity_pd.png")
    plt.close(fig)
    rows = []
    for v in VARIANTS:
        e = errors[v]
        ok = np.isfinite(e)
        at = {pt: e[np.argmin(abs(kp - pt[0])), np.argmin(abs(kv - pt[1]))] for pt in ((54.0, 1.0), (54.0, 4.0))}
        rows.append(
            f"| {v} | {int(ok.sum())} | {int((e[ok] < VALID).sum())} | {np.nanmedian(e):.3g} | "
            f"{at[(54.0, 4.0)]:.3g} | {at[(54.0, 1.0)]:.3g} |"
        )
    return [
        "### Where the multiple-scales approximation holds (PD, Ω = 2)",
        "",
        "`validity_pd.png`: the first-order response each slow-flow variant predicts at the forcing frequency "
        "(eq. 17's forced response) against the first harmonic of the full equations' period-1 orbit, as the "
        f"relative error over the gains (cyan: {VALID:.0%}), the full equations' chaotic points on top. Only the "
        "points where the Floquet map found the orbit count (nan: none found there).",
        "",
        "| slow flow | points with an orbit | error under 10 % | median error | at (54, 4) | at (54, 1) |",
        "|---|---|---|---|---|---|",
        *rows,
        "",
        "The first order leaves the damping out of the forced response (Kvn is ordered at ε or ε² in the "
        "operator) and is linear in Af: with the paper's Af = π/2 and Kv of order one the predicted response is "
        "far from the full orbit's wherever the map is drawn; the expansion holds only where Kv is small and "
        "the response stays small (tests/test_mms.py checks it there, at Af scaled by ε).",
        "",
    ]
