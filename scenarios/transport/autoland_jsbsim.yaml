# The transport's autoland, its design of record (a transport scenario with no autopilot, or
# a partial one, flies this one's): beyond the paper, built on its controllers (fuzzy PD
# FLCs of Table 1 with switched scaling factors where they switch), for the whole envelope
# (scenarios/transport/envelope_mc.yaml). What it adds to the paper's structure, and why, is
# in the README ("The envelope autoland"):
#   - the glide path as a cascade: the deviation FLC (a fuzzy PD+I) commands a pitch-attitude
#     increment that the pitch FLC holds, gain-programmed down below 200 ft;
#   - a sink-rate flare: the flare's path FLC turns -(h + aim)/tau - h_dot into an attitude
#     increment about the attitude at entry, held about the elevator at entry (bumpless),
#     to which the law's own path-angle change since entry is fed forward; its law (tau
#     4.5 s, aiming 6.75 ft below the runway: 1.5 ft/s at touchdown) starts at about 40 ft,
#     an early entry when the sink reaches the law's rate at the height; the throttle
#     retarded to idle from 35 ft; the elevator command slewed within the servo's rate;
#     the flare's pitch FLC with twice the rate scaling it was tuned with for the former law
#     (S1_edot 7.5, was 3.858; chosen on 200 members of seed 1616 in moderate turbulence:
#     99 pass against 90, 61 land over 6 ft/s against 74; 5.5: 95; 2.5: 72; S1_e 8 or 14
#     instead: 88 and 62);
#   - the lateral autopilot: aileron on bank (PD+I), rudder on sideslip (a crab on the
#     approach), a localizer FLC commanding the bank, a runway alignment from 150 ft that
#     slips at most 2.5 deg (what the ailerons hold against the dihedral), a bank limit near
#     the ground, a rollout on the centreline with rudder, nose wheel and brakes to a stop
#     (the centreline tracked at 3 times the beam's gain), its lateral law from main-gear
#     contact (the crab the limited decrab leaves taken out by the rudder at once, with
#     twice the yaw FLC's output, `rudder_gain`: Table 1 gives half its S_u to a large error
#     at zero rate; on 200 members of seed 1616 in moderate turbulence rollouts over 27 ft
#     off the centreline 18 -> 12, with the envelope approach 3 -> 1, no member worse);
#   - the bank FLC with S_u 45 deg, S1_e 30, S1_edot 9 (was 23, 20, 6): Table 1 answers a
#     steady bank error with half its S_u, so with 23 the aileron held at most 11.5 of its
#     20 deg against the roll of a gust's sideslip (C_l_beta / C_l_da = 5.3 deg of aileron a
#     degree); chosen on 200 members of seed 1616 in moderate turbulence: banks over 5 deg
#     at touchdown 33 -> 8, offsets over 27 ft 20 -> 6, 119 pass against 99 (S_u 35: 114,
#     60: 118; S1_edot 12 with S_u 23: 107).
# Approach at 136 KCAS (230 ft/s at sea level): at the paper's 250 ft/s this aircraft
# (CL0 = 1.0 with flaps) flies at 0.2 deg of alpha and touches down at about 0.3 deg of pitch,
# so turbulence puts the nose wheel down first; at 230 ft/s alpha is 2.3 deg.
name: transport autoland, JSBSim
description: >
  aircraft/transport trimmed at 136 KCAS on the -2.58 deg glide path with the cg 1500 ft
  above the runway; glide path, sink-rate flare, throttle retard, touchdown, rollout on the
  centreline to a stop.
plant:
  kind: jsbsim
  aircraft: transport
  cg_frac_cbar: 0.25
  flaps: 1.0
  gear_down: true
runway: {threshold_lat_deg: 45.0, threshold_lon_deg: -122.0, heading_deg: 100.0, elevation_ft: 30.0, gpip_ft: 1000.0}
initial:
  vt_fps: null
  airspeed_kcas: 136.3
  gamma_rad: -0.045
  h_ft: 1500.0
guidance:
  gamma_d_rad: -0.045
  flare: {height_ft: 20.03, tau_s: 4.5, aim_ft: 6.75, law: sink_rate, feedforward: true, early_entry_max_ft: 181.3, retard_height_ft: 35.42, retard_s: 7.744, retard_floor_kt: 5.0, pitch_max_deg: 8.0}
  rollout: {brake: 0.5, stop_speed_kt: 5.0, elevator: fade, track_gain: 3.0, lateral_from: main_gear, rudder_gain: 2.0}
autopilot:
  levels: 21
  speed_kcas: 136.3
  path_loop: attitude
  path_gain_height_ft: 200.0
  elevator_rate_max_dps: 36.0
  glide:
    pitch:     {su: 17.3, s1_e: 12.4, s1_edot: 12.4}
    deviation: {su: 4.6, s1_e: 0.0267, s1_edot: 0.0534, ki: 0.004, i_max: 1.0}
  flare:
    pitch:     {su: 23.09, s1_e: 10.37, s1_edot: 7.5}
    deviation: {su: 7.079, s1_e: 0.124, s1_edot: 0.06929, ki: 0.4299, i_max: 1.873}
  speed:       {su: 0.9, s1_e: 0.0317, s1_edot: 0.1, ki: 0.002, i_max: 0.3}
  lateral:
    yaw_on: crab
    decrab_height_ft: 150.0
    decrab_sideslip_max_deg: 2.5
    bank_limit_height_ft: 100.0
    bank_limit_deg: 4.0
    bank:      {su: 45.0, s1_e: 30.0, s1_edot: 9.0, ki: 100.0, i_max: 10.0}
    yaw:       {su: 25.0, s1_e: 5.7, s1_edot: 4.3}
    localizer: {su: 0.25, s1_e: 0.0055, s1_edot: 0.035, ki: 0.0001, i_max: 0.05}
sim:
  dt_s: 0.008333333333333333
  duration_s: 250.0
spec_defaults: transport
specs:
  - {name: capture held to the flare, quantity: d_ft, abs_max: 10.0, during: [track]}
