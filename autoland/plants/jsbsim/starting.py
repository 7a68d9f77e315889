"""Starting a configured JSBSim plant: the aircraft placed by its initial condition, trimmed,
its departures applied (the steps of :mod:`~autoland.plants.jsbsim.initial`), then the
turbulence switched on; and the trim condition in words, for the trim's messages.

The placing: at ``ic.x_ft`` along the runway (``None``: ``ic.d_ft`` above the glide path,
measured square to it), ``ic.y_ft`` right of the centreline, cg ``ic.h_ft`` above JSBSim's
runway at sea level with the scenario's elevation in the air
(:mod:`~autoland.plants.jsbsim.atmosphere`), heading along the runway, wings level, no
sideslip or rates, all engines running; at ``ic.kcas`` (JSBSim's atmosphere gives the true
airspeed) or ``ic.vt_fps``, on the air-path angle that flies ``ic.gamma_rad`` over the
ground in the initial headwind.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from autoland.plants.jsbsim import initial
from autoland.plants.jsbsim import properties as P
from autoland.plants.jsbsim.atmosphere import raise_the_air
from autoland.plants.jsbsim.configuring import Configured
from autoland.plants.jsbsim.initial import TrimResult
from autoland.plants.runway import x_on_glide_path_ft


@dataclass(frozen=True, slots=True)
class Started:
    """Where and how the aircraft was trimmed: ``x0_ft`` along the runway, the true
    airspeed ``trim_vt_fps`` (ft/s) and air-path angle ``trim_gamma_rad`` of the trim, what
    the trim left, and the crab into the wind ``crab_rad`` (rad, + nose right)."""

    x0_ft: float
    trim_vt_fps: float
    trim_gamma_rad: float
    trimmed: TrimResult
    crab_rad: float


def place_and_trim(fdm, cache, label: str, ic, runway, frame, environment, ellipsoid,
                   trim_mode: int, profile, gear_down: bool | None,
                   configured: Configured) -> Started:
    """Place ``fdm`` by ``ic`` on ``runway`` (``frame`` JSBSim's runway frame on
    ``ellipsoid``) in ``environment``, trim it (``trim_mode`` 0 longitudinal, 1 full) in
    ``configured`` with the gear ``gear_down``, check the trimmed configuration and apply
    the departures (see the module docstring)."""
    wind = environment.wind
    x_ft = ic.x_ft if ic.x_ft is not None else x_on_glide_path_ft(
        runway, ic.h_ft - ic.d_ft / math.cos(runway.glide_slope_rad))
    lat, lon = frame.latlon_rad(x_ft, ic.y_ft)
    initial.set_position(cache, 0.0, lat, lon, ic.h_ft)
    raise_the_air(cache, runway.elevation_ft, environment.isa_dev_k)
    if ic.kcas is not None:
        cache.set(P.IC_VC_KTS, ic.kcas)         # JSBSim's atmosphere at the IC gives vt
        vt_fps = cache.get(P.IC_VT_FPS)
    else:
        cache.set(P.IC_VT_FPS, ic.vt_fps)
        vt_fps = ic.vt_fps
    head_fps = initial.initial_headwind_fps(wind, ic.h_ft, runway.heading_deg)
    gamma_rad = initial.air_gamma_rad(vt_fps, ic.gamma_rad, head_fps)
    cache.set(P.IC_GAMMA_RAD, gamma_rad)
    cache.set(P.IC_PSI_TRUE_RAD, frame.true_heading_rad(0.0, lat, lon))
    for prop in (P.IC_PHI_RAD, P.IC_BETA_RAD, P.IC_P_RPS, P.IC_Q_RPS, P.IC_R_RPS):
        cache.set(prop, 0.0)
    cache.set(P.SET_RUNNING, -1.0)
    initial.run_ic(fdm, label, "initial condition")
    initial.check_planet(cache, ellipsoid, label)
    condition = condition_text(label, ic, gear_down, configured.flaps, configured.trim_spoiler,
                               configured.roll_spoilers, configured.cg_frac_cbar,
                               configured.mass_lb)
    initial.trim(fdm, cache, trim_mode, condition, vt_fps, gamma_rad)
    initial.check_configuration(fdm, cache, label, configured.flaps, gear_down,
                                configured.cg_frac_cbar, profile.cg_prop is P.CG_FRAC_CBAR,
                                configured.trim_spoiler)
    if configured.mass_lb is not None:
        initial.check_mass(cache, label, configured.mass_lb)
    initial.fold_trims(cache)
    trimmed = initial.record_trim(cache, profile)
    crab_rad = 0.0
    if not wind.calm and ic.crab_into_wind:
        crab_rad = initial.wind_correction_rad(wind, ic.h_ft, runway.heading_deg, vt_fps,
                                               gamma_rad)
    if ic.has_departures or not wind.calm:
        initial.apply_departures(fdm, cache, label, ic, trimmed, frame, 0.0, lat, lon,
                                 wind.ned_fps(ic.h_ft), not wind.calm, crab_rad)
    return Started(x_ft, vt_fps, gamma_rad, trimmed, crab_rad)


def start_air(cache, turbulence) -> None:
    """Turbulence on (after the trim) with its seed, type, wind at 20 ft (ft/s) and
    severity; nothing where ``turbulence`` is not active."""
    if turbulence.active:
        cache.set(P.RANDOM_SEED, float(turbulence.seed))
        cache.set(P.TURB_TYPE, float(turbulence.type_code))
        cache.set(P.TURB_W20_FPS, turbulence.wind_at_20ft_fps)
        cache.set(P.TURB_SEVERITY, float(turbulence.severity_index))


def condition_text(label: str, ic, gear_down: bool | None, flaps: float | None,
                   spoilers: float, roll_spoilers: float, cg_frac_cbar: float | None,
                   mass_lb: float | None) -> str:
    """The trim condition in words: airspeed (kt or ft/s), flight-path angle (deg), height
    above the runway (ft), gear, and the flaps, spoilers, roll spoilers (0-1), cg (fraction
    of cbar) and mass (lb) where set."""
    gear = {True: "gear down", False: "gear up", None: "gear as modelled"}[gear_down]
    speed = f"{ic.kcas:g} KCAS" if ic.kcas is not None else f"vt {ic.vt_fps:g} ft/s"
    parts = [f"{label} at {speed}, gamma {math.degrees(ic.gamma_rad):.2f} "
             f"deg, h {ic.h_ft:g} ft above the runway", gear]
    if flaps is not None:
        parts.append(f"flaps {flaps:g}")
    if spoilers:
        parts.append(f"spoilers {spoilers:g}")
    if roll_spoilers:
        parts.append(f"roll spoilers {roll_spoilers:g}")
    if cg_frac_cbar is not None:
        parts.append(f"cg {cg_frac_cbar:g} cbar")
    if mass_lb is not None:
        parts.append(f"mass {mass_lb:,.0f} lb")
    return ", ".join(parts)
