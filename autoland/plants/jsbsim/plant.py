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

Reset: a fresh FDM each time (load, configure, place, trim, departures, air;
:mod:`~autoland.plants.jsbsim.configuring`, :mod:`~autoland.plants.jsbsim.starting`), so
nothing can leak from one run into the next.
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
from autoland.plants.jsbsim import properties as P
from autoland.plants.jsbsim.binding import bind_aircraft, bind_nodes, slot_nodes
from autoland.plants.jsbsim.conditions import Configuration, JSBSimInitialCondition
from autoland.plants.jsbsim.configuring import check_stepping, configure
from autoland.plants.jsbsim.contacts import find_contacts
from autoland.plants.jsbsim.files import planet_ellipsoid
from autoland.plants.jsbsim.loading import new_fdm
from autoland.plants.jsbsim.log import jsbsim_messages
from autoland.plants.jsbsim.profiles import PROFILES, AircraftProfile, probe_profile
from autoland.plants.jsbsim.starting import condition_text, place_and_trim, start_air
from autoland.plants.runway import Runway, RunwayFrame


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
        check_stepping(dt_s, trim_mode, substeps)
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
        if self._given_profile is None:
            self._given_profile = probe_profile(fdm, self.label)
        self.profile = profile = self._given_profile
        pm = fdm.get_property_manager()
        cfg = configure(fdm, pm, profile, self.config, self.envelope, self._user_properties,
                        self.fdm_dt_s, self.label)
        self.fdm, self._cache = fdm, cfg.cache
        self.has_bypass_lags, self.n_engines = cfg.has_bypass_lags, cfg.n_engines
        self.cg_frac_cbar, self.mass_lb, self.flaps = cfg.cg_frac_cbar, cfg.mass_lb, cfg.flaps
        self.trim_spoiler, self.roll_spoilers = cfg.trim_spoiler, cfg.roll_spoilers
        started = place_and_trim(fdm, cfg.cache, self.label, self.ic, self.runway, self.frame,
                                 self.environment, self.ellipsoid, self.trim_mode, profile,
                                 self.config.gear_down, cfg)
        self.x0_ft, self.crab_rad = started.x0_ft, started.crab_rad
        self.trim_vt_fps, self.trim_gamma_rad = started.trim_vt_fps, started.trim_gamma_rad
        trimmed = started.trimmed
        self.trim, self.trim_controls = trimmed.trim, trimmed.controls
        self.trim_surface_elevator_deg = trimmed.surface_elevator_deg
        self.trim_phi_rad, self.trim_beta_rad = trimmed.phi_rad, trimmed.beta_rad
        self.elevator_limits_deg = profile.elevator.travel_deg
        self.elevator_tau_s = profile.elevator_tau_s
        self.elevator_rate_limit_dps = profile.elevator_rate_limit_dps
        start_air(cfg.cache, self.environment.turbulence)
        self.contacts = find_contacts(fdm, cfg.cache)
        self.contact_units = self.contacts.units
        self.main_gear = self.contacts.main_gear
        self._has_spoiler = pm.hasNode(P.SPOILER_CMD_NORM.name)
        self._nodes = slot_nodes(fdm, cfg.cache, profile, self.n_engines, self.contacts,
                                 self._has_spoiler)
        self._k = 0
        self._fresh = True

    def condition_text(self) -> str:
        """The trim condition in words (airspeed, flight-path angle, height, configuration)."""
        return condition_text(self.label, self.ic, self.config.gear_down, self.flaps,
                              self.trim_spoiler, self.roll_spoilers, self.cg_frac_cbar,
                              self.mass_lb)

    # --- the compiled loop's binding ------------------------------------------------------
    def bind(self, w):
        """Bind this (reset) aircraft to workspace ``w`` (one record): its nodes, constants,
        air and servo; returns the Python stand-in for the kernel's node access, or None
        where the kernel reads and writes the nodes itself."""
        bind_aircraft(w[0], self.n_engines, self._has_spoiler, self.profile, self.frame,
                      self.flown_runway, self.contacts, self.environment, self.dt_s,
                      self.elevator_limits_deg, self.elevator_tau_s,
                      self.elevator_rate_limit_dps)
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
