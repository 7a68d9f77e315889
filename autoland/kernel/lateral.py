"""The lateral autopilot (section IV.B): aileron on bank, rudder on heading or sideslip, and
a localizer FLC whose output is the bank command.

Signs (JSBSim's conventions): aileron + rolls right, rudder + is trailing edge left (nose
left), sideslip + is the nose left of the air velocity, y + is right of the centreline,
psi relative to the runway heading. Table 1's output opposes its error, so:

* bank FLC: e = phi_cmd - phi, edot = -p; aileron = trim - FLC;
* yaw FLC on heading: e = psi_cmd - psi (wrapped), edot = -r; rudder = trim + FLC;
* yaw FLC on sideslip: e = -beta, edot = -beta_dot; rudder = trim - FLC;
* localizer FLC: e = -y, edot = -y_dot; phi_cmd = -FLC (rad), so a run right of the
  centreline banks left.

Yaw modes: ``heading`` (the paper's: hold the runway heading), ``sideslip`` (coordinated,
for the localizer), ``crab`` (sideslip until :func:`align` at the decrab height or the
flare, then the decrab). The decrab holds the runway heading, or, with a sideslip limit
``decrab_sideslip_max_rad``, slips toward it as far as the limit: the rudder holds the
sideslip beta_cmd = clamp(psi + beta, +/- limit), psi + beta being the drift angle, so the
heading comes to the runway's where the drift is inside the limit and the crab that is
left is the drift less the limit (a real autoland's runway alignment: the roll control must
hold the slip, wing low, with the localizer's bank); below ``decrab_align_height_ft``
(:func:`align_heading`) the limit is lifted and the rudder holds the runway heading, the
last seconds too short for the slip to carry the aircraft far downwind. On the ground
(:func:`to_ground`) the wings are held level and the localizer's output is a heading
command for the rudder and nose wheel, the yaw FLC's output times ``rollout_rudder_gain``
(Table 1 answers a large heading error at zero yaw rate with half its output).
"""

from __future__ import annotations

import math

from numba import njit

from autoland.kernel import controllers
from autoland.kernel.layout import (
    C_BANK,
    C_LOC,
    C_YAW,
    SIDESLIP_RATE_FILTER_S,
    YAW_CRAB,
    YAW_HEADING,
)


@njit(cache=True, nogil=True, error_model="numpy")
def reset(w) -> None:
    """Back to the first stages; forget the rate estimates."""
    for i in (C_BANK, C_YAW, C_LOC):
        controllers.reset(w.ctl[i])
    m = w.apm
    m.phi_cmd_rad = 0.0
    m.psi_cmd_rad = 0.0
    m.da_deg = 0.0
    m.dr_deg = 0.0
    m.prev_beta_rad = 0.0
    m.has_prev_beta = 0.0
    m.beta_rate_rps = 0.0
    m.prev_y_ft = 0.0
    m.has_prev_y = 0.0
    m.on_heading = 1.0 if w.ap.yaw_mode == YAW_HEADING else 0.0
    m.decrabbed = 0.0
    m.lateral_on_ground = 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def _hold_heading(w) -> None:
    """From now on the rudder holds the heading command, its FLC started afresh."""
    m = w.apm
    m.on_heading = 1.0
    m.decrabbed = 0.0
    controllers.reset(w.ctl[C_YAW])


@njit(cache=True, nogil=True, error_model="numpy")
def to_ground(w) -> None:
    """Rollout: wings level; the localizer steers by heading."""
    m = w.apm
    if m.lateral_on_ground == 0.0:
        m.lateral_on_ground = 1.0
        _hold_heading(w)


@njit(cache=True, nogil=True, error_model="numpy")
def align(w) -> None:
    """Decrab (yaw mode crab): from now on the rudder holds the runway heading."""
    m = w.apm
    if w.ap.yaw_mode != YAW_CRAB or m.on_heading != 0.0 or m.decrabbed != 0.0:
        return
    if w.ap.decrab_sideslip_max_rad < math.inf:
        m.decrabbed = 1.0
    else:
        _hold_heading(w)


@njit(cache=True, nogil=True, error_model="numpy")
def align_heading(w) -> None:
    """The limited decrab's last seconds: its sideslip limit lifted, the rudder holds the
    runway heading (in the air; once the limited decrab is on)."""
    m = w.apm
    if m.decrabbed != 0.0 and m.lateral_on_ground == 0.0:
        _hold_heading(w)


@njit(cache=True, nogil=True, error_model="numpy")
def command(w):
    """``(aileron_deg, rudder_deg)`` for the state ``w.cur``."""
    s, m, ap = w.cur, w.apm, w.ap
    if ap.has_localizer != 0.0:
        y_dot = 0.0 if m.has_prev_y == 0.0 else (s.y_ft - m.prev_y_ft) / ap.lateral_dt_s
        m.prev_y_ft = s.y_ft
        m.has_prev_y = 1.0
        k = ap.rollout_track_gain if m.lateral_on_ground != 0.0 else 1.0
        cmd = -controllers.output(w.ctl[C_LOC], -k * s.y_ft, -k * y_dot)
        if m.lateral_on_ground != 0.0:
            m.psi_cmd_rad = cmd
            m.phi_cmd_rad = 0.0
        else:
            if 0.0 <= ap.bank_limit_height_ft and s.h_ft <= ap.bank_limit_height_ft:
                lim = ap.bank_limit_rad
                if 0.0 < ap.bank_taper_height_ft and s.h_ft < ap.bank_taper_height_ft:
                    lim = max(ap.bank_limit_ground_rad,
                              lim * max(s.h_ft, 0.0) / ap.bank_taper_height_ft)
                cmd = min(lim, max(-lim, cmd))
            m.phi_cmd_rad = cmd
    m.da_deg = -controllers.output(w.ctl[C_BANK], m.phi_cmd_rad - s.phi_rad, -s.p_rps)
    if m.on_heading != 0.0:
        err = m.psi_cmd_rad - s.psi_rad
        err = math.atan2(math.sin(err), math.cos(err))
        m.dr_deg = controllers.output(w.ctl[C_YAW], err, -s.r_rps)
        if m.lateral_on_ground != 0.0:
            m.dr_deg *= ap.rollout_rudder_gain
    else:
        had_prev, prev = m.has_prev_beta, m.prev_beta_rad
        m.prev_beta_rad = s.beta_rad
        m.has_prev_beta = 1.0
        if had_prev != 0.0:
            dt = ap.lateral_dt_s
            raw = (s.beta_rad - prev) / dt
            m.beta_rate_rps += (raw - m.beta_rate_rps) * dt / (SIDESLIP_RATE_FILTER_S + dt)
        beta_dot = m.beta_rate_rps
        beta_cmd = 0.0
        if m.decrabbed != 0.0:
            lim = ap.decrab_sideslip_max_rad
            beta_cmd = min(lim, max(-lim, s.psi_rad + s.beta_rad))
        m.dr_deg = -controllers.output(w.ctl[C_YAW], beta_cmd - s.beta_rad, -beta_dot)
    return ap.lateral_aileron_trim_deg + m.da_deg, ap.lateral_rudder_trim_deg + m.dr_deg
