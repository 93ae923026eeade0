"""The derivation a reader can follow: Markdown with LaTeX, order by order, in the paper's notation."""

from __future__ import annotations

import sympy as sp

from ..realroot import RealRoot
from .engine import MMSResult
from .forms import name_coefficients, polar_form
from .harmonic import by_monomial, to_engine, to_sympy

_MAX_OPS = 300  # longer expressions are summarised (they are in system.json and the kernels)


def _tex(expr) -> str:
    expr = sp.sympify(expr)
    ops = sp.count_ops(expr)
    if ops > _MAX_OPS:
        return f"\\text{{(an expression of {ops} operations; see system.json)}}"
    return sp.latex(expr)


def _by_amplitudes(term, res: MMSResult) -> str:
    """A term (symengine) as its monomials in the amplitudes, each with its coefficient (or its size, if long)."""
    gens = [to_engine(g) for g in (*res.amplitudes, *res.conjugates)]
    parts = []
    for mono, coeff in sorted(by_monomial(term, gens).items()):
        m = sp.Mul(*(to_sympy(g) ** e for g, e in zip(gens, mono)))
        coeff = to_sympy(coeff)
        ops = sp.count_ops(coeff)
        c = f"\\left({sp.latex(coeff)}\\right)" if ops <= 40 else f"\\text{{(a coefficient of {ops} operations)}}"
        parts.append(f"${c}" + ("" if m == 1 else f"\\,{sp.latex(m)}") + "$")
    return " + ".join(parts)


def _freq(nu, res: MMSResult) -> str:
    n = len(res.amplitudes)
    names = [f"\\omega_{k + 1}" for k in range(n)] + ["\\Omega_f"]
    parts = []
    for c, name in zip(nu, names):
        if c:
            parts.append(("" if c == 1 else "-" if c == -1 else f"{c}") + name)
    return " + ".join(parts).replace("+ -", "- ") or "0"


def derivation_markdown(res: MMSResult, system, coeffs, source: str, input_hash: str) -> str:
    p = res.problem
    L = [
        f"<!-- GENERATED FILE - DO NOT EDIT. Written by `make derive` (robochaos.derive) from {source}; "
        f"inputs sha256 {input_hash}. -->",
        f"# {p.description}",
        "",
        "The method of multiple scales carried out by `robochaos.derive.mms` (paper sec. 3, eq. 12-28).",
        f"Expansion to order $\\varepsilon^{{{p.order}}}$: $q = \\sum_k \\varepsilon^{{k+1}} q_k(T_0, T_1, \\dots)$, "
        "$d/d\\tau = D_0 + \\varepsilon D_1 + \\dots$",
        "",
    ]
    L += ["## Ordering", "", p.ordering.description or p.ordering.name, ""]
    for s, k in p.ordering.powers.items():
        where = (
            " (state-free terms only)"
            if s in p.ordering.forcing_only
            else " (terms with a state only)"
            if s in p.ordering.state_only
            else ""
        )
        L.append(f"- ${sp.latex(s)} \\to \\varepsilon^{{{k}}} {sp.latex(s)}${where}")
    L += ["", "## Resonance conditions", ""]
    for r, (X, _, rate) in zip(p.resonances, res.detunings):
        L.append(
            f"- ${sp.latex(r.relation.lhs)} = {sp.latex(r.relation.rhs)} + \\varepsilon^{{{r.order}}}\\,"
            f"{sp.latex(r.scale * r.detuning)}$; "
            f"${sp.latex(X)} = e^{{i {sp.latex(rate)} \\tau}}$"
        )
    L.append(f"- combined with each other: {'yes' if p.combine_resonances else 'no (the paper’s choice)'}")
    for w in res.warnings:
        L += ["", f"> **Warning.** {w}"]
    M0, K0 = res.linear["M0"], res.linear["K0"]
    L += [
        "",
        "## Order $\\varepsilon$ (eq. 16-17)",
        "",
        f"$$M_0 D_0^2 q_0 + K_0 q_0 = f, \\quad M_0 = {sp.latex(M0)}, \\quad K_0 = {sp.latex(K0)}$$",
        "",
    ]
    for m, vec in sorted(res.linear["forcing"].items()):
        L.append(f"- forcing at $e^{{{m} i\\Omega_f \\tau}}$: $f = {_tex(-vec)}$")
    L += ["", "Intermediate quantities (evaluated in this order by the generated kernels):", ""]
    for s, e in res.intermediates:
        L.append(f"- ${sp.latex(s)} = {_tex(e)}$")
    if any(sp.sympify(e).has(RealRoot) for _, e in res.intermediates):
        L += [
            "",
            "$\\lambda_k[p(\\lambda)]$ is the k-th largest root of $p$, $\\det(K_0 - \\lambda M_0)$: "
            "more than two degrees of freedom have no usable closed form, so the kernels find it numerically.",
        ]
    for rec in res.records:
        L += [
            "",
            f"## Order $\\varepsilon^{{{rec.order}}}$",
            "",
            f"$M_0 D_0^2 q_{{{rec.order - 1}}} + K_0 q_{{{rec.order - 1}}} = R_{{{rec.order}}}$. "
            "Harmonics of the right-hand side, per equation:",
            "",
        ]
        for i, eq in enumerate(rec.rhs):
            freqs = ", ".join(f"${_freq(nu, res)}$" for nu in sorted(eq))
            L.append(f"- equation {i + 1}: {freqs}")
        for k in rec.solvability:
            L += [
                "",
                f"Secular terms of mode {k + 1} (at $e^{{i\\omega_{k + 1} T_0}}$, near-resonant ones included) "
                f"projected on its left eigenvector give the solvability condition, solved for "
                f"$D_{{{rec.order - 1}}} A_{k + 1}$:",
                "",
                f"$$D_{{{rec.order - 1}}} A_{k + 1} = {_tex(to_sympy(rec.solution[k]))}$$",
            ]
            if rec.left_out.get(k):
                L += [
                    "",
                    f"Resonant for mode {k + 1} only when the resonance conditions are combined, so left in the "
                    f"particular solution (the paper's choice); counted, they would add to $D_{{{rec.order - 1}}} "
                    f"A_{k + 1}$:",
                    "",
                    *[
                        f"- at ${_freq(nu, res)}$: {_by_amplitudes(term, res)}"
                        for nu, term in sorted(rec.left_out[k].items())
                    ],
                ]
    L += [
        "",
        "## Amplitude equations (eq. 24-25)",
        "",
        "Reconstituted ($\\varepsilon = 1$), coefficients named with the paper's convention $c = -J_a + i J_b$:",
        "",
    ]
    for k in range(len(res.amplitudes)):
        terms = [c for c in coeffs if c.mode == k + 1]
        monos = []
        for mono in dict.fromkeys(c.monomial for c in terms):
            re = [c.name for c in terms if c.monomial == mono and c.part == "re"]
            im = [c.name for c in terms if c.monomial == mono and c.part == "im"]
            part = " + ".join([f"-{n}" for n in re] + [f"i {n}" for n in im])
            monos.append(f"({part})\\,{sp.latex(mono)}")
        L.append(f"$$A_{k + 1}' = " + " + ".join(monos).replace("+ (-", "+ (-") + "$$")
    L += [
        "",
        "## Polar form (eq. 26)",
        "",
        "$A_k = a_k e^{i b_k}$; the phases are the paper's δ, γ up to sign "
        "(e.g. $3\\sigma_1\\tau - b_1 = \\delta$, $2\\sigma_1\\tau + b_2 - b_1 = \\gamma$):",
        "",
    ]
    _, named_equations = name_coefficients(res)
    for k, (da, db) in enumerate(polar_form(res, named_equations)):
        L.append(f"$$a_{k + 1}' = {sp.latex(da)}$$")
        L.append(f"$$b_{k + 1}' = {sp.latex(db)}$$")
    L += [
        "",
        "## Cartesian slow flow (eq. 27-28)",
        "",
        "$x_k + i y_k = A_k e^{-i\\theta_k \\tau}$ with the frame frequencies $\\theta_k$ that make it autonomous "
        "(the paper's $(x, y, z, w)$ are $(x_1, y_1, x_2, y_2)$ up to its sign conventions):",
        "",
    ]
    for s, e in system.derived:
        if str(s).startswith("theta"):
            L.append(f"- ${sp.latex(s)} = {sp.latex(e)}$")
    L.append("")
    for s, e in zip(system.states, system.rhs):
        L.append(f"$${sp.latex(s)}' = {sp.latex(e)}$$")
    L += ["", "## Coefficients", ""]
    for c in coeffs:
        L.append(f"- ${sp.latex(sp.Symbol(c.name))} = {_tex(c.expression)}$")
    return "\n".join(L) + "\n"
