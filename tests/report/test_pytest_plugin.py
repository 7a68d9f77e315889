"""The pytest plugin: scenario files collected as test items (small linear-model flights
written into a pytester folder)."""

import importlib.util
from importlib.metadata import entry_points

import pytest

from autoland.pytest_plugin import is_scenario_file
from autoland.scenario.loader import PROJECT_DIR as ROOT

pytest_plugins = ["pytester"]

# the paper's flare, shortened: lands at about 1.3 ft/s within 6 s
FLARE = """\
name: short flare
plant: {kind: linear}
initial: {dvt_fps: 0.0, alpha_rad: 0.0, theta_rad: -0.04, q_rps: 0.0, h_ft: 30.0}
guidance:
  start_in: flare
  flare: {height_ft: 30.0, tau_s: 2.667, aim_ft: 0.5979}
autopilot:
  glide:
    pitch:     {su: 6.0, s1_e: 13.0, s1_edot: 3.6}
    deviation: {su: 5.0, s1_e: 0.012, s1_edot: 0.002}
  flare:
    pitch:     {su: 35.37, s1_e: 5.047, s1_edot: 5.294, s2_e: 7.005, s2_edot: 3.295,
                th_e: 0.00038}
    deviation: {su: 23.99, s1_e: 0.04107, s1_edot: 0.02738, s2_e: 0.0373, s2_edot: 0.08909,
                th_e: 0.06141}
  speed:       {su: 0.3, s1_e: 0.05, s1_edot: 0.5}
sim: {dt_s: 0.02, duration_s: 10.0}
specs:
  - {name: soft touchdown, quantity: touchdown.sink_rate_fps, max: 2.0}
  - {name: too soft, quantity: touchdown.sink_rate_fps, max: 0.5}
  - {name: flare path followed, quantity: h_err_ft, abs_max: 6.0, after_s: 1}
"""


def _outcomes(reprec) -> dict:
    """Outcome of each item of an ``inline_run``, by the item's name."""
    return {r.nodeid.split("::", 1)[1]: r.outcome
            for r in reprec.getreports("pytest_runtest_logreport") if r.when == "call"}


def test_the_plugin_is_registered_by_the_package():
    eps = entry_points(group="pytest11")
    assert any(ep.name == "autoland" and ep.value == "autoland.pytest_plugin" for ep in eps)


def test_the_test_suite_holds_no_scenario_file_it_would_collect():
    """``python -m pytest`` (testpaths = tests) must collect what it did before the plugin:
    the only scenario files under tests/ are the frozen cases the harness's own tests fly
    (``tests/cases/``), a folder ``tests/conftest.py`` tells pytest not to collect."""
    found = [p for p in (ROOT / "tests").rglob("*") if p.suffix in (".yaml", ".yml")]
    cases = ROOT / "tests" / "cases"
    assert {p.parent for p in found if is_scenario_file(p)} <= {cases}
    spec = importlib.util.spec_from_file_location("_conftest", ROOT / "tests" / "conftest.py")
    conftest = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(conftest)
    assert "cases" in conftest.collect_ignore and conftest.CASES == cases
    assert all(is_scenario_file(p) for p in (ROOT / "scenarios" / "paper").glob("*.yaml"))


def test_a_scenario_is_a_run_item_and_one_item_per_spec(pytester):
    pytester.makefile(".yaml", flare=FLARE)
    reprec = pytester.inline_run("-p", "no:cacheprovider")
    assert _outcomes(reprec) == {"run": "passed", "soft touchdown": "passed",
                                 "too soft": "failed", "flare path followed": "passed"}


def test_a_failed_spec_reports_quantity_value_and_limit(pytester):
    pytester.makefile(".yaml", flare=FLARE)
    result = pytester.runpytest("-p", "no:cacheprovider")
    result.assert_outcomes(passed=3, failed=1)
    out = result.stdout.str()
    result.stdout.re_match_lines([
        r"spec 'too soft' failed: touchdown.sink_rate_fps = 1\.\d+, limit sink_rate <= 0\.5$"])
    assert "Traceback" not in out and "pytest_plugin.py" not in out


def test_the_scenario_is_flown_once_per_file(pytester, monkeypatch):
    import autoland.sim.build as build

    calls = []
    real = build.simulate
    monkeypatch.setattr(build, "simulate", lambda sc: calls.append(sc.name) or real(sc))
    pytester.makefile(".yaml", flare=FLARE)
    pytester.inline_run("-p", "no:cacheprovider").assertoutcome(passed=3, failed=1)
    assert calls == ["short flare"]


def test_a_yaml_file_that_is_not_a_scenario_is_not_collected(pytester):
    pytester.makefile(".yaml", ci="jobs:\n  build:\n    plant: x\n    autopilot: y\n",
                      compose="services:\n  web: {image: nginx}\nextends: base.yaml\n",
                      lint="extends: eslint:recommended\nrules: {}\n")
    result = pytester.runpytest("-p", "no:cacheprovider")
    assert result.ret == pytest.ExitCode.NO_TESTS_COLLECTED
    result.assert_outcomes()


def test_a_scenario_that_does_not_load_is_one_failing_item(pytester):
    pytester.makefile(".yaml", broken=FLARE.replace("su: 0.3,", "su: fast,"))
    result = pytester.runpytest("-p", "no:cacheprovider")
    result.assert_outcomes(failed=1)
    result.stdout.re_match_lines([r".*broken\.yaml:16: autopilot\.speed\.su: Input should be "
                                  r"a valid number.*"])
    assert "broken.yaml::load" in result.stdout.str()


def test_a_yaml_syntax_error_in_a_scenario_is_reported_not_skipped(pytester):
    pytester.makefile(".yaml", broken=FLARE.replace("name: short flare", "name: [unclosed"))
    result = pytester.runpytest("-p", "no:cacheprovider")
    result.assert_outcomes(failed=1)
    assert "YAML syntax" in result.stdout.str()


WRONG_SIGN = """\
name: wrong sign
plant: {kind: linear}
initial: {theta_rad: 0.1}
autopilot:
  glide:
    pitch:     {su: 6.0, s1_e: 13.0, s1_edot: 3.6}
    deviation: {su: 5.0, s1_e: 0.012, s1_edot: 0.002}
  speed:       {su: 0.3, s1_e: 0.05, s1_edot: 0.5}
  controller: pid
  pid:         # positive feedback: the pitch runs away
    glide:
      pitch:     {kp: 100.0, kd: 30.0, u_max: 20.0}
      deviation: {kp: 0.1, kd: 0.01, u_max: 4.0}
    speed:       {kp: 0.02, kd: 0.2, u_max: 0.26}
sim: {duration_s: 30.0}
specs:
  - {name: soft touchdown, quantity: touchdown.sink_rate_fps, max: 2.0}
  - {name: path held, quantity: d_ft, abs_max: 100000.0}
"""


def test_a_failed_run_fails_its_run_item_with_the_reason(pytester):
    pytester.makefile(".yaml", dive=WRONG_SIGN)
    result = pytester.runpytest("-p", "no:cacheprovider")
    result.assert_outcomes(failed=3)
    result.stdout.re_match_lines([
        r"run failed: diverged at t = [\d.]+ s: airspeed [\d.]+ ft/s below 50.0 ft/s$",
        r"spec 'soft touchdown' not met: touchdown.sink_rate_fps = no touchdown: the run "
        r"failed \(diverged at t = [\d.]+ s: .*\), limit sink_rate <= 2$",
        # passed on the part flown, but not judged on a failed run
        r"spec 'path held' not met: d_ft = [\d.]+, limit \|d\| <= 1e\+05; on a run that "
        r"failed .*"])


def test_an_extends_child_of_a_scenario_is_collected(pytester):
    pytester.makefile(".yaml", base=FLARE)
    pytester.makefile(".yaml", child="extends: base.yaml\nname: child\nspecs: []\n")
    assert is_scenario_file(pytester.path / "child.yaml")
    result = pytester.runpytest("-p", "no:cacheprovider", "child.yaml")
    result.assert_outcomes(passed=1)       # the run item only: the child has no specs


def test_a_flight_that_raises_is_shown_in_full_once(pytester, monkeypatch):
    import autoland.sim.build as build

    def broken(sc):
        raise RuntimeError("a bug in the harness")

    monkeypatch.setattr(build, "simulate", broken)
    pytester.makefile(".yaml", flare=FLARE)
    result = pytester.runpytest("-p", "no:cacheprovider")
    result.assert_outcomes(failed=4)
    out = result.stdout.str()
    assert out.count("RuntimeError: a bug in the harness") >= 1
    assert out.count("Traceback") <= 1 and out.count("def broken") == 1
    result.stdout.re_match_lines([r"spec 'too soft' not judged: the flight did not run "
                                  r"\(RuntimeError: a bug in the harness; see ::run\)"])
