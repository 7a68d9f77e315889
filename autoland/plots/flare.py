"""The flare: the paper's Figs. 13-16 (the transport's; the F-16's flare has no paper
figure), from ``FLARE_LEAD_S`` before the flare began to ``TOUCHDOWN_TAIL_S`` after the
touchdown."""

from __future__ import annotations

import numpy as np

from autoland.plots.approach import ELEVATOR_SCALES, elevator_panel
from autoland.plots.draw import DASHED, DOTTED, RAD_DEG, lines, sheet
from autoland.plots.facts import Drawn, FigureFacts

FLARE_LEAD_S = 3.0
TOUCHDOWN_TAIL_S = 3.0


def flare_start_s(ts, events) -> float:
    """When the flare began (s): its event, else the first frame of the flare phase."""
    t = next((e.t_s for e in events if e.name == "flare"), None)
    if t is not None:
        return float(t)
    flaring = ts["phase"].astype(str).to_numpy() == "flare"
    return float(ts["t_s"].to_numpy()[flaring][0]) if flaring.any() else 0.0


def flare_window(ts, events) -> tuple[float, float]:
    """The interval the flare figures show (s): from ``FLARE_LEAD_S`` before the flare to
    ``TOUCHDOWN_TAIL_S`` after the touchdown (or to the end without one)."""
    t_start, t_end = float(ts["t_s"].iloc[0]), float(ts["t_s"].iloc[-1])
    t0 = max(t_start, flare_start_s(ts, events) - FLARE_LEAD_S)
    t_td = next((e.t_s for e in events if e.name == "touchdown"), None)
    return t0, (t_end if t_td is None else min(t_end, float(t_td) + TOUCHDOWN_TAIL_S))


_path = lines(("h_cmd_ft", "desired h_f", DASHED), ("h_ft", "actual h"),
              ylabel="height of the wheels [ft]", zero=True)
_path_error = lines(("h_err_ft", "h - h_f", {"color": "tab:orange"}),
                    ylabel="trajectory error [ft]", zero=True)
_pitch = lines(("theta_rad", "theta", {"scale": RAD_DEG}),
               ("theta_cmd_rad", "theta command", {**DOTTED, "scale": RAD_DEG}),
               ylabel="pitch attitude [deg]")
_sink = lines(("hdot_fps", "sink rate", {"scale": -1.0}), ylabel="sink rate [ft/s]")
_throttle = lines(("throttle_cmd", "command", DOTTED), ("throttle", "throttle"),
                  ylabel="throttle [0-1]")
_spoilers = lines(("spoiler_cmd", "spoiler command"), ylabel="spoilers [0-1]")


def moves_spoilers(ts) -> bool:
    """Whether the run's flare moved its spoilers (direct lift): the spoiler command takes
    more than one value in the flare phase."""
    if "spoiler_cmd" not in ts:
        return False
    flaring = ts["phase"].astype(str).to_numpy() == "flare"
    sp = ts["spoiler_cmd"].to_numpy()[flaring]
    return sp.size > 0 and bool(np.ptp(sp) > 0.0)


def flare_figures(ts, events, facts: FigureFacts) -> list[Drawn]:
    """Figs. 13-16: the flare's path and its error, pitch, sink rate, elevator and
    throttle (and the spoilers, where direct lift moved them), up to just after the
    touchdown."""
    t0, t1 = flare_window(ts, events)
    t_td = next((e.t_s for e in events if e.name == "touchdown"), None)
    lead = flare_start_s(ts, events) - t0
    start = f"from {lead:.3g} s before it" if lead > 0 else "from its start"
    if t_td is None:
        end = "to the end of the run"
    elif t1 - t_td >= TOUCHDOWN_TAIL_S - 1e-9:
        end = f"to {TOUCHDOWN_TAIL_S:g} s after the touchdown"
    else:
        end = "to the touchdown" + (", where the run ends" if t1 - t_td < 1e-6 else
                                    f" and {t1 - t_td:.2g} s on, where the run ends")
    what = f"the flare, {start} {end}"
    sheets = [
        ("flare_path", [(_path, {"h_ft": 1.0, "h_cmd_ft": 1.0}),
                        (_path_error, {"h_err_ft": 1.0})]),
        ("flare_pitch", [(_pitch, {"theta_rad": RAD_DEG, "touchdown.pitch_deg": 1.0})]),
        ("sink_rate", [(_sink, {"hdot_fps": -1.0, "touchdown.sink_rate_fps": 1.0})]),
        ("flare_controls", [(lambda ax, w: elevator_panel(ax, w, servo=False),
                             ELEVATOR_SCALES), (_throttle, {"throttle": 1.0,
                                                            "throttle_cmd": 1.0})]),
    ]
    if moves_spoilers(ts):
        sheets[-1][1].append((_spoilers, {"spoiler_cmd": 1.0}))
    return [sheet(key, facts, ts, events, t0, t1, panels, what) for key, panels in sheets]


__all__ = ["FLARE_LEAD_S", "TOUCHDOWN_TAIL_S", "flare_figures", "flare_start_s",
           "flare_window", "moves_spoilers"]
