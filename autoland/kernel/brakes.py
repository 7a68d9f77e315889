"""The autobrake (beyond the paper): on the rollout the wheel brakes hold a deceleration.

The target is the setting ``autobrake_decel_fps2`` or, where that would not stop the
aircraft by ``autobrake_stop_x_ft`` (the runway's end less a margin), the deceleration that
does, v^2 / (2 (x_stop - x)); past that point the brakes are at ``autobrake_brake_max``.
The deceleration is the ground speed's fall, filtered over ``DECEL_FILTER_S``; the command
is a PI law on its shortfall, the integral kept inside 0 to ``autobrake_brake_max`` (no
wind-up while the drag alone decelerates more than the target, or the tyres are at their
limit)."""

from __future__ import annotations

import math

from numba import njit

from autoland.kernel.layout import DECEL_FILTER_S


@njit(cache=True, nogil=True, error_model="numpy")
def reset(w) -> None:
    """No ground-speed history, the brakes off."""
    m = w.apm
    m.vg_prev_fps = math.nan
    m.decel_fps2 = 0.0
    m.brake_i = 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def target_fps2(decel_fps2, stop_x_ft, x_ft, vg_fps):
    """The deceleration to hold [ft/s^2]: ``decel_fps2``, or at ground speed ``vg_fps``
    [ft/s] and ``x_ft`` past the threshold the one that stops by ``stop_x_ft`` where that
    is more; inf past ``stop_x_ft``."""
    left_ft = stop_x_ft - x_ft
    if left_ft <= 0.0:
        return math.inf
    return max(decel_fps2, vg_fps * vg_fps / (2.0 * left_ft))


@njit(cache=True, nogil=True, error_model="numpy")
def command(w) -> float:
    """This frame's brake command 0-``autobrake_brake_max`` for the state ``w.cur``."""
    s, ap, m = w.cur, w.ap, w.apm
    dt = ap.lateral_dt_s
    if m.vg_prev_fps == m.vg_prev_fps:
        raw = (m.vg_prev_fps - s.vg_fps) / dt
        m.decel_fps2 += (raw - m.decel_fps2) * dt / (DECEL_FILTER_S + dt)
    m.vg_prev_fps = s.vg_fps
    top = ap.autobrake_brake_max
    a_cmd = target_fps2(ap.autobrake_decel_fps2, ap.autobrake_stop_x_ft, s.x_ft, s.vg_fps)
    if a_cmd == math.inf:
        m.brake_i = top
        return top
    short = a_cmd - m.decel_fps2
    m.brake_i = min(top, max(0.0, m.brake_i + ap.autobrake_ki * short * dt))
    return min(top, max(0.0, m.brake_i + ap.autobrake_kp * short))
