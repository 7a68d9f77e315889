"""The transport's direct lift answers the vertical acceleration a gust gives, not only the
sink error it leaves (beyond the paper; ``autopilot.flare.lift`` on its envelope approach).

The lift FLC's second input is the rate of the flare's sink-rate error e = -(h + aim)/tau -
h_dot, low-passed over 0.1 s; while the law's own rate changes slowly that rate is -h_ddot,
the vertical acceleration. A gust's lift shows in h_ddot at once and in e only as it
integrates, so the rate term is the spoilers' answer to a gust while it acts, the alleviation
the attitude (about 1.5 s behind) cannot give. Near the runway the MIL-F-8785C vertical
turbulence has its scale length at the height (L_w = h), gusts of V/h, over 20 rad/s, that
move the sink in the last second; the rate scaling S1_edot 0.228 per ft/s^2 (it was 0.057,
chosen with the error's scaling on 200 members) gives 0.08 of spoiler, 0.05 of C_L, per
ft/s^2 about the origin.

Checked on the three hardest landings of the campaign (seed 2026) with the rate term as it
was: member 553 (a 6-kt downdraft at 13 ft in moderate turbulence: 8.24 ft/s, the elevator
at its stop), 175 and 258 (5.64 and 4.82 ft/s); and on the still-air envelope approach, where
the rate term has nothing to answer: the touchdown moves by less than a tenth of a foot per
second."""

import pytest
from flight_variant import campaign_members, fly_variant

from autoland.scenario.loader import PROJECT_DIR as ROOT
from autoland.sim.build import simulate

DESIGN = ROOT / "scenarios" / "transport" / "envelope_mc.yaml"
AS_CHOSEN = "autopilot:\n  flare:\n    lift: {su: 0.5, s1_e: 0.286, s1_edot: 0.057}\n"
STILL = ("environment:\n  turbulence: {model: none}\n"
         "  wind: {headwind_kt: 0.0, crosswind_kt: 0.0}\n")
#: The campaign's (seed 2026) three hardest landings with the rate term as it was chosen.
HARDEST = (553, 175, 258)


def _sinks(tmp_path, body: str) -> dict:
    tmp_path.mkdir()
    members = campaign_members(tmp_path, DESIGN, body, HARDEST)
    return {i: simulate(sc).touchdown["sink_rate_fps"] for i, sc in members.items()}


def test_the_campaigns_hardest_landings_land_softer_with_the_rate_term(tmp_path):
    before = _sinks(tmp_path / "before", AS_CHOSEN)
    after = _sinks(tmp_path / "after", "")
    # measured: 553 8.24 -> 4.52 ft/s, 175 5.64 -> 4.68, 258 4.82 -> 4.44
    assert before[553] > 7.5, before            # the downdraft at 13 ft, as it landed
    assert after[553] < 5.5, after              # inside the class's 6 ft/s with a margin
    assert after[553] < before[553] - 2.5
    for i in HARDEST:
        assert after[i] < before[i], (i, before, after)
    assert max(after.values()) < 5.0, after


@pytest.fixture(scope="module")
def still(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("lift_rate")
    return {"now": fly_variant(tmp, DESIGN, "rate term", STILL),
            "then": fly_variant(tmp, DESIGN, "rate term as chosen", STILL + AS_CHOSEN)}


def test_in_still_air_the_touchdown_is_the_same(still):
    now, then = (still[k].touchdown for k in ("now", "then"))
    assert now["sink_rate_fps"] == pytest.approx(then["sink_rate_fps"], abs=0.1)
    assert now["x_ft"] == pytest.approx(then["x_ft"], abs=25.0)
