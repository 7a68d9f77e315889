# The PID baseline through the transport's certification-style campaign: envelope_mc.yaml (the same
# 1000 members, seed and dispersions) with every fuzzy PD of the design of record
# (autoland_jsbsim.yaml) replaced by the PID equal to its linearization about e = edot = 0
# (autoland.sim.pid_baseline.derived_pid_section: kp = du/de, kd = du/dedot of the FLC,
# u_max its output limit; an FLC with an integral term keeps its ki, the PID's integrator
# clamped against u_max). Everything else, the flare law, retard, decrab, rollout and
# limits, is the design of record's. The README compares the two, spec by spec.
# It fails, as a baseline may: its nominal member (no wind, light turbulence) lands at
# 11.2 ft/s, nose first (-4.1 deg); 9 of the 1000 members pass every spec (the fuzzy design:
# 885).
extends: envelope_mc.yaml
name: transport autoland, certification-style campaign, PID baseline
autopilot:
  controller: pid
  pid:
    glide:
      pitch: {kp: -300.3, ki: 0.0, kd: -300.3, u_max: 14.99}
      deviation: {kp: -0.1719, ki: -0.004, kd: -0.3439, u_max: 3.987}
    flare:
      pitch: {kp: -435.5, ki: 0.0, kd: -210.0, u_max: 26.0}
      deviation: {kp: -1.229, ki: -0.4299, kd: -0.6867, u_max: 6.135}
      lift: {kp: -0.2002, ki: 0.0, kd: -0.1596, u_max: 0.4333}
    speed: {kp: -0.03994, ki: -0.002, kd: -0.126, u_max: 0.78}
    lateral:
      bank: {kp: -1890.0, ki: -100.0, kd: -567.0, u_max: 39.0}
      yaw: {kp: -199.5, ki: 0.0, kd: -150.5, u_max: 21.67}
      localizer: {kp: -0.001925, ki: -0.0001, kd: -0.01225, u_max: 0.2167}
