"""Binding a trimmed JSBSim aircraft to the compiled loop: its property nodes by slot
(``layout.JSB_READS``, ``JSB_WRITES``, throttles, contacts), the constants of its runway
frame, glide path, surfaces and contacts, and the air it flies through (``w.jsb``).

Where :func:`autoland.plants.jsbsim.nodes.direct_access` holds, the kernel reads and writes
the nodes itself; otherwise :class:`PythonAccess` reads every slot into ``w.jsb.value``
before the frame and writes what the frame wrote after it, through JSBSim's binding.
"""

from __future__ import annotations

import math

from autoland.environment import Environment
from autoland.kernel import layout as L
from autoland.plants.jsbsim import properties as P
from autoland.plants.jsbsim.nodes import direct_access, node_address

_LAWS = {"none": L.SHEAR_NONE, "log": L.SHEAR_LOG, "power": L.SHEAR_POWER,
         "table": L.SHEAR_TABLE}


def read_props(profile) -> tuple[P.Prop, ...]:
    """The properties of the slots ``layout.JSB_READS``, in order."""
    return (P.VT_FPS, P.ALPHA_RAD, P.THETA_RAD, P.Q_RPS, P.H_AGL_FT, P.LAT_GEOD_RAD, P.LON_RAD,
            P.HDOT_FPS, P.UDOT_FPS2, P.VDOT_FPS2, P.WDOT_FPS2, P.ELEVATOR_POS_DEG,
            profile.throttle_pos, P.PHI_RAD, P.PSI_TRUE_RAD, P.BETA_RAD, P.P_RPS, P.R_RPS,
            P.V_NORTH_FPS, P.V_EAST_FPS, P.VC_FPS)


WRITE_PROPS = (P.ELEVATOR_CMD_NORM, P.AILERON_CMD_NORM, P.RUDDER_CMD_NORM, P.SPOILER_CMD_NORM,
               P.LEFT_BRAKE_CMD_NORM, P.RIGHT_BRAKE_CMD_NORM, P.STEER_CMD_NORM,
               P.WIND_NORTH_FPS, P.WIND_EAST_FPS, P.WIND_DOWN_FPS, P.GUST_RISE_S,
               P.GUST_HOLD_S, P.GUST_FALL_S, P.GUST_MAGNITUDE_FPS, P.GUST_FRAME, P.GUST_X,
               P.GUST_Y, P.GUST_Z, P.GUST_START)


def slot_nodes(fdm, cache, profile, n_engines: int, contacts, has_spoiler: bool) -> dict:
    """``slot -> property node`` of every slot the aircraft has."""
    nodes = {}
    for slot, prop in enumerate(read_props(profile)):
        nodes[slot] = cache.node(prop)
    for i, prop in enumerate(WRITE_PROPS):
        if prop is P.SPOILER_CMD_NORM and not has_spoiler:
            continue
        nodes[L.N_READ + i] = cache.node(prop)
    for i in range(n_engines):
        nodes[L.WR_THROTTLE + i] = cache.node(P.indexed(P.THROTTLE_CMD_NORM, i))
    for first, indices, prop in ((L.WOW_MAIN, contacts.gears(True), P.GEAR_WOW),
                                 (L.WOW_OTHER, contacts.gears(False), P.GEAR_WOW),
                                 (L.WOW_STRUCTURE, contacts.structure, P.CONTACT_WOW)):
        for i, n in enumerate(indices):
            nodes[first + i] = cache.node(P.indexed(prop, n))
    return nodes


def bind_air(j, environment: Environment, dt_s: float) -> None:
    """The shear law and the gusts' schedule into ``j`` (``w.jsb``)."""
    wind = environment.wind
    j.shear_law = _LAWS[wind.shear] if wind.varies_with_height else L.SHEAR_NONE
    j.wind_speed_fps = wind.speed_fps
    j.wind_ref_ft = wind.reference_height_ft
    j.wind_z0_ft = wind.roughness_ft
    j.wind_exponent = wind.exponent
    a = math.radians(wind.from_deg)
    j.wind_cos_from, j.wind_sin_from = math.cos(a), math.sin(a)
    if len(wind.table) > L.MAX_SHEAR_ROWS:
        raise ValueError(f"a shear table has at most {L.MAX_SHEAR_ROWS} rows")
    j.n_shear_rows = len(wind.table)
    for i, row in enumerate(wind.table):
        j.shear_table[i] = row
    timed = {int(round(g.start_s / dt_s)): g for g in environment.gusts if g.start_s is not None}
    rows = [(L.GUST_AT_FRAME, float(frame), g) for frame, g in timed.items()]
    rows += [(L.GUST_AT_HEIGHT, g.at_height_ft, g) if g.at_height_ft is not None
             else (L.GUST_AT_X, g.at_x_ft, g) for g in environment.gusts if g.start_s is None]
    if len(rows) > L.MAX_GUSTS:
        raise ValueError(f"at most {L.MAX_GUSTS} gusts")
    j.n_gusts = len(rows)
    for i, (kind, value, g) in enumerate(rows):
        j.gust[i] = (kind, value, g.rise_s, g.hold_s, g.fall_s, g.magnitude_fps,
                     *g.direction_ned(), 0.0)


def bind_frame(j, frame, runway) -> None:
    """The runway frame's and the glide path's constants into ``j``."""
    c = frame.constants()
    for name in ("lon0", "a_ft", "e2", "h0_ft", "slat0", "clat0", "n0_term", "cpsi", "spsi",
                 "psi_rw"):
        setattr(j, name, c[name])
    gd = runway.glide_slope_rad
    j.gpip_ft, j.tan_gd, j.cos_gd = runway.gpip_ft, math.tan(gd), math.cos(gd)


def bind_surfaces(j, profile) -> None:
    """Each surface's gains and travel into ``j``."""
    for prefix, surface in (("el", profile.elevator), ("ail", profile.aileron),
                            ("rud", profile.rudder)):
        neg, pos = surface.deg_per_norm
        lo, hi = surface.travel_deg
        setattr(j, f"{prefix}_neg", neg)
        setattr(j, f"{prefix}_pos", pos)
        setattr(j, f"{prefix}_lo", lo)
        setattr(j, f"{prefix}_hi", hi)


def bind_contacts(j, contacts) -> None:
    """The contacts' counts, main-wheel points and reach into ``j``."""
    mains, others, structure = (contacts.gears(True), contacts.gears(False),
                                contacts.structure)
    if not 1 <= len(mains) <= L.MAX_MAIN or len(others) > L.MAX_OTHER \
            or len(structure) > L.MAX_STRUCTURE:
        raise ValueError(f"the model has {len(mains)} main gear, {len(others)} other gear and "
                         f"{len(structure)} structure contacts (the loop takes 1-{L.MAX_MAIN}, "
                         f"{L.MAX_OTHER} and {L.MAX_STRUCTURE})")
    j.n_main, j.n_other, j.n_structure = len(mains), len(others), len(structure)
    for i, point in enumerate(contacts.main_body_ft):
        j.main_body_ft[i] = point
    j.reach_ft = contacts.reach_ft


def bind_aircraft(r, n_engines: int, has_spoiler: bool, profile, frame, flown_runway,
                  contacts, environment: Environment, dt_s: float,
                  elevator_limits_deg: tuple[float, float], elevator_tau_s: float,
                  elevator_rate_limit_dps: float) -> None:
    """A (reset) aircraft into record ``r`` (``w[0]``): the plant's kind, its engines
    and spoilers, throttle scale, runway frame (on ``flown_runway``), surfaces, contacts
    and air, brakes off and no structure touched; the elevator servo (travel in deg, lag
    in s, rate limit in deg/s) and the frame's ``dt_s`` (s)."""
    j = r.jsb
    r.loop.plant = L.PLANT_JSBSIM
    j.n_engines = n_engines
    j.has_spoiler = 1.0 if has_spoiler else 0.0
    j.throttle_scale = profile.throttle_pos_scale
    bind_frame(j, frame, flown_runway)
    bind_surfaces(j, profile)
    bind_contacts(j, contacts)
    bind_air(j, environment, dt_s)
    j.braking = 0.0
    j.touched[:] = 0.0
    sv = r.servo
    sv.elevator_lo_deg, sv.elevator_hi_deg = elevator_limits_deg
    sv.elevator_tau_s = elevator_tau_s
    sv.elevator_rate_limit_dps = elevator_rate_limit_dps
    r.loop.dt_s = dt_s


class PythonAccess:
    """Reads and writes the slots through JSBSim's Python binding, where the kernel cannot
    (``w.jsb.direct`` is 0)."""

    def __init__(self, nodes: dict) -> None:
        self._reads = [(slot, node.get_double_value) for slot, node in sorted(nodes.items())
                       if slot < L.N_READ or slot >= L.WOW_MAIN]
        self._writes = {slot: node.set_double_value for slot, node in nodes.items()}

    def before(self, w) -> None:
        """Every readable slot into ``w.jsb.value``."""
        values = w[0].jsb.value
        for slot, get in self._reads:
            values[slot] = get()

    def after(self, w) -> None:
        """Every slot the frame wrote, in slot order."""
        j = w[0].jsb
        written = j.written
        for slot in range(L.N_NODES):
            if written[slot] != 0.0:
                self._writes[slot](float(j.value[slot]))
                written[slot] = 0.0


def bind_nodes(w, fdm, nodes: dict) -> PythonAccess | None:
    """The slots' node addresses into ``w.jsb`` where the kernel may use them (then None),
    else the :class:`PythonAccess` that stands in."""
    j = w[0].jsb
    j.node[:] = 0
    j.written[:] = 0.0
    access = direct_access(fdm)
    if access is None:
        j.direct = 0.0
        j.fn_get = j.fn_set = 0
        return PythonAccess(nodes)
    j.direct = 1.0
    j.fn_get, j.fn_set = access
    for slot, node in nodes.items():
        j.node[slot] = node_address(node)
    return None
