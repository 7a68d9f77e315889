"""What a run's figures show beside its time history (:class:`autoland.plots.FigureFacts`),
read from the run: the aircraft and the paper's case, each spec's bound with the time
spans its window covers in this run, the runway, whether lateral control was flown."""

from __future__ import annotations

import dataclasses

import numpy as np

from autoland.plants.jsbsim.profiles import PROFILES
from autoland.plots import Case, FigureFacts, Limit, RunwayOutline, Travel
from autoland.specs import Spec, spec_window, window_text

#: The transport's engine lag (s), eq. 11: the throttle position follows its command
#: through it, on the linear model and in the project's JSBSim transport.
TRANSPORT_THROTTLE_LAG_S = 5.0
_SPEC_FIELDS = tuple(f.name for f in dataclasses.fields(Spec))


def case_of(plant: dict | None) -> Case:
    """The aircraft and the paper's case (and so the figure numbers) of a plant section."""
    plant = plant or {}
    if plant.get("kind") == "linear":
        return Case("Linear transport model", "the paper's section IV.A", "transport")
    if plant.get("kind") != "jsbsim":
        return Case()
    name, stock = str(plant.get("aircraft")), bool(plant.get("stock"))
    own = not stock and not plant.get("aircraft_dir")
    if own and name == "transport":
        return Case("Transport on JSBSim", "numbered as the paper's section IV.A", "transport")
    if name == "f16" and not plant.get("aircraft_dir"):
        return Case("F-16 on JSBSim" if own else "JSBSim's stock F-16 (its own FBW)",
                    "numbered as the paper's section IV.B", "f16")
    return Case(f"{'stock ' if stock else ''}{name} on JSBSim")


def travel_of(plant: dict | None) -> tuple[Travel, ...]:
    """The aileron's and rudder's command travel (deg) of a JSBSim plant section whose model
    has a written profile (the project's and the listed stock models); none for the
    linear model (no lateral surfaces) or a model whose profile is measured when loaded."""
    plant = plant or {}
    if plant.get("kind") != "jsbsim" or plant.get("aircraft_dir"):
        return ()
    profile = PROFILES.get((str(plant.get("aircraft")), bool(plant.get("stock"))))
    if profile is None:
        return ()
    return tuple(Travel(column, surface, *getattr(profile, surface).travel_deg)
                 for column, surface in (("aileron_cmd_deg", "aileron"),
                                         ("rudder_cmd_deg", "rudder")))


def spans_of(t_s: np.ndarray, mask: np.ndarray) -> tuple[tuple[float, float], ...]:
    """The (first, last) times (s) of each run of consecutive True samples of ``mask``."""
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return ()
    breaks = np.flatnonzero(np.diff(idx) > 1)
    starts = np.concatenate(([idx[0]], idx[breaks + 1]))
    ends = np.concatenate((idx[breaks], [idx[-1]]))
    return tuple((float(t_s[a]), float(t_s[b])) for a, b in zip(starts, ends, strict=True))


def _limit(cfg: dict, run, passed: dict[str, bool]) -> Limit | None:
    try:
        spec = Spec(**{k: cfg.get(k) for k in _SPEC_FIELDS if k in cfg})
    except (TypeError, ValueError):
        return None
    if spec.quantity.startswith("event."):
        return None
    lo, hi = (-spec.abs_max, spec.abs_max) if spec.abs_max is not None else (spec.min,
                                                                             spec.max)
    spans: tuple = ()
    if not spec.quantity.startswith("touchdown."):
        if spec.quantity not in run.timeseries or len(run.timeseries) == 0:
            return None
        mask, _ = spec_window(spec, run)
        if mask is None:
            return None
        spans = spans_of(run.timeseries["t_s"].to_numpy(), mask)
    text = window_text(cfg, lambda v: f"{v:g}")
    return Limit(spec.name, spec.quantity, lo, hi, spans, text, passed.get(spec.name, True))


def figure_facts(run) -> FigureFacts:
    """The :class:`FigureFacts` of ``run`` (a ``RunResult``; its ``scenario_data`` says
    the plant, runway, specs and loops: without it, only the spec-free defaults)."""
    sc = run.scenario_data
    if not sc:
        return FigureFacts(touchdown=run.touchdown)
    plant = sc.get("plant") or {}
    case = case_of(plant)
    runway = None
    if plant.get("kind") == "jsbsim":
        rw = sc.get("runway") or {}
        runway = RunwayOutline(
            float(rw.get("length_ft", 10000.0)), float(rw.get("width_ft", 150.0)),
            float(rw.get("gpip_ft", 1000.0)),
            float((sc.get("guidance") or {}).get("gamma_d_rad", -0.045)))
    passed = {v.name: v.passed for v in run.verdicts}
    limits = tuple(lim for cfg in sc.get("specs") or [] if isinstance(cfg, dict)
                   if (lim := _limit(cfg, run, passed)) is not None)
    rollout = (sc.get("guidance") or {}).get("rollout") or {}
    return FigureFacts(
        case=case, lateral=(sc.get("autopilot") or {}).get("lateral") is not None,
        runway=runway, limits=limits, touchdown=run.touchdown,
        stop_speed_kt=rollout.get("stop_speed_kt"),
        throttle_lag_s=TRANSPORT_THROTTLE_LAG_S if case.numbering == "transport" else None,
        travel=travel_of(plant))


__all__ = ["TRANSPORT_THROTTLE_LAG_S", "case_of", "figure_facts", "spans_of",
           "travel_of"]
