"""The flare's floor at its entry attitude in the scenario schema
(``guidance.flare.pitch_min_entry_deg``): it reaches the kernel in radians, none is -inf,
and a value out of its range is a one-line ``ScenarioError`` naming file, line and key."""

import math

import pytest
from schema_case import kernel_ap, load_text, refused_at

from autoland.scenario.loader import PROJECT_DIR

BASE = (f"extends: {PROJECT_DIR / 'scenarios' / 'f16' / 'landing_jsbsim.yaml'}\n"
        "name: entry floor\nguidance:\n  flare: {pitch_min_entry_deg: 0.5}\n")


def test_the_floor_reaches_the_kernel_in_radians(tmp_path):
    sc = load_text(tmp_path, BASE)
    assert sc.guidance.flare.pitch_min_entry_deg == 0.5
    assert kernel_ap(sc, "flare_pitch_min_entry_rad") == pytest.approx(math.radians(0.5),
                                                                       rel=1e-15)
    free = load_text(tmp_path, BASE.replace("pitch_min_entry_deg: 0.5", "law: sink_rate"))
    assert free.guidance.flare.pitch_min_entry_deg is None
    assert kernel_ap(free, "flare_pitch_min_entry_rad") == -math.inf


@pytest.mark.parametrize("value, words", [
    ("11", "less than or equal to 10"),
    ("-10.5", "greater than or equal to -10"),
    ("low", "valid number"),
])
def test_a_floor_out_of_range_is_refused_at_its_line(tmp_path, value, words):
    refused_at(tmp_path, BASE.replace("0.5", value, 1), "guidance.flare.pitch_min_entry_deg",
               4, words)
