"""The report page (index.html) and the report, schema and list commands."""

from __future__ import annotations

import json
import shutil
from html.parser import HTMLParser
from pathlib import Path

import jsonschema
import pytest
import yaml
from click.testing import CliRunner

from autoland.cli.reports import list_command, report, scenario_schema, schema
from autoland.errors import InputError
from autoland.report.files import write_run
from autoland.report.html import render_html, scenario_yaml
from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR
from autoland.scenario.yamlsrc import load_yaml
from autoland.sim.build import simulate
from autoland.sim.result import RunResult

ROOT = PROJECT_DIR

SHORT = """\
name: short report run
description: a five-second glide for the report tests
plant: {kind: linear}
initial: {dvt_fps: 5.0, h_ft: 1000.0}
autopilot:
  glide:
    pitch: {su: 5.0, s1_e: 5.0, s1_edot: 15.0, s2_e: 6.0, th_e: 0.01}
    deviation: {su: 8.0, s1_e: 0.02, s1_edot: 0.002}
  speed: {su: 0.3, s1_e: 0.05, s1_edot: 0.25}
  capture_dwell_s: 0.0
sim: {duration_s: 5.0}
specs:
  - {name: stays near the path, quantity: d_ft, abs_max: 1000.0, after_s: 1.0}
  - {name: elevator rate, quantity: elevator_rate_dps, abs_max: 0.001}
  - {name: touches down, quantity: touchdown.sink_rate_fps, max: 2.0}
"""


class Tags(HTMLParser):
    """Every start tag with its attributes, and the page's text."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.tags: list[tuple[str, dict]] = []
        self.text: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))

    def handle_data(self, data):
        self.text.append(data)


def parse(html: str) -> Tags:
    t = Tags()
    t.feed(html)
    return t


def fly(folder: Path, text: str = SHORT, name: str = "short.yaml") -> Path:
    src = folder / name
    src.write_text(text, encoding="utf-8")
    sc = load_scenario(src)
    out = folder / "run"
    write_run(simulate(sc), out)
    return out


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    return fly(tmp_path_factory.mktemp("report"))


def test_write_run_writes_a_self_contained_index(run_dir):
    html = (run_dir / "index.html").read_text(encoding="utf-8")
    page = parse(html)
    assert not [t for t, _ in page.tags if t in ("script", "link", "iframe", "object")]
    assert "@import" not in html and "url(" not in html and "//" not in html.replace(
        "http://www.w3.org", "")  # no network address of any kind (no CDN, no font)
    imgs = [a for t, a in page.tags if t == "img"]
    pngs = sorted(p.name for p in run_dir.glob("*.png"))
    assert sorted(a["src"] for a in imgs) == pngs and len(pngs) == 6
    assert all(a.get("alt") for a in imgs)
    assert all((run_dir / a["src"]).is_file() for a in imgs)
    hrefs = {a["href"] for t, a in page.tags if t == "a"}
    assert {"timeseries.csv", "summary.json", "scenario.json"} <= hrefs
    assert not list(run_dir.glob(".*")), "temporary files left behind"


def test_the_page_shows_status_verdicts_events_phases_and_the_scenario(run_dir):
    text = " ".join(" ".join(parse((run_dir / "index.html").read_text()).text).split())
    summary = json.loads((run_dir / "summary.json").read_text())
    assert "short report run" in text and "a five-second glide for the report tests" in text
    assert "FAILED" in text and "1 of 3 specs passed" in text
    for spec in summary["specs"]:
        assert spec["name"] in text
    assert text.count("PASS") >= 1 and text.count("FAIL") >= 3
    assert "|d| ≤ 1000" in text and "t > 1 s" in text  # bound and window from the scenario
    assert "no touchdown" in text  # the verdict's detail
    assert "No touchdown in this run." in text
    assert "track 0 5 5 |d| and |gamma - gamma_d| inside tolerance since t = 0.00 s" in text
    assert "glide.pitch 5 5 15 6" in text  # the FLC table
    assert "name: short report run" in text  # the scenario echoed as YAML


def test_a_touchdown_and_its_state_are_shown(tmp_path):
    sc_path = ROOT / "tests" / "cases" / "flare_linear.yaml"   # frozen: a flare that passes
    run = fly(tmp_path, sc_path.read_text(), "flare.yaml")
    text = " ".join(" ".join(parse((run / "index.html").read_text()).text).split())
    td = json.loads((run / "summary.json").read_text())["touchdown"]
    assert f"sink rate {td['sink_rate_fps']:.4g} ft/s" in text
    assert "touchdown" in text and "main gear on the runway" in text
    assert "flare 0 5.64 5.64 scenario starts in the flare" in text
    assert "PASSED" in text and "6 of 6 specs passed" in text


def test_every_string_from_the_scenario_and_results_is_escaped(tmp_path):
    evil = '<script>alert("x")</script>&<b onmouseover=1>'
    text = SHORT.replace("name: short report run", f"name: '{evil}'").replace(
        "description: a five-second glide for the report tests", f"description: '{evil}'"
    ).replace("name: elevator rate", f"name: '{evil}'")
    run = fly(tmp_path, text)
    summary = json.loads((run / "summary.json").read_text())
    summary["reason"] = evil
    summary["status"] = "failed"
    summary["events"] = [{"name": evil, "t_s": 1.0, "cause": evil}]
    (run / "summary.json").write_text(json.dumps(summary))
    html = render_html(RunResult.load(run), run)
    assert "<script" not in html and "<b onmouseover" not in html
    assert "&lt;script&gt;alert(&#34;x&#34;)&lt;/script&gt;&amp;&lt;b onmouseover=1&gt;" in html
    page = parse(html)
    assert not [t for t, _ in page.tags if t in ("script", "b")]
    assert "".join(page.text).count(evil) >= 6  # title, h1, description, reason, spec, event


def test_the_scenario_echo_reads_back_as_the_same_data(run_dir):
    data = json.loads((run_dir / "scenario.json").read_text())
    assert yaml.safe_load(scenario_yaml(data)) == data
    multi = {"name": "x", "description": "line one\nline two\n", "specs": [{"a": 1}]}
    assert yaml.safe_load(scenario_yaml(multi)) == multi


def test_report_rebuilds_figures_and_page_without_flying(run_dir, tmp_path, monkeypatch):
    copy = tmp_path / "copy"
    shutil.copytree(run_dir, copy)
    for p in [*copy.glob("*.png"), copy / "index.html"]:
        p.unlink()

    def no_flying(*a, **k):
        raise AssertionError("report must not fly")

    monkeypatch.setattr("autoland.sim.build.simulate", no_flying)
    r = CliRunner().invoke(report, [str(copy)])
    assert r.exit_code == 0, r.output
    assert sorted(p.name for p in copy.glob("*.png")) == sorted(
        p.name for p in run_dir.glob("*.png"))
    assert (copy / "index.html").read_text().count("<img") == 6
    (copy / "index.html").unlink()
    r = CliRunner().invoke(report, [str(copy), "--no-figures"])
    assert r.exit_code == 0 and r.output.strip() == str(copy / "index.html")


def test_report_on_a_folder_that_is_no_run_is_bad_input(tmp_path):
    r = CliRunner().invoke(report, [str(tmp_path)])
    assert isinstance(r.exception, InputError) and "not a run folder" in str(r.exception)
    r = CliRunner().invoke(report, [str(tmp_path / "missing")])
    assert isinstance(r.exception, InputError) and "no such folder" in str(r.exception)
    with pytest.raises(InputError, match="summary.json missing"):
        RunResult.load(tmp_path)


def test_schema_checks_the_scenario_files_and_catches_mistakes(tmp_path):
    s = scenario_schema()
    assert s["$schema"].startswith("https://json-schema.org/") and s["title"]
    assert "extends" in s["properties"]
    validator = jsonschema.Draft202012Validator(s)
    files = sorted((ROOT / "scenarios").rglob("*.yaml"))
    assert files
    for f in files:
        data, _ = load_yaml(f.read_text(), str(f))
        errors = list(validator.iter_errors(data))
        assert not errors, f"{f}: {errors[0].message}"
    good, _ = load_yaml(SHORT, "short")
    assert validator.is_valid(good)
    assert not validator.is_valid({**good, "colour": "red"})  # unknown key
    assert not validator.is_valid({**good, "sim": {"duration_s": "long"}})  # wrong type
    # no autopilot: the aircraft's design of record (the loader's), so valid; no plant: not
    assert validator.is_valid({"name": "no autopilot", "plant": {"kind": "linear"}})
    assert not validator.is_valid({"name": "no plant"})
    assert validator.is_valid({"extends": "base.yaml", "name": "only a name"})
    # an extends file may give part of a nested section, but nothing unknown or mistyped
    assert validator.is_valid({"extends": "b.yaml", "autopilot": {"lateral": {"yaw_on": "crab"}}})
    assert not validator.is_valid({"extends": "b.yaml", "autopilot": {"glide": {"pich": {}}}})
    assert not validator.is_valid({"extends": "b.yaml", "sim": {"duration_s": "long"}})
    assert not validator.is_valid({"name": "n", "plant": {"kind": "linear"},
                                   "autopilot": {"lateral": {"yaw_on": "crab"}}})
    out = tmp_path / "scenario.schema.json"
    r = CliRunner().invoke(schema, ["--out", str(out)])
    assert r.exit_code == 0 and json.loads(out.read_text()) == s
    r = CliRunner().invoke(schema, [])
    assert json.loads(r.output) == s


def test_list_names_the_aircraft_and_the_scenarios():
    r = CliRunner().invoke(list_command, [])
    assert r.exit_code == 0, r.output
    assert "transport" in r.output and "737" in r.output
    assert "scenarios/paper/glide_linear.yaml" in r.output
    assert "paper glide path, linear transport" in r.output
    data = json.loads(CliRunner().invoke(list_command, ["--json"]).output)
    assert "transport" in data["project_aircraft"] and "c172x" in data["stock_aircraft"]
    flare = next(s for s in data["scenarios"] if s["path"].endswith("flare_linear.yaml"))
    assert flare["name"] == "paper flare, linear transport" and flare["error"] is None


@pytest.mark.parametrize("command", [report, schema, list_command])
def test_help_shows_an_example(command):
    r = CliRunner().invoke(command, ["--help"])
    assert r.exit_code == 0 and "Example" in r.output
