"""Wind, shear, gusts and turbulence: the laws themselves, and what JSBSim flies with them."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest

from autoland.environment import (
    KT_TO_FPS,
    CosineGust,
    Environment,
    Turbulence,
    WindProfile,
    head_cross_fps,
    wind_ned_fps,
)
from autoland.errors import ScenarioError
from autoland.plants.jsbsim.conditions import JSBSimInitialCondition
from autoland.plants.jsbsim.plant import JSBSimPlant
from autoland.plants.runway import Runway
from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR as ROOT
from autoland.sim.build import environment_of, simulate

F16_FINAL = ROOT / "scenarios/f16/final_jsbsim.yaml"


# --- the laws --------------------------------------------------------------------------

def test_wind_from_the_north_blows_south_and_heads_a_northbound_runway():
    n, e, d = wind_ned_fps(20.0, 0.0)
    assert (n, e, d) == pytest.approx((-20.0, 0.0, 0.0))
    n, e, _ = wind_ned_fps(20.0, 90.0)
    assert (n, e) == pytest.approx((0.0, -20.0), abs=1e-12)
    head, cross = head_cross_fps(20.0, 30.0, runway_heading_deg=0.0)
    assert head == pytest.approx(20.0 * math.cos(math.radians(30.0)))
    assert cross == pytest.approx(10.0)           # from the right: +
    head, cross = head_cross_fps(20.0, 210.0, runway_heading_deg=30.0)
    assert head == pytest.approx(-20.0) and cross == pytest.approx(0.0, abs=1e-12)  # tailwind


def test_shear_laws_match_their_formulas_and_the_reference_height():
    log = WindProfile(speed_fps=25.0, shear="log", roughness_ft=0.1, reference_height_ft=33.0)
    power = WindProfile(speed_fps=25.0, shear="power", exponent=1 / 7, reference_height_ft=33.0)
    for law in (log, power):
        assert law.speed_dir_at(33.0)[0] == pytest.approx(25.0)
        assert law.speed_dir_at(10.0)[0] < 25.0 < law.speed_dir_at(300.0)[0]
    assert log.speed_dir_at(300.0)[0] == pytest.approx(25.0 * math.log(3000.0) / math.log(330.0))
    assert power.speed_dir_at(300.0)[0] == pytest.approx(25.0 * (300.0 / 33.0) ** (1 / 7))
    # held below 3 ft (the log law has no value at the roughness height)
    assert log.speed_dir_at(0.0) == log.speed_dir_at(-5.0) == log.speed_dir_at(3.0)
    assert WindProfile(speed_fps=25.0).speed_dir_at(1000.0) == (25.0, 0.0)


def test_a_shear_table_interpolates_speed_and_turns_the_short_way():
    table = WindProfile(shear="table", table=((0.0, 10.0, 350.0), (100.0, 30.0, 10.0),
                                              (200.0, 30.0, 20.0)))
    speed, direction = table.speed_dir_at(50.0)
    assert speed == pytest.approx(20.0) and direction == pytest.approx(0.0, abs=1e-9)
    assert table.speed_dir_at(500.0) == (30.0, 20.0)  # held beyond the last row
    with pytest.raises(ValueError, match="increasing heights"):
        WindProfile(shear="table", table=((0.0, 1.0, 0.0), (0.0, 2.0, 0.0)))


def test_a_one_minus_cosine_gust_rises_holds_and_decays():
    g = CosineGust(start_s=1.0, rise_s=2.0, hold_s=1.0, fall_s=4.0, horizontal_fps=6.0,
                   from_deg=90.0, vertical_fps=8.0)
    assert g.magnitude_fps == pytest.approx(10.0)
    assert g.speed_fps(0.5) == 0.0 and g.speed_fps(2.0) == pytest.approx(5.0)
    assert g.speed_fps(3.5) == pytest.approx(10.0) and g.speed_fps(6.0) == pytest.approx(5.0)
    assert g.speed_fps(9.0) == 0.0
    n, e, d = g.direction_ned()
    assert (n, e, d) == pytest.approx((0.0, -0.6, -0.8), abs=1e-12)  # west, and up


# --- on JSBSim -------------------------------------------------------------------------

def _plant(env: Environment, **ic) -> JSBSimPlant:
    return JSBSimPlant("f16", runway=Runway(heading_deg=0.0),
                       ic=JSBSimInitialCondition(h_ft=400.0, vt_fps=250.0, gamma_rad=-0.045, **ic),
                       environment=env)


@pytest.mark.parametrize("crab", [True, False], ids=["crabbed", "not crabbed"])
@pytest.mark.parametrize("from_deg", [0.0, 30.0, 90.0, 180.0])
def test_the_trim_in_wind_is_the_trim_in_the_air_on_the_commanded_ground_path(from_deg, crab):
    speed = 25.0
    plant = _plant(Environment(wind=WindProfile(speed_fps=speed, from_deg=from_deg)),
                   crab_into_wind=crab)
    s = plant.reset()
    still = _plant(Environment()).reset()
    f = plant.fdm
    assert s.vt_fps == pytest.approx(250.0, abs=1e-6)
    assert s.alpha_rad == pytest.approx(still.alpha_rad, abs=2e-4)   # same air-relative trim
    expect = wind_ned_fps(speed, from_deg)
    got = tuple(f[f"atmosphere/total-wind-{a}-fps"] for a in ("north", "east", "down"))
    assert got == pytest.approx(expect, abs=1e-9)
    head, cross = head_cross_fps(speed, from_deg, 0.0)
    vn, ve, vd = (f[f"velocities/v-{a}-fps"] for a in ("north", "east", "down"))
    # ground velocity = air velocity + wind; the path over the ground is the commanded one
    # in a head- or tailwind; crabbed into the wind (the default start) the track is the
    # runway's, the air path turned by the wind-correction angle; not crabbed, a crosswind
    # leaves the air path on the runway heading, drifting
    horizontal = 250.0 * math.cos(plant.trim_gamma_rad)
    if crab:
        assert plant.crab_rad == pytest.approx(math.asin(cross / horizontal), abs=1e-9)
        assert vn == pytest.approx(math.sqrt(horizontal ** 2 - cross ** 2) - head, abs=0.05)
        assert ve == pytest.approx(0.0, abs=0.05)
    else:
        assert plant.crab_rad == 0.0
        assert vn == pytest.approx(horizontal - head, abs=0.05)
        assert ve == pytest.approx(-cross, abs=0.05)
    if cross == pytest.approx(0.0, abs=1e-9):
        assert math.atan2(-vd, math.hypot(vn, ve)) == pytest.approx(-0.045, abs=1e-6)
    assert s.chi_rad == pytest.approx(math.atan2(ve, vn), abs=1e-3)
    # still flying the trim: two seconds later nothing has moved much
    for _ in range(240):
        s = plant.step(plant.trim_controls)
    assert s.vt_fps == pytest.approx(250.0, abs=0.05) and abs(s.q_rps) < 1e-3


def test_the_wind_follows_its_shear_law_as_the_aircraft_descends():
    law = WindProfile(speed_fps=30.0, from_deg=0.0, shear="log")
    plant = _plant(Environment(wind=law))
    plant.reset()
    for _ in range(600):
        s = plant.step(plant.trim_controls)
    # the wind is written before each step at the cg height the step starts from
    expect = law.ned_fps(plant.read_property("position/h-agl-ft"))
    got = plant.read_property("atmosphere/wind-north-fps")
    assert got == pytest.approx(expect[0], abs=0.02)
    assert s.h_ft < 380.0                     # it did descend through the profile


def test_jsbsim_flies_the_gust_the_scenario_describes():
    g = CosineGust(start_s=0.5, rise_s=1.0, hold_s=0.5, fall_s=2.0, horizontal_fps=8.0,
                   from_deg=90.0, vertical_fps=6.0)
    plant = _plant(Environment(gusts=(g,)))
    plant.reset()
    f, worst = plant.fdm, 0.0
    for k in range(600):
        plant.step(plant.trim_controls)
        t = k * plant.dt_s           # the gust started with the step that began at start_s
        got = np.array([f[f"atmosphere/total-wind-{a}-fps"] for a in ("north", "east", "down")])
        worst = max(worst, float(np.abs(got - g.speed_fps(t) * np.array(g.direction_ned())).max()))
    assert worst < 1e-6


def test_turbulence_repeats_with_its_seed_and_changes_with_another():
    def fly(seed: int) -> np.ndarray:
        plant = _plant(Environment(turbulence=Turbulence("dryden", 25.0, 3, seed)))
        plant.reset()
        return np.array([(s.alpha_rad, s.beta_rad, s.vt_fps)
                         for s in (plant.step(plant.trim_controls) for _ in range(360))])
    a, b, c = fly(7), fly(7), fly(8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c) and np.abs(a - c).max() > 1e-3


@pytest.mark.parametrize("h_ft", [800.0, 30.0])
def test_dryden_turbulence_has_the_mil_spec_intensities(h_ft):
    """MIL-F-8785C low altitude: sigma_w = 0.1 W20, sigma_u = sigma_v =
    sigma_w / (0.177 + 0.000823 h)^0.4. The mean over four seeds of one minute each of
    level flight in the (stable) transport; each sample's sigma has about 12-20 % scatter
    (one minute holds 40-200 scale lengths), so the mean is held to 20 %."""
    w20 = 15.0 * KT_TO_FPS
    sigma_w = 0.1 * w20
    sigma_u = sigma_w / (0.177 + 0.000823 * h_ft) ** 0.4
    stds = []
    for seed in (1, 2, 3, 4):
        plant = JSBSimPlant("transport", ic=JSBSimInitialCondition(
            h_ft=h_ft, vt_fps=250.0, gamma_rad=0.0, x_ft=-40000.0),
            environment=Environment(turbulence=Turbulence("dryden", w20, 3, seed)))
        plant.reset()
        f, rows = plant.fdm, []
        for _ in range(120 * 60):
            plant.step(plant.trim_controls)
            rows.append([f[f"atmosphere/turb-{a}-fps"] for a in ("north", "east", "down")])
        stds.append(np.array(rows).std(axis=0))
    n, e, d = np.mean(stds, axis=0)
    assert n == pytest.approx(sigma_u, rel=0.2) and e == pytest.approx(sigma_u, rel=0.2)
    assert d == pytest.approx(sigma_w, rel=0.2)


# --- in scenarios ----------------------------------------------------------------------

def _write(tmp_path, text: str):
    """A scenario extending the F-16 final approach (its chain of bases copied beside it:
    a base must sit in the scenario's own tree)."""
    for name in ("glide_jsbsim.yaml", "landing_jsbsim.yaml", "final_jsbsim.yaml"):
        shutil.copy(F16_FINAL.parent / name, tmp_path / name)
    p = tmp_path / "s.yaml"
    p.write_text("extends: final_jsbsim.yaml\n" + text)
    return p


def test_a_scenario_environment_reaches_the_plant_in_plant_units(tmp_path):
    sc = load_scenario(_write(tmp_path, """\
name: env
environment:
  wind: {speed_kt: 10, from_deg: 45, shear: power, exponent: 0.2}
  gusts:
    - {start_s: 5, rise_s: 1, speed_kt: 5, from_deg: 90}
    - {start_s: 8, rise_s: 1, hold_s: 2, fall_s: 3, vertical_kt: -4}
  turbulence: {model: tustin, severity: moderate, seed: 11}
"""))
    env = environment_of(sc)
    assert env.wind.speed_fps == pytest.approx(10 * KT_TO_FPS) and env.wind.exponent == 0.2
    assert env.gusts[0].fall_s == 1.0 and env.gusts[1].vertical_fps == pytest.approx(-4 * KT_TO_FPS)
    assert env.turbulence.type_code == 4 and env.turbulence.severity_index == 4
    assert env.turbulence.wind_at_20ft_fps == pytest.approx(30 * KT_TO_FPS)   # by severity
    assert env.turbulence.seed == 11 and not env.still
    assert environment_of(load_scenario(F16_FINAL)).still


@pytest.mark.parametrize("text, key, words", [
    ("environment: {gusts: [{start_s: 0, rise_s: 3}, {start_s: 2, rise_s: 1}]}",
     "environment", "overlap"),
    ("environment: {wind: {shear: table}}", "environment.wind", "at least two rows"),
    ("environment: {wind: {speed_kt: -3}}", "environment.wind.speed_kt", "greater than"),
    ("environment: {turbulence: {model: vonkarman}}", "environment.turbulence.model", "dryden"),
    ("environment: {wind: {from_deg: 360}}", "environment.wind.from_deg", "less than"),
])
def test_bad_environment_keys_name_the_key(tmp_path, text, key, words):
    p = _write(tmp_path, "name: bad\n" + text + "\n")
    with pytest.raises(ScenarioError) as err:
        load_scenario(p)
    msg = str(err.value)
    assert f"{key}:" in msg and words in msg and f"{p}:" in msg


def test_the_linear_model_refuses_an_environment(tmp_path):
    shutil.copy(ROOT / "scenarios/paper/flare_linear.yaml", tmp_path / "flare_linear.yaml")
    p = tmp_path / "lin.yaml"
    p.write_text("extends: flare_linear.yaml\nenvironment: {wind: {speed_kt: 5}}\n")
    with pytest.raises(ScenarioError, match="environment.wind: needs plant.kind: jsbsim") as err:
        load_scenario(p)
    assert err.value.key == "environment.wind" and err.value.line == 2


def test_a_crosswind_landing_reports_crab_and_sideslip(tmp_path):
    sc = load_scenario(_write(tmp_path, """\
name: crosswind
autopilot:
  lateral:
    yaw_on: crab
    localizer: {su: 0.15, s1_e: 0.01, s1_edot: 0.08}
environment:
  wind: {speed_kt: 10, from_deg: 90}
sim: {stop_after_touchdown_s: 1.0}
"""))
    run = simulate(sc)
    assert run.status == "ok", run.reason
    td = run.touchdown
    # 10 kt straight across: the approach crabs into it (about asin(16.9/250) = 3.9 deg
    # of heading into the wind, from the right: nose right, psi > 0) and decrabs in the
    # flare; the drift left at touchdown is what the decrab did not take out
    ts = run.timeseries
    before_flare = ts[(ts["t_s"] > 20.0) & (ts["t_s"] < run.event_time_s("flare"))]
    crab_deg = np.degrees(before_flare["psi_rad"].to_numpy())
    assert np.median(crab_deg) == pytest.approx(math.degrees(math.asin(10 * KT_TO_FPS / 250)),
                                                abs=0.8)
    # decrabbed from 100 ft, to at most 3 deg of sideslip (the design of record lands
    # partly crabbed, wings near level): the nose turned part of the way to the runway
    # heading, the air from the right (sideslip +), the track still left of the nose
    # (crab +) and some drift left
    assert 0.0 < td["heading_deg"] < np.median(crab_deg) - 1.0
    assert 0.5 < td["sideslip_deg"] < 3.0 and 0.0 < td["crab_deg"] < 3.9
    assert -20.0 < td["y_ft"] < 0.0
    assert td["ground_speed_fps"] == pytest.approx(td["airspeed_fps"], abs=15.0)
