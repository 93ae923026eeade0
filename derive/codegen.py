"""Turn a `System` into the expressions of every kernel, common subexpressions eliminated.

The result, `KernelSource`, is plain strings and names: the templates only loop over it. A
constant is read by name (c[C_Kp], an enum of the kernels), the derived constants are CSE'd too,
and long lines are wrapped, so a kernel reads against its derivation.
Everything here is deterministic (canonical CSE order, names sorted where order is free), so
`make derive` rewrites generated/ byte for byte.
"""

from __future__ import annotations

import cmath
import hashlib
import random
import re
from dataclasses import dataclass

import sympy as sp

from .printer import KernelPrinter, PythonPrinter
from .system import System, SystemDefinitionError


@dataclass(frozen=True)
class Block:
    """Straight-line code: one statement per entry (a declaration or an assignment, wrapped over
    several lines where long), in the order they run."""

    lines: tuple[str, ...]


@dataclass(frozen=True)
class KernelSource:
    system: System
    input_hash: str  # of the whole description (the manifest's)
    kernel_hash: str  # of what the compiled kernels compute (kernels.pxi's: no default, label or start)
    n_params: int
    n_consts: int
    const_names: tuple[str, ...]  # the index name of each slot of c, in order (C_Kp, ...)
    derived: Block
    derived_python: Block  # the same constants as plain Python (constants.py: no compiler needed)
    rhs: Block
    jacobian: Block
    variational: Block
    var_rows: tuple[str, ...]  # dV[i*m + k] = sum_j J_ij V_j, the tangent product row by row
    var_after: Block  # after the rows (a mass matrix's solve for its rows' products; else empty)
    var_div: Block  # div[0] = the trace of J, from the same locals
    errors: Block
    starts: Block  # the named starts in plain Python (constants.py: an edit of one compiles nothing)
    rhs_python: Block  # f, J, (f, J) together and the errors in plain Python over floats
    jacobian_python: Block  # (equations.py: the preview's kernels)
    variational_python: Block
    errors_python: Block
    sample: Block  # a sampled system's update of the state at a sample time (else the identity)
    sample_tangent: Block  # its derivative applied to the tangent vectors (held rows only)
    sample_python: Block
    sample_tangent_python: Block
    sample_slot: str  # the index name of the sample period's slot (C_h), "0" where none
    escape: Block  # whether a state is past its escape bound (System.escape), in Cython
    escape_python: Block  # and in Python


def dag_text(obj) -> str:
    """A deterministic text of sympy expressions (nested in tuples) for hashing, each distinct
    subexpression written once and referred to by its number: srepr repeats every shared subtree
    and runs to megabytes on a deep expression (a six-joint arm's mass matrix: 11 million
    characters and 14 s; this, its distinct nodes only)."""
    memo: dict = {}
    lines: list[str] = []

    def node(e) -> str:
        if not isinstance(e, sp.Basic):
            return "(" + ",".join(node(x) for x in e) + ")" if isinstance(e, (tuple, list)) else repr(e)
        stack = [(e, False)]
        while stack:
            x, ready = stack.pop()
            if x in memo:
                continue
            if x.is_Atom or ready:
                args = ",".join(f"#{memo[a]}" for a in x.args)
                memo[x] = len(lines)
                lines.append(sp.srepr(x) if x.is_Atom else f"{type(x).__name__}({args})")
            else:
                stack.append((x, True))
                stack.extend((a, False) for a in reversed(x.args) if a not in memo)
        return f"#{memo[e]}"

    top = node(obj)
    return "\n".join(lines) + "\n" + top


def input_hash(system: System) -> str:
    """A content hash of everything the generated code depends on in the system description."""
    parts = [
        system.name,
        sp.srepr(system.time),
        sp.srepr(system.states),
        sp.srepr(system.time_rate),
        sp.srepr(system.period),
        repr(system.symmetry),
    ]
    parts += [
        f"{p.name}|{p.default!r}|{p.greater_than!r}|{p.description}|{p.reason}|{p.units}" for p in system.parameters
    ]
    parts += [dag_text(system.derived), dag_text(system.rhs), dag_text(system.errors), dag_text(system.starts)]
    parts += [system.description, repr(system.state_labels), repr(system.units), sp.__version__]
    parts += [repr(system.escape)] if system.escape else []  # the hashes of systems without it unchanged
    parts += [repr(system.amplitudes)] if system.amplitudes else []
    parts += [dag_text(system.mass)] if system.mass else []
    parts += [dag_text(system.residual)] if system.residual else []
    parts += [_sampling_text(system)]
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()


def _sampling_text(system: System) -> str:
    """The sampling's part of the hashes (present for every system: the kernels' sample entry
    points are in every kernels.pxi)."""
    sampling = system.sampling
    if sampling is None:
        return "sampling: none"
    return f"sampling: {sampling.period}\n" + dag_text(tuple(e for _, e in sampling.update)) + repr(sampling.held)


def kernel_hash(system: System) -> str:
    """A content hash of what the compiled kernels compute: the states, the equations, the
    derived constants, the errors and the parameters' names in order; not their defaults, bounds,
    descriptions or units, nor the labels, starts and symmetry (the manifest's and constants.py's),
    so that editing those recompiles nothing; nor the escape bounds, rendered into kernels.pxi
    beside the equations (an edit recompiles and derives nothing)."""
    parts = [system.name, sp.srepr(system.time), sp.srepr(system.states), sp.srepr(system.time_rate)]
    parts += [sp.srepr(system.period), " ".join(p.name for p in system.parameters)]
    parts += [dag_text(system.derived), dag_text(system.rhs), dag_text(system.errors), sp.__version__]
    parts += [dag_text(system.mass)] if system.mass else []
    parts += [dag_text(system.residual)] if system.residual else []
    parts += [_sampling_text(system)]
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()


def const_symbols(system: System) -> list:
    """Parameters first, then derived constants, then time_rate and forcing_period (0 for an
    autonomous system): the layout of the constant vector."""
    return (
        [p.symbol for p in system.parameters]
        + [s for s, _ in system.derived]
        + [sp.Symbol("time_rate"), sp.Symbol("forcing_period")]
    )


def const_names(symbols) -> tuple:
    """The index name of each constant, C_<its name> (non-identifier characters as _, a clash
    numbered): kernels read c[C_Kp], so a new parameter renumbers the enum, not every line."""
    names, seen = [], set()
    for s in symbols:
        base = "C_" + re.sub(r"\W", "_", str(s))
        name, n = base, 1
        while name in seen:
            n += 1
            name = f"{base}_{n}"
        seen.add(name)
        names.append(name)
    return tuple(names)


WIDTH = 100  # generated lines longer than this are wrapped inside parentheses


def wrap(lhs: str, code: str, indent: int) -> str:
    """`lhs = code`, wrapped at the spaces where the line would pass WIDTH (the printers put spaces
    only around binary + and - and after commas): the continuation lines inside parentheses, one
    indent deeper."""
    if indent + len(lhs) + 3 + len(code) <= WIDTH:
        return f"{lhs} = {code}"
    pieces = []
    for tok in code.split(" "):  # an operator stays with the operand after it
        if pieces and pieces[-1] in ("+", "-"):
            pieces[-1] += " " + tok
        else:
            pieces.append(tok)
    pad = " " * (indent + 4)
    lines, line = [], ""
    for piece in pieces:
        if line and len(pad) + len(line) + 1 + len(piece) > WIDTH:
            lines.append(line)
            line = piece
        else:
            line = f"{line} {piece}" if line else piece
    lines.append(line)
    return f"{lhs} = (\n" + "".join(f"{pad}{x}\n" for x in lines) + " " * indent + ")"


def _cse_block(printers, exprs, lhs, avoid, *, declare=frozenset(), interleave=False, indent=4, prefix="w"):
    """CSE `exprs` once (canonical order, numbered temporaries) and print them with each of
    `printers` as a Block (a tuple of Blocks, one per printer): the temporaries, the outputs named
    in `declare` (locals of the kernel), then the other outputs. `interleave` places each
    temporary just before its first use instead (the derived constants: assigned in order, a
    temporary may read one assigned before). `prefix` names the temporaries (w0, w1, ...)."""
    temps, reduced = sp.cse(list(exprs), symbols=sp.numbered_symbols(prefix, exclude=avoid), order="canonical")
    return tuple(_printed(p, temps, reduced, lhs, declare, interleave, indent) for p in printers)


def _printed(printer, temps, reduced, lhs, declare, interleave, indent) -> Block:
    p = printer.with_temporaries([s for s, _ in temps])
    defs = dict(temps)
    temp_line = {s: wrap(printer.declare(str(s)), p.doprint(e), indent) for s, e in temps}
    outs = [wrap(printer.declare(l) if l in declare else l, p.doprint(e), indent) for l, e in zip(lhs, reduced)]
    if not interleave:
        first = [line for l, line in zip(lhs, outs) if l in declare]
        return Block((*temp_line.values(), *first, *(line for l, line in zip(lhs, outs) if l not in declare)))
    position = {s: i for i, s in enumerate(defs)}
    done, lines = set(), []

    def emit_needed(expr):
        for s in sorted(expr.free_symbols & defs.keys() - done, key=position.get):
            if s not in done:
                emit_needed(defs[s])
                done.add(s)
                lines.append(temp_line[s])

    for e, line in zip(reduced, outs):
        emit_needed(e)
        lines.append(line)
    return Block(tuple(lines))


EQUATIONS = (
    "derived",
    "derived_python",
    "rhs",
    "jacobian",
    "variational",
    "var_rows",
    "var_after",
    "var_div",
    "errors",
    "rhs_python",
    "jacobian_python",
    "variational_python",
    "errors_python",
    "sample",
    "sample_tangent",
    "sample_python",
    "sample_tangent_python",
)


def equations_of(k: KernelSource) -> dict:
    """The parts of `k` that depend on the equations alone (kernel_hash), as JSON-ready lists: the
    derivation's expensive stage, which an edit of a default, label or start does not redo."""
    return {f: list(v.lines) if isinstance(v := getattr(k, f), Block) else v for f in EQUATIONS}


def derive_kernels(system: System, stage=None, equations: dict | None = None) -> KernelSource:
    """The expressions of every kernel kind for `system`; `stage(text)` is told as each stage ends
    (a progress line per stage: the Jacobian and the variational equations take the time).
    `equations`: `equations_of` a derivation of the same kernel_hash, reused instead of derived."""
    stage = stage or (lambda text: None)
    symbols = const_symbols(system)
    names = const_names(symbols)
    slots = {s: f"c[{name}]" for s, name in zip(symbols, names)}
    constants = {s: (i, name) for i, (s, name) in enumerate(zip(symbols, names))}
    dyn_slots = {**slots, system.time: "t", **{s: f"y[{i}]" for i, s in enumerate(system.states)}}
    const_printer = KernelPrinter(slots, constants)
    printer = KernelPrinter(dyn_slots, constants)
    avoid = set(slots) | set(dyn_slots)
    n_params = len(system.parameters)
    start_exprs = [v for _, s in system.starts for v in s]
    (starts,) = _cse_block(
        [PythonPrinter(slots, constants)], start_exprs, [f"out[{i}]" for i in range(len(start_exprs))], avoid
    )
    common = dict(
        system=system,
        input_hash=input_hash(system),
        kernel_hash=kernel_hash(system),
        n_params=n_params,
        n_consts=len(slots),
        const_names=names,
        starts=starts,
        sample_slot=slots[system.sampling.period][2:-1] if system.sampling else "0",
        **_escape_kernels(system),
    )
    if equations is not None:
        stage("the equations' derivation reused (unchanged)")
        parts = {f: tuple(v) if f == "var_rows" else Block(tuple(v)) for f, v in equations.items()}
        return KernelSource(**common, **parts)

    # derived constants: evaluated in order, each from the parameters and earlier ones
    derived_exprs = [e for _, e in system.derived] + [system.time_rate, system.period or sp.Integer(0)]
    derived_lhs = [slots[s] for s in symbols[n_params:]]
    derived, derived_python = _cse_block(
        [const_printer, PythonPrinter(slots, constants)], derived_exprs, derived_lhs, avoid, interleave=True
    )

    stage("derived constants")
    python = PythonPrinter(dyn_slots, constants)
    both = [printer, python]
    dynamics = (_mass_dynamics if system.solved_rows() else _explicit_dynamics)(system, both, avoid, stage)
    errors, errors_python = _cse_block(
        both, [e for _, e in system.errors], [f"err[{i}]" for i in range(len(system.errors))], avoid
    )
    stage("errors")
    sampling = _sampling_kernels(system, both, avoid)
    if system.sampling is not None:
        stage("the sample's update and its derivative")

    return KernelSource(
        **common,
        derived=derived,
        derived_python=derived_python,
        **dynamics,
        errors=errors,
        errors_python=errors_python,
        **sampling,
    )


def _diff(expr, x):
    """d expr / dx, piecewise where expr has steps: floor's, ceiling's and sign's derivative is 0
    between their steps (sympy leaves it unevaluated, or as a Subs of one), Heaviside's (a
    DiracDelta) too; a clip's (Min, Max) is its Heaviside factors, |x|'s is sign(x)."""
    d = sp.diff(expr, x)
    if d.has(sp.Derivative, sp.DiracDelta):
        d = d.xreplace({e: sp.Integer(0) for e in d.find(_is_step_derivative)})  # top-down: a Subs whole
    return d


def _is_step_derivative(e) -> bool:
    """Whether e is a step's derivative (zero between the steps): Derivative(floor(..)) (ceiling,
    sign), its Subs, a DiracDelta."""
    if isinstance(e, sp.Subs):
        e = e.expr
    if isinstance(e, sp.DiracDelta):
        return True
    return isinstance(e, sp.Derivative) and isinstance(e.expr, (sp.floor, sp.ceiling, sp.sign))


def _escape_kernels(system: System) -> dict:
    """The test the integrator makes after every step, besides max_norm: a state past its escape
    bound (System.escape) has escaped, the run ends unbounded (numbers: no expression to derive)."""
    index = {str(x): i for i, x in enumerate(system.states)}

    def block(absolute: str, yes: str, no: str) -> Block:
        lines = []
        for name, bound in system.escape:
            lines += [f"if {absolute}(y[{index[name]}]) > {float(bound)!r}:  # {name}", f"    return {yes}"]
        return Block((*lines, f"return {no}"))

    return dict(escape=block("fabs", "1", "0"), escape_python=block("abs", "True", "False"))


def _sampling_kernels(system: System, printers, avoid) -> dict:
    """A sampled system's jump map G at a sample time: the state after it (out[i], the held states'
    updates, the others copied) and its derivative applied to the tangent vectors in place, rows of
    the held states only (the others are the identity's), their new values computed first (an
    update may read another held state's old value: a delay). Unsampled: the identity."""
    n = len(system.states)
    if system.sampling is None:
        copy = Block(("for i in range(N):", "    out[i] = y[i]"))
        return dict(sample=copy, sample_python=copy, sample_tangent=Block(("pass",)),
                    sample_tangent_python=Block(("pass",)))  # fmt: skip
    update = dict(system.sampling.update)
    index = {s: i for i, s in enumerate(system.states)}
    held = [index[s] for s in system.sampling.held]
    outs = [update.get(s, s) for s in system.states]
    first = _cse_block(printers, outs, [f"out[{i}]" for i in range(n)], avoid, prefix="u")
    statements, reduced, D = _forward([update[system.states[i]] for i in held], list(system.states), avoid)
    rows, entries = _rows(D, "G", held)
    tangent = []
    for p in printers:
        q = p.with_temporaries([s for s, _ in statements])
        lines = [wrap(p.declare(str(s)), q.doprint(e), 4) for s, e in statements]
        lines += [wrap(p.declare(name), q.doprint(D[r, j]), 4) for r, j, name in entries]
        lines += [p.array("_W", len(held), "double"), "for k in range(m):"]
        lines += [wrap(f"    _W[{r}]", code, 8) for r, code in enumerate(rows)]
        lines += [f"    V[{i}*m + k] = _W[{r}]" for r, i in enumerate(held)]
        tangent.append(Block(tuple(lines)))
    return dict(sample=first[0], sample_python=first[1], sample_tangent=tangent[0], sample_tangent_python=tangent[1])


def _rows(J, name: str, labels) -> tuple[list, list]:
    """For each row r of J, the tangent product sum_j J_rj V[j*m + k] as code over the locals
    {name}_{labels[r]}_{j} (an entry 1 as V itself, a 0 left out), and the entries (r, j, local)
    it reads."""
    rows, entries = [], []
    for r in range(J.rows):
        terms = []
        for j in range(J.cols):
            if J[r, j] == 1:
                terms.append(f"V[{j}*m + k]")
            elif J[r, j] != 0:
                local = f"{name}_{labels[r]}_{j}"
                terms.append(f"{local}*V[{j}*m + k]")
                entries.append((r, j, local))
        rows.append(" + ".join(terms) if terms else "0.0")
    return rows, entries


def _explicit_dynamics(system: System, printers, avoid, stage) -> dict:
    """f, J and the variational equations of y' = f(t, y), each in C and in Python."""
    n = len(system.states)
    f = sp.Matrix(system.rhs)
    J = sp.Matrix(n, n, lambda i, j: _diff(f[i], system.states[j]))
    rhs, rhs_python = _cse_block(printers, f, [f"dy[{i}]" for i in range(n)], avoid)
    stage("right-hand side")
    jacobian, jacobian_python = _cse_block(
        printers, J, [f"jac[{i * n + j}]" for i in range(n) for j in range(n)], avoid
    )
    stage("Jacobian")
    # f and the nonzero J entries (locals of the kernel) together (shared work), then a sparse
    # tangent product
    rows, entries = _rows(J, "J", range(n))
    locals_ = [name for _, _, name in entries]
    variational, variational_python = _cse_block(
        printers,
        list(f) + [J[i, j] for i, j, _ in entries],
        [f"dy[{i}]" for i in range(n)] + locals_,
        avoid,
        declare=frozenset(locals_),
    )
    # the trace of J from the same locals, for the divergence integral of a full spectrum (written
    # where the engine asks for it: no second kernel recomputes the Jacobian)
    stage("variational equations")
    diagonal = ["1.0" if J[i, i] == 1 else f"J_{i}_{i}" for i in range(n) if J[i, i] != 0]
    return dict(
        rhs=rhs,
        rhs_python=rhs_python,
        jacobian=jacobian,
        jacobian_python=jacobian_python,
        variational=variational,
        variational_python=variational_python,
        var_rows=tuple(wrap(f"dV[{i}*m + k]", code, 8) for i, code in enumerate(rows)),
        var_after=Block(()),
        var_div=Block((wrap("div[0]", " + ".join(diagonal) if diagonal else "0.0", 8),)),
    )


def _forward(exprs, variables, avoid, differentiated=None):
    """CSE `exprs` (temporaries v0, v1, ...), then differentiate through the temporaries in
    forward mode: each temporary's derivative by each variable from its own small expression,
    the chain rule over the temporaries it reads (nonzero ones named d0, d1, ...). sympy's `diff`
    of the whole expressions walks them as trees (a six-joint arm's torques: 25 s a variable);
    through the DAG the Jacobian stays as compact as the expressions. `differentiated`: the
    indices of the expressions whose Jacobian is wanted (default all; the others are values
    only, and only the temporaries those read are differentiated). Returns (statements, reduced,
    jacobian): (symbol, expression) pairs in order, the reduced expressions, and the Jacobian of
    the `differentiated` ones over the variables."""
    temps, reduced = sp.cse(list(exprs), symbols=sp.numbered_symbols("v", exclude=avoid), order="canonical")
    rows = range(len(reduced)) if differentiated is None else differentiated
    read = _read_by(temps, [reduced[i] for i in rows])
    names = sp.numbered_symbols("d", exclude=avoid)
    grad: dict = {}  # temporary -> {variable index: its derivative (a symbol or an atom)}

    def derivative(expr, j):
        total = _diff(expr, variables[j]) if variables[j] in expr.free_symbols else sp.Integer(0)
        for s in expr.free_symbols:
            if j in grad.get(s, {}):
                total += _diff(expr, s) * grad[s][j]
        return total

    statements = []
    for s, e in temps:
        statements.append((s, e))
        if s not in read:
            continue
        grad[s] = {}
        for j in range(len(variables)):
            d = derivative(e, j)
            if d != 0:
                if not d.is_Atom:
                    name = next(names)
                    statements.append((name, d))
                    d = name
                grad[s][j] = d
    jacobian = sp.Matrix(len(rows), len(variables), lambda i, j: derivative(reduced[rows[i]], j))
    return statements, reduced, jacobian


def _read_by(statements, exprs) -> set:
    """The symbols `exprs` read, at any depth through `statements` ((symbol, expression) pairs in
    order, each reading only earlier ones)."""
    read = set().union(*(e.free_symbols for e in exprs))
    for symbol, e in reversed(statements):
        if symbol in read:
            read |= e.free_symbols
    return read


def _mass_dynamics(system: System, printers, avoid, stage) -> dict:
    """The kernels of M(t, y) y' = f(t, y), solved numerically. R, the rows of M that are not
    the identity's, and E the others: y'_E = f_E, and M_RR a = h = f_R - M_RE f_E for a = y'_R,
    by runtime/solve.pxi's LU (_mass_factor, _mass_apply; the preview's twin in Python). The
    Jacobian's rows R solve M_RR X = B, B_rj = dh_r/dy_j - sum_s dM_rs/dy_j a_s (the derivative of
    the residual h - M_RR a at the solved a: the system's `residual` where it has one), and the
    tangent product's rows R solve M_RR (J V)_R = B V with the same factors, so that no symbolic
    inverse is formed. The derivatives are taken through the common subexpressions in forward
    mode (`_forward`), with a as symbols."""
    n = len(system.states)
    M, f = sp.Matrix(system.mass), sp.Matrix(system.rhs)
    R = system.solved_rows()
    E = [i for i in range(n) if i not in R]
    nr = len(R)
    h = sp.Matrix([f[i] - sum((M[i, j] * f[j] for j in E), sp.Integer(0)) for i in R])
    Mrr = M.extract(R, R)
    acc = sp.symbols(f"acc0:{nr}", real=True)  # the solved a, printed as _b[r]
    printers = [p.with_slots({a: f"_b[{r}]" for r, a in enumerate(acc)}) for p in printers]
    avoid = avoid | set(acc)

    def declared(arrays):
        return [[p.array(name, size, kind) for name, size, kind in arrays] for p in printers]

    symmetric = Mrr == Mrr.T  # a mechanical system's inertia: factored as L D L^T, unrolled

    def solved(p, fast: bool):
        """The factorisation and the accelerations' solve (the unrolled L D L^T where `fast`)."""
        if not (fast and symmetric):
            return [f"_mass_factor(_m, {nr}, _piv)", f"_mass_apply(_m, {nr}, _piv, _b, 1)"]
        return [*_ldl_factor(nr, p.declare), *_ldl_solve(nr, "_b", 1)]

    first = _cse_block(
        printers,
        [f[i] for i in E] + list(h) + list(Mrr),
        [f"dy[{i}]" for i in E] + [f"_b[{r}]" for r in range(nr)] + [f"_m[{k}]" for k in range(nr * nr)],
        avoid,
    )
    copied = [f"dy[{i}] = _b[{r}]" for r, i in enumerate(R)]
    base = [("_m", nr * nr, "double"), ("_b", nr, "double"), ("_piv", nr, "int")]
    rhs = [Block((*d, *b.lines, *solved(p, True), *copied)) for d, b, p in zip(declared(base), first, printers)]
    stage("right-hand side (mass matrix: solved in the kernels)")

    # the Jacobian and the variational equations: f_E, h, M_RR and the residual h - M_RR a (a the
    # solved accelerations, as symbols; or the system's own) through one CSE, f_E and the residual
    # differentiated through it in forward mode
    if system.residual:
        residual = [e.xreplace(dict(zip((r for r, _ in system.residual), acc))) for _, e in system.residual]
    else:
        residual = list(h - Mrr * sp.Matrix(acc))
    ne, nm = len(E), nr * nr
    exprs = [f[i] for i in E] + list(h) + list(Mrr) + residual
    differentiated = [*range(ne), *range(ne + nr + nm, ne + 2 * nr + nm)]
    statements, reduced, D = _forward(exprs, list(system.states), avoid, differentiated)
    if system.residual:
        _check_residual(system, statements, reduced[ne:], acc)
    JE, B = D[:ne, :], D[ne:, :]
    values = [f"dy[{i}]" for i in E] + [f"_b[{r}]" for r in range(nr)] + [f"_m[{k}]" for k in range(nm)]
    later: set = set()  # the statements that read the solved accelerations: after the solve
    for s, e in statements:
        if e.free_symbols & (set(acc) | later):
            later.add(s)

    def lines(p, outputs, fast: bool):
        """The statements that precede the solve, M's block and h, the solve (unrolled where `fast`),
        the statements after it, then the `outputs` ((name, expression, declared) triples)."""
        q = p.with_temporaries([s for s, _ in statements])
        out = [wrap(p.declare(str(s)), q.doprint(e), 4) for s, e in statements if s not in later]
        out += [wrap(name, q.doprint(e), 4) for name, e in zip(values, reduced[: ne + nr + nm])]
        out += [*solved(p, fast), *copied]
        out += [wrap(p.declare(str(s)), q.doprint(e), 4) for s, e in statements if s in later]
        return out + [wrap(p.declare(name) if declared else name, q.doprint(e), 4) for name, e, declared in outputs]

    outputs = [(f"jac[{i * n + j}]", JE[r, j], False) for r, i in enumerate(E) for j in range(n)]
    outputs += [(f"_B[{r * n + j}]", B[r, j], False) for r in range(nr) for j in range(n)]
    solve_B = [f"_mass_apply(_m, {nr}, _piv, _B, {n})"]
    solve_B += [f"jac[{i * n + j}] = _B[{r * n + j}]" for r, i in enumerate(R) for j in range(n)]
    arrays = [*base, ("_B", nr * n, "double"), ("dy", n, "double")]
    jacobian = [Block((*d, *lines(p, outputs, False), *solve_B)) for d, p in zip(declared(arrays), printers)]
    stage("Jacobian (through the common subexpressions, forward mode)")

    e_rows, e_entries = _rows(JE, "J", E)
    b_rows, b_entries = _rows(B, "B", range(nr))
    outputs = [(name, JE[r, j], True) for r, j, name in e_entries] + [(name, B[r, j], True) for r, j, name in b_entries]
    arrays = [*base, ("_BV", nr * n, "double"), ("_BR", nr * nr, "double")]
    variational = [Block((*d, *lines(p, outputs, True))) for d, p in zip(declared(arrays), printers)]
    rows = [wrap(f"dV[{i}*m + k]", code, 8) for i, code in zip(E, e_rows)]
    rows += [wrap(f"_BV[{r}*m + k]", code, 8) for r, code in enumerate(b_rows)]
    after = _ldl_solve(nr, "_BV", "m") if symmetric else [f"_mass_apply(_m, {nr}, _piv, _BV, m)"]
    after += ["for k in range(m):"]
    after += [f"    dV[{i}*m + k] = _BV[{r}*m + k]" for r, i in enumerate(R)]
    names = {(r, j): name for r, j, name in b_entries}
    ones = {(r, j) for r in range(nr) for j in range(n) if B[r, j] == 1}
    trace = [f"_BR[{r * nr + s}] = {names.get((r, R[s]), '1.0' if (r, R[s]) in ones else '0.0')}"
             for r in range(nr) for s in range(nr)]  # fmt: skip
    diagonal = ["1.0" if JE[r, i] == 1 else f"J_{i}_{i}" for r, i in enumerate(E) if JE[r, i] != 0]
    diagonal += [f"_BR[{r * nr + r}]" for r in range(nr)]
    solve_R = _ldl_solve(nr, "_BR", nr, 8) if symmetric else [f"_mass_apply(_m, {nr}, _piv, _BR, {nr})"]
    var_div = [*trace, *solve_R, wrap("div[0]", " + ".join(diagonal), 8)]
    stage("variational equations")
    return dict(
        rhs=rhs[0],
        rhs_python=rhs[1],
        jacobian=jacobian[0],
        jacobian_python=jacobian[1],
        variational=variational[0],
        variational_python=variational[1],
        var_rows=tuple(rows),
        var_after=Block(tuple(after)),
        var_div=Block(tuple(var_div)),
    )


def _check_residual(system: System, statements, values, acc) -> None:
    """The system's residual against h - M_RR a (`values`: h, M_RR and the residual, reduced) at
    one state and a (the parameters at their defaults): a residual that is not the mass form's
    would make a wrong Jacobian, and wrong exponents, without a sign. Where the point does not
    evaluate to finite numbers (a logarithm's domain, say) nothing is told apart."""
    rng = random.Random(0)
    point = {p.symbol: sp.Float(p.default) for p in system.parameters}
    for symbol, e in system.derived:
        point[symbol] = e.xreplace(point)
    point[system.time] = sp.Float(rng.uniform(0.1, 0.9))
    point.update({x: sp.Float(rng.uniform(0.1, 0.9)) for x in [*system.states, *acc]})
    read = _read_by(statements, values)
    for symbol, e in statements:
        if symbol in read:
            point[symbol] = e.xreplace(point)
    nr = len(acc)
    try:
        h, m, r = ([complex(e.xreplace(point)) for e in part] for part in (values[:nr], values[nr:-nr], values[-nr:]))
    except (TypeError, ValueError):
        return
    a = [complex(point[x]) for x in acc]
    for i in range(nr):
        expected = h[i] - sum(m[i * nr + j] * a[j] for j in range(nr))
        scale = 1 + abs(h[i]) + sum(abs(m[i * nr + j] * a[j]) for j in range(nr))
        if cmath.isfinite(expected) and cmath.isfinite(r[i]) and abs(r[i] - expected) > 1e-9 * scale:
            raise SystemDefinitionError(
                f"residual row {i} is {r[i].real:.12g} at a test point where rhs - M y' is {expected.real:.12g}: each "
                "residual row must be its solved row's rhs - sum_s M_rs y'_s (y' = rhs on the other rows)"
            )


def _ldl_factor(nr: int, declare) -> list[str]:
    """M_RR = L D L^T without pivots, unrolled: a symmetric M (a mechanical system's positive
    definite inertia) needs half the LU's work and no search, swap or loop. L's entries _L{i}_{j},
    the pivots _D{j} and their reciprocals _R{j}, and _spd: whether every pivot is finite and not
    zero; where one is not (a symmetric M whose leading minor vanishes, or an overflow) the
    pivoting LU of runtime/solve.pxi factors _m instead. The same text in Cython and Python
    (`declare` aside): x - x == 0.0 is x's finiteness test without a function, and a zero pivot's
    reciprocal is 0.0 rather than Python's ZeroDivisionError."""
    out = []
    for j in range(nr):
        out += [f"{declare(f'_V{j}_{k}')} = _L{j}_{k}*_D{k}" for k in range(j)]
        dot = " + ".join(f"_L{j}_{k}*_V{j}_{k}" for k in range(j))
        out.append(wrap(declare(f"_D{j}"), f"_m[{j * nr + j}]" + (f" - ({dot})" if dot else ""), 4))
        out.append(f"{declare(f'_R{j}')} = (1.0/_D{j} if _D{j} != 0.0 else 0.0)")
        for i in range(j + 1, nr):
            dot = " + ".join(f"_L{i}_{k}*_V{j}_{k}" for k in range(j))
            entry = f"(_m[{i * nr + j}] - ({dot}))" if dot else f"_m[{i * nr + j}]"
            out.append(wrap(declare(f"_L{i}_{j}"), f"{entry}*_R{j}", 4))
    ok = " and ".join(f"_D{j} != 0.0 and _D{j} - _D{j} == 0.0" for j in range(nr))
    return [*out, wrap(declare("_spd"), ok, 4), "if not _spd:", f"    _mass_factor(_m, {nr}, _piv)"]


def _ldl_solve(nr: int, array: str, cols, indent: int = 4) -> list[str]:
    """Solve M_RR X = B in place on the row-major nr x `cols` array (`cols` a number or the name
    of one): with _ldl_factor's factors where they held (L, then D, then L^T, unrolled; a loop
    over the columns named k), else with the pivoting LU's. `indent`: the block's."""
    at = (lambda r: f"{array}[{r}]") if cols == 1 else (lambda r: f"{array}[{r}*{cols} + k]")
    inner = indent + (4 if cols == 1 else 8)
    body = [
        wrap(at(i), f"{at(i)} - ({' + '.join(f'_L{i}_{k}*{at(k)}' for k in range(i))})", inner) for i in range(1, nr)
    ]
    body += [f"{at(i)} = {at(i)}*_R{i}" for i in range(nr)]
    body += [
        wrap(at(i), f"{at(i)} - ({' + '.join(f'_L{k}_{i}*{at(k)}' for k in range(i + 1, nr))})", inner)
        for i in reversed(range(nr - 1))
    ]
    if cols != 1:  # a wrapped line's continuation lines are already at their depth (`inner`)
        body = [f"for k in range({cols}):", *("    " + line for line in body)]
    return ["if _spd:", *("    " + line for line in body), "else:", f"    _mass_apply(_m, {nr}, _piv, {array}, {cols})"]
