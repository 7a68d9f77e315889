"""The files a batch writes beside its run folders, from the records alone:
``summary.csv``, ``statistics.json``, the campaigns' figures, ``index.html`` and, if
asked, JUnit XML."""

from __future__ import annotations

import math
from pathlib import Path

from autoland.batch.figures import distribution_figure, footprint_figure, scatter_figure
from autoland.batch.html import dispersion_text, fmt_prob, run_rows, stats_rows, write_batch_html
from autoland.batch.junit import write_junit
from autoland.batch.plan import Plan, Source
from autoland.batch.runner import BatchResult
from autoland.batch.stats import (
    campaign_statistics,
    is_count,
    judges_touchdown,
    no_touchdown,
    paper_target,
    side_value,
    sides_of,
    statistics_data,
)
from autoland.batch.table import write_summary_csv
from autoland.fsutil import write_json
from autoland.scenario.keys import value_at as scenario_value
from autoland.textfmt import unit_of

TOUCHDOWN_FIGURES = ("sink_rate_fps", "pitch_deg", "airspeed_fps", "x_ft", "y_ft", "bank_deg",
                     "bounces")


def _limits(specs, quantity: str) -> list[tuple[str, float]]:
    out = []
    for s in specs:
        if s.quantity == quantity:
            out += sides_of(s)
    return out


def _zone(specs, quantity: str) -> tuple[float | None, float | None]:
    for s in specs:
        if s.quantity == quantity:
            if s.abs_max is not None:
                return -float(s.abs_max), float(s.abs_max)
            return s.min, s.max
    return None, None


def _varies(values) -> bool:
    x = [v for v in values if isinstance(v, int | float) and math.isfinite(v)]
    return bool(x) and max(x) > min(x)


def _verdict(record: dict, name: str) -> dict | None:
    return next((v for v in record.get("specs") or [] if v.get("name") == name), None)


def spec_series(spec, records) -> list[tuple[str, list, list[bool]]]:
    """What a spec's scatter plots: ``(name, values, failed)`` for each side of a range
    over a time history (its lowest and highest sample apart), else one series; a run
    without a verdict or a value has ``None`` and counts as failed."""
    verdicts = [_verdict(r, spec.name) for r in records]
    failed = [v is None or not v.get("passed") for v in verdicts]
    sides = sides_of(spec)
    ranges = any(isinstance((v or {}).get("value"), list) for v in verdicts)
    if len(sides) == 2 and ranges:
        return [(f"({'lowest' if side == 'min' else 'highest'})",
                 [None if v is None else side_value(v.get("value"), side) for v in verdicts],
                 failed) for side, _ in sides]
    side = sides[0][0] if sides else "max"
    return [("", [None if v is None else side_value(v.get("value"), side) for v in verdicts],
             failed)]


def _scatter_figures(out: Path, src: Source, records) -> list[dict]:
    keys = list(src.campaign.config.dispersions)
    if not keys or not records:
        return []
    variables = {k: [(r.get("values") or {}).get(k) for r in records] for k in keys}
    figs = []
    for k, spec in enumerate(src.nominal.specs):
        series = spec_series(spec, records)
        if not any(v is not None for _, values, _ in series for v in values):
            continue
        n_fail = sum(series[0][2])
        unit = unit_of(spec.quantity)
        name = f"mc-{src.source_id}-scatter-{k:02d}.png"
        title = (f"{spec.name}: {spec.quantity}{f' [{unit}]' if unit else ''} against each "
                 f"dispersed value; {n_fail} of {len(records)} runs failed it")
        scatter_figure(title, f"{spec.quantity} [{unit}]" if unit else spec.quantity,
                       variables, series, sides_of(spec), out / name)
        figs.append({"href": name, "caption": f"{spec.name}: its value in each run against "
                     "each dispersed value, the runs that failed it in red (a red x at the "
                     "foot: no value), its limits dashed"})
    return figs


def campaign_figures(out: Path, src: Source, records) -> list[dict]:
    """Draw the campaign's figures into ``out`` and return them as {href, caption}:
    each touchdown quantity that varies or has a spec (histogram, CDF, limits), the
    footprint over the runway, and each spec against the dispersed values."""
    specs = src.nominal.specs
    figs = []
    td = [r.get("touchdown") or {} for r in records]
    for key in TOUCHDOWN_FIGURES:
        values = [t.get(key) for t in td]
        limits = _limits(specs, f"touchdown.{key}")
        if not (limits or _varies(values)):
            continue
        name = f"mc-{src.source_id}-touchdown-{key}.png"
        unit = unit_of(key) if key != "bounces" else "count"
        label = f"touchdown {key.rsplit('_', 1)[0].replace('_', ' ')} [{unit}]"
        n = sum(v is not None for v in values)
        counts = is_count(f"touchdown.{key}")
        distribution_figure(values, limits, label, out / name, counts=counts,
                            title=f"{label}: {n} of {len(records)} runs touched down")
        figs.append({"href": name, "caption": f"Distribution of the {label} over the "
                     "members" + (" (a count: no distribution fitted)" if counts else "")
                     + ", limits dashed"})
    x = [t.get("x_ft") for t in td]
    y = [t.get("y_ft") for t in td]
    if any(v is not None for v in x):
        name = f"mc-{src.source_id}-footprint.png"
        xz, yz = _zone(specs, "touchdown.x_ft"), _zone(specs, "touchdown.y_ft")
        runway = (src.nominal.runway.length_ft, src.nominal.runway.width_ft) \
            if src.nominal.plant.kind == "jsbsim" else None
        footprint_figure(x, y, xz, yz, out / name, passed=[r.get("passed") for r in records],
                         runway=runway)
        zone = "the touchdown zone of its specs dashed" if any(v is not None for v in (*xz, *yz)) \
            else "no spec on touchdown.x_ft or y_ft, so no touchdown zone"
        figs.append({"href": name, "caption": "Touchdown footprint over the runway, x along "
                     f"and y across [ft]: the runs that failed a spec in red, {zone}"})
    return figs + _scatter_figures(out, src, records)


def _campaign(out: Path, src: Source, recs: list[dict], figures: bool) -> tuple[dict, dict]:
    mc = src.campaign.config
    figs = campaign_figures(out, src, recs) if figures and recs else []
    landing = judges_touchdown(src.nominal.specs) and recs
    nt = no_touchdown(recs) if landing else None
    stats = {"id": src.source_id, "path": src.path, "name": src.nominal.name,
             "planned": mc.runs, "seed": mc.seed, "finished": len(recs),
             **statistics_data(recs, src.nominal.specs)}
    rows, notes = stats_rows(campaign_statistics(recs, src.nominal.specs)) if recs else ([], [])
    page = {
        "id": src.source_id, "path": src.path, "name": src.nominal.name, "runs": mc.runs,
        "seed": mc.seed, "finished": len(recs),
        "dispersions": [(k, dispersion_text(d, scenario_value(src.nominal, k)))
                        for k, d in mc.dispersions.items()],
        "keys": list(mc.dispersions), "members": run_rows(recs, out, list(mc.dispersions)),
        "stats": rows, "notes": notes, "figures": figs,
        "no_touchdown": None if nt is None else {
            "count": nt.count, "runs": nt.runs, "p": fmt_prob(nt.p_observed)},
        "paper_target": None if nt is None else paper_target(recs),
        "note": "" if len(recs) == mc.runs else "the statistics are of the finished members "
                                                 "only",
    }
    return page, stats


def write_outputs(out: Path, plan: Plan, result: BatchResult, junit: Path | None = None,
                  figures: bool = True) -> list[Path]:
    """Write ``summary.csv``, ``statistics.json`` (per campaign: its runs, P(no
    touchdown) and every spec side's statistics, the runs without a value counted as
    failures), the campaigns' figures (unless ``figures`` is False), ``index.html`` and
    the JUnit XML (when ``junit`` is a path); return the paths."""
    out = Path(out)
    paths = [write_summary_csv(out / "summary.csv", result.records)]
    by_file: dict[str, list[dict]] = {}
    for r in result.records:
        by_file.setdefault(r["scenario_file"], []).append(r)
    campaigns, stats = [], []
    for src in plan.sources:
        if src.campaign is None:
            continue
        page, data = _campaign(out, src, by_file.get(src.path, []), figures)
        paths += [out / f["href"] for f in page["figures"]]
        campaigns.append(page)
        stats.append(data)
    paths.append(write_json(out / "statistics.json", {"campaigns": stats}))
    title = plan.sources[0].nominal.name if len(plan.sources) == 1 else \
        f"{len(plan.sources)} scenario files"
    in_campaign = {s.path for s in plan.sources if s.campaign is not None}
    plain = [r for r in result.records if r["scenario_file"] not in in_campaign]
    paths.append(write_batch_html(out, records=result.records, total=result.total,
                                  campaigns=campaigns, interrupted=result.interrupted,
                                  title=title, plain=plain))
    if junit is not None:
        paths.append(write_junit(junit, result.records,
                                 {s.path: s.source_id for s in plan.sources}))
    return paths


__all__ = ["campaign_figures", "spec_series", "write_outputs"]
