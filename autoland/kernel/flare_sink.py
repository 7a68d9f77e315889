"""The sink-rate flare of the paper's autopilot (beyond the paper's height-tracking flare):
the path loop turns the sink-rate error into an attitude increment, the pitch FLC holds it;
with direct lift, the lift loop moves the spoilers on the same error. With a reference
ground speed the law's time constant is scaled by it over the ground speed (:func:`tau_s`):
one exponential over the ground, dh/dx = -(h + aim)/(tau V_ref)."""

from __future__ import annotations

import math

from numba import njit

from autoland.guidance import flare as flare_law
from autoland.kernel import controllers
from autoland.kernel.layout import (
    C_FLARE_DEV,
    C_FLARE_LIFT,
    C_FLARE_PITCH,
    FLARE_FLOOR_RATE_RPS,
    FLARE_VG_MIN_FPS,
    SINK_RATE_FILTER_S,
)


@njit(cache=True, nogil=True, error_model="numpy")
def tau_s(w) -> float:
    """The law's time constant now (s): ``flare_tau_s``, or with a reference ground speed
    that times V_ref / V_g, the ground speed's (a flare of one length over the ground)."""
    ap, s = w.ap, w.cur
    if ap.flare_vg_ref_fps > 0.0 and s.vg_fps > FLARE_VG_MIN_FPS:
        return ap.flare_tau_s * ap.flare_vg_ref_fps / s.vg_fps
    return ap.flare_tau_s


@njit(cache=True, nogil=True, error_model="numpy")
def command(w):
    """The sink-rate flare: the path loop (the flare's deviation FLC) turns the sink-rate
    error e = -(h + aim)/tau - h_dot into an attitude increment on the attitude at entry,
    which the flare's pitch FLC holds about the elevator at entry (bumpless by
    construction; with ``flare_elevator_filter_s`` about the glide's command low-passed,
    the entry frame's difference from it faded out over that time); with direct lift, the
    lift loop (the flare's lift FLC) turns the same error and rate into a spoiler increment
    on the trim's. Sets the elevator parts, the spoiler increment, the commands and the
    telemetry's law height."""
    s, ap, m = w.cur, w.ap, w.apm
    tf_s = s.t_s - m.t_flare_s
    tau = tau_s(w)
    m.h_cmd_ft = flare_law.height_ft(ap.flare_h0_ft, tau, ap.flare_aim_ft, tf_s)
    hdot_cmd = flare_law.rate_fps(s.h_ft, tau, ap.flare_aim_ft)
    e = hdot_cmd - s.hdot_fps
    if m.theta_ref_rad != m.theta_ref_rad:
        m.theta_ref_rad = s.theta_rad          # a run that starts in the flare
    if m.hdot_ref_fps != m.hdot_ref_fps:
        m.hdot_ref_fps = s.hdot_fps
    dt = ap.lateral_dt_s
    if m.sink_err_prev == m.sink_err_prev:
        raw = (e - m.sink_err_prev) / dt
        m.sink_errdot += (raw - m.sink_errdot) * dt / (SINK_RATE_FILTER_S + dt)
    m.sink_err_prev = e
    m.dtheta_rad = -math.radians(controllers.output(w.ctl[C_FLARE_DEV], e, m.sink_errdot))
    if ap.has_lift != 0.0:
        m.dspoiler = controllers.output(w.ctl[C_FLARE_LIFT], e, m.sink_errdot)
    level = max(ap.flare_pitch_min_rad, m.theta_ref_rad + ap.flare_pitch_min_entry_rad)
    floor = min(level, m.theta_ref_rad + FLARE_FLOOR_RATE_RPS * tf_s)
    m.gamma_cmd_rad = math.asin(max(-1.0, min(1.0, hdot_cmd / s.vt_fps)))
    ff = 0.0
    if ap.flare_feedforward != 0.0:
        ff = m.gamma_cmd_rad - math.asin(max(-1.0, min(1.0, m.hdot_ref_fps / s.vt_fps)))
    cmd = min(ap.flare_pitch_max_rad, max(floor, m.theta_ref_rad + m.dtheta_rad + ff))
    if 0.0 <= ap.flare_hold_height_ft and s.h_ft <= ap.flare_hold_height_ft and tf_s > 0.0:
        cmd = max(min(cmd, m.theta_cmd_rad), min(ap.flare_hold_pitch_min_rad, m.theta_cmd_rad))
    m.theta_cmd_rad = cmd
    m.de1_deg = controllers.output(w.ctl[C_FLARE_PITCH], m.theta_cmd_rad - s.theta_rad,
                                   -s.q_rps)
    m.de2_deg = m.elevator_ref_deg - ap.trim_elevator_deg
    if ap.flare_elevator_filter_s > 0.0:
        m.de2_deg += m.elevator_bump_deg * max(0.0, 1.0 - tf_s / ap.flare_elevator_filter_s)
