"""JSBSim aircraft as plants of the closed loop: loading (:mod:`.loading`), configuring
(:mod:`.configuring`), placing and trimming (:mod:`.starting`, :mod:`.initial`), contacts
(:mod:`.contacts`), the binding to the compiled loop (:mod:`.binding`, :mod:`.nodes`), the
plant (:mod:`.plant`); the models' files
(:mod:`.files`), profiles (:mod:`.profiles`), properties (:mod:`.properties`),
linearizations (:mod:`.linearize`) and ground geometry (:mod:`.geometry`).

The names below are imported on first use, so that finding an aircraft's files (as a
scenario's validation does) does not import jsbsim.
"""

from __future__ import annotations

import importlib

_LAZY = {
    "JSBSimPlant": "autoland.plants.jsbsim.plant",
    "JSBSimInitialCondition": "autoland.plants.jsbsim.conditions",
    "Configuration": "autoland.plants.jsbsim.conditions",
    "ContactUnit": "autoland.plants.jsbsim.conditions",
    "AircraftProfile": "autoland.plants.jsbsim.profiles",
    "SurfaceMap": "autoland.plants.jsbsim.profiles",
    "PROFILES": "autoland.plants.jsbsim.profiles",
    "probe_profile": "autoland.plants.jsbsim.profiles",
    "jsbsim_messages": "autoland.plants.jsbsim.log",
}

__all__ = sorted(_LAZY)


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)
