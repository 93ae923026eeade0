"""The report's first screen: what holds, what fails and the key numbers, read back from the files
the job wrote (the observations, the Fig. 3/5 claims, the routes' events and the audit), so the
summary cannot disagree with them."""

from __future__ import annotations

import csv
import json
from collections import Counter
from pathlib import Path

METHODS = (
    "full equations",
    "slow flow (paper variant)",
    "slow flow (consistent variant)",
    "slow flow (printed recipe)",
)
ROUTES = (
    ("route_pd_Kv", "Kv", "PD, Kp = 54, Ω = 2, Kv from 4 down"),
    ("route_model_e", "e", "model-based, (Kp, Kv) = (46, 1), Ω = 2, e from 0 down"),
)
EVENTS = 5  # the first bifurcations named per route
KINDS = {
    "fold": "fold",
    "pitchfork": "pitchfork",
    "period_doubling": "period doubling",
    "neimark_sacker": "Neimark-Sacker (torus)",
    "hopf": "Hopf",
}


def _rows(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def lines(out: Path) -> list[str]:
    """The summary section of out/report.md."""
    out = Path(out)
    L = [
        "## Summary",
        "",
        "Counts use positive gains only: at Kp = 0 the robot has no restoring force (a neutral drift) and at "
        "Kv = 0 it is undamped, both outside the paper's premise (the maps still show them).",
        "",
        "**The paper's observations on its chaos maps (Fig. 2, 4), reproduced?**",
        "",
        "| observation | " + " | ".join(METHODS) + " |",
        "|---|" + "---|" * len(METHODS),
    ]
    by_obs: dict = {}
    for r in _rows(out / "paper_observations.csv"):
        by_obs.setdefault(r["observation"], {})[r["method"]] = r["reproduced"]
    for obs, verdicts in by_obs.items():
        L.append(f"| {obs} | " + " | ".join(verdicts.get(m, "–") for m in METHODS) + " |")
    claims = _rows(out / "lyapunov_claims.csv")
    held = Counter(r["holds"] for r in claims)
    failed = [
        f"{r['controller']} ({float(r['Kp']):g}, {float(r['Kv']):g}) at Ω = {float(r['Omega']):g}"
        + (f", e = {float(r['e']):g}" if r["e"] else "")
        + f" {r['claim']}"
        for r in claims
        if r["holds"] != "yes"
    ]
    depends = f", {held['depends on start']} depend on the start" if held.get("depends on start") else ""
    L += [
        "",
        f"**Fig. 3 and 5 on the full equations:** {held['yes']} of {len(claims)} of the paper's verdicts hold "
        f"from every start{depends}; not: {'; '.join(failed) if failed else 'none'}.",
        "",
    ]
    L += ["**Routes to chaos (continuation of the period-1 orbit, beyond the paper):**", ""]
    for stem, param, title in ROUTES:
        events = _rows(out / f"{stem}_branches.events.csv")
        named = ", ".join(
            f"{KINDS.get(e['kind'], e['kind'])} at {param} = {float(e[param]):.4g}" for e in events[:EVENTS]
        )
        L.append(f"- {title}: {named or 'no bifurcation'}{', ...' if len(events) > EVENTS else ''}.")
    audit = json.loads((out / "audit.json").read_text())
    L += ["", "**The appendix audit** (every printed formula against the derivation):", ""]
    for key, title in (("verdicts", "PD and the equations of motion"), ("verdicts_model", "model-based control")):
        counts = Counter(v["verdict"] for v in audit[key])
        L.append(f"- {title}: " + ", ".join(f"{n} {verdict}" for verdict, n in counts.most_common()) + ".")
    return L + [""]
