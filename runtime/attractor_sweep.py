"""Attractors continued along one parameter, with their basin fractions: the census
(runtime/attractors.py) at each value, its starts the same seeded random states in the box plus the
attractors of the value before, each seeded from a state on it. An attractor continues one of the
value before where the seed from that one ends on it and it is of the same family (a period-k
orbit stays one of period k, a chaotic set a chaotic set: a period-1 orbit that doubles, or breaks
into chaos, ends there and its successors are born); a periodic orbit is followed the way
continuation follows it, from its own point, and a chaotic set from a point on it. Where two
seeds end on one attractor, the one that got there first continues (the other's attractor is gone:
its seed had to travel, as a start past a fold does) and the other ends there; an attractor no
seed reached is born. Attractors.jl's global continuation matches attractors by distance
between consecutive values instead; seeding follows an orbit through a drift larger than its own
neighbourhood, and says where one is lost."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass

import numpy as np

from ..base.provenance import versions
from .attractors import KINDS, Census, CensusSettings, census, start_states
from .model import Model, ParameterError


@dataclass
class AttractorSweep:
    system: str
    name: str  # the parameter swept
    values: list
    params: dict  # the fixed parameters
    censuses: list  # a Census per value
    ids: list  # per value, the identity of each of its census's attractors
    seeded: list  # per value, the identity each seed start came from (its census's last starts)

    @property
    def identities(self) -> int:
        return 1 + max((i for ids in self.ids for i in ids), default=-1)

    def fractions(self) -> np.ndarray:
        """(values, identities): each identity's basin fraction at each value (NaN where absent),
        counting the random starts only, so that the seeds do not weigh."""
        out = np.full((len(self.values), self.identities), math.nan)
        for v, (res, ids, seeds) in enumerate(zip(self.censuses, self.ids, self.seeded)):
            ends = res.ends_on[: len(res.ends_on) - len(seeds)]
            for a, i in enumerate(ids):
                out[v, i] = ends.count(a) / len(ends)
        return out

    def to_xarray(self):
        """Per value and identity: present, kind (CF flags), period multiple, lambda1, basin
        fraction with its binomial standard error, a state on it; per value the number of attractors."""
        import xarray as xr

        n, m = len(self.values), self.identities
        shape = (n, m)
        kind, period, lam = np.full(shape, -1), np.zeros(shape, dtype=int), np.full(shape, math.nan)
        state = np.full((*shape, len(self.censuses[0].state_names)), math.nan)
        for v, (res, ids) in enumerate(zip(self.censuses, self.ids)):
            for att, i in zip(res.attractors, ids):
                kind[v, i] = KINDS.index(att.kind)
                period[v, i] = att.period_multiple or 0
                lam[v, i] = att.exponents[0]
                state[v, i] = att.state
        most = max((len(a.points) for res in self.censuses for a in res.attractors), default=0)
        points = np.full((n, m, most, state.shape[-1]), math.nan)
        for v, (res, ids) in enumerate(zip(self.censuses, self.ids)):
            for att, i in zip(res.attractors, ids):
                points[v, i, : len(att.points)] = np.asarray(att.points, dtype=float)
        frac = self.fractions()
        starts = len(self.censuses[0].ends_on) - len(self.seeded[0])
        return xr.Dataset(
            {
                "present": (("value", "identity"), np.isfinite(frac).astype(np.int8)),
                "kind": (
                    ("value", "identity"),
                    kind,
                    {"flag_values": list(range(-1, len(KINDS))), "flag_meanings": " ".join(("absent", *KINDS))},
                ),
                "period_multiple": (("value", "identity"), period),
                "lambda1": (("value", "identity"), lam),
                "fraction": (("value", "identity"), frac, {"long_name": "basin fraction of the random starts"}),
                "fraction_stderr": (("value", "identity"), np.sqrt(frac * (1 - frac) / starts)),
                "attractor_state": (("value", "identity", "state"), state),
                "points": (
                    ("value", "identity", "point", "state"),
                    points,
                    {"long_name": "each attractor's section points (NaN past its own count, or where absent)"},
                ),
                "attractors": ("value", np.array([len(ids) for ids in self.ids])),
            },
            coords={
                "value": np.asarray(self.values, dtype=float),
                "identity": np.arange(m),
                "state": self.censuses[0].state_names,
            },
            attrs={
                "title": f"robochaos attractors along {self.name}: {self.system}",
                "robochaos_result": "attractors_along",
                "system": self.system,
                "parameter": self.name,
                "parameters": json.dumps(self.params),
                "settings": json.dumps(self.censuses[0].settings),
                "versions": json.dumps(versions()),
            },
        )

    def plot(self, path, state: str | None = None, diagram=None):
        """Each identity's section points over the parameter, over the stroboscopic diagram
        `diagram` (a strobe map Dataset over the same parameter) where one is given, each
        identity's basin fraction beneath (runtime/plots/attractors.py, from `to_xarray()`),
        written to `path`."""
        from . import plots

        fig = plots.attractors.draw(self.to_xarray(), state, diagram)
        plots.save(fig, path)
        return fig


def sweep_values(values, name: str) -> list[float]:
    """The values of a sweep, in order: a sequence, `FROM:TO:COUNT` (either way: a sweep from the
    stable end runs down) or `a,b,c`."""
    if not isinstance(values, str):
        return [float(v) for v in np.atleast_1d(values)]
    parts = values.split(":")
    try:
        if len(parts) == 3 and parts[2].strip().isdigit():
            return np.linspace(float(parts[0]), float(parts[1]), int(parts[2])).tolist()
        if len(parts) == 1:
            return [float(v) for v in values.split(",")]
    except ValueError:
        pass
    raise ParameterError(f"{name} = {values!r}: give FROM:TO:COUNT (either way) or a,b,c")


def attractors_along(
    model: Model,
    name: str,
    values,
    params: dict | None = None,
    *,
    box: dict | None = None,
    threads: int | None = None,
    progress: bool = False,
    **settings,
) -> AttractorSweep:
    """The census at each of `values` of parameter `name` (the others `params`), each attractor's
    identity continued from the value before (module doc)."""
    if name not in model.parameter_names:
        raise ParameterError(f"{name} is not a parameter of {model.name} ({', '.join(model.parameter_names)})")
    values = sweep_values(values, name)
    if len(values) < 2:
        raise ParameterError(f"attractors along {name} need two values or more, got {len(values)}")
    s = CensusSettings.of(settings).as_dict()
    fixed = dict(params or {})
    censuses, ids, seeded = [], [], []
    previous: list = []  # (identity, a state on it, its time) of the value before
    count = 0
    for v in values:
        p = {**fixed, name: v}
        c = model.constants(p)
        _, starts = start_states(model, c, None, box, s)
        seeds = [model.start(x, c) for _, x, _ in previous]
        res: Census = census(model, p, [*starts, *seeds], threads=threads, progress=progress, **s)
        mine: list[int | None] = [None] * len(res.attractors)
        arrivals = sorted(  # the seed that reaches its attractor first continues it (module doc)
            (res.transient[len(starts) + k], identity, res.ends_on[len(starts) + k], family)
            for k, (identity, _, family) in enumerate(previous)
        )
        for _, identity, a, family in arrivals:
            if a >= 0 and mine[a] is None and _family(res.attractors[a]) == family:
                mine[a] = identity
        for a in range(len(mine)):
            if mine[a] is None:
                mine[a], count = count, count + 1
        censuses.append(res)
        ids.append(mine)
        seeded.append([identity for identity, _, _ in previous])
        previous = sorted(((i, att.state, _family(att)) for att, i in zip(res.attractors, mine)), key=lambda e: e[0])
    return AttractorSweep(model.name, name, values, fixed, censuses, ids, seeded)


def _family(att) -> tuple:
    """What an attractor must stay to keep its identity: a period-k orbit one of period k, an
    equilibrium one, a chaotic set (transient or not) a chaotic set, a torus a torus."""
    return ("chaotic", None) if att.kind.startswith("chaotic") else (att.kind, att.period_multiple)
