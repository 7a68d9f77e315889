"""PNGs of a Monte Carlo campaign: the distribution of each touchdown quantity (histogram
and empirical CDF, its spec limits drawn; counts as bars, one a value), the touchdown
footprint over the runway (failures in red, the touchdown zone of the specs dashed) and,
spec by spec, its value against each dispersed variable (failures in red, the limits
drawn: which condition breaks it, at a glance).

Drawing only, on ``matplotlib.figure.Figure`` (no pyplot state), each file written
atomically. The number of figures does not grow with the number of runs.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle
from matplotlib.ticker import MaxNLocator

from autoland.fsutil import atomic_write

LIMIT_STYLE = {"color": "tab:red", "ls": "--", "lw": 1.2}
PASS_STYLE = {"color": "tab:blue", "s": 9, "alpha": 0.55, "linewidths": 0}
FAIL_STYLE = {"color": "tab:red", "s": 14, "alpha": 0.85, "linewidths": 0}
DPI = 110


def _save(fig: Figure, path: Path) -> Path:
    return atomic_write(Path(path), lambda p: fig.savefig(p, dpi=DPI, format="png"))


def _number(v) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _finite(values) -> np.ndarray:
    return np.array([v for v in values if _number(v)], dtype=float)


def _limit_labels(ax, limits, lines, lo: float, hi: float) -> None:
    """Each limit's line (drawn at ``lines``) and its label inside the axes, on the side
    with room."""
    mid = 0.5 * (lo + hi)
    for (side, limit), at in zip(limits, lines, strict=True):
        ax.axvline(at, **LIMIT_STYLE)
        ax.annotate(f"{side} {limit:g}", (at, 0.98), xycoords=("data", "axes fraction"),
                    xytext=(-3 if at > mid else 3, 0), textcoords="offset points",
                    rotation=90, va="top", ha="right" if at > mid else "left", fontsize=7,
                    color="tab:red")


def _span(x: np.ndarray, limits) -> tuple[float, float]:
    pts = [*x.tolist(), *(v for _, v in limits)]
    lo, hi = (min(pts), max(pts)) if pts else (0.0, 1.0)
    pad = 0.08 * (hi - lo) if hi > lo else max(abs(hi), 1.0) * 0.1
    return lo - pad, hi + pad


def count_limit_lines(limits) -> list[float]:
    """Where a whole-number quantity's limits are drawn: between the last value allowed and
    the first refused (``max 0``: at 0.5), so no line covers a bar."""
    return [limit + 0.5 if side == "max" else limit - 0.5 for side, limit in limits]


def count_span(x: np.ndarray, limits) -> tuple[float, float]:
    """The x range of a whole-number quantity's panels: every value and limit, and the
    first value beyond each limit, half a unit of room either side."""
    pts = [*np.round(x).tolist(), *(v for _, v in limits)]
    pts += [v + 1.0 if side == "max" else v - 1.0 for side, v in limits]
    lo, hi = (min(pts), max(pts)) if pts else (0.0, 1.0)
    return math.floor(lo) - 0.5, math.ceil(hi) + 0.5


def distribution_figure(values, limits: list[tuple[str, float]], label: str, path: Path,
                        title: str = "", counts: bool = False) -> Path:
    """Histogram and empirical CDF of ``values`` (``None`` and non-finite left out), with
    a dashed line at each ``(side, limit)`` inside the axes; ``label`` names the quantity
    and its unit; ``counts`` (a whole-number quantity, bounces): a bar a value and no
    fitted curve."""
    x = _finite(values)
    fig = Figure(figsize=(8.0, 3.0), layout="constrained")
    FigureCanvasAgg(fig)
    ax_h, ax_c = fig.subplots(1, 2)
    lo, hi = count_span(x, limits) if counts else _span(x, limits)
    if counts:
        if x.size:
            k, n = np.unique(np.round(x).astype(int), return_counts=True)
            ax_h.bar(k, n, width=0.6, color="tab:blue", alpha=0.8)
        for ax in (ax_h, ax_c):
            ax.set_xticks(np.arange(math.ceil(lo), math.floor(hi) + 1))
    elif x.size:
        bins = min(40, max(5, int(math.sqrt(x.size))))
        ax_h.hist(x, bins=bins, color="tab:blue", alpha=0.8)
    if x.size:
        xs = np.concatenate(([lo], np.sort(x), [hi]))
        fs = np.concatenate(([0.0], np.arange(1, x.size + 1) / x.size, [1.0]))
        ax_c.step(xs, fs, where="post", color="tab:blue")
    for ax in (ax_h, ax_c):
        ax.set_xlim(lo, hi)
        if not counts:
            ax.xaxis.set_major_locator(MaxNLocator(6))
    lines = count_limit_lines(limits) if counts else [v for _, v in limits]
    _limit_labels(ax_h, limits, lines, lo, hi)
    for at in lines:
        ax_c.axvline(at, **LIMIT_STYLE)
    ax_h.set_ylabel("runs")
    ax_c.set_ylabel("fraction of runs <= x")
    ax_c.set_ylim(0.0, 1.02)
    for ax in (ax_h, ax_c):
        ax.set_xlabel(label)
        ax.grid(True, alpha=0.3)
    fig.suptitle(title or f"{label}: {x.size} runs", fontsize=10)
    return _save(fig, path)


def footprint_figure(x_ft, y_ft, x_limits: tuple, y_limits: tuple, path: Path,
                     title: str = "", passed=None, runway: tuple | None = None) -> Path:
    """Touchdown points (``x_ft`` along the runway, ``y_ft`` across, ft), those of runs
    that failed (``passed`` False) in red; the touchdown zone (``x_limits``,
    ``y_limits``: (low, high), ``None`` for an open side) dashed, a box when both are
    closed; ``runway`` (length, width; ft) its outline and threshold."""
    passed = [True] * len(x_ft) if passed is None else list(passed)
    fig = Figure(figsize=(8.0, 3.6), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    if runway is not None:
        length, width = runway
        ax.add_patch(Rectangle((0.0, -width / 2), length, width, facecolor="0.92",
                               edgecolor="0.4", lw=0.8, label="runway", zorder=0))
        ax.plot([0, 0], [-width / 2, width / 2], color="k", lw=2, label="threshold")
    n = 0
    for ok, style, name in ((True, PASS_STYLE, "passed"), (False, FAIL_STYLE, "failed")):
        pts = np.array([(a, b) for a, b, p in zip(x_ft, y_ft, passed, strict=True)
                        if bool(p) == ok and _number(a) and _number(b)], dtype=float)
        if pts.size:
            n += len(pts)
            ax.scatter(pts[:, 0], pts[:, 1], label=f"{name} ({len(pts)})", **style)
    (x0, x1), (y0, y1) = x_limits, y_limits
    if None not in (x0, x1, y0, y1):
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, label="touchdown zone",
                               **LIMIT_STYLE))
    else:
        for v in (x0, x1):
            if v is not None:
                ax.axvline(v, **LIMIT_STYLE)
        for v in (y0, y1):
            if v is not None:
                ax.axhline(v, **LIMIT_STYLE)
    ax.set_xlabel("touchdown x [ft] (past the threshold)")
    ax.set_ylabel("touchdown y [ft] (right of the centreline)")
    ax.grid(True, alpha=0.3)
    ax.autoscale_view()
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8, loc="best")
    fig.suptitle(title or f"touchdown footprint: {n} runs", fontsize=10)
    return _save(fig, path)


def _axis_values(values) -> tuple[np.ndarray, list[str] | None]:
    """Positions for a dispersed variable's values: the numbers, or for a choice the
    index of each distinct value (and their names, for the ticks)."""
    if all(_number(v) for v in values):
        return np.array(values, dtype=float), None
    names = sorted({str(v) for v in values})
    return np.array([names.index(str(v)) for v in values], dtype=float), names


def scatter_figure(title: str, ylabel: str, variables: dict[str, list], series, limits,
                   path: Path) -> Path:
    """A spec's value against each dispersed variable, one panel a variable:
    ``variables`` maps a key to the runs' drawn values; ``series`` is a list of
    ``(name, values, failed)`` (values ``None`` where a run has none: drawn as a red x at
    the panel's foot); ``limits`` the (side, limit) lines."""
    keys = list(variables)
    cols = len(keys) if len(keys) <= 5 else 4
    rows = max(1, math.ceil(len(keys) / cols))
    fig = Figure(figsize=(8.0, 0.6 + 2.3 * rows), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(rows, cols, squeeze=False, sharey=True).ravel()
    markers = ("o", "v", "^")
    for ax, key in zip(axes, keys, strict=False):
        x, names = _axis_values(variables[key])
        for i, (name, values, failed) in enumerate(series):
            y = np.array([v if _number(v) else np.nan for v in values], dtype=float)
            bad = np.asarray(failed, dtype=bool)
            tag = f" {name}" if name else ""
            for mask, style, word in ((~bad, PASS_STYLE, "passed"), (bad, FAIL_STYLE, "failed")):
                ok = mask & np.isfinite(y)
                if ok.any():
                    ax.scatter(x[ok], y[ok], marker=markers[i % 3], label=f"{word}{tag}",
                               **style)
            missing = bad & ~np.isfinite(y)
            if missing.any():
                ax.scatter(x[missing], np.zeros(int(missing.sum())), marker="x",
                           color="tab:red", s=16, transform=ax.get_xaxis_transform(),
                           clip_on=False, label=f"no value{tag} ({int(missing.sum())})")
        for side, limit in limits:
            ax.axhline(limit, label=f"{side} {limit:g}", **LIMIT_STYLE)
        xs = x[np.isfinite(x)]
        if xs.size:
            pad = 0.05 * (xs.max() - xs.min()) or 0.5
            ax.set_xlim(xs.min() - pad, xs.max() + pad)
        if names is not None:
            ax.set_xticks(range(len(names)), names, rotation=30, fontsize=7)
        ax.set_xlabel(key, fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, alpha=0.3)
    for ax in axes[len(keys):]:
        ax.set_visible(False)
    for ax in axes[::cols]:
        ax.set_ylabel(ylabel, fontsize=8)
    handles, labels = axes[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, fontsize=7, loc="outside lower center", ncols=6)
    fig.suptitle(title, fontsize=10, x=0.02, ha="left")
    return _save(fig, path)


__all__ = ["distribution_figure", "footprint_figure", "scatter_figure"]
