"""The batch page and what a campaign writes: --figures worst:N, member pages that state
their own drawn values, the members table with every dispersed value, one scatter a spec,
the footprint with failures coloured, one note a tail-fit reason, no fit to counts, and
the console's progress (a bar on a terminal, plain lines in a log)."""

from __future__ import annotations

import csv
import io
import json
import re
import shutil
from html.parser import HTMLParser
from pathlib import Path

import pytest
from click.testing import CliRunner

from autoland.batch.policy import parse_policy
from autoland.batch.reports import exceedance, severity
from autoland.batch.stats import campaign_statistics
from autoland.cli import main
from autoland.cli.progress import BatchProgress, clock_text
from autoland.errors import InputError
from autoland.scenario.model import SpecConfig

FLARE = Path(__file__).resolve().parents[1] / "cases" / "flare_linear.yaml"  # frozen
RUNS = 24
WORST = 6


@pytest.fixture(scope="module")
def campaign(tmp_path_factory) -> Path:
    """24 members of the paper's flare, some off the flare path (they fail), one that
    diverges at once; flown with --figures worst:6."""
    d = tmp_path_factory.mktemp("mc")
    shutil.copy(FLARE, d / "flare_linear.yaml")
    (d / "mc.yaml").write_text(
        "extends: flare_linear.yaml\nname: flare campaign\nmonte_carlo:\n"
        f"  runs: {RUNS}\n  seed: 5\n  dispersions:\n"
        "    initial.theta_rad: {choice: [-0.04, -0.04, -0.04, -0.04, -0.04, -0.04, -0.04, "
        "-0.04, -0.04, -0.04, -0.04, 1.5]}\n"
        "    initial.h_ft: {normal: {std: 1.5}}\n"
        "    autopilot.flare.pitch.su: {normal: {std: 2.0}}\n")
    out = d / "out"
    r = CliRunner().invoke(main, ["batch", str(d / "mc.yaml"), "--out", str(out), "--workers",
                                  "1", "--figures", f"worst:{WORST}"])
    assert r.exit_code == 1, r.output
    return out


def _rows(out: Path) -> list[dict]:
    return list(csv.DictReader(io.StringIO((out / "summary.csv").read_text())))


def test_policies_parse_and_a_bad_one_is_a_one_line_error():
    assert parse_policy("worst:10") == ("worst", 10)
    assert parse_policy("failed") == ("failed", None) and parse_policy("none") == ("none", None)
    for bad in ("worst", "worst:x", "worst:-1", "some", "all:2"):
        with pytest.raises(InputError, match="expected none, failed, all or worst:N"):
            parse_policy(bad)
    r = CliRunner().invoke(main, ["batch", str(FLARE), "--figures", "best:3"])
    assert r.exit_code == 2 and r.output.count("\n") == 1 and "Traceback" not in r.output


def test_worst_runs_come_first_by_how_far_beyond_a_limit():
    spec = SpecConfig(name="rate", quantity="elevator_rate_dps", abs_max=40.0)
    pitch = SpecConfig(name="pitch", quantity="touchdown.pitch_deg", min=0.0, max=5.0)
    assert exceedance({"value": 50.0}, spec) == pytest.approx(0.25)
    assert exceedance({"value": -1.0}, pitch) == pytest.approx(1.0)      # limit 0: in deg
    assert exceedance({"value": None}, pitch) == float("inf")
    rec = {"status": "ok", "specs": [{"name": "rate", "value": 44.0, "passed": False}]}
    worse = {"status": "ok", "specs": [{"name": "rate", "value": 60.0, "passed": False}]}
    died = {"status": "failed", "specs": []}
    order = sorted([rec, worse, died], key=lambda r: severity(r, [spec, pitch]))
    assert order == [died, worse, rec]


def test_worst_n_writes_reports_for_the_n_worst_failures_only(campaign):
    rows = _rows(campaign)
    failed = [r for r in rows if r["passed"] == "false"]
    assert len(rows) == RUNS and len(failed) > WORST
    reported = sorted(p.parent.name for p in campaign.glob("*/index.html"))
    assert len(reported) == WORST
    diverged = [r["run_id"] for r in rows if r["status"] == "failed"]
    assert 0 < len(diverged) < WORST and set(diverged) <= set(reported)  # failed to fly: worst
    records = {r["run_id"]: json.loads((campaign / r["run_id"] / "summary.json").read_text())
               for r in failed}
    specs = [SpecConfig(**{k: v for k, v in s.items() if v is not None})
             for s in json.loads((campaign / reported[-1] / "scenario.json").read_text())
             ["specs"]]
    by_name = {s.name: s for s in specs}

    def beyond(run_id):
        return max(exceedance(v, by_name[v["name"]]) for v in records[run_id]["specs"]
                   if not v["passed"])
    flew = [r for r in reported if r not in diverged]
    others = [r["run_id"] for r in failed if r["run_id"] not in reported]
    assert min(beyond(r) for r in flew) >= max(beyond(r) for r in others)
    for run_id in reported:
        assert records[run_id]["batch"]["report"] is True
    for r in rows:                                # no time history for the others
        assert (campaign / r["run_id"] / "timeseries.csv").exists() == (r["run_id"] in
                                                                         reported)


def test_a_member_page_states_its_own_drawn_conditions(campaign):
    rows = {r["run_id"]: r for r in _rows(campaign)}
    page_path = next(p for p in sorted(campaign.glob("*/index.html"))
                     if rows[p.parent.name]["status"] == "ok")
    text = " ".join(page_path.read_text().split())
    row = rows[page_path.parent.name]
    assert f"Member {row['member']} of the Monte Carlo campaign" in text
    h_ft = float(row["disp:initial.h_ft"])
    assert f"<code>initial.h_ft</code> = <strong>{h_ft:.4g}</strong> ft" in text
    assert "The campaign's base scenario, before the draws:" in text


class _Tables(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.tables, self._cell = [], None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table":
            self.tables.append({"class": a.get("class", ""), "head": [], "rows": []})
        elif tag == "tr" and self.tables:
            self.tables[-1]["rows"].append([])
        elif tag in ("td", "th") and self.tables:
            self._cell = [tag, a, ""]

    def handle_data(self, data):
        if self._cell is not None:
            self._cell[2] += data

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self.tables[-1]["rows"][-1].append((self._cell[0], self._cell[1],
                                                " ".join(self._cell[2].split())))
            self._cell = None


def test_the_members_table_has_every_dispersed_value_the_verdict_and_links(campaign):
    page = (campaign / "index.html").read_text()
    t = _Tables()
    t.feed(page)
    members, = [x for x in t.tables if "members" in x["class"]]
    head = [c[2] for c in members["rows"][0]]
    assert head == ["member", "member seed", "initial.theta_rad", "initial.h_ft",
                    "pitch.su", "verdict", "why it failed"]
    body = members["rows"][1:]
    rows = _rows(campaign)
    assert len(body) == RUNS
    for cells, row in zip(body, rows, strict=True):
        assert cells[0][2] == row["member"]
        assert float(cells[3][1]["data-sort"]) == float(row["disp:initial.h_ft"])
        assert cells[5][2] == ("PASS" if row["passed"] == "true" else "FAIL")
    linked = re.findall(r'href="([^"]+)/index.html"', page)
    assert sorted(linked) == sorted(p.parent.name for p in campaign.glob("*/index.html"))
    assert "flare campaign (member" not in page.split("Members")[1]   # no name on every row
    assert page.count("<script") == 1 and "<script src" not in page   # sorting, inline


def test_one_note_for_each_reason_a_tail_fit_is_not_given(campaign):
    page = " ".join((campaign / "index.html").read_text().split())
    note = f"tail fit unavailable: {RUNS} runs, it needs at least 50"
    assert page.count(note) == 1 and '<sup class="ref">1</sup>' in page
    assert f"<li>{note}</li>" in page


def test_counts_get_no_fitted_distribution():
    spec = SpecConfig(name="no bounce", quantity="touchdown.bounces", max=0.0)
    records = [{"specs": [{"name": "no bounce", "value": float(k % 3), "passed": k % 3 == 0}]}
               for k in range(60)]
    s, = campaign_statistics(records, [spec])
    assert s.p_normal_runs is None and s.p_tail is None
    assert s.tail.note == "a count: no distribution is fitted to whole numbers"
    assert s.p_observed == pytest.approx(40 / 60)


def test_a_scatter_for_each_spec_and_the_footprint(campaign):
    page = (campaign / "index.html").read_text()
    scatters = sorted(p.name for p in campaign.glob("mc-mc-scatter-*.png"))
    assert len(scatters) == 6 and all(f'src="{n}"' in page for n in scatters)
    assert "the runs that failed it in red" in page
    assert "Touchdown footprint over the runway" in page and "the runs that failed a spec in red" \
        in page
    assert sum(p.stat().st_size for p in campaign.glob("mc-*.png")) < 1_500_000


class _Clock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


def test_progress_in_a_log_is_plain_lines_with_failures_and_time_left():
    out, clock = io.StringIO(), _Clock()
    bar = BatchProgress(20, stream=out, tty=False, clock=clock)
    for k in range(20):
        clock.t += 0.5
        bar({"passed": k % 4 != 0}, True)
    bar.close()
    lines = out.getvalue().splitlines()
    assert len(lines) == 10 and "\r" not in out.getvalue()
    assert lines[0] == "runs 2/20 (10%), 1 failed, 0:01 flown, 0:09 left"
    assert lines[-1] == "runs 20/20 (100%), 5 failed, 0:10 flown, done"
    assert clock_text(3725) == "1:02:05" and clock_text(7) == "0:07"


def test_progress_on_a_terminal_is_one_line_redrawn():
    out, clock = io.StringIO(), _Clock()
    bar = BatchProgress(4, stream=out, tty=True, clock=clock)
    for _ in range(4):
        clock.t += 1.0
        bar({"passed": False}, True)
    bar.close()
    text = out.getvalue()
    assert text.count("\r") == 4 and text.endswith("\n") and text.count("\n") == 1
    assert "[" in text and "runs 4/4 (100%), 4 failed, 0:04 flown, done" in text


def test_each_tail_estimate_names_the_exceedances_and_threshold_it_rests_on():
    """Sink rates over 200 runs, the bound 6: the GPD's basis is the 20 runs over the 90 %
    quantile, named in ft/s inside the bound; without an estimate (a count) nothing."""
    import numpy as np

    from autoland.batch.html import stats_rows
    from autoland.report.html import fmt_num

    sink = 2.0 + np.random.default_rng(7).exponential(0.5, 200)
    spec = SpecConfig(name="sink", quantity="touchdown.sink_rate_fps", max=6.0)
    records = [{"specs": [{"name": "sink", "value": float(v), "passed": v <= 6.0}]}
               for v in sink]
    s, = campaign_statistics(records, [spec])
    (row,), _ = stats_rows([s])
    inside = 6.0 - float(np.quantile(sink, 0.9))
    assert s.tail.method == "GPD" and s.tail.exceedances == 20
    assert row["tail_basis"] == f"20 of 200 runs over {fmt_num(inside)} inside"
    assert row["bound"] == "sink_rate \u2264 6"             # as the run page writes it
    count = SpecConfig(name="no bounce", quantity="touchdown.bounces", max=0.0)
    c, = campaign_statistics([{"specs": [{"name": "no bounce", "value": 0.0, "passed": True}]}
                              for _ in range(60)], [count])
    assert stats_rows([c])[0][0]["tail_basis"] == ""
    failing = [{"specs": [{"name": "sink", "value": v, "passed": v <= 6.0}]}
               for v in np.random.default_rng(8).normal(6.0, 1.0, 200)]  # half beyond
    f, = campaign_statistics(failing, [spec])
    assert f.tail.method == "observed"
    assert stats_rows([f])[0][0]["tail_basis"] == "observed, 200 runs"
