"""The PID baseline of a fuzzy design: every FLC of a scenario replaced by the PD equal to
its linearization about the origin (:func:`autoland.control.pid_gains.pid_from_flc`)."""

from __future__ import annotations

from autoland.control.pid_gains import pid_from_flc
from autoland.fuzzy import PAPER_RULES, FuzzyPD, parse_rules
from autoland.scenario.model import Scenario


def derived_pid_section(sc: Scenario, digits: int = 4, ki: float = 0.0) -> dict:
    """The ``autopilot.pid`` section (plain data, ``digits`` significant digits) that
    replaces every FLC of ``sc`` by its linearization: an FLC with an integral term (PD+I,
    ``ki`` [output unit per error unit second]) keeps its gain, with the PID's sign (its
    integrator then clamps against the output limit, not the FLC's ``i_max``); the others
    get the integral gain ``ki``."""
    ap = sc.autopilot
    rules = PAPER_RULES if ap.rules is None else parse_rules(ap.rules)

    def one(cfg) -> dict:
        s = cfg.schedule()
        g = pid_from_flc(FuzzyPD(s.s1_e, s.s1_edot, cfg.su, levels=ap.levels, rules=rules), s)
        k_i = -cfg.ki if cfg.ki else ki
        gains = {"kp": g.du_de, "ki": k_i, "kd": g.du_dedot, "u_max": g.u_max}
        return {k: float(f"{v:.{digits}g}") for k, v in gains.items()}

    out: dict = {"glide": {"pitch": one(ap.glide.pitch), "deviation": one(ap.glide.deviation)}}
    if ap.flare is not None:
        out["flare"] = {"pitch": one(ap.flare.pitch), "deviation": one(ap.flare.deviation)}
        if ap.flare.lift is not None:
            out["flare"]["lift"] = one(ap.flare.lift)
    out["speed"] = one(ap.speed)
    if ap.lateral is not None:
        lat = {"bank": one(ap.lateral.bank), "yaw": one(ap.lateral.yaw)}
        if ap.lateral.localizer is not None:
            lat["localizer"] = one(ap.lateral.localizer)
        out["lateral"] = lat
    return out
