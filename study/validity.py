"""Beyond the paper: where can the multiple-scales approximation be trusted? The first-order
response that a slow-flow variant predicts at its fixed point, harmonic by harmonic, against the
same harmonics of the full equations' period-1 orbit (the Floquet map's fl_harmonic*), as a
relative error over the Omega = 2 gain grid, with the region where it is under VALID drawn on the
full equations' chaos map, and along Kp at fixed Kv.

The first order is q_j = sum_k c_jk A_k e^{i omega_k T0} + F_j (i E1 + E2) e^{i tau} + c.c.
(derivation.md, eq. 16-17; E2 = Kvn/2 only in the paper's variant, which keeps Kvn in the forcing),
and x_k + i y_k = A_k e^{-i theta_k tau}. Both variants put mode 1 at 3 tau (3 Omega = omega1 +
detuning, theta_1 the detuning); the paper's second condition puts mode 2 at tau (theta_2 =
sigma1 brings omega2 to 1), where it adds to the forced response. The consistent variant's mode 2
is not resonant: its fixed points have x2 = y2 = 0."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np

import robochaos

from . import plotting

VALID = 0.10  # "the approximation holds": relative error of a harmonic under 10 %
VARIANTS = ("paper", "consistent")
MAPS = {"paper": "fig2_pd.nc", "consistent": "fig2_pd_consistent.nc"}  # the slow flows' fixed points
JOINTS = ("theta1", "theta2")
HARMONICS = (1, 3)  # the forcing frequency, and 3 tau where mode 1 is resonant
ALONG_KV = 1.0  # the line along Kp (the paper's chaotic (54, 1) lies on it)


def first_order_response(variant: str, params: dict, fixed_point) -> dict[int, np.ndarray]:
    """Peak amplitude of each joint at harmonics 1 and 3 of the forcing that the slow flow's first
    order predicts at its fixed point (x1, y1, x2, y2)."""
    c = robochaos.coefficients(_slow_flow(variant), params)
    x1, y1, x2, y2 = fixed_point
    F = np.array([c["F1"], c["F2"]])
    forced = F * (1j * c["E1"] + (c["E2"] if variant == "paper" else 0.0))
    mode2 = np.array([1.0, c["c22"]]) * complex(x2, y2) if variant == "paper" else 0.0
    return {1: 2 * np.abs(forced + mode2), 3: 2 * np.abs(np.array([1.0, c["c21"]]) * complex(x1, y1))}


@cache
def _slow_flow(variant: str):
    return robochaos.load_slow_flow("pd", variant)


def fixed_point_array(sf, fl) -> np.ndarray:
    """The slow-flow map's fixed points (x1, y1, x2, y2) on the Floquet map's (Kp, Kv) grid."""
    at = sf.sel(Kp=fl.Kp.values, Kv=fl.Kv.values)
    return at.sf_fp.sel(sf_state=list("xyzw")).transpose("Kp", "Kv", "sf_state").values


def relative_errors(fl, sf, variant: str) -> dict[int, np.ndarray]:
    """harmonic -> max over the joints of |predicted - full| / full on the Floquet map's (Kp, Kv)
    grid, the prediction at the slow-flow map's fixed point `sf` (the one its verdict judges); NaN
    where no period-1 orbit or no fixed point was found."""
    fl = fl.transpose("Kp", "Kv", ...)
    fixed = {k: float(fl[k]) for k in fl.coords if fl[k].ndim == 0}
    err = {h: np.full((fl.sizes["Kp"], fl.sizes["Kv"]), np.nan) for h in HARMONICS}
    fps = fixed_point_array(sf, fl)
    states = [fl.state.values.tolist().index(s) for s in JOINTS]
    for i, kp in enumerate(fl.Kp.values):
        for j, kv in enumerate(fl.Kv.values):
            fp = fps[i, j]
            if fl.fl_status.values[i, j] != 0 or not np.all(np.isfinite(fp)):
                continue
            pred = first_order_response(variant, {**fixed, "Kp": float(kp), "Kv": float(kv)}, fp)
            for h in HARMONICS:
                full = fl.fl_harmonic.values[i, j, fl.harmonic.values.tolist().index(h), states]
                if np.all(full > 0):
                    err[h][i, j] = float(np.max(np.abs(pred[h] - full) / full))
    return err


def main(out: Path, maps_folder: Path, floquet_file: Path) -> list[str]:
    """validity_pd.png, validity_pd_kp.png and the report's section, from the Fig. 2 maps (both
    variants) and the PD Floquet map (Omega = 2)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr
    from matplotlib.colors import LogNorm

    def panel(path):
        with xr.open_dataset(path, engine="scipy") as ds:
            return (ds.sel(Omega=2.0) if "Omega" in ds.dims else ds).transpose("Kp", "Kv", ...).load()

    with xr.open_dataset(floquet_file, engine="scipy") as fl:
        fl = fl.load()
    maps = {v: panel(maps_folder / MAPS[v]) for v in VARIANTS}
    kp, kv = fl.Kp.values, fl.Kv.values
    errors = {v: relative_errors(fl, maps[v], v) for v in VARIANTS}
    chaotic = maps["paper"].full_class.values == robochaos.CLASSES.index("chaotic")
    KP, KV = np.meshgrid(kp, kv, indexing="ij")
    top = 100.0  # errors beyond 100x saturate (they reach 1e3 on the singular columns)
    fig, axes = plt.subplots(len(HARMONICS) + 1, 2, figsize=(12, 4.4 * (len(HARMONICS) + 1)), layout="constrained")
    for row, h in zip(axes, HARMONICS):
        for ax, v in zip(row, VARIANTS):
            e = errors[v][h]
            im = ax.pcolormesh(kp, kv, e.T, cmap="magma_r", norm=LogNorm(1e-3, top), shading="nearest")
            if np.nanmin(e) < VALID < np.nanmax(e):
                ax.contour(kp, kv, e.T, levels=[VALID], colors="c", linewidths=1.6)
            ax.scatter(KP[chaotic], KV[chaotic], s=6, c="k", label="chaotic (full equations, from rest)")
            ax.set_title(f"{v} slow flow: error of the first-order response at {h} x the forcing (cyan: {VALID:.0%})")
            ax.title.set_fontsize(8)
            ax.legend(fontsize=7, loc="upper right")
    lam = maps["paper"].full_lambda1.values
    for ax, v in zip(axes[-1], VARIANTS):  # the region where the approximation holds, on the chaos map
        lm = ax.pcolormesh(kp, kv, lam.T, cmap="RdBu_r", norm=plotting.lambda_norm(lam), shading="nearest")
        for h, style in zip(HARMONICS, ("solid", "dashed")):
            e = errors[v][h]
            if np.nanmin(e) < VALID < np.nanmax(e):
                ax.contour(kp, kv, e.T, levels=[VALID], colors="k", linewidths=1.4, linestyles=style)
        ax.set_title(
            f"{v} slow flow holds inside the lines (error under {VALID:.0%}; solid: at the forcing frequency,\n"
            "dashed: at 3 x) on the full equations' λ1",
            fontsize=8,
        )
    for ax in axes.flat:
        ax.set_xlabel("Kp (N m/rad)")
        ax.set_ylabel("Kv (N m s/rad)")
    fig.colorbar(im, ax=axes[:-1], extend="max", label="max over the joints of |predicted - full| / full")
    fig.colorbar(lm, ax=axes[-1], label="λ1 of the full equations (1/τ)")
    plotting.save(fig, out / "validity_pd.png")
    plt.close(fig)
    along_kp(out, fl, maps)
    rows = []
    for v in VARIANTS:
        for h in HARMONICS:
            e = errors[v][h]
            ok = np.isfinite(e)
            at = {pt: e[np.argmin(abs(kp - pt[0])), np.argmin(abs(kv - pt[1]))] for pt in ((54.0, 1.0), (54.0, 4.0))}
            rows.append(
                f"| {v} | {h} | {int(ok.sum())} | {int((e[ok] < VALID).sum())} | {np.nanmedian(e):.3g} | "
                f"{at[(54.0, 4.0)]:.3g} | {at[(54.0, 1.0)]:.3g} |"
            )
    return [
        "### Where the multiple-scales approximation holds (PD, Ω = 2)",
        "",
        "`validity_pd.png`: the first-order response each slow-flow variant predicts at its fixed point (the one "
        "the Fig. 2 verdict judges) against the full equations' period-1 orbit, harmonic by harmonic: at the "
        "forcing frequency (eq. 17's forced response, plus mode 2 in the paper's variant, whose second resonance "
        "puts it there) and at 3 τ, where mode 1 is resonant. The relative error over the gains (cyan: "
        f"{VALID:.0%}), the full equations' chaotic points on top, and below, the region where each variant holds "
        "drawn on the full equations' λ1 map; `validity_pd_kp.png`: the amplitudes along Kp "
        f"at Kv = {ALONG_KV:g}. Only points with both an orbit (Floquet map) and a fixed point count.",
        "",
        "| slow flow | harmonic | points with both | error under 10 % | median error | at (54, 4) | at (54, 1) |",
        "|---|---|---|---|---|---|---|",
        *rows,
        "",
        "The first order leaves the damping out of the forced response (Kvn is ordered at ε or ε² in the "
        "operator) and is linear in Af: with the paper's Af = π/2 and Kv of order one the predicted response is "
        "far from the full orbit's wherever the map is drawn; the expansion holds only where Kv is small and "
        "the response stays small (tests/test_orbits.py checks both harmonics there, at Af scaled by ε).",
        "",
    ]


def along_kp(out: Path, fl, maps) -> None:
    """validity_pd_kp.png: each joint's amplitude at each harmonic along Kp at the grid's Kv nearest
    ALONG_KV, the full orbit's against each variant's prediction."""
    import matplotlib.pyplot as plt

    kv0 = float(fl.Kv.values[np.argmin(abs(fl.Kv.values - ALONG_KV))])  # the nearest on a coarse grid
    line = fl.transpose("Kp", "Kv", ...).sel(Kv=kv0)
    fixed = {k: float(line[k]) for k in line.coords if line[k].ndim == 0 and k != "Kv"}
    kp = line.Kp.values
    fig, axes = plt.subplots(len(HARMONICS), len(JOINTS), figsize=(11, 3.6 * len(HARMONICS)), layout="constrained")
    for r, h in enumerate(HARMONICS):
        for j, s in enumerate(JOINTS):
            ax = axes[r, j]
            full = np.where(line.fl_status.values == 0, line.fl_harmonic.sel(harmonic=h, state=s).values, np.nan)
            ax.semilogy(kp, full, "k.-", label="full equations (period-1 orbit)")
            for v, style in zip(VARIANTS, ("C0--", "C1-.")):
                fps = fixed_point_array(maps[v], line.expand_dims(Kv=[kv0]))[:, 0]
                pred = [
                    first_order_response(v, {**fixed, "Kp": float(x), "Kv": kv0}, fp)[h][j]
                    if np.all(np.isfinite(fp))
                    else np.nan
                    for x, fp in zip(kp, fps)
                ]
                ax.semilogy(kp, pred, style, label=f"{v} slow flow, first order")
            ax.set_title(f"{s} at {h} x the forcing, Kv = {kv0:g}, Ω = 2", fontsize=8)
            ax.set_xlabel("Kp (N m/rad)")
            ax.set_ylabel("peak amplitude (rad)")
            ax.legend(fontsize=7)
    plotting.save(fig, out / "validity_pd_kp.png")
    plt.close(fig)
