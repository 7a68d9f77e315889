"""``OUT/index.html``: the batch report, self-contained (inline CSS, no script, nothing
fetched; figures by relative links), rendered from ``templates/batch.html.j2`` with
autoescaping, so every string from a scenario or a result reaches the page as text.

Top to bottom: the verdict and counts; per Monte Carlo campaign its dispersions, the
statistics of each spec side (``stats``) and its figures; the run table, each run's id
linked to its own report when it has one.
"""

from __future__ import annotations

import datetime as dt
import math
from importlib import metadata
from pathlib import Path

import jinja2

from autoland.batch.junit import death_text, failure_text
from autoland.batch.stats import PERCENTILES, SideStats
from autoland.fsutil import atomic_write
from autoland.report.html import TEMPLATE_DIR, fmt_num, unit_of

TEMPLATE = "batch.html.j2"


def fmt_prob(p: float | None) -> str:
    """A probability: 2 significant digits, 0 as 0, ``None`` as a dash."""
    if p is None:
        return "\u2013"
    if p == 0.0:
        return "0"
    return f"{p:.2g}" if p < 0.01 else f"{p:.3f}"


def dispersion_text(d, nominal=None) -> str:
    """A ``Dispersion`` as text: ``normal(mean 30, std 1)``...; a mean left to the
    scenario shows ``nominal``, the key's value there."""
    kind = d.kind
    spec = getattr(d, kind)
    if kind == "choice":
        return "choice of " + ", ".join(str(v) for v in spec)
    parts = []
    for k in ("mean", "std", "low", "high"):
        if hasattr(spec, k):
            v = getattr(spec, k)
            text = fmt_num(v) if v is not None else f"{fmt_num(nominal)} (nominal)"
            parts.append(f"{k} {text}")
    return f"{kind.replace('_', ' ')}({', '.join(parts)})"


def _tail_basis(tail) -> str:
    """What a tail estimate rests on, for its cell: the exceedances of the runs and the
    threshold, in the quantity's units inside the bound; empty without an estimate."""
    if tail is None or tail.p is None:
        return ""
    if tail.method == "observed":
        return f"observed, {tail.n} runs"
    return f"{tail.exceedances} of {tail.n} runs over {fmt_num(-tail.threshold)} inside"


def stats_rows(stats: list[SideStats]) -> tuple[list[dict], list[str]]:
    """The statistics table, one row a spec side, as strings, and its notes: each
    distinct reason a tail fit is not given, once (a row refers to it by ``note``, its
    number from 1)."""
    rows, notes = [], []
    for s in stats:
        tail = s.tail
        text = tail.note if tail is not None and tail.p is None else ""
        if text and text not in notes:
            notes.append(text)
        rows.append({
            "name": s.name, "quantity": s.quantity, "unit": unit_of(s.quantity),
            "bound": s.bound_with("\u2264", "\u2265"),
            "runs": s.runs, "n": s.n, "mean": fmt_num(s.mean),
            "std": fmt_num(s.std),
            "percentiles": [fmt_num(s.percentiles.get(p)) for p in PERCENTILES],
            "beyond": s.beyond, "missing": s.missing, "failures": s.failures,
            "p_observed": fmt_prob(s.p_observed), "p_tail": fmt_prob(s.p_tail),
            "tail_note": tail.note if tail else "",
            "tail_basis": _tail_basis(tail),
            "note": notes.index(text) + 1 if text else None,
            "p_normal": fmt_prob(s.p_normal_runs),
            "bad": s.beyond > 0 or s.missing > 0,
        })
    return rows, notes


def _sort_key(v) -> str:
    """A cell's value for sorting (a number as is, else the text)."""
    if isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v):
        return repr(float(v))
    return "" if v is None else str(v)


def run_rows(records, out: Path, keys: list[str] | None = None) -> list[dict]:
    """The run table: id (and its report's link when there is one), member and seeds,
    each dispersed value of ``keys`` (text and sort key), verdict, why it failed (and the
    worker deaths it was in flight for, also when it passed when flown again)."""
    rows = []
    for r in records:
        link = f"{r['run_id']}/index.html"
        values = r.get("values") or {}
        why = "" if r["passed"] else failure_text(r)
        note = death_text(r)
        if note:
            why = f"{why} ({note})" if why else note[0].upper() + note[1:]
        rows.append({
            "id": r["run_id"], "href": link if (Path(out) / link).is_file() else None,
            "scenario": r.get("scenario") or "", "file": r.get("scenario_file") or "",
            "member": "" if r.get("member") is None else r["member"],
            "member_seed": "" if r.get("member_seed") is None else r["member_seed"],
            "values": [{"text": fmt_num(values.get(k)), "sort": _sort_key(values.get(k))}
                       for k in keys or []],
            "status": r.get("status", ""), "passed": bool(r["passed"]),
            "why": why,
        })
    return rows


def _utc_now() -> str:
    return dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC")


def render_batch_html(context: dict) -> str:
    """The page for ``context`` (see ``write_batch_html``)."""
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATE_DIR), autoescape=True,
                             undefined=jinja2.StrictUndefined, trim_blocks=True,
                             lstrip_blocks=True, keep_trailing_newline=True)
    return env.get_template(TEMPLATE).render(**context)


def write_batch_html(out: Path, *, records, total: int, campaigns: list[dict],
                     interrupted: bool, title: str, plain=None) -> Path:
    """Write ``out/index.html`` for ``records`` (of ``total`` planned runs) and the
    ``campaigns`` (dicts with ``id``, ``path``, ``name``, ``runs``, ``seed``,
    ``dispersions`` [(key, text)], ``keys`` and ``members`` (its run table), ``stats``
    rows and ``notes``, ``figures`` [{href, caption}], ``note``), the runs of ``plain``
    (default all) in a table of their own; atomically."""
    try:
        version = metadata.version("autoland")
    except metadata.PackageNotFoundError:
        version = "unknown"
    n_pass = sum(bool(r["passed"]) for r in records)
    n_run_failed = sum(r.get("status") != "ok" for r in records)
    context = {
        "title": title, "version": version, "generated": _utc_now(),
        "total": total, "finished": len(records), "passed": n_pass,
        "failed_specs": len(records) - n_pass - n_run_failed, "failed_runs": n_run_failed,
        "interrupted": interrupted,
        "verdict": "INCOMPLETE" if interrupted or len(records) < total else
                   ("PASSED" if n_pass == len(records) else "FAILED"),
        "campaigns": campaigns, "runs": run_rows(records if plain is None else plain, out),
        "percentiles": list(PERCENTILES),
    }
    text = render_batch_html(context)
    return atomic_write(Path(out) / "index.html", lambda p: p.write_text(text, encoding="utf-8"))


__all__ = ["dispersion_text", "fmt_prob", "render_batch_html", "run_rows", "stats_rows",
           "write_batch_html"]
