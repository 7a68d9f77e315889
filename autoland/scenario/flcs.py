"""A scenario's fuzzy controllers by name (``glide.pitch``, ``speed``...), with their roles,
signals and scaling stages: what the surface plots, the exports and the builder walk."""

from __future__ import annotations

from autoland.fuzzy import PAPER_RULES, FuzzyPD, parse_rules
from autoland.scenario.model import FLCConfig, Scenario

# what each controller's inputs and output are, for plots: (error, error rate, output)
FLC_SIGNALS = {
    "pitch": ("theta error [rad]", "-q [rad/s]", "delta_e1 [deg]"),
    "deviation": ("deviation error [ft]", "deviation error rate [ft/s]", "delta_e2 [deg]"),
    "speed": ("airspeed error [ft/s]", "-dV/dt [ft/s^2]", "-delta_throttle [0-1]"),
    "bank": ("bank error [rad]", "-p [rad/s]", "-delta_a [deg]"),
    "yaw": ("heading error or -beta [rad]", "-r or -beta_dot [rad/s]", "+-delta_r [deg]"),
    "localizer": ("-y [ft]", "-y_dot [ft/s]", "-bank command [rad]"),
    "lift": ("sink-rate error [ft/s]", "its rate [ft/s^2]", "spoiler increment [0-1]"),
}


def scenario_flcs(sc: Scenario) -> dict[str, tuple[FLCConfig, str]]:
    """Every FLC of ``sc`` by dotted name (``glide.pitch``, ``speed``...) with its role."""
    ap = sc.autopilot
    out = {
        "glide.pitch": (ap.glide.pitch, "pitch"),
        "glide.deviation": (ap.glide.deviation, "deviation"),
    }
    if ap.flare is not None:
        out["flare.pitch"] = (ap.flare.pitch, "pitch")
        out["flare.deviation"] = (ap.flare.deviation, "deviation")
        if ap.flare.lift is not None:
            out["flare.lift"] = (ap.flare.lift, "lift")
    out["speed"] = (ap.speed, "speed")
    if ap.lateral is not None:
        out["lateral.bank"] = (ap.lateral.bank, "bank")
        out["lateral.yaw"] = (ap.lateral.yaw, "yaw")
        if ap.lateral.localizer is not None:
            out["lateral.localizer"] = (ap.lateral.localizer, "localizer")
    return out


def stage_flcs(sc: Scenario, cfg: FLCConfig) -> list[FuzzyPD]:
    """The FuzzyPD of each scaling stage of ``cfg`` (one, or two when it switches)."""
    ap = sc.autopilot
    rules = PAPER_RULES if ap.rules is None else parse_rules(ap.rules)
    s = cfg.schedule()
    stages = [FuzzyPD(s.s1_e, s.s1_edot, cfg.su, levels=ap.levels, rules=rules)]
    if s.switches:
        stages.append(stages[0].with_scaling(se=s.s2_e or s.s1_e, sedot=s.s2_edot or s.s1_edot))
    return stages


def flown_flcs(sc: Scenario) -> dict[str, FLCConfig]:
    """The FLCs ``sc`` flies, by dotted name: the glide FLCs unless it starts in the flare,
    the flare FLCs when it has a flare, the speed FLC, the lateral FLCs when given."""
    flown = {}
    for name, (cfg, _role) in scenario_flcs(sc).items():
        phase = name.partition(".")[0]
        if phase == "glide" and sc.guidance.start_in != "glide":
            continue
        if phase == "flare" and sc.guidance.flare is None:
            continue
        flown[name] = cfg
    return flown


def two_stage_flcs(sc: Scenario) -> dict[str, FLCConfig]:
    """The flown FLCs of ``sc`` (:func:`flown_flcs`) that switch to a second stage."""
    return {n: c for n, c in flown_flcs(sc).items() if c.schedule().switches}


def switching_departures(sc: Scenario) -> list[str]:
    """Where ``sc``'s flown two-stage FLCs switch against the paper's law (section III.A:
    at the switch S_e rises to S2_e >= S1_e, S_edot falls to S2_edot <= S1_edot), one text
    a departure (``"glide.pitch S2_e 11.32 < S1_e 14.72"``); ``[]`` when none does. Pure:
    reads the scenario only."""
    out = []
    for name, cfg in two_stage_flcs(sc).items():
        if cfg.s2_e is not None and cfg.s2_e < cfg.s1_e:
            out.append(f"{name} S2_e {cfg.s2_e:g} < S1_e {cfg.s1_e:g}")
        if cfg.s2_edot is not None and cfg.s2_edot > cfg.s1_edot:
            out.append(f"{name} S2_edot {cfg.s2_edot:g} > S1_edot {cfg.s1_edot:g}")
    return out
