"""The derivation a reader can follow: Markdown with LaTeX, order by order, in the paper's notation."""

from __future__ import annotations

import re

import sympy as sp

from ..realroot import RealRoot
from .engine import MMSResult
from .forms import name_coefficients, polar_form
from .harmonic import by_monomial

_MAX_OPS = 300  # longer expressions are summarised (they are in system.json and the kernels)
_MAX_OPS_LEFT_OUT = 40  # a left-out term's coefficient longer than this is given by its size


_NAMES = (  # the engine's symbol names and how the document writes them
    (re.compile(r"Ab(\d+)"), r"\\bar{A}_{\1}"),
    (re.compile(r"Xb(\d+)"), r"\\bar{X}_{\1}"),
    (re.compile(r"D(\d+)A(\d+)"), r"D_{\1} A_{\2}"),
    (re.compile(r"D(\d+)Ab(\d+)"), r"D_{\1} \\bar{A}_{\2}"),
    (re.compile(r"([JRSQL])(\d+)([a-z]+)"), r"\1_{\2\3}"),
    (re.compile(r"K([pv])n"), r"K_{\1n}"),
    (re.compile(r"Af(\d+)"), r"A_{f\1}"),
)


def latex(expr) -> str:
    """sympy's LaTeX, with conjugates barred (Ab1 -> bar A_1) and the coefficients' names subscripted whole."""
    expr = sp.sympify(expr)
    names = {}
    for sym in expr.free_symbols:
        for pattern, repl in _NAMES:
            if pattern.fullmatch(sym.name):
                names[sym] = pattern.sub(repl, sym.name)
                break
    return sp.latex(expr, symbol_names=names)


def _tex(expr) -> str:
    expr = sp.sympify(expr)
    ops = sp.count_ops(expr)
    if ops > _MAX_OPS:
        return f"\\text{{(an expression of {ops} operations; see system.json)}}"
    return latex(expr)


def _by_amplitudes(term, res: MMSResult) -> str:
    """A term (symengine) as its monomials in the amplitudes, each with its coefficient (or its size, if long)."""
    gens = [res.symbols.to_engine(g) for g in (*res.amplitudes, *res.conjugates)]
    parts = []
    for mono, coeff in sorted(by_monomial(term, gens).items()):
        m = sp.Mul(*(res.symbols.to_sympy(g) ** e for g, e in zip(gens, mono)))
        coeff = res.symbols.to_sympy(coeff)
        ops = sp.count_ops(coeff)
        c = (
            f"\\left({latex(coeff)}\\right)"
            if ops <= _MAX_OPS_LEFT_OUT
            else f"\\text{{(a coefficient of {ops} operations)}}"
        )
        parts.append(f"${c}" + ("" if m == 1 else f"\\,{latex(m)}") + "$")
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
        L.append(f"- ${latex(s)} \\to \\varepsilon^{{{k}}} {latex(s)}${where}")
    L += ["", "## Resonance conditions", ""]
    for r, (X, _, rate) in zip(p.resonances, res.detunings):
        L.append(
            f"- ${latex(r.relation.lhs)} = {latex(r.relation.rhs)} + \\varepsilon^{{{r.order}}}\\,"
            f"{latex(r.scale * r.detuning)}$; "
            f"${latex(X)} = e^{{i {latex(rate)} \\tau}}$"
        )
    L.append(f"- combined with each other: {'yes' if p.combine_resonances else 'no (the paper’s choice)'}")
    for w in res.warnings:
        L += ["", f"> **Warning.** {w}"]
    M0, K0 = res.linear["M0"], res.linear["K0"]
    L += [
        "",
        "## Order $\\varepsilon$ (eq. 16-17)",
        "",
        f"$$M_0 D_0^2 q_0 + K_0 q_0 = f, \\quad M_0 = {latex(M0)}, \\quad K_0 = {latex(K0)}$$",
        "",
    ]
    for m, vec in sorted(res.linear["forcing"].items()):
        L.append(f"- forcing at $e^{{{m} i\\Omega_f \\tau}}$: $f = {_tex(-vec)}$")
    L += ["", "Intermediate quantities (evaluated in this order by the generated kernels):", ""]
    for s, e in res.intermediates:
        L.append(f"- ${latex(s)} = {_tex(e)}$")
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
                f"$$D_{{{rec.order - 1}}} A_{k + 1} = {_tex(res.symbols.to_sympy(rec.solution[k]))}$$",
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
            real = [c.name for c in terms if c.monomial == mono and c.part == "re"]
            imag = [c.name for c in terms if c.monomial == mono and c.part == "im"]
            part = " + ".join([f"-{latex(sp.Symbol(n))}" for n in real] + [f"i {latex(sp.Symbol(n))}" for n in imag])
            monos.append(f"({part})\\,{latex(mono)}")
        L.append(f"$$A_{k + 1}' = " + " + ".join(monos).replace("+ (-", "+ (-") + "$$")
    L += [
        "",
        "## Polar form (eq. 26)",
        "",
        "$A_k = a_k e^{i b_k}$ (the paper's convention: mode k's first coordinate swings by $2 a_k$; Nayfeh "
        "and Mook's $A = (a/2) e^{i\\beta}$ has $a = 2 a_k$); the phases are the paper's δ, γ up to sign "
        "(e.g. $3\\sigma_1\\tau - b_1 = \\delta$, $2\\sigma_1\\tau + b_2 - b_1 = \\gamma$):",
        "",
    ]
    _, named_equations = name_coefficients(res)
    for k, (da, db) in enumerate(polar_form(res, named_equations)):
        L.append(f"$$a_{k + 1}' = {latex(da)}$$")
        L.append(f"$$b_{k + 1}' = {latex(db)}$$")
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
            L.append(f"- ${latex(s)} = {latex(e)}$")
    L.append("")
    for s, e in zip(system.states, system.rhs):
        L.append(f"$${latex(s)}' = {latex(e)}$$")
    L += ["", "## Coefficients", ""]
    for c in coeffs:
        L.append(f"- ${latex(sp.Symbol(c.name))} = {_tex(c.expression)}$")
    return "\n".join(L) + "\n"
