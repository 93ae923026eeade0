"""`full`: the largest Lyapunov exponent of the full equations from the chosen start (rest by
default, as `lyap`), and the system's errors (the tracking error of a robot) on the attractor."""

from __future__ import annotations

from .. import keys
from .base import Field, PointMethod, element, per_time
from .exponent import MapLyapunovSettings, block_fields, largest_exponent


class Full(PointMethod):
    name = "full"
    prefix = "full"
    model = "full"
    settings = MapLyapunovSettings
    description = "the largest Lyapunov exponent of the full equations from --start"

    def fields(self, model, settings: dict) -> list[Field]:
        return [
            Field("full_class", "c", "full-equation verdict"),
            Field("full_status", "s", "full-equation outcome"),
            Field("full_lambda1", "f", "largest Lyapunov exponent of the full equations", per_time(model)),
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
        ]

    def point(self, model, params, start, settings, **context) -> dict:
        return full_point(model, params, start, settings)


def full_point(model, params, start, settings) -> dict:
    """The full equations' largest exponent from `start` and the errors on the attractor (full_* fields)."""
    rec: dict = {}
    res = largest_exponent(rec, "full", model, params, start, settings)
    rec.update({keys.tracking(n): v for n, v in res.tracking_error.items()} if res.status == "ok" else {})
    return rec
