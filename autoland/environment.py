"""The air the aircraft flies through: steady wind with a height profile (shear),
1-cosine gusts and turbulence, as plain numbers a plant applies.

Conventions: wind directions are *from* (meteorological), in degrees true; speeds in
knots in the scenario and ft/s here; heights above the runway in ft. The wind vector is
in local north-east-down axes (what JSBSim's ``atmosphere/wind-*-fps`` take): a wind from
the north (``from_deg`` 0) blows toward the south, ``north_fps < 0``.

Shear laws (speed at height h from the speed at the reference height h_ref):

* ``log``: u(h) = u_ref ln(h / z0) / ln(h_ref / z0) (neutral atmospheric boundary layer;
  z0 the surface roughness length, ~0.1 ft (3 cm) for open, flat terrain such as an
  airfield; ESDU 72026 / MIL-F-8785C 3.7.2.3 use the same law);
* ``power``: u(h) = u_ref (h / h_ref)^n (n = 1/7 for open terrain);
* ``table``: speed and direction interpolated linearly in height from a user table;
* ``none``: the same wind at every height.

Below ``MIN_HEIGHT_FT`` the laws are held at their value there (the log law goes to
-inf at z0), so a wheel on the runway still sees a defined wind.

Gusts and turbulence are JSBSim's own models (its 1-cosine gust and its MIL-F-8785C
Dryden turbulence, ``milspec`` and ``tustin``); this module only turns the scenario's
description into their settings.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

KT_TO_FPS = 6076.11549 / 3600.0
MIN_HEIGHT_FT = 3.0

# MIL-F-8785C 3.7.2.3 (low altitude): wind speed at 20 ft for light, moderate and severe
# turbulence, and the probability of exceedance index JSBSim's table uses above 2000 ft
# (its rows: 1: 2e-1, 2: 1e-1, 3: 1e-2 (light), 4: 1e-3 (moderate), 5: 1e-4, 6: 1e-5
# (severe), 7: 1e-6).
SEVERITY = {"light": (15.0, 3), "moderate": (30.0, 4), "severe": (45.0, 6)}
TURBULENCE_MODELS = {"none": 0, "dryden": 3, "tustin": 4}


@dataclass(frozen=True, slots=True)
class WindProfile:
    """Steady wind: ``speed_fps`` from ``from_deg`` (true) at ``reference_height_ft``,
    varied with height by ``shear`` (see the module docstring). ``table`` rows are
    (height_ft, speed_fps, from_deg), heights increasing."""

    speed_fps: float = 0.0
    from_deg: float = 0.0
    reference_height_ft: float = 33.0
    shear: str = "none"
    roughness_ft: float = 0.1
    exponent: float = 1.0 / 7.0
    table: tuple[tuple[float, float, float], ...] = ()

    def __post_init__(self) -> None:
        if self.shear not in ("none", "log", "power", "table"):
            raise ValueError(f"unknown shear law {self.shear!r}")
        if self.shear == "table":
            heights = [row[0] for row in self.table]
            if len(heights) < 2 or any(b <= a for a, b in zip(heights, heights[1:], strict=False)):
                raise ValueError("a shear table needs at least two rows with increasing heights")
        if self.shear == "log" and self.reference_height_ft <= self.roughness_ft:
            raise ValueError("the reference height must be above the roughness length")

    @property
    def calm(self) -> bool:
        """True when there is no wind at any height."""
        if self.shear == "table":
            return all(row[1] == 0.0 for row in self.table)
        return self.speed_fps == 0.0

    @property
    def varies_with_height(self) -> bool:
        """True when the wind must be updated as the aircraft climbs or descends."""
        return not self.calm and self.shear != "none"

    def speed_dir_at(self, h_ft: float) -> tuple[float, float]:
        """Wind speed (ft/s) and from-direction (deg true) at height ``h_ft`` above the runway."""
        h = max(h_ft, MIN_HEIGHT_FT)
        if self.shear == "none":
            return self.speed_fps, self.from_deg
        if self.shear == "log":
            z0, href = self.roughness_ft, self.reference_height_ft
            return self.speed_fps * math.log(max(h, 2.0 * z0) / z0) / math.log(href / z0), \
                self.from_deg
        if self.shear == "power":
            return self.speed_fps * (h / self.reference_height_ft) ** self.exponent, self.from_deg
        return _interpolate(self.table, h)

    def ned_fps(self, h_ft: float) -> tuple[float, float, float]:
        """Wind velocity (north, east, down; ft/s) at height ``h_ft``: where the air moves."""
        speed, from_deg = self.speed_dir_at(h_ft)
        return wind_ned_fps(speed, from_deg)


def wind_ned_fps(speed_fps: float, from_deg: float) -> tuple[float, float, float]:
    """The north-east-down velocity (ft/s) of a horizontal wind of ``speed_fps`` blowing
    from ``from_deg`` (true)."""
    a = math.radians(from_deg)
    return -speed_fps * math.cos(a), -speed_fps * math.sin(a), 0.0


def head_cross_fps(speed_fps: float, from_deg: float, runway_heading_deg: float
                   ) -> tuple[float, float]:
    """Headwind (+ against the landing direction) and crosswind (+ from the right) components
    (ft/s) of a wind of ``speed_fps`` from ``from_deg`` on a runway heading
    ``runway_heading_deg`` (true)."""
    rel = math.radians(from_deg - runway_heading_deg)
    return speed_fps * math.cos(rel), speed_fps * math.sin(rel)


def _interpolate(table, h_ft: float) -> tuple[float, float]:
    heights = [row[0] for row in table]
    if h_ft <= heights[0]:
        return table[0][1], table[0][2]
    if h_ft >= heights[-1]:
        return table[-1][1], table[-1][2]
    i = bisect.bisect_right(heights, h_ft)
    (h0, s0, d0), (h1, s1, d1) = table[i - 1], table[i]
    f = (h_ft - h0) / (h1 - h0)
    turn = (d1 - d0 + 180.0) % 360.0 - 180.0      # the short way round
    return s0 + f * (s1 - s0), (d0 + f * turn) % 360.0


@dataclass(frozen=True, slots=True)
class CosineGust:
    """A 1-cosine gust: starts at ``start_s`` (or, with ``at_height_ft``, when the wheels
    descend through that height above the runway; with ``at_x_ft``, when the aircraft passes
    that distance from the threshold), rises over ``rise_s``, holds for ``hold_s``, decays
    over ``fall_s``; peak ``horizontal_fps`` from ``from_deg`` (true) and ``vertical_fps``
    (+ up). JSBSim's cosine gust in local axes flies it."""

    start_s: float | None
    rise_s: float
    hold_s: float = 0.0
    fall_s: float = 0.0
    horizontal_fps: float = 0.0
    from_deg: float = 0.0
    vertical_fps: float = 0.0
    at_height_ft: float | None = None
    at_x_ft: float | None = None

    def __post_init__(self) -> None:
        given = [v for v in (self.start_s, self.at_height_ft, self.at_x_ft) if v is not None]
        if len(given) != 1:
            raise ValueError("a gust starts at one of start_s, at_height_ft, at_x_ft")

    @property
    def magnitude_fps(self) -> float:
        """Peak gust speed (ft/s)."""
        return math.hypot(self.horizontal_fps, self.vertical_fps)

    def direction_ned(self) -> tuple[float, float, float]:
        """Unit vector (north, east, down) the gust air moves along."""
        m = self.magnitude_fps
        if m == 0.0:
            return 1.0, 0.0, 0.0
        n, e, _ = wind_ned_fps(self.horizontal_fps, self.from_deg)
        return n / m, e / m, -self.vertical_fps / m

    def speed_fps(self, t_s: float) -> float:
        """The gust's speed (ft/s) at time ``t_s``: the reference shape JSBSim's gust follows."""
        t = t_s - (self.start_s or 0.0)
        m = self.magnitude_fps
        if t < 0.0:
            return 0.0
        if t < self.rise_s:
            return 0.5 * m * (1.0 - math.cos(math.pi * t / self.rise_s))
        t -= self.rise_s
        if t < self.hold_s:
            return m
        t -= self.hold_s
        if t < self.fall_s:
            return 0.5 * m * (1.0 + math.cos(math.pi * t / self.fall_s))
        return 0.0


@dataclass(frozen=True, slots=True)
class Turbulence:
    """JSBSim's MIL-F-8785C turbulence: ``model`` dryden (JSBSim ``milspec``) or tustin,
    ``wind_at_20ft_fps`` (low-altitude intensity), ``severity_index`` (1-7, probability of
    exceedance above 2000 ft), ``seed`` of JSBSim's random generator."""

    model: str = "none"
    wind_at_20ft_fps: float = 0.0
    severity_index: int = 0
    seed: int = 0

    @property
    def active(self) -> bool:
        """True when JSBSim's turbulence is switched on."""
        return self.model != "none"

    @property
    def type_code(self) -> int:
        """JSBSim's ``atmosphere/turb-type``."""
        return TURBULENCE_MODELS[self.model]


@dataclass(frozen=True, slots=True)
class Environment:
    """Everything a plant applies to the air: wind profile, gusts, turbulence, and the
    day's temperature less the standard day's, ``isa_dev_k`` (K)."""

    wind: WindProfile = WindProfile()
    gusts: tuple[CosineGust, ...] = ()
    turbulence: Turbulence = Turbulence()
    isa_dev_k: float = 0.0

    @property
    def still(self) -> bool:
        """True for still air (the paper's case)."""
        return self.wind.calm and not self.gusts and not self.turbulence.active


STILL_AIR = Environment()
