"""The paper's Fig. 3 and Fig. 5 on the full equations, and where its claims about them hold.

Fig. 3: PD at (Kp, Kv) = (54, 1) "chaotic" and (54, 4) "asymptotically stable"; Fig. 5:
model-based control at (46, 1) and (46, 8), Omega = 2. The paper states neither the Omega of
its Fig. 2b nor the e of its Fig. 4c, nor a starting state, so every point is computed for
Omega in OMEGAS (PD) and e in MISMATCHES (model-based), from several starts, and the table
says where "first point chaotic, second stable" holds and where the verdict depends on the start.
"""

from __future__ import annotations

import csv
import json
import math
import platform
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import robochaos

from . import clock, maps, plotting

DEFAULTS = robochaos.LYAPUNOV_DEFAULTS

OMEGAS = (0.2, 0.5, 1.0, 2.0, 4.0, 8.0)
MISMATCHES = (-0.9, -0.8, -0.6, -0.3, 0.0)
PD_POINTS = ((54.0, 1.0, "chaotic"), (54.0, 4.0, "stable"))
MODEL_POINTS = ((46.0, 1.0, "chaotic"), (46.0, 8.0, "stable"))
FIG_OMEGA = 2.0  # Fig. 3 and 5 are drawn at Omega = 2 (the paper's model-based Omega)
FIG5_E = -0.9  # the strongest underestimate the paper maps; chaos is claimed for e < -0.6
SEED = 20260417  # random starting states
N_RANDOM = 3
QUICK = dict(t_end=700.0, transient=100.0, settle_time=2000.0)


@dataclass(frozen=True)
class Case:
    controller: str
    Kp: float
    Kv: float
    Omega: float
    e: float | None
    claim: str
    start: str

    def params(self) -> dict:
        p = {"Kp": self.Kp, "Kv": self.Kv, "Omega": self.Omega}
        return p if self.e is None else {**p, "e": self.e}


def random_starts(n: int, seed: int = SEED) -> dict:
    """Angles and rates uniform within the desired trajectory's amplitudes (pi/2, pi/4)."""
    rng = np.random.default_rng(seed)
    amp = np.array([np.pi / 2, np.pi / 4, np.pi / 2, np.pi / 4])
    return {f"random{i + 1}": rng.uniform(-amp, amp) for i in range(n)}


def cases(n_random: int) -> list[Case]:
    starts = ["rest", "desired"] + list(random_starts(n_random))
    out = [Case("pd", kp, kv, om, None, claim, s) for om in OMEGAS for kp, kv, claim in PD_POINTS for s in starts]
    out += [
        Case("model", kp, kv, FIG_OMEGA, e, claim, s)
        for e in MISMATCHES
        for kp, kv, claim in MODEL_POINTS
        for s in starts
    ]
    return out


def run_cases(todo: list[Case], settings: dict, n_random: int, record=lambda c: False, workers=None):
    """Lyapunov spectra for every case, on all cores by default (the kernels release the GIL)."""
    models = {"pd": robochaos.load("pd"), "model": robochaos.load("model")}
    starts = random_starts(n_random)
    bar = robochaos.Progress(len(todo), 0, "lyapunov spectra")

    def one(case):
        start = starts.get(case.start, case.start)
        return robochaos.lyapunov(models[case.controller], case.params(), start, record=record(case), **settings)

    results = []
    with ThreadPoolExecutor(workers or robochaos.available_cores()) as pool:
        for res in pool.map(one, todo):
            results.append(res)
            bar.step()
    return results


def claims_table(todo, results):
    """One row per (controller, gains, Omega or e): verdict by start and whether the claim holds."""
    rows = {}
    for case, res in zip(todo, results):
        key = (case.controller, case.Kp, case.Kv, case.Omega, case.e, case.claim)
        row = rows.setdefault(key, {"verdicts": {}, "lam": {}, "err": {}, "track": {}})
        if case.start == "rest":
            row["blocks_rest"] = res
        row["verdicts"][case.start] = res.verdict
        row["lam"][case.start] = res.exponents[0]
        row["err"][case.start] = res.stderr[0]
        row["track"][case.start] = max(res.tracking_error.values()) if res.status == "ok" else math.nan
    table = []
    for (controller, kp, kv, om, e, claim), row in rows.items():
        found = set(row["verdicts"].values())
        holds = "yes" if found == {claim} else ("no" if claim not in found else "depends on start")
        table.append(
            dict(
                controller=controller,
                Kp=kp,
                Kv=kv,
                Omega=om,
                e=e,
                claim=claim,
                holds=holds,
                **{f"verdict_{s}": v for s, v in row["verdicts"].items()},
                lambda1_rest=row["lam"]["rest"],
                stderr_rest=row["err"]["rest"],
                lambda1_max=max(row["lam"].values()),
                lambda1_min=min(row["lam"].values()),
                first_block_rest=row["blocks_rest"].largest_first_block,
                last_block_rest=row["blocks_rest"].largest_last_block,
                positive_blocks_rest=row["blocks_rest"].positive_block_fraction,
                tracking_error_rest=row["track"]["rest"],
            )
        )
    return table


def plot_running(results_by_title: dict, path: Path, suptitle: str):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(results_by_title), figsize=(6 * len(results_by_title), 4.2), sharey=True)
    for ax, (title, res) in zip(np.atleast_1d(axes), results_by_title.items()):
        t = np.array(res.running_t)
        run = np.array(res.running)
        for k in range(run.shape[1]):
            ax.plot(t, run[:, k], lw=1.2, label=f"λ{k + 1} = {res.exponents[k]:+.4f} ± {res.stderr[k]:.4f}")
        ax.axhline(0, color="k", lw=0.6)
        ax.set_xscale("log")
        ax.set_xlabel("τ after the transient")
        ax.set_title(f"{title}: {res.verdict}")
        ax.legend(fontsize=8, loc="lower right")
    np.atleast_1d(axes)[0].set_ylabel("running Lyapunov exponent (per unit τ)")
    fig.suptitle(suptitle)
    fig.tight_layout()
    plotting.save(fig, path)
    plt.close(fig)


def _fmt(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def write_table(table, out: Path, starts: list[str]):
    cols = (
        ["controller", "Kp", "Kv", "Omega", "e", "claim", "holds"]
        + [f"verdict_{s}" for s in starts]
        + [
            "lambda1_rest",
            "stderr_rest",
            "lambda1_min",
            "lambda1_max",
            "first_block_rest",
            "last_block_rest",
            "positive_blocks_rest",
            "tracking_error_rest",
        ]
    )
    with open(out / "lyapunov_claims.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols)
        w.writeheader()
        w.writerows(table)
    return compact_table(table, starts)


def compact_table(table, starts: list[str]) -> list[str]:
    """The report's table, narrow enough for a page: the verdicts from every start in one cell and
    lambda1 from rest with its error (every column is in lyapunov_claims.csv)."""

    def verdicts(r):
        v = [r[f"verdict_{s}"] for s in starts]
        return f"{v[0]} x{len(v)}" if len(set(v)) == 1 else ", ".join(v)

    lines = [
        "| controller | Kp | Kv | Ω | e | claim | holds | verdicts (" + ", ".join(starts) + ") | λ1 from rest | "
        "λ1 range | tracking error (rad) |",
        "|" + "---|" * 11,
    ]
    lines += [
        f"| {r['controller']} | {_fmt(r['Kp'])} | {_fmt(r['Kv'])} | {_fmt(r['Omega'])} | {_fmt(r['e'])} | {r['claim']} | "
        f"{r['holds']} | {verdicts(r)} | {_fmt(r['lambda1_rest'])} ± {_fmt(r['stderr_rest'])} | "
        f"{_fmt(r['lambda1_min'])} to {_fmt(r['lambda1_max'])} | {_fmt(r['tracking_error_rest'])} |"
        for r in table
    ]
    return lines


def main(out, quick=False, readings=None, threads=None) -> list[str]:
    """Fig. 3 and 5, the chaos maps and their tables into `out`; returns the report's sections
    (`readings`: maps.main's)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    settings = {k: DEFAULTS[k] for k in ("t_end", "transient", "rtol", "atol", "qr_interval", "blocks", "settle_time")}
    if quick:
        settings.update(QUICK)
    n_random = 1 if quick else N_RANDOM
    todo = cases(n_random)
    starts = ["rest", "desired"] + list(random_starts(n_random))
    clock.stage(f"Fig. 3 and 5: {len(todo)} spectra of the full equations")
    t0 = time.perf_counter()
    is_fig = lambda c: c.start == "rest" and c.Omega == FIG_OMEGA and c.e in (None, FIG5_E)  # noqa: E731
    results = run_cases(todo, settings, n_random, record=is_fig, workers=threads)
    elapsed = time.perf_counter() - t0
    figs = {(c.controller, c.Kv): r for c, r in zip(todo, results) if is_fig(c)}
    plot_running(
        {"(a) (Kp, Kv) = (54, 1)": figs[("pd", 1.0)], "(b) (Kp, Kv) = (54, 4)": figs[("pd", 4.0)]},
        out / "fig3_pd_lyapunov.png",
        f"Fig. 3: PD control, Ω = {FIG_OMEGA:g}, start at rest",
    )
    plot_running(
        {"(a) (Kp, Kv) = (46, 1)": figs[("model", 1.0)], "(b) (Kp, Kv) = (46, 8)": figs[("model", 8.0)]},
        out / "fig5_model_lyapunov.png",
        f"Fig. 5: model-based control, Ω = {FIG_OMEGA:g}, e = {FIG5_E:g}, start at rest",
    )
    table = claims_table(todo, results)
    md = write_table(table, out, starts)
    meta = {
        "robochaos": robochaos.__version__,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "settings": settings,
        "random_start_seed": SEED,
        "random_starts": {k: v.tolist() for k, v in random_starts(n_random).items()},
        "quick": quick,
        "wall_seconds": elapsed,
    }
    (out / "lyapunov_claims.json").write_text(
        json.dumps(
            {
                "meta": meta,
                "table": table,
                "runs": [{"case": c.__dict__, "result": r.to_dict()} for c, r in zip(todo, results)],
            },
            indent=1,
        )
    )
    fig35 = write_claims(out, md, table, meta)
    clock.stage(
        f"wrote {out}/fig3_pd_lyapunov.png, fig5_model_lyapunov.png, lyapunov_claims.(md|csv|json) in {elapsed:.0f} s"
    )
    map_lines = maps.main(out, quick=quick, threads=threads, readings=readings)
    return map_lines + ["#" + line if line.startswith("#") else line for line in fig35]


def write_claims(out: Path, md_table: list[str], table, meta) -> list[str]:
    """lyapunov_claims.md; returns its lines for the report."""

    def count(ctrl, claim, holds):
        return sum(1 for r in table if r["controller"] == ctrl and r["claim"] == claim and r["holds"] == holds)

    s = meta["settings"]
    summary = []
    for ctrl, what, n in (("pd", "Omega", len(OMEGAS)), ("model", "e", len(MISMATCHES))):
        for claim in ("chaotic", "stable"):
            summary.append(
                f"- {ctrl}, claimed {claim}: holds at {count(ctrl, claim, 'yes')} of {n} values of {what}, "
                f"depends on the start at {count(ctrl, claim, 'depends on start')}, "
                f"fails at {count(ctrl, claim, 'no')}."
            )
    text = "\n".join(
        [
            "# The paper's claims about its Fig. 3 and Fig. 5, on the full equations",
            "",
            "Generated by `make figures` (robochaos " + meta["robochaos"] + "). Each verdict is from the Lyapunov",
            f"spectrum of the full equations over tau in ({s['transient']:g}, {s['t_end']:g}], rtol {s['rtol']:g}, "
            f"atol {s['atol']:g}, {s['blocks']} blocks;",
            "first what the run ends on: a run that ends on a stable periodic orbit (k <= 8 periods, by shooting",
            "from its last state) is stable with the orbit's Floquet exponents, or transient_chaos where its",
            "window looked chaotic; a run whose window looks chaotic (largest exponent above 3 standard errors,",
            f"or a settled transient) goes on for up to {s['settle_time']:g} more (state only) and is",
            "transient_chaos where it settles onto such an orbit. Then the window: chaotic: largest exponent",
            "above 3 standard errors and positive in the last block; transient_chaos: positive early blocks, then",
            "a settled run of negative ones; stable: below zero by 3 standard errors and in the last block;",
            "quasiperiodic: lambda1 within 3 standard errors of zero with no orbit ended on (a torus: the forcing's",
            "time direction is the second zero); marginal: none of these (the first that holds wins, docs/runtime.md). The block",
            "columns (from rest) show how the finite-time exponent moved over the window. The claim holds where every",
            "start gives the claimed verdict. Starts: at rest, on the desired trajectory, and seeded random",
            f"states (seed {meta['random_start_seed']}). Tracking error: the largest |theta_d,i - theta_i| after the",
            "transient, in rad, from rest. A negative exponent is not tracking: see that column.",
            "A marginal verdict with a clearly positive exponent but a negative last block was continued and",
            "reached no stable orbit: intermittent chaos, or a transient longer than the continuation.",
            "",
            "## Summary",
            "",
            *summary,
            "",
            "## Table",
            "",
            *md_table,
            "",
            "Figures: `fig3_pd_lyapunov.png` (Omega = 2), `fig5_model_lyapunov.png` (Omega = 2, e = -0.9).",
            "",
        ]
    )
    (out / "lyapunov_claims.md").write_text(text)
    return text.splitlines()
