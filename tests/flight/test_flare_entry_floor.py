"""The sink-rate flare's floor at its entry attitude (``guidance.flare.pitch_min_entry_deg``,
beyond the paper): the attitude command never falls below the attitude the flare started
at. In moderate turbulence the path FLC's rate term answers a quick fall of the sink (a
gust's lift) by pushing the nose down; near the runway, before a downdraft or (the F-16,
below 5 ft) with the hold keeping the command from rising again, the aircraft then flew
into the runway under its approach attitude. Flown, with the floor and without it, on the
members of the campaigns (seed 2026, moderate turbulence) that landed hard that way: the
F-16's member 230 (a 20-kt headwind) and the transport's member 553 (a 6-kt downdraft at
13 ft). The F-16's envelope approach flies it; the transport's does not: on its campaigns
it changed no verdict, and it keeps a float from being flown out (the last test)."""

import math

import numpy as np
import pytest
from flight_variant import campaign_members, lift_as_chosen

from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR as ROOT
from autoland.sim.build import simulate

#: aircraft: (its envelope campaign, the member, its class's touchdown sink rate [ft/s])
CASES = {"f16": ("f16", 230, 10.0), "transport": ("transport", 553, 6.0)}


def _design(aircraft: str):
    return ROOT / "scenarios" / CASES[aircraft][0] / "envelope_mc.yaml"


def _member(tmp_path, aircraft: str, floor: str):
    member = CASES[aircraft][1]
    # the transport's member as it was chosen: its flare one time constant at every speed
    body = f"guidance:\n  flare: {{pitch_min_entry_deg: {floor}, ground_speed_ref_kt: null}}\n"
    sc = campaign_members(tmp_path, _design(aircraft), body, [member])[member]
    if aircraft == "transport":
        sc = lift_as_chosen(sc)        # and its direct lift's rate scaling as it was
    run = simulate(sc)
    assert run.status == "ok", run.reason
    return run


@pytest.fixture(scope="module", params=sorted(CASES))
def runs(request, tmp_path_factory):
    a = request.param
    return a, {k: _member(tmp_path_factory.mktemp(f"{a}_{k}"), a, v)
               for k, v in (("floor", "0.0"), ("free", "null"))}


def _flare(run):
    ts = run.timeseries
    return ts[(ts.phase == "flare").to_numpy()]


def test_the_f16s_envelope_approach_flies_the_floor_and_the_transports_does_not():
    assert load_scenario(_design("f16")).guidance.flare.pitch_min_entry_deg == 0.0
    assert load_scenario(_design("transport")).guidance.flare.pitch_min_entry_deg is None


def test_the_command_never_falls_below_the_entry_attitude(runs):
    _, run = runs
    fl = _flare(run["floor"])
    entry_rad = fl.theta_rad.iloc[0]
    below_deg = math.degrees((fl.theta_cmd_rad - entry_rad).min())
    assert below_deg >= -1e-9, below_deg
    # the floor acts: the command sits on it for part of the flare
    assert np.sum(np.isclose(fl.theta_cmd_rad, entry_rad, rtol=0.0, atol=1e-12)) > 10
    # without the floor the path loop took the command well under the entry attitude
    free = _flare(run["free"])
    assert math.degrees((free.theta_cmd_rad - free.theta_rad.iloc[0]).min()) < -1.0


def test_the_floor_keeps_the_touchdown_inside_the_class_sink_rate(runs):
    aircraft, run = runs
    limit = CASES[aircraft][2]
    sink = {k: r.touchdown["sink_rate_fps"] for k, r in run.items()}
    assert sink["free"] > limit, sink
    assert sink["floor"] < limit - 1.0, sink


def test_on_the_transport_the_floor_lengthens_a_float(tmp_path):
    # the float of tests/flight/test_flare_pitch_rate.py: 7.7 ft after a 9-kt gust from
    # behind (cg 0.40, seed 4242, member 61); the design flies it out by lowering the nose
    # under the entry attitude, which the floor does not allow
    from flight_variant import PATH_GAIN_200, STANDARD_DAY

    body = (PATH_GAIN_200 + "monte_carlo:\n  runs: 200\n  seed: 4242\n  dispersions:\n"
            "    plant.cg_frac_cbar: {uniform: null, choice: [0.40]}\n" + STANDARD_DAY)
    x_ft = {}
    for floor in ("0.0", "null"):
        flare = f"guidance:\n  flare: {{pitch_min_entry_deg: {floor}}}\n"
        sc = campaign_members(tmp_path, _design("transport"), flare + body, [61])[61]
        x_ft[floor] = simulate(lift_as_chosen(sc)).touchdown["x_ft"]
    assert x_ft["null"] < 2600.0, x_ft                      # measured 2692 with the floor
    assert x_ft["0.0"] > x_ft["null"] + 100.0, x_ft
