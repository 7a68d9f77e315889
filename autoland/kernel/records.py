"""The records of the closed loop's workspace besides the state, commands and log
(:mod:`autoland.kernel.layout`): the controllers, the autopilot's parameters and memory,
the loop's, the events, the elevator servo, and one record per kind of plant, with the
property-node slots of a JSBSim aircraft. Pure data: numpy only; the names are also
reachable through :mod:`autoland.kernel.layout`."""

from __future__ import annotations

import numpy as np

F8, I8 = np.float64, np.int64


def _dtype(rows) -> np.dtype:
    """A C-aligned structured dtype from ``(name, type[, shape], meaning)`` rows."""
    spec = []
    for row in rows:
        name, kind = row[0], row[1]
        shape = row[2] if len(row) == 4 else None
        spec.append((name, kind, shape) if shape is not None else (name, kind))
    return np.dtype(spec, align=True)


def new_record(dtype: np.dtype, n: int = 1) -> np.recarray:
    """``n`` zeroed records of ``dtype`` as a ``np.recarray`` (attribute access in plain
    Python too, for ``NUMBA_DISABLE_JIT=1``)."""
    return np.zeros(n, dtype).view(np.recarray)


# --------------------------------------------------------------------------------------
# Controllers, autopilot, loop
# --------------------------------------------------------------------------------------

CONTROLLER = _dtype((
    ("kind", F8, "KIND_NONE, KIND_FUZZY or KIND_PID"),
    ("levels", I8, "output quantization levels k of eq. 17"),
    ("rules", I8, (25,), "Table 1 flattened: rules[5 i + j], output set of error set i, rate j"),
    ("su", F8, "output scaling factor [output unit]"),
    ("s1_e", F8, "stage-1 error scaling [1/error unit]"),
    ("s1_edot", F8, "stage-1 error-rate scaling [1/rate unit]"),
    ("s2_e", F8, "stage-2 error scaling (stage 1's when it has none)"),
    ("s2_edot", F8, "stage-2 error-rate scaling"),
    ("th_e", F8, "switch threshold on |e| (-1: never)"),
    ("rearm_e", F8, "back to stage 1 above this |e| (inf: never)"),
    ("blend_frames", F8, "frames over which stage 1 blends into stage 2 (0: instant)"),
    ("kp", F8, "PID proportional gain"),
    ("ki", F8, "PID integral gain"),
    ("kd", F8, "PID rate gain"),
    ("u_max", F8, "PID output limit"),
    ("i_max", F8, "fuzzy PD+I: limit of the integral term |ki I| (output unit)"),
    ("dt_s", F8, "PID integration step [s]"),
    # memory
    ("stage", F8, "scaling stage in use (1, 2)"),
    ("armed", F8, "the switch is armed (|e| has been above th_e)"),
    ("blend_left", F8, "blend frames left"),
    ("integral", F8, "integral of e dt (PID; fuzzy PD+I)"),
))

AUTOPILOT = _dtype((
    ("trim_elevator_deg", F8, "trim elevator command [deg]"),
    ("trim_throttle", F8, "trim throttle 0-1"),
    ("trim_alpha_rad", F8, "trim angle of attack [rad]"),
    ("gamma_d_rad", F8, "glide-path angle [rad]"),
    ("vt_cmd_fps", F8, "commanded airspeed [ft/s]"),
    ("capture_d_ft", F8, "capture tolerance on |d| [ft]"),
    ("capture_gamma_rad", F8, "capture tolerance on |gamma - gamma_d| [rad]"),
    ("capture_dwell_s", F8, "the tolerances must hold this long for the capture [s]"),
    ("start_in_flare", F8, "the run starts in the flare (0/1)"),
    ("has_flare", F8, "a flare law is flown (0/1)"),
    ("flare_h0_ft", F8, "flare start height [ft]"),
    ("flare_tau_s", F8, "flare time constant [s]"),
    ("flare_aim_ft", F8, "flare aim point below the runway [ft]"),
    ("has_flare_ctl", F8, "the flare has its own controllers (0/1)"),
    ("alpha_ref_entry", F8, "the flare's attitude takes alpha at entry (0: trim)"),
    ("flare_rate_height", F8, "the flare's path angle from the height (0: from time)"),
    ("aileron_deg", F8, "aileron held without a lateral autopilot [deg]"),
    ("rudder_deg", F8, "rudder held without a lateral autopilot [deg]"),
    ("derotation_rps", F8, "nose lowered at this rate after touchdown [rad/s]"),
    ("handover_s", F8, "deviation FLC's output fades out over this after touchdown [s]"),
    ("has_rollout", F8, "brake and steer after the nose gear is down (0/1)"),
    ("rollout_brake", F8, "rollout brake command 0-1"),
    ("rollout_stop_fps", F8, "the run stops below this ground speed [ft/s]"),
    ("has_autobrake", F8, "the rollout's brakes hold a deceleration (0: rollout_brake)"),
    ("autobrake_decel_fps2", F8, "the autobrake's least deceleration [ft/s^2]"),
    ("autobrake_stop_x_ft", F8, "it stops the aircraft by this x [ft] where its setting "
     "would not (inf: the setting alone)"),
    ("autobrake_brake_max", F8, "its largest brake command 0-1"),
    ("autobrake_kp", F8, "its brake command per ft/s^2 of deceleration short"),
    ("autobrake_ki", F8, "its integral's rate per ft/s^2 short [1/s]"),
    ("steer_per_rudder_deg", F8, "nose-wheel command per degree of rudder"),
    ("rollout_align_main", F8, "the rollout's lateral law (rudder on the heading the "
     "centreline asks for) from main-gear contact (1) or from nose-gear contact (0)"),
    ("rollout_track_gain", F8, "on the ground the localizer FLC sees y and its rate times "
     "this (the centreline tracked more tightly than the beam in the air; 1: the same)"),
    ("rollout_rudder_gain", F8, "on the ground the yaw loop's output times this (1: as in "
     "the air)"),
    ("has_lateral", F8, "a lateral autopilot flies aileron and rudder (0/1)"),
    ("has_localizer", F8, "the lateral autopilot has a localizer FLC (0/1)"),
    ("yaw_mode", F8, "YAW_HEADING, YAW_SIDESLIP or YAW_CRAB"),
    ("lateral_aileron_trim_deg", F8, "trim aileron the lateral FLCs add to [deg]"),
    ("lateral_rudder_trim_deg", F8, "trim rudder the lateral FLCs add to [deg]"),
    ("lateral_dt_s", F8, "frame for the rates of sideslip and offset [s]"),
    ("speed_on_cas", F8, "the velocity FLC holds the calibrated airspeed (0: the true)"),
    ("glide_attitude", F8, "glide path: 0 the paper's (the deviation FLC's elevator beside "
     "the pitch FLC's); 1 the deviation FLC commands a pitch-attitude increment [deg] the "
     "pitch FLC holds (a cascade)"),
    ("path_gain_height_ft", F8, "below this wheel height the deviation FLC's output is "
     "scaled by h / it [ft] (glide-slope gain programming; -1: never)"),
    ("flare_sink_law", F8, "flare law: 0 the paper's (height, elevator sum); 1 sink rate to "
     "pitch attitude (cascade)"),
    ("flare_early_max_ft", F8, "sink-rate flare: it starts as soon as the sink reaches the "
     "law's rate at the height, below this wheel height [ft] (-1: at flare_h0_ft only)"),
    ("flare_pitch_min_rad", F8, "sink-rate flare: the attitude command's floor [rad] (-inf: "
     "none)"),
    ("flare_pitch_min_entry_rad", F8, "sink-rate flare: the attitude command's floor "
     "relative to the attitude at entry [rad] (-inf: none)"),
    ("flare_pitch_max_rad", F8, "its ceiling [rad] (inf: none)"),
    ("flare_vg_ref_fps", F8, "sink-rate flare: the ground speed at which flare_tau_s holds "
     "[ft/s]; at ground speed V_g the law's constant is flare_tau_s times this over V_g "
     "(-1: flare_tau_s at every speed)"),
    ("flare_hold_height_ft", F8, "sink-rate flare: below this wheel height the attitude "
     "command rises no more [ft] (-1: never)"),
    ("flare_hold_pitch_min_rad", F8, "sink-rate flare: below the hold height the "
     "attitude command falls no lower than this [rad] (-inf: no limit)"),
    ("flare_elevator_filter_s", F8, "sink-rate flare: the elevator reference is the glide's "
     "command low-passed over this [s], the entry's difference faded over it (0: the "
     "command at entry)"),
    ("flare_feedforward", F8, "sink-rate flare: the attitude command carries the law's "
     "path-angle change since entry (0/1)"),
    ("retard_height_ft", F8, "the throttle retards to idle from this wheel height [ft] "
     "(-1: never)"),
    ("retard_s", F8, "over this time [s]"),
    ("retard_floor_fps", F8, "in the retard, below the commanded airspeed less this [ft/s] "
     "the velocity FLC's throttle is kept where it asks for more (inf: never)"),
    ("rollout_elevator_fade", F8, "on the rollout the pitch FLC's elevator fades out over "
     "handover_s, the nose on its wheel (0: it holds the derotation's attitude)"),
    ("elevator_rate_max_dps", F8, "the elevator command slews at most this fast [deg/s] "
     "(inf: no limit)"),
    ("decrab_height_ft", F8, "crab mode: decrab at this wheel height [ft] (-1: at the flare)"),
    ("bank_limit_height_ft", F8, "below this wheel height the bank command is limited to "
     "bank_limit_rad [ft] (-1: never)"),
    ("bank_limit_rad", F8, "that limit [rad]"),
    ("bank_taper_height_ft", F8, "below this wheel height the limit falls in proportion to "
     "the height [ft] (-1: no taper)"),
    ("bank_limit_ground_rad", F8, "to this at the runway [rad]"),
    ("decrab_sideslip_max_rad", F8, "the decrab slips at most this much [rad] (inf: it aligns "
     "the heading whatever the sideslip)"),
    ("decrab_align_height_ft", F8, "below this wheel height the limited decrab aligns the "
     "heading with the runway whatever the sideslip [ft] (-1: never)"),
    ("has_lift", F8, "sink-rate flare: direct lift, the spoilers modulated by the flare's lift "
     "loop about trim_spoiler (0/1)"),
    ("trim_spoiler", F8, "the spoiler position the plant is trimmed and flies with in the air "
     "0-1 (0: retracted)"),
))

AUTOPILOT_MEMORY = _dtype((
    ("phase", F8, "phase code"),
    ("done", F8, "the rollout has stopped (0/1)"),
    ("captured", F8, "the glide path has been captured (0/1)"),
    ("t_in_tolerance_s", F8, "since when the capture tolerances hold [s]; NaN: they do not"),
    ("t_flare_s", F8, "flare entry time [s]"),
    ("t_ground_s", F8, "touchdown time (first main-gear frame) [s]"),
    ("theta_td_rad", F8, "pitch at that frame [rad]"),
    ("de2_td_deg", F8, "deviation FLC output at that frame [deg]"),
    ("h_cmd_ft", F8, "commanded height [ft]"),
    ("gamma_cmd_rad", F8, "commanded path angle [rad]"),
    ("theta_cmd_rad", F8, "commanded pitch [rad]"),
    ("alpha_ref_rad", F8, "alpha in the attitude command [rad]"),
    ("de1_deg", F8, "pitch FLC output [deg]"),
    ("de2_deg", F8, "deviation FLC output [deg]"),
    ("dthrottle", F8, "velocity FLC throttle from trim"),
    ("phi_cmd_rad", F8, "bank command [rad]"),
    ("psi_cmd_rad", F8, "heading command [rad]"),
    ("da_deg", F8, "bank FLC aileron [deg]"),
    ("dr_deg", F8, "yaw FLC rudder [deg]"),
    ("prev_beta_rad", F8, "last frame's sideslip [rad]"),
    ("has_prev_beta", F8, "prev_beta_rad is set (0/1)"),
    ("beta_rate_rps", F8, "the sideslip's rate, filtered over SIDESLIP_RATE_FILTER_S [rad/s]"),
    ("prev_y_ft", F8, "last frame's offset [ft]"),
    ("has_prev_y", F8, "prev_y_ft is set (0/1)"),
    ("on_heading", F8, "the yaw FLC holds the heading (0: the sideslip)"),
    ("lateral_on_ground", F8, "the lateral autopilot is in its ground mode (0/1)"),
    ("theta_ref_rad", F8, "sink-rate flare: the attitude at flare entry [rad]"),
    ("elevator_ref_deg", F8, "sink-rate flare: the elevator reference, the command at "
     "flare entry or its low-pass there [deg]"),
    ("hdot_ref_fps", F8, "sink-rate flare: the climb rate at flare entry [ft/s]; NaN: not "
     "yet (a run that starts in the flare takes its first frame's)"),
    ("dtheta_rad", F8, "sink-rate flare: the path loop's attitude increment [rad]"),
    ("sink_err_prev", F8, "sink-rate flare: last frame's sink-rate error [ft/s]; NaN: none"),
    ("sink_errdot", F8, "sink-rate flare: its filtered rate [ft/s^2]"),
    ("dspoiler", F8, "sink-rate flare: the lift loop's spoiler increment on trim_spoiler (0-1 "
     "units)"),
    ("t_retard_s", F8, "time the throttle retard began [s]; NaN: not yet"),
    ("throttle_retard0", F8, "throttle command when it began"),
    ("elevator_prev_deg", F8, "last frame's elevator command [deg]; NaN: none"),
    ("elevator_lp_deg", F8, "the elevator command low-passed before the flare [deg]"),
    ("elevator_bump_deg", F8, "sink-rate flare: the entry's command less elevator_lp_deg, "
     "faded out [deg]"),
    ("throttle_prev", F8, "last frame's throttle command"),
    ("decrabbed", F8, "the limited decrab is on: the rudder holds the sideslip clamp(psi + "
     "beta) (0/1)"),
    ("t_rollout_s", F8, "nose-gear contact time [s]"),
    ("de1_rollout_deg", F8, "pitch FLC output then [deg] (faded out on the rollout)"),
    ("vg_prev_fps", F8, "autobrake: last frame's ground speed [ft/s]; NaN: none"),
    ("decel_fps2", F8, "autobrake: the ground speed's rate of fall, filtered [ft/s^2]"),
    ("brake_i", F8, "autobrake: its integral, 0 to autobrake_brake_max"),
))

LOOP = _dtype((
    ("plant", F8, "PLANT_PYTHON, PLANT_LINEAR or PLANT_JSBSIM"),
    ("builtin", F8, "the built-in autopilot flies (0: a Python one)"),
    ("dt_s", F8, "frame [s]"),
    ("frames", F8, "frames the log holds"),
    ("stop_after_s", F8, "the run goes on this long after touchdown [s]"),
    ("trim_elevator_deg", F8, "the plant's trim elevator command [deg] (log: de_cmd_deg)"),
    ("alpha_max_rad", F8, "divergence limits"),
    ("theta_max_rad", F8, ""),
    ("vt_min_fps", F8, ""),
    ("h_max_ft", F8, ""),
    ("td_found", F8, "a touchdown has been found (0/1)"),
    ("td_prev_valid", F8, "td_prev holds the last airborne frame (0/1)"),
    ("t_stop_s", F8, "the run stops at this time (touchdown + stop_after_s)"),
    ("prev_valid", F8, "prev holds the last frame's state (0/1)"),
    ("n_events", F8, "events recorded"),
    ("rows", F8, "frames logged"),
    ("why", F8, "failure code (FAILURES)"),
    ("why_value", F8, "the limit a failure crossed"),
    ("has_runway", F8, "the plant lands on a runway of known size (0/1)"),
    ("runway_length_ft", F8, "paved length past the threshold [ft]"),
    ("runway_half_width_ft", F8, "half the paved width [ft]"),
    ("half_track_ft", F8, "half the main gear's track [ft]"),
))

EVENT = _dtype((
    ("name", F8, "event code (EVENT_NAMES)"),
    ("cause", F8, "cause code (CAUSES)"),
    ("t_s", F8, "time [s]"),
    ("value", F8, "value the cause is worded with"),
    ("value2", F8, "a second value for the cause"),
    ("group", F8, "GROUP_AUTOPILOT, GROUP_LOOP or GROUP_TOUCHDOWN"),
))

SERVO = _dtype((
    ("elevator_lo_deg", F8, "elevator command limits [deg]"),
    ("elevator_hi_deg", F8, ""),
    ("elevator_tau_s", F8, "servo time constant (0: follows within the frame) [s]"),
    ("elevator_rate_limit_dps", F8, "servo rate limit [deg/s] (inf: none)"),
))

# --------------------------------------------------------------------------------------
# Plants
# --------------------------------------------------------------------------------------

#: The JSBSim properties read each frame, in ``w.jsb.node`` slots 0..N_READ-1.
JSB_READS = ("vt", "alpha", "theta", "q", "h_agl", "lat", "lon", "hdot", "udot", "vdot", "wdot",
             "elevator_pos", "throttle_pos", "phi", "psi_true", "beta", "p", "r", "v_north",
             "v_east", "vc")
(RD_VT, RD_ALPHA, RD_THETA, RD_Q, RD_H, RD_LAT, RD_LON, RD_HDOT, RD_UDOT, RD_VDOT, RD_WDOT,
 RD_EL, RD_THR, RD_PHI, RD_PSI, RD_BETA, RD_P, RD_R, RD_VN, RD_VE, RD_VC) = range(len(JSB_READS))
N_READ = len(JSB_READS)
#: The properties written, in the slots after the reads.
JSB_WRITES = ("elevator_cmd", "aileron_cmd", "rudder_cmd", "spoiler_cmd", "left_brake",
              "right_brake", "steer_cmd", "wind_north", "wind_east", "wind_down", "gust_rise",
              "gust_hold", "gust_fall", "gust_magnitude", "gust_frame", "gust_x", "gust_y",
              "gust_z", "gust_start")
(WR_EL, WR_AIL, WR_RUD, WR_SPOILER, WR_BRAKE_L, WR_BRAKE_R, WR_STEER, WR_WIND_N, WR_WIND_E,
 WR_WIND_D, WR_GUST_RISE, WR_GUST_HOLD, WR_GUST_FALL, WR_GUST_MAG, WR_GUST_FRAME, WR_GUST_X,
 WR_GUST_Y, WR_GUST_Z, WR_GUST_START) = range(N_READ, N_READ + len(JSB_WRITES))
MAX_ENGINES, MAX_MAIN, MAX_OTHER, MAX_STRUCTURE = 8, 16, 16, 32
WR_THROTTLE = N_READ + len(JSB_WRITES)              # MAX_ENGINES slots
WOW_MAIN = WR_THROTTLE + MAX_ENGINES                # MAX_MAIN slots
WOW_OTHER = WOW_MAIN + MAX_MAIN                     # MAX_OTHER slots
WOW_STRUCTURE = WOW_OTHER + MAX_OTHER               # MAX_STRUCTURE slots
N_NODES = WOW_STRUCTURE + MAX_STRUCTURE
MAX_GUSTS, MAX_SHEAR_ROWS = 16, 32
SHEAR_LAWS = ("none", "log", "power", "table")
SHEAR_NONE, SHEAR_LOG, SHEAR_POWER, SHEAR_TABLE = 0.0, 1.0, 2.0, 3.0
#: Below this height the shear laws hold their value there (the log law goes to -inf).
MIN_SHEAR_HEIGHT_FT = 3.0
#: What starts a gust: its frame, the wheel height descending through a value, or the
#: distance along the runway passing one.
GUST_AT_FRAME, GUST_AT_HEIGHT, GUST_AT_X = 0.0, 1.0, 2.0

JSBSIM = _dtype((
    ("direct", F8, "the kernel reads and writes the properties itself (0: Python does)"),
    ("fn_get", I8, "address of SGPropertyNode::getDoubleValue"),
    ("fn_set", I8, "address of SGPropertyNode::setDoubleValue(double)"),
    ("node", I8, (N_NODES,), "property-node addresses by slot (0: absent)"),
    ("value", F8, (N_NODES,), "values by slot: read (Python fills) or to write"),
    ("written", F8, (N_NODES,), "slot written this frame (0/1), for Python to write"),
    ("n_engines", F8, "throttle slots used"),
    ("n_main", F8, "main-gear contacts"),
    ("n_other", F8, "other gear contacts"),
    ("n_structure", F8, "structure contacts"),
    ("has_spoiler", F8, "the model has ground spoilers (0/1)"),
    ("main_body_ft", F8, (MAX_MAIN, 3), "main-wheel contact points in body axes [ft]"),
    ("reach_ft", F8, "contacts are read below this cg height [ft]"),
    ("throttle_scale", F8, "throttle position = property x this"),
    ("gpip_ft", F8, "glide-path intercept point past the threshold [ft]"),
    ("tan_gd", F8, "tan of the glide slope"),
    ("cos_gd", F8, "cos of the glide slope"),
    # the runway frame's constants (RunwayFrame)
    ("lon0", F8, "threshold longitude [rad]"),
    ("a_ft", F8, "ellipsoid equatorial radius [ft]"),
    ("e2", F8, "ellipsoid eccentricity squared"),
    ("h0_ft", F8, "runway elevation [ft]"),
    ("slat0", F8, "sin of the threshold latitude"),
    ("clat0", F8, "cos of the threshold latitude"),
    ("n0_term", F8, "threshold's north term"),
    ("cpsi", F8, "cos of the runway heading"),
    ("spsi", F8, "sin of the runway heading"),
    ("psi_rw", F8, "runway heading [rad]"),
    # surfaces: deg per unit command (negative side, positive side) and travel
    ("el_neg", F8, ""), ("el_pos", F8, ""), ("el_lo", F8, ""), ("el_hi", F8, ""),
    ("ail_neg", F8, ""), ("ail_pos", F8, ""), ("ail_lo", F8, ""), ("ail_hi", F8, ""),
    ("rud_neg", F8, ""), ("rud_pos", F8, ""), ("rud_lo", F8, ""), ("rud_hi", F8, ""),
    # the air
    ("shear_law", F8, "SHEAR_* (SHEAR_NONE: the wind is not updated per frame)"),
    ("wind_speed_fps", F8, "wind speed at the reference height [ft/s]"),
    ("wind_ref_ft", F8, "reference height [ft]"),
    ("wind_z0_ft", F8, "log law roughness length [ft]"),
    ("wind_exponent", F8, "power law exponent"),
    ("wind_cos_from", F8, "cos of the (log, power) wind's from-direction"),
    ("wind_sin_from", F8, "sin of it"),
    ("n_shear_rows", F8, "table rows"),
    ("shear_table", F8, (MAX_SHEAR_ROWS, 3), "rows: height [ft], speed [ft/s], from [deg]"),
    ("n_gusts", F8, "gusts"),
    ("gust", F8, (MAX_GUSTS, 10), "rows: trigger (GUST_AT_*), its value (frame, wheel height "
     "[ft] or x [ft]), rise, hold, fall [s], magnitude [ft/s], direction north, east, down, "
     "started (0/1)"),
    # memory
    ("h_cg_ft", F8, "cg height read this frame [ft]"),
    ("braking", F8, "brakes and steering are written (once the rollout uses them)"),
    ("touched", F8, (MAX_STRUCTURE,), "structure contacts that have touched (0/1)"),
))

LINEAR = _dtype((
    ("phi", F8, (9, 9), "discrete state transition"),
    ("gam", F8, (9, 2), "discrete input matrix"),
    ("f", F8, (9, 9), "continuous F (for the state's rates)"),
    ("g", F8, (9, 2), "continuous G"),
    ("z", F8, (9,), "state: v, alpha, theta, q, h, d, throttle, elevator, 1"),
    ("u", F8, (2,), "inputs held: throttle, elevator [deg]"),
    ("zdot", F8, (9,), "rates at the current state and inputs"),
    ("x_ft", F8, "distance flown [ft]"),
    ("vt0_fps", F8, "trim airspeed [ft/s]"),
    ("el_lo", F8, "servo input limits [deg]"),
    ("el_hi", F8, ""),
))
