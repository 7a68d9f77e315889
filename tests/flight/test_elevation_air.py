"""An elevated runway is flown through the air, not the terrain (plants/jsbsim/atmosphere.py).

The references are independent of the plant's code: JSBSim's own standard atmosphere with
the aircraft really at elevation + h, and MIL-F-8785C's low-altitude vertical intensity,
sigma_w = 0.1 W20, which depends on the height above the ground and not on the elevation.
"""

import jsbsim
import numpy as np
import pytest

from autoland.environment import Environment, Turbulence
from autoland.plants.jsbsim.conditions import JSBSimInitialCondition
from autoland.plants.jsbsim.plant import JSBSimPlant
from autoland.plants.runway import Runway
from autoland.scenario.loader import PROJECT_DIR

KT_TO_FPS = 1.6878098571011957
W20_KT = 30.0                  # "moderate" in MIL-F-8785C's low-altitude model
ELEVATION_FT = 5000.0


def jsbsim_standard_day(h_sl_ft: float) -> dict[str, float]:
    """JSBSim's own atmosphere at ``h_sl_ft`` above sea level (the transport loaded into a
    bare FGFDMExec, none of the plant's settings)."""
    fdm = jsbsim.FGFDMExec(str(PROJECT_DIR / "aircraft"), None)
    fdm.set_debug_level(0)
    fdm.set_aircraft_path(".")
    fdm.set_engine_path("transport/Engines")
    assert fdm.load_model("transport")
    fdm["ic/terrain-elevation-ft"] = 0.0
    fdm["ic/h-sl-ft"] = h_sl_ft
    fdm["ic/vt-fps"] = 200.0
    fdm.run_ic()
    return {k: fdm[k] for k in ("atmosphere/T-R", "atmosphere/P-psf",
                                "atmosphere/rho-slugs_ft3", "atmosphere/a-fps")}


@pytest.mark.parametrize("h_ft", [50.0, 1000.0])
def test_the_air_over_a_5000_ft_runway_is_the_standard_day_at_5000_ft_plus_h(h_ft):
    plant = JSBSimPlant("transport", runway=Runway(elevation_ft=ELEVATION_FT),
                        ic=JSBSimInitialCondition(h_ft=h_ft, gamma_rad=0.0, vt_fps=230.0))
    plant.reset()
    expected = jsbsim_standard_day(ELEVATION_FT + h_ft)
    for name, value in expected.items():
        assert plant.read_property(name) == pytest.approx(value, rel=2e-4), name


def test_the_f16_engine_sees_the_pressure_altitude_of_the_runway_plus_its_height():
    plant = JSBSimPlant("f16", runway=Runway(elevation_ft=ELEVATION_FT),
                        ic=JSBSimInitialCondition(h_ft=100.0, gamma_rad=0.0, vt_fps=250.0))
    plant.reset()
    assert plant.read_property("atmosphere/pressure-altitude") == pytest.approx(
        ELEVATION_FT + plant.h_cg_ft, abs=2.0)


def vertical_gust_sigma_fps(elevation_ft: float) -> float:
    """The standard deviation of JSBSim's vertical gust [ft/s] over 40 s of level flight at
    150 ft above a runway at ``elevation_ft``, moderate Dryden turbulence, seed 3."""
    env = Environment(turbulence=Turbulence("dryden", W20_KT * KT_TO_FPS, 4, 3))
    plant = JSBSimPlant("transport", runway=Runway(elevation_ft=elevation_ft),
                        ic=JSBSimInitialCondition(h_ft=150.0, gamma_rad=0.0, vt_fps=230.0),
                        environment=env)
    plant.reset()
    controls = plant.trim_controls
    w_fps = []
    for _ in range(int(40.0 / plant.dt_s)):
        plant.step(controls)
        w_fps.append(plant.read_property("atmosphere/turb-down-fps"))
    return float(np.std(w_fps))


def test_low_altitude_turbulence_does_not_depend_on_the_runway_elevation():
    """Before the fix, JSBSim flew its high-altitude model over a 5000-ft runway: sigma_w
    7.05 ft/s against 4.80 at sea level (the same seed)."""
    sea_level = vertical_gust_sigma_fps(0.0)
    elevated = vertical_gust_sigma_fps(ELEVATION_FT)
    expected = 0.1 * W20_KT * KT_TO_FPS
    # one 40-s record of a random process: its sample sigma is within 25 % of the model's
    for sigma in (sea_level, elevated):
        assert sigma == pytest.approx(expected, rel=0.25)
    assert 0.8 < elevated / sea_level < 1.25


R_FT2_S2_R = 1716.49           # the gas constant of dry air [ft^2/(s^2 R)]
G0_FPS2 = 32.174


def hydrostatic_day(elevation_ft: float, isa_dev_k: float, h_ft: float):
    """Temperature [R], pressure [psf] and density [slug/ft^3] ``h_ft`` above a runway at
    ``elevation_ft`` on a day ``isa_dev_k`` warmer than the standard day at every height,
    with the standard day's pressure at the runway: the lapse rate's air in hydrostatic
    balance, integrated in closed form (1976 Standard Atmosphere constants)."""
    lapse_r_ft = 0.00356616
    h_geo = 20855531.5 * elevation_ft / (20855531.5 + elevation_ft)
    t_std = 518.67 - lapse_r_ft * h_geo
    p_runway = 2116.228 * (t_std / 518.67) ** 5.2558770
    t_runway = t_std + 1.8 * isa_dev_k
    t = t_runway - lapse_r_ft * h_ft
    p = p_runway * (t / t_runway) ** (G0_FPS2 / (R_FT2_S2_R * lapse_r_ft))
    return t, p, p / (R_FT2_S2_R * t)


@pytest.mark.parametrize("isa_dev_k", [35.0, -30.0])
@pytest.mark.parametrize("h_ft", [50.0, 1500.0])
def test_a_hot_or_cold_day_is_the_standard_day_shifted_in_temperature_in_hydrostatic_balance(
        isa_dev_k, h_ft):
    plant = JSBSimPlant("transport", runway=Runway(elevation_ft=ELEVATION_FT),
                        ic=JSBSimInitialCondition(h_ft=h_ft, gamma_rad=0.0, vt_fps=230.0),
                        environment=Environment(isa_dev_k=isa_dev_k))
    plant.reset()
    t_r, p_psf, rho = hydrostatic_day(ELEVATION_FT, isa_dev_k, plant.h_cg_ft)
    assert plant.read_property("atmosphere/T-R") == pytest.approx(t_r, rel=1e-6)
    assert plant.read_property("atmosphere/P-psf") == pytest.approx(p_psf, rel=2e-5)
    assert plant.read_property("atmosphere/rho-slugs_ft3") == pytest.approx(rho, rel=1e-4)
    standard = hydrostatic_day(ELEVATION_FT, 0.0, plant.h_cg_ft)
    # at the same pressure a hot day's air is thinner, a cold day's denser
    assert (rho < standard[2]) == (isa_dev_k > 0)


def test_the_same_calibrated_airspeed_is_a_faster_true_airspeed_on_a_hot_day():
    """At 140 KCAS over the 5000-ft runway, the trim's true airspeed scales as the square
    root of the density ratio (to the compressibility's 0.1 %)."""
    vt = {}
    for dev in (0.0, 35.0):
        plant = JSBSimPlant("transport", runway=Runway(elevation_ft=ELEVATION_FT),
                            ic=JSBSimInitialCondition(h_ft=100.0, gamma_rad=0.0, kcas=140.0),
                            environment=Environment(isa_dev_k=dev))
        plant.reset()
        vt[dev] = plant.trim_vt_fps
    ratio = np.sqrt(hydrostatic_day(ELEVATION_FT, 0.0, 100.0)[2]
                    / hydrostatic_day(ELEVATION_FT, 35.0, 100.0)[2])
    assert vt[35.0] / vt[0.0] == pytest.approx(ratio, rel=1e-3)
    assert vt[35.0] / vt[0.0] > 1.03
