"""Every unit a result file writes is a valid UDUNITS-2 string (cf-units parses it): rates per the
system's declared time unit, or `1` per unit of a dimensionless time with the time named in the
long name (`1/tau` does not parse, and `1/t` reads as per tonne); times in the time's unit."""

from __future__ import annotations

import json

import cf_units
import numpy as np
import pytest

import robochaos


def units_of(ds) -> dict[str, str]:
    """Every `units` attribute of a Dataset's variables and coordinates, and their per-element units."""
    found = {}
    for name, v in {**ds.coords, **ds.data_vars}.items():
        if "units" in v.attrs:
            found[str(name)] = str(v.attrs["units"])
        for element, unit in json.loads(v.attrs.get("units_by_element", "{}")).items():
            found[element] = unit
    return found


def assert_udunits(ds):
    bad = {}
    for name, unit in units_of(ds).items():
        try:
            cf_units.Unit(unit)
        except ValueError as exc:
            bad[name] = f"{unit!r}: {exc}"
    assert not bad, bad


def test_a_robots_map_writes_valid_units_and_names_tau():
    ds = robochaos.chaos_map("pd", {"Kp": [40, 54], "Kv": [1, 4]}, method="both", t_end=300.0, transient=50.0)
    assert_udunits(ds)
    assert ds.full_lambda1.attrs["units"] == "1" and ds.full_lambda1.attrs["long_name"].endswith("per unit of tau")
    assert ds.full_stop_time.attrs["units"] == "1" and "(in tau)" in ds.full_stop_time.attrs["long_name"]
    assert cf_units.Unit(ds.Kp.attrs["units"]) == cf_units.Unit("kg m2 s-2 rad-1")  # N m/rad


def test_a_system_whose_time_is_in_seconds_writes_rates_per_second(user_model):
    """A time unit declared (Duffing's t in s, here by a system built in the test) makes the rates s-1."""
    import sympy as sp

    t, x, v = sp.symbols("t x v", real=True)
    c = sp.Symbol("c", real=True)
    system = robochaos.System(
        name="damped_units",
        time=t,
        states=(x, v),
        parameters=(robochaos.Parameter(c, 0.2, "damping", units="s-1"),),
        rhs=(v, -x - c * v + sp.cos(t)),
        period=2 * sp.pi,
        units={"t": "s", "x": "m", "v": "m/s"},
    )
    ds = robochaos.chaos_map(system, {"c": [0.1, 0.2]}, t_end=200.0, transient=50.0)
    assert_udunits(ds)
    assert ds.full_lambda1.attrs["units"] == "s-1" and "per unit" not in ds.full_lambda1.attrs["long_name"]
    assert ds.full_stop_time.attrs["units"] == "s" and cf_units.Unit(ds.c.attrs["units"]) == cf_units.Unit("1/s")
    run = robochaos.trajectory(system, np.linspace(0, 10, 11), {"c": 0.2})
    tr = run.to_xarray(robochaos.poincare_section(system, {"c": 0.2}, periods=3))
    assert_udunits(tr)
    assert tr.time.attrs["units"] == "s" and tr.v.attrs["units"] == "m/s"


@pytest.mark.parametrize("what", ["continuation", "orbit", "lyapunov", "trajectory", "fixed_points"])
def test_every_result_file_writes_valid_units(what):
    if what == "continuation":
        ds = robochaos.continuation("pd", "Kv", (3.0, 2.8), {"Kp": 54}).to_xarray()
    elif what == "fixed_points":
        ds = robochaos.continuation(
            "examples/duffing.py", "Omega", (0.9, 1.0), {"F": 0.1}, kind="fixed_point"
        ).to_xarray()
    elif what == "orbit":
        orb = robochaos.orbit("pd", {"Kp": 54, "Kv": 4})
        ds = orb.to_xarray(robochaos.orbit_path("pd", orb))
    elif what == "lyapunov":
        ds = robochaos.lyapunov("pd", {"Kp": 54, "Kv": 4}, t_end=300.0).to_xarray()
    else:
        ds = robochaos.trajectory("pd", np.linspace(0, 10, 11), {"Kp": 54}).to_xarray()
    assert units_of(ds)
    assert_udunits(ds)
