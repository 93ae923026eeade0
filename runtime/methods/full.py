"""`full`: the largest Lyapunov exponent of the full equations from the chosen start (rest by
default, as `lyap`), the system's errors (the tracking error of a robot) on the attractor, and the
stable orbit the run ends on: a neighbour's seed where a point looks chaotic (runtime/seeding.py,
verdict rule 4 of runtime/lyapunov.py: chaotic_or_transient)."""

from __future__ import annotations

from .. import endings, keys
from ..lyapunov import COEXISTING
from .base import CLASSES, Field, PointMethod, element, per_time, rate, timed
from .exponent import MapLyapunovSettings, block_fields, largest_exponent

# full_orbit_source: where the recorded orbit comes from
NO_ORBIT, OWN_ORBIT, NEIGHBOUR_ORBIT = 0, 1, 2
CHAOTIC = CLASSES.index("chaotic")


class Full(PointMethod):
    name = "full"
    prefix = "full"
    model = "full"
    settings = MapLyapunovSettings
    description = "the largest Lyapunov exponent of the full equations from --start"
    seeded = True

    def fields(self, model, settings: dict) -> list[Field]:
        time = model.units.get(model.manifest["time"], "1")
        return [
            Field("full_class", "c", "full-equation verdict"),
            Field("full_status", "s", "full-equation outcome"),
            Field("full_lambda1", "f", rate(model, "largest Lyapunov exponent of the full equations"), per_time(model)),
            *block_fields("full", model),
            *[
                element(
                    "full_track",
                    (n,),
                    f"largest |{n}| after the transient (the tracking error of a robot: {n}_d - {n})",
                    model.units.get(n, "1"),
                )
                for n in model.error_names
            ],
            Field("full_orbit_period", "i", "k of the stable period-k orbit recorded (0: none)"),
            Field(
                "full_orbit_source",
                "i",
                "where that orbit comes from: 0 none, 1 the point's own run (it ends on it or reaches it), "
                "2 a neighbour's orbit continued to the point beside a chaotic-looking run (chaotic_or_transient)",
            ),
            Field(
                "full_orbit_lambda1",
                "f",
                rate(model, "that orbit's largest Floquet exponent ln|mu1| / (k T)"),
                per_time(model),
            ),
            Field("full_orbit_time", "f", timed(model, "the time of the orbit's recorded state"), time),
            *[
                element("full_orbit_state", (s,), f"the orbit's {s} at full_orbit_time", model.units.get(s, "1"))
                for s in model.states
            ],
            Field(
                "full_seed_round",
                "i",
                "the last round in which a chaotic-looking point sought a stable orbit from its neighbours' (0: never)",
            ),
        ]

    def point(self, model, params, start, settings, **context) -> dict:
        return full_point(model, params, start, settings)

    def offers(self, model, rec: dict) -> list[tuple[int, dict]]:
        """(the round it was found in, 0 for the point's own run; the seed) of the stable orbit a
        point's record holds, if it holds one."""
        k = rec["full_orbit_period"]
        if k == 0:
            return []
        seed = {
            "period_multiple": k,
            "time": rec["full_orbit_time"],
            "state": [rec[keys.end_orbit_state(s)] for s in model.states],
        }
        return [((0 if rec["full_orbit_source"] == OWN_ORBIT else rec["full_seed_round"]), seed)]

    def sought(self, rec: dict) -> int | None:
        """The last round a chaotic-looking point sought an orbit from its neighbours' seeds (0:
        never); None where the point does not seek one (it is not chaotic)."""
        return rec["full_seed_round"] if rec["full_class"] == CHAOTIC else None

    def reseed(self, model, params, rec, seeds, settings, round_: int) -> dict:
        """The fields of a chaotic-looking point after Newton from its neighbours' orbits (`seeds`,
        each with this sweep's forcing "period" there): chaotic_or_transient with the orbit where one
        is stable here, else the round alone."""
        c = model.constants(params)
        orbit = endings.orbit_from_seeds(model, c, seeds, dict(settings))
        out = {"full_seed_round": round_}
        if orbit is not None:
            out.update(orbit_fields(model, orbit, NEIGHBOUR_ORBIT), full_class=CLASSES.index(COEXISTING))
        return out


def orbit_fields(model, orbit: dict, source: int) -> dict:
    """The full_orbit_* fields of a stable orbit dict (runtime/endings.py)."""
    return {
        "full_orbit_period": int(orbit["period_multiple"]),
        "full_orbit_source": source,
        "full_orbit_lambda1": float(orbit["exponents"][0]),
        "full_orbit_time": float(orbit["time"]),
        **{keys.end_orbit_state(s): float(v) for s, v in zip(model.states, orbit["state"])},
    }


def full_point(model, params, start, settings) -> dict:
    """The full equations' largest exponent from `start`, the errors on the attractor and the
    stable orbit the run ends on or reaches (full_* fields)."""
    rec: dict = {}
    res = largest_exponent(rec, "full", model, params, start, settings)
    rec.update({keys.tracking(n): v for n, v in res.tracking_error.items()} if res.status == "ok" else {})
    orbit = res.end_orbit
    if orbit is not None and orbit["stable"]:
        rec.update(orbit_fields(model, orbit, OWN_ORBIT))
    return rec
