"""Printed against derived, formula by formula, with one verdict each.

Each printed formula is evaluated "isolated": every input it names is taken from the derivation
(omega, c2k, F, E_f and the R, S, L terms alike), so a verdict is about that formula alone and a
typo upstream does not spread. The printed recipe end to end (every input from the printed
formulas) is evaluated too: that is what a reader following the appendix would compute.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import mpmath
import numpy as np
import sympy as sp

from ..base.seeds import SEED

TOL = 1e-8  # relative agreement that counts as equal (the evaluation is to ~1e-15)
N_RANDOM = 12
TABLE1_GAINS = ((54.0, 1.0, 2.0), (54.0, 4.0, 2.0), (46.0, 1.0, 2.0), (20.0, 5.0, 1.0))
AUTO_EDITS = {
    "a sign": lambda e: -e,
    "a reciprocal": lambda e: 1 / e,
    "a missing factor 2": lambda e: 2 * e,
    "a spurious factor 2": lambda e: e / 2,
}


@dataclass
class Verdict:
    name: str
    where: str
    text: str
    verdict: str  # matches / matches under a stated reading / differs / used but never defined / cannot be compared
    reading: str = ""
    edit: str = ""
    corrected: str = ""
    max_rel_error: float = math.nan  # of the literal reading, isolated
    max_rel_error_best: float = math.nan  # of the reading or edit the verdict names
    table1: dict = field(default_factory=dict)  # point -> (printed, derived)
    symbolic: str = ""
    note: str = ""
    compare: str = ""


def points(
    defaults: dict, controller: str = "pd", seed: int = SEED, n_random: int = N_RANDOM
) -> list[tuple[str, dict]]:
    """Table 1 at the paper's test gains, and seeded random points in the physical range (and e in
    -0.9..-0.1 for computed torque, away from the double frequency at e = 0)."""
    out = [
        (f"Table 1, (Kp, Kv, Omega) = ({kp:g}, {kv:g}, {om:g})", {**defaults, "Kp": kp, "Kv": kv, "Omega": om})
        for kp, kv, om in TABLE1_GAINS
    ]
    rng = np.random.default_rng(seed)
    physical = ("m1", "m2", "l1", "r1", "r2", "I1", "I2")
    for i in range(n_random):
        p = {k: defaults[k] * rng.uniform(0.5, 2.0) for k in physical}
        p.update(
            Kp=rng.uniform(5, 100),
            Kv=rng.uniform(0.1, 20),
            Omega=rng.uniform(0.2, 8),
            Af1=rng.uniform(0.2, 1.6),
            Af2=rng.uniform(0.2, 1.6),
        )
        if controller == "model":
            p["e"] = rng.uniform(-0.9, -0.1)
        out.append((f"random {i + 1}", p))
    return out


@functools.cache
def _compiled(expr):
    """expr as an mpmath function of its free symbols (by name): compiled once, evaluated at every point."""
    symbols = sorted(expr.free_symbols, key=lambda s: s.name)
    return tuple(s.name for s in symbols), sp.lambdify(symbols, expr, "mpmath")


def _value(expr, env: dict) -> complex:
    """expr at env (name -> number), evaluated with 30 digits so that cancellation inside a formula
    costs nothing at double precision."""
    names, fn = _compiled(expr)
    with mpmath.workdps(30):
        return complex(fn(*(env[n] for n in names)))


def number_text(v) -> str:
    """A number for a table: 6 significant digits, the imaginary part only where there is one."""
    if v is None:
        return "-"
    v = complex(v)
    if abs(v.imag) > 1e-12 * max(1.0, abs(v)):
        return f"{v.real:.6g}{v.imag:+.6g}i"
    return f"{v.real:.6g}"


def _rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


def printed_recipe(formulas, derived: dict, readings: dict | None = None) -> dict:
    """Every printed quantity from the printed formulas alone, base parameters from `derived`: the
    literal reading of each, or the one `readings` names (name -> reading label: the reading a
    verdict found the text to mean, so the recipe and the verdict table read it alike)."""
    readings = readings or {}
    expr = {f.name: f.readings[readings[f.name]] if f.name in readings else f.literal for f in formulas}
    pending = {f.name: f for f in formulas}
    env = {k: v for k, v in derived.items() if k not in pending}
    while pending:
        ready = [f for f in pending.values() if all(s.name in env for s in expr[f.name].free_symbols)]
        if not ready:
            raise ValueError(f"printed formulas depend on unknown terms: {sorted(pending)}")
        for f in ready:
            env[f.name] = _value(expr[f.name], env)
            del pending[f.name]
    return {k: env[k] for k in (f.name for f in formulas)}


def stated_readings(formulas, verdicts) -> dict:
    """name -> reading label, for each formula whose verdict is a match under one of its readings
    (an ambiguous text, not a typo: L21 "S1j in the first term")."""
    by_name = {f.name: f for f in formulas}
    out = {}
    for v in verdicts:
        label = v.reading.split("; ")[0]
        if v.verdict == "matches under a stated reading" and v.name in by_name and label in by_name[v.name].readings:
            out[v.name] = label
    return out


def target(f, derived):
    """The derivation's counterpart of printed formula f (its `compare` expression, or the same name)."""
    if f.compare:
        expr = sp.sympify(f.compare, locals={n: sp.Symbol(n, real=True) for n in derived})
        return _value(expr, derived)
    return complex(derived[f.name])


def sign_flips(expr) -> list[tuple[str, sp.Expr]]:
    """Every formula one printed sign away from expr: each term of each sum in it negated, with
    the edit in words (a sign misprinted inside the formula, where AUTO_EDITS negates the whole)."""
    out, seen = [], set()
    for node in sp.preorder_traversal(expr):
        if isinstance(node, sp.Add):
            for term in node.args:
                flipped = expr.xreplace({node: node - 2 * term})
                if flipped not in seen and flipped != -expr:
                    seen.add(flipped)
                    out.append((f"the sign of the term {sp.sstr(term)}", flipped))
    return out


def judge(f, per_point: list[tuple[str, dict, dict]], symbolic: str = "") -> Verdict:
    """The verdict on one printed formula at every point: (label, derived values, isolated inputs)."""
    targets = [target(f, d) for _, d, _ in per_point]
    candidates = [(label, expr, "") for label, expr in f.readings.items()]
    candidates += [(next(iter(f.readings)), expr, label) for label, expr in f.edits.items()]
    candidates += [(next(iter(f.readings)), fn(f.literal), label) for label, fn in AUTO_EDITS.items()]

    def worst(candidates):
        return [
            (max(_rel(_value(expr, env), t) for (_, _, env), t in zip(per_point, targets)), label, expr, edit)
            for label, expr, edit in candidates
        ]

    errors = worst(candidates)
    if not any(e[0] < TOL for e in errors):  # a sign inside the formula, searched only where nothing else fits
        errors += worst([(next(iter(f.readings)), expr, label) for label, expr in sign_flips(f.literal)])
    literal_err = errors[0][0]
    v = Verdict(
        f.name, f.where, f.text, "", max_rel_error=literal_err, note=f.note, compare=f.compare, symbolic=symbolic
    )
    for (point, _, env), t in zip(per_point[: len(TABLE1_GAINS)], targets):
        v.table1[point] = (_value(f.literal, env), t)
    matching = [e for e in errors if e[0] < TOL]
    if all(abs(t) < 1e-300 for t in targets) and not matching:
        v.verdict, v.edit, v.max_rel_error_best = (
            "differs",
            "the derivation has no such term (zero at every point)",
            math.inf,
        )
        return v
    if not matching:
        v.verdict = "differs"
        v.edit = "no single edit found"
        v.max_rel_error_best = min(e[0] for e in errors)
        return v
    err, label, expr, edit = matching[0]
    v.max_rel_error_best = err
    if not edit:
        literal = label == next(iter(f.readings))
        plain = literal and len(f.readings) == 1 and not f.compare  # an ambiguous text is a reading
        v.verdict = "matches" if plain else "matches under a stated reading"
        v.reading = label if len(f.readings) > 1 or not literal else ""
        if f.compare:
            v.reading = (v.reading + "; " if v.reading else "") + f"compared with {f.compare}"
        return v
    v.verdict, v.edit, v.corrected = "differs", edit, sp.sstr(expr)
    return v
