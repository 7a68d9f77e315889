"""The strict scenario loader: every error names file, line and dotted key."""

from pathlib import Path

import pytest

from autoland.errors import ScenarioError
from autoland.scenario import load_scenario

MINIMAL = """\
name: minimal
plant:
  kind: linear
autopilot:
  glide:
    pitch: {su: 5.0, s1_e: 5.0, s1_edot: 15.0}
    deviation: {su: 8.0, s1_e: 0.02, s1_edot: 0.002}
  speed: {su: 0.3, s1_e: 0.05, s1_edot: 0.25}
"""


def write(tmp_path, text, name="s.yaml"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_minimal_scenario_gets_the_papers_defaults(tmp_path):
    sc = load_scenario(write(tmp_path, MINIMAL))
    assert sc.guidance.gamma_d_rad == -0.045
    assert sc.initial.h_ft == 1500.0
    assert sc.sim.dt_s is None  # the plant's default: 0.02 s linear, 1/120 s JSBSim
    assert sc.autopilot.levels == 21
    assert sc.model_dump()["autopilot"]["glide"]["pitch"]["su"] == 5.0


def test_yaml_1_2_floats_without_a_dot(tmp_path):
    sc = load_scenario(write(tmp_path, MINIMAL.replace("s1_edot: 0.002", "s1_edot: 2e-3")))
    assert sc.autopilot.glide.deviation.s1_edot == 0.002


@pytest.mark.parametrize(
    "edit, line, key, message",
    [
        (("  kind: linear", "  kind: linear\n  colour: red"), 4, "plant.colour", "unknown key"),
        (("su: 0.3,", "su: fast,"), 8, "autopilot.speed.su", "valid number"),
        (("su: 0.3,", "su: -0.3,"), 8, "autopilot.speed.su", "greater than or equal to 1e-09"),
        (("su: 0.3,", "su: .nan,"), 8, "autopilot.speed.su", "finite"),
        (("su: 0.3,", "su: .inf,"), 8, "autopilot.speed.su", "finite"),
        (("su: 0.3,", "su: true,"), 8, "autopilot.speed.su", "valid number"),
        (("  kind: linear", "  kind: jet"), 3, "plant.kind", "unknown kind 'jet'"),
        (("name: minimal\n", ""), 1, "name", "missing"),
        (("name: minimal", "name: minimal\nname: again"), 2, "name", "duplicate key"),
        (("name: minimal", "name: !!python/object/apply:os.system [ls]"), 1, "name", "not allowed"),
        (("name: minimal", "name: [unclosed"), None, None, "YAML syntax"),
        (("  speed:", "  speed:\n    th_e: 0.1\n   "), None, None, ""),
    ],
    ids=[
        "unknown-key",
        "wrong-type",
        "out-of-range",
        "nan",
        "inf",
        "bool-for-number",
        "unknown-plant",
        "missing-key",
        "duplicate",
        "python-tag",
        "syntax",
        "bad-indent",
    ],
)
def test_errors_name_file_line_and_key(tmp_path, edit, line, key, message):
    path = write(tmp_path, MINIMAL.replace(*edit))
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    err = info.value
    assert err.path == str(path)
    if line is not None:
        assert err.line == line
    if key is not None:
        assert err.key == key
    assert message in str(err)
    assert "\n" not in str(err)


def test_unknown_spec_quantity_is_an_error_at_its_line(tmp_path):
    text = MINIMAL + "specs:\n  - {name: x, quantity: sink_fps, max: 2}\n"
    with pytest.raises(ScenarioError, match="unknown quantity 'sink_fps'") as info:
        load_scenario(write(tmp_path, text))
    assert info.value.line == 10 and info.value.key == "specs.0"


def test_spec_without_a_bound_is_an_error(tmp_path):
    text = MINIMAL + "specs:\n  - {name: x, quantity: d_ft}\n"
    with pytest.raises(ScenarioError, match="needs a bound"):
        load_scenario(write(tmp_path, text))


def test_inconsistent_switching_is_an_error(tmp_path):
    text = MINIMAL.replace("s1_edot: 0.25}", "s1_edot: 0.25, s2_e: 1.0}")
    with pytest.raises(ScenarioError, match="threshold") as info:
        load_scenario(write(tmp_path, text))
    assert info.value.key == "autopilot.speed"


@pytest.mark.parametrize(
    "text, message",
    [("", "empty"), ("# nothing\n", "empty"), ("- a\n- b\n", "mapping")],
    ids=["empty", "comment", "list"],
)
def test_empty_or_non_mapping_file(tmp_path, text, message):
    with pytest.raises(ScenarioError, match=message):
        load_scenario(write(tmp_path, text))


def test_missing_file(tmp_path):
    with pytest.raises(ScenarioError, match="no such file"):
        load_scenario(tmp_path / "nope.yaml")


def test_paper_scenarios_load(paper_dir):
    names = sorted(p.name for p in paper_dir.glob("*.yaml"))
    assert names, "the paper's scenarios are missing"
    for p in paper_dir.glob("*.yaml"):
        assert load_scenario(p).name


def test_jsbsim_only_keys_are_refused_on_the_linear_model(tmp_path):
    text = MINIMAL.replace("initial", "x").replace("plant:\n  kind: linear",
                                                   "plant:\n  kind: linear\ninitial: {x_ft: -5000}")
    with pytest.raises(ScenarioError, match="initial.x_ft: needs plant.kind: jsbsim") as err:
        load_scenario(write(tmp_path, text))
    assert err.value.key == "initial.x_ft" and err.value.line > 1


def test_unknown_jsbsim_aircraft_is_an_error_at_its_line(tmp_path):
    text = MINIMAL.replace("  kind: linear", "  kind: jsbsim\n  aircraft: concorde2")
    with pytest.raises(ScenarioError, match="unknown project aircraft 'concorde2'") as info:
        load_scenario(write(tmp_path, text))
    assert info.value.line == 4 and info.value.key == "plant.aircraft"


def test_a_scenario_without_an_autopilot_flies_its_aircrafts_design_of_record(tmp_path):
    from autoland.scenario.loader import PROJECT_DIR as ROOT

    p = tmp_path / "five.yaml"
    p.write_text("name: my landing\nplant: {kind: jsbsim, aircraft: f16}\n"
                 "environment: {wind: {speed_kt: 8, from_deg: 120}}\nspec_defaults: fighter\n")
    sc = load_scenario(p)
    record = load_scenario(ROOT / "scenarios/f16/landing_jsbsim.yaml")
    assert sc.autopilot == record.autopilot and sc.guidance == record.guidance
    assert sc.sim == record.sim and sc.initial != record.initial   # the IV.B start is not
    assert sc.environment.wind.speed_kt == 8.0 and sc.specs          # the class's specs
    # what the scenario gives is kept: its own guidance
    p.write_text("name: glide only\nplant: {kind: jsbsim, aircraft: f16}\n"
                 "guidance: {gamma_d_rad: -0.05}\n")
    sc = load_scenario(p)
    assert sc.autopilot == record.autopilot and sc.guidance.flare is None
    assert sc.guidance.gamma_d_rad == -0.05
    lin = tmp_path / "lin.yaml"
    lin.write_text("name: paper glide\nplant: {kind: linear}\n")
    assert load_scenario(lin).autopilot == load_scenario(
        ROOT / "scenarios/paper/glide_linear.yaml").autopilot


def test_a_stock_aircraft_has_no_default_autopilot(tmp_path):
    p = tmp_path / "stock.yaml"
    p.write_text("name: stock\nplant: {kind: jsbsim, aircraft: c172x, stock: true}\n")
    with pytest.raises(ScenarioError, match="autopilot: required key is missing"):
        load_scenario(p)


@pytest.mark.parametrize("body, key", [
    ("runway: {elevation_ft: 100.0}\n", "runway"),
    ("autopilot:\n  vt_cmd_fps: null\n  speed_kcas: 140.0\n", "autopilot.speed_kcas"),
    ("sim:\n  fdm_substeps: 2\n", "sim.fdm_substeps"),
    ("guidance:\n  rollout: {brake: 0.5}\n", "guidance.rollout"),
])
def test_each_jsbsim_only_section_is_refused_on_the_linear_model_at_its_key(tmp_path, body, key):
    glide = Path(__file__).resolve().parents[2] / "scenarios" / "paper" / "glide_linear.yaml"
    p = tmp_path / "lin.yaml"
    p.write_text(f"extends: {glide}\nname: linear\n{body}")
    with pytest.raises(ScenarioError, match="needs plant.kind: jsbsim") as err:
        load_scenario(p)
    assert err.value.key == key and err.value.line >= 3, str(err.value)
    assert "\n" not in str(err.value)
