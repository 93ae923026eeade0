"""The derivation's side of every audited quantity, as numbers at a parameter point.

Everything comes from the multiple-scales engine's paper variant (derive/models/pd_mms.py): the
first-order terms, the named coefficients J, and the appendix's intermediate terms R, S (each
equation row's secular coefficients before the projection), L (the projections) and D (the
weights of the left eigenvector), named by derive/models/appendix_rows.py (the robots' `naming`).
"""

from __future__ import annotations

import re
from functools import lru_cache

import sympy as sp

from robochaos.derive.models import model_based_mms, pd_mms
from robochaos.runtime.model import load_slow_flow

MMS = {"pd": pd_mms, "model": model_based_mms}


@lru_cache(maxsize=4)
def derivation(variant: str = "paper", controller: str = "pd"):
    """(MMSResult, [(symbol, expression)] of every derived quantity in evaluation order)."""
    system, _, res = MMS[controller].slow_flow(variant)
    return res, list(system.derived)


def paper_split(d: dict) -> dict:
    """Computed torque: the cross-mode and forcing terms split as eq. 28 splits them.

    Eq. 28's Ja1, Ja2 mean an A2 coefficient i J13 Ew^2 + J15 Ew in A1' (Ew = i E1 + E2), and Ja3,
    Ja4 a forcing coefficient i J14 Ew^3 + J16 Ew^2; per row, b/Ew^2 = Q13 - i Q15/Ew and
    b/Ew^3 = Q14 - i Q16/Ew. Mode 2's A1 term carries conj(Ew) (it is at e^{-2 i sigma1 T1}):
    b/conj(Ew)^2 = R13 - i R15/conj(Ew). The engine's Q13 + i Q13i is b/Ew^2. Returns the split
    rows, their projections L and the J they give (J13s, J15s, ...: the paper's J13, J15, ...).
    """
    e1, e2 = d["E1"], d["E2"]
    ee = e1**2 + e2**2
    out = {}
    for row in (1, 2):
        for letter, k, j, sign in (("Q", 3, 5, 1), ("Q", 4, 6, 1), ("R", 3, 5, -1)):
            re, im = d.get(f"{letter}{row}{k}", 0.0), d.get(f"{letter}{row}{k}i", 0.0)
            part = -im * ee / e2
            out[f"{letter}{row}{j}"] = part
            out[f"{letter}{row}{k}"] = re + sign * part * e1 / ee
    for mode, letter, idxs in ((1, "Q", (3, 4, 5, 6)), (2, "R", (3, 5))):
        w, c2, d1 = d[f"omega{mode}"], d[f"c2{mode}"], d[f"D{mode}1"]
        for k in idxs:
            out[f"L{mode}{k}"] = d1 * (out[f"{letter}1{k}"] + c2 * out[f"{letter}2{k}"])
            out[f"J{mode}{k}s"] = out[f"L{mode}{k}"] / (w * d[f"L{mode}1"])
    return out


@lru_cache(maxsize=2)
def symbolic_terms(controller: str) -> dict:
    """name -> the derivation's expression of each appendix row term (R, S, Q, L, D), for corrections."""
    res, derived = derivation("paper", controller)
    # the slow flow's constants already hold them (AppendixRows.extra_terms, computed once): what the
    # naming added to the problem's quantities, the engine's, the frame frequencies and the J's
    before = {s for s, _ in (*res.problem.derived, *res.intermediates)}
    rows = [(s, e) for s, e in derived if s not in before and not s.name.startswith(("J", "theta"))]
    return {s.name: sp.factor(sp.expand(e)) for s, e in rows}


def evaluate(controller: str, params: dict) -> dict:
    """Every derived quantity at `params`, by name: the generated slow-flow kernels of the paper
    variant evaluate the derivation's expressions (checked against sympy in tests/test_slowflow_kernels.py);
    for computed torque with eq. 28's split (paper_split) applied."""
    model = load_slow_flow(controller, "paper")
    values = dict(zip(model.manifest["constants"], model.constants({k: params[k] for k in model.parameter_names})))
    out = {**params, **{k: float(v) for k, v in values.items()}}
    if controller == "model":  # eq. 28's names need the paper's split of the cross and forcing terms
        out.update(paper_split(out))
    return out


_PART = {
    "1": "the D2 A_k coefficient / (i omega_k)",
    "21": "Im of the A_k coefficient",
    "22": "Re of the A_k coefficient",
    "23": "Re of the |A1|^2 A_k coefficient",
    "24": "Re of the |A2|^2 A_k coefficient",
    "3": "the cross-mode coefficient / (i E1 + E2)^2 (mode 1) or (-i E1 + E2)^2 (mode 2)",
    "4": "the forcing coefficient / (i E1 + E2)^3",
    "5": "the cross-mode coefficient's second part, as eq. 28 splits it: b / Ew^2 = (row)3 - i (row)5 / Ew, "
    "Ew = i E1 + E2 (mode 2: its conjugate)",
    "6": "the forcing coefficient's second part, as eq. 28 splits it: b / Ew^3 = (row)4 - i (row)6 / Ew",
}
# The appendix's letters for the row terms of mode 1 and mode 2: R and S under PD control, Q and R
# under computed torque (derive/appendix/model.py).
ROW_LETTERS = {"pd": ("R", "S"), "model": ("Q", "R")}


def derived_form(name: str, controller: str = "pd") -> str:
    """What the derivation's counterpart of a printed intermediate name is, in words."""
    first, second = ROW_LETTERS[controller]
    m = re.fullmatch(rf"([{first}{second}])([12])(\d+)", name)
    if m:
        mode = 1 if m.group(1) == first else 2
        return f"row {m.group(2)} of mode {mode}'s secular terms at order eps^3: {_PART.get(m.group(3), m.group(3))}"
    m = re.fullmatch(r"L([12])(\d+)", name)
    if m:
        k, letter = m.group(1), first if m.group(1) == "1" else second
        return f"D{k}1 ({letter}1{m.group(2)} + c2{k} {letter}2{m.group(2)}): the left-eigenvector projection"
    return ""
