"""The sink-rate flare's reference ground speed in the scenario schema
(``guidance.flare.ground_speed_ref_kt``): it reaches the kernel in ft/s, none is -1 (tau_s at
every speed), and a value the kernel could not fly as written (the paper's height-tracking
law, out of range, not a number) is a one-line ``ScenarioError`` naming file, line and key."""

import pytest
from schema_case import kernel_ap, load_text, refused_at

from autoland.environment import KT_TO_FPS
from autoland.scenario.loader import PROJECT_DIR

DESIGN = PROJECT_DIR / "scenarios" / "transport" / "autoland_jsbsim.yaml"
BASE = f"extends: {DESIGN}\nname: gs\nguidance:\n  flare: {{ground_speed_ref_kt: 145.0}}\n"


def test_the_reference_reaches_the_kernel_in_ft_per_s(tmp_path):
    sc = load_text(tmp_path, BASE)
    assert sc.guidance.flare.ground_speed_ref_kt == 145.0
    assert kernel_ap(sc, "flare_vg_ref_fps") == pytest.approx(145.0 * KT_TO_FPS, rel=1e-12)
    assert kernel_ap(sc, "flare_vg_ref_fps") == pytest.approx(244.73, abs=0.01)
    none = load_text(tmp_path, BASE.replace("ground_speed_ref_kt: 145.0", "aim_ft: 6.75"))
    assert none.guidance.flare.ground_speed_ref_kt is None
    assert kernel_ap(none, "flare_vg_ref_fps") == -1.0


@pytest.mark.parametrize("flare, key, words", [
    ("{ground_speed_ref_kt: 145.0, law: paper}", "guidance.flare", "give law: sink_rate"),
    ("{ground_speed_ref_kt: 50}", "guidance.flare.ground_speed_ref_kt", "greater than 50"),
    ("{ground_speed_ref_kt: 301}", "guidance.flare.ground_speed_ref_kt",
     "less than or equal to 300"),
    ("{ground_speed_ref_kt: fast}", "guidance.flare.ground_speed_ref_kt", "valid number"),
])
def test_a_reference_the_kernel_could_not_fly_is_refused_at_its_line(tmp_path, flare, key,
                                                                     words):
    refused_at(tmp_path, BASE.replace("{ground_speed_ref_kt: 145.0}", flare), key, 4, words)
