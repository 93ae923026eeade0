"""The map tables: agreement counts and the paper's observations, on hand-made class arrays."""

import numpy as np
import xarray as xr

from robochaos.study import maps

RH, LY, CH, MA, FA = range(5)


def test_agreement_counts_each_kind_of_disagreement():
    slow = np.array([[RH, LY, CH], [CH, MA, FA]])
    full = np.array([[CH, LY, CH], [LY, LY, CH]])
    omega2 = np.array([[0.5, 0.5, 1.01], [0.97, 0.5, 1.0]])
    omega = np.stack([np.full_like(omega2, 0.3), omega2], axis=-1)  # (Kp, Kv, mode)
    a = maps.agreement({"sf_class": slow, "full_class": full, "sf_omega": omega})
    assert a["points"] == 6
    assert (a["slowflow_chaotic"], a["full_chaotic"], a["both_chaotic"]) == (2, 3, 1)
    assert (a["slowflow_stable"], a["slowflow_stable_rh"], a["full_stable"], a["both_stable"]) == (2, 1, 3, 1)
    assert a["chaos_missed_by_slowflow"] == 1 and a["chaos_only_in_slowflow"] == 1
    assert a["slowflow_other"] == 2 and a["full_other"] == 0
    assert a["slowflow_chaotic_near_singular"] == 2  # (0, 2) at 1.01 and (1, 0) at 0.97


KP, KV = (10.0, 50.0, 100.0), (1.0, 10.0)


def _maps(d2, d4, zoomed=None):
    """Fig. 2 and Fig. 4 Datasets holding the same classes as sf_class and full_class."""
    f2 = xr.Dataset(
        {k: (("Omega", "Kp", "Kv"), d2) for k in ("sf_class", "full_class")},
        coords={"Omega": list(maps.FIG2_OMEGAS), "Kp": list(KP), "Kv": list(KV)},
    )
    f4 = xr.Dataset(
        {k: (("e", "Kp", "Kv"), d4) for k in ("sf_class", "full_class")},
        coords={"e": list(maps.FIG4_ES), "Kp": list(KP), "Kv": list(KV)},
    )
    return maps.observations([("slow flow", f2, f4, "sf_class"), ("full equations", f2, f4, "full_class")], zoomed)


def test_panels_split_a_map_by_its_outer_axis():
    d = np.arange(6 * 3 * 2).reshape(6, 3, 2)
    ds = xr.Dataset(
        {"sf_class": (("Omega", "Kp", "Kv"), d)},
        coords={"Omega": list(maps.FIG2_OMEGAS), "Kp": list(KP), "Kv": list(KV)},
    )
    ps = maps.panels(ds)
    assert [t for t, _ in ps] == [f"Ω = {om:g}" for om in maps.FIG2_OMEGAS]
    assert all(np.array_equal(p["sf_class"], d[k]) for k, (_, p) in enumerate(ps))


def test_observations_follow_the_stated_boxes():
    d2 = np.full((6, 3, 2), RH)
    for a, om in enumerate(maps.FIG2_OMEGAS):
        if om <= 2.0:
            d2[a, 1, 0] = CH  # Kp 50, Kv 1: inside the box
    d2[0, 0, 1] = CH  # Omega 0.2: also (Kp, Kv) = (10, 10), so the mean Kp falls with Omega
    d4 = np.full((4, 3, 2), RH)
    d4[0, 1, 0] = d4[1, 1, 0] = CH  # e = -0.9, -0.8
    obs = _maps(d2, d4)

    def got(words, method="slow flow"):
        return [o["reproduced"] for o in obs if words in o["observation"] and o["method"] == method]

    assert got("chaos for low Kv") == ["no"]  # Omega 0.2 has a chaotic point at Kv 10, outside the box
    assert got("no chaos at any gains", "full equations") == ["yes"]
    assert got("moves to lower Kp") == ["yes"]
    assert got("chaos only for e < -0.6") == ["yes"]
    d4[3, 2, 1] = CH  # chaos at e = -0.3 breaks the last observation
    d2[5, 0, 0] = CH  # and at Omega = 8 the second
    d2[0, 0, :] = [CH, CH]
    obs = _maps(d2, d4)
    assert [o["reproduced"] for o in obs if "e < -0.6" in o["observation"]] == ["no", "no"]
    assert [o["reproduced"] for o in obs if "Ω >= 8" in o["observation"]] == ["no", "no"]


def test_the_low_omega_band_is_judged_at_every_omega_on_the_scaled_gains():
    """The claim of chaos at low Kv, mid-range Kp, Omega <= 2 holds only where every Omega <= 2 of the grids
    has chaos in the box scaled as the equations scale the gains (Kp (Omega/2)^2, Kv Omega/2): the
    Fig. 2 grid's chaos at Omega = 2 alone does not decide it (the report said yes on it); the zoom
    windows, which follow the band to each Omega, do (an Omega between two windows by eq. 9 the
    reference window's)."""
    d2 = np.full((6, 3, 2), RH)
    d2[list(maps.FIG2_OMEGAS).index(2.0), 1, 0] = CH  # (50, 1) at Omega = 2 only
    d4 = np.full((4, 3, 2), RH)
    band = "chaos for low Kv"

    def got(zoomed):
        obs = _maps(d2, d4, zoomed)
        return [o["reproduced"] for o in obs if band in o["observation"] and o["method"] == "full equations"]

    low = [om for om in maps.FIG2_OMEGAS if om <= 2.0]
    assert got(None) == ["no"]
    assert got({"full equations": {om: (3, 50.0 * (om / 2) ** 2, 12, 12) for om in low}}) == ["yes"]
    assert got({"full equations": {om: (0 if om == 0.5 else 3, None, 0, 12) for om in low}}) == ["no"]
    # the job zooms at the lowest Omega and 2 only: in between the reference window's, by eq. 9
    assert got({"full equations": {om: (3, None, 12, 12) for om in (0.2, 2.0)}}) == ["yes"]
    assert got({"full equations": {0.2: (3, None, 0, 12), 2.0: (0, None, 0, 12)}}) == ["no"]
