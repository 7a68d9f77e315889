"""Placing and trimming a JSBSim aircraft, then applying the initial departures.

The aircraft is placed by the runway geometry (:mod:`autoland.plants.runway`) at ``x_ft``,
``y_ft``, ``h_ft`` (cg height above the runway), heading along the runway, all engines
running, and trimmed by JSBSim's trimmer (``simulation/do_simple_trim``; full trim by
default, which also trims aileron and rudder) at ``vt_fps`` on the air-path angle that
gives ``gamma_rad`` over the ground in the initial headwind. JSBSim's trimmer leaves its
elevator in ``fcs/pitch-trim-cmd-norm``; it is moved (with any roll and yaw trim) into the
commands, so nothing is added behind the loop's back and the trim elevator is the command
that holds the trim. Then the departures of the initial condition are applied: the attitude
and the body velocities over the ground (the air's plus the wind's) are written as initial
conditions and ``run_ic`` is run again, which keeps the trimmed controls, servos and
engines; the wind goes in after it (jsbsim 1.3.3's IC wind enters the atmosphere with the
opposite sign, and the trimmer re-applies it), and one frame of zero time brings the air
data up to date.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import jsbsim

from autoland.environment import head_cross_fps
from autoland.errors import PlantError, TrimError
from autoland.plants.base import Controls, Trim
from autoland.plants.jsbsim import properties as P
from autoland.plants.jsbsim.conditions import ned_to_body
from autoland.plants.jsbsim.log import messages_since, quiet_logger


def air_gamma_rad(vt_fps: float, gamma_rad: float, head_fps: float | None) -> float:
    """The air-path angle (rad) whose path over the ground is ``gamma_rad`` at airspeed
    ``vt_fps`` in a headwind of ``head_fps`` (ft/s; None, still air: ``gamma_rad``)."""
    if head_fps is None:
        return gamma_rad
    tan_g, gamma = math.tan(gamma_rad), gamma_rad
    for _ in range(50):   # fixed point of vt sin(g) = tan(gamma) (vt cos(g) - head)
        new = math.asin(max(-1.0, min(1.0, tan_g * (vt_fps * math.cos(gamma) - head_fps)
                                      / vt_fps)))
        if abs(new - gamma) < 1e-13:
            break
        gamma = new
    return gamma


def initial_headwind_fps(wind, h_ft: float, runway_heading_deg: float) -> float | None:
    """The headwind (ft/s) of ``wind`` (a ``WindProfile``) at cg height ``h_ft``; None in
    still air."""
    if wind.calm:
        return None
    speed_fps, from_deg = wind.speed_dir_at(h_ft)
    return head_cross_fps(speed_fps, from_deg, runway_heading_deg)[0]


def wind_correction_rad(wind, h_ft: float, runway_heading_deg: float, vt_fps: float,
                        gamma_rad: float) -> float:
    """The crab (rad, + nose right) that makes the ground track the runway's in the
    crosswind of ``wind`` at cg height ``h_ft``, flying ``vt_fps`` on air-path angle
    ``gamma_rad``: asin(crosswind / horizontal airspeed)."""
    speed_fps, from_deg = wind.speed_dir_at(h_ft)
    cross = head_cross_fps(speed_fps, from_deg, runway_heading_deg)[1]
    return math.asin(max(-1.0, min(1.0, cross / (vt_fps * math.cos(gamma_rad)))))


def set_position(cache, elevation_ft: float, lat: float, lon: float, h_ft: float) -> None:
    """The initial position: geodetic ``lat``, ``lon`` (rad), ``h_ft`` above the terrain at
    ``elevation_ft``."""
    cache.set(P.IC_TERRAIN_ELEVATION_FT, elevation_ft)
    cache.set(P.IC_LAT_GEOD_RAD, lat)
    cache.set(P.IC_LON_RAD, lon)
    cache.set(P.IC_H_AGL_FT, h_ft)


def run_ic(fdm, label: str, what: str) -> None:
    """``run_ic``, or ``PlantError`` with JSBSim's messages."""
    count = quiet_logger().count
    if not fdm.run_ic():
        raise PlantError(f"{label}: JSBSim run_ic failed for the {what}: "
                         f"{messages_since(count, 0)}")


def check_planet(cache, ellipsoid, label: str) -> None:
    """The runway frame's ellipsoid must be JSBSim's planet (its sea-level radius here)."""
    lat_gc = cache.get(P.LAT_GC_RAD)
    a, b = ellipsoid.a_ft, ellipsoid.b_ft
    r = a * b / math.hypot(b * math.cos(lat_gc), a * math.sin(lat_gc))
    if abs(r - cache.get(P.SEA_LEVEL_RADIUS_FT)) > 1.0:
        raise PlantError(f"{label}: JSBSim's sea-level radius "
                         f"{cache.get(P.SEA_LEVEL_RADIUS_FT):.1f} ft differs from the runway "
                         f"frame's ellipsoid ({r:.1f} ft): unknown planet definition")


def trim(fdm, cache, trim_mode: int, condition: str, vt_fps: float, gamma_rad: float) -> None:
    """JSBSim's trim (``trim_mode`` 0 longitudinal, 1 full); ``TrimError`` naming the
    ``condition`` if it fails or lands elsewhere than ``vt_fps`` on ``gamma_rad``."""
    count = quiet_logger().count
    try:
        # through fdm[...]: its binding turns JSBSim's TrimFailureException into
        # jsbsim.TrimFailureError; a node's set_double_value does not, and a failed
        # trim would then abort the interpreter (std::terminate)
        fdm[P.DO_SIMPLE_TRIM.name] = float(trim_mode)
    except jsbsim.TrimFailureError as exc:
        why = messages_since(count) or str(exc)
        raise TrimError(f"trim failed: {condition}: JSBSim: {why}") from None
    except jsbsim.BaseError as exc:
        raise TrimError(f"trim failed: {condition}: JSBSim: {exc}") from None
    vt, gamma = cache.get(P.VT_FPS), math.radians(cache.get(P.GAMMA_DEG))
    if abs(vt - vt_fps) > 0.01 or abs(gamma - gamma_rad) > 1e-4:
        raise TrimError(f"trim failed: {condition}: JSBSim trimmed at vt {vt:.3f} ft/s, "
                        f"gamma {math.degrees(gamma):.3f} deg")


def check_configuration(fdm, cache, label: str, flaps, gear_down, cg_frac_cbar,
                        cg_is_transport: bool, spoilers: float = 0.0) -> None:
    """The trimmed configuration is the one asked for (flaps, gear, cg, spoilers 0-1)."""
    if spoilers and abs(cache.get(P.SPOILER_POS_NORM) - spoilers) > 1e-6:
        raise PlantError(f"{label}: spoilers {spoilers:g} requested, fcs/spoiler-pos-norm is "
                         f"{cache.get(P.SPOILER_POS_NORM):.3f} after trim")
    if flaps is not None and abs(cache.get(P.FLAP_POS_NORM) - flaps) > 1e-3:
        raise PlantError(f"{label}: flaps {flaps:g} requested, fcs/flap-pos-norm is "
                         f"{cache.get(P.FLAP_POS_NORM):.3f} after trim (no flaps? use flaps 0 "
                         "or leave them unset)")
    if gear_down is not None:
        want = 1.0 if gear_down else 0.0
        if abs(cache.get(P.GEAR_POS_NORM) - want) > 1e-3:
            raise PlantError(f"{label}: gear {'down' if want else 'up'} requested, "
                             f"gear/gear-pos-norm is {cache.get(P.GEAR_POS_NORM):.3f} after "
                             "trim (fixed gear?)")
    if cg_frac_cbar is not None and cg_is_transport:
        actual = cache.get(P.CG_FRAC_CBAR_ACTUAL) if fdm.get_property_manager().hasNode(
            P.CG_FRAC_CBAR_ACTUAL.name) else cg_frac_cbar
        if abs(actual - cg_frac_cbar) > 1e-6:
            raise PlantError(f"{label}: cg {cg_frac_cbar:g} requested, the model has "
                             f"{actual:.4f} (outside its cg range?)")


#: JSBSim's weight-to-mass conversion (ft/s^2; FGJSBBase::slugtolb)
SLUG_TO_LB = 32.174049


def check_mass(cache, label: str, mass_lb: float) -> None:
    """The trimmed model's mass is the one asked for (to 1e-6 relative)."""
    actual_lb = cache.get(P.MASS_SLUG) * SLUG_TO_LB
    if abs(actual_lb - mass_lb) > 1e-6 * mass_lb:
        raise PlantError(f"{label}: mass {mass_lb:,.1f} lb requested, the model has "
                         f"{actual_lb:,.1f} lb")


def fold_trims(cache) -> None:
    """Move the trimmer's trim inputs into the commands."""
    for cmd, trim_in in ((P.ELEVATOR_CMD_NORM, P.PITCH_TRIM_CMD_NORM),
                         (P.AILERON_CMD_NORM, P.ROLL_TRIM_CMD_NORM),
                         (P.RUDDER_CMD_NORM, P.YAW_TRIM_CMD_NORM)):
        total = cache.get(cmd) + cache.get(trim_in)
        cache.set(cmd, total)
        cache.set(trim_in, 0.0)


@dataclass(frozen=True, slots=True)
class TrimResult:
    """The trimmed condition: ``trim`` (airspeed, angles, elevator command, throttle, cg
    height), all four trimmed commands, and the trimmed surface, bank and sideslip."""

    trim: Trim
    controls: Controls
    surface_elevator_deg: float
    phi_rad: float
    beta_rad: float


def record_trim(cache, profile) -> TrimResult:
    """What the trim left (after :func:`fold_trims`)."""
    el_norm = cache.get(P.ELEVATOR_CMD_NORM)
    throttle = cache.get(P.indexed(P.THROTTLE_CMD_NORM, 0))
    elevator_deg = profile.elevator.to_deg(el_norm)
    trim_ = Trim(vt_fps=cache.get(P.VT_FPS), alpha_rad=cache.get(P.ALPHA_RAD),
                 theta_rad=cache.get(P.THETA_RAD), elevator_deg=elevator_deg,
                 throttle=throttle, h_ft=cache.get(P.H_AGL_FT))
    controls = Controls(elevator_deg=elevator_deg, throttle=throttle,
                        aileron_deg=profile.aileron.to_deg(cache.get(P.AILERON_CMD_NORM)),
                        rudder_deg=profile.rudder.to_deg(cache.get(P.RUDDER_CMD_NORM)))
    return TrimResult(trim_, controls, cache.get(P.ELEVATOR_POS_DEG), cache.get(P.PHI_RAD),
                      cache.get(P.BETA_RAD))


def apply_departures(fdm, cache, label: str, ic, trimmed: TrimResult, frame, elevation_ft,
                     lat: float, lon: float, wind_ned_fps, windy: bool,
                     crab_rad: float = 0.0) -> None:
    """The initial condition's departures from the trim (see the module docstring), in the
    wind ``wind_ned_fps`` (north, east, down; ft/s) at the start (``windy``: the wind is not
    calm at every height), heading ``crab_rad`` right of the runway's besides the
    departure; ``PlantError`` if JSBSim did not take them."""
    trim_ = trimmed.trim
    vt = trim_.vt_fps + ic.dvt_fps
    alpha = trim_.alpha_rad if ic.alpha_rad is None else ic.alpha_rad
    theta = trim_.theta_rad if ic.theta_rad is None else ic.theta_rad
    beta = trimmed.beta_rad
    phi = ic.phi_rad
    set_position(cache, elevation_ft, lat, lon, ic.h_ft)
    cache.set(P.IC_PHI_RAD, phi)
    cache.set(P.IC_THETA_RAD, theta)
    psi_true = frame.true_heading_rad(ic.psi_rad + crab_rad, lat, lon)
    cache.set(P.IC_PSI_TRUE_RAD, psi_true)
    cb = math.cos(beta)
    wu, wv, ww = ned_to_body(wind_ned_fps, phi, theta, psi_true)
    cache.set(P.IC_U_FPS, vt * math.cos(alpha) * cb + wu)
    cache.set(P.IC_V_FPS, vt * math.sin(beta) + wv)
    cache.set(P.IC_W_FPS, vt * math.sin(alpha) * cb + ww)
    cache.set(P.IC_P_RPS, ic.p_rps)
    cache.set(P.IC_Q_RPS, ic.q_rps)
    cache.set(P.IC_R_RPS, ic.r_rps)
    run_ic(fdm, label, "departures from trim")
    if windy:
        for setter, value in zip((P.WIND_NORTH_FPS, P.WIND_EAST_FPS, P.WIND_DOWN_FPS),
                                 wind_ned_fps, strict=True):
            cache.set(setter, value)
        fdm.suspend_integration()
        fdm.run()
        fdm.resume_integration()
    got = (cache.get(P.VT_FPS), cache.get(P.ALPHA_RAD), cache.get(P.THETA_RAD),
           cache.get(P.PHI_RAD))
    want = (vt, alpha, theta, phi)
    if any(abs(g - w) > 1e-6 * max(1.0, abs(w)) for g, w in zip(got, want, strict=True)):
        raise PlantError(f"{label}: JSBSim did not take the initial departures: "
                         f"(vt, alpha, theta, phi) {got} instead of {want}")
