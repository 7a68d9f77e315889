"""The hold's floor in the scenario schema (``guidance.flare.hold_pitch_min_deg``): it
reaches the kernel in radians, and without the hold it acts below (``hold_height_ft``) it
is a one-line ``ScenarioError`` naming file, line and key."""

import math

import pytest
from schema_case import kernel_ap, load_text, refused_at

from autoland.scenario.loader import PROJECT_DIR

BASE = (f"extends: {PROJECT_DIR / 'scenarios' / 'transport' / 'autoland_jsbsim.yaml'}\n"
        "name: hold floor\nguidance:\n  flare: {hold_height_ft: 4.0, hold_pitch_min_deg: 2.5}\n")


def test_the_floor_reaches_the_kernel_in_radians(tmp_path):
    sc = load_text(tmp_path, BASE)
    assert sc.guidance.flare.hold_pitch_min_deg == 2.5
    assert kernel_ap(sc, "flare_hold_pitch_min_rad") == pytest.approx(math.radians(2.5), rel=1e-15)
    free = load_text(tmp_path, BASE.replace(", hold_pitch_min_deg: 2.5", ""))
    assert kernel_ap(free, "flare_hold_pitch_min_rad") == -math.inf


@pytest.mark.parametrize("old, new, key, words", [
    ("hold_height_ft: 4.0, ", "", "guidance.flare", "acts below hold_height_ft"),
    ("hold_pitch_min_deg: 2.5", "hold_pitch_min_deg: 31", "guidance.flare.hold_pitch_min_deg",
     "less than or equal to 30"),
])
def test_the_floor_without_the_hold_or_out_of_range_is_refused(tmp_path, old, new, key, words):
    refused_at(tmp_path, BASE.replace(old, new, 1), key, 4, words)
