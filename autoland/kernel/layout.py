"""The declared layouts of the closed loop: every record the compiled code reads and writes.

Each layout is a numpy structured dtype built from a table of ``(name, type, meaning)``
rows, so that a field exists in exactly one place: the compiled code reads it by name
(``w.cur.vt_fps``, ``w.ctl[C_SPEED].su``), the Python side fills and reads the same
records by the same names, and the log's columns are the fields of :data:`LOG`. Units
travel in the names. Flags and small integer codes are float64 (exact), so that a record
is one kind of number throughout; rule tables and property-node addresses are int64.

The workspace :data:`WORKSPACE` holds everything one run needs besides its log: the
autopilot's parameters (``ap``) and memory (``apm``), its controllers (``ctl``), the
loop's memory (``loop``), the current, previous and touchdown states, the commands, the
telemetry the log takes from the autopilot, the events, the elevator servo, and one
record per kind of plant (``jsb``: a JSBSim aircraft; ``lin``: the paper's linear model).

This module is pure data: it imports numpy only.
"""

from __future__ import annotations

import numpy as np

from autoland.kernel.records import (  # noqa: F401  (the workspace's records, named here too)
    AUTOPILOT,
    AUTOPILOT_MEMORY,
    CONTROLLER,
    EVENT,
    GUST_AT_FRAME,
    GUST_AT_HEIGHT,
    GUST_AT_X,
    JSB_READS,
    JSB_WRITES,
    JSBSIM,
    LINEAR,
    LOOP,
    MAX_ENGINES,
    MAX_GUSTS,
    MAX_MAIN,
    MAX_OTHER,
    MAX_SHEAR_ROWS,
    MAX_STRUCTURE,
    MIN_SHEAR_HEIGHT_FT,
    N_NODES,
    N_READ,
    RD_ALPHA,
    RD_BETA,
    RD_EL,
    RD_H,
    RD_HDOT,
    RD_LAT,
    RD_LON,
    RD_P,
    RD_PHI,
    RD_PSI,
    RD_Q,
    RD_R,
    RD_THETA,
    RD_THR,
    RD_UDOT,
    RD_VC,
    RD_VDOT,
    RD_VE,
    RD_VN,
    RD_VT,
    RD_WDOT,
    SERVO,
    SHEAR_LAWS,
    SHEAR_LOG,
    SHEAR_NONE,
    SHEAR_POWER,
    SHEAR_TABLE,
    WOW_MAIN,
    WOW_OTHER,
    WOW_STRUCTURE,
    WR_AIL,
    WR_BRAKE_L,
    WR_BRAKE_R,
    WR_EL,
    WR_GUST_FALL,
    WR_GUST_FRAME,
    WR_GUST_HOLD,
    WR_GUST_MAG,
    WR_GUST_RISE,
    WR_GUST_START,
    WR_GUST_X,
    WR_GUST_Y,
    WR_GUST_Z,
    WR_RUD,
    WR_SPOILER,
    WR_STEER,
    WR_THROTTLE,
    WR_WIND_D,
    WR_WIND_E,
    WR_WIND_N,
    _dtype,
    new_record,
)

F8, I8 = np.float64, np.int64


# --------------------------------------------------------------------------------------
# Phases, events, causes, controller slots
# --------------------------------------------------------------------------------------

PHASES = ("capture", "track", "flare", "touchdown", "rollout")
CAPTURE, TRACK, FLARE, TOUCHDOWN, ROLLOUT = (float(i) for i in range(len(PHASES)))

#: Events by code; each has the causes below.
EVENT_NAMES = ("capture", "flare", "touchdown", "bounce", "rollout", "stop", "excursion",
               "gust")
EV_CAPTURE, EV_FLARE, EV_TOUCHDOWN, EV_BOUNCE, EV_ROLLOUT, EV_STOP, EV_EXCURSION, EV_GUST = (
    float(i) for i in range(len(EVENT_NAMES)))

#: Causes by code: a template formatted with the event's ``value``.
CAUSES = (
    "|d| and |gamma - gamma_d| inside tolerance since t = {value:.2f} s",
    "h <= {value:g} ft",
    "scenario starts in the flare",
    "main gear on the runway",
    "main gear left the runway",
    "nose gear on the runway",
    "ground speed below {value:.3g} ft/s",
    "main gear off the paved surface at x = {value:.0f} ft, y = {value2:+.0f} ft",
    "1-cosine gust starts at h = {value:.0f} ft, x = {value2:.0f} ft",
    "sink rate {value2:.1f} ft/s reached the flare law's at h = {value:.0f} ft",
)
(CA_CAPTURED, CA_FLARE_HEIGHT, CA_START_IN_FLARE, CA_MAIN_GEAR, CA_MAIN_GEAR_LEFT,
 CA_NOSE_GEAR, CA_STOP_SPEED, CA_OFF_RUNWAY, CA_GUST, CA_FLARE_SINK) = (
    float(i) for i in range(len(CAUSES)))

#: Who raised an event: the results list the autopilot's, then the loop's (bounces, a
#: runway excursion), then touchdown (each group in time order), sorted by time (stable).
GROUP_AUTOPILOT, GROUP_LOOP, GROUP_TOUCHDOWN = 0.0, 1.0, 2.0

#: The sink-rate flare's error rate: a first-order filter of this time constant [s] on the
#: frame-to-frame difference (a raw difference at 120 Hz amplifies turbulence 120 times).
SINK_RATE_FILTER_S = 0.1
#: The sink-rate flare's attitude floor rises from the entry attitude at this rate [rad/s]
#: to its level (2 deg/s: a flare's pitch rate), so that it never steps the command.
FLARE_FLOOR_RATE_RPS = 0.0349
#: The sink-rate flare's time constant is scaled by the ground speed only above this
#: [ft/s] (a plant that gives none, or no speed over the ground, keeps tau_s).
FLARE_VG_MIN_FPS = 1.0
#: The sideslip's rate for the rudder's PD (yaw mode crab): the same first-order filter on
#: the frame-to-frame difference, which turbulence would otherwise turn into a rudder that
#: beats between its stops.
SIDESLIP_RATE_FILTER_S = 0.1
#: The autobrake's deceleration: the same first-order filter on the ground speed's
#: frame-to-frame fall (the gear's strut and tyre dynamics ring in it at 120 Hz).
DECEL_FILTER_S = 0.2
MAX_EVENTS = 64

#: The autopilot's controller slots (``w.ctl``).
CONTROLLERS = ("glide.pitch", "glide.deviation", "flare.pitch", "flare.deviation", "speed",
               "lateral.bank", "lateral.yaw", "lateral.localizer", "flare.lift")
(C_GLIDE_PITCH, C_GLIDE_DEV, C_FLARE_PITCH, C_FLARE_DEV, C_SPEED, C_BANK, C_YAW,
 C_LOC, C_FLARE_LIFT) = range(len(CONTROLLERS))
N_CTL = len(CONTROLLERS)
KIND_NONE, KIND_FUZZY, KIND_PID = 0.0, 1.0, 2.0

#: Lateral autopilot's yaw modes.
YAW_MODES = ("heading", "sideslip", "crab")
YAW_HEADING, YAW_SIDESLIP, YAW_CRAB = 0.0, 1.0, 2.0

#: Kinds of plant the loop drives.
PLANT_PYTHON, PLANT_LINEAR, PLANT_JSBSIM = 0.0, 1.0, 2.0

# --------------------------------------------------------------------------------------
# Return codes of a frame, and why a run ends
# --------------------------------------------------------------------------------------

R_OK, R_STOP, R_FAILED = 0, 1, 2

#: Why a run failed (``w.loop.why``), worded with ``w.loop.why_value`` and the state.
FAILURES = (
    "",
    "state became non-finite",
    "angle of attack {alpha_rad:.3f} rad beyond {limit} rad",
    "pitch {theta_rad:.3f} rad beyond {limit} rad",
    "airspeed {vt_fps:.1f} ft/s below {limit} ft/s",
    "altitude {h_ft:.0f} ft beyond {limit} ft",
    "the JSBSim state became non-finite at t = {t_s:.3f} s",
    "the sideslip became infinite at t = {t_s:.3f} s",
    "zero airspeed in the flare at t = {t_s:.3f} s",
    "throttle command is NaN at t = {t_s:.3f} s",
    "runway excursion at t = {t_s:.2f} s: main gear off the paved surface at x = {x_ft:.0f} "
    "ft, y = {y_ft:+.0f} ft",
)
(WHY_NONE, WHY_NONFINITE, WHY_ALPHA, WHY_PITCH, WHY_AIRSPEED, WHY_ALTITUDE,
 WHY_PLANT_NONFINITE, WHY_SIDESLIP, WHY_ZERO_AIRSPEED, WHY_NAN_THROTTLE, WHY_EXCURSION) = (
    float(i) for i in range(len(FAILURES)))
#: Failures the divergence test finds (the run's reason says "diverged at t = ...").
DIVERGENCES = (WHY_NONFINITE, WHY_ALPHA, WHY_PITCH, WHY_AIRSPEED, WHY_ALTITUDE)

#: Past these the linearized or even the 6-DOF models mean nothing: a run stops as failed.
LIMITS = {"alpha_rad": 0.6, "theta_rad": 1.2, "vt_min_fps": 50.0, "h_max_ft": 60000.0}

# --------------------------------------------------------------------------------------
# State, commands, telemetry
# --------------------------------------------------------------------------------------

STATE_ROWS = (
    ("t_s", F8, "time since the start of the run [s]"),
    ("vt_fps", F8, "true airspeed [ft/s]"),
    ("alpha_rad", F8, "angle of attack [rad]"),
    ("theta_rad", F8, "pitch attitude [rad]"),
    ("q_rps", F8, "pitch rate [rad/s]"),
    ("h_ft", F8, "height of the lowest main wheel above the runway [ft]"),
    ("d_ft", F8, "glide-path deviation, + above the path [ft]"),
    ("x_ft", F8, "distance along the runway from the threshold [ft]"),
    ("hdot_fps", F8, "climb rate [ft/s]"),
    ("vtdot_fps2", F8, "airspeed rate [ft/s^2]"),
    ("elevator_deg", F8, "elevator position [deg]"),
    ("throttle", F8, "throttle position 0-1"),
    ("phi_rad", F8, "bank angle [rad]"),
    ("psi_rad", F8, "heading relative to the runway [rad]"),
    ("beta_rad", F8, "sideslip [rad]"),
    ("p_rps", F8, "roll rate [rad/s]"),
    ("r_rps", F8, "yaw rate [rad/s]"),
    ("y_ft", F8, "offset right of the centreline [ft]"),
    ("on_ground", F8, "main gear on the ground (0/1)"),
    ("ddot_fps", F8, "rate of d from the ground velocity [ft/s]; NaN: eq. 1"),
    ("chi_rad", F8, "ground track relative to the runway [rad]"),
    ("vg_fps", F8, "horizontal ground speed [ft/s]"),
    ("nose_on_ground", F8, "a gear other than the mains on the ground (0/1)"),
    ("gamma_ground_rad", F8, "path angle over the ground, atan2(h_dot, ground speed) [rad]; "
     "NaN: theta - alpha"),
    ("vc_fps", F8, "calibrated airspeed [ft/s]; NaN: the true airspeed"),
)
STATE = _dtype(STATE_ROWS)
STATE_FIELDS = tuple(r[0] for r in STATE_ROWS)

CONTROLS_ROWS = (
    ("elevator_deg", F8, "elevator command, + trailing edge down [deg]"),
    ("throttle", F8, "throttle command 0-1"),
    ("aileron_deg", F8, "aileron command [deg]"),
    ("rudder_deg", F8, "rudder command [deg]"),
    ("spoiler", F8, "spoilers 0-1 (the trim's in the air, modulated in the flare with direct "
     "lift; deployed on the ground)"),
    ("brake", F8, "wheel brakes 0-1"),
    ("steer", F8, "nose-wheel steering -1..1, + nose right"),
)
CONTROLS = _dtype(CONTROLS_ROWS)
CONTROLS_FIELDS = tuple(r[0] for r in CONTROLS_ROWS)

TELEMETRY_ROWS = (
    ("phase", F8, "phase code (PHASES)"),
    ("h_cmd_ft", F8, "commanded height [ft]"),
    ("vt_cmd_fps", F8, "commanded airspeed [ft/s]"),
    ("theta_cmd_rad", F8, "commanded pitch [rad]"),
    ("gamma_cmd_rad", F8, "commanded flight-path angle [rad]"),
    ("de1_deg", F8, "pitch FLC output delta_e1 [deg]"),
    ("de2_deg", F8, "deviation FLC output delta_e2 [deg]"),
    ("pitch_stage", F8, "scaling stage of the active pitch FLC"),
    ("deviation_stage", F8, "scaling stage of the active deviation FLC"),
    ("speed_stage", F8, "scaling stage of the velocity FLC"),
    ("phi_cmd_rad", F8, "commanded bank [rad]"),
)
TELEMETRY = _dtype(TELEMETRY_ROWS)
TELEMETRY_FIELDS = tuple(r[0] for r in TELEMETRY_ROWS)

# --------------------------------------------------------------------------------------
# The log: one record a frame; its fields are the time-history columns
# --------------------------------------------------------------------------------------

LOG_ROWS = (
    ("t_s", F8, "time [s]"),
    ("phase", F8, "phase (PHASES)"),
    ("h_ft", F8, "wheel height above the runway [ft]"),
    ("h_cmd_ft", F8, "commanded height [ft]"),
    ("h_err_ft", F8, "h - h_cmd [ft]"),
    ("d_ft", F8, "glide-path deviation [ft]"),
    ("x_ft", F8, "along the runway [ft]"),
    ("vt_fps", F8, "true airspeed [ft/s]"),
    ("vt_cmd_fps", F8, "commanded airspeed [ft/s]"),
    ("dvt_fps", F8, "vt - vt_cmd [ft/s]"),
    ("alpha_rad", F8, "angle of attack [rad]"),
    ("theta_rad", F8, "pitch [rad]"),
    ("theta_cmd_rad", F8, "commanded pitch [rad]"),
    ("q_rps", F8, "pitch rate [rad/s]"),
    ("gamma_rad", F8, "air-path angle theta - alpha [rad]"),
    ("gamma_cmd_rad", F8, "commanded flight-path angle [rad]"),
    ("gamma_err_rad", F8, "gamma - gamma_cmd [rad]"),
    ("gamma_ground_rad", F8, "path angle over the ground [rad]"),
    ("gamma_ground_err_rad", F8, "gamma_ground - gamma_cmd [rad]"),
    ("hdot_fps", F8, "climb rate [ft/s]"),
    ("elevator_deg", F8, "elevator position [deg]"),
    ("elevator_cmd_deg", F8, "elevator command [deg]"),
    ("de_cmd_deg", F8, "elevator command from trim [deg]"),
    ("de1_deg", F8, "pitch FLC output [deg]"),
    ("de2_deg", F8, "deviation FLC output [deg]"),
    ("elevator_rate_dps", F8, "elevator servo rate [deg/s]"),
    ("throttle", F8, "throttle position 0-1"),
    ("throttle_cmd", F8, "throttle command"),
    ("pitch_stage", F8, "pitch FLC scaling stage"),
    ("deviation_stage", F8, "deviation FLC scaling stage"),
    ("speed_stage", F8, "velocity FLC scaling stage"),
    ("y_ft", F8, "offset right of the centreline [ft]"),
    ("phi_rad", F8, "bank [rad]"),
    ("phi_cmd_rad", F8, "commanded bank [rad]"),
    ("psi_rad", F8, "heading relative to the runway [rad]"),
    ("beta_rad", F8, "sideslip [rad]"),
    ("p_rps", F8, "roll rate [rad/s]"),
    ("r_rps", F8, "yaw rate [rad/s]"),
    ("aileron_cmd_deg", F8, "aileron command [deg]"),
    ("rudder_cmd_deg", F8, "rudder command [deg]"),
    ("vc_fps", F8, "calibrated airspeed [ft/s]"),
    ("vg_fps", F8, "ground speed [ft/s]"),
    ("brake_cmd", F8, "wheel-brake command 0-1"),
    ("steer_cmd", F8, "nose-wheel command -1..1"),
    ("spoiler_cmd", F8, "spoiler command 0-1"),
)
LOG = _dtype(LOG_ROWS)
COLUMNS = tuple(r[0] for r in LOG_ROWS)
assert LOG.itemsize == 8 * len(COLUMNS), "log columns are float64, without padding"
COLUMN_MEANINGS = {r[0]: r[2] for r in LOG_ROWS}

#: The most frames a run may hold in memory (its log: about 300 bytes a frame, 150 MB at
#: most; an hour at 120 Hz is 432,000 frames).
MAX_FRAMES = 500_000

WORKSPACE = _dtype((
    ("ap", AUTOPILOT, "the autopilot's parameters"),
    ("apm", AUTOPILOT_MEMORY, "the autopilot's memory"),
    ("ctl", CONTROLLER, (N_CTL,), "the autopilot's controllers by slot"),
    ("loop", LOOP, "the loop's parameters and memory"),
    ("cur", STATE, "this frame's state"),
    ("prev", STATE, "the last frame's"),
    ("td_prev", STATE, "touchdown: the last airborne frame's"),
    ("td_cur", STATE, "touchdown: the first on the ground"),
    ("cmd", CONTROLS, "this frame's commands"),
    ("tele", TELEMETRY, "what the log takes from the autopilot"),
    ("events", EVENT, (MAX_EVENTS,), "the events"),
    ("servo", SERVO, "the elevator servo (for the logged rate)"),
    ("jsb", JSBSIM, "a JSBSim plant's binding"),
    ("lin", LINEAR, "the linear plant"),
))


def floats(w, field: str) -> np.ndarray:
    """The float64 fields of sub-record ``field`` of workspace ``w`` as one float array
    (a view: writing it writes the workspace; STATE, CONTROLS and TELEMETRY are all
    float64, in their declared order). The Python side reads and writes a record in one
    numpy call through it."""
    view = w.view(np.ndarray)[field]
    if view.dtype.itemsize != 8 * len(view.dtype.names):
        raise ValueError(f"{field} is not a record of float64 fields only")
    return view.view(np.float64).reshape(len(view.dtype.names))


def new_workspace() -> np.recarray:
    """A zeroed workspace (one record)."""
    return new_record(WORKSPACE)


def new_log(frames: int) -> np.recarray:
    """A log of ``frames`` zeroed rows."""
    return new_record(LOG, frames)
