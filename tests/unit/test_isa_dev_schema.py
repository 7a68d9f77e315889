"""The day's temperature in the scenario schema (``environment.isa_dev_c``): it reaches the
plant as the air's temperature offset, a campaign can disperse it, and out of its range or
on the paper's linear model (which flies one standard day) it is a one-line
``ScenarioError`` naming file, line and key."""

import pytest

from autoland.batch.montecarlo import load_campaign
from autoland.errors import ScenarioError
from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR
from autoland.sim.build import environment_of

SCENARIOS = PROJECT_DIR / "scenarios"
BASE = (f"extends: {SCENARIOS / 'transport' / 'autoland_jsbsim.yaml'}\n"
        "name: hot day\nenvironment:\n  isa_dev_c: 35.0\n")


def _write(tmp_path, text: str):
    p = tmp_path / "s.yaml"
    p.write_text(text)
    return p


def test_the_offset_reaches_the_plant_in_kelvin(tmp_path):
    sc = load_scenario(_write(tmp_path, BASE))
    assert sc.environment.isa_dev_c == 35.0
    assert environment_of(sc).isa_dev_k == 35.0
    standard = load_scenario(_write(tmp_path, BASE.replace("isa_dev_c: 35.0", "{}")))
    assert environment_of(standard).isa_dev_k == 0.0


def test_a_campaign_disperses_it(tmp_path):
    text = BASE + ("monte_carlo:\n  runs: 20\n  seed: 3\n  dispersions:\n"
                   "    environment.isa_dev_c: {uniform: {low: -30.0, high: 35.0}}\n")
    _, camp = load_campaign(_write(tmp_path, text))
    devs = [camp.member(i).scenario.environment.isa_dev_c for i in range(20)]
    assert all(-30.0 <= d <= 35.0 for d in devs) and len(set(devs)) == 20


@pytest.mark.parametrize("text, key, words, line", [
    (BASE.replace("35.0", "61.0"), "environment.isa_dev_c", "less than or equal to 60", 4),
    (f"extends: {SCENARIOS / 'paper' / 'glide_linear.yaml'}\nname: hot linear\n"
     "environment:\n  isa_dev_c: 10.0\n", "environment.isa_dev_c", "plant.kind: jsbsim", 4),
])
def test_out_of_range_or_on_the_linear_model_it_is_refused(tmp_path, text, key, words, line):
    with pytest.raises(ScenarioError) as err:
        load_scenario(_write(tmp_path, text))
    e = err.value
    assert "\n" not in str(e)
    assert e.key == key and words in e.detail, str(e)
    assert e.line == line and e.path.endswith("s.yaml")
