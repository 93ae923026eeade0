"""Turn a `System` into the expressions of every kernel, common subexpressions eliminated.

The result, `KernelSource`, is plain strings and names: the templates only loop over it. A
constant is read by name (c[C_Kp], an enum of the kernels), the derived constants are CSE'd too,
and long lines are wrapped, so a kernel reads against its derivation.
Everything here is deterministic (canonical CSE order, names sorted where order is free), so
`make derive` rewrites generated/ byte for byte.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass

import sympy as sp

from .printer import KernelPrinter, PythonPrinter
from .system import System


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
    var_div: str  # div[0] = the trace of J, from the same locals
    errors: Block
    starts: Block  # the named starts in plain Python (constants.py: an edit of one compiles nothing)
    rhs_python: Block  # f, J, (f, J) together and the errors in plain Python over floats
    jacobian_python: Block  # (equations.py: the preview's kernels)
    variational_python: Block
    errors_python: Block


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
    parts += [sp.srepr(system.derived), sp.srepr(system.rhs), sp.srepr(system.errors), sp.srepr(system.starts)]
    parts += [system.description, repr(system.state_labels), repr(system.units), sp.__version__]
    parts += [repr(system.escape)] if system.escape else []  # the hashes of systems without it unchanged
    parts += [repr(system.amplitudes)] if system.amplitudes else []
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()


def kernel_hash(system: System) -> str:
    """A content hash of what the compiled kernels compute: the states, the equations, the
    derived constants, the errors and the parameters' names in order; not their defaults, bounds,
    descriptions or units, nor the labels, starts, symmetry or escape bounds (the manifest's and
    constants.py's), so that editing those recompiles nothing."""
    parts = [system.name, sp.srepr(system.time), sp.srepr(system.states), sp.srepr(system.time_rate)]
    parts += [sp.srepr(system.period), " ".join(p.name for p in system.parameters)]
    parts += [sp.srepr(system.derived), sp.srepr(system.rhs), sp.srepr(system.errors), sp.__version__]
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


def _cse_block(printers, exprs, lhs, avoid, *, declare=frozenset(), interleave=False, indent=4):
    """CSE `exprs` once (canonical order, numbered temporaries) and print them with each of
    `printers` as a Block (a tuple of Blocks, one per printer): the temporaries, the outputs named
    in `declare` (locals of the kernel), then the other outputs. `interleave` places each
    temporary just before its first use instead (the derived constants: assigned in order, a
    temporary may read one assigned before)."""
    temps, reduced = sp.cse(list(exprs), symbols=sp.numbered_symbols("w", exclude=avoid), order="canonical")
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
    "var_div",
    "errors",
    "rhs_python",
    "jacobian_python",
    "variational_python",
    "errors_python",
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
    n = len(system.states)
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
    )
    if equations is not None:
        stage("the equations' derivation reused (unchanged)")
        parts = {
            f: tuple(v) if f == "var_rows" else v if f == "var_div" else Block(tuple(v)) for f, v in equations.items()
        }
        return KernelSource(**common, **parts)

    # derived constants: evaluated in order, each from the parameters and earlier ones
    derived_exprs = [e for _, e in system.derived] + [system.time_rate, system.period or sp.Integer(0)]
    derived_lhs = [slots[s] for s in symbols[n_params:]]
    derived, derived_python = _cse_block(
        [const_printer, PythonPrinter(slots, constants)], derived_exprs, derived_lhs, avoid, interleave=True
    )

    stage("derived constants")
    f = sp.Matrix(system.rhs)
    J = f.jacobian(sp.Matrix(system.states))
    python = PythonPrinter(dyn_slots, constants)
    both = [printer, python]
    rhs, rhs_python = _cse_block(both, f, [f"dy[{i}]" for i in range(n)], avoid)
    stage("right-hand side")
    jacobian, jacobian_python = _cse_block(both, J, [f"jac[{i * n + j}]" for i in range(n) for j in range(n)], avoid)
    stage("Jacobian")

    # f and the nonzero J entries (locals of the kernel) together (shared work), then a sparse
    # tangent product
    nonzero = [(i, j) for i in range(n) for j in range(n) if J[i, j] != 0]
    entries = [(i, j) for i, j in nonzero if J[i, j] != 1]
    locals_ = [f"J_{i}_{j}" for i, j in entries]
    variational, variational_python = _cse_block(
        both,
        list(f) + [J[i, j] for i, j in entries],
        [f"dy[{i}]" for i in range(n)] + locals_,
        avoid,
        declare=frozenset(locals_),
    )
    # the Python form returns (dy, jac) from the same locals: the same numbers as the kernel's
    ones = {(i, j) for i, j in nonzero if J[i, j] == 1}
    variational_python = Block(
        (
            *variational_python.lines,
            *(f"jac[{i * n + j}] = {'1.0' if (i, j) in ones else f'J_{i}_{j}'}" for i, j in nonzero),
        )
    )
    rows = []
    for i in range(n):
        terms = [f"V[{j}*m + k]" if J[i, j] == 1 else f"J_{i}_{j}*V[{j}*m + k]" for ii, j in nonzero if ii == i]
        rows.append(wrap(f"dV[{i}*m + k]", " + ".join(terms) if terms else "0.0", 8))

    # the trace of J from the same locals, for the divergence integral of a full spectrum (written
    # where the engine asks for it: no second kernel recomputes the Jacobian)
    stage("variational equations")
    diagonal = ["1.0" if J[i, i] == 1 else f"J_{i}_{i}" for i in range(n) if J[i, i] != 0]
    var_div = wrap("div[0]", " + ".join(diagonal) if diagonal else "0.0", 8)
    errors, errors_python = _cse_block(
        both, [e for _, e in system.errors], [f"err[{i}]" for i in range(len(system.errors))], avoid
    )
    stage("errors")

    return KernelSource(
        **common,
        derived=derived,
        derived_python=derived_python,
        rhs=rhs,
        jacobian=jacobian,
        variational=variational,
        var_rows=tuple(rows),
        var_div=var_div,
        errors=errors,
        rhs_python=rhs_python,
        jacobian_python=jacobian_python,
        variational_python=variational_python,
        errors_python=errors_python,
    )
