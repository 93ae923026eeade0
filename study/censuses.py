"""Beyond the paper: every attractor at the paper's chaotic points (issue 27), not the fate of the one
start the maps and Fig. 3/5 follow. At PD (54, 1) and computed torque (46, 1) at e = -0.9, both at
Omega = 2, the census of runtime/attractors.py from rest, the desired motion and seeded random
starts: what each start ends on, the basin fractions, and how many starts wander on a chaotic set
before they settle; and the PD cascade at Kp = 54, Kv from 4 down to 0.5, every attractor
continued along it with its basin fraction. On the public API only."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import xarray as xr

import robochaos

from . import clock, maps, routes

# (controller, parameters, what the paper says there)
POINTS = (
    ("pd", {"Kp": 54.0, "Kv": 1.0, "Omega": 2.0}, "Fig. 3a: chaotic"),
    ("model", {"e": -0.9, "Kp": 46.0, "Kv": 1.0, "Omega": 2.0}, "Fig. 5a: chaotic"),
)
# the census's starts and how long a start on a chaotic set is followed (periods), per resolution
SETTINGS = {"default": dict(starts=24, chaos_samples=1000), "quick": dict(starts=6, chaos_samples=300)}
# the basin image of each point: the two joint angles about the desired motion's (the rates at
# its), starts along each and the census's settings, per resolution
BASINS = {"default": dict(resolution=40, chaos_samples=200), "quick": dict(resolution=10, chaos_samples=100)}
# the attractor maps (issue 27's multistable share): every panel of Fig. 2 and Fig. 4, (key, controller,
# fixed parameters, title, chaotic: the two panels where the paper finds chaos), Kp = 0 and Kv = 0
# left out (outside the paper's premise, out of its counts)
PANELS = (
    *((f"fig2_Omega{w:g}", "pd", {"Omega": w}, f"Fig. 2, PD, Ω = {w:g}", w == 2.0) for w in maps.FIG2_OMEGAS),
    *(
        (f"fig4_e{e:g}", "model", {"e": e, "Omega": 2.0}, f"Fig. 4, model-based, e = {e:g}, Ω = 2", e == -0.9)
        for e in maps.FIG4_ES
    ),
)
# their grids, per resolution: every other Kp and Kv of the figures' grids on the chaotic panels (the
# odd Kv: the chaos lies at Kv 1-3), every fourth Kp on the others (a tenth of a second a point;
# the job's budget), and the census's settings
PANEL_GRID = {
    "default": {True: ("4:100:25", "1:19:10"), False: ("4:100:13", "1:19:10")},
    "quick": {True: ("20:100:5", "1:16:4"), False: ("20:100:3", "1:16:2")},
}
PANEL_SETTINGS = {
    "default": dict(starts=8, chaos_samples=300, max_samples=1000),
    "quick": dict(starts=4, chaos_samples=100, max_samples=300),
}
# the cascade (controller, parameter, values from the stable end, fixed values) and its settings
# (the PD route of study/routes.py, whose stroboscopic diagram the cascade is drawn over)
CASCADE = (*routes.ROUTES[0][:2], {"default": "4:0.5:8", "quick": "4:0.5:3"}, routes.ROUTES[0][3])
CASCADE_SETTINGS = {"default": dict(starts=8, chaos_samples=200), "quick": dict(starts=4, chaos_samples=100)}


def table(res) -> list[str]:
    """The census's attractors as a Markdown table."""
    rows = [
        "| # | kind | λ1 | basin fraction | starts | left it | largest tracking error |",
        "|---|---|---|---|---|---|---|",
    ]
    for a, att in enumerate(res.attractors):
        kind = f"period-{att.period_multiple} orbit" if att.kind == "periodic" else att.kind
        kind += "" if att.attracting else " (not attracting)"
        error = ", ".join(f"{k} {v:.3g}" for k, v in att.tracking_error.items())
        rows.append(
            f"| {a} | {kind} | {att.exponents[0]:.4g} | {att.fraction:.3f} ± {att.fraction_stderr:.3f} | "
            f"{att.starts} | {att.left} | {error} |"
        )
    return rows


def summary(res, period: float) -> str:
    """One sentence: where the starts end, and what wandering on a chaotic set came to."""
    n = len(res.starts)
    chaotic = [a for a, att in enumerate(res.attractors) if att.kind in ("chaotic", "chaotic_transient")]
    ended = sum(res.attractors[a].starts for a in chaotic)
    stayed = sum(res.attractors[a].stayed for a in chaotic)
    left = [t for t, p in zip(res.transient, res.passed) if p >= 0]
    periods = res.settings["chaos_samples"]
    text = f"Of {n} starts, {stayed} were still chaotic after {periods} forcing periods ({periods * period:.0f} τ)"
    if ended > stayed:
        text += f", {ended - stayed} more reached the chaotic set once those had confirmed it (not followed on)"
    if left:
        median = sorted(left)[len(left) // 2]
        text += (
            f" and {len(left)} wandered on the chaotic set, then settled on a stable orbit (median {median:.0f} τ, "
            f"longest {max(left):.0f} τ)"
        )
    unsettled = {f: res.fates.count(f) for f in ("neutral", "escaped", "undecided", "failed") if f in res.fates}
    others = n - ended - len(left) - sum(unsettled.values())
    text += f"; {others} settled without wandering" if others else ""
    text += "".join(f"; {k} {fate}" for fate, k in unsettled.items())
    return text + "."


def main(out, quick: bool = False, threads=None) -> list[str]:
    """The censuses into `out` (census_<controller>.nc); returns the report's section."""
    out = Path(out)
    settings = SETTINGS["quick" if quick else "default"]
    lines = [
        "## Every attractor at the chaotic points (beyond the paper)",
        "",
        "The maps and Fig. 3/5 follow one start (rest). The census follows rest, the desired motion and "
        f"{settings['starts']} seeded random starts (joint angles within ±π of the desired motion's, rates within ±π) "
        "until each one's fate is known: a stable orbit refined by shooting, or a chaotic set, on which a start is "
        f"followed on for up to {settings['chaos_samples']} forcing periods to see whether it leaves "
        "(docs/attractors.md). Files: `census_pd.nc`, `census_model.nc`.",
        "",
    ]
    for controller, params, paper in POINTS:
        where = ", ".join(f"{k} = {v:g}" for k, v in params.items())
        clock.stage(f"census: {controller}, {where}")
        model = robochaos.load(controller)
        res = robochaos.attractors(model, params, out=out / f"census_{controller}.nc", threads=threads, **settings)
        period = model.period(model.constants(params))
        lines += [f"### {controller}, {where} ({paper})", "", *table(res), "", summary(res, period), ""]
        lines += basin_image(out, model, controller, params, "quick" if quick else "default", threads)
    resolution = "quick" if quick else "default"
    return lines + cascade(out, resolution, threads) + multistable(out, resolution, threads)


def cascade(out: Path, resolution: str, threads=None) -> list[str]:
    """The cascade's attractors along its parameter (cascade_<controller>_<name>.nc/.png); the report's lines."""
    controller, name, values, fixed = CASCADE
    settings = CASCADE_SETTINGS[resolution]
    clock.stage(f"attractors along {name}: {controller}, {values[resolution]}")
    stem = f"cascade_{controller}_{name}"
    along = robochaos.attractors_along(
        controller, name, values[resolution], fixed, out=out / f"{stem}.nc", threads=threads, **settings
    )
    with xr.open_dataset(out / f"route_{controller}_{name}.nc", engine="scipy") as diagram:  # study/routes.py's
        along.plot(out / f"{stem}.png", diagram=diagram.load())
    where = ", ".join(f"{k} = {v:g}" for k, v in fixed.items())
    rows = [f"| {name} | attractors (identity: kind, basin fraction) |", "|---|---|"]
    for v, res, ids, frac in zip(along.values, along.censuses, along.ids, along.fractions()):
        parts = []
        for att, i in sorted(zip(res.attractors, ids), key=lambda e: e[1]):
            kind = f"period-{att.period_multiple} orbit" if att.kind == "periodic" else att.kind
            pair = f", image of #{ids[att.image]}" if att.image is not None else ""
            parts.append(f"#{i} {kind}{pair}: {frac[i]:.2f}")
        rows.append(f"| {v:.4g} | {'; '.join(parts)} |")
    multistable = [v for v, ids in zip(along.values, along.ids) if len(ids) > 1]
    return [
        f"### The PD cascade, {where}, {name} from {values[resolution].split(':')[0]} down "
        f"to {values[resolution].split(':')[1]}, every attractor",
        "",
        f"The census at each {name} ({settings['starts']} random starts, rest, the desired motion and one seed from "
        f"each attractor before; a chaotic start followed up to {settings['chaos_samples']} periods), each attractor "
        f"continued from the one before while it stays of its kind and period (docs/attractors.md), drawn over "
        f"the route's stroboscopic bifurcation diagram from rest (`route_{controller}_{name}.nc`). Files: "
        f"`{stem}.png`, `{stem}.nc`.",
        "",
        *rows,
        "",
        f"Multistable (more than one attractor) at {name} = {', '.join(f'{v:.4g}' for v in multistable) or 'none'}: "
        "what a one-start map reports there depends on the start.",
        "",
    ]


def basin_image(out: Path, model, controller: str, params: dict, resolution: str, threads=None) -> list[str]:
    """The basin image of the two joint angles at a census point (basins_<controller>.nc/.png); the
    report's lines."""
    c = model.constants(params)
    desired = model.start("desired", c)
    (a, b), settings = model.states[:2], BASINS[resolution]
    slices = [(n, float(desired[i]) - math.pi, float(desired[i]) + math.pi) for i, n in enumerate((a, b))]
    clock.stage(f"basins: {controller}, {a} x {b}, {settings['resolution']} x {settings['resolution']}")
    res = robochaos.basins(
        model, params, *slices, base="desired", out=out / f"basins_{controller}.nc", threads=threads, **settings
    )
    res.plot(out / f"basins_{controller}.png")
    within = f" (for the {settings['chaos_samples']} periods followed)"
    kinds = ", ".join(
        f"{att.fraction:.2f} "
        + (
            f"period-{att.period_multiple} orbit"
            if att.kind == "periodic"
            else att.kind + within * (att.kind == "chaotic")
        )
        for att in res.census.attractors
    )
    fractal = {True: "fractal", None: "not shown fractal"}[res.fractal]
    boundary = (
        "no boundary in the slice"
        if res.boundary_boxes == 0
        else f"boundary S_bb {res.boundary_entropy:.3f}, uncertainty exponent α {res.uncertainty_exponent:.2f}: "
        f"the boundary is {fractal} (S_bb > ln 2 or α < 0.5, docs/attractors.md)"
    )
    return [
        f"Basin image over {a} × {b} (±π about the desired motion's, its rates; {settings['resolution']}² starts, "
        f"a chaotic start followed up to {settings['chaos_samples']} periods; `basins_{controller}.png`): {kinds}; "
        f"basin entropy S_b {res.entropy:.3f}, {boundary}.",
        "",
    ]


def multistable(out: Path, resolution: str, threads=None) -> list[str]:
    """Attractor maps of every panel of Fig. 2 and 4 (maps/attractors_<panel>.nc): how many points
    are multistable and how many one-start verdicts would change; the report's lines."""
    settings = PANEL_SETTINGS[resolution]
    rows = [
        "| panel | grid (Kp, Kv) | points | multistable | chaotic from rest, a stable orbit beside | not chaotic from "
        "rest, a chaotic attractor beside | orbits found from neighbours |",
        "|---|---|---|---|---|---|---|",
    ]
    totals = np.zeros(3, dtype=int)
    for key, controller, params, title, chaotic in PANELS:
        kp, kv = PANEL_GRID[resolution][chaotic]
        clock.stage(f"attractor map: {title}, Kp {kp}, Kv {kv}")
        ds = robochaos.chaos_map(
            controller,
            {"Kp": kp, "Kv": kv},
            params,
            method="attractors",
            out=out / "maps" / f"attractors_{key}.nc",
            progress=True,
            threads=threads,
            **settings,
        )
        n = ds.at_attractors.size
        chaotic_start = np.isin(ds.full_class.values, [robochaos.CLASSES.index("chaotic")])
        chaotic_any = ds.at_chaotic_attractors.values > 0
        settled_any = ds.at_attractors.values > ds.at_chaotic_attractors.values
        counts = [
            int(m.sum())
            for m in (ds.at_attractors.values > 1, chaotic_start & settled_any, ~chaotic_start & chaotic_any)
        ]
        totals += counts
        rows.append(
            f"| {title} | {kp}, {kv} | {n} | {' | '.join(map(str, counts))} | {int(ds.at_seeded.values.sum())} |"
        )
    starts = settings["starts"]
    multi, changed = totals[0], totals[1] + totals[2]
    return [
        "### Multistable points on the panels of Fig. 2 and 4 (beyond the paper)",
        "",
        "Attractor maps (`map --method attractors`) of every panel, on every other Kp and Kv of the figures' grids "
        "where the paper finds chaos (Ω = 2, e = -0.9) and every fourth Kp elsewhere (the grids' FROM:TO:COUNT "
        f"below), Kp = 0 and Kv = 0 left out: at each point the census of rest, the desired motion and {starts} "
        f"random starts (a chaotic start followed up to {settings['chaos_samples']} periods, an unsettled one "
        f"{settings['max_samples']}), and the neighbours' stable orbits tried as seeds. Multistable: more than one "
        "attractor. The one-start verdict (the maps', from rest) would change where rest is chaotic but a stable "
        "orbit is reached from other starts, or rest is not chaotic but other starts end on a chaotic attractor. "
        f"Over the ten panels: {multi} multistable points, {changed} one-start verdicts that every attractor would "
        "change. Not covered: the points between the grids', and attractors no start or seed reached. Files: "
        "`maps/attractors_<panel>.nc`.",
        "",
        *rows,
        "",
    ]
