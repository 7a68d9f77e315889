# The F-16's certification-style campaign: `autoland batch scenarios/f16/envelope_mc.yaml`
# flies 1000 landings of the design of record (landing_jsbsim.yaml), each member drawing,
# together: the wind by its components inside the F-16's envelope (headwind to 25 kt,
# tailwind to 10, crosswind to 15, at 33 ft) with a log or power shear; Dryden turbulence,
# light or moderate (MIL-F-8785C, its own seed each member); a 1-cosine gust along the
# runway or across it (up to 15 kt either way) or a downdraft (up to 8 kt), at a height
# from 10 to 200 ft, rising over 1-3 s; the cg over its declared envelope and the mass
# +/-10 % (aircraft/f16/envelope.yaml); a glide slope of 2.5-3.25 deg; a runway 0-5,000 ft
# above sea level (the speeds are KCAS) on a day from ISA-30 to ISA+35 (the temperature
# range an autoland is certified over; beyond the issue's list); a start up to 300 ft below
# or above the path and up to 200 ft beside it, wings level on the runway heading. Judged by
# the fighter class's landing specs.
# The envelope's approach is flown at 180 KCAS, 32 kt over the paper's 250 ft/s (148 KCAS at
# sea level; it was 158 KCAS): the gust additive a crew flies in turbulence, here a large
# one, which trims the approach at 8.3 deg of alpha and 5.7 of pitch (JSBSim's trim at sea
# level; 158 KCAS: 11.1 and 8.5, 148 KCAS 12.7 and 10.1), so the flare has room below its
# 14-deg attitude ceiling to answer a lost gust with, and a gust's airspeed is a smaller part
# of the speed. On 300 members of seed 1616 in moderate turbulence: 158 KCAS 276 pass, 165
# 285, 172 287, 180 293 (landings over 10 ft/s 17 -> 4, touchdowns 1620 ft past the
# threshold on average against 1327, at most 2570); at 180 KCAS the flare path FLC's S1_e
# 0.2 or 0.3 instead of 0.1: 291 and 289; the attitude held below 3 ft instead of 5: 286
# (10 bounces). The additive's cost is the runway: touchdowns longer, the rollout faster. The
# throttle retards
# from 50 ft (over 4 s, as before; it was from 30 ft) so the additive is bled in the flare;
# below 5 ft the flare's attitude command rises no more (hold_height_ft), so the wheels meet
# the runway without the pitch rate that raised the lift as they did: of the 200 trial
# members below, 14 bounced without it, 11 of them touching down pitching up at over
# 1 deg/s (10 of 25 clean ones); with it 4 (at 2 ft 9, at 8 ft 2 but 12 over 10 ft/s against
# 5, at 12 ft 34).
# At the paper's 250 ft/s the flare needs its last feet: landing_mc.yaml (its own 5-ft/s
# sink spec) with the hold passed 689 of 1000 against 816 (sink over 5 ft/s 72 -> 299,
# bounces 116 -> 12), so the hold belongs to this faster approach, not to landing_jsbsim.yaml.
# From 50 ft the bank limit falls with the height to 1 deg at the runway (bank_taper_height_ft)
# so the wings come level for the touchdown: 5 of the 200 trial members touched down over
# 5 deg of bank without it, 1 with. It is the campaign's too: in a steady 15-kt crosswind it
# leaves landing_jsbsim.yaml 11.5-12.8 ft beside the centreline at touchdown, outside that
# scenario's own 10 ft (the fighter class allows 27).
# Chosen on 200 members of seed 1616: at 148 KCAS with the retard from 30 ft and the
# derotation at 20 deg/s 167 pass (12 land over 10 ft/s, 17 bounce); at 158 KCAS 167 (3 and
# 24); with the bank taper and the 40-deg/s derotation 173; the retard from 50 ft 181 (5 and
# 14; from 70 ft 173, 13 hard; over 6 s 174; at 153 or 163 KCAS 171 and 166); with the
# flare's attitude held below 5 ft 191 (5 and 4).
# The flare's pitch FLC with S_u 15 deg (the glide path's 11.5): on 300 members of seed 1616
# in moderate turbulence 276 pass against 272 (landings over 10 ft/s 19 -> 17, bounces
# 9 -> 4); its S1_edot doubled instead 253, the flare path FLC's S1_edot doubled 258; judged
# on the campaign's seed 2026: 948 against 930.
# The flare's pitch FLC works about the glide's elevator command low-passed over 1 s
# (flare_elevator_filter_s), not the command of the flare's first frame: in turbulence that
# frame's command carries the gust moment of that instant (member 40: 5 deg nose-down of
# trim), held through the whole flare, where Table 1 at zero pitch rate gives at most half
# the FLC's S_u; member 40's attitude sat 6.6 deg under its command with the FLC at that
# limit and it landed at 15.3 ft/s (6.9 with the filter). The entry frame's difference from
# the low-pass fades out over the same second, so the hand-over stays bumpless. On 300
# members of seed 1616 in moderate turbulence 295 pass against 291 (2 s: 292, 4 s: 293);
# on the campaign's seed 2026 991 against 982 (landings over 10 ft/s 14 -> 8, the hardest
# 15.3 -> 12.2 ft/s, bounces 2 -> 0), on 100 members of seed 8 99 against 99.
# The flare's attitude command never falls below the attitude the flare started at
# (guidance.flare.pitch_min_entry_deg 0): in moderate turbulence the flare path FLC's rate
# term answers a quick fall of the sink (a gust's lift) by pushing the nose down, and below
# 5 ft the hold then kept the command from rising again, so the F-16 flew into the runway
# under its approach attitude (members 195, 230, 766, 918 and 995 of the campaign's 1000,
# 1.4-2.2 deg under it, at 10.2-11.3 ft/s; with the floor 7.7-9.4). The approach attitude
# sinks at the glide's 13-16 ft/s, so the floor leaves the flare all it needs to answer a
# balloon. On the campaign's 1000 members 994 pass against 991 (landings over 10 ft/s
# 8 -> 5), on 1000 of seed 8 991 against 989 (9 -> 7), on 300 of seed 1616 in moderate
# turbulence 297 against 295; a floor 1 deg above the entry attitude 293 of those 300, 2 deg
# floated (touchdowns past 2700 ft).
# The rollout brakes with the autobrake (guidance.rollout.autobrake), not the fixed 0.5: at
# least 8 ft/s^2, and more where that would not stop it 1000 ft before the runway's end.
# The approach's additive lands it at up to 335 ft/s over the ground, up to 2534 ft past
# the threshold, and the fixed brake rolled on up to 9062 ft of the 10,000. On 200 members
# of seed 8080 on an 8000-ft runway the fixed brake passed 189 (10 ran off the end), the
# autobrake 199 (stopped by 6997 ft); on a 7000-ft runway 132 (67 ran off) against 199
# (by 6229 ft: the brakes at their stop short of it). On the campaign's 1000: 991 either
# way, the stops at 4594-8996 ft against 4180-9062.
# The heading aligned with the runway in the last 6 ft (autopilot.lateral.
# decrab_align_height_ft, as on the transport's envelope approach): the decrab slips at most
# 3 deg (landing_jsbsim.yaml), so in a crosswind the F-16 touched down with the drift less
# 3 deg of crab, up to 9.3 deg on the campaign. From 6 ft the rudder holds the runway
# heading. On the campaign's 1000 members 994 pass either way (the same six failures), the
# crab at touchdown 1.61 deg median, 5.62 p99, 9.28 at most -> 1.14, 4.01, 5.81, the worst
# bank 4.92 -> 3.65 deg (its tail fit P(|bank| > 5) 4.5e-4 -> 2.3e-5); on 1000 of seed 8 991
# either way (crab p99 6.03 -> 4.09 deg); on 200 of seed 1515 at the 15-kt crosswind limit
# in moderate turbulence 196 either way (crab p99 7.65 -> 5.45, worst bank 4.26 -> 3.74).
extends: landing_jsbsim.yaml
name: F-16 autoland, certification-style campaign
description: >
  The F-16's envelope approach: trimmed at 180 KCAS on the glide path, the cg 1500 ft above
  the runway, wings level on the runway heading; glide path, a sink-rate flare never under
  its entry attitude, the throttle retarded from 50 ft, the heading aligned with the runway
  in the last 6 ft, touchdown, rollout on the centreline with the autobrake to a stop; 1000
  members dispersed over the envelope.
initial: {h_ft: 1500.0, gamma_rad: -0.045, vt_fps: null, airspeed_kcas: 180.0, phi_rad: 0.0, psi_rad: 0.0}
autopilot:
  speed_kcas: 180.0
  flare_elevator_filter_s: 1.0
  vt_cmd_fps: null
  lateral: {bank_taper_height_ft: 50.0, bank_limit_ground_deg: 1.0, decrab_align_height_ft: 6.0}
  flare:
    pitch: {su: 15.0, s1_e: 15.5, s1_edot: 7.5}
guidance:
  flare: {retard_height_ft: 50.0, hold_height_ft: 5.0, pitch_min_entry_deg: 0.0}
  rollout: {autobrake: {decel_fps2: 8.0, stop_margin_ft: 1000.0}}
environment:
  wind: {headwind_kt: 0.0, crosswind_kt: 0.0, shear: log}
  turbulence: {model: dryden, severity: light}
  gust: {at_height_ft: 100.0, rise_s: 2.0, axis: along, speed_kt: 0.0, vertical_kt: 0.0}
specs: []
monte_carlo:
  runs: 1000
  seed: 2026
  dispersions:
    environment.wind.headwind_kt:    {uniform: {low: -10.0, high: 25.0}}
    environment.wind.crosswind_kt:   {uniform: {low: -15.0, high: 15.0}}
    environment.wind.shear:          {choice: [log, power]}
    environment.turbulence.severity: {choice: [light, moderate]}
    environment.gust.at_height_ft:   {uniform: {low: 10.0, high: 200.0}}
    environment.gust.rise_s:         {uniform: {low: 1.0, high: 3.0}}
    environment.gust.axis:           {choice: [along, across, vertical]}
    environment.gust.speed_kt:       {uniform: {low: -15.0, high: 15.0}}
    environment.gust.vertical_kt:    {uniform: {low: -8.0, high: 0.0}}
    plant.cg_frac_cbar:              {uniform: {low: 0.25, high: 0.38}}
    plant.mass_lb:                   {uniform: {low: 18450.0, high: 22550.0}}
    guidance.gamma_d_rad:            {uniform: {low: -0.05672, high: -0.04363}}
    runway.elevation_ft:             {uniform: {low: 0.0, high: 5000.0}}
    environment.isa_dev_c:           {uniform: {low: -30.0, high: 35.0}}
    initial.d_ft:                    {uniform: {low: -300.0, high: 300.0}}
    initial.y_ft:                    {uniform: {low: -200.0, high: 200.0}}
