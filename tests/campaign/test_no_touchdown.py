"""A campaign whose members never land reports them as failures everywhere: the console,
``summary.csv``, ``statistics.json``, JUnit and the HTML page; P(no touchdown) on its own,
and no probability over the members that happened to land only."""

import csv
import json
import xml.etree.ElementTree as ET

import pytest
from click.testing import CliRunner

from autoland.batch.stats import campaign_statistics, no_touchdown
from autoland.cli import main
from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR

FLARE_MC = PROJECT_DIR / "tests" / "cases" / "flare_mc.yaml"   # frozen: lands at 5.6 s


@pytest.fixture(scope="module")
def floated(tmp_path_factory):
    """Six members of the paper's flare campaign, each flown for 5.65 s: they touch down
    between 5.42 and 5.76 s, so the three with a late touchdown are still in the air."""
    tmp = tmp_path_factory.mktemp("float")
    p = tmp / "float_mc.yaml"
    p.write_text(f"extends: {FLARE_MC}\nname: floats\nsim: {{duration_s: 5.65}}\n"
                 "monte_carlo: {runs: 6}\n", encoding="utf-8")
    out = tmp / "out"
    r = CliRunner().invoke(main, ["batch", str(p), "--out", str(out), "--workers", "1",
                                  "--junit", str(out / "junit.xml")])
    return r, out


def test_the_console_counts_the_members_in_the_air_as_failures(floated):
    r, out = floated
    assert r.exit_code == 1, r.output
    stats = json.loads((out / "statistics.json").read_text())["campaigns"][0]
    n = stats["no_touchdown"]["count"]
    assert n == 3                                        # members 0, 1, 2 (see the fixture)
    assert f"P(no touchdown): {n}/6" in r.output
    sink = next(line for line in r.output.splitlines()
                if line.strip().startswith("sink rate at touchdown") and "sink_rate <= 2" in line)
    assert f"+{n} missing/6" in sink
    assert "no touchdown: still" in r.output


def test_summary_csv_and_statistics_json_count_the_missing(floated):
    _, out = floated
    rows = list(csv.DictReader((out / "summary.csv").open()))
    air = [r for r in rows if r["touched_down"] == "false"]
    assert air and all(r["sink rate at touchdown:pass"] == "false" and r["passed"] == "false"
                       for r in air)
    stats = json.loads((out / "statistics.json").read_text())["campaigns"][0]
    assert stats["runs"] == 6 and stats["no_touchdown"]["count"] == len(air)
    side = next(s for s in stats["specs"]
                if s["name"] == "sink rate at touchdown" and s["side"] == "max")
    assert side["runs"] == 6 and side["missing"] == len(air)
    assert side["values"] == 6 - len(air) and side["failures"] >= len(air)
    assert side["p_observed"] == pytest.approx((side["beyond"] + len(air)) / 6)
    assert set(side["percentiles"]) == {"p1", "p5", "p50", "p95", "p99"}


def test_junit_and_the_html_page_say_no_touchdown(floated):
    _, out = floated
    cases = ET.parse(out / "junit.xml").getroot().iter("testcase")
    messages = [f.get("message") for c in cases for f in c.iter("failure")]
    assert any("sink rate at touchdown: no touchdown: still" in m for m in messages)
    page = (out / "index.html").read_text()
    assert "never touched down" in page and "P(no touchdown)" in page


def test_a_probability_never_leaves_a_failure_out_of_its_denominator():
    nominal = load_scenario(FLARE_MC)
    spec = next(s for s in nominal.specs if s.name == "sink rate at touchdown")
    landed = [{"passed": True, "touchdown": {"sink_rate_fps": 1.0},
               "specs": [{"name": spec.name, "value": 1.0 + 0.01 * i, "passed": True}]}
              for i in range(60)]
    air = [{"passed": False, "touchdown": None,
            "specs": [{"name": spec.name, "value": None, "passed": False,
                       "detail": "no touchdown"}]} for _ in range(40)]
    side = next(s for s in campaign_statistics(landed + air, [spec]) if s.side == "max")
    assert (side.runs, side.n, side.missing, side.failures) == (100, 60, 40, 40)
    assert side.p_observed == pytest.approx(0.40)
    assert side.p_tail is None or side.p_tail >= 0.40
    assert side.p_normal_runs == pytest.approx(0.40, abs=1e-4)   # the fit's own tail: 1.6e-5
    assert no_touchdown(landed + air).p_observed == pytest.approx(0.40)
