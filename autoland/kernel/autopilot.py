"""The paper's autopilot (Fig. 4): pitch, deviation and velocity FLCs, the phases, the flare
law, and the ground, with the lateral autopilot (:mod:`autoland.kernel.lateral`), the
throttle (:mod:`autoland.kernel.throttle`) and the sink-rate flare
(:mod:`autoland.kernel.flare_sink`).

Elevator (+ trailing edge down, nose down): delta_e = delta_e1 + delta_e2 added to the
trim elevator. delta_e1 is the pitch FLC's (e = theta_cmd - theta, edot = -q, the
pitch-rate feedback; theta_cmd = gamma_cmd + alpha_ref, alpha_ref the trim alpha or, in
the flare with ``alpha_ref_entry``, the alpha at flare entry), delta_e2 the deviation
FLC's (e = -d and edot = -d_dot on the glide path, e = h_f - h and edot = h_f_dot - h_dot
in the flare). Throttle: the velocity FLC (e = V_cmd - V_T, edot = -dV_T/dt), its sign
reversed (Table 1's output opposes the error, and throttle raises speed), added to the
trim throttle. The deviation's rate is the plant's, from its ground velocity, where it
measures one (``ddot_fps`` not NaN), else eq. 1. Each phase has its own pair of elevator
controllers; their stages restart at the phase change.

Spoilers: in the air at the plant's trim position (``trim_spoiler``; 0 unless the plant is
trimmed with them out), in the sink-rate flare with direct lift (``has_lift``) that plus
the flare's lift FLC's output on the flare's sink-rate error and its rate (Table 1's sign:
a sink faster than the law's retracts them), held inside 0-1; on the ground deployed.

The pitch FLC holds attitude, not flight-path angle: on the paper's transport, elevator
feedback of gamma = theta - alpha feeds alpha back with the wrong sign and, above about
70 deg of elevator per rad, makes the short period statically unstable. The path is
closed by the deviation FLC.

Phases (each change an event with its cause): ``capture`` until |d| and |gamma_ground -
gamma_d| have stayed inside their tolerances for ``capture_dwell_s`` (settled, not passing
through), then ``track``; ``flare`` from the flare height;
``touchdown`` from the first main-gear contact; ``rollout`` from the nose-gear contact. On
the ground the throttle goes to idle, the ground spoilers deploy, the deviation FLC's
last output fades out over ``handover_s`` (dropping it in one frame is a step of elevator
whose tail lift lifts the wheels off again), and the pitch FLC lowers the nose: its
attitude command falls from the touchdown pitch at ``derotation_rps`` to zero. With a
rollout, the brakes go on (a fixed command, or the autobrake's on a deceleration:
:mod:`~autoland.kernel.brakes`), the rudder and nose wheel steer for the centreline, and
the run is done below the stop speed.
"""

from __future__ import annotations

import math

from numba import njit

from autoland.guidance import flare as flare_law
from autoland.guidance.glidepath import deviation_rate_fps
from autoland.kernel import brakes, controllers, flare_sink, lateral
from autoland.kernel.events import event
from autoland.kernel.layout import (
    C_FLARE_DEV,
    C_FLARE_LIFT,
    C_FLARE_PITCH,
    C_GLIDE_DEV,
    C_GLIDE_PITCH,
    C_SPEED,
    CA_CAPTURED,
    CA_FLARE_HEIGHT,
    CA_FLARE_SINK,
    CA_NOSE_GEAR,
    CA_START_IN_FLARE,
    CA_STOP_SPEED,
    CAPTURE,
    EV_CAPTURE,
    EV_FLARE,
    EV_ROLLOUT,
    EV_STOP,
    FLARE,
    GROUP_AUTOPILOT,
    ROLLOUT,
    TOUCHDOWN,
    TRACK,
)
from autoland.kernel.throttle import throttle


@njit(cache=True, nogil=True, error_model="numpy")
def _pitch_slot(w):
    """The active phase's pitch FLC (its deviation FLC is the next slot)."""
    if w.apm.phase <= TRACK or w.ap.has_flare_ctl == 0.0:
        return C_GLIDE_PITCH
    return C_FLARE_PITCH


@njit(cache=True, nogil=True, error_model="numpy")
def _enter_flare(w, t_s, cause, alpha_rad, from_state) -> None:
    m, ap, s = w.apm, w.ap, w.cur
    m.phase = FLARE
    if ap.alpha_ref_entry != 0.0 and from_state:
        m.alpha_ref_rad = alpha_rad
    if ap.has_lateral != 0.0 and ap.decrab_height_ft < 0.0:
        lateral.align(w)
    m.t_flare_s = t_s
    m.theta_ref_rad = s.theta_rad if from_state else math.nan
    m.hdot_ref_fps = s.hdot_fps if from_state else math.nan
    prev = m.elevator_prev_deg
    m.elevator_ref_deg = prev if prev == prev else ap.trim_elevator_deg
    m.elevator_bump_deg = 0.0
    if ap.flare_elevator_filter_s > 0.0 and prev == prev:
        m.elevator_ref_deg = m.elevator_lp_deg
        m.elevator_bump_deg = prev - m.elevator_lp_deg
    m.dtheta_rad = 0.0
    m.sink_err_prev = math.nan
    m.sink_errdot = 0.0
    m.dspoiler = 0.0
    controllers.reset(w.ctl[C_FLARE_PITCH])
    controllers.reset(w.ctl[C_FLARE_DEV])
    controllers.reset(w.ctl[C_FLARE_LIFT])
    if cause == CA_FLARE_SINK:
        event(w, EV_FLARE, cause, t_s, s.h_ft, -s.hdot_fps, GROUP_AUTOPILOT)
    else:
        event(w, EV_FLARE, cause, t_s, ap.flare_h0_ft, 0.0, GROUP_AUTOPILOT)


@njit(cache=True, nogil=True, error_model="numpy")
def reset(w) -> None:
    """The initial phase, first scaling stages, no events."""
    ap, m = w.ap, w.apm
    for i in (C_GLIDE_PITCH, C_GLIDE_DEV, C_FLARE_PITCH, C_FLARE_DEV, C_SPEED, C_FLARE_LIFT):
        controllers.reset(w.ctl[i])
    if ap.has_lateral != 0.0:
        lateral.reset(w)
    m.phase = CAPTURE
    m.done = 0.0
    m.captured = 0.0
    m.t_in_tolerance_s = math.nan
    m.t_flare_s = 0.0
    m.t_ground_s = 0.0
    m.theta_td_rad = 0.0
    m.de2_td_deg = 0.0
    m.h_cmd_ft = math.nan
    m.gamma_cmd_rad = ap.gamma_d_rad
    m.theta_cmd_rad = ap.gamma_d_rad + ap.trim_alpha_rad
    m.alpha_ref_rad = ap.trim_alpha_rad
    m.de1_deg = 0.0
    m.de2_deg = 0.0
    m.dthrottle = 0.0
    m.theta_ref_rad = 0.0
    m.hdot_ref_fps = math.nan
    m.elevator_ref_deg = ap.trim_elevator_deg
    m.dtheta_rad = 0.0
    m.sink_err_prev = math.nan
    m.sink_errdot = 0.0
    m.dspoiler = 0.0
    m.t_retard_s = math.nan
    m.throttle_retard0 = ap.trim_throttle
    m.elevator_prev_deg = ap.trim_elevator_deg
    m.elevator_lp_deg = ap.trim_elevator_deg
    m.elevator_bump_deg = 0.0
    m.throttle_prev = ap.trim_throttle
    m.t_rollout_s = 0.0
    m.de1_rollout_deg = 0.0
    brakes.reset(w)
    if ap.start_in_flare != 0.0:
        _enter_flare(w, 0.0, CA_START_IN_FLARE, 0.0, False)
    _telemetry(w)


@njit(cache=True, nogil=True, error_model="numpy")
def _lateral_or_trim(w):
    if w.ap.has_lateral == 0.0:
        return w.ap.aileron_deg, w.ap.rudder_deg
    return lateral.command(w)


@njit(cache=True, nogil=True, error_model="numpy")
def _ground(w) -> None:
    s, ap, m, c = w.cur, w.ap, w.apm, w.cmd
    fall = ap.derotation_rps * (s.t_s - m.t_ground_s)
    theta_td = m.theta_td_rad
    m.theta_cmd_rad = max(0.0, theta_td - fall) if theta_td > 0.0 else theta_td
    m.gamma_cmd_rad = 0.0
    m.h_cmd_ft = 0.0
    m.de1_deg = controllers.output(w.ctl[_pitch_slot(w)], m.theta_cmd_rad - s.theta_rad,
                                   -s.q_rps)
    m.de2_deg = m.de2_td_deg * max(0.0, 1.0 - (s.t_s - m.t_ground_s) / ap.handover_s)
    m.dthrottle = -ap.trim_throttle
    if m.phase == TOUCHDOWN and s.nose_on_ground != 0.0:
        m.phase = ROLLOUT
        m.t_rollout_s = s.t_s
        m.de1_rollout_deg = m.de1_deg
        event(w, EV_ROLLOUT, CA_NOSE_GEAR, s.t_s, 0.0, 0.0, GROUP_AUTOPILOT)
        if ap.has_lateral != 0.0 and ap.has_rollout != 0.0:
            lateral.to_ground(w)
    if m.phase == ROLLOUT and ap.rollout_elevator_fade != 0.0:
        m.de1_deg = m.de1_rollout_deg * max(0.0, 1.0 - (s.t_s - m.t_rollout_s) / ap.handover_s)
    brake = steer = 0.0
    aileron, rudder = _lateral_or_trim(w)
    if m.phase == ROLLOUT and ap.has_rollout != 0.0:
        brake = brakes.command(w) if ap.has_autobrake != 0.0 else ap.rollout_brake
        steer = max(-1.0, min(1.0, -rudder * ap.steer_per_rudder_deg))
        if m.done == 0.0 and s.vg_fps < ap.rollout_stop_fps:
            m.done = 1.0
            event(w, EV_STOP, CA_STOP_SPEED, s.t_s, ap.rollout_stop_fps, 0.0,
                  GROUP_AUTOPILOT)
    c.elevator_deg = _slewed(w, ap.trim_elevator_deg + m.de1_deg + m.de2_deg)
    c.throttle = 0.0
    m.throttle_prev = 0.0
    c.aileron_deg = aileron
    c.rudder_deg = rudder
    c.spoiler = 1.0
    c.brake = brake
    c.steer = steer


@njit(cache=True, nogil=True, error_model="numpy")
def _telemetry(w) -> None:
    t, m = w.tele, w.apm
    pitch = _pitch_slot(w)
    t.phase = m.phase
    t.h_cmd_ft = m.h_cmd_ft
    t.vt_cmd_fps = w.ap.vt_cmd_fps
    t.theta_cmd_rad = m.theta_cmd_rad
    t.gamma_cmd_rad = m.gamma_cmd_rad
    t.de1_deg = m.de1_deg
    t.de2_deg = m.de2_deg
    t.pitch_stage = w.ctl[pitch].stage
    t.deviation_stage = w.ctl[pitch + 1].stage
    t.speed_stage = w.ctl[C_SPEED].stage
    t.phi_cmd_rad = m.phi_cmd_rad if w.ap.has_lateral != 0.0 else 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def _slewed(w, elevator_deg):
    """``elevator_deg`` moved at most ``elevator_rate_max_dps`` from last frame's command
    (the servo's rate limit honoured by the command itself); remembered for the next."""
    m, ap = w.apm, w.ap
    prev = m.elevator_prev_deg
    if prev == prev and ap.elevator_rate_max_dps < math.inf:
        step = ap.elevator_rate_max_dps * ap.lateral_dt_s
        elevator_deg = min(prev + step, max(prev - step, elevator_deg))
    m.elevator_prev_deg = elevator_deg
    if m.phase <= TRACK and ap.flare_elevator_filter_s > 0.0:
        dt = ap.lateral_dt_s
        m.elevator_lp_deg += (elevator_deg - m.elevator_lp_deg) * dt / (
            ap.flare_elevator_filter_s + dt)
    return elevator_deg


@njit(cache=True, nogil=True, error_model="numpy")
def command(w) -> bool:
    """The commands (``w.cmd``, absolute) and telemetry (``w.tele``) for the state ``w.cur``;
    advances the phase and records its events. False if it cannot command (zero airspeed
    in the flare)."""
    s, ap, m = w.cur, w.ap, w.apm
    gamma = s.theta_rad - s.alpha_rad
    if s.on_ground != 0.0 and m.phase < TOUCHDOWN:
        m.phase = TOUCHDOWN
        m.t_ground_s = s.t_s
        m.theta_td_rad = s.theta_rad
        m.de2_td_deg = m.de2_deg
        if ap.has_lateral != 0.0 and ap.has_rollout != 0.0 and ap.rollout_align_main != 0.0:
            lateral.to_ground(w)
    if m.phase >= TOUCHDOWN:
        _ground(w)
        _telemetry(w)
        return True
    if m.phase <= TRACK:
        gamma_ground = s.gamma_ground_rad if s.gamma_ground_rad == s.gamma_ground_rad \
            else gamma
        if m.captured == 0.0:
            if (abs(s.d_ft) <= ap.capture_d_ft
                    and abs(gamma_ground - ap.gamma_d_rad) <= ap.capture_gamma_rad):
                if m.t_in_tolerance_s != m.t_in_tolerance_s:
                    m.t_in_tolerance_s = s.t_s
                if s.t_s - m.t_in_tolerance_s >= ap.capture_dwell_s - 1e-9:
                    m.captured = 1.0
                    m.phase = TRACK
                    event(w, EV_CAPTURE, CA_CAPTURED, s.t_s, m.t_in_tolerance_s, 0.0,
                          GROUP_AUTOPILOT)
            else:
                m.t_in_tolerance_s = math.nan
        if ap.has_flare != 0.0 and s.h_ft <= ap.flare_h0_ft:
            _enter_flare(w, s.t_s, CA_FLARE_HEIGHT, s.alpha_rad, True)
        elif (ap.has_flare != 0.0 and s.h_ft <= ap.flare_early_max_ft
              and s.hdot_fps <= flare_law.rate_fps(s.h_ft, flare_sink.tau_s(w), ap.flare_aim_ft)):
            _enter_flare(w, s.t_s, CA_FLARE_SINK, s.alpha_rad, True)
    if ap.has_lateral != 0.0 and 0.0 <= ap.decrab_height_ft and s.h_ft <= ap.decrab_height_ft:
        lateral.align(w)
    if (ap.has_lateral != 0.0 and 0.0 <= ap.decrab_align_height_ft
            and s.h_ft <= ap.decrab_align_height_ft):
        lateral.align_heading(w)
    if m.phase > TRACK and ap.flare_sink_law != 0.0:
        if s.vt_fps == 0.0:
            return False
        flare_sink.command(w)
        return _finish(w)
    if m.phase <= TRACK:
        m.gamma_cmd_rad = ap.gamma_d_rad
        e2 = -s.d_ft
        ddot = s.ddot_fps
        if ddot != ddot:
            ddot = deviation_rate_fps(s.vt_fps, gamma, ap.gamma_d_rad)
        e2dot = -ddot
        m.h_cmd_ft = s.h_ft - s.d_ft / math.cos(ap.gamma_d_rad)
    else:
        tf_s = s.t_s - m.t_flare_s
        m.h_cmd_ft = flare_law.height_ft(ap.flare_h0_ft, ap.flare_tau_s, ap.flare_aim_ft, tf_s)
        hdot_cmd = flare_law.rate_fps(m.h_cmd_ft, ap.flare_tau_s, ap.flare_aim_ft)
        if ap.flare_rate_height != 0.0:
            hdot_ref = flare_law.rate_fps(s.h_ft, ap.flare_tau_s, ap.flare_aim_ft)
        else:
            hdot_ref = hdot_cmd
        if s.vt_fps == 0.0:
            return False
        m.gamma_cmd_rad = math.asin(max(-1.0, min(1.0, hdot_ref / s.vt_fps)))
        e2 = m.h_cmd_ft - s.h_ft
        e2dot = hdot_cmd - s.hdot_fps
    pitch = _pitch_slot(w)
    m.theta_cmd_rad = m.gamma_cmd_rad + m.alpha_ref_rad
    gain = 1.0
    if m.phase <= TRACK and 0.0 < ap.path_gain_height_ft and s.h_ft < ap.path_gain_height_ft:
        gain = max(0.0, s.h_ft) / ap.path_gain_height_ft
    if m.phase <= TRACK and ap.glide_attitude != 0.0:
        m.dtheta_rad = -gain * math.radians(controllers.output(w.ctl[pitch + 1], e2, e2dot))
        m.theta_cmd_rad += m.dtheta_rad
        m.de1_deg = controllers.output(w.ctl[pitch], m.theta_cmd_rad - s.theta_rad, -s.q_rps)
        m.de2_deg = 0.0
        return _finish(w)
    m.de1_deg = controllers.output(w.ctl[pitch], m.theta_cmd_rad - s.theta_rad, -s.q_rps)
    m.de2_deg = gain * controllers.output(w.ctl[pitch + 1], e2, e2dot)
    return _finish(w)


@njit(cache=True, nogil=True, error_model="numpy")
def _finish(w) -> bool:
    """The airborne commands from the elevator parts, the throttle and the lateral
    autopilot; the telemetry."""
    ap, m, c = w.ap, w.apm, w.cmd
    thr = throttle(w)
    aileron, rudder = _lateral_or_trim(w)
    c.elevator_deg = _slewed(w, ap.trim_elevator_deg + m.de1_deg + m.de2_deg)
    c.throttle = thr
    m.throttle_prev = thr
    c.aileron_deg = aileron
    c.rudder_deg = rudder
    sp = ap.trim_spoiler + (m.dspoiler if m.phase == FLARE else 0.0)
    c.spoiler = 0.0 if sp < 0.0 else 1.0 if sp > 1.0 else sp
    c.brake = 0.0
    c.steer = 0.0
    _telemetry(w)
    return True
