"""out/audit.md and out/audit.json: the verdicts, the evidence, and what the typos change."""

from __future__ import annotations

import json
import math
import platform
import re
import sys
from collections import Counter
from dataclasses import asdict
from pathlib import Path

import numpy as np
import sympy as sp

from robochaos.base.paths import output_folder
from robochaos.base.provenance import __version__
from robochaos.derive.mms.report import latex

from . import compare, consequences, derived, method, run, second_opinion


def _derived_text(label, res_defs):
    """The derivation's side of a verdict row, from its label ("R15" or "R15 (model)")."""
    name, controller = label.split(" (")[0], "model" if label.endswith("(model)") else "pd"
    if name in res_defs:
        return "$" + latex(res_defs[name]) + "$"
    return derived.derived_form(name, controller) or "the derivation's " + name


def build(out: Path) -> dict:
    """Run the whole audit and write audit.md and audit.json into `out` (made if missing, and
    checked before any work); return the JSON data."""
    out = output_folder(out)
    print("the appendix audit", file=sys.stderr)
    pts = run.audit_points()
    kpn = second_opinion.kpn_readings()
    verdicts = run.equation_verdicts() + [run.kpn_verdict(kpn)] + run.verdicts(pts)
    model_pts = run.audit_points("model")
    model_verdicts = run.verdicts(model_pts, controller="model")
    # the recipe reads an ambiguous formula as its verdict does (L21: S1j in the first term)
    pts = run.with_stated_readings(pts, verdicts)
    model_pts = run.with_stated_readings(model_pts, model_verdicts, "model")
    res, _ = derived.derivation("paper")
    res_defs = {s.name: e for s, e in res.intermediates}
    n = len(compare.TABLE1_GAINS)
    coeffs = consequences.coefficient_table(pts, n)
    stab = consequences.stability_table(pts, n)
    opinions = {
        c: second_opinions(c, p[0], compare.stated_readings(run.PRINTED[c].FORMULAS, v))
        for c, p, v in (("pd", pts, verdicts), ("model", model_pts, model_verdicts))
    }
    method_lines, method_data = method.lines(pts[0][1], {p[0]: p[1] for p in pts[:n]})
    eq27 = run.slow_flow_check(pts[:n])
    eq26 = run.polar_check(pts[:n])
    data = {
        "meta": {
            "robochaos": __version__,
            "python": platform.python_version(),
            "sympy": sp.__version__,
            "numpy": np.__version__,
            "tolerance": compare.TOL,
            "seed": compare.SEED,
            "points": [p[0] for p in pts],
            "variant": "paper",
            "isolated": "each printed formula evaluated with every input taken from the derivation",
        },
        "verdicts": [asdict(v) for v in verdicts],
        "verdicts_model": [asdict(v) for v in model_verdicts],
        "slow_flow_eq27": eq27,
        "polar_eq26": eq26,
        "consequences": {"coefficients": coeffs, "stability": stab},
        "consequences_model": {
            "coefficients": consequences.coefficient_table(model_pts, n, "model"),
            "stability": consequences.stability_table(model_pts, n, "model"),
            "omega_recipe": {p[0]: [p[2]["omega1"], p[2]["omega2"]] for p in model_pts[:n]},
            "omega_derived": {p[0]: [p[1]["omega1"], p[1]["omega2"]] for p in model_pts[:n]},
        },
        "kpn_readings": kpn,
        "readings": {  # how each ambiguous printed text is read (the recipe, the printed-recipe maps)
            c: compare.stated_readings(run.PRINTED[c].FORMULAS, v)
            for c, v in (("pd", verdicts), ("model", model_verdicts))
        },
        "method": method_data,
        "second_opinion": opinions["pd"],
        "second_opinion_model": opinions["model"],
    }
    (out / "audit.json").write_text(json.dumps(data, indent=1, default=_json_default) + "\n")
    (out / "audit.md").write_text(markdown(data, verdicts, res_defs, model_verdicts, method_lines))
    return data


def second_opinions(controller: str, point, readings: dict) -> dict:
    """Damping (at Kv = 0.1, Af = 0) and the frequency shift J123, measured at the first Table 1 point;
    the recipe read as the verdicts read it (`readings`)."""
    from robochaos.runtime.model import load_model

    label, d, recipe, _ = point
    params = {k: d[k] for k in load_model(controller).parameter_names}
    light = {**params, "Kv": 0.1, "Af1": 0.0, "Af2": 0.0}
    d_light = derived.evaluate(controller, light)
    recipe_light = compare.printed_recipe(run.PRINTED[controller].FORMULAS, d_light, readings)
    return {
        "damping": second_opinion.damping(light, d_light, recipe_light, controller),
        "frequency": second_opinion.frequency_shift(params, d, recipe, controller),
        "point": label,
    }


def _json_default(o):
    if isinstance(o, complex):
        return [o.real, o.imag]
    if isinstance(o, np.generic):
        return o.item()
    raise TypeError(type(o))


def _cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def main(out) -> int:
    """The whole audit into `out`, its verdicts summarised on stdout (`robochaos audit`, `make audit`)."""
    from .compare import Verdict

    data = build(Path(out))
    print("PD and the equations:\n" + "\n".join(summary_lines([Verdict(**v) for v in data["verdicts"]])))
    print("model-based control:\n" + "\n".join(summary_lines([Verdict(**v) for v in data["verdicts_model"]])))
    print(f"wrote {out}/audit.md and {out}/audit.json", file=sys.stderr)
    return 0


def summary_lines(verdicts) -> list[str]:
    wrong = [v for v in verdicts if v.verdict == "differs"]
    unjudged = [v for v in verdicts if v.verdict == "cannot be compared"]
    reading = [v for v in verdicts if v.verdict == "matches under a stated reading"]
    undefined = [v for v in verdicts if v.verdict == "used but never defined"]
    ok = [v for v in verdicts if v.verdict == "matches"]
    lines = [
        f"- {len(ok)} printed formulas match the derivation, {len(reading)} match under a stated reading, "
        f"{len(wrong)} differ, {len(undefined)} names are used but never defined"
        + (f", {len(unjudged)} cannot be compared." if unjudged else ".")
    ]
    for v in wrong:
        lines.append(
            f"- **{v.name}** ({v.where}) differs: {v.edit}" + (f"; corrected: `{v.corrected}`" if v.corrected else "")
        )
    for v in reading:
        lines.append(f"- {v.name} matches under a reading: {v.reading}")
    if undefined:
        lines.append("- used but never defined: " + ", ".join(f"{v.name} ({v.where})" for v in undefined))
    if unjudged:
        lines.append("- cannot be compared: " + ", ".join(v.name for v in unjudged) + ": " + unjudged[0].note)
    return lines


def _supports(measured, derived_value, printed) -> str:
    """Which side the measurement is nearer to."""
    return "derivation" if abs(measured - derived_value) < abs(measured - complex(printed).real) else "printed recipe"


def _opinion_rows(o) -> list[str]:
    rows = [
        "| coefficient | measured | derived | printed recipe | the measurement supports | what is measured |",
        "|---|---|---|---|---|---|",
    ]
    rows += [
        f"| {r['coefficient']} | {r['measured']:.6g} | {r['derived']:.6g} | {complex(r['printed recipe']).real:.6g} | "
        f"{_supports(r['measured'], r['derived'], r['printed recipe'])} | "
        f"-Re of mode {1 if r['coefficient'] == 'J121' else 2}'s eigenvalue, linearised, Af = 0, Kv = 0.1 |"
        for r in o["damping"]
    ]
    f = o["frequency"]
    rows.append(
        f"| J123 | {f['measured']:.6g} | {f['derived']:.6g} | {complex(f['printed recipe']).real:.6g} | "
        f"{_supports(f['measured'], f['derived'], f['printed recipe'])} | frequency shift of free vibration on "
        f"mode 1, fitted over a1 = {', '.join(map(str, f['amplitudes a1']))} |"
    )
    return rows


def _coefficient_rows(rows, point) -> list[str]:
    """The slow-flow coefficients at one test point, derived against the printed recipe."""
    return ["| point | coefficient | derived | printed recipe | relative difference |", "|---|---|---|---|---|"] + [
        f"| {r['point']} | {r['coefficient']} | {r['derived']:.6g} | {complex(r['printed recipe']).real:.6g} | "
        f"{r['relative difference']:.3g} |"
        for r in rows
        if r["point"] == point
    ]


def _stability_rows(rows) -> list[str]:
    """Fixed points and the Routh-Hurwitz verdict at the smallest, from each set of coefficients."""
    return [
        "| point | coefficients | fixed points | stable | verdict at the smallest | largest real part there |",
        "|---|---|---|---|---|---|",
    ] + [
        f"| {r['point']} | {r['coefficients']} | {r['fixed points']} | {r['stable']} | {r['verdict at the smallest']} "
        f"| {r['largest real part there']:.4g} |"
        for r in rows
    ]


def _model_consequences(c) -> list[str]:
    point = next(iter(c["omega_recipe"]))
    (w1p, w2p), (w1, w2) = c["omega_recipe"][point], c["omega_derived"][point]
    complex_w = abs(complex(w1p).imag) > 1e-12
    return [
        "### What the typos change (computed torque)",
        "",
        f"At {point}, e = -0.9, the printed recipe gives omega1, omega2 = {compare.number_text(w1p)}, {compare.number_text(w2p)} "
        f"(derived {w1:.6g}, {w2:.6g})"
        + (
            ": its discriminant Lq2 is negative, the natural frequencies are "
            "complex and so are the coefficients built on them (real parts below)."
            if complex_w
            else "."
        ),
        "",
        *_coefficient_rows(c["coefficients"], point),
        "",
        *_stability_rows(c["stability"]),
    ]


def _rows(verdicts, res_defs) -> list[str]:
    lines = [
        "| formula | where | printed | derived | verdict | reading or edit | max rel. difference (literal; named) | "
        "at (54, 1, 2): printed, derived |",
        "|---|---|---|---|---|---|---|---|",
    ]
    first = next(iter(verdicts[-1].table1)) if verdicts[-1].table1 else None
    for v in verdicts:
        pv, dv = v.table1.get(first, (None, None)) if first else (None, None)
        extra = "; ".join(
            x
            for x in (
                v.reading,
                v.edit,
                v.corrected and f"corrected {_tex(v.corrected)}",
                v.note,
                v.symbolic and f"symbolic: {v.symbolic}",
            )
            if x
        )
        err = "-" if math.isnan(v.max_rel_error) else f"{v.max_rel_error:.2g}; {v.max_rel_error_best:.2g}"
        lines.append(
            f"| {v.name} | {v.where} | {_cell('$' + v.text + '$') if v.text else '-'} | "
            f"{_cell(_derived_text(v.name, res_defs))} | {v.verdict} | {_cell(extra)} | {err} | "
            f"{compare.number_text(pv)}, {compare.number_text(dv)} |"
        )
    return lines


_FUNCTIONS = {"sqrt", "I", "sin", "cos", "exp", "pi"}


def _tex(text: str) -> str:
    """A corrected formula (sympy text) as LaTeX, every other name a symbol (E1 is not the
    exponential integral here), or as it is where it does not parse."""
    names = {n: sp.Symbol(n) for n in re.findall(r"[A-Za-z_]\w*", text) if n not in _FUNCTIONS}
    try:
        return "$" + latex(sp.parse_expr(text, local_dict=names)) + "$"
    except (sp.SympifyError, SyntaxError, TypeError):
        return f"`{text}`"


VERDICT_ORDER = ("matches", "matches under a stated reading", "differs", "used but never defined", "cannot be compared")


def _counts(verdicts) -> str:
    n = Counter(v.verdict for v in verdicts)
    return ", ".join(f"{n[k]} {k}" for k in VERDICT_ORDER if n[k])


def _flips(rows) -> list[str]:
    """The points where the printed recipe's Routh-Hurwitz verdict at the smallest fixed point is not the derivation's."""
    by = {}
    for r in rows:
        by.setdefault(r["point"], {})[r["coefficients"]] = r["verdict at the smallest"]
    return [
        f"{p.split('= ')[-1]}: {v['derived']} (derived) against {v['printed recipe']} (printed recipe)"
        for p, v in by.items()
        if v.get("derived") != v.get("printed recipe")
    ]


def glance(data, verdicts, model_verdicts) -> list[str]:
    """One screen: the counts, every typo with its correction, the method findings' headlines,
    what the typos change and what the full equations say."""
    lines = ["## At a glance", ""]
    for title, vs in (
        ("PD (eq. 17, 24-27, the appendix; eq. 1, 8, 11, 19, 20)", verdicts),
        ("Computed torque (eq. 28)", model_verdicts),
    ):
        wrong = [v for v in vs if v.verdict == "differs"]
        lines += [
            f"**{title}**: {_counts(vs)}. The ones that differ, with the smallest edit that makes them agree:",
            "",
            "| formula | the edit | corrected |",
            "|---|---|---|",
            *[
                f"| {v.name.removesuffix(' (model)')} | {_cell(v.edit)} | {_cell(_tex(v.corrected)) if v.corrected else '-'} |"
                for v in wrong
            ],
            "",
        ]
    m = data["method"]
    ratio = m["resonance_ratio"][0]["omega1/omega2"]
    left = m["left_out_pd"]
    flips = _flips(data["consequences"]["stability"]) + [
        f"{x} (computed torque)" for x in _flips(data["consequences_model"]["stability"])
    ]
    pd_opinion = data["second_opinion"]
    sides = {_supports(r["measured"], r["derived"], r["printed recipe"]) for r in pd_opinion["damping"]}
    sides.add(
        _supports(
            pd_opinion["frequency"]["measured"],
            pd_opinion["frequency"]["derived"],
            pd_opinion["frequency"]["printed recipe"],
        )
    )
    lines += [
        "**Method** (below): eq. 22's two resonance conditions need omega1/omega2 = 3, the robot has "
        f"{ratio:.5g} at every Kpn; applied one at a time they leave out {len(left)} resonant terms "
        f"(largest {max(r['size'] for r in left):.3g} in D2 A_k at (54, 1, 2)); the detuning is written at eps but "
        "enters at eps^2; Kvn is ordered at eps^2 and at eps^0.",
        "",
        "**What the typos change**: the printed recipe, followed end to end, changes the Routh-Hurwitz verdict at "
        "the smallest fixed point at " + (("; ".join(flips)) if flips else "no Table 1 point") + ".",
        "",
        "**The full equations** (measured damping and amplitude-dependent frequency) side with the "
        + (" and ".join(sorted(sides)))
        + ".",
        "",
    ]
    return lines


def markdown(data, verdicts, res_defs, model_verdicts, method_lines) -> str:
    m = data["meta"]
    lines = [
        "# Audit of the appendix and the printed equations (PD: eq. 17, 24-27; computed torque: eq. 28; eq. 1, 8, 11, 20)",
        "",
        f"Generated by `make audit` (robochaos {m['robochaos']}, sympy {m['sympy']}). The printed formulas are "
        "transcribed as printed in `derive/appendix/pd.py`; the derived side is the multiple-scales engine's "
        "paper variant (docs/mms.md). Each formula is evaluated *isolated*: every input it names (omega, c2k, F, "
        "E_f, R, S, L) is taken from the derivation, so a verdict is about that formula alone. Agreement means a "
        f"relative difference below {m['tolerance']:g} at all {len(m['points'])} points: Table 1 at four test gains "
        f"and {len(m['points']) - 4} seeded random points (seed {m['seed']}) in the physical range. Where a formula "
        "differs, the audit tries the smallest edits (a sign, a reciprocal, a factor 2, and the edits listed with "
        "the formula) and names the one that makes it agree.",
        "",
        *glance(data, verdicts, model_verdicts),
        *method_lines,
        "## What the typos change",
        "",
        "A reader who follows the printed recipe end to end (every input from the printed formulas, each read "
        "literally, or as its verdict reads it where the text is ambiguous: L21, L23) gets these slow-flow "
        "coefficients; the derivation's are beside them.",
        "",
        *_coefficient_rows(data["consequences"]["coefficients"], data["consequences"]["coefficients"][0]["point"]),
        "",
        "The slow flow (eq. 27) with each set of coefficients: fixed points, how many are asymptotically stable, "
        "and the Routh-Hurwitz verdict at the smallest one (the map's criterion, docs/maps.md).",
        "",
        *_stability_rows(data["consequences"]["stability"]),
        "",
        "## A second opinion from the full equations",
        "",
        f"Measured on the compiled full equations (eq. 8) at {data['second_opinion']['point']}, without the "
        "symbolic engine (audit/second_opinion.py).",
        "",
        *_opinion_rows(data["second_opinion"]),
        "",
        "## Eq. 26 and eq. 27",
        "",
        *[
            f"- eq. 26, {r['point']}: {r['verdict']} ({r['reading']}); largest relative difference "
            f"{r['max_rel_error']:.2g}"
            for r in data["polar_eq26"]
        ],
        *[
            f"- eq. 27, {r['point']}: {r['verdict']}; largest relative difference {r['max_rel_error']:.2g} ({r['frame']})"
            for r in data["slow_flow_eq27"]
        ],
        "",
        "## Every formula (PD, and eq. 1, 8, 11, 19, 20)",
        "",
        *summary_lines(verdicts),
        "",
        "<details><summary>The table: printed and derived forms, verdicts, readings, differences</summary>",
        "",
        *_rows(verdicts, res_defs),
        "",
        "</details>",
        "",
        "## Model-based control (terms in eq. 28)",
        "",
        "Transcribed in `derive/appendix/model.py`; the derived side is the engine's computed-torque paper "
        "variant at e in -0.9..-0.1 (e = -0.9 at the Table 1 points; e = 0 has a double natural frequency). "
        "The paper's split of the cross-mode and forcing terms into J13/J15 and J14/J16 parts (eq. 28's Ja) is "
        "applied to the derivation's coefficients (audit/derived.py `paper_split`).",
        "",
        *summary_lines(model_verdicts),
        "",
        *_model_consequences(data["consequences_model"]),
        "",
        f"A second opinion from the full computed-torque equations (eq. 11) at {data['second_opinion_model']['point']}, "
        "e = -0.9:",
        "",
        *_opinion_rows(data["second_opinion_model"]),
        "",
        "<details><summary>The table: printed and derived forms, verdicts, readings, differences</summary>",
        "",
        *_rows(model_verdicts, {}),
        "",
        "</details>",
        "",
    ]
    return "\n".join(lines)
