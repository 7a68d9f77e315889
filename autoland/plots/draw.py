"""What every time-history figure shares: a figure of one size, the time window, the spec
bounds drawn on the panel of their quantity over their spans, the events marked on every
panel and labelled above the top one in rows that never overlap."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from autoland.plots.facts import Drawn
from autoland.plots.numbering import file_name, title
from autoland.textfmt import unit_of

#: Every figure has one size, so that a page lays them out in a grid without gaps.
FIGSIZE_IN = (7.0, 4.3)
LIMIT_STYLE = {"color": "tab:red", "ls": "--", "lw": 1.1}
TRAVEL_STYLE = {"color": "0.3", "ls": "-.", "lw": 1.0}
EVENT_COLOURS = {"capture": "tab:green", "flare": "tab:purple", "touchdown": "tab:red",
                 "bounce": "tab:orange", "rollout": "tab:brown", "stop": "dimgrey",
                 "gust": "tab:cyan", "excursion": "black"}
#: Bounds further from the data than this many data ranges are named, not drawn, so
#: that a loose bound does not flatten the curve it bounds.
OFF_SCALE_RANGES = 2.0
RAD_DEG = math.degrees(1.0)


def new_figure(rows: int = 1, cols: int = 1, sharex: bool = True):
    """A figure of ``FIGSIZE_IN`` on an Agg canvas, its axes in reading order, the x
    axes shared unless ``sharex`` is False."""
    fig = Figure(figsize=FIGSIZE_IN, layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(rows, cols, sharex=sharex, squeeze=False).ravel().tolist()
    return fig, axes


def window(ts, t0: float, t1: float):
    """The rows of ``ts`` with ``t0 <= t_s <= t1`` (s)."""
    t = ts["t_s"].to_numpy()
    return ts[(t >= t0) & (t <= t1)]


def interval_text(t0: float, t1: float) -> str:
    """``"0-128.4 s"``."""
    return f"{t0:.4g}-{t1:.4g} s"


def _clip(spans, t0: float, t1: float) -> list[tuple[float, float]]:
    out = []
    for a, b in spans:
        a, b = max(a, t0), min(b, t1)
        if b >= a:
            out.append((a, b))
    return out


def bound(ax, limits, scales: dict[str, float], t0: float, t1: float,
          touchdown: dict | None = None) -> list[str]:
    """Draw on ``ax`` every limit whose quantity is a key of ``scales`` (the factor from
    its units to the panel's: ``RAD_DEG`` for an angle in rad shown in deg, -1 for a
    climb rate shown as a sink rate) over its spans inside [t0, t1]; a touchdown bound
    as short bars at the ``touchdown`` time, with the value measured there. A bound far
    outside the data is named at the panel's edge instead of drawn. Returns the drawn
    bounds in words (for the caption)."""
    ax.relim()
    ax.autoscale_view()
    y0, y1, lo_ok, hi_ok = _in_reach(ax)
    new_lo, new_hi = y0, y1
    words, above, below = [], [], []
    bar = 0.02 * (t1 - t0)
    touchdown = touchdown or {}
    t_td = touchdown.get("t_s")
    marked = set()
    for lim in limits:
        if lim.quantity not in scales:
            continue
        at_touchdown = lim.quantity.startswith("touchdown.")
        if at_touchdown:
            if t_td is None or not t0 <= t_td <= t1:
                continue
            spans = [(t_td - 2 * bar, t_td) if t_td + bar > t1 else (t_td - bar, t_td + bar)]
            key = lim.quantity.partition(".")[2]
            value = touchdown.get(key)
            if isinstance(value, int | float) and key not in marked:
                marked.add(key)
                ax.plot([t_td], [scales[lim.quantity] * value], "kD", ms=4,
                        label=f"at touchdown: {value:.4g} {unit_of(lim.quantity)}".rstrip())
        else:
            spans = _clip(lim.spans, t0, t1)
            if not spans:
                continue
        scale = scales[lim.quantity]
        label = f"{lim.name}: {lim.bound_text}" + ("" if lim.passed else " (FAILED)")
        words.append(f"{lim.name} ({lim.bound_text}{', ' + lim.window if lim.window else ''})")
        first = True
        for v in (lim.lo, lim.hi):
            if v is None:
                continue
            y = scale * v
            if not lo_ok <= y <= hi_ok:
                (above if y > hi_ok else below).append(f"{lim.name} {lim.bound_text}")
                continue
            style = {**LIMIT_STYLE, "ls": "-", "lw": 2.2} if at_touchdown else LIMIT_STYLE
            for a, b in spans:
                ax.hlines(y, a, b, label=label if first else None, **style)
                first = False
            new_lo, new_hi = min(new_lo, y), max(new_hi, y)
    pad = 0.06 * (new_hi - new_lo)
    ax.set_ylim(new_lo - pad, new_hi + pad)
    _off_scale(ax, above, below, "tab:red")
    return words


def _in_reach(ax) -> tuple[float, float, float, float]:
    """The panel's y limits and the band a line may be drawn in (``OFF_SCALE_RANGES``
    ranges beyond them either way)."""
    y0, y1 = ax.get_ylim()
    rng = max(y1 - y0, 1e-12)
    return y0, y1, y0 - OFF_SCALE_RANGES * rng, y1 + OFF_SCALE_RANGES * rng


def _off_scale(ax, above: list[str], below: list[str], colour: str) -> None:
    for names, y, va, arrow in ((above, 0.97, "top", "\u2191"), (below, 0.03, "bottom",
                                                                   "\u2193")):
        if names:
            ax.text(0.01, y, f"{arrow} off scale: " + "; ".join(dict.fromkeys(names)),
                    transform=ax.transAxes, va=va, ha="left", fontsize=7, color=colour)


def travel_lines(ax, travel, scales: dict[str, float]) -> list[str]:
    """Draw on ``ax`` the travel (deg) of each surface whose command column is a key of
    ``scales`` across the whole panel, or name it at the panel's edge when it lies
    further from the data than ``OFF_SCALE_RANGES`` (a still-air aileron a degree from
    zero keeps its scale). Returns the surfaces' travel in words (for the caption)."""
    y0, y1, lo_ok, hi_ok = _in_reach(ax)
    new_lo, new_hi = y0, y1
    words, above, below = [], [], []
    for tr in travel:
        if tr.column not in scales:
            continue
        words.append(tr.text)
        first = True
        for v in (tr.lo_deg, tr.hi_deg):
            y = scales[tr.column] * v
            if not lo_ok <= y <= hi_ok:
                (above if y > hi_ok else below).append(f"{tr.surface} travel {v:g} deg")
                continue
            ax.axhline(y, label=f"{tr.surface} travel" if first else None, **TRAVEL_STYLE)
            first = False
            new_lo, new_hi = min(new_lo, y), max(new_hi, y)
    if (new_lo, new_hi) != (y0, y1):
        pad = 0.06 * (new_hi - new_lo)
        ax.set_ylim(min(y0, new_lo - pad), max(y1, new_hi + pad))
    _off_scale(ax, above, below, "0.3")
    return words


def _label_width(ax, text: str, renderer) -> float:
    t = ax.text(0, 0, text, fontsize=7)
    w = t.get_window_extent(renderer).width
    t.remove()
    return 1.15 * w / max(ax.get_window_extent(renderer).width, 1.0)


def mark_events(fig, axes, events, t0: float, t1: float, tops: int = 1) -> None:
    """A line at each event inside [t0, t1] on every panel, and its name above each of
    the ``tops`` top panels: each label goes in the lowest row where it overlaps no other
    (rows 9 points apart), right of its line or, near the right edge, left of it."""
    inside = sorted((e for e in events if t0 - 1e-9 <= e.t_s <= t1 + 1e-9), key=lambda e: e.t_s)
    for e in inside:
        for ax in axes:
            ax.axvline(e.t_s, color=EVENT_COLOURS.get(e.name, "grey"), lw=0.8, ls=":")
    if not inside:
        return
    fig.get_layout_engine().execute(fig)
    renderer = fig.canvas.get_renderer()
    for top in axes[:tops]:
        _label_events(top, inside, t0, t1, renderer)


def _label_events(top, inside, t0: float, t1: float, renderer) -> None:
    rows: list[list[tuple[float, float]]] = []
    gap = 0.008
    for e in inside:
        x = (e.t_s - t0) / (t1 - t0) if t1 > t0 else 0.0
        w = _label_width(top, e.name, renderer)
        ha, span = ("left", (x, x + w)) if x + w <= 1.0 else ("right", (x - w, x))
        row = next((i for i, r in enumerate(rows)
                    if all(span[1] + gap < a or span[0] > b + gap for a, b in r)), len(rows))
        if row == len(rows):
            rows.append([])
        rows[row].append(span)
        top.annotate(e.name, (x, 1.0), xycoords="axes fraction",
                     xytext=(1.5 if ha == "left" else -1.5, 2 + 9 * row),
                     textcoords="offset points", ha=ha, va="bottom", fontsize=7,
                     color=EVENT_COLOURS.get(e.name, "grey"))


def finish(fig, axes, events, t0: float, t1: float, title: str,
           xlabel: str = "time [s]") -> Figure:
    """Grid, legends, the time window, the events and the title."""
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.set_xlim(t0, t1)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="best", framealpha=0.85)
    columns = 2 if len(axes) == 4 else 1
    for ax in axes[-columns:]:
        ax.set_xlabel(xlabel)
    mark_events(fig, axes, events, t0, t1, tops=columns)
    fig.suptitle(title, fontsize=10)
    return fig


def caption(title: str, facts, what: str, t0: float, t1: float, bounds: list[str],
            travel: list[str] | None = None) -> str:
    """A figure's caption: its title, the aircraft and case, what it shows over which
    interval, the spec bounds drawn on it and the surfaces' ``travel`` (words)."""
    who = facts.case.words
    text = f"{title}. {who}: {what}, {interval_text(t0, t1)}." if who else \
        f"{title}: {what}, {interval_text(t0, t1)}."
    if bounds:
        text += " Dashed red: " + "; ".join(dict.fromkeys(bounds)) + "."
    if travel:
        text += " Dash-dot grey: the surfaces' travel (" + "; ".join(
            dict.fromkeys(travel)) + ")."
    return text


def sheet(key: str, facts, ts, events, t0: float, t1: float, panels, what: str,
          xlabel: str = "time [s]"):
    """Figure ``key`` of ``panels`` over [t0, t1] s as a ``Drawn``: each panel is
    ``(draw, scales)``, ``draw(ax, w)`` plotting the window ``w`` of ``ts`` on ``ax`` and
    ``scales`` the quantities whose spec bounds the panel shows, with their factors to
    its units (see :func:`bound`); ``what`` says what it shows, for the caption."""
    fig, axes = new_figure(*((2, 2) if len(panels) == 4 else (len(panels), 1)))
    w = window(ts, t0, t1)
    words, travel = [], []
    for ax, (draw, scales) in zip(axes, panels, strict=True):
        draw(ax, w)
        words += bound(ax, facts.limits, scales, t0, t1, facts.touchdown)
        travel += travel_lines(ax, facts.travel, scales)
    name = title(key, facts.case.numbering)
    suffix = f" \u00b7 {facts.case.aircraft}" if facts.case.aircraft else ""
    finish(fig, axes, events, t0, t1, name + suffix, xlabel)
    return Drawn(file_name(key, facts.case.numbering), fig,
                 caption(name, facts, what, t0, t1, words, travel))


def lines(*curves, ylabel: str, zero: bool = False):
    """A panel's drawing function (``draw(ax, w)``) plotting ``curves``, each ``(column,
    label)`` or ``(column, label, style)`` (``style``: plot keywords, and ``scale``, the
    factor to the panel's units), against time, with a line at 0 if ``zero``."""
    def draw(ax, w):
        t = w["t_s"].to_numpy()
        for column, label, *style in curves:
            kw = dict(style[0]) if style else {}
            scale = kw.pop("scale", 1.0)
            ax.plot(t, scale * w[column].to_numpy(), label=label, **kw)
        if zero:
            ax.axhline(0.0, color="k", lw=0.6)
        ax.set_ylabel(ylabel)
    return draw


DASHED = {"color": "k", "ls": "--", "lw": 1.1}
DOTTED = {"color": "k", "ls": ":", "lw": 1.0}


def finite(values) -> np.ndarray:
    """The finite entries of ``values`` as floats."""
    x = np.asarray(values, dtype=float)
    return x[np.isfinite(x)]


__all__ = ["DASHED", "DOTTED", "EVENT_COLOURS", "FIGSIZE_IN", "LIMIT_STYLE", "RAD_DEG",
           "TRAVEL_STYLE", "bound", "caption", "finish", "finite", "interval_text", "lines",
           "mark_events", "new_figure", "sheet", "travel_lines", "window"]
