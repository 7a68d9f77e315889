"""The limited decrab's heading alignment (``autopilot.lateral.decrab_align_height_ft``,
beyond the paper): the envelope approaches slip at most a few degrees toward the runway
heading (the transport 1 deg from 150 ft, the F-16 3 deg from 100 ft), so in a strong
crosswind they arrived with the drift less that slip as crab, and the main gear, rolling
along the heading, carried them across the runway while the rudder took the crab out. From
6 ft the limit is lifted and the rudder holds the runway heading: the last 1.5-2 s are too
short for the slip to carry the aircraft far downwind or the dihedral to roll it far.
Flown, with the alignment and without it, on members of the campaigns (seed 2026, moderate
turbulence): the transport's 774, whose rollout left the centreline by more than 27 ft (a
24-kt crosswind with a 9.5-kt tailwind), and the F-16's 597, its campaign's hardest bank at
touchdown (a 10.7-kt crosswind)."""

import pytest
from flight_variant import campaign_members

from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR as ROOT
from autoland.sim.build import simulate
from autoland.spec_defaults import LATERAL_OFFSET_MAX_FT

#: aircraft: the member flown
MEMBERS = {"transport": 774, "f16": 597}


def _design(aircraft: str):
    return ROOT / "scenarios" / aircraft / "envelope_mc.yaml"


def _both(aircraft: str, tmp_path_factory) -> dict:
    member, out = MEMBERS[aircraft], {}
    for name, height in (("aligned", "6.0"), ("limited", "null")):
        body = f"autopilot:\n  lateral: {{decrab_align_height_ft: {height}}}\n"
        tmp = tmp_path_factory.mktemp(f"{aircraft}_{name}")
        sc = campaign_members(tmp, _design(aircraft), body, [member])[member]
        run = simulate(sc)
        assert run.status == "ok", run.reason
        out[name] = run
    return out


@pytest.fixture(scope="module")
def transport(tmp_path_factory):
    return _both("transport", tmp_path_factory)


@pytest.fixture(scope="module")
def f16(tmp_path_factory):
    return _both("f16", tmp_path_factory)


def _on_the_runway(run):
    ts = run.timeseries
    return ts[ts.phase.isin(["touchdown", "rollout"]).to_numpy()]


def test_the_envelope_approaches_align_from_6_ft_and_the_designs_of_record_do_not():
    for aircraft, record in (("transport", "autoland_jsbsim"), ("f16", "landing_jsbsim")):
        assert load_scenario(_design(aircraft)).autopilot.lateral.decrab_align_height_ft == 6.0
        own = load_scenario(ROOT / "scenarios" / aircraft / f"{record}.yaml")
        assert own.autopilot.lateral.decrab_align_height_ft is None
        assert own.autopilot.lateral.decrab_sideslip_max_deg is not None


@pytest.mark.parametrize("aircraft", sorted(MEMBERS))
def test_the_alignment_takes_crab_out_before_the_wheels_touch(aircraft, request):
    run = request.getfixturevalue(aircraft)
    crab = {k: abs(r.touchdown["crab_deg"]) for k, r in run.items()}
    assert crab["limited"] > 6.0, crab                   # measured 7.1 deg (F-16 7.0)
    assert crab["aligned"] < crab["limited"] - 1.5, crab  # 4.7 (5.1)


def test_the_transports_rollout_stays_on_the_centreline(transport):
    run = transport
    y_ft = {k: float(_on_the_runway(r).y_ft.abs().max()) for k, r in run.items()}
    assert y_ft["limited"] > LATERAL_OFFSET_MAX_FT, y_ft              # measured 31.4 ft
    assert y_ft["aligned"] < LATERAL_OFFSET_MAX_FT - 4.0, y_ft        # 21.7
    assert abs(run["aligned"].touchdown["bank_deg"]) < 2.0, run["aligned"].touchdown


def test_the_f16s_wings_come_nearer_level(f16):
    run = f16
    bank = {k: abs(r.touchdown["bank_deg"]) for k, r in run.items()}
    assert bank["limited"] > 4.5, bank                   # measured 4.9 deg, the limit 5
    assert bank["aligned"] < bank["limited"] - 1.0, bank  # 3.5
