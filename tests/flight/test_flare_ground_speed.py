"""The sink-rate flare's reference ground speed (``guidance.flare.ground_speed_ref_kt``,
beyond the paper): with it, the law's time constant is tau_s V_ref / V_g, one exponential
over the ground, so where the transport's wheels meet the runway moves little with the wind
and the air's density. Flown on the transport's envelope approach in still air (no
turbulence, no gust), with its 145-kt reference and without it, at a 25-kt headwind at sea
level, in calm air at sea level and at a 10-kt tailwind 5000 ft up on a day 30 C over ISA:
ground speeds of 210, 247 and 300 ft/s. Without the reference these touch down 717 ft
apart (1365-2082 ft past the threshold); with it 56 ft, at most 0.3 ft/s firmer."""

import pytest

from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR as ROOT
from autoland.sim.build import simulate

ENVELOPE = ROOT / "scenarios" / "transport" / "envelope_mc.yaml"
#: name: headwind [kt], runway elevation [ft], ISA deviation [C]
CONDITIONS = {"headwind": (25.0, 0.0, 0.0), "calm": (0.0, 0.0, 0.0),
              "tailwind high": (-10.0, 5000.0, 30.0)}


def _fly(tmp_path, name: str, reference: str):
    headwind, elevation, isa = CONDITIONS[name]
    p = tmp_path / f"{name.replace(' ', '_')}_{reference}.yaml"
    p.write_text(
        f"extends: {ENVELOPE}\nname: ground speed {name}\nmonte_carlo: null\n"
        f"environment:\n  wind: {{headwind_kt: {headwind}, crosswind_kt: 0.0}}\n"
        f"  turbulence: {{model: none}}\n  isa_dev_c: {isa}\n"
        f"runway: {{elevation_ft: {elevation}}}\n"
        f"guidance:\n  flare: {{ground_speed_ref_kt: {reference}}}\n")
    run = simulate(load_scenario(p))
    assert run.status == "ok", run.reason
    return run.touchdown


@pytest.fixture(scope="module")
def touchdowns(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ground_speed")
    return {(name, ref): _fly(tmp, name, ref) for name in CONDITIONS
            for ref in ("145.0", "null")}


def _spread_ft(touchdowns, ref: str) -> float:
    xs = [touchdowns[name, ref]["x_ft"] for name in CONDITIONS]
    return max(xs) - min(xs)


def test_the_envelope_approach_flies_the_reference_and_the_design_of_record_does_not():
    assert load_scenario(ENVELOPE).guidance.flare.ground_speed_ref_kt == 145.0
    own = load_scenario(ROOT / "scenarios" / "transport" / "autoland_jsbsim.yaml")
    assert own.guidance.flare.ground_speed_ref_kt is None


def test_the_ground_speeds_span_the_envelope(touchdowns):
    vg = {name: touchdowns[name, "145.0"]["ground_speed_fps"] for name in CONDITIONS}
    assert vg["headwind"] < 215.0 and vg["tailwind high"] > 295.0


def test_the_touchdown_point_no_longer_moves_with_the_wind_and_the_air(touchdowns):
    assert _spread_ft(touchdowns, "null") > 500.0           # 717 ft without
    assert _spread_ft(touchdowns, "145.0") < 150.0          # 56 ft with it


def test_near_the_reference_speed_the_flare_is_the_same(touchdowns):
    on, off = touchdowns["calm", "145.0"], touchdowns["calm", "null"]
    assert abs(on["x_ft"] - off["x_ft"]) < 100.0            # 51 ft: 247 against 245 ft/s
    assert abs(on["sink_rate_fps"] - off["sink_rate_fps"]) < 0.1


def test_the_cost_is_a_firmer_touchdown_in_the_tailwind_well_inside_the_spec(touchdowns):
    on, off = touchdowns["tailwind high", "145.0"], touchdowns["tailwind high", "null"]
    assert off["sink_rate_fps"] < on["sink_rate_fps"] < 2.5   # 1.72 -> 1.95 ft/s
    head_on, head_off = touchdowns["headwind", "145.0"], touchdowns["headwind", "null"]
    assert head_on["sink_rate_fps"] < head_off["sink_rate_fps"]  # 1.67 -> 1.43: softer
