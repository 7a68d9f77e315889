"""The scenario's sections of the flight itself: guidance (glide path, flare, rollout), the
runway, the initial condition, the simulation, the output (the plant's: ``plant.py``)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, field_validator, model_validator

from autoland.scenario.common import (
    DT_MAX_S,
    DT_MIN_S,
    HEIGHT_MAX_FT,
    TIME_MAX_S,
    Across,
    Airspeed,
    Along,
    Angle,
    Heading,
    Height,
    PositiveHeight,
    PositiveTime,
    Rate,
    SpeedDeparture,
    Time,
    between,
)
from autoland.scenario.common import Strict as _Strict

#: the time step a scenario that gives none flies, by plant kind [s]
DEFAULT_DT_S = {"linear": 0.02, "jsbsim": 1.0 / 120.0}
#: the largest step JSBSim's plant takes [s]
JSBSIM_DT_MAX_S = 0.05
AIM_MAX_FT = 1000.0

_Aim = between(0.0, AIM_MAX_FT)
_Deviation = between(-HEIGHT_MAX_FT, HEIGHT_MAX_FT)
_Step = between(DT_MIN_S, DT_MAX_S)
_Duration = between(0.0, TIME_MAX_S, lo_open=True)


class AutobrakeConfig(_Strict):
    """An autobrake (beyond the paper): from nose-gear contact the wheel brakes hold a
    deceleration, the setting's or, where more is needed, the one that stops the aircraft
    ``stop_margin_ft`` before the runway's end (brake to stop); a PI law on the ground
    speed's rate, its integral kept inside 0 to ``brake_max``."""

    decel_fps2: Annotated[float, Field(gt=0.0, le=20.0)] = Field(
        6.0, description="the least deceleration it brakes to [ft/s^2] (an airliner's "
        "autobrake settings run from about 4 to 11; the aerodynamic and rolling drag count)")
    stop_margin_ft: Annotated[float, Field(ge=0.0, le=5000.0)] | None = Field(
        1000.0, description="where the setting would not stop it this far before the runway's "
        "end [ft], it brakes to the deceleration that does, v^2 / (2 x the distance left); "
        "past that point it brakes at brake_max; null: the setting alone")
    brake_max: Annotated[float, Field(gt=0.0, le=1.0)] = Field(
        1.0, description="the largest brake command, 0-1")
    kp_per_fps2: Annotated[float, Field(ge=0.0, le=1.0)] = Field(
        0.02, description="brake command per ft/s^2 of deceleration short of the target")
    ki_per_fps3: Annotated[float, Field(gt=0.0, le=10.0)] = Field(
        0.3, description="its integral's rate per ft/s^2 short of the target [1/s]")


class RolloutConfig(_Strict):
    """After the nose gear is down: brakes, steering for the centreline, stop."""

    brake: Annotated[float, Field(ge=0.0, le=1.0)] = Field(
        0.5, description="wheel-brake command on both mains, 0-1 (without an autobrake)")
    autobrake: AutobrakeConfig | None = Field(
        None, description="the brakes on a deceleration, not a fixed command (beyond the "
        "paper): see its keys; brake is then unused")
    stop_speed_kt: Annotated[float, Field(ge=0.0, le=200.0)] = Field(
        5.0, description="the run ends when the ground speed falls below this [kt]")
    elevator: Literal["hold", "fade"] = Field(
        "hold", description="on the rollout the pitch FLC holds the derotation's attitude "
        "(hold) or its elevator fades out over the hand-over time, the nose on its wheel "
        "(fade)")
    derotation_deg_s: Annotated[float, Field(gt=0.0, le=60.0)] | None = Field(
        None, description="from main-gear contact the pitch command falls at this rate "
        "[deg/s] to the nose wheel (default: 1.43, the paper's structure)")
    lateral_from: Literal["nose_gear", "main_gear"] = Field(
        "nose_gear", description="the rollout's lateral law (wings level, the rudder on the "
        "heading the centreline asks for, no more crab) from nose-gear contact or already "
        "from main-gear contact (a crab left at touchdown taken out at once; beyond the "
        "paper)")
    track_gain: Annotated[float, Field(gt=0.0, le=100.0)] = Field(
        1.0, description="on the rollout the localizer FLC sees the centreline offset and "
        "its rate times this (a runway is tracked more tightly than a beam; beyond the "
        "paper); 1: as in the air")
    rudder_gain: Annotated[float, Field(gt=0.0, le=10.0)] = Field(
        1.0, description="on the ground the yaw FLC's output (the rudder, and the nose wheel "
        "it steers) times this: an output scaling factor switched at the rollout's lateral "
        "law, since Table 1 answers a large heading error at zero yaw rate with half its "
        "output (beyond the paper); 1: as in the air")


class FlareConfig(_Strict):
    """The exponential flare (eqs. 4-5) with a touchdown aim point below the runway."""

    height_ft: PositiveHeight = 30.0
    tau_s: PositiveTime | None = Field(None, description="default: eq. 5, h_f0 / (V_T "
                                       "sin|gamma_d|)")
    aim_ft: _Aim = Field(0.0, description="aim point below the runway "
                                              "(0: the paper's law)")
    rate_from: Literal["time", "height"] = Field(
        "time", description="law paper: the flight-path angle the attitude command holds: "
        "the law's rate at the time into the flare (the paper's) or at the measured height, "
        "-(h + aim)/tau (a closed-loop flare: no float above the curve)")
    law: Literal["paper", "sink_rate"] = Field(
        "paper", description="paper: the deviation FLC tracks the law's height h_f(t) in "
        "elevator, beside the pitch FLC (eq. 4, Fig. 4); sink_rate: the deviation FLC "
        "turns the sink-rate error -(h + aim)/tau - h_dot into a pitch-attitude increment "
        "[deg] on the attitude at entry, which the pitch FLC holds about the elevator at "
        "entry (a cascade: bumpless, no attitude reference sampled in a transient; beyond "
        "the paper)")
    early_entry_max_ft: Annotated[float, Field(gt=0.0, le=500.0)] | None = Field(
        None, description="the flare also starts, below this wheel height [ft], as soon as "
        "the sink rate reaches the law's rate at the height, -(h + aim)/tau (a fast sink "
        "gets an early flare that starts on its curve); default: at height_ft only")
    pitch_min_deg: Annotated[float, Field(ge=-20.0, le=30.0)] | None = Field(
        None, description="law sink_rate: the attitude command's floor [deg], reached from "
        "the entry attitude at 2 deg/s (a balloon is not answered by pushing the nose down; "
        "the mains first); default none")
    pitch_min_entry_deg: Annotated[float, Field(ge=-10.0, le=10.0)] | None = Field(
        None, description="law sink_rate: the attitude command's floor relative to the "
        "attitude at entry [deg], reached from it at 2 deg/s when above it; 0: the flare "
        "never flies below the approach attitude, so the path loop's rate term, answering a "
        "quick fall of the sink in a gust, cannot push the nose under it near the runway; "
        "default none")
    ground_speed_ref_kt: Annotated[float, Field(gt=50.0, le=300.0)] | None = Field(
        None, description="law sink_rate: the ground speed [kt] at which tau_s holds; at "
        "ground speed V_g the law's time constant is tau_s V_ref / V_g, so the flare is one "
        "exponential over the ground, dh/dx = -(h + aim)/(tau_s V_ref), the early entry's "
        "test with it: where the wheels meet the runway moves little with the wind, the "
        "runway's elevation or the temperature (beyond the paper); default: tau_s at every "
        "speed")
    hold_height_ft: Annotated[float, Field(gt=0.0, le=20.0)] | None = Field(
        None, description="law sink_rate: below this wheel height the attitude command "
        "rises no more, so the wheels meet the runway without a pitch rate that raises the "
        "lift as they do; default: it rises to the touchdown")
    hold_pitch_min_deg: Annotated[float, Field(ge=-20.0, le=30.0)] | None = Field(
        None, description="law sink_rate, with hold_height_ft: below that height the "
        "attitude command falls no lower than this [deg] (nor rises to it: a command "
        "already under it stays), so a float in the last feet is not flown out nose first; "
        "default: it may fall to the floor pitch_min_deg")
    pitch_max_deg: Annotated[float, Field(ge=-20.0, le=30.0)] | None = Field(
        None, description="law sink_rate: its ceiling [deg] (short of a tail strike); "
        "default none")
    feedforward: bool = Field(
        False, description="law sink_rate: the attitude command also carries the change of "
        "the law's path angle since entry, asin(h_dot_cmd / V) - asin(h_dot_entry / V), the "
        "attitude the flare needs at constant alpha; the path loop then corrects only what "
        "the lag and the air leave (zero at entry: bumpless; beyond the paper)")
    retard_height_ft: Annotated[float, Field(ge=0.0, le=500.0)] | None = Field(
        None, description="the throttle retards to idle from this wheel height [ft] (the "
        "velocity FLC then stops); default: the velocity FLC flies to touchdown (the "
        "paper's)")
    retard_s: Time = Field(
        3.0, description="the retard's ramp from the throttle there to idle [s]")
    retard_floor_kt: Annotated[float, Field(ge=0.0, le=50.0)] | None = Field(
        None, description="in the retard, once the airspeed is this far below the command "
        "[kt], the velocity FLC's throttle is kept where it asks for more (a speed floor: "
        "the lift is not lost to a tailwind gust or a shear); default: none")

    @model_validator(mode="after")
    def _ground_speed_needs_the_sink_law(self):
        if self.ground_speed_ref_kt is not None and self.law != "sink_rate":
            raise ValueError("ground_speed_ref_kt scales the sink_rate law's time constant: "
                             "give law: sink_rate")
        return self

    @model_validator(mode="after")
    def _hold_floor_needs_the_hold(self):
        if self.hold_pitch_min_deg is not None and self.hold_height_ft is None:
            raise ValueError("hold_pitch_min_deg acts below hold_height_ft: give "
                             "hold_height_ft too")
        return self


class GuidanceConfig(_Strict):
    """Glide path and flare."""

    gamma_d_rad: Annotated[float, Field(lt=0, gt=-0.2)] = -0.045
    flare: FlareConfig | None = None
    rollout: RolloutConfig | None = Field(
        None, description="brake and steer to a stop after touchdown (JSBSim); without it "
        "the run ends sim.stop_after_touchdown_s after touchdown")
    start_in: Literal["glide", "flare"] = "glide"

    @model_validator(mode="after")
    def _flare_start_needs_flare(self):
        if self.start_in == "flare" and self.flare is None:
            raise ValueError("start_in: flare needs a flare section")
        return self


class RunwayConfig(_Strict):
    """The runway: threshold position, heading, elevation and glide-path intercept point;
    the glide slope is ``guidance.gamma_d_rad``."""

    threshold_lat_deg: Annotated[float, Field(ge=-89.0, le=89.0)] = 0.0
    threshold_lon_deg: Annotated[float, Field(ge=-180.0, le=180.0)] = 0.0
    heading_deg: Annotated[float, Field(ge=0.0, lt=360.0)] = 0.0
    elevation_ft: Annotated[float, Field(ge=-1000.0, le=15000.0)] = 0.0
    gpip_ft: Annotated[float, Field(ge=0.0, le=10000.0)] = 1000.0
    length_ft: Annotated[float, Field(ge=1000.0, le=20000.0)] = Field(
        10000.0, description="paved length past the threshold [ft]; a main-gear contact or "
        "rollout beyond it is a runway excursion (default: a CAT III runway, 10,000 ft)")
    width_ft: Annotated[float, Field(ge=50.0, le=400.0)] = Field(
        150.0, description="paved width [ft]; a main wheel beyond its edge is a runway "
        "excursion (default 150 ft)")


class InitialConfig(_Strict):
    """Initial state: the trim point, then departures from it (angles absolute).

    Linear model: the trim is the published one (250 ft/s, -2.5 deg); ``d_ft`` sets the
    deviation state. JSBSim: trimmed at ``vt_fps`` on ``gamma_rad`` with the cg at
    ``h_ft`` above the runway, ``x_ft`` along it (default: where the glide path is
    ``d_ft`` below, square to it: 0 on the path), then the departures are applied."""

    dvt_fps: SpeedDeparture = 0.0
    alpha_rad: Angle | None = Field(None, description="default: trim")
    theta_rad: Angle | None = Field(None, description="default: trim")
    q_rps: Rate = 0.0
    h_ft: Height = 1500.0
    d_ft: _Deviation = Field(0.0, description="deviation from the glide path [ft], + above")
    vt_fps: Airspeed | None = Field(
        250.0, description="JSBSim trim airspeed, true [ft/s] (null, with airspeed_kcas: "
        "the calibrated one instead)")
    airspeed_kcas: Annotated[float, Field(gt=0.0, le=600.0)] | None = Field(
        None, description="JSBSim trim airspeed, calibrated [kt] (instead of vt_fps: the same "
        "indicated speed at any runway elevation)")
    airspeed_kias: Annotated[float, Field(gt=0.0, le=600.0)] | None = Field(
        None, description="indicated [kt]: the calibrated airspeed (the models have no "
        "position error)")
    gamma_rad: Annotated[float, Field(gt=-0.5, lt=0.5)] = Field(
        -0.04363323129985824, description="JSBSim trim flight-path angle (default -2.5 deg)")
    x_ft: Along | None = Field(None, description="JSBSim: along the runway from the threshold")
    y_ft: Across = 0.0
    phi_rad: Angle = 0.0
    psi_rad: Heading = Field(0.0, description="heading relative to the runway's (plus the "
                             "wind-correction angle with crab_into_wind)")
    p_rps: Rate = 0.0
    r_rps: Rate = 0.0
    crab_into_wind: bool = Field(
        True, description="JSBSim: in a crosswind the start heads into it by the "
        "wind-correction angle, so that it tracks the runway (an aircraft established on "
        "the approach); false: it heads along the runway and drifts")

    @model_validator(mode="after")
    def _one_airspeed(self):
        given = [k for k in ("airspeed_kcas", "airspeed_kias") if getattr(self, k) is not None]
        if "vt_fps" in self.model_fields_set and self.vt_fps is not None:
            given.insert(0, "vt_fps")
        if len(given) > 1:
            raise ValueError(f"give the trim airspeed once: {' and '.join(given)} are given "
                             "(vt_fps: null takes a base's true airspeed away)")
        if not given and self.vt_fps is None:
            raise ValueError("a trim airspeed is needed: vt_fps, airspeed_kcas or airspeed_kias")
        return self

    @property
    def tas_fps(self) -> float:
        """The true trim airspeed asked for [ft/s] (250 where a calibrated one is given: the
        plant trims at that instead)."""
        return self.vt_fps if self.vt_fps is not None else 250.0

    @property
    def kcas(self) -> float | None:
        """The calibrated trim airspeed asked for [kt], or None (``vt_fps``, true)."""
        return self.airspeed_kcas if self.airspeed_kcas is not None else self.airspeed_kias


class SimConfig(_Strict):
    """Fixed step and duration."""

    dt_s: _Step | None = Field(
        None, description="default: 0.02 s on the linear model, 1/120 s on JSBSim; at most "
        "0.05 s on JSBSim, and duration_s / dt_s at most autoland.kernel.layout.MAX_FRAMES "
        "(500,000) frames")
    duration_s: _Duration = 100.0
    stop_after_touchdown_s: Time = Field(
        0.0, description="how long the run goes on after touchdown [s]; default 0, or with "
        "guidance.rollout until the stop")
    fdm_substeps: Annotated[int, Field(ge=1, le=20)] = Field(
        1, description="JSBSim steps per controller frame: with dt_s 1/60 and 2, a 60-Hz "
        "controller over a 120-Hz FDM")
    engine: Literal["auto", "python", "fused"] = Field(
        "auto", description="deprecated, changes nothing: the closed loop is written once "
        "(autoland.kernel) and every value flies the same numbers")


class OutputConfig(_Strict):
    """What the report draws and how a run's files are written."""

    figures: Literal["auto", "glide", "flare", "lateral"] = "auto"
    format: Literal["png", "svg", "pdf"] = Field(
        "png", description="the figures' file format: png (raster, at dpi), svg or pdf "
        "(vector)")
    dpi: Annotated[int, Field(ge=50, le=600)] = Field(
        200, description="the resolution of png figures; 200 prints a 7-in figure sharp "
        "two to an A4 page")
    timeseries: Literal["csv", "parquet"] = Field(
        "csv", description="the time history's file: timeseries.csv (9 significant digits), "
        "or timeseries.parquet (every float64 exactly, zstd: about two thirds of the CSV's "
        "size; needs pyarrow: pip install 'autoland[parquet]')")

    @field_validator("timeseries")
    @classmethod
    def _parquet_needs_pyarrow(cls, fmt: str) -> str:
        import importlib.util

        if fmt == "parquet" and importlib.util.find_spec("pyarrow") is None:
            raise ValueError("parquet needs pyarrow, which is not installed: pip install "
                             "'autoland[parquet]' (or use csv)")
        return fmt
