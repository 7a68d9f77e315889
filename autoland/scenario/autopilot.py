"""The scenario's ``autopilot`` section: the paper's FLCs (and the PID baseline that can
stand in for them), by phase and loop."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, ValidationInfo, field_validator, model_validator

from autoland.fuzzy.rules import SET_NAMES
from autoland.fuzzy.schedule import ScalingSchedule
from autoland.scenario.common import (
    ANGLE_MAX_RAD,
    GENERIC_MAX,
    HEIGHT_MAX_FT,
    Airspeed,
    Bounded,
    Scale,
    Time,
    between,
)
from autoland.scenario.common import Strict as _Strict

_Gain = Bounded
_OutputLimit = between(0.0, GENERIC_MAX, lo_open=True)
_CaptureDeviation = between(0.0, HEIGHT_MAX_FT, lo_open=True)
_CaptureAngle = between(0.0, ANGLE_MAX_RAD, lo_open=True)


class FLCConfig(_Strict):
    """One fuzzy PD controller: output scaling ``su`` and its input-scaling schedule."""

    su: Scale = Field(description="output scaling factor S_u (output units per normalized unit)")
    s1_e: Scale = Field(description="stage-1 error scaling S1_e (1 / error unit)")
    s1_edot: Scale = Field(description="stage-1 error-rate scaling S1_edot (1 / rate unit)")
    s2_e: Scale | None = Field(None, description="stage-2 error scaling S2_e")
    s2_edot: Scale | None = Field(None, description="stage-2 error-rate scaling S2_edot")
    th_e: Scale | None = Field(None, description="switch to stage 2 when |e| <= th_e")
    rearm_e: Scale | None = Field(None, description="back to stage 1 when |e| > rearm_e")
    blend_s: Time = Field(
        0.0,
        description="seconds over which stage 1 blends into "
        "stage 2 (0: the paper's instant switch)",
    )
    ki: between(0.0, GENERIC_MAX) = Field(
        0.0, description="integral gain (output unit per error unit second): the term "
        "-ki * integral(e dt) opposes the error, as Table 1's output does; 0: the paper's PD "
        "(a fuzzy PD+I otherwise, beyond the paper)")
    i_max: between(0.0, GENERIC_MAX) | None = Field(
        None, description="limit of the integral term |ki I| (output unit); required with ki")

    @model_validator(mode="after")
    def _schedule_is_consistent(self):
        self.schedule()
        if self.ki != 0.0 and self.i_max is None:
            raise ValueError("ki needs i_max, the limit of the integral term (output unit)")
        return self

    def schedule(self) -> ScalingSchedule:
        """The scaling schedule of this controller."""
        return ScalingSchedule(
            self.s1_e, self.s1_edot, self.s2_e, self.s2_edot, self.th_e, self.rearm_e, self.blend_s
        )


class PhaseConfig(_Strict):
    """The elevator FLCs of one phase: pitch (output delta_e1) and deviation (delta_e2)."""

    pitch: FLCConfig
    deviation: FLCConfig


class FlarePhaseConfig(PhaseConfig):
    """The flare's FLCs: the elevator's pitch and deviation FLCs and, with direct lift, the
    spoilers' lift FLC."""

    lift: FLCConfig | None = Field(
        None, description="direct lift (beyond the paper; the sink-rate flare only): e = the "
        "flare's sink-rate error h_dot_cmd - h_dot [ft/s], edot its rate [ft/s^2], the same "
        "inputs as the flare's deviation FLC; out: spoiler increment [0-1] on "
        "plant.spoilers, Table 1's sign (a sink faster than the law's retracts them, more "
        "lift); the sum is held inside 0-1")


class LateralConfig(_Strict):
    """The lateral FLCs: aileron on bank, rudder on heading or sideslip, and optionally a
    localizer FLC whose output (rad) is the bank command."""

    yaw_on: Literal["heading", "sideslip", "crab"] = Field(
        "heading", description="heading: hold the runway heading (the paper's case); "
        "sideslip: coordinate (with a localizer); crab: sideslip until the flare, then "
        "heading (decrab)")
    bank: FLCConfig = Field(description="e = phi_cmd - phi [rad], edot = -p [rad/s]; out deg")
    yaw: FLCConfig = Field(description="e = heading error [rad] or -beta, edot = -r or "
                                       "-beta_dot; out deg")
    localizer: FLCConfig | None = Field(
        None, description="e = -y [ft], edot = -y_dot [ft/s]; out: bank command [rad]")
    decrab_height_ft: Annotated[float, Field(gt=0.0, le=500.0)] | None = Field(
        None, description="yaw_on: crab decrabs (the rudder aligns the heading with the "
        "runway) at this wheel height [ft]; default: at the flare entry")
    bank_limit_height_ft: Annotated[float, Field(gt=0.0, le=1000.0)] | None = Field(
        None, description="below this wheel height the localizer's bank command is limited "
        "to bank_limit_deg (a wing tip near the runway); default: no limit")
    bank_limit_deg: Annotated[float, Field(gt=0.0, le=45.0)] = Field(
        5.0, description="that limit [deg]")
    bank_taper_height_ft: Annotated[float, Field(gt=0.0, le=1000.0)] | None = Field(
        None, description="below this wheel height the bank limit falls in proportion to the "
        "height, to bank_limit_ground_deg at the runway (the wings come level for the "
        "touchdown while the localizer still steers); default: no taper")
    bank_limit_ground_deg: Annotated[float, Field(gt=0.0, le=45.0)] = Field(
        1.0, description="the tapered limit at the runway [deg]")

    @model_validator(mode="after")
    def _taper_inside_the_limit(self):
        taper = self.bank_taper_height_ft
        if taper is None:
            return self
        if self.bank_limit_height_ft is None or taper > self.bank_limit_height_ft:
            raise ValueError(f"bank_taper_height_ft ({taper:g} ft) tapers the bank limit: it "
                             "needs bank_limit_height_ft at or above it")
        if self.bank_limit_ground_deg > self.bank_limit_deg:
            raise ValueError(f"bank_limit_ground_deg ({self.bank_limit_ground_deg:g} deg) must "
                             f"not exceed bank_limit_deg ({self.bank_limit_deg:g} deg)")
        return self
    decrab_sideslip_max_deg: Annotated[float, Field(gt=0.0, le=20.0)] | None = Field(
        None, description="the decrab slips toward the runway heading as far as this "
        "sideslip [deg], the crab left over landing with the wheels (a real autoland's "
        "runway alignment, within the roll control's reach); default: it aligns the heading "
        "whatever the sideslip")
    decrab_align_height_ft: Annotated[float, Field(gt=0.0, le=100.0)] | None = Field(
        None, description="below this wheel height [ft] the limited decrab's sideslip limit "
        "is lifted: the rudder aligns the heading with the runway in the last seconds, "
        "too late for the slip to carry the aircraft far downwind; needs "
        "decrab_sideslip_max_deg; default: the limit holds to the runway")

    @model_validator(mode="after")
    def _align_after_a_limited_decrab(self):
        h = self.decrab_align_height_ft
        if h is None:
            return self
        if self.decrab_sideslip_max_deg is None:
            raise ValueError(f"decrab_align_height_ft ({h:g} ft) lifts the decrab's sideslip "
                             "limit: it needs decrab_sideslip_max_deg")
        if self.decrab_height_ft is not None and h > self.decrab_height_ft:
            raise ValueError(f"decrab_align_height_ft ({h:g} ft) must not be above "
                             f"decrab_height_ft ({self.decrab_height_ft:g} ft)")
        return self


class PIDConfig(_Strict):
    """One PID standing in for an FLC (``controller: pid``): same inputs e and edot, same
    output unit and sign (Table 1 opposes the error, so the paper's loops have gains <= 0).
    ``autoland.control.pid_gains.pid_from_flc`` derives it from an FLC's linearization."""

    kp: _Gain = Field(description="proportional gain (output unit per error unit)")
    ki: _Gain = Field(0.0, description="integral gain (output unit per error unit second); "
                                       "0: a PD, as the FLC is")
    kd: _Gain = Field(description="rate gain (output unit per error-rate unit)")
    u_max: _OutputLimit = Field(description="output limit |u| <= u_max (output unit); the "
                                        "integrator clamps against it (anti-windup)")

    @model_validator(mode="after")
    def _one_sign(self):
        signs = {g > 0 for g in (self.kp, self.ki, self.kd) if g != 0.0}
        if len(signs) > 1:
            raise ValueError("kp, ki and kd must not have opposite signs (the paper's loops "
                             "oppose the error: all <= 0)")
        return self


class PIDPhaseConfig(_Strict):
    """The elevator PIDs of one phase, in place of its pitch and deviation FLCs."""

    pitch: PIDConfig
    deviation: PIDConfig


class PIDFlareConfig(PIDPhaseConfig):
    """The flare's PIDs, in place of its pitch, deviation and lift FLCs."""

    lift: PIDConfig | None = None


class PIDLateralConfig(_Strict):
    """The lateral PIDs, in place of the bank, yaw and localizer FLCs."""

    bank: PIDConfig
    yaw: PIDConfig
    localizer: PIDConfig | None = None


class PIDSection(_Strict):
    """A PID for every loop the autopilot flies, under the FLC's name."""

    glide: PIDPhaseConfig
    flare: PIDFlareConfig | None = None
    speed: PIDConfig
    lateral: PIDLateralConfig | None = None


def _pid_mismatch(ap: dict, pid: PIDSection) -> str:
    """Which loop of the FLC sections ``ap`` (validated data) the PID section lacks or has
    in excess, or ''."""
    lat, flare = ap.get("lateral"), ap.get("flare")
    flown = {"flare": flare is not None, "lateral": lat is not None,
             "lateral.localizer": lat is not None and lat.localizer is not None,
             "flare.lift": flare is not None and flare.lift is not None}
    given = {"flare": pid.flare is not None, "lateral": pid.lateral is not None,
             "lateral.localizer": pid.lateral is not None and pid.lateral.localizer is not None,
             "flare.lift": pid.flare is not None and pid.flare.lift is not None}
    parent = {"lateral.localizer": "lateral", "flare.lift": "flare"}
    for loop, fly in flown.items():
        if fly and not given[loop]:
            return f"a PID for {loop} is missing: autopilot.{loop} is flown"
        if given[loop] and not fly and (loop not in parent or flown[parent[loop]]):
            return f"a PID for {loop} is given, but there is no autopilot.{loop} to replace"
    return ""


class AutopilotConfig(_Strict):
    """The paper's longitudinal autopilot."""

    levels: Annotated[int, Field(ge=5, le=100001)] = Field(
        21, description="output quantization levels k of eq. 17"
    )
    rules: list[list[Literal[SET_NAMES]]] | None = Field(
        None,
        description="5x5 rule table (rows: error NB..PB, columns: rate NB..PB); default Table 1",
    )
    vt_cmd_fps: Airspeed | None = Field(
        None, description="commanded true airspeed [ft/s]; default the trim airspeed"
    )
    speed_kcas: Annotated[float, Field(gt=0.0, le=600.0)] | None = Field(
        None, description="commanded calibrated airspeed [kt] (instead of vt_cmd_fps: the "
        "velocity FLC then holds the calibrated airspeed; default, with initial.airspeed_kcas: "
        "that)")
    speed_kias: Annotated[float, Field(gt=0.0, le=600.0)] | None = Field(
        None, description="commanded indicated airspeed [kt] (the calibrated: the models have "
        "no position error)")
    path_loop: Literal["elevator", "attitude"] = Field(
        "elevator", description="the glide path's deviation FLC: elevator, its output beside "
        "the pitch FLC's (the paper's, Fig. 4); attitude, its output a pitch-attitude "
        "increment [deg] on gamma_d + alpha_ref that the pitch FLC holds (a cascade: the "
        "path angle bounded by the FLC's output, the damping the pitch FLC's; beyond the "
        "paper)")
    path_gain_height_ft: Annotated[float, Field(gt=0.0, le=2000.0)] | None = Field(
        None, description="below this wheel height the glide-path deviation FLC's output "
        "(its integral term with it) is scaled down by h / it [ft] (glide-slope gain "
        "programming: close to the runway a deviation is corrected gently, not by a dive); "
        "default: never")
    elevator_rate_max_dps: Annotated[float, Field(gt=0.0, le=1000.0)] | None = Field(
        None, description="the elevator command slews at most this fast [deg/s] (the "
        "servo's rate limit honoured by the command, in every phase and hand-over); "
        "default: no limit (the paper's)")
    capture_d_ft: _CaptureDeviation = Field(2.0, description="capture tolerance on |d| [ft]")
    capture_gamma_rad: _CaptureAngle = Field(
        0.005, description="capture tolerance on |gamma_ground - gamma_d| [rad]")
    capture_dwell_s: Time = Field(
        5.0, description="the capture: both tolerances held this long, without a break [s] "
        "(the event at its end; 0: the first frame inside)")
    flare_alpha_ref: Literal["trim", "entry"] = Field(
        "trim", description="angle of attack in the flare's attitude command theta_cmd = "
        "gamma_cmd + alpha_ref: trim (the paper's) or entry (alpha when the flare starts)")
    flare_elevator_filter_s: Annotated[float, Field(ge=0.0, le=20.0)] = Field(
        0.0, description="the sink-rate flare's elevator reference: the glide's elevator "
        "command low-passed over this time constant [s] (the gust moment of the entry "
        "frame is not held through the flare), the entry frame's difference from it faded "
        "out over the same time (bumpless); default 0: the command at entry")
    glide: PhaseConfig
    flare: FlarePhaseConfig | None = None
    speed: FLCConfig
    lateral: LateralConfig | None = None
    controller: Literal["fuzzy", "pid"] = Field(
        "fuzzy", description="fuzzy: the FLC sections fly (the paper's autopilot); pid: "
        "every FLC is replaced by the PID of the same name in the pid section (the FLC "
        "sections still say which loops exist)")
    pid: PIDSection | None = Field(
        None, validate_default=True,
        description="with controller: pid, a PID for every flown loop: glide.pitch, "
        "glide.deviation, flare.*, speed, lateral.bank, lateral.yaw, lateral.localizer")

    @field_validator("pid")
    @classmethod
    def _pid_fits_the_controller(cls, pid: PIDSection | None, info: ValidationInfo):
        controller = info.data.get("controller")
        if controller == "pid" and pid is None:
            raise ValueError("controller: pid needs this section: a PID (kp, ki, kd, u_max) "
                             "for every loop the autopilot flies")
        if controller == "fuzzy" and pid is not None:
            raise ValueError("a pid section is flown only with controller: pid")
        if pid is not None and {"glide", "speed"} <= info.data.keys():
            problem = _pid_mismatch(info.data, pid)
            if problem:
                raise ValueError(problem)
        return pid

    @model_validator(mode="after")
    def _one_speed(self):
        given = [k for k in ("vt_cmd_fps", "speed_kcas", "speed_kias")
                 if getattr(self, k) is not None]
        if len(given) > 1:
            raise ValueError(f"command the airspeed once: {' and '.join(given)} are given")
        return self

    @property
    def kcas_cmd(self) -> float | None:
        """The calibrated airspeed commanded [kt], or None."""
        return self.speed_kcas if self.speed_kcas is not None else self.speed_kias

    @model_validator(mode="after")
    def _rules_are_5x5(self):
        if self.rules is not None and (
            len(self.rules) != 5 or any(len(r) != 5 for r in self.rules)
        ):
            raise ValueError("rules must be 5 rows of 5 set names")
        return self
