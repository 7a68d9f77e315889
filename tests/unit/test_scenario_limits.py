"""Limits of scenario files: physical bounds on every number (named in the message), the
frames a run may hold, and the bounded YAML loading (file size, aliases, nesting,
special files), each a one-line ``ScenarioError`` naming file, line and key."""

import os
import threading
import time

import pytest

from autoland.errors import ScenarioError
from autoland.kernel.layout import MAX_FRAMES
from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR
from autoland.scenario.yamlsrc import MAX_ALIASES, MAX_DEPTH, MAX_FILE_BYTES, MAX_VALUES

BASE = """\
name: limits
plant: {kind: linear}
autopilot:
  glide:
    pitch: {su: 5.0, s1_e: 5.0, s1_edot: 15.0}
    deviation: {su: 8.0, s1_e: 0.02, s1_edot: 0.002}
  speed: {su: 0.3, s1_e: 0.05, s1_edot: 0.25}
"""
JSBSIM = BASE.replace("plant: {kind: linear}", "plant: {kind: jsbsim, aircraft: f16}")


def error_of(tmp_path, text: str, name: str = "s.yaml") -> ScenarioError:
    p = tmp_path / name
    p.write_text(text)
    with pytest.raises(ScenarioError) as err:
        load_scenario(p)
    assert "\n" not in str(err.value)
    return err.value


@pytest.mark.parametrize("extra, key, bound", [
    ("sim: {dt_s: 1.0e-9}", "sim.dt_s", "greater than or equal to 0.0001 s"),
    ("sim: {dt_s: 0.2}", "sim.dt_s", "less than or equal to 0.1 s"),
    ("sim: {duration_s: 1.0e9}", "sim.duration_s", "less than or equal to 3600 s"),
    ("sim: {stop_after_touchdown_s: 1.0e9}", "sim.stop_after_touchdown_s", "3600 s"),
    ("plant: {kind: linear, density_ref_ft: 1.0e300}", "plant.density_ref_ft",
     "less than or equal to 60000 ft"),
    ("plant: {kind: linear, density_ref_ft: -5000}", "plant.density_ref_ft",
     "greater than or equal to -2000 ft"),
    ("initial: {h_ft: 1.0e308}", "initial.h_ft", "less than or equal to 60000 ft"),
    ("initial: {h_ft: -2000}", "initial.h_ft", "greater than or equal to -1000 ft"),
    ("initial: {alpha_rad: 1.0e308}", "initial.alpha_rad", "less than or equal to 1.5708 rad"),
    ("initial: {theta_rad: -2.0}", "initial.theta_rad", "greater than or equal to -1.5708 rad"),
    ("initial: {q_rps: 100}", "initial.q_rps", "less than or equal to 10 rad/s"),
    ("initial: {dvt_fps: 5000}", "initial.dvt_fps", "less than or equal to 1000 ft/s"),
    ("guidance: {start_in: flare, flare: {height_ft: 1.0e6}}", "guidance.flare.height_ft",
     "60000 ft"),
    ("specs: [{name: x, quantity: h_ft, max: 1.0e300}]", "specs.0.max", "1e+09"),
])
def test_every_number_has_a_physical_bound_named_in_the_message(tmp_path, extra, key, bound):
    text = BASE.replace("plant: {kind: linear}\n", "") if extra.startswith("plant") else BASE
    err = error_of(tmp_path, text + extra + "\n")
    assert err.key == key and bound in err.detail, str(err)
    assert err.line == text.count("\n") + 1
    assert len(str(err)) < 300


@pytest.mark.parametrize("speed, key, bound", [
    ("{su: 1.0e308, s1_e: 0.05, s1_edot: 0.25}", "su", "less than or equal to 1e+09"),
    ("{su: 1.0e-12, s1_e: 0.05, s1_edot: 0.25}", "su", "greater than or equal to 1e-09"),
    ("{su: 0.3, s1_e: 0.05, s1_edot: 1.0e12}", "s1_edot", "less than or equal to 1e+09"),
    ("{su: 0.3, s1_e: 0.05, s1_edot: 0.25, blend_s: 1.0e6}", "blend_s", "3600 s"),
])
def test_scaling_factors_are_bounded(tmp_path, speed, key, bound):
    err = error_of(tmp_path, BASE.replace("{su: 0.3, s1_e: 0.05, s1_edot: 0.25}", speed))
    assert err.key == f"autopilot.speed.{key}" and bound in err.detail, str(err)


@pytest.mark.parametrize("extra, key, bound", [
    ("initial: {vt_fps: 5000}", "initial.vt_fps", "less than or equal to 2000 ft/s"),
    ("initial: {vt_fps: 0.5}", "initial.vt_fps", "greater than or equal to 1 ft/s"),
    ("initial: {phi_rad: 3.0}", "initial.phi_rad", "1.5708 rad"),
    ("initial: {psi_rad: 7.0}", "initial.psi_rad", "less than or equal to 3.14159 rad"),
    ("initial: {x_ft: -1.0e9}", "initial.x_ft", "-2e+06 ft"),
    ("environment: {wind: {speed_kt: 1000}}", "environment.wind.speed_kt", "300 kt"),
    ("sim: {dt_s: 0.08}", "sim.dt_s", "must be at most 0.05 s on JSBSim; found 0.08"),
    ("guidance: {rollout: {derotation_deg_s: 90}}", "guidance.rollout.derotation_deg_s",
     "less than or equal to 60 deg/s"),
    ("guidance: {rollout: {rudder_gain: 0.0}}", "guidance.rollout.rudder_gain",
     "greater than 0"),
    ("guidance: {rollout: {rudder_gain: 25.0}}", "guidance.rollout.rudder_gain",
     "less than or equal to 10"),
])
def test_jsbsim_numbers_are_bounded_too(tmp_path, extra, key, bound):
    err = error_of(tmp_path, JSBSIM + extra + "\n")
    assert err.key == key and bound in err.detail, str(err)


def test_cg_is_bounded_to_the_chord(tmp_path):
    err = error_of(tmp_path, JSBSIM.replace("aircraft: f16}", "aircraft: f16, "
                                            "cg_frac_cbar: 7.5}"))
    assert err.key == "plant.cg_frac_cbar" and "less than or equal to 1" in err.detail
    # inside the chord, the aircraft's own envelope bounds it (tests/flight/test_envelope.py)


@pytest.mark.parametrize("sim, key", [
    ("sim: {dt_s: 0.0001, duration_s: 100}", "sim.dt_s"),
    ("sim: {duration_s: 3600, dt_s: 0.005}", "sim.dt_s"),
])
def test_a_run_of_more_frames_than_a_run_holds_is_refused_at_validation(tmp_path, sim, key):
    err = error_of(tmp_path, BASE + sim + "\n")
    assert (err.key, err.line) == (key, BASE.count("\n") + 1)
    assert f"a run holds at most {MAX_FRAMES:,}" in err.detail and "frames" in err.detail


def test_the_default_step_counts_against_the_frames_limit_on_the_duration(tmp_path, monkeypatch):
    monkeypatch.setattr("autoland.scenario.model.MAX_FRAMES", 1000)   # 0.02 s a frame
    err = error_of(tmp_path, BASE + "sim: {duration_s: 30}\n")
    assert err.key == "sim.duration_s" and "1,501 frames" in err.detail
    p = tmp_path / "ok.yaml"
    p.write_text(BASE + "sim: {duration_s: 19}\n")
    assert load_scenario(p).sim.duration_s == 19


def test_the_schema_limit_is_the_kernel_limit():
    from autoland.scenario import model

    assert model.MAX_FRAMES == MAX_FRAMES == 500_000


def test_every_shipped_scenario_is_inside_the_bounds(scenarios_dir):
    files = sorted(scenarios_dir.rglob("*.yaml"))
    assert len(files) >= 10
    for f in files:
        load_scenario(f)


# ----------------------------------------------------------------------------- YAML limits


def test_a_file_over_the_size_limit_is_refused_before_it_is_parsed(tmp_path):
    p = tmp_path / "big.yaml"
    p.write_text(BASE + "junk: |\n" + ("  " + "x" * 98 + "\n") * (MAX_FILE_BYTES // 100))
    t0 = time.perf_counter()
    with pytest.raises(ScenarioError, match=rf"is [0-9,]+ bytes; a scenario file may be at "
                                            rf"most {MAX_FILE_BYTES:,}$"):
        load_scenario(p)
    assert time.perf_counter() - t0 < 0.5


def test_nested_aliases_stop_at_the_expansion_limit(tmp_path):
    text = BASE + 'a0: &a0 "lol"\n' + "".join(
        f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]\n" for i in range(1, 10))
    t0 = time.perf_counter()
    err = error_of(tmp_path, text)
    assert time.perf_counter() - t0 < 2.0
    assert err.detail == f"the aliases expand to more than {MAX_VALUES:,} values"
    assert err.key == "a5" and err.line == BASE.count("\n") + 6


def test_aliases_are_counted(tmp_path):
    err = error_of(tmp_path, BASE + "b: &b 1\nx: [" + ", ".join(["*b"] * (MAX_ALIASES + 1))
                   + "]\n")
    assert err.detail == f"more than {MAX_ALIASES} aliases (*name) in the file"


@pytest.mark.parametrize("text", ["a: &a [*a]\n", "a: &a {b: [1, *a]}\n"])
def test_a_recursive_alias_is_an_error_not_a_recursion_error(tmp_path, text):
    err = error_of(tmp_path, BASE + text)
    assert err.detail == "recursive alias: an alias inside the node it names"
    assert err.line == BASE.count("\n") + 1


@pytest.mark.parametrize("depth", [MAX_DEPTH + 1, 600, 100_000])
def test_nesting_is_limited(tmp_path, depth):
    err = error_of(tmp_path, BASE + "x: " + "[" * depth + "]" * depth + "\n")
    assert err.detail.startswith(f"nested more than {MAX_DEPTH} levels deep")


def test_nesting_through_aliases_is_limited(tmp_path):
    chain = "".join(f"l{i}: &l{i} [{f'*l{i - 1}' if i else 0}]\n" for i in range(MAX_DEPTH + 2))
    err = error_of(tmp_path, BASE + chain)
    assert "nested more than 64 levels deep (aliases included)" in err.detail


def test_aliases_and_nesting_a_scenario_uses_still_load(tmp_path):
    p = tmp_path / "ok.yaml"
    p.write_text(BASE.replace("pitch: {su: 5.0, s1_e: 5.0, s1_edot: 15.0}",
                              "pitch: &pd {su: 5.0, s1_e: 5.0, s1_edot: 15.0}")
                 + "  flare: {pitch: *pd, deviation: *pd}\n"
                 "guidance: {flare: {height_ft: 30.0}}\n")
    sc = load_scenario(p)
    assert sc.autopilot.flare.pitch == sc.autopilot.glide.pitch


def test_special_files_are_refused_without_reading(tmp_path):
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    box = {}

    def load():
        try:
            load_scenario(fifo)
        except ScenarioError as exc:
            box["err"] = str(exc)

    t = threading.Thread(target=load, daemon=True)
    t.start()
    t.join(5)
    assert box.get("err") == f"{fifo}: is not a regular file (a device, FIFO or socket); " \
                             "give a file"
    zero = tmp_path / "zero.yaml"
    zero.symlink_to("/dev/zero")
    with pytest.raises(ScenarioError, match="is not a regular file"):
        load_scenario(zero)
    with pytest.raises(ScenarioError, match="is a folder"):
        load_scenario(tmp_path)
    (tmp_path / "child.yaml").write_text("extends: zero.yaml\n" + BASE)
    with pytest.raises(ScenarioError, match=r"child.yaml:1: extends: base 'zero.yaml' "
                                            r"\(/dev/zero\) is not a regular file"):
        load_scenario(tmp_path / "child.yaml")
    (tmp_path / "child2.yaml").write_text("extends: fifo.yaml\n" + BASE)
    with pytest.raises(ScenarioError, match=r"child2.yaml:1: extends: base 'fifo.yaml' .* is "
                                            r"not a regular file"):
        load_scenario(tmp_path / "child2.yaml")


@pytest.mark.parametrize("value, message", [
    ("9" * 5000, "a number too long to read"),
    ("0x" + "f" * 6000, "found an integer of more than 80 digits"),
])
def test_huge_integers_are_errors_not_tracebacks(tmp_path, value, message):
    err = error_of(tmp_path, BASE + f"sim: {{fdm_substeps: {value}}}\n")
    assert err.key == "sim.fdm_substeps" and message in err.detail and len(str(err)) < 300


def test_text_that_cannot_be_written_is_refused(tmp_path):
    err = error_of(tmp_path, BASE.replace("name: limits", 'name: "bad \\ud800"'))
    assert err.key == "name" and "not valid Unicode" in err.detail


def test_long_values_are_cut_in_messages(tmp_path):
    err = error_of(tmp_path, BASE.replace("kind: linear", "kind: " + "x" * 100_000))
    assert err.key == "plant.kind" and len(str(err)) < 300


F16_ENVELOPE = PROJECT_DIR / "scenarios" / "f16" / "envelope_mc.yaml"


@pytest.mark.parametrize("lateral, words", [
    ("{bank_limit_height_ft: null}", "needs bank_limit_height_ft at or above it"),
    ("{bank_taper_height_ft: 150.0}", "needs bank_limit_height_ft at or above it"),
    ("{bank_limit_ground_deg: 7.0}", "must not exceed bank_limit_deg (5 deg)"),
])
def test_a_bank_taper_lies_inside_its_limit(tmp_path, lateral, words):
    # a taper the kernel would never fly (no limit height above it) is refused, not ignored
    text = f"extends: {F16_ENVELOPE}\nname: taper\nautopilot:\n  lateral: {lateral}\n"
    err = error_of(tmp_path, text)
    assert (err.key, err.line) == ("autopilot.lateral", 4) and words in err.detail, str(err)
