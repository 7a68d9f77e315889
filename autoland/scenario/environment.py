"""The scenario's ``environment`` section: steady wind with shear, 1-cosine gusts,
turbulence (see ``autoland.environment`` for the laws)."""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field, model_validator

from autoland.scenario.common import (
    HEIGHT_MAX_FT,
    Along,
    PositiveHeight,
    PositiveTime,
    SignedWindSpeed,
    Time,
    WindSpeed,
    between,
)
from autoland.scenario.common import Strict as _Strict

_Direction = Annotated[float, Field(ge=0.0, lt=360.0)]
_TableHeight = between(0.0, HEIGHT_MAX_FT)


class WindConfig(_Strict):
    """Steady wind and its height profile (see autoland.environment for the laws)."""

    speed_kt: WindSpeed = Field(0.0, description="wind speed at reference_height_ft [kt]")
    headwind_kt: SignedWindSpeed | None = Field(
        None, description="instead of speed_kt and from_deg: the wind by its components "
        "along the runway [kt], + a headwind, - a tailwind (with crosswind_kt)")
    crosswind_kt: SignedWindSpeed | None = Field(
        None, description="... and across it [kt], + from the right")
    from_deg: Annotated[float, Field(ge=0.0, lt=360.0)] = Field(
        0.0, description="direction the wind blows from [deg; true, or from the runway "
        "heading with relative_to: runway]")
    relative_to: Literal["true", "runway"] = Field(
        "true", description="from_deg (and a shear table's directions) measured from true "
        "north or from the runway heading (0: a headwind, 90: from the right, 180: a tailwind)")
    reference_height_ft: PositiveHeight = Field(
        33.0, description="height above the runway of speed_kt [ft] (33 ft = 10 m, reports)")
    shear: Literal["none", "log", "power", "table"] = Field(
        "none", description="how the speed varies with height: none, log (roughness_ft), "
        "power (exponent), or table")
    roughness_ft: Annotated[float, Field(gt=0.0, le=10.0)] = Field(
        0.1, description="log law surface roughness length z0 [ft] (0.1 ft: open airfield)")
    exponent: Annotated[float, Field(gt=0.0, le=1.0)] = Field(
        1.0 / 7.0, description="power law exponent (1/7: open terrain)")
    table: list[Annotated[tuple[_TableHeight, WindSpeed, _Direction], Field(strict=False)]] \
        | None \
        = Field(None, description="shear: table rows [height_ft, speed_kt, from_deg], "
                "heights increasing; linear in height, held beyond the ends")

    @model_validator(mode="after")
    def _components_or_polar(self):
        parts = [k for k in ("headwind_kt", "crosswind_kt") if getattr(self, k) is not None]
        if parts:
            given = [k for k in ("speed_kt", "from_deg", "relative_to")
                     if k in self.model_fields_set]
            if given:
                raise ValueError(f"give the wind by its components (headwind_kt, "
                                 f"crosswind_kt) or by {', '.join(given)}, not both")
            if self.shear == "table":
                raise ValueError("a shear table gives its own speeds and directions: leave "
                                 "out headwind_kt and crosswind_kt")
        return self

    def polar(self) -> tuple[float, float, str]:
        """``(speed_kt, from_deg, relative_to)``: from the components when given."""
        if self.headwind_kt is None and self.crosswind_kt is None:
            return self.speed_kt, self.from_deg, self.relative_to
        head, cross = self.headwind_kt or 0.0, self.crosswind_kt or 0.0
        return (math.hypot(head, cross), math.degrees(math.atan2(cross, head)) % 360.0,
                "runway")

    @model_validator(mode="after")
    def _shear_inputs(self):
        if self.shear == "table":
            rows = self.table or []
            if len(rows) < 2 or any(b[0] <= a[0] for a, b in zip(rows, rows[1:], strict=False)):
                raise ValueError("shear: table needs a table of at least two rows "
                                 "[height_ft, speed_kt, from_deg] with increasing heights")
        elif self.table is not None:
            raise ValueError("table is only read with shear: table")
        if self.shear == "log" and self.reference_height_ft <= self.roughness_ft:
            raise ValueError("reference_height_ft must be above roughness_ft for the log law")
        return self


class GustConfig(_Strict):
    """A 1-cosine gust (JSBSim's cosine gust, local axes), started at a time, at a height
    on the way down, or at a distance from the threshold (exactly one of the three)."""

    start_s: Time | None = Field(None, description="time the gust starts [s]")
    at_height_ft: between(0.0, HEIGHT_MAX_FT) | None = Field(
        None, description="the gust starts when the wheels descend through this height above "
        "the runway [ft]")
    at_x_ft: Along | None = Field(
        None, description="the gust starts when the aircraft passes this distance from the "
        "threshold along the runway [ft] (negative: before it)")
    rise_s: PositiveTime = Field(description="rise time to the peak [s]")
    hold_s: Time = Field(0.0, description="time at the peak [s]")
    fall_s: PositiveTime | None = Field(None, description="decay time [s]; default rise_s")
    speed_kt: SignedWindSpeed = Field(0.0, description="peak horizontal speed [kt]")
    from_deg: Annotated[float, Field(ge=0.0, lt=360.0)] = Field(
        0.0, description="direction the horizontal gust blows from [deg; true, or from the "
        "runway heading with relative_to: runway]")
    relative_to: Literal["true", "runway"] = Field(
        "true", description="from_deg measured from true north or from the runway heading "
        "(0: a headwind, 90: from the right)")
    vertical_kt: SignedWindSpeed = Field(0.0, description="peak vertical speed [kt], + up (a "
                                         "downdraft is negative)")
    axis: Literal["free", "along", "across", "vertical"] = Field(
        "free", description="free: speed_kt from from_deg and vertical_kt together; along: "
        "speed_kt along the runway only (+ a headwind gust); across: across it only (+ from "
        "the right); vertical: vertical_kt only (- a downdraft). A campaign disperses the "
        "axis with choice")

    def components(self) -> tuple[float, float, str, float]:
        """``(speed_kt, from_deg, relative_to, vertical_kt)`` the gust blows, by its axis."""
        if self.axis == "free":
            return self.speed_kt, self.from_deg, self.relative_to, self.vertical_kt
        if self.axis == "vertical":
            return 0.0, 0.0, "runway", self.vertical_kt
        base = 0.0 if self.axis == "along" else 90.0
        return abs(self.speed_kt), (base + (180.0 if self.speed_kt < 0 else 0.0)) % 360.0, \
            "runway", 0.0

    @model_validator(mode="after")
    def _one_trigger(self):
        given = [k for k in ("start_s", "at_height_ft", "at_x_ft") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError("a gust starts at exactly one of start_s, at_height_ft, at_x_ft"
                             + (f" (found {', '.join(given)})" if given else ""))
        return self

    @property
    def end_s(self) -> float | None:
        """When a timed gust has died away [s] (None: started by height or distance)."""
        if self.start_s is None:
            return None
        return self.start_s + self.rise_s + self.hold_s + (self.fall_s or self.rise_s)


class TurbulenceConfig(_Strict):
    """JSBSim's MIL-F-8785C turbulence (Dryden spectrum)."""

    model: Literal["none", "dryden", "tustin"] = Field(
        "none", description="none, dryden (JSBSim milspec) or tustin (Dryden, Tustin-discretized)")
    severity: Literal["light", "moderate", "severe"] = Field(
        "light", description="MIL-F-8785C: sets the probability of exceedance above 2000 ft and "
        "the default wind at 20 ft (15, 30, 45 kt)")
    wind_at_20ft_kt: WindSpeed | None = Field(
        None, description="low-altitude intensity: wind at 20 ft [kt]; default by severity")
    seed: Annotated[int, Field(ge=0, le=2**31 - 1)] = Field(
        0, description="JSBSim's random seed: the same seed flies the same turbulence")


class EnvironmentConfig(_Strict):
    """The air: steady wind with shear, 1-cosine gusts, turbulence, the day's temperature
    (JSBSim plants)."""

    wind: WindConfig = WindConfig()
    gusts: list[GustConfig] = Field([], description="1-cosine gusts, in time order, "
                                    "not overlapping (JSBSim flies one at a time)")
    gust: GustConfig | None = Field(
        None, description="one more gust, flown with the list: the one a campaign disperses "
        "(a list item cannot be named by a dotted key)")
    turbulence: TurbulenceConfig = TurbulenceConfig()
    isa_dev_c: Annotated[float, Field(ge=-60.0, le=60.0)] = Field(
        0.0, description="the day's temperature less the 1976 Standard Atmosphere's [deg C] "
        "(+ a hot day), at every height; the runway's pressure altitude is its elevation")

    def all_gusts(self) -> list[GustConfig]:
        """The gusts flown: the list, then ``gust``."""
        return list(self.gusts) + ([self.gust] if self.gust is not None else [])

    @model_validator(mode="after")
    def _gusts_in_order(self):
        timed = [g for g in self.all_gusts() if g.start_s is not None]
        for a, b in zip(timed, timed[1:], strict=False):
            if b.start_s < a.end_s:
                raise ValueError(f"gusts overlap: one starts at {b.start_s:g} s before the "
                                 f"one before it ends at {a.end_s:g} s")
        return self

    @property
    def still(self) -> bool:
        """True for still air."""
        return self == EnvironmentConfig()
