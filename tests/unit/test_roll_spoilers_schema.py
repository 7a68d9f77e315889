"""Roll spoilers in the scenario schema (``plant.roll_spoilers``): the gain a model with roll
spoilers reads, and each way of getting it wrong a one-line ``ScenarioError`` naming file,
line and key."""

import pytest
from schema_case import load_text, refused

from autoland.plants.jsbsim.conditions import Configuration
from autoland.sim.build import build_plant

BASE = "name: roll spoilers\nplant: {kind: jsbsim, aircraft: transport, spoilers: 0.2, " \
       "roll_spoilers: 0.3}\n"


def test_the_gain_reaches_the_plant(tmp_path):
    sc = load_text(tmp_path, BASE)
    assert sc.plant.roll_spoilers == 0.3
    plant = build_plant(sc)
    assert plant.config == Configuration(gear_down=True, flaps=None, cg_frac_cbar=None,
                                         mass_lb=None, spoilers=0.2, roll_spoilers=0.3)
    assert "roll spoilers 0.3" in plant.condition_text()


@pytest.mark.parametrize("old, new, words", [
    (" spoilers: 0.2,", "", "need plant.spoilers above 0"),
    ("aircraft: transport, spoilers: 0.2,", "aircraft: f16,",
     "f16 has no roll spoilers (fcs/roll-spoiler-gain is not in f16.xml)"),
    ("roll_spoilers: 0.3", "roll_spoilers: 1.5", "less than or equal to 1"),
    ("roll_spoilers: 0.3", "roll_spoilers: -0.1", "greater than or equal to 0"),
])
def test_roll_spoilers_without_what_they_need_are_refused_at_their_key(tmp_path, old, new,
                                                                       words):
    assert old in BASE
    e = refused(tmp_path, BASE.replace(old, new, 1))
    assert e.key == "plant.roll_spoilers" and words in e.detail, str(e)
    assert e.line == 2 and e.path.endswith("s.yaml")


def test_a_plant_built_without_the_schema_refuses_them_on_a_model_without_them():
    from autoland.errors import InputError
    from autoland.plants.jsbsim.conditions import JSBSimInitialCondition
    from autoland.plants.jsbsim.plant import JSBSimPlant

    with pytest.raises(InputError) as err:
        JSBSimPlant("f16", ic=JSBSimInitialCondition(),
                    config=Configuration(spoilers=0.2, roll_spoilers=0.3))
    msg = str(err.value)
    assert "has no roll spoilers (fcs/roll-spoiler-gain): plant.roll_spoilers" in msg
    assert "\n" not in msg
