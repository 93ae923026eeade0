"""`attractors`: every attractor at each point of a map (runtime/attractors.py's census), beside the
one-start verdict of the full equations (its companion): how many attractors, how many chaotic,
how many sets that contract no phase volume (a conservative system's seas and tori, not counted
as attractors), the share of starts ending chaotic, on neutral orbits and undecided, the largest
exponent over what the starts end on, and what the map's start ends on.

Neighbouring points' stable orbits are seeds (runtime/seeding.py's rounds): each point records up
to ORBITS of its stable orbits' states on the section, and a point whose grid neighbour has an
orbit it lacks runs Newton from it; a stable orbit found so that is not one of the point's own is
added to its attractors (at_seeded counts them: their basins were not sampled by the starts, so
the fractions stay the starts'). A point with more stable orbits than ORBITS seeks none (it could
not tell a seed's orbit from an unrecorded one of its own).

The census runs on one thread per point (the map's backend parallelises the points), so a map's
numbers do not depend on the thread count."""

from __future__ import annotations

import math

import numpy as np

from .. import endings, keys
from ..attractors import KINDS, CensusSettings, census, start_states
from ..orbit import state_scale
from .base import ATTRACTOR_CLASSES, Field, PointMethod, element, per_time, rate

ORBITS = 4  # stable orbits recorded per point, the seeds of its neighbours
PERIODIC = ATTRACTOR_CLASSES.index("periodic")


class Census(PointMethod):
    name = "attractors"
    prefix = "at"
    model = "full"
    settings = CensusSettings
    description = "every attractor from the map's start and random starts (the census), beside the full equations"
    companions = ("full",)
    failed_class = ATTRACTOR_CLASSES.index("failed")
    seeded = True

    def fields(self, model, settings: dict) -> list[Field]:
        return [
            Field(
                "at_class",
                "a",
                "the worst kind among the sets the starts end on, attracting or not (chaotic > chaotic_transient > "
                "quasiperiodic > periodic)",
            ),
            Field("at_status", "s", "census outcome"),
            Field("at_attractors", "i", "attractors found (sets that contract phase volume)"),
            Field("at_chaotic_attractors", "i", "chaotic attractors found"),
            Field(
                "at_nonattracting",
                "i",
                "chaotic or quasiperiodic sets found that contract no phase volume (conservative; not attractors)",
            ),
            Field("at_chaotic_fraction", "f", "share of the starts that end on a chaotic set, attracting or not"),
            Field("at_chaotic_fraction_stderr", "f", "its binomial standard error"),
            Field("at_neutral_fraction", "f", "share of the starts that end on a neutral periodic orbit (a family)"),
            Field("at_undecided_fraction", "f", "share of the starts still undecided at max_samples"),
            Field("at_escaped_fraction", "f", "share of the starts that escaped (past System.escape or max_norm)"),
            Field("at_lambda1_max", "f", rate(model, "the largest exponent over the attractors"), per_time(model)),
            Field("at_start_kind", "a", "the kind of the attractor the map's start ends on (none: undecided)"),
            Field("at_start_fraction", "f", "the basin fraction of that attractor"),
            Field("at_starts", "i", "starts followed: the map's start, the system's named starts and the random ones"),
            Field("at_seeded", "i", "stable orbits found from the neighbours' orbits, not by the starts"),
            Field("at_orbits", "i", "stable periodic orbits among the attractors"),
            *orbit_fields(model),
            Field("at_seed_round", "i", "the last round in which the point sought its neighbours' orbits (0: never)"),
        ]

    def point(self, model, params, start, settings, **context) -> dict:
        """The census from the map's start first, then the named and random starts."""
        c = model.constants(params)
        _, states = start_states(model, c, None, None, settings)
        first = model.start(start, c)
        others = [y for y in states if not np.array_equal(y, first)]
        res = census(model, params, [first, *others], threads=1, **settings)
        n, atts = len(res.starts), res.attractors
        chaotic = [a for a, att in enumerate(atts) if att.kind == "chaotic"]
        share = sum(res.ends_on.count(a) for a in chaotic) / n
        own = res.ends_on[0]
        kinds = [att.kind for att in atts]
        return {
            "at_class": ATTRACTOR_CLASSES.index(max(kinds, key=KINDS.index)) if kinds else 0,
            "at_status": 0,
            "at_attractors": sum(att.attracting for att in atts),
            "at_chaotic_attractors": sum(atts[a].attracting for a in chaotic),
            "at_nonattracting": sum(not att.attracting for att in atts),
            "at_chaotic_fraction": share,
            "at_chaotic_fraction_stderr": math.sqrt(share * (1 - share) / n),
            "at_neutral_fraction": res.fates.count("neutral") / n,
            "at_undecided_fraction": res.fates.count("undecided") / n,
            "at_escaped_fraction": res.fates.count("escaped") / n,
            "at_lambda1_max": max((att.exponents[0] for att in atts), default=math.nan),
            "at_start_kind": ATTRACTOR_CLASSES.index(atts[own].kind) if own >= 0 else 0,
            "at_start_fraction": atts[own].fraction if own >= 0 else math.nan,
            "at_starts": n,
            "at_seeded": 0,
            "at_seed_round": 0,
            **recorded(model, [(att.period_multiple, att.state, 0) for att in atts if att.kind == "periodic"]),
        }

    def offers(self, model, rec: dict) -> list[tuple[int, dict]]:
        """(the round it was found in, the seed) of each stable orbit the point's record holds."""
        return [
            (round_, {"period_multiple": k, "time": 0.0, "state": state}) for k, state, round_ in orbits_of(model, rec)
        ]

    def sought(self, rec: dict) -> int | None:
        """The last round the point sought its neighbours' orbits (0: never); None where it has
        more stable orbits than it records or its census failed."""
        return None if rec["at_orbits"] > ORBITS or rec["at_class"] == self.failed_class else rec["at_seed_round"]

    def reseed(self, model, params, rec, seeds, settings, round_: int) -> dict:
        """The point's fields after Newton from its neighbours' orbits: each stable orbit found that
        is none of its own added to its attractors."""
        c = model.constants(params)
        T = model.period(c)
        tight = {
            **settings,
            "rtol": min(settings["rtol"], endings.SHOOT_RTOL),
            "atol": min(settings["atol"], endings.SHOOT_ATOL),
        }
        known = orbits_of(model, rec)
        points = [_section(model, c, np.asarray(x), k, T, tight) for k, x, _ in known]
        added = []
        for seed in seeds:
            found = endings.stable_orbit(
                model, c, np.asarray(seed["state"], dtype=float), 0.0, seed["period_multiple"], tight
            )
            if found is None:
                continue
            x0 = found[0]
            tol = settings["match_tol"] * state_scale(x0)
            if any(np.min(np.max(np.abs(P - x0), axis=1)) <= tol for P in points):
                continue
            k = endings.least_period(model, c, x0, 0.0, int(seed["period_multiple"]), tight)
            points.append(_section(model, c, x0, k, T, tight))
            added.append((k, x0.tolist(), round_))
        out = {"at_seed_round": round_}
        if added:
            out.update(
                recorded(model, [*known, *added]),
                at_seeded=rec["at_seeded"] + len(added),
                at_attractors=rec["at_attractors"] + len(added),
                at_class=max(rec["at_class"], PERIODIC),
            )
        return out


def orbit_fields(model) -> list[Field]:
    """The ORBITS slots of a point's stable orbits: period, round found, state on the section."""
    out = []
    for j in range(1, ORBITS + 1):
        for what, text in (
            ("period", f"orbit {j}'s period k (0: none)"),
            ("round", f"the round orbit {j} was found in"),
        ):
            out.append(Field(keys.census_orbit(j, what), "i", text, vector=f"at_orbit_{what}", at=(j,)))
        out += [
            element("at_orbit_state", (j, s), f"orbit {j}'s {s} at t = 0", model.units.get(s, "1"))
            for s in model.states
        ]
    return out


def recorded(model, orbits: list) -> dict:
    """The slots' fields of (k, state, round) orbits, the first ORBITS of them, and their count."""
    out: dict = {"at_orbits": len(orbits)}
    for j in range(1, ORBITS + 1):
        k, state, round_ = orbits[j - 1] if j <= len(orbits) else (0, [math.nan] * model.n, 0)
        out[keys.census_orbit(j, "period")] = int(k)
        out[keys.census_orbit(j, "round")] = int(round_)
        out.update({keys.census_orbit(j, "state", s): float(v) for s, v in zip(model.states, state)})
    return out


def orbits_of(model, rec: dict) -> list[tuple[int, list, int]]:
    """(k, state, round) of each orbit a record's slots hold."""
    return [
        (
            rec[keys.census_orbit(j, "period")],
            [rec[keys.census_orbit(j, "state", s)] for s in model.states],
            rec[keys.census_orbit(j, "round")],
        )
        for j in range(1, ORBITS + 1)
        if rec[keys.census_orbit(j, "period")] > 0
    ]


def _section(model, c, x, k: int, T: float, s: dict) -> np.ndarray:
    """The k section points of the period-k orbit through x at t = 0."""
    Y, *_ = model.kernels.integrate(c, x, T * np.arange(k), s["rtol"], s["atol"])
    return np.asarray(Y)
