"""Configuring a freshly loaded JSBSim model as a plant asks, before it is placed and trimmed;
and the plant's stepping (frame time step, substeps, trim mode) checked.

The properties the plant reads and writes are checked to exist (the common ones, one
throttle an engine, the profile's throttle position and settings, the user's properties,
the cg and mass properties where asked); then the FDM's time step is set and, in this
order, the profile's settings, the user's properties, the cg (a fraction of cbar), the
mass (the change from the envelope's nominal mass added to its property, lb), the flaps and
gear commands and the spoilers and roll spoilers (0-1; a model without them refuses a
nonzero value) are written.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from autoland.errors import InputError, PlantError
from autoland.kernel import layout as L
from autoland.plants.jsbsim import properties as P
from autoland.plants.jsbsim.conditions import Configuration


@dataclass(frozen=True, slots=True)
class Configured:
    """The configured model: its node cache, whether it has ``fcs/bypass-lags``, its
    engines, and the configuration it is trimmed in (cg as a fraction of cbar, mass in lb,
    flaps, spoilers and roll spoilers 0-1; ``None``: the model's own)."""

    cache: P.NodeCache
    has_bypass_lags: bool
    n_engines: int
    cg_frac_cbar: float | None
    mass_lb: float | None
    flaps: float | None
    trim_spoiler: float
    roll_spoilers: float


def check_stepping(dt_s: float, trim_mode: int, substeps: int) -> None:
    """``InputError`` unless the plant's frame ``dt_s`` is in (0, 0.05] s, its ``trim_mode``
    0 (longitudinal) or 1 (full) and its ``substeps`` (FDM steps a frame) an integer 1-20."""
    if not (math.isfinite(dt_s) and 0.0 < dt_s <= 0.05):
        raise InputError(f"JSBSim time step must be in (0, 0.05] s, got {dt_s}")
    if trim_mode not in (0, 1):
        raise InputError(f"trim_mode must be 0 (longitudinal) or 1 (full), got {trim_mode}")
    if not (isinstance(substeps, int) and 1 <= substeps <= 20):
        raise InputError(f"substeps must be an integer 1-20, got {substeps!r}")


def mass_property(config: Configuration, envelope, label: str) -> P.Prop | None:
    """The writable property that carries a mass change (of ``config.mass_lb``, lb), or
    None (no mass asked); ``InputError`` if the envelope declares no mass range."""
    if config.mass_lb is None:
        return None
    rng = None if envelope is None else envelope.mass_lb
    if rng is None:
        raise InputError(f"{label} declares no mass range (envelope.yaml mass_lb): "
                         "its mass cannot be set")
    return P.Prop(rng.property, writable=True)


def set_if_modelled(pm, cache, prop: P.Prop, value: float, key: str, label: str) -> None:
    """Write a nonzero ``value`` (0-1) of ``plant.<key>`` to ``prop``; a model without that
    property is an input error (0 writes nothing)."""
    if not value:
        return
    if not pm.hasNode(prop.name):
        raise InputError(f"{label} has no {key.replace('_', ' ')} ({prop.name}): "
                         f"plant.{key} needs a model with them")
    cache.set(prop, value)


def configure(fdm, pm, profile, config: Configuration, envelope,
              properties: Mapping[str, float], fdm_dt_s: float, label: str) -> Configured:
    """Check and write ``config`` (and the ``profile``'s settings, the user's
    ``properties``, the FDM step ``fdm_dt_s`` in s) on the loaded ``fdm`` (``pm`` its
    property manager); see the module docstring."""
    has_bypass_lags = pm.hasNode(P.BYPASS_LAGS.name)
    n_engines = fdm.get_propulsion().get_num_engines()
    if n_engines < 1:
        raise PlantError(f"{label} has no engine: JSBSim's trimmer needs a throttle")
    if n_engines > L.MAX_ENGINES:
        raise PlantError(f"{label} has {n_engines} engines; the loop takes "
                         f"{L.MAX_ENGINES}")
    throttles = [P.indexed(P.THROTTLE_CMD_NORM, i) for i in range(n_engines)]
    needed = list(P.COMMON_WRITTEN) + list(P.COMMON_READ) + throttles + [profile.throttle_pos]
    needed += [prop for prop, _ in profile.settings]
    needed += [P.Prop(name, writable=True) for name in properties]
    cg_prop = profile.cg_prop
    env_cg = None if envelope is None else envelope.cg_frac_cbar
    if cg_prop is None and env_cg is not None and env_cg.property:
        cg_prop = P.Prop(env_cg.property, writable=True)
    cg = config.cg_frac_cbar if config.cg_frac_cbar is not None else profile.cg_default
    if config.cg_frac_cbar is not None and cg_prop is None:
        raise InputError(f"{label} has no cg property: cg cannot be set")
    if cg_prop is not None:
        needed.append(cg_prop)
    mass_prop = mass_property(config, envelope, label)
    if mass_prop is not None:
        needed.append(mass_prop)
    P.check_properties(fdm, needed, label)
    cache = P.NodeCache(fdm, label)
    fdm.set_dt(fdm_dt_s)
    for prop, value in profile.settings:
        cache.set(prop, value)
    for name, value in properties.items():
        cache.set(P.Prop(name, writable=True), value)
    if cg is not None and cg_prop is not None:
        cache.set(cg_prop, cg)
    if mass_prop is not None:
        extra_lb = config.mass_lb - envelope.mass_lb.nominal
        cache.set(mass_prop, cache.get(mass_prop) + extra_lb)
    flaps = config.flaps if config.flaps is not None else profile.flaps_default
    if flaps is not None:
        cache.set(P.FLAP_CMD_NORM, flaps)
    if config.gear_down is not None:
        cache.set(P.GEAR_CMD_NORM, 1.0 if config.gear_down else 0.0)
    trim_spoiler = config.spoilers or 0.0
    set_if_modelled(pm, cache, P.SPOILER_CMD_NORM, trim_spoiler, "spoilers", label)
    roll_spoilers = config.roll_spoilers or 0.0
    set_if_modelled(pm, cache, P.ROLL_SPOILER_GAIN, roll_spoilers, "roll_spoilers", label)
    return Configured(cache, has_bypass_lags, n_engines, cg, config.mass_lb, flaps,
                      trim_spoiler, roll_spoilers)
