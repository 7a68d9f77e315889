"""The limited decrab's heading alignment in the scenario schema
(``autopilot.lateral.decrab_align_height_ft``): it reaches the kernel in feet, none is -1
(never), and a height the kernel could not fly as written (no sideslip limit to lift, above
the decrab itself, out of range) is a one-line ``ScenarioError`` naming file, line and
key."""

import pytest
from schema_case import kernel_ap, load_text, refused_at

from autoland.scenario.loader import PROJECT_DIR

DESIGN = PROJECT_DIR / "scenarios" / "transport" / "autoland_jsbsim.yaml"
BASE = f"extends: {DESIGN}\nname: align\nautopilot:\n  lateral: {{decrab_align_height_ft: 6.0}}\n"


def test_the_height_reaches_the_kernel_in_feet(tmp_path):
    sc = load_text(tmp_path, BASE)
    assert sc.autopilot.lateral.decrab_align_height_ft == 6.0
    assert kernel_ap(sc, "decrab_align_height_ft") == 6.0
    # the design of record's limited decrab (2.5 deg from 150 ft) is what it lifts
    assert kernel_ap(sc, "decrab_height_ft") == 150.0
    none = load_text(tmp_path, BASE.replace("decrab_align_height_ft: 6.0",
                                            "decrab_sideslip_max_deg: 2.0"))
    assert none.autopilot.lateral.decrab_align_height_ft is None
    assert kernel_ap(none, "decrab_align_height_ft") == -1.0


@pytest.mark.parametrize("lateral, words", [
    ("{decrab_align_height_ft: 6.0, decrab_sideslip_max_deg: null}",
     "needs decrab_sideslip_max_deg"),
    ("{decrab_align_height_ft: 60.0, decrab_height_ft: 50.0}",
     "must not be above decrab_height_ft (50 ft)"),
])
def test_an_alignment_the_kernel_would_not_fly_is_refused(tmp_path, lateral, words):
    refused_at(tmp_path, BASE.replace("{decrab_align_height_ft: 6.0}", lateral),
               "autopilot.lateral", 4, words)


@pytest.mark.parametrize("value, words", [
    ("0", "greater than 0"),
    ("101", "less than or equal to 100"),
    ("low", "valid number"),
])
def test_a_height_out_of_range_is_refused_at_its_line(tmp_path, value, words):
    refused_at(tmp_path, BASE.replace("6.0", value, 1),
               "autopilot.lateral.decrab_align_height_ft", 4, words)
