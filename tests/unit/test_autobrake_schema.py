"""The autobrake in the scenario schema (``guidance.rollout.autobrake``): its keys reach
the kernel (the stop point as x past the threshold, the runway's length less the margin),
without it the fixed brake flies, and a bad value is a one-line ``ScenarioError`` naming
file, line and key."""

import math

import pytest
from schema_case import kernel_ap, load_text, refused

from autoland.scenario.loader import PROJECT_DIR

BASE = (f"extends: {PROJECT_DIR / 'scenarios' / 'f16' / 'landing_jsbsim.yaml'}\n"
        "name: autobrake\nrunway: {length_ft: 8000.0}\nguidance:\n  rollout:\n"
        "    autobrake: {decel_fps2: 7.5, stop_margin_ft: 1200.0, brake_max: 0.9}\n")
KEY = "guidance.rollout.autobrake"


def test_the_autobrake_reaches_the_kernel(tmp_path):
    sc = load_text(tmp_path, BASE)
    assert kernel_ap(sc, "has_autobrake") == 1.0
    assert kernel_ap(sc, "autobrake_decel_fps2") == 7.5
    assert kernel_ap(sc, "autobrake_stop_x_ft") == 8000.0 - 1200.0
    assert kernel_ap(sc, "autobrake_brake_max") == 0.9
    assert kernel_ap(sc, "autobrake_kp") == 0.02 and kernel_ap(sc, "autobrake_ki") == 0.3


def test_without_a_margin_it_brakes_to_the_setting_alone(tmp_path):
    sc = load_text(tmp_path, BASE.replace("stop_margin_ft: 1200.0", "stop_margin_ft: null"))
    assert math.isinf(kernel_ap(sc, "autobrake_stop_x_ft"))


def test_without_an_autobrake_the_fixed_brake_flies(tmp_path):
    sc = load_text(tmp_path, BASE.replace(
        "    autobrake: {decel_fps2: 7.5, stop_margin_ft: 1200.0, brake_max: 0.9}\n",
        "    brake: 0.4\n"))
    assert kernel_ap(sc, "has_autobrake") == 0.0 and kernel_ap(sc, "rollout_brake") == 0.4


@pytest.mark.parametrize("old, new, key, words", [
    ("decel_fps2: 7.5", "decel_fps2: 0", "decel_fps2", "greater than 0"),
    ("decel_fps2: 7.5", "decel_fps2: 25", "decel_fps2", "less than or equal to 20"),
    ("brake_max: 0.9", "brake_max: 1.5", "brake_max", "less than or equal to 1"),
    ("brake_max: 0.9", "brake_mx: 0.9", "brake_mx", "unknown key (did you mean 'brake_max'?)"),
    ("stop_margin_ft: 1200.0", "stop_margin_ft: -5", "stop_margin_ft",
     "greater than or equal to 0"),
])
def test_a_bad_autobrake_key_is_refused_at_its_line(tmp_path, old, new, key, words):
    e = refused(tmp_path, BASE.replace(old, new))
    assert e.key == f"{KEY}.{key}" and words in e.detail, str(e)
    assert e.line == 6 and e.path.endswith("s.yaml")


def test_a_margin_past_the_runway_is_refused_at_its_key(tmp_path):
    text = BASE.replace("length_ft: 8000.0", "length_ft: 4000.0").replace(
        "stop_margin_ft: 1200.0", "stop_margin_ft: 4500.0") + "specs: []\n"
    e = refused(tmp_path, text)
    assert e.key == f"{KEY}.stop_margin_ft" and e.line == 6, str(e)
    assert "4500 ft is not inside the runway's 4000 ft" in e.detail, str(e)
