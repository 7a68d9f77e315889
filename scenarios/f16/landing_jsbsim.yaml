# The F-16's design of record (a scenario of the f16 without an autopilot flies this one's),
# for the whole envelope (scenarios/f16/envelope_mc.yaml). Beyond the paper, built on its
# controllers (fuzzy PD FLCs of Table 1), what it adds and why is in the README ("The
# envelope autoland"):
#   - the glide path as a cascade: the deviation FLC (a fuzzy PD+I, so no steady offset)
#     commands a pitch-attitude increment that the pitch FLC holds, gain-programmed down
#     below 100 ft (from 200 ft, a steady 10-kt headwind's shear left 5.5 ft of deviation
#     at 40 ft, 25 kt 9.7 ft; from 100 ft 0.8 and 2.2); one scaling stage each (the paper's
#     two-stage glide FLCs are glide_jsbsim.yaml's, the paper's case);
#   - a sink-rate flare from 40 ft (earlier, up to 120 ft, when the sink already reaches the
#     law's rate), about the trim attitude, the attitude held below the 16.2-deg tail strike
#     (14 deg), the throttle retarded to idle from 30 ft over 4 s, the elevator command slewed
#     at 54 deg/s (the servo's 60 less a margin);
#   - the lateral autopilot: aileron on bank (PD+I), rudder on sideslip (a crab on the
#     approach), a localizer FLC commanding the bank, limited to 5 deg below 100 ft; from
#     100 ft the rudder takes out the crab to at most 3 deg of sideslip (the F-16 lands
#     crabbed rather than wing-low: a slip needs more bank than the 5 deg the touchdown
#     allows); on the rollout the centreline tracked at 3 times the beam's gain;
#   - on main-gear contact the nose lowered at up to 40 deg/s (the pitch FLC's command;
#     the nose gear meets the runway at 11-16 deg/s of pitch rate, as it does at 3 deg/s,
#     where the nose falls in at the end): the wing's lift comes off the mains at once. The
#     F-16 touches down at about 250 ft/s with its lift near the weight; lowered at 3 deg/s
#     the nose stayed up long enough for a gust to lift the wheels off again (17 of 100
#     trial members skipped; 10 at 20 deg/s; at the envelope's 158-KCAS approach 24 of 200
#     at 20, 21 at 40 and at 60 deg/s, where the pitch FLC, not the command, sets the rate).
# Before the envelope work (commit 850c2b6 and earlier) this file held the paper-structured
# design tuned by `autoland tune` from IV.B (two-stage glide FLCs, the exponential flare): it
# kept a steady -3 ft of path deviation, so the capture (|d| settled for its dwell) never
# came, and in its class's envelope campaign it floated, bounced and landed hard.
# The flight: the IV.B F-16 case flown on down the glide path, through the flare, to
# touchdown and rollout on the runway, with fighter specs.
name: F-16 glide path to touchdown, JSBSim
description: >
  The paper's IV.B start (trimmed level at 260 ft/s, cg 1500 ft above the runway on the
  glide path, rolled 0.1 rad and yawed -0.1 rad), then the glide path at 250 ft/s and
  -0.045 rad, a sink-rate flare from 40 ft wheel height, the throttle retarded from 30 ft,
  touchdown, and a rollout on the centreline with the brakes on to a stop.
plant:
  kind: jsbsim
  aircraft: f16
  cg_frac_cbar: 0.35
  gear_down: true
runway: {threshold_lat_deg: 36.0, threshold_lon_deg: -115.0, heading_deg: 30.0, elevation_ft: 0.0, gpip_ft: 1000.0}
initial:
  vt_fps: 260.0
  gamma_rad: 0.0
  h_ft: 1500.0
  phi_rad: 0.1
  psi_rad: -0.1
guidance:
  gamma_d_rad: -0.045
  flare: {height_ft: 40.0, tau_s: 4.0, aim_ft: 5.0, law: sink_rate, retard_height_ft: 30.0, retard_s: 4.0, pitch_max_deg: 14.0, early_entry_max_ft: 120.0}
  rollout: {brake: 0.5, stop_speed_kt: 5.0, elevator: fade, track_gain: 3.0, derotation_deg_s: 40.0}
autopilot:
  levels: 21
  vt_cmd_fps: 250.0
  path_loop: attitude
  path_gain_height_ft: 100.0
  elevator_rate_max_dps: 54.0
  flare_alpha_ref: trim
  glide:
    pitch:     {su: 11.5, s1_e: 15.5, s1_edot: 7.5}
    deviation: {su: 4.6, s1_e: 0.0267, s1_edot: 0.0534, ki: 0.004, i_max: 1.0}
  speed:       {su: 0.2503, s1_e: 0.2845, s1_edot: 0.6434, ki: 0.002, i_max: 0.2}
  flare:
    pitch:     {su: 11.5, s1_e: 15.5, s1_edot: 7.5}
    deviation: {su: 6.0, s1_e: 0.1, s1_edot: 0.05, ki: 0.3, i_max: 3.0}
  lateral:
    yaw_on: crab
    decrab_height_ft: 100.0
    decrab_sideslip_max_deg: 3.0
    bank_limit_height_ft: 100.0
    bank_limit_deg: 5.0
    bank:      {su: 20.0, s1_e: 15.0, s1_edot: 4.0, ki: 20.0, i_max: 5.0}
    yaw:       {su: 15.83, s1_e: 12.79, s1_edot: 5.0}
    localizer: {su: 0.25, s1_e: 0.015, s1_edot: 0.07, ki: 0.0001, i_max: 0.05}
sim:
  dt_s: 0.008333333333333333
  duration_s: 250.0
spec_defaults: fighter      # and, stricter, these
specs:
  - {name: deviation converged,      quantity: d_ft,              abs_max: 5.0,   during: [track], after: capture + 10 s}
  - {name: airspeed held,            quantity: dvt_fps,           abs_max: 2.0,   during: [track], after: capture + 20 s}
  - {name: sink rate at touchdown,   quantity: touchdown.sink_rate_fps, max: 5.0}
  - {name: pitch at touchdown,       quantity: touchdown.pitch_deg, min: 0.0, max: 15.0}
  - {name: bank at touchdown,        quantity: touchdown.bank_deg, abs_max: 3.0}
  - {name: lateral offset at touchdown, quantity: touchdown.y_ft, abs_max: 10.0}
  - {name: touchdown in the zone,    quantity: touchdown.x_ft,    min: 200.0, max: 2500.0}
  - {name: stopped within 200 s,     quantity: event.stop,        max: 200.0}
  - {name: on the centreline on the rollout, quantity: y_ft,     abs_max: 10.0, during: [touchdown, rollout]}
