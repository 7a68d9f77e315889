"""Turn a ``Scenario`` into a plant, an autopilot and specs, and fly it."""

from __future__ import annotations

import math
from collections.abc import Callable

from autoland.control.autopilot import (
    DEROTATION_RATE_RPS,
    HANDOVER_S,
    FuzzyLoop,
    PaperAutopilot,
    PIDLoop,
)
from autoland.environment import KT_TO_FPS
from autoland.errors import PlantError
from autoland.fuzzy import PAPER_RULES, FuzzyPD, parse_rules
from autoland.guidance.flare import ExponentialFlare
from autoland.kernel.layout import YAW_MODES
from autoland.plants.linear import LinearInitialCondition, LinearTransport
from autoland.scenario.flcs import scenario_flcs
from autoland.scenario.flight import DEFAULT_DT_S
from autoland.scenario.keys import value_at
from autoland.scenario.model import FLCConfig, Scenario
from autoland.sim.loop import run_loop
from autoland.sim.result import RunResult, empty_timeseries
from autoland.specs import Spec, evaluate

LINEAR_DT_S = DEFAULT_DT_S["linear"]
JSBSIM_DT_S = DEFAULT_DT_S["jsbsim"]


def build_plant(sc: Scenario, dt_s: float | None = None):
    """The plant of ``sc`` (time step ``dt_s`` overriding the scenario's)."""
    ic = sc.initial
    dt_s = dt_s if dt_s is not None else sc.sim.dt_s
    if sc.plant.kind == "jsbsim":
        return _jsbsim_plant(sc, dt_s if dt_s is not None else JSBSIM_DT_S)
    return LinearTransport(
        dt_s=dt_s if dt_s is not None else LINEAR_DT_S,
        ic=LinearInitialCondition(
            dvt_fps=ic.dvt_fps,
            alpha_rad=ic.alpha_rad,
            theta_rad=ic.theta_rad,
            q_rps=ic.q_rps,
            h_ft=ic.h_ft,
            d_ft=ic.d_ft,
        ),
        gamma_d_rad=sc.guidance.gamma_d_rad,
        density_ref_ft=sc.plant.density_ref_ft,
    )


def _jsbsim_plant(sc: Scenario, dt_s: float):
    from autoland.plants.jsbsim.conditions import Configuration, JSBSimInitialCondition
    from autoland.plants.jsbsim.plant import JSBSimPlant
    from autoland.plants.runway import Runway

    rw, ic, pl = sc.runway, sc.initial, sc.plant
    runway = Runway(threshold_lat_deg=rw.threshold_lat_deg, threshold_lon_deg=rw.threshold_lon_deg,
                    heading_deg=rw.heading_deg, elevation_ft=rw.elevation_ft,
                    glide_slope_rad=sc.guidance.gamma_d_rad, gpip_ft=rw.gpip_ft,
                    length_ft=rw.length_ft, width_ft=rw.width_ft)
    jic = JSBSimInitialCondition(
        x_ft=ic.x_ft, d_ft=ic.d_ft, y_ft=ic.y_ft, h_ft=ic.h_ft, vt_fps=ic.tas_fps,
        kcas=ic.kcas,
        gamma_rad=ic.gamma_rad,
        dvt_fps=ic.dvt_fps, alpha_rad=ic.alpha_rad, theta_rad=ic.theta_rad, phi_rad=ic.phi_rad,
        psi_rad=ic.psi_rad, p_rps=ic.p_rps, q_rps=ic.q_rps, r_rps=ic.r_rps,
        crab_into_wind=ic.crab_into_wind)
    config = Configuration(gear_down=pl.gear_down, flaps=pl.flaps, cg_frac_cbar=pl.cg_frac_cbar,
                           mass_lb=pl.mass_lb, spoilers=pl.spoilers,
                           roll_spoilers=pl.roll_spoilers)
    return JSBSimPlant(pl.aircraft, stock=pl.stock, runway=runway, ic=jic, config=config,
                       dt_s=dt_s, environment=environment_of(sc),
                       substeps=sc.sim.fdm_substeps, aircraft_dir=pl.aircraft_dir)


def environment_of(sc: Scenario):
    """The scenario's ``environment`` section in the plant's units (ft/s, s, deg)."""
    from autoland.environment import (
        SEVERITY,
        CosineGust,
        Environment,
        Turbulence,
        WindProfile,
    )

    env = sc.environment
    w = env.wind
    heading = sc.runway.heading_deg

    def true_deg(from_deg: float, relative_to: str) -> float:
        return (from_deg + heading) % 360.0 if relative_to == "runway" else from_deg

    speed_kt, from_deg, relative_to = w.polar()
    wind = WindProfile(
        speed_fps=speed_kt * KT_TO_FPS, from_deg=true_deg(from_deg, relative_to),
        reference_height_ft=w.reference_height_ft, shear=w.shear, roughness_ft=w.roughness_ft,
        exponent=w.exponent,
        table=tuple((h, v * KT_TO_FPS, true_deg(d, w.relative_to)) for h, v, d in
                    (w.table or ())))
    gusts = []
    for g in env.all_gusts():
        g_speed_kt, g_from_deg, g_relative, g_vertical_kt = g.components()
        gusts.append(CosineGust(start_s=g.start_s, rise_s=g.rise_s, hold_s=g.hold_s,
                                fall_s=g.fall_s if g.fall_s is not None else g.rise_s,
                                horizontal_fps=g_speed_kt * KT_TO_FPS,
                                from_deg=true_deg(g_from_deg, g_relative),
                                vertical_fps=g_vertical_kt * KT_TO_FPS,
                                at_height_ft=g.at_height_ft, at_x_ft=g.at_x_ft))
    t = env.turbulence
    w20_kt, poe = SEVERITY[t.severity]
    turbulence = Turbulence(
        model=t.model, seed=t.seed, severity_index=poe,
        wind_at_20ft_fps=(t.wind_at_20ft_kt if t.wind_at_20ft_kt is not None else w20_kt)
        * KT_TO_FPS)
    return Environment(wind=wind, gusts=tuple(gusts), turbulence=turbulence,
                       isa_dev_k=env.isa_dev_c)


def _loop(ap, name: str, cfg: FLCConfig, rules, scale: float) -> FuzzyLoop | PIDLoop:
    if ap.controller == "pid":
        p = value_at(ap.pid, name)
        return PIDLoop(p.kp * scale, p.ki * scale, p.kd * scale, p.u_max * scale)
    s = cfg.schedule()
    return FuzzyLoop(FuzzyPD(s.s1_e, s.s1_edot, cfg.su * scale, levels=ap.levels, rules=rules),
                     s, cfg.ki * scale, (cfg.i_max or 0.0) * scale)


def _autobrake(ab, runway_length_ft: float) -> dict:
    """The autobrake's kernel parameters (``ab`` an AutobrakeConfig or None)."""
    if ab is None:
        return {"has_autobrake": False, "autobrake_decel_fps2": 0.0,
                "autobrake_stop_x_ft": math.inf, "autobrake_brake_max": 0.0,
                "autobrake_kp": 0.0, "autobrake_ki": 0.0}
    stop_x = math.inf if ab.stop_margin_ft is None else runway_length_ft - ab.stop_margin_ft
    return {"has_autobrake": True, "autobrake_decel_fps2": ab.decel_fps2,
            "autobrake_stop_x_ft": stop_x, "autobrake_brake_max": ab.brake_max,
            "autobrake_kp": ab.kp_per_fps2, "autobrake_ki": ab.ki_per_fps3}


def build_autopilot(sc: Scenario, plant, su_scale: dict[str, float] | None = None
                    ) -> PaperAutopilot:
    """The paper's autopilot of ``sc`` for ``plant``; ``su_scale`` multiplies the output
    scaling factor of the named FLCs (``"glide.pitch"``, ``"speed"``...), for robustness
    checks; with ``controller: pid`` each loop is the PID of the same name (``su_scale``
    then multiplies its gains and output limit: its output)."""
    ap, g = sc.autopilot, sc.guidance
    scale = su_scale or {}
    rules = PAPER_RULES if ap.rules is None else parse_rules(ap.rules)
    loops = {name: _loop(ap, name, cfg, rules, scale.get(name, 1.0))
             for name, (cfg, _) in scenario_flcs(sc).items()}
    trim = plant.trim
    kcas = ap.kcas_cmd
    if kcas is None and ap.vt_cmd_fps is None and sc.plant.kind == "jsbsim":
        kcas = sc.initial.kcas                 # trimmed at a calibrated speed: hold it
    if kcas is not None:
        vt_cmd = kcas * KT_TO_FPS
    else:
        vt_cmd = ap.vt_cmd_fps if ap.vt_cmd_fps is not None else trim.vt_fps
    fl = g.flare
    tau = 1.0
    if fl is not None:
        tau = fl.tau_s or ExponentialFlare.tau_for(fl.height_ft, vt_cmd, g.gamma_d_rad)
    lat_trim = getattr(plant, "trim_controls", None)
    ail = lat_trim.aileron_deg if lat_trim is not None else 0.0
    rud = lat_trim.rudder_deg if lat_trim is not None else 0.0
    ro, lat = g.rollout, ap.lateral
    params = {
        "trim_elevator_deg": trim.elevator_deg, "trim_throttle": trim.throttle,
        "trim_alpha_rad": trim.alpha_rad, "gamma_d_rad": g.gamma_d_rad, "vt_cmd_fps": vt_cmd,
        "capture_d_ft": ap.capture_d_ft, "capture_gamma_rad": ap.capture_gamma_rad,
        "capture_dwell_s": ap.capture_dwell_s,
        "start_in_flare": g.start_in == "flare", "has_flare": fl is not None,
        "flare_h0_ft": fl.height_ft if fl is not None else 0.0, "flare_tau_s": tau,
        "flare_aim_ft": fl.aim_ft if fl is not None else 0.0,
        "has_flare_ctl": ap.flare is not None,
        "alpha_ref_entry": ap.flare_alpha_ref == "entry",
        "flare_elevator_filter_s": ap.flare_elevator_filter_s,
        "flare_rate_height": fl is not None and fl.rate_from == "height",
        "aileron_deg": ail, "rudder_deg": rud,
        "derotation_rps": math.radians(ro.derotation_deg_s) if ro is not None
        and ro.derotation_deg_s is not None else DEROTATION_RATE_RPS, "handover_s": HANDOVER_S,
        "has_rollout": ro is not None, "rollout_brake": ro.brake if ro is not None else 0.0,
        "rollout_track_gain": ro.track_gain if ro is not None else 1.0,
        "rollout_rudder_gain": ro.rudder_gain if ro is not None else 1.0,
        "rollout_align_main": ro is not None and ro.lateral_from == "main_gear",
        "rollout_stop_fps": ro.stop_speed_kt * KT_TO_FPS if ro is not None else 0.0,
        **_autobrake(ro.autobrake if ro is not None else None, sc.runway.length_ft),
        "steer_per_rudder_deg": (1.0 / plant.rudder_travel_deg
                                 if ro is not None else 0.0),
        "has_lateral": lat is not None,
        "has_localizer": lat is not None and lat.localizer is not None,
        "yaw_mode": float(YAW_MODES.index(lat.yaw_on)) if lat is not None else 0.0,
        "lateral_aileron_trim_deg": ail, "lateral_rudder_trim_deg": rud,
        "lateral_dt_s": plant.dt_s,
        "speed_on_cas": kcas is not None,
        "glide_attitude": ap.path_loop == "attitude",
        "path_gain_height_ft": ap.path_gain_height_ft
        if ap.path_gain_height_ft is not None else -1.0,
        "flare_sink_law": fl is not None and fl.law == "sink_rate",
        "flare_early_max_ft": fl.early_entry_max_ft if fl is not None
        and fl.early_entry_max_ft is not None else -1.0,
        "flare_pitch_min_rad": math.radians(fl.pitch_min_deg) if fl is not None
        and fl.pitch_min_deg is not None else -math.inf,
        "flare_pitch_min_entry_rad": math.radians(fl.pitch_min_entry_deg) if fl is not None
        and fl.pitch_min_entry_deg is not None else -math.inf,
        "flare_pitch_max_rad": math.radians(fl.pitch_max_deg) if fl is not None
        and fl.pitch_max_deg is not None else math.inf,
        "flare_feedforward": fl is not None and fl.feedforward,
        "flare_hold_pitch_min_rad": math.radians(fl.hold_pitch_min_deg) if fl is not None
        and fl.hold_pitch_min_deg is not None else -math.inf,
        "flare_vg_ref_fps": fl.ground_speed_ref_kt * KT_TO_FPS if fl is not None
        and fl.ground_speed_ref_kt is not None else -1.0,
        "flare_hold_height_ft": fl.hold_height_ft if fl is not None
        and fl.hold_height_ft is not None else -1.0,
        "retard_height_ft": fl.retard_height_ft if fl is not None
        and fl.retard_height_ft is not None else -1.0,
        "retard_s": fl.retard_s if fl is not None else 0.0,
        "retard_floor_fps": fl.retard_floor_kt * KT_TO_FPS if fl is not None
        and fl.retard_floor_kt is not None else math.inf,
        "elevator_rate_max_dps": ap.elevator_rate_max_dps
        if ap.elevator_rate_max_dps is not None else math.inf,
        "decrab_height_ft": lat.decrab_height_ft if lat is not None
        and lat.decrab_height_ft is not None else -1.0,
        "bank_limit_height_ft": lat.bank_limit_height_ft if lat is not None
        and lat.bank_limit_height_ft is not None else -1.0,
        "bank_limit_rad": math.radians(lat.bank_limit_deg) if lat is not None else 0.0,
        "bank_taper_height_ft": lat.bank_taper_height_ft if lat is not None
        and lat.bank_taper_height_ft is not None else -1.0,
        "bank_limit_ground_rad": math.radians(lat.bank_limit_ground_deg)
        if lat is not None else 0.0,
        "decrab_sideslip_max_rad": math.radians(lat.decrab_sideslip_max_deg)
        if lat is not None and lat.decrab_sideslip_max_deg is not None else math.inf,
        "decrab_align_height_ft": lat.decrab_align_height_ft if lat is not None
        and lat.decrab_align_height_ft is not None else -1.0,
        "rollout_elevator_fade": ro is not None and ro.elevator == "fade",
        "has_lift": ap.flare is not None and ap.flare.lift is not None,
        "trim_spoiler": getattr(plant, "trim_spoiler", 0.0),
    }
    return PaperAutopilot(params, loops, plant.dt_s)


def specs_of(sc: Scenario) -> list[Spec]:
    """The scenario's specs as ``Spec`` objects."""
    return [Spec(**s.model_dump()) for s in sc.specs]


def stop_after_touchdown_s(sc: Scenario) -> float:
    """How long (s) a run goes on after touchdown: the scenario's ``sim.stop_after_touchdown_s``
    if it gives one, else until the rollout's stop (or ``sim.duration_s``) with a rollout,
    else 0 (the run ends at touchdown)."""
    if "stop_after_touchdown_s" in sc.sim.model_fields_set or sc.guidance.rollout is None:
        return sc.sim.stop_after_touchdown_s
    return math.inf


def simulate(
    sc: Scenario,
    dt_s: float | None = None,
    su_scale: dict[str, float] | None = None,
    progress: Callable[[float], None] | None = None,
    autopilot=None,
) -> RunResult:
    """Fly ``sc`` and return the run with the verdict of every spec; ``progress`` is
    called with the simulated time flown (s) as the run goes. A plant that cannot be
    built (a failed trim, a model JSBSim cannot load) is a failed run with the reason.

    ``autopilot`` flies instead of the scenario's own: an object with the
    :class:`~autoland.control.autopilot.Autopilot` protocol, or a callable that takes the
    plant and returns one (a user's own controller, in Python; the scenario's autopilot
    section then only says which loops exist). ``dt_s`` overrides the time step (s),
    ``su_scale`` multiplies the output factor of the named loops (robustness variants)."""
    data = sc.model_dump(mode="json")
    try:
        plant = build_plant(sc, dt_s)
    except PlantError as exc:
        run = RunResult(scenario=sc.name, status="failed", reason=str(exc),
                        timeseries=empty_timeseries(), scenario_data=data)
        run.verdicts = evaluate(specs_of(sc), run)
        return run
    if autopilot is None:
        flown = build_autopilot(sc, plant, su_scale)
    elif isinstance(autopilot, type) or not hasattr(autopilot, "command"):
        flown = autopilot(plant)
    else:
        flown = autopilot
    run = run_loop(sc.name, plant, flown, sc.sim.duration_s, stop_after_touchdown_s(sc),
                   progress)
    run.scenario_data = data
    run.verdicts = evaluate(specs_of(sc), run)
    return run
