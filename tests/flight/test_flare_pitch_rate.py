"""The transport's envelope flare: its pitch FLC at S1_edot 5 with the attitude command
never under 2.5 deg below the hold height (scenarios/transport/envelope_mc.yaml).

Table 1's surface is flat, near zero, where the attitude error is large and the pitch is
already moving towards it, so the FLC brings a 2-3 deg attitude error in at a rate set by
S1_edot: its output crosses zero at 0.25 / S1_edot rad/s (the normalized rate -0.25).
Checked on the FLC itself, then in flight: the three hardest landings of 500 members in
moderate turbulence (the campaign's dispersions, seed 1717) with the former S1_edot 7.5
land under 6 ft/s with the design; the member that touched down nose-low with S1_edot 5
and no floor keeps its pitch above 0 with it; and a float at 8 ft, which a floor over the
whole flare held nose-up past the touchdown zone, lands inside it.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from flight_variant import (
    MODERATE_1717,
    PATH_GAIN_200,
    STANDARD_DAY,
    TIME_FLARE,
    campaign_members,
    lift_as_chosen,
)
from scipy.optimize import brentq

from autoland.fuzzy import FuzzyPD
from autoland.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
DESIGN = ROOT / "scenarios" / "transport" / "envelope_mc.yaml"
#: The hardest landings of those 500 with S1_edot 7.5 and no floor (9.6, 7.8, 7.2 ft/s).
HARD = (131, 161, 245)
#: Nose-low (-0.18 deg) with S1_edot 5 and no floor, after a float at 3 ft.
NOSE_LOW = 415
#: A float at 7.7 ft after a 9-kt gust from behind (cg 0.40, seed 4242): with the floor
#: over the whole flare (guidance.flare.pitch_min_deg 2.5) it touched down 2865 ft past
#: the threshold.
FLOAT = 61
AFT_CG = (PATH_GAIN_200 + "monte_carlo:\n  runs: 200\n  seed: 4242\n  dispersions:\n"
          "    plant.cg_frac_cbar: {uniform: null, choice: [0.40]}\n" + STANDARD_DAY)


def _ride_rate_dps(flare_pitch, error_deg: float) -> float:
    """The pitch rate (deg/s) at which the pitch FLC's output crosses zero for an
    attitude error ``error_deg`` below the command."""
    flc = FuzzyPD(flare_pitch.s1_e, flare_pitch.s1_edot, flare_pitch.su)
    e = math.radians(error_deg)
    return math.degrees(brentq(lambda q: flc(e, -q), 0.0, 0.1, xtol=1e-12))


def test_the_pitch_flc_flies_a_large_error_at_a_rate_set_by_s1_edot():
    pitch = load_scenario(DESIGN).autopilot.flare.pitch
    assert pitch.s1_edot == 5.0
    former = pitch.model_copy(update={"s1_edot": 7.5})
    for error_deg in (2.0, 2.5, 3.0):
        now, before = _ride_rate_dps(pitch, error_deg), _ride_rate_dps(former, error_deg)
        assert now / before == pytest.approx(1.5, rel=0.05)       # the ratio of the S1_edots
        assert now == pytest.approx(math.degrees(0.25 / 5.0), rel=1e-9)     # 2.9 deg/s
    flc = FuzzyPD(1.0, 1.0, 1.0)
    assert abs(flc(0.6, -0.2)) < 0.1 < abs(flc(0.6, 0.0))       # the flat of the surface


@pytest.fixture(scope="module")
def members(tmp_path_factory):
    from autoland.sim.build import simulate

    out = {}
    for i, sc in campaign_members(tmp_path_factory.mktemp("flare_pitch"), DESIGN,
                                  PATH_GAIN_200 + TIME_FLARE + MODERATE_1717,
                                  (*HARD, NOSE_LOW)).items():
        sc = lift_as_chosen(sc)
        ap, fl = sc.autopilot, sc.guidance.flare
        former = ap.flare.model_copy(update={"pitch": ap.flare.pitch.model_copy(
            update={"s1_edot": 7.5})})
        no_floor = sc.guidance.model_copy(update={"flare": fl.model_copy(
            update={"hold_pitch_min_deg": None})})
        before = sc.model_copy(update={"autopilot": ap.model_copy(update={"flare": former}),
                                       "guidance": no_floor})
        runs = {"design": simulate(sc), "before": simulate(before)}
        if i == NOSE_LOW:
            runs["no floor"] = simulate(sc.model_copy(update={"guidance": no_floor}))
        out[i] = runs
    return out


def test_the_hardest_landings_land_under_6_ft_s(members):
    for i in HARD:
        before = members[i]["before"].touchdown["sink_rate_fps"]
        now = members[i]["design"].touchdown["sink_rate_fps"]
        assert before > 6.0 and now < 6.0, (i, before, now)   # 9.6, 7.8, 7.2 -> 5.4, 5.6, 3.8
        assert members[i]["design"].passed, i


def test_the_floor_keeps_the_nose_up_after_a_float(members):
    runs = members[NOSE_LOW]
    assert runs["no floor"].touchdown["pitch_deg"] < 0.0
    assert runs["design"].touchdown["pitch_deg"] > 0.0 and runs["design"].passed


def test_a_float_higher_up_is_not_held_nose_up_past_the_zone(tmp_path):
    from autoland.sim.build import simulate

    sc = campaign_members(tmp_path, DESIGN, AFT_CG, (FLOAT,))[FLOAT]
    fl = sc.guidance.flare
    everywhere = sc.model_copy(update={"guidance": sc.guidance.model_copy(update={
        "flare": fl.model_copy(update={"pitch_min_deg": fl.hold_pitch_min_deg})})})
    design, held = simulate(sc), simulate(everywhere)
    assert held.touchdown["x_ft"] > 2700.0                  # measured 2865
    assert design.touchdown["x_ft"] < 2600.0 and design.passed, design.touchdown


def test_below_the_hold_height_the_command_neither_rises_nor_falls_under_the_floor(members):
    floor = math.radians(load_scenario(DESIGN).guidance.flare.hold_pitch_min_deg)
    for key in ("design", "no floor"):
        run = members[NOSE_LOW][key]
        ts = run.timeseries
        air = ts[(ts.t_s < run.touchdown["t_s"]) & (ts.phase == "flare")]
        held = air.h_ft.to_numpy() <= 4.0
        cmd = air.theta_cmd_rad.to_numpy()
        first = int(np.argmax(held))
        assert held[first:].all() and len(cmd) - first > 50
        assert np.all(np.diff(cmd[first - 1:]) <= 0.0)                 # it never rises
        lowest = cmd[first:].min()
        if key == "design":
            assert lowest >= min(floor, cmd[first - 1]) - 1e-12
        else:
            assert lowest < floor - math.radians(0.5)                 # it fell to 1.86 deg
