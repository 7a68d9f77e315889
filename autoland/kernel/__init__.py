"""The closed loop, written once and compiled (numba): every piece of per-frame logic.

:mod:`~autoland.kernel.layout` declares the records (workspace, state, commands,
controllers, log row, events); :mod:`~autoland.kernel.controllers` is the switched fuzzy
PD controller and the PID, :mod:`~autoland.kernel.autopilot` and
:mod:`~autoland.kernel.lateral` the autopilot with its phases and flare (the throttle in
:mod:`~autoland.kernel.throttle`, the sink-rate flare in :mod:`~autoland.kernel.flare_sink`),
:mod:`~autoland.kernel.frame` the loop's logic (touchdown, bounces, log row, stop,
divergence), :mod:`~autoland.kernel.jsbsim` and :mod:`~autoland.kernel.linear` the plants'
states and commands, :mod:`~autoland.kernel.run` the frames the drivers call. With
``NUMBA_DISABLE_JIT=1`` the very same source runs as plain Python (for a debugger).

Numba caches each compiled function and checks only its own file's time stamp, so a
function that calls into another file would keep running the old callee after that file
changes. :func:`fresh_cache` (called when :mod:`autoland.kernel.run` is imported) flushes
every cached kernel function when any source compiled into them has changed since.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent
_SOURCES = (*sorted(_PACKAGE.glob("*.py")),
            _PACKAGE.parent / "fuzzy" / "flc.py",
            _PACKAGE.parent / "guidance" / "flare.py",
            _PACKAGE.parent / "guidance" / "glidepath.py")


def source_digest() -> str:
    """SHA-256 (hex) of every source compiled into the kernel."""
    h = hashlib.sha256()
    for path in _SOURCES:
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def fresh_cache(dispatchers) -> None:
    """Flush the numba cache of ``dispatchers`` (the kernel's compiled functions) when the
    kernel's sources differ from those they were cached from."""
    caches = [d._cache for d in dispatchers if getattr(d, "_cache", None) is not None]
    paths = {getattr(c, "cache_path", None) for c in caches} - {None}
    if not paths:
        return
    digest = source_digest()
    markers = [Path(p) / "autoland-kernel.digest" for p in paths]
    try:
        stale = any(not m.exists() or m.read_text() != digest for m in markers)
    except OSError:
        stale = True
    if not stale:
        return
    for cache in caches:
        cache.flush()
    for marker in markers:
        try:
            tmp = marker.with_name(f"{marker.name}.{os.getpid()}.tmp")
            tmp.write_text(digest)
            os.replace(tmp, marker)
        except OSError:
            pass
