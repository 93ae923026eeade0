"""Turn a `System` into the expressions of every kernel, common subexpressions eliminated.

The result, `KernelSource`, is plain strings and names: the templates only loop over it.
Everything here is deterministic (canonical CSE order, names sorted where order is free), so
`make derive` rewrites generated/ byte for byte.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

import sympy as sp

from .printer import KernelPrinter, PythonPrinter
from .realroot import RealRoot
from .system import System


@dataclass(frozen=True)
class Block:
    """Straight-line code: local temporaries, then assignments to outputs."""

    temps: tuple  # (name, code)
    outputs: tuple  # (lhs, code)


@dataclass(frozen=True)
class KernelSource:
    system: System
    input_hash: str
    n_params: int
    n_consts: int
    derived: Block
    derived_python: Block  # the same constants as plain Python (constants.py: no compiler needed)
    rhs: Block
    jacobian: Block
    variational: Block
    var_rows: tuple  # (row index, code of sum_j J_ij V_j) for the tangent product
    divergence: Block
    errors: Block
    starts: Block
    real_roots: bool  # the derived constants call RealRoot: the kernels carry its root finder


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
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()


def const_slots(system: System) -> dict:
    """Parameters first, then derived constants, then time_rate and forcing_period (0 for an
    autonomous system): the layout of the constant vector."""
    names = (
        [p.symbol for p in system.parameters]
        + [s for s, _ in system.derived]
        + [sp.Symbol("time_rate"), sp.Symbol("forcing_period")]
    )
    return {s: f"c[{i}]" for i, s in enumerate(names)}


def _cse_block(printer, exprs, lhs, avoid, prefix="w"):
    """CSE `exprs` (canonical order, numbered temporaries) and print them as a Block."""
    symbols = sp.numbered_symbols(prefix, exclude=avoid)
    temps, reduced = sp.cse(list(exprs), symbols=symbols, order="canonical")
    slots = dict(printer._slots)
    local = KernelPrinter({**slots, **{s: str(s) for s, _ in temps}})
    temp_code = tuple((str(s), local.doprint(e)) for s, e in temps)
    out_code = tuple((l, local.doprint(e)) for l, e in zip(lhs, reduced))
    return Block(temp_code, out_code)


def derive_kernels(system: System) -> KernelSource:
    """The expressions of every kernel kind for `system`."""
    n = len(system.states)
    slots = const_slots(system)
    dyn_slots = {**slots, system.time: "t", **{s: f"y[{i}]" for i, s in enumerate(system.states)}}
    const_printer = KernelPrinter(slots)
    printer = KernelPrinter(dyn_slots)
    avoid = set(slots) | set(dyn_slots)
    n_params = len(system.parameters)

    # derived constants: evaluated in order, each from the parameters and earlier ones
    derived_exprs = [e for _, e in system.derived] + [system.time_rate, system.period or sp.Integer(0)]
    derived, derived_python = (
        Block((), tuple((slots[s], p.doprint(e)) for s, e in zip(list(slots)[n_params:], derived_exprs)))
        for p in (const_printer, PythonPrinter(slots))
    )

    f = sp.Matrix(system.rhs)
    J = f.jacobian(sp.Matrix(system.states))
    rhs = _cse_block(printer, f, [f"dy[{i}]" for i in range(n)], avoid)
    jacobian = _cse_block(printer, J, [f"jac[{i * n + j}]" for i in range(n) for j in range(n)], avoid)

    # f and the nonzero J entries together (shared work), then a sparse tangent product
    nonzero = [(i, j) for i in range(n) for j in range(n) if J[i, j] != 0]
    var_exprs = list(f) + [J[i, j] for i, j in nonzero if J[i, j] != 1]
    var_lhs = [f"dy[{i}]" for i in range(n)] + [f"J_{i}_{j}" for i, j in nonzero if J[i, j] != 1]
    shared = _cse_block(printer, var_exprs, var_lhs, avoid)
    # the J entries are locals of the kernel: declared after the shared temporaries
    variational = Block(shared.temps + shared.outputs[n:], shared.outputs[:n])
    rows = []
    for i in range(n):
        terms = [f"V[{j}*m + k]" if J[i, j] == 1 else f"J_{i}_{j}*V[{j}*m + k]" for ii, j in nonzero if ii == i]
        rows.append((i, " + ".join(terms) if terms else "0.0"))

    divergence = _cse_block(printer, [J.trace()], ["div"], avoid)
    errors = _cse_block(printer, [e for _, e in system.errors], [f"err[{i}]" for i in range(len(system.errors))], avoid)
    start_exprs = [v for _, s in system.starts for v in s]
    starts = _cse_block(const_printer, start_exprs, [f"out[{i}]" for i in range(len(start_exprs))], avoid)

    return KernelSource(
        system=system,
        input_hash=input_hash(system),
        n_params=n_params,
        n_consts=len(slots),
        derived=derived,
        derived_python=derived_python,
        rhs=rhs,
        jacobian=jacobian,
        variational=variational,
        var_rows=tuple(rows),
        divergence=divergence,
        errors=errors,
        starts=starts,
        real_roots=any(e.has(RealRoot) for e in derived_exprs),
    )
