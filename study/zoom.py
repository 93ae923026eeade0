"""Where the paper points, at the resolution it needs: Fig. 2's chaos below Omega = 2. The PD
equations in tau depend on the gains only through Kpn = Kp/(Omega^2 (m2 r2^2 + I2)) and
Kvn = Kv/(Omega (m2 r2^2 + I2)) (eq. 9), so the chaotic band at Omega = 2 (Kp near 54, Kv <= 2)
sits at Kp (Omega/2)^2, Kv (Omega/2) at a lower Omega: at Omega = 0.2 near Kp = 0.5, Kv <= 0.2,
below the Fig. 2 grid's first step (Kp 2, Kv 1). Each zoom is the Omega = 2 window scaled so; the
maps there say whether the band is found, and the scaling says it must be the same band. Two
windows are run: the reference and the lowest Omega's, the check that the kernels' equations do
scale so (point by point the same classes); by eq. 9 the windows in between are the reference's
(the report says so where it uses them)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import robochaos

from . import clock, plotting

REFERENCE = 2.0  # the Omega whose chaotic band is followed
# (Kp from, to, count), (Kv from, to, count) of the window at Omega = REFERENCE
WINDOWS = {"default": ((40.0, 64.0, 13), (0.25, 2.5, 10)), "quick": ((44.0, 60.0, 5), (0.5, 2.0, 4))}
MAPS = {"paper": dict(method="both", variant="paper"), "consistent": dict(method="slowflow", variant="consistent")}
SOURCES = (  # (method, its class variable, the map it is in)
    ("full equations", "full_class", "paper"),
    ("slow flow (paper variant)", "sf_class", "paper"),
    ("slow flow (consistent variant)", "sf_class", "consistent"),
)


def window(omega: float, resolution: str) -> tuple[np.ndarray, np.ndarray]:
    """The Omega = REFERENCE window's gains scaled to `omega` (the same Kpn, Kvn point by point)."""
    (a, b, n), (c, d, m) = WINDOWS[resolution]
    s = omega / REFERENCE
    return np.linspace(a, b, n) * s**2, np.linspace(c, d, m) * s


def run(folder: Path, omegas, settings: dict, resolution: str, threads=None) -> dict:
    """method -> {Omega: (Kp, Kv, class array)} over the zoom windows at REFERENCE and the lowest of
    `omegas` below it."""
    out = {name: {} for name, _, _ in SOURCES}
    for om in sorted({min(omegas), REFERENCE}):
        kp, kv = window(om, resolution)
        maps = {}
        for tag, spec in MAPS.items():
            clock.stage(f"zoom: PD, Omega = {om:g}, Kp {kp[0]:.3g}-{kp[-1]:.3g}, Kv {kv[0]:.3g}-{kv[-1]:.3g} ({tag})")
            maps[tag] = robochaos.chaos_map(
                "pd",
                {"Kp": kp, "Kv": kv},
                {"Omega": om},
                out=folder / f"zoom_pd_omega{om:g}_{tag}.nc",
                threads=threads,
                replace_stale=True,
                **spec,
                **settings,
            )
        for name, key, tag in SOURCES:
            out[name][om] = (kp, kv, maps[tag][key].transpose("Kp", "Kv").values)
    return out


def evidence(zooms: dict, chaotic: int) -> dict:
    """method -> {Omega: (chaotic points, their mean Kp or None, points whose class equals the
    REFERENCE window's at the same (Kpn, Kvn), points in the window)}."""
    out = {}
    for name, by_om in zooms.items():
        ref = by_om.get(REFERENCE)
        rows = {}
        for om, (kp, kv, cls) in sorted(by_om.items()):
            KP, _ = np.meshgrid(kp, kv, indexing="ij")
            hit = cls == chaotic
            same = int((cls == ref[2]).sum()) if ref is not None else -1
            rows[om] = (int(hit.sum()), float(KP[hit].mean()) if hit.any() else None, same, cls.size)
        out[name] = rows
    return out


def plot(zooms: dict, path: Path, chaotic: int) -> None:
    """The full equations' classes in each window, chaotic points marked, on their own gains."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    full = zooms["full equations"]
    fig, axes = plt.subplots(1, len(full), figsize=(3.4 * len(full), 3.2), layout="constrained", squeeze=False)
    for ax, (om, (kp, kv, cls)) in zip(axes[0], sorted(full.items())):
        KP, KV = np.meshgrid(kp, kv, indexing="ij")
        hit = cls == chaotic
        ax.scatter(KP[~hit], KV[~hit], s=8, c="0.7", label="not chaotic")
        ax.scatter(KP[hit], KV[hit], s=14, c="k", label="chaotic")
        ax.set_title(f"Ω = {om:g} (Kp x {(om / REFERENCE) ** 2:g}, Kv x {om / REFERENCE:g})", fontsize=8)
        ax.set_xlabel("Kp (N m/rad)")
        ax.set_ylabel("Kv (N m s/rad)")
    axes[0][0].legend(fontsize=7)
    fig.suptitle(f"PD, full equations: the Ω = {REFERENCE:g} chaotic band followed to lower Ω", fontsize=9)
    plotting.save(fig, path)
    plt.close(fig)
