"""Statistics of a Monte Carlo campaign, spec by spec: pure functions of the records.

Each bound of a spec is one *side*: ``max`` (or ``abs_max``: the measured max |x|) and
``min``; a range spec has both. A side's *exceedance variable* is ``z = value - limit``
for a max and ``limit - value`` for a min: positive beyond the limit, in the
quantity's units. Per side: the sample statistics of the value, the observed number of
runs beyond the limit, and two estimates of P(z > 0) for a run of the campaign:

- peaks over threshold (the extreme-value estimate of a small probability of exceeding a
  landing limit, as automatic-landing certification asks for touchdown dispersions
  and as in the ONERA CALC autoland benchmark): a
  generalized Pareto distribution (``scipy.stats.genpareto``, location 0, maximum
  likelihood) is fitted to the exceedances ``z - u`` over a high threshold ``u`` (the
  ``TAIL_QUANTILE`` sample quantile of z), and P(z > 0) = (k / n) * GPD.sf(-u), with k
  exceedances among n runs. It needs ``MIN_RUNS`` runs and ``MIN_EXCEEDANCES``
  exceedances, else it is unavailable and says why; when the threshold is already at
  or beyond the limit (over 1 - ``TAIL_QUANTILE`` of the runs fail) it is the observed
  fraction;
- a normal fit (mean and standard deviation of z) for comparison, which is right only if
  the value is normal, and usually wrong in the tail.

A run without a value (a touchdown spec of a member that never touched down, a window
that never opened, a run that failed to fly) fails the spec and is counted in every
probability as a run beyond the limit: P = (missing + n * P(z > 0 | a value)) / runs, so
a failure never hides in the denominator. P(no touchdown) is reported on its own
(:func:`no_touchdown`).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from autoland.textfmt import bound_text

PERCENTILES = (1, 5, 50, 95, 99)
#: Quantities that count (whole numbers): no distribution is fitted to them.
COUNT_QUANTITIES = ("touchdown.bounces",)
COUNT_NOTE = "a count: no distribution is fitted to whole numbers"
TAIL_QUANTILE = 0.90
MIN_RUNS = 50
MIN_EXCEEDANCES = 10


@dataclass(frozen=True)
class TailEstimate:
    """A peaks-over-threshold estimate of P(z > 0): ``p`` (``None`` when unavailable,
    ``note`` says why), the threshold ``u`` in z units, the ``exceedances`` over it among
    ``n`` values, and the fitted GPD ``shape`` (xi) and ``scale`` (z units)."""

    p: float | None
    n: int
    exceedances: int = 0
    threshold: float | None = None
    shape: float | None = None
    scale: float | None = None
    method: str = "unavailable"
    note: str = ""

    @property
    def available(self) -> bool:
        """True when there is an estimate."""
        return self.p is not None


def pot_exceedance(z, quantile: float = TAIL_QUANTILE, min_runs: int = MIN_RUNS,
                   min_exceedances: int = MIN_EXCEEDANCES) -> TailEstimate:
    """P(z > 0) by a generalized Pareto fit to the exceedances of ``z`` over its
    ``quantile`` (see the module docstring); non-finite values are left out."""
    from scipy.stats import genpareto

    z = np.asarray(z, dtype=float)
    z = z[np.isfinite(z)]
    n = int(z.size)
    if n < min_runs:
        return TailEstimate(None, n, note=f"tail fit unavailable: {n} runs, it needs at "
                                          f"least {min_runs}")
    u = float(np.quantile(z, quantile))
    y = z[z > u] - u
    k = int(y.size)
    if k < min_exceedances:
        return TailEstimate(None, n, k, u, note=f"tail fit unavailable: {k} exceedances over "
                                                f"the {quantile:.0%} threshold, it needs at "
                                                f"least {min_exceedances}")
    if u >= 0.0:
        return TailEstimate(float(np.mean(z > 0.0)), n, k, u, method="observed",
                            note=f"the limit is below the {quantile:.0%} threshold: the "
                                 "observed fraction")
    if float(np.ptp(y)) <= 0.0:
        return TailEstimate(None, n, k, u, note="tail fit unavailable: the exceedances are "
                                                "all equal")
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        shape, _, scale = genpareto.fit(y, floc=0.0)
        sf = float(genpareto.sf(-u, shape, loc=0.0, scale=scale))
    if not (math.isfinite(shape) and math.isfinite(scale) and scale > 0 and math.isfinite(sf)):
        return TailEstimate(None, n, k, u, note="tail fit unavailable: the fit did not converge")
    p = k / n * sf
    note = (f"GPD fit to {k} exceedances of {n} runs over a threshold {-u:.4g} inside "
            "the limit")
    if shape < 0 and -u >= scale / -shape:
        note += (f"; the limit is beyond the fitted tail's end ({scale / -shape:.4g} past "
                 "the threshold)")
    return TailEstimate(p, n, k, u, float(shape), float(scale), "GPD", note)


def normal_exceedance(z) -> float | None:
    """P(z > 0) for a normal with the sample mean and standard deviation of ``z``
    (``None`` with fewer than 2 finite values)."""
    from scipy.stats import norm

    z = np.asarray(z, dtype=float)
    z = z[np.isfinite(z)]
    if z.size < 2:
        return None
    sd = float(np.std(z, ddof=1))
    if sd == 0.0:
        return float(z[0] > 0.0)
    return float(norm.sf(0.0, loc=float(np.mean(z)), scale=sd))


@dataclass(frozen=True)
class SideStats:
    """The statistics of one side of one spec over a campaign (units those of the
    quantity): ``runs`` members, ``n`` of them with a value; ``beyond`` values past the
    limit and ``failures`` runs whose spec failed (a missing value fails it too)."""

    name: str
    quantity: str
    side: str                 # "max" or "min"
    limit: float
    runs: int
    n: int
    mean: float | None
    std: float | None
    percentiles: dict[int, float] = field(default_factory=dict)
    beyond: int = 0
    failures: int = 0
    tail: TailEstimate | None = None
    p_normal: float | None = None
    absolute: bool = False    # the side of an abs_max spec: the values are |quantity|

    @property
    def missing(self) -> int:
        """Runs without a value (each a failure of the spec)."""
        return self.runs - self.n

    def _with_missing(self, p_given_value: float | None) -> float | None:
        if self.runs == 0:
            return None
        if p_given_value is None:
            return None
        return (self.missing + self.n * p_given_value) / self.runs

    @property
    def p_observed(self) -> float | None:
        """Observed fraction of runs beyond the limit, a run without a value counted as
        beyond."""
        return (self.beyond + self.missing) / self.runs if self.runs else None

    @property
    def p_tail(self) -> float | None:
        """P(beyond) for a run, from the tail fit to the values, a run without a value
        counted as beyond (None: no fit)."""
        return self._with_missing(self.tail.p if self.tail is not None else None)

    @property
    def p_normal_runs(self) -> float | None:
        """P(beyond) for a run from the normal fit, a run without a value counted as
        beyond."""
        return self._with_missing(self.p_normal)

    def to_dict(self) -> dict:
        """JSON-ready form (``statistics.json``)."""
        t = self.tail
        return {
            "name": self.name, "quantity": self.quantity, "side": self.side,
            "limit": self.limit, "runs": self.runs, "values": self.n, "missing": self.missing,
            "failures": self.failures, "beyond": self.beyond, "mean": self.mean,
            "std": self.std, "percentiles": {f"p{k}": v for k, v in self.percentiles.items()},
            "p_observed": self.p_observed, "p_tail": self.p_tail,
            "p_normal": self.p_normal_runs,
            "tail": None if t is None else {
                "method": t.method, "p_given_value": t.p, "threshold": t.threshold,
                "exceedances": t.exceedances, "shape": t.shape, "scale": t.scale,
                "note": t.note},
        }

    @property
    def bound(self) -> str:
        """The side as text, its quantity by name: ``sink_rate <= 6``, ``x >= 200``,
        ``|y| <= 27``."""
        return self.bound_with()

    def bound_with(self, le: str = "<=", ge: str = ">=") -> str:
        """:attr:`bound` with the signs ``le`` and ``ge`` (a page's ``\u2264``, ``\u2265``)."""
        sym = {"fmt": "{:g}".format, "le": le, "ge": ge}
        if self.absolute:
            return bound_text(self.quantity, abs_max=self.limit, **sym)
        lo, hi = (None, self.limit) if self.side == "max" else (self.limit, None)
        return bound_text(self.quantity, lo, hi, **sym)


def sides_of(spec) -> list[tuple[str, float]]:
    """(side, limit) of each bound of ``spec`` (a ``SpecConfig`` or ``Spec``)."""
    if spec.abs_max is not None:
        return [("max", float(spec.abs_max))]
    out = []
    if spec.min is not None:
        out.append(("min", float(spec.min)))
    if spec.max is not None:
        out.append(("max", float(spec.max)))
    return out


def side_value(value, side: str) -> float | None:
    """The value a side judges: the highest of a [lo, hi] value for a max, the lowest for
    a min; ``None`` when missing or not finite."""
    if isinstance(value, list | tuple):
        if not value:
            return None
        value = value[-1] if side == "max" else value[0]
    if not isinstance(value, int | float) or isinstance(value, bool):
        return None
    v = float(value)
    return v if math.isfinite(v) else None


def is_count(quantity: str) -> bool:
    """Whether ``quantity`` counts (bounces): whole numbers, no fitted distribution."""
    return quantity in COUNT_QUANTITIES


def side_statistics(name: str, quantity: str, side: str, limit: float, values,
                    failures: int = 0, absolute: bool = False) -> SideStats:
    """The statistics of one side over ``values`` (``None`` for a run without one; the
    magnitudes of the quantity where ``absolute``, an abs_max spec's side); a count
    (:func:`is_count`) gets no tail or normal fit, only what was observed."""
    runs = len(values)
    x = np.array([v for v in values if v is not None], dtype=float)
    n = int(x.size)
    z = x - limit if side == "max" else limit - x
    pct = {p: float(np.percentile(x, p)) for p in PERCENTILES} if n else {}
    count = is_count(quantity)
    tail = TailEstimate(None, n, note=COUNT_NOTE) if count else pot_exceedance(z)
    return SideStats(
        name, quantity, side, float(limit), runs, n,
        float(np.mean(x)) if n else None, float(np.std(x, ddof=1)) if n > 1 else None,
        pct, int(np.sum(z > 0.0)), failures, tail, None if count else normal_exceedance(z),
        absolute)


def campaign_statistics(records, specs) -> list[SideStats]:
    """The statistics of every side of every spec in ``specs`` (``SpecConfig``) over the
    ``records`` of one campaign's members."""
    out = []
    for spec in specs:
        verdicts = [next((v for v in r.get("specs") or [] if v.get("name") == spec.name), None)
                    for r in records]
        failures = sum(1 for v in verdicts if v is None or not v.get("passed"))
        for side, limit in sides_of(spec):
            values = [None if v is None else side_value(v.get("value"), side) for v in verdicts]
            out.append(side_statistics(spec.name, spec.quantity, side, limit, values, failures,
                                       spec.abs_max is not None))
    return out


@dataclass(frozen=True)
class MemberCount:
    """``count`` of a campaign's ``runs`` members."""

    runs: int
    count: int

    @property
    def fraction(self) -> float | None:
        """``count / runs``; None without runs."""
        return self.count / self.runs if self.runs else None


class NoTouchdown(MemberCount):
    """Members that never touched down."""

    @property
    def p_observed(self) -> float | None:
        """The observed fraction."""
        return self.fraction

    def to_dict(self) -> dict:
        """JSON-ready form."""
        return {"runs": self.runs, "count": self.count, "p_observed": self.p_observed}


def judges_touchdown(specs) -> bool:
    """True when one of ``specs`` bounds a touchdown value (a run must land)."""
    return any(s.quantity.startswith("touchdown.") for s in specs)


def no_touchdown(records) -> NoTouchdown:
    """How many of ``records`` (a campaign's members) have no touchdown."""
    return NoTouchdown(len(records), sum(1 for r in records if not r.get("touchdown")))


PAPER_SINK_TARGET_FPS = 2.0   # Nho & Agarwal's touchdown target: sink rate below 2 ft/s


class PaperTarget(MemberCount):
    """How many of a campaign's members touched down with a sink rate below the paper's
    target (:data:`PAPER_SINK_TARGET_FPS`); a member that never touched down does not."""

    @property
    def share(self) -> float | None:
        """The fraction of the members that meet it."""
        return self.fraction

    def to_dict(self) -> dict:
        """JSON-ready form."""
        return {"sink_rate_below_fps": PAPER_SINK_TARGET_FPS, "runs": self.runs,
                "count": self.count, "share": self.share}


def paper_target(records) -> PaperTarget:
    """The members of ``records`` whose touchdown sink rate [ft/s] is below the paper's
    2 ft/s."""
    def meets(r) -> bool:
        sink = (r.get("touchdown") or {}).get("sink_rate_fps")
        return sink is not None and sink < PAPER_SINK_TARGET_FPS
    return PaperTarget(len(records), sum(1 for r in records if meets(r)))


def statistics_data(records, specs) -> dict:
    """One campaign's statistics as plain data: runs, failures (a run without a value
    counted), P(no touchdown) when a spec judges the touchdown, and every spec side."""
    return {
        "runs": len(records),
        "passed": sum(1 for r in records if r.get("passed")),
        "no_touchdown": no_touchdown(records).to_dict() if judges_touchdown(specs) else None,
        "paper_target": paper_target(records).to_dict() if judges_touchdown(specs) else None,
        "specs": [s.to_dict() for s in campaign_statistics(records, specs)],
    }


__all__ = ["COUNT_NOTE", "COUNT_QUANTITIES", "is_count", "MIN_EXCEEDANCES", "MemberCount",
           "NoTouchdown",
           "judges_touchdown", "no_touchdown", "PAPER_SINK_TARGET_FPS", "PaperTarget",
           "paper_target",
           "statistics_data", "MIN_RUNS", "PERCENTILES", "SideStats", "TAIL_QUANTILE",
           "TailEstimate", "campaign_statistics", "normal_exceedance", "pot_exceedance",
           "side_statistics", "side_value", "sides_of"]
