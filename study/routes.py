"""Beyond the paper: how the periodic tracking motion turns chaotic (issue 12). Along PD at Omega = 2,
Kp = 54, Kv from 4 (stable, Fig. 3b) down to 0.5 past the chaotic Kv = 1 (Fig. 3a), and model-based
control at (46, 1) over e from 0 (the exact model) to -0.9: the stroboscopic bifurcation diagram
with the largest exponent beneath it, and the continued period-1 branch with the branches born at its
period doublings and pitchforks, their bifurcation points named. On the public API only."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

import robochaos

from . import clock, plotting

# (controller, parameter, FROM:TO:COUNT from the stable end, fixed values, what the paper says there)
ROUTES = (
    ("pd", "Kv", (4.0, 0.5), {"Kp": 54.0, "Omega": 2.0}, "Fig. 3: stable at Kv = 4, chaotic at Kv = 1"),
    ("model", "e", (0.0, -0.9), {"Kp": 46.0, "Kv": 1.0, "Omega": 2.0}, "Fig. 5: chaotic at e = -0.9"),
)
COUNTS = {"default": 100, "quick": 15}
# a switched branch of the cascade stops after this many unstable points in a row (the default is
# 25): past its own doubling each point of the period-16 branch costs 16 periods. Both routes find
# the same events at 12 as at 25 (the model-based route's period-4 doubling needs more than 8), and
# the PD route's continuation takes 15.3 s instead of 26.4 s
ROUTE_UNSTABLE = 12
NAMES = {
    "fold": "fold",
    "period_doubling": "period doubling",
    "neimark_sacker": "Neimark-Sacker (torus)",
    "pitchfork": "symmetry-breaking pitchfork",
    "hopf": "Hopf",
}


def chaos_onset(ds, name: str, start: float) -> tuple[float | None, list[float]]:
    """From the stable end, the first value whose verdict is chaotic (a transient that was seen to
    settle is not chaos), and the transient_chaos values before it."""
    x = ds[name].values
    chaotic, transient = robochaos.CLASSES.index("chaotic"), robochaos.CLASSES.index("transient_chaos")
    settled = []
    for i in np.argsort(np.abs(x - start)):
        if ds.full_class.values[i] == chaotic:
            return float(x[i]), settled
        if ds.full_class.values[i] == transient:
            settled.append(float(x[i]))
    return None, settled


def criticality(event) -> str:
    """The event's criticality with its coefficient (docs/orbits.md), or a dash."""
    if not event.criticality:
        return "-"
    return f"{event.criticality} ({event.coefficient:.3g} ± {event.coefficient_accuracy:.1g})"


def route_stem(controller, name) -> str:
    return f"route_{controller}_{name}"


def continue_route(out: Path, controller, name, span, fixed, quick: bool, threads=None):
    """The route's continued branches (the routes run at once, each one's switched branches on
    `threads`: the correctors release the GIL)."""
    return robochaos.continuation(
        controller,
        name,
        span,
        fixed,
        max_branches=3 if quick else 6,
        max_points=150 if quick else 400,
        max_unstable=ROUTE_UNSTABLE,
        out=out / f"{route_stem(controller, name)}_branches.nc",
        threads=threads,
    )


def run_route(out: Path, controller, name, span, fixed, quick: bool, branches, threads=None):
    """The route's bifurcation diagram over its continued `branches`: (its files' stem, the diagram)."""
    stem = route_stem(controller, name)
    n = COUNTS["quick" if quick else "default"]
    ds = robochaos.bifurcation_diagram(
        controller,
        name,
        f"{span[0]}:{span[1]}:{n}",
        fixed,
        out=out / f"{stem}.nc",
        branches=branches,
        progress=True,
        replace_stale=True,
        threads=threads,
    )
    return stem, ds


# The Floquet map's boundary on the Lyapunov map: (Lyapunov map file, its panel, the Floquet map's params)
OVERLAYS = (
    ("pd", "fig2_pd", {"Omega": 2.0}, "PD, Ω = 2"),
    ("model", "fig4_model", {"e": -0.9, "Omega": 2.0}, "model-based, e = -0.9, Ω = 2"),
)
BIFURCATIONS = ("unstable_real_positive", "unstable_real_negative", "unstable_complex")
LINES = {
    "unstable_real_positive": ("tab:green", "a multiplier through +1 (fold or pitchfork)"),
    "unstable_real_negative": ("tab:purple", "through -1 (period doubling)"),
    "unstable_complex": ("tab:orange", "a complex pair (torus)"),
    "not_found": ("0.45", "no period-1 orbit found beyond"),
}


# The continued curves drawn on the Floquet map (issue 28): the period-1 orbits' curves of the
# route's events, in Kp over the panel (quick: a strip about the route's Kp), Kv kept to
# [CURVE_KV, the panel's top]: below Kv = 0.5 the undamped arm's curves cost the most points and
# the grid has only the Kv = 0 row there. No normal-form tests along them (normal_forms 0: half
# the cost; the route's own events carry their criticality).
CURVE_KINDS = ("fold", "pitchfork", "period_doubling", "neimark_sacker")
CURVE_KV = 0.5
CURVE_SETTINGS = {"normal_forms": 0, "ds_max": 0.5}
CURVE_COLOURS = {
    "fold": "darkgreen",
    "pitchfork": "darkgreen",
    "period_doubling": "indigo",
    "neimark_sacker": "darkorange",
}
# where a panel without a route in Kv gets its events: continuations down in Kv at one Kp each
# (the quick job: the first alone). The model-based e = -0.9 panel's Floquet map loses its
# orbit through +1 at Kv 3 to 7.5 (Kp 60: the outer pitchfork arch), at the inner +1 islands
# (Kp 30: two folds and a pitchfork; Kp 44: a fold) and to a complex pair at Kp 92 to 100
# (Kp 97: a Neimark-Sacker point at Kv = 2.23); with all four, 62 of the boundary's 76 segments
# lie within a grid step of a curve, against 24 with the first (about 10 s more on one thread)
CURVE_STARTS = {
    "model": (
        ("Kv", (9.0, 5.0), {"Kp": 60.0}),
        ("Kv", (9.0, 0.5), {"Kp": 97.0}),
        ("Kv", (9.0, 0.5), {"Kp": 30.0}),
        ("Kv", (9.0, 0.5), {"Kp": 44.0}),
    )
}


def curve_branches(controller: str, fixed: dict, route_branches: dict, quick: bool = False):
    """The branches whose events start a panel's curves: the route's in Kv, or the continuations of
    CURVE_STARTS (the first alone where `quick`); and where they come from, for the report."""
    if controller in route_branches:
        return route_branches[controller], "the route's events"
    branches, origins = [], []
    for name, span, at in CURVE_STARTS[controller][: 1 if quick else None]:
        branches += robochaos.continuation(controller, name, span, {**fixed, **at}, switch=False)
        where = ", ".join(f"{k} = {v:g}" for k, v in at.items())
        origins.append(f"in {name} from {span[0]:g} to {span[1]:g} at {where}")
    return branches, "the events of the continuations " + "; ".join(origins)


def continued_curves(out: Path, controller: str, branches, kp, kv, quick: bool, threads=None):
    """The curves of the period-1 branches' events in (Kp, Kv), at once on `threads`."""
    ones = [b for b in branches if b.period_multiple == 1]
    at = ones[0].fixed["Kp"]
    span = (at - 2.0, at + 2.0) if quick else (float(kp[0]), float(kp[-1]))
    return robochaos.bifurcation_curves(
        controller,
        ones,
        "Kp",
        span,
        kinds=CURVE_KINDS,
        free_span=(max(float(kv[0]), CURVE_KV), float(kv[-1])),
        out=out / f"curves_{controller}.nc",
        threads=threads,
        **CURVE_SETTINGS,
    )


def boundary_segments(kp, kv, c, stable):
    """The Floquet map's stability boundary: per pair of neighbouring points, one stable, the
    midpoint, the half-edge across it and how the orbit loses stability there."""
    classes = robochaos.FLOQUET_CLASSES
    segments = []
    for di, dj in ((1, 0), (0, 1)):
        for i in range(len(kp) - di):
            for j in range(len(kv) - dj):
                if stable[i, j] == stable[i + di, j + dj]:
                    continue
                kind = classes[c[i + di, j + dj] if stable[i, j] else c[i, j]]
                xm, ym = (kp[i] + kp[i + di]) / 2, (kv[j] + kv[j + dj]) / 2
                hx = (kp[1] - kp[0]) / 2 if dj else 0
                hy = (kv[1] - kv[0]) / 2 if di else 0
                segments.append((xm, ym, hx, hy, kind))
    return segments


def grid_distance(points, curves, steps) -> np.ndarray:
    """Each point's distance from the nearest curve, in grid steps (Kp and Kv each by its own)."""
    best = np.full(len(np.asarray(points, dtype=float).reshape(-1, 2)), np.inf)
    for c in curves:
        best = np.minimum(best, c.nearest(points, steps)[0])
    return best


def under(points, curve) -> np.ndarray:
    """Whether each (Kp, Kv) point lies under the curve: a ray upwards in Kv crosses it an odd
    number of times (the arch and the Kv = CURVE_KV edge it ends on enclose the region)."""
    x, y = np.asarray(curve.values), np.asarray(curve.free_values)
    result = []
    for px, py in np.asarray(points, dtype=float).reshape(-1, 2):
        a, b = x[:-1] - px, x[1:] - px
        cross = (a * b < 0) | ((a == 0) & (b != 0))
        t = np.where(cross, a / np.where(a - b == 0, 1, a - b), 0)
        yc = y[:-1] + t * (y[1:] - y[:-1])
        result.append(bool(np.sum(cross & (yc > py)) % 2))
    return np.array(result, dtype=bool)


def curve_lines(title, controller, origin, curves, segments, chaotic_points, kp, kv) -> list[str]:
    """The report's lines for a panel: the curves, the share of the Floquet boundary within a grid
    step of one, and the chaotic points under each curve's arch."""
    steps = np.array([kp[1] - kp[0], kv[1] - kv[0]])
    lost = [s for s in segments if s[4] in BIFURCATIONS]  # where a multiplier leaves the unit circle
    near = grid_distance([(s[0], s[1]) for s in lost], curves, steps) <= 1.0 if lost else np.zeros(0, bool)
    by_kind = ", ".join(
        f"{LINES[k][1]}: {int(sum(n for n, s in zip(near, lost) if s[4] == k))} of {sum(s[4] == k for s in lost)}"
        for k in BIFURCATIONS
        if any(s[4] == k for s in lost)
    )
    rest = {k: sum(s[4] == k for s in segments) for k in sorted({s[4] for s in segments} - set(BIFURCATIONS))}
    lost_orbit = [(s[0], s[1]) for s in segments if s[4] == "not_found"]
    near_lost = int((grid_distance(lost_orbit, curves, steps) <= 1.0).sum()) if lost_orbit else 0
    lines = [
        f"{title}: continued curves (`curves_{controller}.nc`, `.csv`, `.png`; robochaos.bifurcation_curves from "
        f"{origin}, Kv kept above {CURVE_KV:g}, drawn on `floquet_boundaries.png`): "
        + "; ".join(
            f"{NAMES[c.kind]} of the period-{c.period_multiple} orbit from Kp {min(c.values):.2f} to {max(c.values):.2f}, "
            f"highest at Kv = {max(c.free_values):.3f} (Kp = {c.values[int(np.argmax(c.free_values))]:.2f})"
            for c in curves
        )
        + ".",
        "",
        f"Of the Floquet map's {len(lost)} stability-boundary segments where a multiplier leaves the unit circle, "
        f"{int(near.sum())} ({100 * near.mean() if len(near) else 0:.0f} %) lie within one grid step (Kp {steps[0]:g}, "
        f"Kv {steps[1]:g}) of a continued curve (by how: {by_kind or 'none'})"
        + (
            "; not counted, the segments to "
            + ", ".join(f"{n} {k}" for k, n in rest.items())
            + " points (no orbit found, or a multiplier on the circle: the undamped row)"
            + (
                f"; of those to points where the map found no orbit, {near_lost} lie within a grid step of a curve "
                "(there the line continuation of the map lost the orbit next to a continued bifurcation)"
                if lost_orbit
                else ""
            )
            if rest
            else ""
        )
        + ".",
    ]
    if curves and len(chaotic_points):
        counts = ", ".join(
            f"{int(under(chaotic_points, c).sum())} lie under the {NAMES[c.kind]} curve's arch" for c in curves
        )
        inside = (
            " (the period-doubling arch is the asymmetric orbit's, inside the pitchfork's: under it every period-1 "
            "orbit continued is unstable)"
            if any(c.kind == "period_doubling" for c in curves)
            else ""
        )
        lines.append(f"Of the full equations' {len(chaotic_points)} chaotic points (positive gains), {counts}{inside}.")
    return lines + [""]


def floquet_overlay(out: Path, quick: bool, route_branches: dict | None = None, threads=None) -> list[str]:
    """The period-1 orbit's Floquet map on the grid of the Fig. 2 / Fig. 4 panels, its stability
    boundary drawn on the full equations' lambda1, coloured by how the orbit loses stability, and
    the continued curves of the period-1 orbit's events (`route_branches`, by controller, or
    CURVE_STARTS)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    classes = robochaos.FLOQUET_CLASSES
    folder = out / ("maps_quick" if quick else "maps")
    fig, axes = plt.subplots(1, len(OVERLAYS), figsize=(6.2 * len(OVERLAYS), 4.8), layout="constrained")
    rows: list[str] = []
    notes: list[str] = []
    for ax, (controller, stem, sel, title) in zip(np.atleast_1d(axes), OVERLAYS):
        with xr.open_dataset(folder / f"{stem}.nc", engine="scipy") as mp:
            panel = mp.sel({k: v for k, v in sel.items() if k in mp.dims}).load()
        kp, kv = panel.Kp.values, panel.Kv.values
        fl = robochaos.chaos_map(
            controller,
            {"Kp": kp, "Kv": kv},
            sel,
            method="floquet",
            out=out / f"floquet_{controller}.nc",
            replace_stale=True,
            threads=threads,
        )
        lam = panel.full_lambda1.transpose("Kp", "Kv").values
        mesh = ax.pcolormesh(kp, kv, lam.T, cmap="RdBu_r", norm=plotting.lambda_norm(lam), shading="nearest")
        units = panel.full_lambda1.attrs.get("units", "1")
        fig.colorbar(mesh, ax=ax, extend="both", label=f"λ1 of the full equations ({units})", shrink=0.85)
        c = fl.fl_class.transpose("Kp", "Kv").values
        stable = c == classes.index("stable")
        drawn = set()
        segments = boundary_segments(kp, kv, c, stable)
        for xm, ym, hx, hy, kind in segments:
            if kind not in LINES:
                continue
            colour, label = LINES[kind]
            ax.plot(
                [xm - hx, xm + hx], [ym - hy, ym + hy], color=colour, lw=2.2, label=None if kind in drawn else label
            )
            drawn.add(kind)
        if controller in (route_branches or {}) or controller in CURVE_STARTS:
            clock.stage(f"curves: {controller}, in (Kp, Kv)")
            branches, origin = curve_branches(controller, sel, route_branches or {}, quick)
            curves = continued_curves(out, controller, branches, kp, kv, quick, threads)
            robochaos.draw_curves(ax, curves, CURVE_COLOURS, lw=1.1)
            ax.set_xlim(kp[0] - (kp[1] - kp[0]) / 2, kp[-1] + (kp[1] - kp[0]) / 2)  # the map's cells, not the curves'
            ax.set_ylim(kv[0] - (kv[1] - kv[0]) / 2, kv[-1] + (kv[1] - kv[0]) / 2)
            KP, KV = np.meshgrid(kp, kv, indexing="ij")
            full = panel.full_class.transpose("Kp", "Kv").values
            chaotic = (full == robochaos.CLASSES.index("chaotic")) & (KP > 0) & (KV > 0)
            points = np.column_stack([KP[chaotic], KV[chaotic]])
            notes += curve_lines(title, controller, origin, curves, segments, points, kp, kv)
            drawn.add("curves")
        ax.set_title(f"{title}: λ1 of the full equations, the period-1 orbit's stability boundary", fontsize=8)
        ax.set_xlabel(f"Kp ({panel.Kp.attrs.get('units', '1')})")
        ax.set_ylabel(f"Kv ({panel.Kv.attrs.get('units', '1')})")
        if drawn:
            ax.legend(fontsize=7, loc="upper right")
        counts = {k: int((c == classes.index(k)).sum()) for k in classes}
        chaotic = panel.full_class.transpose("Kp", "Kv").values == robochaos.CLASSES.index("chaotic")
        rows.append(
            f"| {title} | " + " | ".join(str(counts[k]) for k in classes) + f" | {int((chaotic & stable).sum())} |"
        )
    plotting.save(fig, out / "floquet_boundaries.png")
    plt.close(fig)
    from . import validity

    tail = validity.main(out, folder, out / "floquet_pd.nc")
    return tail + [
        "### The period-1 orbit's stability over the gains (`map --method floquet`)",
        "",
        "`floquet_boundaries.png`: the boundary of the region where the period-1 orbit is stable, drawn on the "
        "full equations' λ1, coloured by how the largest multiplier leaves the unit circle; `floquet_pd.nc`, "
        "`floquet_model.nc`. Points by class, and the chaotic points (full equations) where a stable period-1 "
        "orbit coexists with the chaos reached from rest:",
        "",
        "| panel | " + " | ".join(classes) + " | chaotic and stable orbit |",
        "|---|" + "---|" * (len(classes) + 1),
        *rows,
        "",
        *notes,
    ]


def main(out, quick: bool = False, threads=None) -> list[str]:
    """Both routes into `out`; returns the report's section."""
    out = Path(out)
    lines = [
        "## Routes to chaos (beyond the paper)",
        "",
        "How the periodic motion loses stability on the way to the paper's chaotic points: the stroboscopic "
        "bifurcation diagram (the state once per forcing period after 150 periods from rest, 48 periods, with "
        "the largest Lyapunov exponent beneath) and the continued period-1 orbit, with the branches born at its "
        "period doublings and pitchforks (docs/orbits.md). Both controllers have the symmetry "
        "(x, tau) -> (-x, tau + pi), so a +1 multiplier on the symmetric orbit is a symmetry-breaking pitchfork, "
        "told from a fold by the half-period map. Each event's criticality is its normal form's: supercritical, "
        "a small new motion is born on the side where the orbit is unstable; subcritical, the orbit loses "
        "stability to a jump.",
        "",
    ]
    route_branches = {}
    clock.stage(
        "routes: " + ", ".join(f"{c}, {n} from {s[0]:g} to {s[1]:g}" for c, n, s, _, _ in ROUTES) + ", continued"
    )
    with ThreadPoolExecutor(min(len(ROUTES), robochaos.thread_count(threads))) as pool:
        continued = list(pool.map(lambda r: continue_route(out, *r[:4], quick, threads), ROUTES))
    for (controller, name, span, fixed, paper), branches in zip(ROUTES, continued):
        clock.stage(f"route: {controller}, {name} from {span[0]:g} to {span[1]:g}")
        stem, ds = run_route(out, controller, name, span, fixed, quick, branches, threads)
        if name == "Kv":  # its events start curves in the (Kp, Kv) plane of the Floquet map
            route_branches[controller] = branches
        where = ", ".join(f"{k} = {v:g}" for k, v in fixed.items())
        onset, settled = chaos_onset(ds, name, span[0])
        events = sorted(
            ((e.value, e.kind, b.period_multiple, e) for b in branches for e in b.events),
            key=lambda t: -abs(t[0] - span[1]),
        )
        lines += [
            f"### {controller}, {where}, {name} from {span[0]:g} to {span[1]:g} ({paper})",
            "",
            f"Files: `{stem}.png` (diagram), `{stem}_branches.png`, `{stem}.nc`/`.csv` (the diagram's map), "
            f"`{stem}_branches.nc`/`.csv`/`.events.csv`.",
            "",
            "| bifurcation | " + name + " | on the branch of period | criticality (normal-form coefficient) |",
            "|---|---|---|---|",
            *[f"| {NAMES[k]} | {v:.6g} | {p} | {criticality(e)} |" for v, k, p, e in events],
            "",
        ]
        first = events[0] if events else None
        lines.append(
            (
                f"The period-1 orbit, stable at {name} = {span[0]:g}, first loses stability in a {NAMES[first[1]]} at "
                f"{name} = {first[0]:.5g}. "
                if first
                else "No bifurcation of the period-1 orbit was found on the way. "
            )
            + (
                f"The first chaotic verdict (λ1 above 3 standard errors, not seen to settle) is at {name} = "
                f"{onset:.4g}, coming from {span[0]:g}; the diagram's samples spread there."
                if onset is not None
                else "No point of this line is chaotic by its verdict."
            )
            + (
                f" Before it, transient chaos (a chaotic-looking window that settles onto a stable orbit) at {name} = "
                + ", ".join(f"{v:.4g}" for v in settled)
                + "."
                if settled
                else ""
            )
            + (
                " Status of the continued branches: "
                + "; ".join(
                    f"{i}: period {b.period_multiple}, {b.status} ({b.message})" for i, b in enumerate(branches)
                )
                + "."
            )
        )
        lines.append("")
    from . import frequency_response

    return lines + floquet_overlay(out, quick, route_branches, threads) + frequency_response.main(out, quick, threads)
