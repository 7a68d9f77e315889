"""What a run's report page shows: the verdict table with bounds, windows and margins, the
touchdown state, the phases and their causes, the controllers' scaling factors, the
figures and data files beside it; plain strings, numbers and lists built from a
``RunResult``, for :mod:`autoland.report.html` to render."""

from __future__ import annotations

import datetime as dt
import math
from importlib import metadata
from pathlib import Path

from autoland.report.echo import echo_context
from autoland.report.listing import figure_list, file_rows
from autoland.specs import replaced_text, window_text
from autoland.textfmt import bound_text, symbol_of, unit_of

_TOUCHDOWN_LABELS = {
    "t_s": "time", "sink_rate_fps": "sink rate", "pitch_deg": "pitch attitude",
    "airspeed_fps": "airspeed", "alpha_deg": "angle of attack", "x_ft": "distance from threshold",
    "y_ft": "lateral offset", "bank_deg": "bank angle", "bounces": "bounces",
    "heading_deg": "heading from the runway's", "crab_deg": "crab (heading - track)",
    "sideslip_deg": "sideslip", "ground_speed_fps": "ground speed",
}


def fmt_num(v, digits: int = 4) -> str:
    """A number to ``digits`` significant digits, a pair as ``a .. b``, None as a dash."""
    if v is None:
        return "\u2013"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, list | tuple):
        return " \u2026 ".join(fmt_num(x, digits) for x in v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            return str(v)
        return f"{v:.{digits}g}"
    return str(v)


def _bound(spec_cfg: dict | None, limit, quantity: str) -> str:
    if spec_cfg is None:
        return f"limit {fmt_num(limit)}"
    return bound_text(quantity, spec_cfg.get("min"), spec_cfg.get("max"),
                      spec_cfg.get("abs_max"), fmt=fmt_num, le="\u2264", ge="\u2265")


def _window(spec_cfg: dict | None, quantity: str) -> str:
    if quantity.startswith(("event.", "touchdown.")):
        return "at the event" if quantity.startswith("event.") else "at touchdown"
    if spec_cfg is None:
        return ""
    return window_text(spec_cfg, fmt_num).replace("<=", "\u2264") or "whole run"


def _measured_kind(spec_cfg: dict | None, quantity: str) -> str:
    if spec_cfg is None:
        return ""
    if spec_cfg.get("abs_max") is not None:
        return f"max |{symbol_of(quantity)}|"
    if spec_cfg.get("min") is not None and spec_cfg.get("max") is not None:
        return "range"
    return "min" if spec_cfg.get("min") is not None else "max"


def _margin(spec_cfg: dict | None, value) -> float | None:
    """Distance from the measured value to the bound (negative: outside), in its units."""
    if spec_cfg is None or value is None:
        return None
    lo, hi, am = spec_cfg.get("min"), spec_cfg.get("max"), spec_cfg.get("abs_max")
    vals = value if isinstance(value, list) else [value, value]
    if any(not isinstance(v, int | float) or not math.isfinite(v) for v in vals):
        return None
    if am is not None:
        return am - vals[-1]
    gaps = []
    if lo is not None:
        gaps.append(vals[0] - lo)
    if hi is not None:
        gaps.append(hi - vals[-1])
    return min(gaps) if gaps else None


def spec_rows(summary: dict, scenario: dict | None) -> list[dict]:
    """The verdict table: one row a spec, with its bound, window, measured value, margin."""
    cfgs = (scenario or {}).get("specs") or []
    rows = []
    for i, v in enumerate(summary.get("specs") or []):
        cfg = cfgs[i] if i < len(cfgs) and isinstance(cfgs[i], dict) else None
        if cfg is not None and (cfg.get("name"), cfg.get("quantity")) != (v.get("name"),
                                                                           v.get("quantity")):
            cfg = None
        quantity = str(v.get("quantity", ""))
        margin = _margin(cfg, v.get("value"))
        rows.append({
            "index": i + 1,
            "name": str(v.get("name", "")),
            "quantity": quantity,
            "unit": unit_of(quantity),
            "window": _window(cfg, quantity),
            "bound": _bound(cfg, v.get("limit"), quantity),
            "limit": fmt_num(v.get("limit")),
            "measured_kind": (_measured_kind(cfg, quantity) if v.get("value") is not None
                              else ""),
            "value": fmt_num(v.get("value")),
            "margin": None if margin is None else f"{margin:+.3g}",
            "margin_negative": margin is not None and margin < 0,
            "passed": bool(v.get("passed")),
            "detail": str(v.get("detail") or ""),
            "replaces": replaced_text(cfg) if cfg is not None else "",
            "override": bool(cfg.get("override")) if cfg is not None else False,
        })
    return rows


def touchdown_rows(touchdown: dict | None) -> list[dict]:
    """The touchdown state, one row a key, with a label and a unit."""
    if not touchdown:
        return []
    return [{"key": str(k), "label": _TOUCHDOWN_LABELS.get(k, str(k).replace("_", " ")),
             "value": fmt_num(v), "unit": "" if k == "bounces" else unit_of(str(k))}
            for k, v in touchdown.items()]


# The events that begin a phase.
_PHASE_EVENTS = {"capture": (), "track": ("capture",), "flare": ("flare",),
                 "touchdown": ("touchdown", "bounce"), "rollout": ("rollout",)}


def phase_rows(ts, events: list[dict]) -> tuple[list[dict], dict]:
    """The phases flown (the ``phase`` column of the time history ``ts``) with their start,
    end, duration and the cause of the event that began each; and facts on the samples."""
    if ts.empty or "phase" not in ts or "t_s" not in ts:
        return [], {}
    t = ts["t_s"].to_numpy(dtype=float)
    phase = ts["phase"].astype(str).to_numpy()
    starts = [0] + [i for i in range(1, len(phase)) if phase[i] != phase[i - 1]]
    rows = []
    for n, i in enumerate(starts):
        end_i = starts[n + 1] if n + 1 < len(starts) else len(phase) - 1
        t0, t1 = float(t[i]), float(t[end_i])
        prev = float(t[i - 1]) if i > 0 else -math.inf
        starters = _PHASE_EVENTS.get(str(phase[i]))
        tol = 1e-5  # a saved timeseries.csv keeps 9 significant digits
        cause = next((str(e.get("cause", "")) for e in events
                      if isinstance(e.get("t_s"), int | float)
                      and prev + tol < e["t_s"] <= t0 + tol
                      and (starters is None or e.get("name") in starters)),
                     "start of the run" if i == 0 else "")
        rows.append({"phase": str(phase[i]), "start": fmt_num(t0, 5), "end": fmt_num(t1, 5),
                     "duration": fmt_num(t1 - t0, 4), "cause": cause})
    step = float(t[1] - t[0]) if len(t) > 1 else None
    return rows, {"samples": len(t), "t_end": float(t[-1]), "dt": step}


def controller_rows(scenario: dict | None) -> list[dict]:
    """Every FLC of the scenario (a mapping with ``su`` and ``s1_e``) by dotted name."""
    out: list[dict] = []

    def walk(node, path):
        if isinstance(node, dict):
            if "su" in node and "s1_e" in node:
                out.append({"name": ".".join(path),
                            **{k: fmt_num(node.get(k)) for k in
                               ("su", "s1_e", "s1_edot", "s2_e", "s2_edot", "th_e", "rearm_e",
                                "blend_s")}})
                return
            for k, v in node.items():
                walk(v, (*path, str(k)))

    walk((scenario or {}).get("autopilot"), ())
    return out


def _plant_text(plant: dict | None) -> str:
    if not plant:
        return "unknown"
    if plant.get("kind") == "linear":
        return "the paper's linear transport model (eqs. 1-12)"
    if plant.get("kind") == "jsbsim":
        stock = "stock " if plant.get("stock") else ""
        return f"JSBSim, {stock}aircraft {plant.get('aircraft')}"
    return str(plant.get("kind"))


def _utc(ts: float) -> str:
    return dt.datetime.fromtimestamp(ts, dt.UTC).strftime("%Y-%m-%d %H:%M UTC")


def member_context(member: dict | None, scenario: dict | None) -> dict | None:
    """A Monte Carlo member's identity for its page: its index, the campaign's seed and
    its own, and the values drawn for it, each with the key's unit (``None``: not a
    member)."""
    if not member or member.get("member") is None:
        return None
    values = member.get("values") or {}
    name = str((scenario or {}).get("name") or "")
    return {"index": member["member"], "seed": member.get("seed"),
            "member_seed": member.get("member_seed"),
            "campaign": name.rsplit(" (member ", 1)[0],
            "values": [{"key": str(k), "value": fmt_num(v), "unit": unit_of(str(k))}
                       for k, v in values.items()]}


def report_context(run, folder: Path, member: dict | None = None) -> dict:
    """Everything the template shows of ``run`` (a ``RunResult``) written into ``folder``
    (its figures and data files there), as plain strings, numbers and lists; ``member``
    a Monte Carlo member's identity (``member``, ``seed``, ``member_seed``, ``values``),
    whose drawn conditions the page then states."""
    folder = Path(folder)
    figs = figure_list(folder)
    summary = run.summary()
    scenario = run.scenario_data
    events = summary["events"]
    phases, samples = phase_rows(run.timeseries, events)
    now = dt.datetime.now(dt.UTC).timestamp()
    specs = spec_rows(summary, scenario)
    td = summary.get("touchdown") if isinstance(summary.get("touchdown"), dict) else None
    key_td = []
    if td:
        for k in ("sink_rate_fps", "pitch_deg", "airspeed_fps", "t_s"):
            if k in td:
                key_td.append({"label": _TOUCHDOWN_LABELS[k], "value": fmt_num(td[k]),
                               "unit": unit_of(k)})
    try:
        version = metadata.version("autoland")
    except metadata.PackageNotFoundError:
        version = "unknown"
    sim = (scenario or {}).get("sim") or {}
    passed = bool(summary.get("passed"))
    status = str(summary.get("status", ""))
    return {
        "name": str(summary.get("scenario") or (scenario or {}).get("name") or folder.name),
        "description": " ".join(str((scenario or {}).get("description") or "").split()),
        "status": status,
        "reason": str(summary.get("reason") or ""),
        "passed": passed,
        "verdict": "PASSED" if passed else "FAILED",
        "n_specs": len(specs),
        "n_passed": sum(r["passed"] for r in specs),
        "specs": specs,
        "events": [{"name": str(e.get("name", "")), "t": fmt_num(e.get("t_s"), 5),
                    "cause": str(e.get("cause", ""))} for e in events],
        "phases": phases,
        "touchdown": touchdown_rows(td),
        "touchdown_key": key_td,
        "controllers": controller_rows(scenario),
        "levels": ((scenario or {}).get("autopilot") or {}).get("levels"),
        "plant": _plant_text((scenario or {}).get("plant")),
        "duration": sim.get("duration_s"),
        "dt": samples.get("dt") if samples else sim.get("dt_s"),
        "t_end": samples.get("t_end") if samples else None,
        "samples": samples.get("samples") if samples else None,
        "figures": [f for f in figs if f["group"] == "figures"],
        "surfaces": [f for f in figs if f["group"] == "surfaces"],
        "echo": None if scenario is None else echo_context(scenario),
        "files": file_rows(folder),
        "member": member_context(member, scenario),
        "recorded": _utc((folder / "summary.json").stat().st_mtime
                         if (folder / "summary.json").exists() else now),
        "generated": _utc(now),
        "version": version,
        "folder": folder.name,
    }


