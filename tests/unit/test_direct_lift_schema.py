"""Direct lift in the scenario schema: the flare's lift FLC and the plant's trim spoilers, and
each way of getting them wrong a one-line ``ScenarioError`` naming file, line and key."""

import pytest
from schema_case import load_text, refused

from autoland.scenario.flcs import scenario_flcs
from autoland.sim.pid_baseline import derived_pid_section

BASE = """\
name: direct lift
plant: {kind: jsbsim, aircraft: transport, spoilers: 0.2}
guidance:
  flare: {height_ft: 40.0, tau_s: 4.5, aim_ft: 6.75, law: sink_rate}
autopilot:
  glide:
    pitch: {su: 17.3, s1_e: 12.4, s1_edot: 12.4}
    deviation: {su: 4.6, s1_e: 0.0267, s1_edot: 0.0534}
  flare:
    pitch: {su: 30.0, s1_e: 10.37, s1_edot: 7.5}
    deviation: {su: 7.079, s1_e: 0.124, s1_edot: 0.06929}
    lift: {su: 0.25, s1_e: 0.286, s1_edot: 0.057}
  speed: {su: 0.9, s1_e: 0.0317, s1_edot: 0.1}
"""


def test_the_lift_flc_is_a_flare_flc_with_its_pid_baseline(tmp_path):
    sc = load_text(tmp_path, BASE)
    assert sc.plant.spoilers == 0.2
    flcs = scenario_flcs(sc)
    assert flcs["flare.lift"][1] == "lift"
    lift = derived_pid_section(sc)["flare"]["lift"]
    # Table 1 about the origin: du/de = -1.4 S_u S1_e (the same slope as every other loop)
    assert lift["kp"] == pytest.approx(-1.4 * 0.25 * 0.286, rel=2e-3)
    assert lift["kd"] == pytest.approx(-1.4 * 0.25 * 0.057, rel=2e-3)


@pytest.mark.parametrize("old, new, key, words", [
    ("spoilers: 0.2}", "spoilers: 0.0}", "autopilot.flare.lift", "plant.spoilers above 0"),
    (", spoilers: 0.2}", "}", "autopilot.flare.lift", "plant.spoilers above 0"),
    ("law: sink_rate}", "law: paper}", "autopilot.flare.lift",
     "guidance.flare.law: sink_rate"),
    ("spoilers: 0.2}", "spoilers: 0.8}", "plant.spoilers", "less than or equal to 0.5"),
    ("aircraft: transport,", "aircraft: f16,", "plant.spoilers", "f16 has no spoilers"),
    ("    deviation: {su: 4.6,", "    lift: {su: 0.2, s1_e: 0.2, s1_edot: 0.05}\n"
     "    deviation: {su: 4.6,", "autopilot.glide.lift", ""),
])
def test_direct_lift_without_what_it_needs_is_refused_at_its_key(tmp_path, old, new, key,
                                                                 words):
    assert old in BASE
    err = refused(tmp_path, BASE.replace(old, new, 1))
    assert err.key == key and words in err.detail, str(err)
    assert err.line is not None and err.path.endswith("s.yaml")


def test_the_pid_baseline_needs_a_pid_for_the_lift_loop_when_it_is_flown(tmp_path):
    sc = load_text(tmp_path, BASE)
    pid = derived_pid_section(sc)
    lift = pid["flare"].pop("lift")

    def section(p) -> str:
        lines = ["  controller: pid", "  pid:"]
        for phase in ("glide", "flare"):
            lines.append(f"    {phase}:")
            lines += [f"      {k}: {v}" for k, v in p[phase].items()]
        lines.append(f"    speed: {p['speed']}")
        return "\n".join(lines) + "\n"

    err = refused(tmp_path, BASE + section(pid))
    assert err.key == "autopilot.pid" and "a PID for flare.lift is missing" in err.detail
    pid["flare"]["lift"] = lift
    assert load_text(tmp_path, BASE + section(pid)).autopilot.pid.flare.lift.kp == lift["kp"]
    no_lift = BASE.replace("    lift: {su: 0.25, s1_e: 0.286, s1_edot: 0.057}\n", "")
    err = refused(tmp_path, no_lift + section(pid))
    assert "a PID for flare.lift is given, but there is no autopilot.flare.lift" in err.detail
