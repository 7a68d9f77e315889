# The PID baseline through the f16's certification-style campaign: envelope_mc.yaml (the same
# 1000 members, seed and dispersions) with every fuzzy PD of the design of record
# (landing_jsbsim.yaml) replaced by the PID equal to its linearization about e = edot = 0
# (autoland.sim.pid_baseline.derived_pid_section: kp = du/de, kd = du/dedot of the FLC,
# u_max its output limit; an FLC with an integral term keeps its ki, the PID's integrator
# clamped against u_max). Everything else, the flare law, retard, decrab, rollout and
# limits, is the design of record's. The README compares the two, spec by spec.
extends: envelope_mc.yaml
name: f16 autoland, certification-style campaign, PID baseline
autopilot:
  controller: pid
  pid:
    glide:
      pitch: {kp: -249.5, ki: 0.0, kd: -120.7, u_max: 9.967}
      deviation: {kp: -0.1719, ki: -0.004, kd: -0.3439, u_max: 3.987}
    flare:
      pitch: {kp: -325.5, ki: 0.0, kd: -157.5, u_max: 13.0}
      deviation: {kp: -0.84, ki: -0.3, kd: -0.42, u_max: 5.2}
    speed: {kp: -0.09969, ki: -0.002, kd: -0.2255, u_max: 0.2169}
    lateral:
      bank: {kp: -420.0, ki: -20.0, kd: -112.0, u_max: 17.33}
      yaw: {kp: -283.5, ki: 0.0, kd: -110.8, u_max: 13.72}
      localizer: {kp: -0.00525, ki: -0.0001, kd: -0.0245, u_max: 0.2167}
