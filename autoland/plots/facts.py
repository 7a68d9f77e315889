"""What a run's figures know beside its time history, as plain values: the aircraft and
the paper's case (which numbers the figures carry), the spec bounds with the time spans
they hold over, the runway, whether the run flew lateral control. Built from a run by
``autoland.sim.figfacts``; the drawing never reads a scenario or a spec itself."""

from __future__ import annotations

from dataclasses import dataclass, field

from autoland.textfmt import bound_text, unit_of

#: The paper's numbering schemes: the transport's Figs. 7-16 (section IV.A, the linear
#: model; the project's transport on JSBSim flies the same case) and the F-16's
#: Figs. 17-24 (section IV.B).
NUMBERINGS = ("transport", "f16", "")


@dataclass(frozen=True, slots=True)
class Case:
    """The aircraft in words (``"F-16 on JSBSim"``), the paper's case it flies
    (``"the paper's section IV.B case"``, or ``""``) and the ``numbering`` its figures
    take (one of ``NUMBERINGS``; ``""``: no paper figure numbers)."""

    aircraft: str = ""
    case: str = ""
    numbering: str = ""

    def __post_init__(self) -> None:
        if self.numbering not in NUMBERINGS:
            raise ValueError(f"numbering {self.numbering!r}: expected one of {NUMBERINGS}")

    @property
    def words(self) -> str:
        """Aircraft and case in one phrase, for captions."""
        return f"{self.aircraft} ({self.case})" if self.case else self.aircraft


@dataclass(frozen=True, slots=True)
class Limit:
    """One spec's bound as drawn: ``lo``/``hi`` (either may be ``None``; ``abs_max`` a is
    lo -a, hi a) in the units of ``quantity`` (a time-history column or
    ``touchdown.<key>``), over ``spans`` ((t0, t1) in s; a touchdown bound has none: it
    holds at the touchdown), with the spec's ``name``, its window in words and whether
    the run ``passed`` it."""

    name: str
    quantity: str
    lo: float | None = None
    hi: float | None = None
    spans: tuple[tuple[float, float], ...] = ()
    window: str = ""
    passed: bool = True

    @property
    def bound_text(self) -> str:
        """The bound in symbols with its unit: ``|y| <= 5 ft``, ``0 <= pitch <= 15 deg``."""
        lo, hi = self.lo, self.hi
        unit = unit_of(self.quantity)
        sym = {"fmt": "{:g}".format, "le": "\u2264", "ge": "\u2265",
               "unit": "" if unit == "0-1" else unit}
        if lo is not None and hi is not None and lo == -hi:
            return bound_text(self.quantity, abs_max=hi, **sym)
        return bound_text(self.quantity, lo, hi, **sym)


@dataclass(frozen=True, slots=True)
class Travel:
    """A control surface's travel as drawn: the time-history ``column`` of its command
    (deg), the ``surface`` in words and the command's ``lo_deg``/``hi_deg`` limits (the
    plant clips the command to them)."""

    column: str
    surface: str
    lo_deg: float
    hi_deg: float

    @property
    def text(self) -> str:
        """``aileron +/-20 deg`` or ``aileron -20 to 15 deg``."""
        if self.lo_deg == -self.hi_deg:
            return f"{self.surface} \u00b1{self.hi_deg:.4g} deg"
        return f"{self.surface} {self.lo_deg:.4g} to {self.hi_deg:.4g} deg"


@dataclass(frozen=True, slots=True)
class RunwayOutline:
    """The paved runway in the runway frame (x from the threshold, y right of the
    centreline; ft), the glide path's intercept point ``gpip_ft`` past the threshold and
    its slope ``glide_slope_rad`` (negative)."""

    length_ft: float = 10000.0
    width_ft: float = 150.0
    gpip_ft: float = 1000.0
    glide_slope_rad: float = -0.045


@dataclass(frozen=True, slots=True)
class FigureFacts:
    """Everything but the time history and the events that the figures show.

    ``lateral``: the run flew lateral control (``None``: judge by the aileron and rudder
    commands); ``runway``: the runway frame (``None`` on the linear model, whose x is the
    distance flown); ``touchdown``: the touchdown state (``x_ft``, ``y_ft``, ``t_s``...);
    ``stop_speed_kt``: the rollout's end speed; ``throttle_lag_s``: the engine lag the
    throttle position follows its command through (``None``: none stated)."""

    case: Case = field(default_factory=Case)
    lateral: bool | None = None
    runway: RunwayOutline | None = None
    limits: tuple[Limit, ...] = ()
    touchdown: dict | None = None
    stop_speed_kt: float | None = None
    throttle_lag_s: float | None = None
    travel: tuple[Travel, ...] = ()


@dataclass(frozen=True, slots=True)
class Drawn:
    """One figure: its file ``name`` (without the extension), the ``figure``
    (``matplotlib.figure.Figure``) and its ``caption`` (also the page's alt text)."""

    name: str
    figure: object
    caption: str


__all__ = ["Case", "Drawn", "FigureFacts", "Limit", "NUMBERINGS", "RunwayOutline", "Travel",
           "unit_of"]
