"""The printed recipe as a slow flow: the paper-variant kernels with every coefficient the printed
formulas give (typos included; an ambiguous text read as the audit's verdict reads it), so the
paper's own algebra can be mapped like a derived slow flow (`map --variant printed`, and the third
slow-flow variant beside Fig. 2/4 in `make figures`)."""

from __future__ import annotations

import cmath
import hashlib
import json
from functools import cached_property

import numpy as np
import sympy as sp

from robochaos.base.errors import ParameterError
from robochaos.runtime.model import Model, load_slow_flow

from . import compare, consequences, derived, run

CONTROLLERS = {"pd": "pd", "model_based": "model"}  # the registry's names -> the transcriptions (run.PRINTED)

_MODULES = [{"sqrt": cmath.sqrt, "exp": cmath.exp, "sin": cmath.sin, "cos": cmath.cos, "log": cmath.log}, "math"]


class Recipe:
    """The printed formulas compiled once for complex double precision, in dependency order (the
    audit's compare.printed_recipe at 30 digits agrees with it to ~1e-13 at the Table 1 points)."""

    def __init__(self, formulas, readings: dict):
        self.expr = {f.name: f.readings[readings[f.name]] if f.name in readings else f.literal for f in formulas}
        self.order = None

    def _compile(self, known):
        pending, known, order = dict(self.expr), set(known), []
        while pending:
            ready = [n for n, e in pending.items() if all(s.name in known for s in e.free_symbols)]
            if not ready:
                raise ValueError(f"printed formulas depend on unknown terms: {sorted(pending)}")
            for n in ready:
                syms = sorted(pending.pop(n).free_symbols, key=lambda s: s.name)
                order.append((n, tuple(s.name for s in syms), sp.lambdify(syms, self.expr[n], _MODULES)))
                known.add(n)
        return order

    def __call__(self, values: dict) -> dict:
        """Every printed quantity from the printed formulas alone, the base quantities from `values`."""
        env = {k: complex(v) for k, v in values.items() if k not in self.expr}
        if self.order is None:
            self.order = self._compile(env)
        for name, args, fn in self.order:
            env[name] = complex(fn(*(env[a] for a in args)))
        return {k: env[k] for k in self.expr}


class PrintedSlowFlow(Model):
    """The paper variant's slow flow of `controller` ("pd" or "model") with the printed recipe's
    coefficients: `constants` substitutes them (the real parts, as the audit's "what the typos
    change" does where the recipe gives complex ones) into the derived constant vector."""

    def __init__(self, controller: str, readings: dict | None = None):
        base = load_slow_flow(controller, "paper")
        super().__init__(base.directory)
        self.controller, self.readings = controller, dict(readings or {})
        self.name = base.name.replace("_paper", "_printed")
        self.recipe = Recipe(run.PRINTED[controller].FORMULAS, self.readings)
        self.names = self.manifest["constants"]

    @cached_property
    def digest(self) -> str:
        """The kernels', the transcription's and the readings' content together."""
        source = run.PRINTED[self.controller].__file__
        h = hashlib.sha256(super().digest.encode())
        h.update(open(source, "rb").read())
        h.update(json.dumps(self.readings, sort_keys=True).encode())
        return h.hexdigest()

    def spec(self, portable: bool = False) -> dict:
        return {"name": self.name, "digest": self.digest, "printed recipe": self.controller}

    def constants(self, values: dict | None = None) -> np.ndarray:
        return self._printed(super().constants(values))

    def constants_uncompiled(self, values: dict | None = None) -> np.ndarray:
        return self._printed(super().constants_uncompiled(values))

    def _printed(self, c: np.ndarray) -> np.ndarray:
        """The derived vector with the printed recipe's coefficients in place of the derived ones."""
        d = dict(zip(self.names, c.tolist()))
        if self.controller == "model":  # eq. 28's names need the paper's split of the cross and forcing terms
            d.update(derived.paper_split(d))
        printed = consequences.printed_constants(self.controller, d, self.recipe(d))
        out = c.copy()
        for k, v in printed.items():
            out[self.names.index(k)] = v
        return out


def audit_readings(controller: str) -> dict:
    """How the audit reads each ambiguous printed text (compare.stated_readings of its verdicts):
    seconds of work, which `make figures` takes from the audit it has just run instead."""
    return compare.stated_readings(
        run.PRINTED[controller].FORMULAS, run.verdicts(run.audit_points(controller), controller=controller)
    )


def printed_slow_flow(name: str, readings: dict | None = None) -> PrintedSlowFlow:
    """The printed recipe's slow flow of a built-in robot (`variant="printed"`), the texts read as the
    audit reads them unless `readings` is given."""
    from robochaos.runtime import registry

    entry = registry.entry(name)["name"]
    if entry not in CONTROLLERS:
        raise ParameterError(f"the printed recipe is transcribed for {', '.join(CONTROLLERS)} only, got {name!r}")
    controller = CONTROLLERS[entry]
    return PrintedSlowFlow(controller, audit_readings(controller) if readings is None else readings)
