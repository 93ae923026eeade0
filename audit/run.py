"""Collect the verdicts: every printed formula (PD, computed torque, eq. 8, 11, 20, 27) at every audit
point, isolated and as a recipe."""

from __future__ import annotations

import re

import symengine as se
import sympy as sp

from robochaos.derive.appendix import model as printed_model
from robochaos.derive.appendix import pd as printed_pd
from robochaos.derive.appendix.printed import sym
from robochaos.runtime.model import load_model

from . import compare, derived

PRINTED = {"pd": printed_pd, "model": printed_model}
MODEL_E = -0.9  # computed torque is audited at the paper's Fig. 4c mismatch (e = 0: a double frequency)


def audit_points(controller: str = "pd"):
    """(label, derived values, printed-recipe values, isolated environment) per audit point; the
    recipe reads each formula literally (`with_stated_readings` rereads it as the verdicts do)."""
    printed = PRINTED[controller]
    full = load_model(controller)
    defaults = dict(zip(full.parameter_names, full.parameter_vector({"e": MODEL_E} if controller == "model" else {})))
    # inputs printed with another normalisation than the derivation's (the Lq of omega) come from the printed side
    used = {s.name for f in printed.FORMULAS for e in f.readings.values() for s in e.free_symbols}
    renormalised = [f for f in printed.FORMULAS if f.compare and f.name in used]
    out = []
    for label, params in compare.points(defaults, controller):
        d = derived.evaluate(controller, params)
        recipe = compare.printed_recipe(printed.FORMULAS, d)
        isolated = {
            **d,
            **{f.name: compare.target(f, d) for f in renormalised},
        }  # the derivation's, in the paper's normalisation
        out.append((label, d, recipe, isolated))
    return out


def symbolic_first_order(controller: str = "pd") -> dict:
    """name -> 'equal' / 'not equal' / 'not decided' for the first-order terms, in the base symbols."""
    res, _ = derived.derivation("paper", controller)
    defs = dict(res.intermediates)
    by_name = {s.name: s for s in defs}
    out = {}
    for f in PRINTED[controller].FIRST_ORDER:
        if f.name not in by_name and not f.compare:
            continue
        names = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", f.compare or f.name)) - {"I"}
        target = sp.sympify(f.compare or f.name, locals={n: sym(n) for n in names})
        target = target.xreplace({sp.Symbol(n, real=True): s for n, s in by_name.items()})
        for _ in range(4):
            target = target.xreplace(defs)
        expr = f.literal.xreplace({sp.Symbol(n, real=True): s for n, s in by_name.items()})
        for _ in range(4):
            expr = expr.xreplace(defs)
        diff = sp.expand(expr - target)
        radicals = any(not a.exp.is_Integer for a in diff.atoms(sp.Pow))
        if diff != 0 and not radicals:
            diff = sp.cancel(sp.together(diff))  # a rational function: zero iff identically equal
            out[f.name] = "equal" if diff == 0 else "not equal"
        else:
            out[f.name] = "equal" if diff == 0 else "not decided (radicals)"
    return out


def with_stated_readings(pts, verdicts, controller: str = "pd"):
    """The audit points with their recipe recomputed under the readings the verdicts state."""
    formulas = PRINTED[controller].FORMULAS
    readings = compare.stated_readings(formulas, verdicts)
    return [(label, d, compare.printed_recipe(formulas, d, readings), iso) for label, d, _, iso in pts]


def verdicts(pts=None, controller: str = "pd") -> list:
    printed = PRINTED[controller]
    pts = pts or audit_points(controller)
    per_point = [(label, d, iso) for label, d, _, iso in pts]
    symbolic = symbolic_first_order(controller)
    out = [compare.judge(f, per_point, symbolic.get(f.name, "")) for f in printed.FORMULAS]
    for name, where in printed.UNDEFINED.items():
        out.append(
            compare.Verdict(
                name,
                where,
                "",
                "used but never defined",
                table1={label: (None, d.get(name)) for label, d, _, _ in pts[: len(compare.TABLE1_GAINS)]},
                note="the derivation defines it: " + _meaning(name),
            )
        )
    corrected = derived.symbolic_terms(controller)
    for v in out:
        if v.verdict == "differs" and not v.corrected and v.name in corrected:
            v.corrected = sp.sstr(corrected[v.name])
    if controller == "model":
        for v in out:
            if v.name in ("R15", "R25") and v.verdict == "differs":
                v.note = (
                    "perhaps a sign convention of J25 rather than a typo: eq. 28's z', w' print mode 2's cross "
                    "term with mode 1's factors, which cannot hold as printed (the A1 term is at "
                    "exp(-2 i sigma1 T1), its factors are the conjugates); R13 matches in that conjugate form"
                )
            v.name = f"{v.name} (model)"
    return out


def _meaning(name):
    return {
        "J131": "-Re of the A2 exp(2 i sigma1 T1) coefficient in A1'",
        "J132": "its Im",
        "J231": "-Re of the A1 exp(-2 i sigma1 T1) coefficient in A2'",
        "J232": "its Im",
        "J151": "eq. 26's forcing terms: the appendix's J14 (i E1 + E2)^3 in polar form",
        "J152": "as J151",
        "Q23": "row 2 of the A2 term's J13 part (L13 needs it)",
        "R23": "row 2 of the A1 term's J23 part (L23 needs it)",
    }[name]


def slow_flow_check(pts) -> list[dict]:
    """Eq. 27 as printed, with the derivation's coefficients, against the derived slow flow's rhs in the
    paper's frame x + i y = a1 e^{i delta} (the conjugate of the engine's x1 + i y1, docs/mms.md)."""
    import numpy as np

    from robochaos.runtime.model import load_slow_flow

    from . import consequences

    sf = load_slow_flow("pd", "paper")
    xs = (printed_pd.x, printed_pd.y, printed_pd.z, printed_pd.w)
    flip = np.array([1.0, -1.0, 1.0, -1.0])
    rng = np.random.default_rng(compare.SEED)
    out = []
    for label, d, _, _ in pts:
        vals = {**d, **{k: consequences.paper_value(k, d) for k in consequences.PAIRS}}
        f = sp.lambdify(
            xs, [e.xreplace({s: vals[s.name] for s in e.free_symbols - set(xs)}) for e in printed_pd.SLOW_FLOW]
        )
        c = sf.constants({k: d[k] for k in sf.parameter_names})
        err = 0.0
        for _ in range(20):
            s = rng.normal(size=4) * 3
            ours = sf.kernels.rhs(0.0, s * flip, c) * flip
            err = max(err, float(np.abs(np.array(f(*s)) - ours).max() / np.abs(ours).max()))
        out.append(
            {
                "point": label,
                "max_rel_error": err,
                "frame": "x = x1, y = -y1, z = x2, w = -y2",
                "verdict": "matches under a stated reading" if err < compare.TOL else "differs",
            }
        )
    return out


def equation_verdicts() -> list:
    """Eq. 8 and 11 against the models built from the physics; eq. 19-20 (D1 A_k = 0) against the engine."""
    from robochaos.derive.appendix import equations as eqs
    from robochaos.derive.models import model_based
    from robochaos.derive.models import robot2r as r

    out = []
    groups = dict(r.nondimensional_groups())
    ours1 = ((r.robot_inertia() * eqs.ddq + r.robot_coriolis()).xreplace(groups) * (r.m2 * r.r2**2 + r.I2)).expand()
    diff1 = sp.simplify(ours1 - eqs.eq1_lhs())
    dropped = diff1[1] == 0 and sp.simplify(diff1[0] - r.I2 * eqs.ddq[0]) == 0
    out.append(
        compare.Verdict(
            "eq. 1",
            "eq. 1",
            eqs.EQ1_TEXT,
            "matches" if diff1 == sp.zeros(2, 1) else "differs",
            edit="a dropped I2 in the (1, 1) inertia entry (eq. 8 has it)" if dropped else "",
            symbolic="the only difference" if dropped else "",
            note="the equations of motion from the physics, times m2 r2^2 + I2",
        )
    )
    diff8 = sp.simplify(r.robot_inertia() * eqs.ddq + r.robot_coriolis() - eqs.eq8_lhs())
    out.append(
        compare.Verdict(
            "eq. 8",
            "eq. 8",
            eqs.EQ8_TEXT,
            "matches" if diff8 == sp.zeros(2, 1) else "differs",
            symbolic="equal" if diff8 == sp.zeros(2, 1) else "not equal",
            note="inertia and Coriolis terms of the PD equations",
        )
    )
    diff11 = sp.simplify(model_based.torque() - eqs.eq11_torque())
    typo = model_based.alpha2 * (sp.sin(eqs.th2) - eqs.th2) * eqs.d1**2
    only_typo = diff11[0] == 0 and sp.simplify(diff11[1] - typo) == 0
    out.append(
        compare.Verdict(
            "eq. 11",
            "eq. 11",
            eqs.EQ11_TEXT,
            "differs" if diff11 != sp.zeros(2, 1) else "matches",
            edit="a dropped sin: alpha2 theta2 theta1'^2 for alpha2 sin(theta2) theta1'^2" if only_typo else "",
            symbolic="the only difference" if only_typo else "",
            note="the estimated centripetal torque of row 2",
        )
    )
    out.append(eq19_verdict(derived.derivation("paper", "pd")[0]))
    for name, controller in (("PD", "pd"), ("model-based", "model")):
        res = derived.derivation("paper", controller)[0]
        zero = all(se.expand(res.records[0].solution[k]) == 0 for k in range(2))  # order 2: D1 A_k
        out.append(
            compare.Verdict(
                f"eq. 20 ({name})",
                "eq. 19-20",
                r"\partial A_1/\partial T_1 = 0, \partial A_2/\partial T_1 = 0",
                "matches" if zero else "differs",
                edit="" if zero else "D1 A_k is not zero under this ordering",
                note="the engine's order-2 solvability conditions, paper variant",
            )
        )
    return out


KPN_TEXT = (
    r"K_{pn} = K_p/\Omega^2(m_2r_2^2 + I_2) \text{ (eq. 9)}; \quad K_{pn} = K_p/\Omega^2 \text{ (eq. 11, appendix)}"
)


def kpn_verdict(readings: dict) -> compare.Verdict:
    """Kpn (and Kvn) are defined two ways; which one each controller's model uses, and what the full
    PD equations say at the paper's chaotic point under each (second_opinion.kpn_readings)."""
    a, b = readings["eq. 9"], readings["eq. 11, appendix"]
    kp, kv = readings["point"]
    alt = b["gains in eq. 9's terms"]
    return compare.Verdict(
        "Kpn, Kvn",
        "eq. 9; eq. 11, appendix",
        KPN_TEXT,
        "matches under a stated reading",
        reading="eq. 9's for PD, whose gains are torques (the PD model and maps use it), eq. 11's for computed "
        "torque, whose gains are acceleration commands (the estimated inertia is in alpha_k)",
        note=f"read with Kp/Omega^2, PD's (Kp, Kv) would be eq. 9's at {readings['m2 r2^2 + I2']:.5g} times the "
        f"gains: the paper's chaotic ({kp:g}, {kv:g}) at Omega = {readings['Omega']:g} (Fig. 3a) would be "
        f"({alt[0]:.4g}, {alt[1]:.4g}) in the maps' terms, outside Fig. 2's Kp range; the full equations give "
        f"lambda1 = {a['lambda1']:.3g} +- {a['stderr']:.2g} there with eq. 9's (chaotic, as the paper reports) and "
        f"{b['lambda1']:.3g} +- {b['stderr']:.2g} with the other (not chaotic)",
    )


def eq19_verdict(res) -> compare.Verdict:
    """Eq. 19 against the engine's order-2 secular terms. The derived ones: at e^{i omega_k T0}, mode k
    alone, i omega_k (M0 phi_k)_i D1 A_k up to a factor -2 (with phi_k = (1, c2k)); the printed rows
    mix A1 and A2 through M0 with no i omega_k, which is the derived form read with A_k as the joints'
    amplitudes (theta_k0 = A_k e^{i omega_k T0}) and the factor i omega_k of D0 dropped. Both
    matrices are non-singular, so eq. 20 (D1 A_k = 0) follows from either."""
    from robochaos.derive.appendix import equations as eqs

    rec = res.records[0]  # order 2
    n = len(res.amplitudes)
    secular = [[sp.expand(res.symbols.to_sympy(rec.secular[k][i])) for i in range(n)] for k in range(n)]
    byname = {s.name: s for row in secular for e in row for s in e.free_symbols}
    derived_m = sp.Matrix(n, n, lambda i, k: secular[k][i].coeff(byname[f"D1A{k + 1}"]))
    printed = eqs.eq19_matrix()
    M0 = res.linear["M0"]
    modes = [sp.Matrix([1, byname[f"c2{k + 1}"]]) for k in range(n)]
    factored = all(  # each mode's secular terms are 2 i omega_k M0 phi_k D1 A_k
        sp.simplify(derived_m[:, k] - 2 * sp.I * byname[f"omega{k + 1}"] * M0 * modes[k]) == sp.zeros(n, 1)
        for k in range(n)
    )

    def same_equations(a, b) -> bool:  # row by row proportional: each row is an equation "= 0"
        return all(sp.simplify(a[i, 0] * b[i, k] - a[i, k] * b[i, 0]) == 0 for i in range(n) for k in range(n))

    literal = same_equations(derived_m, printed)
    as_read = same_equations(2 * M0, printed)  # phi_k -> e_k: 2 i omega_k M0[i, k]; then i omega_k dropped
    return compare.Verdict(
        "eq. 19",
        "eq. 19",
        eqs.EQ19_TEXT,
        "matches" if literal else "differs",
        edit=""
        if literal
        else (
            "A1 and A2 mixed through M0 with no i omega_k: the derived secular terms read with A_k as the joints' "
            "amplitudes (theta_k0 = A_k e^{i omega_k T0}, not the modes (1, c2k) A_k) and the factor i omega_k of "
            "D0 dropped" + ("" if as_read else " (that reading does not reproduce it either)")
        ),
        symbolic="derived: at e^{i omega_k T0}, 2 i omega_k M0 (1, c2k)^T D1A_k, each mode alone"
        + ("" if factored else " (not exactly: see the derivation document)"),
        note="the engine's order-2 secular terms, paper variant; both forms are non-singular, so eq. 20 "
        "(D1 A_k = 0) is unchanged",
    )


def polar_check(pts) -> list[dict]:
    """Eq. 26 as printed, with J151, J152 read as the derivation's J14r, J14, against the engine's own
    amplitude equations (derive/mms/forms.py name_coefficients) in A_n = a_n e^{i b_n}."""
    import numpy as np

    from robochaos.derive.mms.forms import name_coefficients

    res, _ = derived.derivation("paper", "pd")
    _, equations = name_coefficients(res)
    gens = [*res.amplitudes, *res.conjugates, *[x for x, _, _ in res.detunings], *[xb for _, xb, _ in res.detunings]]
    rng = np.random.default_rng(compare.SEED)
    P = printed_pd
    out = []
    for label, d, _, _ in pts:
        vals = {**d, "J151": d["J14r"], "J152": d["J14"]}
        names = {s for e in equations for s in e.free_symbols} - set(gens)
        eqs = [sp.lambdify(gens, e.xreplace({s: vals[s.name] for s in names})) for e in equations]
        polar = [
            sp.lambdify(
                (P.a1, P.b1, P.a2, P.b2, P.gamma, P.delta),
                e.xreplace({s: vals[s.name] for s in e.free_symbols if s.name in vals}),
            )
            for e in P.POLAR
        ]
        err = 0.0
        for _ in range(20):
            A, B, T = rng.uniform(0.1, 2, 2), rng.uniform(-np.pi, np.pi, 2), rng.uniform(0, 50)
            Z = A * np.exp(1j * B)
            X1, X2 = np.exp(3j * d["sigma1"] * T), np.exp(2j * d["sigma1"] * T)
            args = (Z[0], Z[1], Z[0].conjugate(), Z[1].conjugate(), X1, X2, X1.conjugate(), X2.conjugate())
            ours = []
            for k in range(2):
                w = eqs[k](*args) * np.exp(-1j * B[k])
                ours += [w.real, w.imag / A[k]]
            delta, gamma = 3 * d["sigma1"] * T - B[0], 2 * d["sigma1"] * T + B[1] - B[0]
            printed = np.array([f(A[0], B[0], A[1], B[1], gamma, delta) for f in polar])
            err = max(err, float(np.abs(printed - np.array(ours)).max() / np.abs(ours).max()))
        out.append(
            {
                "point": label,
                "max_rel_error": err,
                "reading": "J151, J152 = the derivation's J14r, J14",
                "verdict": "matches under a stated reading" if err < compare.TOL else "differs",
            }
        )
    return out
