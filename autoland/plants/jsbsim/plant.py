"""Any JSBSim aircraft as a fixed-step plant of the closed loop.

``JSBSimPlant("transport")`` and ``JSBSimPlant("f16")`` load the project's models from
``<project>/aircraft``; ``JSBSimPlant("737", stock=True)`` a model shipped with the
jsbsim package (the choice is explicit: the project's "f16" shadows the stock one). Each
aircraft has an :class:`~autoland.plants.jsbsim.profiles.AircraftProfile` (surface gains
and travel, servo, throttle position, cg property, default configuration): written for
the project's and some stock models, measured from the flight control for any other.

Commands: ``Controls.elevator_deg`` (aileron, rudder) is the absolute surface command in
degrees, written as ``fcs/elevator-cmd-norm`` = deg / gain (the gain of the side it is
on) after clipping to the travel; the throttle (0-1) goes to every engine.
``State.elevator_deg`` is the surface position (after the servo). The stock f16 flies
with ``fcs/fbw-override = 1`` (its pitch g-command loop bypassed).

Reset: a fresh FDM each time (load, place, trim, departures, air;
:mod:`~autoland.plants.jsbsim.initial`), so nothing can leak from one run into the next.
The state is formed, and the commands written, by the compiled loop
(:mod:`autoland.kernel.jsbsim`) on the plant's bound nodes
(:mod:`~autoland.plants.jsbsim.binding`), in :meth:`step` as in the fast loop
(:meth:`bind`); ``t_s`` is the steps x ``dt_s`` (``substeps`` FDM steps each).

Elevation: JSBSim's terrain is at sea level and the runway's elevation is flown in the air
(:mod:`~autoland.plants.jsbsim.atmosphere`: JSBSim's turbulence reads the altitude above sea
level); :attr:`runway` is the scenario's, :attr:`flown_runway` JSBSim's.

Contacts: :attr:`wow` gives the weight on wheels of each gear unit, :attr:`main_gear`
their indices (the gears off the centreline); :attr:`crashed` latches when any structure
contact (tail bumper, wing tip, nacelle...) touches, :attr:`crash_contacts` says which.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path

from autoland.aircraft import aircraft_file
from autoland.envelope import envelope_of
from autoland.environment import STILL_AIR, Environment
from autoland.errors import InputError, PlantError
from autoland.kernel import layout as L
from autoland.kernel import run as K
from autoland.kernel.events import recorded
from autoland.plants.base import Controls, State, controls_to_record, state_from_record
from autoland.plants.jsbsim import initial
from autoland.plants.jsbsim import properties as P
from autoland.plants.jsbsim.atmosphere import raise_the_air
from autoland.plants.jsbsim.binding import (
    bind_air,
    bind_contacts,
    bind_frame,
    bind_nodes,
    bind_surfaces,
    slot_nodes,
)
from autoland.plants.jsbsim.conditions import Configuration, JSBSimInitialCondition
from autoland.plants.jsbsim.contacts import find_contacts
from autoland.plants.jsbsim.files import planet_ellipsoid
from autoland.plants.jsbsim.loading import new_fdm
from autoland.plants.jsbsim.log import jsbsim_messages
from autoland.plants.jsbsim.profiles import PROFILES, AircraftProfile, probe_profile
from autoland.plants.runway import Runway, RunwayFrame, x_on_glide_path_ft


class JSBSimPlant:
    """A JSBSim aircraft as a Plant (see the module docstring)."""

    def __init__(self, aircraft: str = "transport", *, stock: bool = False,
                 runway: Runway | None = None,
                 ic: JSBSimInitialCondition | None = None,
                 config: Configuration | None = None,
                 dt_s: float = 1.0 / 120.0,
                 trim_mode: int = 1,
                 profile: AircraftProfile | None = None,
                 properties: Mapping[str, float] | None = None,
                 environment: Environment = STILL_AIR,
                 substeps: int = 1,
                 aircraft_dir=None) -> None:
        if not (math.isfinite(dt_s) and 0.0 < dt_s <= 0.05):
            raise InputError(f"JSBSim time step must be in (0, 0.05] s, got {dt_s}")
        if trim_mode not in (0, 1):
            raise InputError(f"trim_mode must be 0 (longitudinal) or 1 (full), got {trim_mode}")
        if not (isinstance(substeps, int) and 1 <= substeps <= 20):
            raise InputError(f"substeps must be an integer 1-20, got {substeps!r}")
        self.aircraft, self.stock = aircraft, bool(stock)
        self.aircraft_dir = None if aircraft_dir is None else Path(aircraft_dir).resolve()
        if self.aircraft_dir is not None and self.stock:
            raise InputError("a model from aircraft_dir is not a stock model: give one or "
                             "the other")
        self.model_file = aircraft_file(aircraft, self.stock, self.aircraft_dir)
        self.envelope = envelope_of(self.model_file)
        self.runway = runway if runway is not None else Runway()
        self.ic = ic if ic is not None else JSBSimInitialCondition()
        self.config = config if config is not None else Configuration()
        self.dt_s = float(dt_s)
        self.substeps = substeps
        self.fdm_dt_s = self.dt_s / substeps
        self.trim_mode = trim_mode
        self._user_properties = dict(properties or {})
        self.environment = environment
        self.ellipsoid = planet_ellipsoid(self.model_file)
        # JSBSim's runway is at sea level; its elevation is in the air (plants.jsbsim.atmosphere)
        self.flown_runway = replace(self.runway, elevation_ft=0.0)
        self.frame = RunwayFrame(self.flown_runway, self.ellipsoid)
        self._given_profile = profile if profile is not None or self.aircraft_dir is not None \
            else PROFILES.get((aircraft, self.stock))
        self.fdm = None
        self._fresh = False
        self._w = L.new_workspace()
        self._cur, self._cmd = L.floats(self._w, "cur"), L.floats(self._w, "cmd")
        self._actuate = K.entry(K.jsbsim_actuate, self._w, 0)
        self._observe_frame = K.entry(K.jsbsim_observe, self._w, 0)
        self._build()

    # --- what it is -------------------------------------------------------------------
    @property
    def label(self) -> str:
        """The aircraft as named in messages ("transport", "stock 737", "mybird from
        /models")."""
        if self.aircraft_dir is not None:
            return f"{self.aircraft} from {self.aircraft_dir}"
        return f"{'stock ' if self.stock else ''}{self.aircraft}"

    @property
    def runway_surface(self) -> tuple[float, float, float]:
        """``(length_ft, half_width_ft, half_track_ft)``: the paved surface past the
        threshold and half the main gear's track, for the loop's runway-excursion test."""
        track = max((abs(p[1]) for p in self.contacts.main_body_ft), default=0.0)
        return self.runway.length_ft, 0.5 * self.runway.width_ft, track

    @property
    def rudder_travel_deg(self) -> float:
        """The rudder's largest deflection either way (deg)."""
        return max(abs(d) for d in self.profile.rudder.travel_deg)

    @property
    def wow(self) -> tuple[bool, ...]:
        """Weight on wheels of each gear (BOGEY) unit, in unit order."""
        return tuple(self._cache.get(P.indexed(P.GEAR_WOW, u.index)) > 0.5
                     for u in self.contact_units if u.kind == "gear")

    @property
    def crash_contacts(self) -> tuple[int, ...]:
        """Indices of the structure contacts that have touched since the last reset."""
        touched = self._w[0].jsb.touched
        return tuple(n for i, n in enumerate(self.contacts.structure) if touched[i] != 0.0)

    @property
    def events(self) -> list:
        """What the plant raised on its own since the last reset, stepped by :meth:`step`
        (a gust's start), as ``(name, t_s, cause)``; a loop that binds the plant records
        them itself."""
        return recorded(self._w)

    @property
    def crashed(self) -> bool:
        """True once any structure contact has touched the ground since the last reset."""
        return bool(self.crash_contacts)

    # --- building -----------------------------------------------------------------------
    def _build(self) -> None:
        """Load a fresh FDM, trim it, apply the departures, bind it."""
        fdm, self.n_outputs_disabled = new_fdm(self.aircraft, self.stock, self.model_file,
                                               self.label, self.aircraft_dir)
        profile = self._given_profile
        if profile is None:
            profile = probe_profile(fdm, self.label)
            self._given_profile = profile
        self.profile = profile
        pm = fdm.get_property_manager()
        self.has_bypass_lags = pm.hasNode(P.BYPASS_LAGS.name)
        n_engines = fdm.get_propulsion().get_num_engines()
        if n_engines < 1:
            raise PlantError(f"{self.label} has no engine: JSBSim's trimmer needs a throttle")
        if n_engines > L.MAX_ENGINES:
            raise PlantError(f"{self.label} has {n_engines} engines; the loop takes "
                             f"{L.MAX_ENGINES}")
        self.n_engines = n_engines
        throttles = [P.indexed(P.THROTTLE_CMD_NORM, i) for i in range(n_engines)]
        needed = list(P.COMMON_WRITTEN) + list(P.COMMON_READ) + throttles + [profile.throttle_pos]
        needed += [prop for prop, _ in profile.settings]
        needed += [P.Prop(name, writable=True) for name in self._user_properties]
        cg_prop = profile.cg_prop
        env_cg = None if self.envelope is None else self.envelope.cg_frac_cbar
        if cg_prop is None and env_cg is not None and env_cg.property:
            cg_prop = P.Prop(env_cg.property, writable=True)
        cg = self.config.cg_frac_cbar if self.config.cg_frac_cbar is not None \
            else profile.cg_default
        if self.config.cg_frac_cbar is not None and cg_prop is None:
            raise InputError(f"{self.label} has no cg property: cg cannot be set")
        if cg_prop is not None:
            needed.append(cg_prop)
        mass_prop = self._mass_property()
        if mass_prop is not None:
            needed.append(mass_prop)
        P.check_properties(fdm, needed, self.label)
        cache = P.NodeCache(fdm, self.label)
        self.fdm, self._cache = fdm, cache
        fdm.set_dt(self.fdm_dt_s)
        for prop, value in profile.settings:
            cache.set(prop, value)
        for name, value in self._user_properties.items():
            cache.set(P.Prop(name, writable=True), value)
        if cg is not None and cg_prop is not None:
            cache.set(cg_prop, cg)
        self.cg_frac_cbar = cg
        if mass_prop is not None:
            extra_lb = self.config.mass_lb - self.envelope.mass_lb.nominal
            cache.set(mass_prop, cache.get(mass_prop) + extra_lb)
        self.mass_lb = self.config.mass_lb
        flaps = self.config.flaps if self.config.flaps is not None else profile.flaps_default
        self.flaps = flaps
        if flaps is not None:
            cache.set(P.FLAP_CMD_NORM, flaps)
        if self.config.gear_down is not None:
            cache.set(P.GEAR_CMD_NORM, 1.0 if self.config.gear_down else 0.0)
        self.trim_spoiler = self.config.spoilers or 0.0
        self._set_if_modelled(pm, cache, P.SPOILER_CMD_NORM, self.trim_spoiler, "spoilers")
        self.roll_spoilers = self.config.roll_spoilers or 0.0
        self._set_if_modelled(pm, cache, P.ROLL_SPOILER_GAIN, self.roll_spoilers,
                              "roll_spoilers")
        self._place_and_trim(fdm, cache)
        self._start_air(cache)
        self.contacts = find_contacts(fdm, cache)
        self.contact_units = self.contacts.units
        self.main_gear = self.contacts.main_gear
        self._has_spoiler = pm.hasNode(P.SPOILER_CMD_NORM.name)
        self._nodes = slot_nodes(fdm, cache, profile, n_engines, self.contacts,
                                 self._has_spoiler)
        self._k = 0
        self._fresh = True

    def _set_if_modelled(self, pm, cache, prop, value: float, key: str) -> None:
        """Write a nonzero ``value`` of ``plant.<key>`` to ``prop``; a model without that
        property is an input error (0 writes nothing)."""
        if not value:
            return
        if not pm.hasNode(prop.name):
            raise InputError(f"{self.label} has no {key.replace('_', ' ')} ({prop.name}): "
                             f"plant.{key} needs a model with them")
        cache.set(prop, value)

    def _mass_property(self):
        """The writable property that carries a mass change, or None (no mass asked)."""
        if self.config.mass_lb is None:
            return None
        rng = None if self.envelope is None else self.envelope.mass_lb
        if rng is None:
            raise InputError(f"{self.label} declares no mass range (envelope.yaml mass_lb): "
                             "its mass cannot be set")
        return P.Prop(rng.property, writable=True)

    def _place_and_trim(self, fdm, cache) -> None:
        ic, wind = self.ic, self.environment.wind
        x_ft = ic.x_ft if ic.x_ft is not None else x_on_glide_path_ft(
            self.runway, ic.h_ft - ic.d_ft / math.cos(self.runway.glide_slope_rad))
        self.x0_ft = x_ft
        lat, lon = self.frame.latlon_rad(x_ft, ic.y_ft)
        initial.set_position(cache, 0.0, lat, lon, ic.h_ft)
        raise_the_air(cache, self.runway.elevation_ft, self.environment.isa_dev_k)
        if ic.kcas is not None:
            cache.set(P.IC_VC_KTS, ic.kcas)         # JSBSim's atmosphere at the IC gives vt
            self.trim_vt_fps = cache.get(P.IC_VT_FPS)
        else:
            cache.set(P.IC_VT_FPS, ic.vt_fps)
            self.trim_vt_fps = ic.vt_fps
        head = initial.initial_headwind_fps(wind, ic.h_ft, self.runway.heading_deg)
        self.trim_gamma_rad = initial.air_gamma_rad(self.trim_vt_fps, ic.gamma_rad, head)
        cache.set(P.IC_GAMMA_RAD, self.trim_gamma_rad)
        cache.set(P.IC_PSI_TRUE_RAD, self.frame.true_heading_rad(0.0, lat, lon))
        for prop in (P.IC_PHI_RAD, P.IC_BETA_RAD, P.IC_P_RPS, P.IC_Q_RPS, P.IC_R_RPS):
            cache.set(prop, 0.0)
        cache.set(P.SET_RUNNING, -1.0)
        initial.run_ic(fdm, self.label, "initial condition")
        initial.check_planet(cache, self.ellipsoid, self.label)
        initial.trim(fdm, cache, self.trim_mode, self.condition_text(), self.trim_vt_fps,
                     self.trim_gamma_rad)
        initial.check_configuration(fdm, cache, self.label, self.flaps, self.config.gear_down,
                                    self.cg_frac_cbar, self.profile.cg_prop is P.CG_FRAC_CBAR,
                                    self.trim_spoiler)
        if self.mass_lb is not None:
            initial.check_mass(cache, self.label, self.mass_lb)
        initial.fold_trims(cache)
        trimmed = initial.record_trim(cache, self.profile)
        self.trim, self.trim_controls = trimmed.trim, trimmed.controls
        self.trim_surface_elevator_deg = trimmed.surface_elevator_deg
        self.trim_phi_rad, self.trim_beta_rad = trimmed.phi_rad, trimmed.beta_rad
        prof = self.profile
        self.elevator_limits_deg = prof.elevator.travel_deg
        self.elevator_tau_s = prof.elevator_tau_s
        self.elevator_rate_limit_dps = prof.elevator_rate_limit_dps
        self.crab_rad = 0.0
        if not wind.calm and ic.crab_into_wind:
            self.crab_rad = initial.wind_correction_rad(wind, ic.h_ft, self.runway.heading_deg,
                                                        self.trim_vt_fps, self.trim_gamma_rad)
        if ic.has_departures or not wind.calm:
            initial.apply_departures(fdm, cache, self.label, ic, trimmed, self.frame,
                                     0.0, lat, lon,
                                     wind.ned_fps(ic.h_ft), not wind.calm, self.crab_rad)

    def _start_air(self, cache) -> None:
        """Turbulence on (after the trim) with its seed."""
        turb = self.environment.turbulence
        if turb.active:
            cache.set(P.RANDOM_SEED, float(turb.seed))
            cache.set(P.TURB_TYPE, float(turb.type_code))
            cache.set(P.TURB_W20_FPS, turb.wind_at_20ft_fps)
            cache.set(P.TURB_SEVERITY, float(turb.severity_index))

    def condition_text(self) -> str:
        """The trim condition in words (airspeed, flight-path angle, height, configuration)."""
        ic, cfg = self.ic, self.config
        gear = {True: "gear down", False: "gear up", None: "gear as modelled"}[cfg.gear_down]
        speed = f"{ic.kcas:g} KCAS" if ic.kcas is not None else f"vt {ic.vt_fps:g} ft/s"
        parts = [f"{self.label} at {speed}, gamma {math.degrees(ic.gamma_rad):.2f} "
                 f"deg, h {ic.h_ft:g} ft above the runway", gear]
        if self.flaps is not None:
            parts.append(f"flaps {self.flaps:g}")
        if self.trim_spoiler:
            parts.append(f"spoilers {self.trim_spoiler:g}")
        if self.roll_spoilers:
            parts.append(f"roll spoilers {self.roll_spoilers:g}")
        if self.cg_frac_cbar is not None:
            parts.append(f"cg {self.cg_frac_cbar:g} cbar")
        if self.mass_lb is not None:
            parts.append(f"mass {self.mass_lb:,.0f} lb")
        return ", ".join(parts)

    # --- the compiled loop's binding ------------------------------------------------------
    def bind(self, w):
        """Bind this (reset) aircraft to workspace ``w`` (one record): its nodes, constants,
        air and servo; returns the Python stand-in for the kernel's node access, or None
        where the kernel reads and writes the nodes itself."""
        r = w[0]
        j = r.jsb
        r.loop.plant = L.PLANT_JSBSIM
        j.n_engines = self.n_engines
        j.has_spoiler = 1.0 if self._has_spoiler else 0.0
        j.throttle_scale = self.profile.throttle_pos_scale
        bind_frame(j, self.frame, self.flown_runway)
        bind_surfaces(j, self.profile)
        bind_contacts(j, self.contacts)
        bind_air(j, self.environment, self.dt_s)
        j.braking = 0.0
        j.touched[:] = 0.0
        sv = r.servo
        sv.elevator_lo_deg, sv.elevator_hi_deg = self.elevator_limits_deg
        sv.elevator_tau_s = self.elevator_tau_s
        sv.elevator_rate_limit_dps = self.elevator_rate_limit_dps
        r.loop.dt_s = self.dt_s
        return bind_nodes(w, self.fdm, self._nodes)

    def advance(self) -> bool:
        """Step the FDM one frame (``substeps`` steps); False if JSBSim stopped."""
        run = self.fdm.run
        ok = run()
        for _ in range(self.substeps - 1):
            ok = run() and ok
        return ok

    def stepper(self):
        """The fastest callable that does :meth:`advance` (``fdm.run`` itself for one
        substep)."""
        return self.fdm.run if self.substeps == 1 else self.advance

    def stopped_error(self, k: int) -> PlantError:
        """The error of JSBSim stopping at frame ``k``."""
        return PlantError(f"{self.label}: JSBSim stopped at t = {k * self.dt_s:.3f} s "
                          f"(run() returned False): {'; '.join(jsbsim_messages(4)[-3:])}")

    # --- Plant protocol -------------------------------------------------------------------
    def reset(self) -> State:
        """Load a fresh FDM (unless the constructor's has not been stepped yet), trim,
        apply the departures and return the initial state."""
        if not self._fresh:
            self._build()
        self._fresh = False
        self._k = 0
        self._w[0].loop.n_events = 0.0
        self._access = self.bind(self._w)
        return self._observe()

    def step(self, controls: Controls) -> State:
        """Hold ``controls`` (absolute, clipped to the travel and 0-1) for one ``dt_s``."""
        controls_to_record(controls, self._cmd)
        why = self._actuate(self._w, self._k)
        if why == L.WHY_NAN_THROTTLE:
            raise PlantError(f"{self.label}: throttle command is NaN at frame {self._k}")
        if self._access is not None:
            self._access.after(self._w)
        self._fresh = False
        if not self.advance():
            raise self.stopped_error(self._k)
        self._k += 1
        return self._observe()

    def _observe(self) -> State:
        if self._access is not None:
            self._access.before(self._w)
        why = self._observe_frame(self._w, self._k)
        if why == L.WHY_PLANT_NONFINITE:
            raise PlantError(f"{self.label}: the JSBSim state became non-finite at t = "
                             f"{self._k * self.dt_s:.3f} s")
        if why == L.WHY_SIDESLIP:
            raise PlantError(f"{self.label}: the sideslip became infinite at t = "
                             f"{self._k * self.dt_s:.3f} s")
        return state_from_record(self._cur)

    @property
    def h_cg_ft(self) -> float:
        """The cg's height above the runway at the last state (ft)."""
        return float(self._w[0].jsb.h_cg_ft)

    def read_property(self, name: str) -> float:
        """Read any JSBSim property of the current model (for diagnostics)."""
        if not self.fdm.get_property_manager().hasNode(name):
            raise PlantError(f"{self.label} has no property {name}")
        return self.fdm[name]
