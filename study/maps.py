"""The paper's chaos maps, Fig. 2 (PD at six Omega) and Fig. 4 (model-based control at Omega = 2
for four e), by the slow flow in the paper's marker scheme, beside the full equations' largest
exponent and tracking error on the same grid; the agreement between the two methods, and the
paper's section-5 observations checked against each.
"""

from __future__ import annotations

import csv
import itertools
import json
from pathlib import Path

import numpy as np

import robochaos

from . import clock, plotting, zoom

CLASSES = robochaos.CLASSES
FIG2_OMEGAS = (0.2, 0.5, 1.0, 2.0, 4.0, 8.0)
FIG4_OMEGA = 2.0
FIG4_ES = (-0.9, -0.8, -0.6, -0.3)
# (Kp axis, Kv axis, settings) per resolution; the paper's ranges, Kp 0-100 and Kv 0-20
RESOLUTIONS = {
    "default": ("0:100:51", "0:20:21", {}),
    "quick": ("0:100:11", "0:20:6", dict(t_end=700.0, transient=100.0, settle_time=2000.0)),
}
# The printed recipe's slow flows are stiff from the start at a third of the points (coefficients its
# typos make huge), and such a run spends a sixteenth of its step budget before it stops (docs/
# runtime.md): at a quarter of the default budget the printed maps take half the time, and about 1 %
# of their points, near-neutral runs that need more, fail instead of being called marginal.
PRINTED_MAX_STEPS = 1_000_000
LOW_KV = 5.0  # "low Kv" in the paper's observation: the lowest quarter of its 0-20 range
MID_KP = (10.0, 90.0)  # "mid-range Kp": away from both ends of 0-100
NEAR_SINGULAR = 0.05  # |omega_k - 1| below this: near the paper variant's singular first order (omega_k = Omega)
STABLE = (CLASSES.index("stable_routh_hurwitz"), CLASSES.index("stable_lyapunov"))
CHAOTIC = CLASSES.index("chaotic")
PANEL_TITLES = {"Omega": "Ω", "e": "e"}
CAPTION = (
    "λ1: a diverging scale centred at 0, clipped at the largest positive exponent. Tracking error: the "
    "largest over the joints after the transient, the unwrapped angle difference (where a joint slips whole "
    "turns, at Kv = 0, it reads far above π). Kp = 0 (the first column): no restoring force, a neutral drift "
    "(λ1 = 0 exactly), and the slow flow is not defined (a zero natural frequency). Kv = 0 (the bottom row): "
    "undamped. Both lie outside the paper's premise and are left out of the counts. White cells: no exponent, "
    "the run failed (unbounded or out of its step budget). Slow-flow markers in the paper's scheme (Fig. 2, 4)."
)


def figure_maps(resolution: str, variant: str = "paper", readings: dict | None = None) -> dict:
    """The two maps behind Fig. 2 and Fig. 4, as chaos_map arguments: both methods with the paper's
    slow flow, or another slow flow alone (beyond the paper): the consistent variant (does a
    consistent expansion do better?) or the printed recipe, the paper's own formulas with their
    typos (does its algebra reproduce its figures?), its ambiguous texts read as `readings` says
    (controller -> the audit's readings)."""
    kp, kv, settings = RESOLUTIONS[resolution]
    method = "both" if variant == "paper" else "slowflow"
    slow = {"pd": {}, "model": {}}
    if variant == "printed":
        from ..audit.recipe import PrintedSlowFlow

        slow = {c: dict(slow_flow=PrintedSlowFlow(c, (readings or {}).get(c, {}))) for c in slow}
    common = dict(method=method, **({} if variant == "printed" else {"variant": variant}), **settings)
    if variant == "printed":
        common["max_steps"] = PRINTED_MAX_STEPS
    return {
        "fig2": dict(system="pd", axes={"Omega": FIG2_OMEGAS, "Kp": kp, "Kv": kv}, **common, **slow["pd"]),
        "fig4": dict(
            system="model",
            axes={"e": FIG4_ES, "Kp": kp, "Kv": kv},
            params={"Omega": FIG4_OMEGA},
            **common,
            **slow["model"],
        ),
    }


def panels(ds) -> list[tuple[str, dict]]:
    """(title, {variable: 2-d (Kp, Kv) array}) for each value of the outer axes (Omega for PD, e for
    model-based control) of a map Dataset."""
    outer = [d for d in robochaos.keys.grid_dims(ds) if d not in ("Kp", "Kv")]
    out = []
    for values in itertools.product(*(ds[d].values.tolist() for d in outer)):
        sel = ds.sel(dict(zip(outer, values)))
        title = ", ".join(f"{PANEL_TITLES.get(d, d)} = {v:g}" for d, v in zip(outer, values))
        out.append((title, {k: sel[k].transpose("Kp", "Kv", ...).values for k in sel.data_vars}))
    return out


def agreement(panel: dict) -> dict:
    """How many points each method calls chaotic and stable, and where they disagree."""
    s, f = panel["sf_class"], panel["full_class"]
    s_ch, f_ch = s == CHAOTIC, f == CHAOTIC
    s_st, f_st = np.isin(s, STABLE), f == CLASSES.index("stable_lyapunov")
    return {
        "points": int(s.size),
        "slowflow_chaotic": int(s_ch.sum()),
        "slowflow_stable": int(s_st.sum()),
        "slowflow_stable_rh": int((s == STABLE[0]).sum()),
        "slowflow_other": int((~s_ch & ~s_st).sum()),
        "full_chaotic": int(f_ch.sum()),
        "full_stable": int(f_st.sum()),
        "full_other": int((~f_ch & ~f_st).sum()),
        "both_chaotic": int((s_ch & f_ch).sum()),
        "both_stable": int((s_st & f_st).sum()),
        "chaos_missed_by_slowflow": int((s_st & f_ch).sum()),
        "chaos_only_in_slowflow": int((s_ch & f_st).sum()),
        "slowflow_chaotic_near_singular": int((s_ch & _near_singular(panel)).sum()),
    }


def _near_singular(panel: dict) -> np.ndarray:
    """Points where a natural frequency is within NEAR_SINGULAR of the forcing's (1 in tau)."""
    near = np.zeros(panel["sf_class"].shape, dtype=bool)
    if "sf_omega" in panel:
        near |= (np.abs(panel["sf_omega"] - 1.0) < NEAR_SINGULAR).any(axis=-1)
    return near


def _positive_chaotic(kp, kv, cls):
    """Chaotic points with both gains positive (the paper's premise; Kv = 0 is undamped)."""
    KP, KV = np.meshgrid(kp, kv, indexing="ij")
    return (cls == CHAOTIC) & (KP > 0) & (KV > 0)


def _chaotic_gains(kp, kv, cls):
    """Kp and Kv of the chaotic points with both gains positive."""
    KP, KV = np.meshgrid(kp, kv, indexing="ij")
    mask = _positive_chaotic(kp, kv, cls)
    return KP[mask], KV[mask]


def _plane(ds, key, **sel):
    """The (Kp, Kv) array of `key` at one value of the outer axis."""
    return ds[key].sel(sel).transpose("Kp", "Kv", ...).values


def observations(sources: list[tuple], zoomed: dict | None = None) -> list[dict]:
    """The paper's section-5 observations, each checked on each source (method, Fig. 2 Dataset,
    Fig. 4 Dataset, class variable) with the evidence; "moves to lower Kp" also on the zoom windows
    that follow the Omega = 2 band to lower Omega (study/zoom.py `evidence`), where the grid is too
    coarse to see it."""
    rows = []
    for method, d2, d4, key in sources:
        kp, kv = d2.Kp.values, d2.Kv.values
        by_om = {om: _chaotic_gains(kp, kv, _plane(d2, key, Omega=om)) for om in d2.Omega.values.tolist()}
        z = (zoomed or {}).get(method) or {}
        low = [om for om in by_om if om <= 2.0]
        # a low Omega without its own zoom window has the reference window's by eq. 9 (study/zoom.py)
        zoom_at = {
            om: (z[om], "zoom") if om in z else (z[zoom.REFERENCE], "eq. 9: the Ω = 2 zoom's") for om in low if z
        }
        # the box at Omega = 2 scaled as the equations scale the gains (Kpn ~ Kp / Omega^2, Kvn ~ Kv / Omega)
        box = {om: (MID_KP[0] * (om / 2) ** 2, MID_KP[1] * (om / 2) ** 2, LOW_KV * om / 2) for om in low}
        n_low = {om: by_om[om][0].size for om in low}
        in_box = {
            om: int(((by_om[om][1] <= box[om][2]) & (by_om[om][0] >= box[om][0]) & (by_om[om][0] <= box[om][1])).sum())
            for om in low
        }
        found = {om: n_low[om] > 0 or (om in zoom_at and zoom_at[om][0][0] > 0) for om in low}  # a zoom lies in the box
        ok = bool(low) and all(found.values()) and all(in_box[om] >= 0.9 * n_low[om] for om in low)
        rows.append(
            dict(
                observation=f"PD: chaos for low Kv (<= {LOW_KV:g}) and mid-range Kp "
                f"({MID_KP[0]:g}-{MID_KP[1]:g}) at every low Ω (<= 2), those gains at Ω = 2 scaled to Kp (Ω/2)², "
                "Kv Ω/2 at the others (eq. 9)",
                method=method,
                reproduced="yes" if ok else "no",
                evidence="; ".join(
                    f"Ω={om:g} (Kp {box[om][0]:.3g}-{box[om][1]:.3g}, Kv <= {box[om][2]:.3g}): Fig. 2 grid "
                    f"{n_low[om]} chaotic, {in_box[om]} in the box"
                    + (
                        f", {zoom_at[om][1]} {zoom_at[om][0][0]} chaotic of {zoom_at[om][0][3]}"
                        if om in zoom_at
                        else ", no zoom"
                    )
                    for om in low
                ),
            )
        )
        high = [om for om in by_om if om >= 8.0]
        n_high = {om: by_om[om][0].size for om in high}
        rows.append(
            dict(
                observation="PD: no chaos at any gains for Ω >= 8",
                method=method,
                reproduced="yes" if not any(n_high.values()) else "no",
                evidence="; ".join(f"Ω={om:g}: {n} chaotic" for om, n in n_high.items()),
            )
        )
        means = [(om, float(by_om[om][0].mean())) for om in sorted(by_om) if by_om[om][0].size]
        shifts = len(means) >= 2 and all(a[1] <= b[1] for a, b in zip(means, means[1:]))
        grid = "; ".join(f"Ω={om:g}: mean Kp {m:.0f}" for om, m in means) or "no chaotic points"
        if z:
            found = [(om, r) for om, r in sorted(z.items()) if r[1] is not None]
            lowest = min(z)
            shifts = (
                len(found) == len(z) >= 2
                and all(a[1][1] < b[1][1] for a, b in zip(found, found[1:]))
                and z[lowest][1] < kp[1]
            )
            grid = f"on the Fig. 2 grid {grid}; zoomed (the Ω = 2 window scaled to the same Kpn, Kvn): " + "; ".join(
                f"Ω={om:g}: {n} chaotic"
                + (f", mean Kp {m:.3g}" if m is not None else "")
                + f", {same}/{size} as at Ω = 2"
                for om, (n, m, same, size) in sorted(z.items())
            )
        rows.append(
            dict(
                observation="PD: the chaotic region moves to lower Kp as Ω falls (near the origin at Ω = 0.2)",
                method=method,
                reproduced="yes" if shifts else "no",
                evidence=grid,
            )
        )
        es = d4.e.values.tolist()
        kp4, kv4 = d4.Kp.values, d4.Kv.values
        by_e = {e: int(_positive_chaotic(kp4, kv4, _plane(d4, key, e=e)).sum()) for e in es}
        ok = all(n > 0 for e, n in by_e.items() if e < -0.6) and all(n == 0 for e, n in by_e.items() if e >= -0.6)
        near = {}
        if key == "sf_class" and "sf_omega" in d4:
            for e in es:
                panel = {k: _plane(d4, k, e=e) for k in ("sf_class", "sf_omega")}
                mask = _positive_chaotic(kp4, kv4, panel["sf_class"])
                near[e] = int((mask & _near_singular(panel)).sum())
        rows.append(
            dict(
                observation="model-based, Ω = 2: chaos only for e < -0.6",
                method=method,
                reproduced="yes" if ok else "no",
                evidence="; ".join(
                    f"e={e:g}: {n} chaotic" + (f" ({near[e]} near ω_k = Ω)" if e in near else "")
                    for e, n in by_e.items()
                ),
            )
        )
    return rows


def recipe_lines(obs: list[dict], p2, p4) -> list[str]:
    """Does the paper's own algebra, typos included, reproduce its figures where the derived slow
    flows do not? Counted from the observations and the printed recipe's maps."""
    kp, kv = p2.Kp.values, p2.Kv.values
    per_om = {
        om: int(_positive_chaotic(kp, kv, _plane(p2, "sf_class", Omega=om)).sum()) for om in p2.Omega.values.tolist()
    }
    per_e = {
        e: int(_positive_chaotic(p4.Kp.values, p4.Kv.values, _plane(p4, "sf_class", e=e)).sum())
        for e in p4.e.values.tolist()
    }
    held = {}
    for o in obs:
        held.setdefault(o["method"], set()).update({o["observation"]} if o["reproduced"] == "yes" else set())
    n = len({o["observation"] for o in obs})
    only = (
        held.get("slow flow (printed recipe)", set())
        - held.get("slow flow (paper variant)", set())
        - held.get("slow flow (consistent variant)", set())
    )
    return [
        "**The printed recipe** (beyond the paper: the slow-flow method run on the paper's printed formulas end to "
        "end, typos included, its ambiguous texts read as the audit reads them; `maps/fig*_printed.nc`): "
        + ", ".join(
            f"{m}: {len(held.get(m, ()))} of {n}"
            for m in (
                "slow flow (printed recipe)",
                "slow flow (paper variant)",
                "slow flow (consistent variant)",
                "full equations",
            )
        )
        + " observations reproduced"
        + (
            f"; only the printed recipe: {'; '.join(sorted(only))}"
            if only
            else "; none that a derived slow flow misses"
        )
        + ". Its chaotic points with positive gains, PD: "
        + ", ".join(f"Ω = {om:g}: {k}" for om, k in per_om.items())
        + "; model-based (Ω = 2): "
        + ", ".join(f"e = {e:g}: {k}" for e, k in per_e.items())
        + ".",
        "",
    ]


def plot(ds, path: Path, title: str, others: dict | None = None):
    """Row 1: the slow-flow map in the paper's markers; then one row per other slow flow (`others`:
    label -> map Dataset on the same grid: the consistent variant, the printed recipe); then the full
    equations' largest exponent and the tracking error on the attractor (full equations, from rest)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    kp, kv = ds.Kp.values, ds.Kv.values
    KP, KV = np.meshgrid(kp, kv, indexing="ij")
    ps = panels(ds)
    slow = [("slow flow (paper variant)", ps), *((f"slow flow ({k})", panels(v)) for k, v in (others or {}).items())]
    rows = len(slow) + 2
    lam_row, track_row = rows - 2, rows - 1
    fig = plt.figure(figsize=(3.0 * len(ps) + 1.6, 2.87 * rows), layout="constrained")
    gs = fig.add_gridspec(rows, len(ps) + 1, width_ratios=[1.0] * len(ps) + [0.22])
    axes = np.array([[fig.add_subplot(gs[r, c]) for c in range(len(ps))] for r in range(rows)])
    for ax in axes.ravel():
        ax.sharex(axes[0, 0])
        ax.sharey(axes[0, 0])
    lnorm = plotting.lambda_norm(np.concatenate([p["full_lambda1"].ravel() for _, p in ps]))
    track_all = np.concatenate([np.fmax.reduce(p["full_track"], axis=-1).ravel() for _, p in ps])
    tpos = track_all[np.isfinite(track_all) & (track_all > 0)]
    tnorm = LogNorm(max(tpos.min(), 1e-6), tpos.max()) if tpos.size else None
    styles = [
        ("stable_routh_hurwitz", dict(marker=".", s=4, c="0.35", label="stable (Routh-Hurwitz)")),
        (
            "stable_lyapunov",
            dict(marker="o", s=14, facecolors="none", edgecolors="tab:blue", lw=0.7, label="stable (Lyapunov)"),
        ),
        ("chaotic", dict(marker="o", s=16, c="k", label="chaotic")),
        ("marginal", dict(marker="x", s=14, c="tab:orange", lw=0.8, label="marginal")),
        ("failed", dict(marker="+", s=14, c="tab:red", lw=0.8, label="failed")),
        ("transient_chaos", dict(marker="o", s=16, facecolors="none", edgecolors="k", lw=0.8, label="transient chaos")),
        (
            "unstable_equilibrium",
            dict(marker="s", s=12, facecolors="none", edgecolors="tab:green", lw=0.8, label="unstable equilibrium"),
        ),
        (
            "quasiperiodic",
            dict(marker="D", s=10, facecolors="none", edgecolors="tab:purple", lw=0.8, label="quasiperiodic"),
        ),
        (
            "chaotic_or_transient",
            dict(marker="o", s=16, facecolors="0.6", edgecolors="k", lw=0.8, label="chaotic or transient"),
        ),
        ("unbounded", dict(marker="^", s=12, c="tab:brown", lw=0.8, label="unbounded")),
    ]
    for row, (what, their) in enumerate(slow):
        for col, (ptitle, p) in enumerate(their):
            ax = axes[row, col]
            for name, style in styles:
                m = p["sf_class"] == CLASSES.index(name)
                if m.any():
                    ax.scatter(KP[m], KV[m], **style)
            ax.set_title(f"{ptitle}: {what}", fontsize=8)
    for col, (ptitle, p) in enumerate(ps):
        ax = axes[lam_row, col]
        im = ax.pcolormesh(kp, kv, p["full_lambda1"].T, cmap="RdBu_r", norm=lnorm, shading="nearest")
        m = p["full_class"] == CHAOTIC
        ax.scatter(KP[m], KV[m], marker="o", s=5, c="k")
        ax.set_title(f"{ptitle}: full, λ1")
        ax = axes[track_row, col]
        track = np.fmax.reduce(p["full_track"], axis=-1)
        im2 = ax.pcolormesh(kp, kv, track.T, cmap="viridis", norm=tnorm, shading="nearest")
        ax.set_title(f"{ptitle}: tracking error")
        ax.set_xlabel(f"Kp ({ds.Kp.attrs.get('units', '1')})")
    for row in range(rows):
        axes[row, 0].set_ylabel(f"Kv ({ds.Kv.attrs.get('units', '1')})")
        for ax in axes[row, 1:]:
            ax.tick_params(labelleft=False)
    h, labels = axes[0, 0].get_legend_handles_labels()
    for ax in axes[: len(slow)].ravel()[1:]:
        for hh, ll in zip(*ax.get_legend_handles_labels()):
            if ll not in labels:
                h.append(hh)
                labels.append(ll)
    lax = fig.add_subplot(gs[0, -1])
    lax.axis("off")
    lax.legend(h, labels, loc="center left", fontsize=8, title="slow flow", title_fontsize=8)
    fig.colorbar(im, cax=fig.add_subplot(gs[lam_row, -1]), extend="both", label="λ1 (per unit τ)")
    fig.colorbar(im2, cax=fig.add_subplot(gs[track_row, -1]), label="max |θd - θ| (rad)")
    fig.suptitle(title)
    fig.get_layout_engine().set(rect=(0, 0.05, 1, 0.95))
    fig.text(0.01, 0.005, CAPTION, fontsize=7, va="bottom", wrap=True)
    plotting.save(fig, path)
    plt.close(fig)


def _md(rows: list[dict], cols: list[str]) -> list[str]:
    return ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)] + [
        "| " + " | ".join(str(r[c]) for c in cols) + " |" for r in rows
    ]


VARIANTS = ("paper", "consistent", "printed")  # the slow flows mapped beside each other
DOCS_COUNTS = Path(__file__).resolve().parents[1] / "docs" / "maps.md"  # its table of class_counts' rows
COUNTED = [c for c in CLASSES if c != "stable_routh_hurwitz"]  # the full equations' classes


def class_counts(d2, d4, zooms: dict) -> list[dict]:
    """The full equations' verdicts counted per class: every Fig. 2 and Fig. 4 panel, both maps
    whole, and each zoom window ({"map", "points", class: count})."""
    maps = [("Fig. 2, PD, all Ω", d2.full_class.values), ("Fig. 4, model-based, all e", d4.full_class.values)]
    for ds in (d2, d4):
        maps += [(f"{'Fig. 2' if ds is d2 else 'Fig. 4'}, {t}", p["full_class"]) for t, p in panels(ds)]
    maps += [(f"zoom, Ω = {om:g}", cls) for om, (_, _, cls) in zooms["full equations"].items()]
    return [
        {
            "map": name,
            "points": int(np.size(cls)),
            **{c: int((np.asarray(cls) == CLASSES.index(c)).sum()) for c in COUNTED},
        }
        for name, cls in maps
    ]


def docs_counts(path: Path = DOCS_COUNTS) -> list[dict]:
    """The class-count table of docs/maps.md (the rows after its `<!-- class_counts -->` line), as
    class_counts gives them."""
    lines = path.read_text().splitlines()
    start = lines.index("<!-- class_counts -->") + 1
    table = list(itertools.takewhile(lambda x: x.startswith("|"), lines[start:]))
    head = [c.strip(" `") for c in table[0].strip("|").split("|")]
    rows = [dict(zip(head, (c.strip() for c in line.strip("|").split("|")))) for line in table[2:]]
    return [{k: v if k == "map" else int(v) for k, v in r.items()} for r in rows]


def docs_differences(rows: list[dict], path: Path = DOCS_COUNTS) -> list[str]:
    """Where docs/maps.md's class counts (docs_counts) differ from `rows` (class_counts), in words."""
    by_map = {r["map"]: r for r in rows}
    out = []
    for doc in docs_counts(path):
        row = by_map.get(doc["map"])
        if row is None:
            out.append(f"{doc['map']}: no such map in this run")
            continue
        out += [f"{doc['map']}, {c}: docs {n}, this run {row[c]}" for c, n in doc.items() if c != "map" and n != row[c]]
    return out


def main(out: Path, quick: bool = False, threads: int | None = None, readings=None) -> list[str]:
    """Run (or resume) the maps, draw Fig. 2 and Fig. 4, write the tables; return the report's lines.
    `readings`: a call that returns how the printed recipe reads the ambiguous texts (the audit's,
    audit.json "readings"), made when the printed maps begin (the audit may still be running)."""
    out = Path(out)
    folder = out / ("maps_quick" if quick else "maps")
    resolution = "quick" if quick else "default"
    results = {}
    for variant in VARIANTS:
        read = readings() if variant == "printed" and readings is not None else None
        for name, spec in figure_maps(resolution, variant, read).items():
            spec = dict(spec)
            system = spec.pop("system")
            tag = "" if variant == "paper" else f"_{variant}"
            clock.stage(f"{name}: {system}, {spec['method']}, {variant} slow flow")
            results[name + tag] = robochaos.chaos_map(
                system,
                out=folder / f"{name}_{system}{tag}.nc",
                threads=threads,
                progress=True,
                replace_stale=True,
                **spec,
            )
    d2, d4 = results["fig2"], results["fig4"]
    c2, c4 = results["fig2_consistent"], results["fig4_consistent"]
    p2, p4 = results["fig2_printed"], results["fig4_printed"]
    others = {
        key: {"consistent variant": results[f"{key}_consistent"], "printed recipe": results[f"{key}_printed"]}
        for key in ("fig2", "fig4")
    }
    plot(d2, out / "fig2_pd_maps.png", "Fig. 2: chaos maps for PD control", others["fig2"])
    plot(
        d4,
        out / "fig4_model_maps.png",
        f"Fig. 4: chaos maps for model-based control, Ω = {FIG4_OMEGA:g}",
        others["fig4"],
    )
    table = []
    for fig, key in (("Fig. 2 (PD)", "fig2"), ("Fig. 4 (model-based)", "fig4")):
        paper = results[key]
        for variant in VARIANTS:
            other = results[key + ("" if variant == "paper" else f"_{variant}")]
            ds = paper.assign({k: other[k] for k in other.data_vars if k.startswith("sf_")})
            for ptitle, p in panels(ds):
                table.append({"figure": fig, "panel": ptitle, "slow flow": variant, **agreement(p)})
    cols = list(table[0])
    with open(out / "maps_agreement.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols)
        w.writeheader()
        w.writerows(table)
    zooms = zoom.run(folder, FIG2_OMEGAS, RESOLUTIONS[resolution][2], resolution, threads)
    zoom.plot(zooms, out / "zoom_pd.png", CHAOTIC)
    obs = observations(
        [
            ("slow flow (paper variant)", d2, d4, "sf_class"),
            ("full equations", d2, d4, "full_class"),
            ("slow flow (consistent variant)", c2, c4, "sf_class"),
            ("slow flow (printed recipe)", p2, p4, "sf_class"),
        ],
        zoom.evidence(zooms, CHAOTIC),
    )
    with open(out / "paper_observations.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(obs[0]))
        w.writeheader()
        w.writerows(obs)
    counts = class_counts(d2, d4, zooms)
    with open(out / "map_classes.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(counts[0]))
        w.writeheader()
        w.writerows(counts)
    s = json.loads(d2.attrs["settings"])
    kp, kv = d2.Kp.values, d2.Kv.values
    return [
        "## The chaos maps (Fig. 2 and Fig. 4)",
        "",
        f"Grid: Kp {kp[0]:g}-{kp[-1]:g} ({len(kp)} values), Kv {kv[0]:g}-{kv[-1]:g} ({len(kv)} values). "
        f"Both methods at every point, tau in ({s['transient']:g}, {s['t_end']:g}], rtol {s['rtol']:g}, "
        f"atol {s['atol']:g}. Slow flow: the paper's variant (and, beyond the paper, the consistent variant of "
        "docs/mms.md, slow flow only); the Routh-Hurwitz verdict at the fixed point of "
        "smallest amplitude, and where that is not asymptotically stable, the slow flow's largest Lyapunov "
        "exponent from the `small` start (chaotic: above 3 standard errors and positive in the last block; "
        "stable: below zero by 3 standard errors and in the last block; otherwise marginal). Full equations: "
        "the same test on the largest exponent of eq. 8 / eq. 11 from rest. Files: `fig2_pd_maps.png`, "
        f"`fig4_model_maps.png`, `{folder.name}/*.nc` (xarray: `xr.open_dataset(path, engine='scipy')`), "
        f"`{folder.name}/*.csv`, `maps_agreement.csv`, `paper_observations.csv`; `zoom_pd.png` and "
        f"`{folder.name}/zoom_pd_omega*.nc`: the Ω = 2 chaotic band followed to lower Ω on windows scaled to the "
        "same nondimensional gains (Kp by (Ω/2)², Kv by Ω/2; the PD equations in τ depend on the gains only "
        "through Kpn, Kvn of eq. 9), where the grid's first step (Kp 2, Kv 1) is coarser than the band; run at "
        f"the lowest Ω and at Ω = {zoom.REFERENCE:g}, the check that the equations scale so (between them, by eq. 9, "
        f"the Ω = {zoom.REFERENCE:g} window's).",
        "",
        "### The paper's observations (section 5)",
        "",
        "Counted over positive gains only: at Kp = 0 the robot has no restoring force (a neutral drift, and no "
        "slow flow: a zero natural frequency) and at Kv = 0 it is undamped, both outside the paper's premise.",
        "",
        *_md(obs, ["observation", "method", "reproduced"]),
        "",
        "The evidence (also in `paper_observations.csv`):",
        "",
        *[f"- {o['observation']}, {o['method']}: {o['evidence']}" for o in obs],
        "",
        *recipe_lines(obs, p2, p4),
        "### Agreement between the slow flow and the full equations",
        "",
        "Over every point of each panel, Kp = 0 and Kv = 0 included. `chaos_missed_by_slowflow`: the slow flow calls the point stable, the full equations chaotic; "
        "`chaos_only_in_slowflow`: the reverse; `slowflow_chaotic_near_singular`: slow-flow chaotic points "
        f"where a natural frequency is within {NEAR_SINGULAR:g} of the forcing frequency, where the paper "
        "variant's first-order response (F1, F2 ~ 1/E_f) is singular and its slow flow not to be trusted.",
        "",
        *_md(
            table,
            [
                "figure",
                "panel",
                "slow flow",
                "points",
                "slowflow_chaotic",
                "full_chaotic",
                "both_chaotic",
                "chaos_missed_by_slowflow",
                "chaos_only_in_slowflow",
                "slowflow_chaotic_near_singular",
            ],
        ),
        "",
        "The stable counts and the other classes of each panel are in `maps_agreement.csv`.",
        "",
        *count_lines(counts, quick),
    ]


def count_lines(counts: list[dict], quick: bool) -> list[str]:
    """The report's table of the full equations' verdicts per class (map_classes.csv), with how
    docs/maps.md's copy of it compares (the default grids only)."""
    whole = [r for r in counts if "all" in r["map"] or "-0.9" in r["map"] or r["map"].startswith("zoom")]
    shown = [c for c in COUNTED if any(r[c] for r in counts)]
    if quick:
        check = "(--quick: docs/maps.md's counts are of the default grids, not compared)"
    elif not DOCS_COUNTS.exists():
        check = f"({DOCS_COUNTS} is not here: not compared)"
    else:
        diff = docs_differences(counts)
        check = (
            "docs/maps.md's table agrees with this run."
            if not diff
            else f"docs/maps.md's table differs from this run at {len(diff)} counts: " + "; ".join(diff)
        )
    return [
        "### The full equations' verdicts per class",
        "",
        "From rest, by the verdict rules of docs/runtime.md (`chaotic_or_transient`: a stable orbit found from "
        "a neighbouring point's beside a run still chaotic-looking after its window and settle time; "
        "`transient_chaos`: seen to leave chaos). Every panel: `map_classes.csv`. " + check,
        "",
        *_md(whole, ["map", "points", *shown]),
        "",
    ]
