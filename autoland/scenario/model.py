"""The scenario schema: typed, frozen, with the paper's values as defaults.

Every section forbids unknown keys; numbers must be finite. ``Scenario`` dumps back to
plain data (``model_dump``) so that every run records exactly what it flew. The sections
live in their own modules (:mod:`.autopilot`, :mod:`.flight`, :mod:`.environment`,
:mod:`.campaign`); they are named here too.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, ValidationError, ValidationInfo, field_validator, model_validator
from pydantic_core import InitErrorDetails, PydanticCustomError

from autoland.kernel.layout import MAX_FRAMES
from autoland.scenario.autopilot import (  # noqa: F401  (the schema's names, in one place)
    AutopilotConfig,
    FlarePhaseConfig,
    FLCConfig,
    LateralConfig,
    PhaseConfig,
    PIDConfig,
    PIDFlareConfig,
    PIDLateralConfig,
    PIDPhaseConfig,
    PIDSection,
)
from autoland.scenario.campaign import (  # noqa: F401
    DISTRIBUTIONS,
    Dispersion,
    MonteCarloConfig,
    NormalDispersion,
    TruncatedNormalDispersion,
    UniformDispersion,
)
from autoland.scenario.common import Bounded, NonNegative, Time
from autoland.scenario.common import Strict as _Strict
from autoland.scenario.environment import (  # noqa: F401
    EnvironmentConfig,
    GustConfig,
    TurbulenceConfig,
    WindConfig,
)
from autoland.scenario.flight import (  # noqa: F401
    DEFAULT_DT_S,
    JSBSIM_DT_MAX_S,
    FlareConfig,
    GuidanceConfig,
    InitialConfig,
    OutputConfig,
    RolloutConfig,
    RunwayConfig,
    SimConfig,
)
from autoland.scenario.keys import dispersion_key_problem
from autoland.scenario.plant import JSBSimPlantConfig, LinearPlantConfig
from autoland.scenario.quantities import spec_problem, window_problem
from autoland.spec_defaults import CLASSES, default_specs, with_defaults


class SpecConfig(_Strict):
    """A landing spec (see ``autoland.specs``): a bound on a time-history column over a
    window, on a touchdown value, or on an event's time."""

    name: str
    quantity: str = Field(description="a time-history column (d_ft...), touchdown.<key> or "
                          "event.<name>")
    min: Bounded | None = None
    max: Bounded | None = None
    abs_max: NonNegative | None = None
    during: list[str] | None = Field(
        None, description="only the samples in these phases (capture, track, flare, "
        "touchdown, rollout)")
    after: str | None = Field(
        None, description="only the samples after an event, optionally offset: 'capture + "
        "10 s' (the event missing: no samples, and the spec fails)")
    before: str | None = Field(
        None, description="only the samples up to an event, optionally offset: 'flare' (the "
        "event missing: no end)")
    after_s: Time | None = Field(None, description="only the samples after this time [s]")
    before_s: Time | None = Field(None, description="only the samples up to this time [s]")
    override: bool = Field(
        False, description="true: this spec replaces the class default of its name even "
        "though it loosens it (the report lists it)")
    replaces: dict | None = Field(
        None, description="set by autoland: the class default this spec replaces")

    @model_validator(mode="after")
    def _valid(self):
        problem = spec_problem(self.quantity, self.min, self.max, self.abs_max) or \
            window_problem(self.quantity, self.during, self.after, self.before, self.after_s,
                           self.before_s)
        if problem:
            raise ValueError(problem)
        return self

    def window(self) -> tuple:
        """The window's terms, for comparing two specs' windows."""
        return (tuple(self.during or ()), self.after, self.before, self.after_s,
                self.before_s)


class Scenario(_Strict):
    """A flight: plant, initial condition, guidance, autopilot, duration and specs."""

    name: Annotated[str, Field(min_length=1)]
    description: str = ""
    plant: Annotated[LinearPlantConfig | JSBSimPlantConfig, Field(discriminator="kind")]
    runway: RunwayConfig = RunwayConfig()
    initial: InitialConfig = InitialConfig()
    guidance: GuidanceConfig = GuidanceConfig()
    autopilot: AutopilotConfig
    environment: EnvironmentConfig = EnvironmentConfig()
    sim: SimConfig = SimConfig()
    spec_defaults: Literal[CLASSES] = Field(
        "none", description="landing specs of an aircraft class added to specs: transport "
        "(sink rate <= 6 ft/s, pitch 0-12.3 deg, elevator rate <= 40 deg/s) or fighter (sink "
        "rate <= 10 ft/s, pitch 0-16.2 deg, elevator rate <= 60 deg/s); both: touchdown "
        "200 ft to min(2700 ft, L/2 - 300 ft) past the threshold, |y| <= 27 ft at touchdown "
        "and on the rollout, |bank| <= 5 deg, no bounce, stopped on the runway, throttle "
        "inside 0-1. A spec in specs with the same name replaces the default; one that "
        "loosens it must say override: true (see autoland.spec_defaults for the sources)")
    specs: list[SpecConfig] = Field(
        [], validate_default=True,
        description="landing specs; with spec_defaults, the class defaults whose names are "
        "not here are appended")
    output: OutputConfig = OutputConfig()
    monte_carlo: MonteCarloConfig | None = Field(
        None, description="dispersions flown by autoland batch; autoland run ignores them")

    @field_validator("name", "description", mode="before")
    @classmethod
    def _text_as_written(cls, text):
        if isinstance(text, int | float) and not isinstance(text, bool):
            return str(text)          # `name: 737`: YAML reads the text as a number
        return text

    @field_validator("specs")
    @classmethod
    def _add_class_defaults(cls, specs: list[SpecConfig], info: ValidationInfo):
        runway = info.data.get("runway")
        length = runway.length_ft if runway is not None else RunwayConfig().length_ft
        defaults = [SpecConfig(**d) for d in default_specs(info.data.get("spec_defaults",
                                                                          "none"), length)]
        return with_defaults(specs, defaults)

    @model_validator(mode="after")
    def _keys_fit_the_plant(self):
        jsbsim_only = {"vt_fps", "gamma_rad", "x_ft", "y_ft", "phi_rad", "psi_rad", "p_rps",
                       "r_rps", "airspeed_kcas", "airspeed_kias", "crab_into_wind"}
        given = self.initial.model_fields_set
        if self.plant.kind == "linear":
            wrong = sorted(given & jsbsim_only)
            if wrong or "runway" in self.model_fields_set:
                loc = ("initial", wrong[0]) if wrong else ("runway",)
                raise _error_at(loc, None, "needs plant.kind: jsbsim (the linear model has no "
                                "position, airspeed trim or lateral state)")
            if self.autopilot.kcas_cmd is not None:
                key = "speed_kcas" if self.autopilot.speed_kcas is not None else "speed_kias"
                raise _error_at(("autopilot", key), self.autopilot.kcas_cmd,
                                "needs plant.kind: jsbsim (the linear model has no "
                                "atmosphere: command vt_cmd_fps)")
            if self.autopilot.lateral is not None:
                raise _error_at(("autopilot", "lateral"), None, "needs plant.kind: jsbsim (the "
                                "linear model is longitudinal only)")
            if self.guidance.rollout is not None:
                raise _error_at(("guidance", "rollout"), None, "needs plant.kind: jsbsim (the "
                                "linear model has no gear)")
            if self.sim.fdm_substeps != 1:
                raise _error_at(("sim", "fdm_substeps"), self.sim.fdm_substeps,
                                "needs plant.kind: jsbsim")
            if not self.environment.still:
                still = EnvironmentConfig()
                key = next(k for k in EnvironmentConfig.model_fields
                           if getattr(self.environment, k) != getattr(still, k))
                raise _error_at(("environment", key), None, "needs plant.kind: jsbsim (the "
                                "paper's linear model flies in still air on a standard day)")
        elif "d_ft" in given and self.initial.x_ft is not None:
            raise ValueError("initial.d_ft or initial.x_ft: on JSBSim the start is either d_ft "
                             "off the glide path at h_ft, or at x_ft (d then follows)")
        if self.plant.kind == "jsbsim" and self.sim.dt_s is not None \
                and self.sim.dt_s > JSBSIM_DT_MAX_S:
            raise _error_at(("sim", "dt_s"), self.sim.dt_s,
                            f"must be at most {JSBSIM_DT_MAX_S:g} s on JSBSim; found "
                            f"{self.sim.dt_s:g}")
        return self

    @model_validator(mode="after")
    def _frames_fit(self):
        dt = self.sim.dt_s if self.sim.dt_s is not None else DEFAULT_DT_S[self.plant.kind]
        frames = int(round(self.sim.duration_s / dt)) + 1
        if frames > MAX_FRAMES:
            key = "dt_s" if self.sim.dt_s is not None else "duration_s"
            raise _error_at(("sim", key), getattr(self.sim, key),
                            f"{self.sim.duration_s:g} s at {dt:g} s a frame is {frames:,} "
                            f"frames; a run holds at most {MAX_FRAMES:,} (a longer sim.dt_s "
                            "or a shorter sim.duration_s)")
        return self

    @model_validator(mode="after")
    def _autobrake_stops_on_the_runway(self):
        ro = self.guidance.rollout
        ab = ro.autobrake if ro is not None else None
        if ab is not None and ab.stop_margin_ft is not None \
                and ab.stop_margin_ft >= self.runway.length_ft:
            raise _error_at(("guidance", "rollout", "autobrake", "stop_margin_ft"),
                            ab.stop_margin_ft, f"{ab.stop_margin_ft:g} ft is not inside the "
                            f"runway's {self.runway.length_ft:g} ft (runway.length_ft)")
        return self

    @model_validator(mode="after")
    def _flare_has_controllers(self):
        if self.guidance.flare is not None and self.autopilot.flare is None:
            raise ValueError("guidance.flare needs autopilot.flare controllers")
        return self

    @model_validator(mode="after")
    def _lift_has_spoilers(self):
        flare = self.autopilot.flare
        if flare is None or flare.lift is None:
            return self
        lift, law = ("autopilot", "flare", "lift"), self.guidance.flare
        if law is None or law.law != "sink_rate":
            raise _error_at(lift, "lift", "direct lift flies the sink-rate flare's error: it "
                            "needs guidance.flare.law: sink_rate")
        spoilers = getattr(self.plant, "spoilers", None)
        if not spoilers:
            raise _error_at(lift, "lift", "direct lift modulates the spoilers about the "
                            "trim's: it needs plant.spoilers above 0 (on JSBSim)")
        return self

    @model_validator(mode="after")
    def _dispersed_keys_exist(self):
        if self.monte_carlo is None:
            return self
        for key, d in self.monte_carlo.dispersions.items():
            problem = dispersion_key_problem(key, Scenario, real=d.kind != "choice")
            if problem:
                raise _error_at(("monte_carlo", "dispersions", key), key, problem)
        return self


def _error_at(loc: tuple, value, message: str) -> ValidationError:
    """A validation error at the dotted key ``loc`` (so that the loader names its line)."""
    error = PydanticCustomError("value_error", "{problem}", {"problem": message})
    return ValidationError.from_exception_data("Scenario", [InitErrorDetails(
        type=error, loc=loc, input=value)])
