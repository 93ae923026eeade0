"""The audit's method findings: where the paper's method, rather than its printing, departs from a
consistent multiple-scales derivation, each with its evidence (docs/mms.md has the derivations)."""

from __future__ import annotations

import robochaos
from robochaos.derive.mms.harmonic import by_monomial

from . import compare, derived

KP_VALUES = (2.0, 10.0, 54.0, 100.0)  # across Fig. 2's Kp range, at Kv = 1, Omega = 2


def resonance_ratio(kp_values=KP_VALUES) -> list[dict]:
    """Eq. 22's two conditions, 3 Omega = omega1 + 3 eps sigma1 and Omega = (omega1 - omega2)/2 +
    eps sigma1 with one sigma1, together require omega1 = 3 omega2 (ratio 3 exactly); per Kpn, the
    ratio the robot has and the detuning each condition asks for (in tau, Omega = 1)."""
    rows = []
    for kp in kp_values:
        c = robochaos.coefficients("pd", {"Kp": kp, "Kv": 1.0, "Omega": 2.0}, variant="paper")
        w1, w2 = c["omega1"], c["omega2"]
        rows.append(
            {
                "Kp": kp,
                "Kpn": c["Kpn"],
                "omega1": w1,
                "omega2": w2,
                "omega1/omega2": w1 / w2,
                "sigma1 from 3 Omega = omega1": (3 - w1) / 3,
                "sigma1 from 2 Omega = omega1 - omega2": 1 - (w1 - w2) / 2,
            }
        )
    return rows


def left_out_terms(d: dict, controller: str = "pd") -> list[dict]:
    """The terms resonant only under the combined conditions, which the paper's slow flow leaves out
    (derivation.md lists them): per mode, harmonic and monomial, the size of its coefficient in
    D2 A_k at the point `d` (derived values by name), beside the largest kept coefficient of that mode."""
    res = derived.derivation("paper", controller)[0]
    rec = res.records[-1]  # order 3, where solvability is imposed
    gens = [res.symbols.to_engine(g) for g in (*res.amplitudes, *res.conjugates)]
    names = [g.name for g in (*res.amplitudes, *res.conjugates)]
    rows = []
    for k, terms in rec.left_out.items():
        for nu, term in sorted(terms.items()):
            for mono, coeff in sorted(by_monomial(term, gens).items()):
                value = compare._value(res.symbols.to_sympy(coeff), d)
                rows.append(
                    {
                        "mode": k + 1,
                        "harmonic": _harmonic(nu, len(res.amplitudes)),
                        "nu": list(nu),  # multiples of (omega1, omega2, Omega)
                        "monomial": " ".join(f"{n}^{e}" if e > 1 else n for n, e in zip(names, mono) if e) or "1",
                        "coefficient": value,
                        "size": abs(value),
                    }
                )
    return rows


def kept_sizes(d: dict) -> dict:
    """The largest |J| of each mode's kept terms (the paper's eq. 24-25) at d, for scale."""
    out = {}
    for k in (1, 2):
        vals = [abs(v) for n, v in d.items() if n.startswith(f"J{k}") and isinstance(v, (int, float))]
        out[k] = max(vals) if vals else float("nan")
    return out


def _harmonic(nu, n: int) -> str:
    names = [f"omega{k + 1}" for k in range(n)] + ["Omega"]
    parts = [("" if c == 1 else "-" if c == -1 else f"{c} ") + name for c, name in zip(nu, names) if c]
    return " + ".join(parts).replace("+ -", "- ")


def kvn_orders(points: dict) -> list[dict]:
    """Kvn is ordered at eps^2 in the damping and kept at eps^0 in the forcing factor i E1 + E2 (E2 =
    Kvn/2): how large E2 is against E1 at each point (label -> derived values)."""
    return [
        {"point": label, "E1": d["E1"], "E2": d["E2"], "|E2/E1|": abs(d["E2"] / d["E1"])} for label, d in points.items()
    ]


def lines(d_table1: dict, points: dict) -> tuple[list[str], dict]:
    """The report's section and its data (audit.json "method")."""
    ratio = resonance_ratio()
    left = left_out_terms(d_table1)
    kept = kept_sizes(d_table1)
    kvn = kvn_orders(points)
    data = {"resonance_ratio": ratio, "left_out_pd": left, "kept_largest_pd": kept, "kvn": kvn}
    text = [
        "## Method findings",
        "",
        "Where the paper's method, not its printing, departs from a consistent multiple-scales derivation "
        "(docs/mms.md). Numbers from the derivation and the generated kernels; the data in `audit.json` "
        '("method").',
        "",
        "**1. Eq. 22's two resonance conditions need omega1/omega2 = 3.** With one shared sigma1, "
        "3 Omega = omega1 + 3 eps sigma1 and Omega = (omega1 - omega2)/2 + eps sigma1 give omega2 = Omega - eps "
        "sigma1 and omega1 = 3 omega2 exactly. For Table 1 the ratio is fixed by the inertia alone (K0 = Kpn I: "
        "both frequencies scale as sqrt(Kpn)) and is not 3, so the two conditions ask for different detunings "
        "(tau units, Omega = 1; PD, Kv = 1, Omega = 2):",
        "",
        "| Kp | Kpn | omega1 | omega2 | omega1/omega2 | sigma1 from 3 Omega = omega1 | from 2 Omega = omega1 - omega2 |",
        "|---|---|---|---|---|---|---|",
        *[
            f"| {r['Kp']:g} | {r['Kpn']:.4g} | {r['omega1']:.5g} | {r['omega2']:.5g} | {r['omega1/omega2']:.6g} | "
            f"{r['sigma1 from 3 Omega = omega1']:.4g} | {r['sigma1 from 2 Omega = omega1 - omega2']:.4g} |"
            for r in ratio
        ],
        "",
        "The second condition also makes mode 2 resonant with the forcing itself (omega2 = Omega - eps sigma1, a "
        "primary resonance under forcing ordered at eps, where the first-order response F, E_f is singular: "
        "the engine's warning in derivation.md).",
        "",
        "**2. Resonant terms the paper's slow flow leaves out.** Taken together, the conditions make more "
        "harmonics resonant than either alone (the 3:1 internal resonance omega1 = 3 omega2, and mode 2's primary "
        "resonance); the paper applies them one at a time (not combined), so these stay in the particular "
        "solution with near-zero divisors instead of entering eq. 24-25. Each term's coefficient in D2 A_k at "
        f"Table 1 (54, 1, 2), PD; for scale, the largest kept coefficient is {kept[1]:.3g} (mode 1) and "
        f"{kept[2]:.3g} (mode 2):",
        "",
        "| mode | harmonic | monomial | coefficient | size |",
        "|---|---|---|---|---|",
        *[
            f"| {r['mode']} | {r['harmonic']} | {r['monomial']} | {compare.number_text(r['coefficient'])} | {r['size']:.3g} |"
            for r in left
        ],
        "",
        "**3. The detuning's order.** Eq. 22 puts the detuning at eps, but the first secular terms, where the "
        "solvability condition is imposed, arise at eps^3 (eq. 21), eps^2 beyond q0: at eps the detuning would "
        "have to balance something in the order-eps^2 condition, which has nothing (eq. 19-20, D1 A_k = 0; the "
        "eq. 20 row). The paper's eq. 24-25 in effect use eps^2, as the engine does (`Resonance.order` = 2); "
        "reconstituted at eps = 1 the numbers are the same.",
        "",
        "**4. Kvn is ordered in two places**: at eps^2 in the damping term (eq. 15) and at eps^0 inside the "
        "forcing factor i E1 + E2 (E2 = Kvn/2), which is not an ordering but two. How large the term kept at "
        "eps^0 is:",
        "",
        "| point | E1 | E2 | E2/E1 (size) |",
        "|---|---|---|---|",
        *[f"| {r['point']} | {r['E1']:.5g} | {r['E2']:.5g} | {r['|E2/E1|']:.3g} |" for r in kvn],
        "",
        "The consistent variant orders Kvn at eps^2 everywhere and drops the second condition (docs/mms.md); "
        "where the expansion holds, its first-order response is within 2 % of the full orbit while the paper's "
        "is 30 % off (report.md, 'Where the multiple-scales approximation holds').",
        "",
    ]
    return text, data
