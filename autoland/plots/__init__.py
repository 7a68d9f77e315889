"""A run's figures, numbered and laid out as the paper's, with the spec bounds drawn on the
panels they bound and the events marked.

Pure drawing on ``matplotlib.figure.Figure`` (no pyplot state, no files): each layout
takes the run's time history (a DataFrame with the loop's columns), its events (objects
with ``name`` and ``t_s``) and its :class:`FigureFacts` (aircraft and case, spec bounds
and their spans, runway), and returns :class:`Drawn` figures (file name, figure,
caption); :mod:`autoland.report.figures` saves them, ``RunResult.plot`` shows them.

Layouts: ``glide`` (the approach, to the flare), ``flare`` (to just after the touchdown),
``lateral`` (a run that flew lateral control, to the touchdown), ``ground`` (a runway
frame: the height profile and the ground track) and ``rollout`` (after the touchdown).
"""

from __future__ import annotations

import numpy as np

from autoland.plots.approach import approach_end_s, approach_figures
from autoland.plots.facts import Case, Drawn, FigureFacts, Limit, RunwayOutline, Travel
from autoland.plots.flare import flare_figures, flare_window
from autoland.plots.ground import ground_figures, rollout_figure, rollout_window
from autoland.plots.lateral import lateral_figures
from autoland.plots.numbering import FIGURES

#: ``output.figures`` values: ``auto`` or one of these layouts alone.
LAYOUTS = ("glide", "flare", "lateral")


def flies_lateral(ts, facts: FigureFacts) -> bool:
    """Whether the run flew lateral control: the facts say, else any aileron or rudder
    command that is not zero."""
    if facts.lateral is not None:
        return facts.lateral
    return any(col in ts and bool(np.any(ts[col].to_numpy() != 0.0))
               for col in ("aileron_cmd_deg", "rudder_cmd_deg"))


def figure_sets(kind: str, ts, facts: FigureFacts | None = None, events=()) -> list[str]:
    """Which layouts a run gets: ``kind`` alone, or for ``"auto"`` the approach if the run
    flew the glide path, the flare if it flared, the lateral figures if it flew lateral
    control, the profile and ground track in a runway frame, and the rollout when the run
    went on after its touchdown."""
    facts = facts or FigureFacts()
    if kind != "auto":
        return [kind]
    phases = set(ts["phase"].astype(str))
    sets = ["glide"] if phases & {"capture", "track"} or "flare" not in phases else []
    if "flare" in phases:
        sets.append("flare")
    if flies_lateral(ts, facts):
        sets.append("lateral")
    if facts.runway is not None and "x_ft" in ts:
        sets.append("ground")
        if rollout_window(ts, events) is not None:
            sets.append("rollout")
    return sets


DRAWERS = {"glide": approach_figures, "flare": flare_figures, "lateral": lateral_figures,
           "ground": ground_figures, "rollout": lambda ts, ev, f: [rollout_figure(ts, ev, f)]}


def _order(drawn: Drawn) -> tuple:
    head = drawn.name[3:5]
    return (0, int(head)) if drawn.name.startswith("fig") and head.isdigit() else (1, 0)


def draw_figures(kind: str, ts, events, facts: FigureFacts | None = None) -> list[Drawn]:
    """The run's figures (:func:`figure_sets` of ``kind``), the paper's numbered ones
    first in its order, then the others in the order of their layouts."""
    facts = facts or FigureFacts()
    if len(ts) < 2:
        return []
    drawn = []
    for name in figure_sets(kind, ts, facts, events):
        drawn += DRAWERS[name](ts, events, facts)
    return sorted(drawn, key=_order)


__all__ = ["Case", "DRAWERS", "Drawn", "FIGURES", "FigureFacts", "LAYOUTS", "Limit",
           "RunwayOutline", "Travel", "approach_end_s", "draw_figures", "figure_sets",
           "flare_window", "flies_lateral"]
