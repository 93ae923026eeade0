"""What the printed recipe changes: the slow-flow coefficients at the paper's test gains computed
both ways, and the fixed points and Routh-Hurwitz verdicts of the slow flow built from each."""

from __future__ import annotations

import numpy as np

from robochaos.runtime.model import load_slow_flow
from robochaos.runtime.stability import fixed_points_of

DIRECT = ("J121", "J122", "J123", "J124", "J221", "J222", "J223", "J224")
# the paper's J13, J14, J23 (eq. 27) as the derivation's complex pairs (eq. 24-25)
PAIRS = {"J13": (("J131", "J132"), 2, 1), "J14": (("J14r", "J14"), 3, 1), "J23": (("J231", "J232"), 2, -1)}


def to_pairs(values: dict, E1: float, E2: float) -> dict:
    """The paper's J13, J14, J23 as the derivation's (-Re, Im) pairs: c = i J (i s E1 + E2)^p."""
    out = {}
    for name, ((re, im), power, s) in PAIRS.items():
        c = 1j * values[name] * (1j * s * E1 + E2) ** power
        out[re], out[im] = -c.real, c.imag
    return out


# eq. 28's Ja are the engine's pairs for computed torque (docs/audit.md)
JA = {"Ja1": "J131", "Ja2": "J132", "Ja3": "J14r", "Ja4": "J14", "Ja5": "J231", "Ja6": "J232"}


def _printed_names(controller):
    return (*DIRECT, *(PAIRS if controller == "pd" else JA))


def _derived_value(controller, name, d):
    if name in DIRECT:
        return d[name]
    return paper_value(name, d) if controller == "pd" else d[JA[name]]


def printed_constants(controller, d, recipe) -> dict:
    """The slow flow's coefficient constants as the printed recipe gives them, by the engine's names."""
    out = {k: complex(recipe[k]).real for k in DIRECT}
    if controller == "pd":
        out.update(to_pairs({k: complex(recipe[k]).real for k in PAIRS}, d["E1"], d["E2"]))
    else:
        out.update({engine: complex(recipe[ja]).real for ja, engine in JA.items()})
    return out


def coefficient_table(pts, n_gains: int, controller: str = "pd") -> list[dict]:
    """Per test point and coefficient: the derivation, the printed recipe and their relative difference."""
    rows = []
    for label, d, recipe, _ in pts[:n_gains]:
        for name in _printed_names(controller):
            dv = _derived_value(controller, name, d)
            pv = complex(recipe[name]).real
            rows.append(
                {
                    "point": label,
                    "coefficient": name,
                    "derived": dv,
                    "printed recipe": pv,
                    "relative difference": abs(pv - dv) / max(abs(dv), 1e-300),
                }
            )
    return rows


def paper_value(name, d):
    """The paper's J13, J14 or J23 (eq. 27) from the derivation's complex pair."""
    (re, im), power, s = PAIRS[name]
    c = complex(-d[re], d[im])
    return (c / (1j * (1j * s * d["E1"] + d["E2"]) ** power)).real


def stability_table(pts, n_gains: int, controller: str = "pd") -> list[dict]:
    """Fixed points and the verdict at the smallest one, from the derived and the printed coefficients."""
    sf = load_slow_flow(controller, "paper")
    names = sf.manifest["constants"]
    rows = []
    for label, d, recipe, _ in pts[:n_gains]:
        c = sf.constants({k: d[k] for k in sf.parameter_names})
        printed = {**dict(zip(names, c)), **printed_constants(controller, d, recipe)}
        c_printed = np.array([printed[n] for n in names])
        for source, vec in (("derived", c), ("printed recipe", c_printed)):
            fps = fixed_points_of(sf, vec)
            rows.append(
                {
                    "point": label,
                    "coefficients": source,
                    "fixed points": len(fps),
                    "stable": sum(f.routh_hurwitz.verdict == "asymptotically stable" for f in fps),
                    "verdict at the smallest": fps[0].routh_hurwitz.verdict if fps else "no fixed point",
                    "largest real part there": max(e.real for e in fps[0].eigenvalues) if fps else float("nan"),
                }
            )
    return rows
