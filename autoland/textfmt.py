"""Short text forms of numbers, messages and spec bounds, for the command line, the
figures and the report."""

from __future__ import annotations

import re


def short(v) -> str:
    """A value as printed in verdict lines: 4 significant digits, lists as [a, b], None as -."""
    if v is None:
        return "-"
    if isinstance(v, list):
        return "[" + ", ".join(f"{x:.4g}" for x in v) + "]"
    return f"{v:.4g}"


_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")


def one_line(text, limit: int | None = None) -> str:
    """``text`` as one printable line: runs of white space (newlines included) as one
    space, other control characters (terminal escapes...) as ``\\xNN``; cut to ``limit``
    characters with ``...`` when given."""
    flat = " ".join(str(text).split())
    flat = _CONTROL.sub(lambda m: f"\\x{ord(m.group()):02x}", flat)
    if limit is not None and len(flat) > limit:
        flat = flat[:max(0, limit - 3)] + "..."
    return flat


_UNITS = (
    ("_fps2", "ft/s\u00b2"), ("_fps", "ft/s"), ("_ft", "ft"), ("_rad", "rad"), ("_rps", "rad/s"),
    ("_deg", "deg"), ("_dps", "deg/s"), ("_kt", "kt"), ("_s", "s"),
)


def unit_of(quantity: str) -> str:
    """The unit a quantity's name carries (``d_ft`` ft, ``event.capture`` s...)."""
    if quantity.startswith("event."):
        return "s"
    key = quantity.rpartition(".")[2]
    if key.startswith("throttle"):
        return "0-1"
    for suffix, unit in _UNITS:
        if key.endswith(suffix):
            return unit
    return ""


def symbol_of(quantity: str) -> str:
    """A quantity's name in a bound, without its section and unit: ``y_ft`` y,
    ``touchdown.sink_rate_fps`` sink_rate, ``event.stop`` stop."""
    key = quantity.rpartition(".")[2]
    for suffix, _ in _UNITS:
        if key.endswith(suffix) and len(key) > len(suffix):
            key = key[:-len(suffix)]
            break
    return key


def bound_text(quantity: str, lo=None, hi=None, abs_max=None, *, fmt=short, le: str = "<=",
               ge: str = ">=", unit: str = "") -> str:
    """A spec's bound on ``quantity`` in symbols: ``|y| <= 27``, ``0 <= pitch <= 12.3``,
    ``sink_rate <= 6`` (numbers through ``fmt``, the signs ``le`` and ``ge``, ``unit``
    after the number when given)."""
    q, u = symbol_of(quantity), f" {unit}" if unit else ""
    if abs_max is not None:
        return f"|{q}| {le} {fmt(abs_max)}{u}"
    if lo is not None and hi is not None:
        return f"{fmt(lo)} {le} {q} {le} {fmt(hi)}{u}"
    if lo is not None:
        return f"{q} {ge} {fmt(lo)}{u}"
    return f"{q} {le} {fmt(hi)}{u}"
