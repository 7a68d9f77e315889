"""The flare's elevator reference filter in the scenario schema
(``autopilot.flare_elevator_filter_s``): it reaches the kernel in seconds, its default is
the command at entry (0), and a value out of its range is a one-line ``ScenarioError``
naming file, line and key."""

import pytest
from schema_case import kernel_ap, load_text, refused_at

from autoland.scenario.loader import PROJECT_DIR

BASE = (f"extends: {PROJECT_DIR / 'scenarios' / 'f16' / 'landing_jsbsim.yaml'}\n"
        "name: elevator filter\nautopilot:\n  flare_elevator_filter_s: 1.5\n")
KEY = "flare_elevator_filter_s"


def test_the_filter_reaches_the_kernel_and_defaults_to_the_entry_command(tmp_path):
    assert kernel_ap(load_text(tmp_path, BASE), KEY) == 1.5
    plain = load_text(tmp_path, BASE.replace("\n  flare_elevator_filter_s: 1.5", " {}"))
    assert plain.autopilot.flare_elevator_filter_s == 0.0
    assert kernel_ap(plain, KEY) == 0.0


@pytest.mark.parametrize("value, words", [("-0.5", "greater than or equal to 0"),
                                          ("21", "less than or equal to 20")])
def test_a_filter_out_of_range_is_refused_at_its_line_and_key(tmp_path, value, words):
    refused_at(tmp_path, BASE.replace("1.5", value), "autopilot.flare_elevator_filter_s", 4,
               words)
