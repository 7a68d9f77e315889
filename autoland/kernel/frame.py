"""What the loop does every frame whatever flies: touchdown and bounces, the log row, the
stop and the divergence test.

:func:`record` runs after the commands of frame ``k`` are known (``w.cmd``, and the
autopilot's telemetry in ``w.tele``) and before the plant steps: it finds the touchdown
(the first frame with the main gear on the ground; the state there and the last airborne
one are kept, for the touchdown values interpolated to h = 0), counts bounces (the main
gear leaving the ground again), logs the frame, and says whether the run goes on.
"""

from __future__ import annotations

import math

from numba import njit

from autoland.kernel.events import event
from autoland.kernel.layout import (
    CA_MAIN_GEAR_LEFT,
    CA_OFF_RUNWAY,
    EV_BOUNCE,
    EV_EXCURSION,
    GROUP_LOOP,
    R_FAILED,
    R_OK,
    R_STOP,
    WHY_AIRSPEED,
    WHY_ALPHA,
    WHY_ALTITUDE,
    WHY_EXCURSION,
    WHY_NONE,
    WHY_NONFINITE,
    WHY_PITCH,
)
from autoland.kernel.throttle import airspeed_fps


@njit(cache=True, nogil=True, error_model="numpy")
def copy_state(dst, src) -> None:
    """``dst`` = ``src`` (two STATE records)."""
    dst.t_s = src.t_s
    dst.vt_fps = src.vt_fps
    dst.alpha_rad = src.alpha_rad
    dst.theta_rad = src.theta_rad
    dst.q_rps = src.q_rps
    dst.h_ft = src.h_ft
    dst.d_ft = src.d_ft
    dst.x_ft = src.x_ft
    dst.hdot_fps = src.hdot_fps
    dst.vtdot_fps2 = src.vtdot_fps2
    dst.elevator_deg = src.elevator_deg
    dst.throttle = src.throttle
    dst.phi_rad = src.phi_rad
    dst.psi_rad = src.psi_rad
    dst.beta_rad = src.beta_rad
    dst.p_rps = src.p_rps
    dst.r_rps = src.r_rps
    dst.y_ft = src.y_ft
    dst.on_ground = src.on_ground
    dst.ddot_fps = src.ddot_fps
    dst.chi_rad = src.chi_rad
    dst.vg_fps = src.vg_fps
    dst.nose_on_ground = src.nose_on_ground
    dst.gamma_ground_rad = src.gamma_ground_rad
    dst.vc_fps = src.vc_fps


@njit(cache=True, nogil=True, error_model="numpy")
def elevator_rate_dps(w):
    """Servo rate (deg/s) at the start of the step under this frame's command: the
    first-order lag from the position toward the clipped command, rate limited; a servo of
    no lag moves within the frame: (command - position) / dt."""
    sv = w.servo
    lo, hi = sv.elevator_lo_deg, sv.elevator_hi_deg
    cmd = w.cmd.elevator_deg
    cmd = lo if cmd < lo else hi if cmd > hi else cmd
    tau = sv.elevator_tau_s
    rate = (cmd - w.cur.elevator_deg) / (tau if tau > 0.0 else w.loop.dt_s)
    lim = sv.elevator_rate_limit_dps
    return lim if rate > lim else -lim if rate < -lim else rate


@njit(cache=True, nogil=True, error_model="numpy")
def off_runway(w):
    """Whether the main gear, on the ground, is off the paved surface: before the
    threshold, past the far end, or a main wheel beyond the edge (the cg's offset plus half
    the gear's track against half the width)."""
    s, lp = w.cur, w.loop
    return (s.x_ft < 0.0 or s.x_ft > lp.runway_length_ft
            or abs(s.y_ft) + lp.half_track_ft > lp.runway_half_width_ft)


@njit(cache=True, nogil=True, error_model="numpy")
def divergence(w):
    """Why the state has left the region where the models mean anything (a ``WHY_*``
    code), or ``WHY_NONE``. On the ground the airspeed may fall to nothing (a rollout to a
    stop) and alpha means nothing."""
    s, lp = w.cur, w.loop
    a_max, th_max = lp.alpha_max_rad, lp.theta_max_rad
    on_ground = s.on_ground != 0.0
    if ((on_ground or (-a_max <= s.alpha_rad <= a_max and lp.vt_min_fps <= s.vt_fps))
            and -th_max <= s.theta_rad <= th_max and s.h_ft <= lp.h_max_ft
            and s.q_rps == s.q_rps):
        return WHY_NONE
    if not (math.isfinite(s.vt_fps) and math.isfinite(s.alpha_rad)
            and math.isfinite(s.theta_rad) and math.isfinite(s.q_rps)
            and math.isfinite(s.h_ft)):
        return WHY_NONFINITE
    if abs(s.alpha_rad) > a_max and not on_ground:
        return WHY_ALPHA
    if abs(s.theta_rad) > th_max:
        return WHY_PITCH
    if s.vt_fps < lp.vt_min_fps and not on_ground:
        return WHY_AIRSPEED
    return WHY_ALTITUDE


@njit(cache=True, nogil=True, error_model="numpy")
def _log_row(w, row) -> None:
    s, c, t, lp = w.cur, w.cmd, w.tele, w.loop
    gamma = s.theta_rad - s.alpha_rad
    row.t_s = s.t_s
    row.phase = t.phase
    row.h_ft = s.h_ft
    row.h_cmd_ft = t.h_cmd_ft
    row.h_err_ft = s.h_ft - t.h_cmd_ft
    row.d_ft = s.d_ft
    row.x_ft = s.x_ft
    row.vt_fps = s.vt_fps
    row.vt_cmd_fps = t.vt_cmd_fps
    row.dvt_fps = airspeed_fps(w) - t.vt_cmd_fps
    row.alpha_rad = s.alpha_rad
    row.theta_rad = s.theta_rad
    row.theta_cmd_rad = t.theta_cmd_rad
    row.q_rps = s.q_rps
    row.gamma_rad = gamma
    row.gamma_cmd_rad = t.gamma_cmd_rad
    row.gamma_err_rad = gamma - t.gamma_cmd_rad
    gamma_ground = s.gamma_ground_rad if s.gamma_ground_rad == s.gamma_ground_rad else gamma
    row.gamma_ground_rad = gamma_ground
    row.gamma_ground_err_rad = gamma_ground - t.gamma_cmd_rad
    row.hdot_fps = s.hdot_fps
    row.elevator_deg = s.elevator_deg
    row.elevator_cmd_deg = c.elevator_deg
    row.de_cmd_deg = c.elevator_deg - lp.trim_elevator_deg
    row.de1_deg = t.de1_deg
    row.de2_deg = t.de2_deg
    row.elevator_rate_dps = elevator_rate_dps(w)
    row.throttle = s.throttle
    row.throttle_cmd = c.throttle
    row.pitch_stage = t.pitch_stage
    row.deviation_stage = t.deviation_stage
    row.speed_stage = t.speed_stage
    row.y_ft = s.y_ft
    row.phi_rad = s.phi_rad
    row.phi_cmd_rad = t.phi_cmd_rad
    row.psi_rad = s.psi_rad
    row.beta_rad = s.beta_rad
    row.p_rps = s.p_rps
    row.r_rps = s.r_rps
    row.aileron_cmd_deg = c.aileron_deg
    row.rudder_cmd_deg = c.rudder_deg
    row.vc_fps = s.vc_fps if s.vc_fps == s.vc_fps else s.vt_fps
    row.vg_fps = s.vg_fps
    row.brake_cmd = c.brake
    row.steer_cmd = c.steer
    row.spoiler_cmd = c.spoiler


@njit(cache=True, nogil=True, error_model="numpy")
def record(w, log, k):
    """Touchdown, bounces, the log row ``k`` and the end tests of frame ``k``: ``R_OK``,
    ``R_STOP`` (touchdown plus the hold, or the autopilot is done) or ``R_FAILED``
    (diverged: ``w.loop.why``)."""
    s, lp = w.cur, w.loop
    on_ground = s.on_ground != 0.0
    if lp.td_found == 0.0 and on_ground:
        lp.td_found = 1.0
        f = 1.0
        a = s.t_s
        if lp.prev_valid != 0.0:
            a = w.prev.t_s
            h_prev = w.prev.h_ft
            if h_prev > 0.0 >= s.h_ft:
                f = h_prev / (h_prev - s.h_ft)
            copy_state(w.td_prev, w.prev)
        lp.td_prev_valid = lp.prev_valid
        copy_state(w.td_cur, s)
        lp.t_stop_s = (a + f * (s.t_s - a)) + lp.stop_after_s
    elif lp.td_found != 0.0 and w.prev.on_ground != 0.0 and not on_ground:
        event(w, EV_BOUNCE, CA_MAIN_GEAR_LEFT, s.t_s, 0.0, 0.0, GROUP_LOOP)
    _log_row(w, log[k])
    lp.rows = k + 1.0
    if on_ground and lp.has_runway != 0.0 and off_runway(w):
        event(w, EV_EXCURSION, CA_OFF_RUNWAY, s.t_s, s.x_ft, s.y_ft, GROUP_LOOP)
        lp.why = WHY_EXCURSION
        return R_FAILED
    if s.t_s >= lp.t_stop_s - 1e-9 or w.apm.done != 0.0:
        return R_STOP
    why = divergence(w)
    if why != WHY_NONE:
        lp.why = why
        return R_FAILED
    copy_state(w.prev, s)
    lp.prev_valid = 1.0
    return R_OK
