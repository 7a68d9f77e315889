"""The throttle of the paper's autopilot: the velocity FLC about the trim throttle, and the
retard to idle in the flare (with its airspeed floor); the airspeed it holds."""

from __future__ import annotations

import math

from numba import njit

from autoland.kernel import controllers
from autoland.kernel.layout import C_SPEED


@njit(cache=True, nogil=True, error_model="numpy")
def airspeed_fps(w):
    """The airspeed the velocity FLC holds (ft/s): calibrated with ``speed_on_cas`` (the
    true airspeed where the plant gives none), else true."""
    s = w.cur
    if w.ap.speed_on_cas != 0.0 and s.vc_fps == s.vc_fps:
        return s.vc_fps
    return s.vt_fps


@njit(cache=True, nogil=True, error_model="numpy")
def airspeed_rate_fps2(w):
    """Its rate (ft/s^2): the true airspeed's, scaled by CAS/TAS for the calibrated one
    (the density's own change over a frame is left out)."""
    s = w.cur
    if w.ap.speed_on_cas != 0.0 and s.vc_fps == s.vc_fps and s.vt_fps > 0.0:
        return s.vtdot_fps2 * (s.vc_fps / s.vt_fps)
    return s.vtdot_fps2


@njit(cache=True, nogil=True, error_model="numpy")
def throttle(w) -> float:
    """The throttle command (0-1): the velocity FLC's about the trim, or, from the retard
    height, a ramp from the command there to idle over ``retard_s``, unless the airspeed
    is more than ``retard_floor_fps`` below the command and the FLC asks for more."""
    s, ap, m = w.cur, w.ap, w.apm
    if ap.retard_height_ft >= 0.0 and s.h_ft <= ap.retard_height_ft \
            and m.t_retard_s != m.t_retard_s:
        m.t_retard_s = s.t_s
        m.throttle_retard0 = m.throttle_prev
    retarding = m.t_retard_s == m.t_retard_s
    speed = airspeed_fps(w)
    asked = 0.0
    if not retarding or ap.retard_floor_fps < math.inf:     # a floor keeps the FLC flying
        asked = ap.trim_throttle - controllers.output(w.ctl[C_SPEED], ap.vt_cmd_fps - speed,
                                                      -airspeed_rate_fps2(w))
        asked = 0.0 if asked < 0.0 else 1.0 if asked > 1.0 else asked
    if retarding:
        left = 0.0 if ap.retard_s <= 0.0 else max(0.0, 1.0 - (s.t_s - m.t_retard_s) / ap.retard_s)
        thr = m.throttle_retard0 * left
        if speed < ap.vt_cmd_fps - ap.retard_floor_fps and asked > thr:
            thr = asked
        m.dthrottle = thr - ap.trim_throttle
        return thr
    m.dthrottle = asked - ap.trim_throttle
    return asked
