"""``autoland batch`` and ``run`` against a hostile or unlucky user (issue 13): run ids
that cannot leave ``--out``, per-run timeouts, outputs that are links or devices, two
batches on one folder, unwritable outputs and a full disk, ``--resume`` after worker
deaths and timeouts, every worker death reported, JUnit and CSV safe for any text, and
SIGTERM while a file is written. Every campaign is the paper's flare on its linear model
(a run flies in about 15 ms), frozen as it was before issue 15 (``tests/cases/``): a landing
that passes every spec."""

import csv
import io
import json
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from click.testing import CliRunner

from autoland.batch.executors import process_pool, serial
from autoland.batch.junit import junit_xml
from autoland.batch.outputs import write_outputs
from autoland.batch.plan import build_plan, find_scenarios
from autoland.batch.runner import run_batch, run_limit_s
from autoland.batch.store import write_outcome
from autoland.batch.table import csv_text
from autoland.batch.worker import WORKER_DIED, FlightTask, RunOutcome, fly
from autoland.cli import main
from autoland.folderlock import FolderLock
from autoland.fsutil import LOCK_NAME
from autoland.scenario.loader import PROJECT_DIR

FLARE = Path(__file__).resolve().parents[1] / "cases" / "flare_linear.yaml"  # frozen
GENTLE = ("    initial.h_ft: {normal: {std: 0.1}}\n"
          "    autopilot.flare.pitch.su: {normal: {std: 1.5}}\n")


def campaign(tmp_path: Path, runs: int, dispersions: str = GENTLE, name: str = "mc") -> Path:
    shutil.copy(FLARE, tmp_path / "flare_linear.yaml")
    p = tmp_path / f"{name}.yaml"
    p.write_text(f"extends: flare_linear.yaml\nname: {name}\nmonte_carlo:\n  runs: {runs}\n"
                 f"  seed: 3\n  dispersions:\n{dispersions}")
    return p


def invoke(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def cli(*args, preexec_fn=None, timeout=120):
    return subprocess.run([sys.executable, "-m", "autoland.cli", *map(str, args)],
                          capture_output=True, text=True, timeout=timeout,
                          preexec_fn=preexec_fn, env={**os.environ,
                                                      "PYTHONDONTWRITEBYTECODE": "1"})


def read_csv(path: Path) -> list[dict]:
    return list(csv.DictReader(io.StringIO(path.read_text())))


def hidden_files(folder: Path) -> list[Path]:
    return [p for p in folder.rglob(".*")]


def one_error_line(stderr: str) -> str:
    """The one error line of ``stderr``, warnings apart (the frozen flare switches against
    the paper's law, which ``autoland run`` says on a line of its own)."""
    lines = [x for x in stderr.strip().splitlines() if not x.startswith("autoland: warning: ")]
    assert len(lines) == 1 and "Traceback" not in stderr, stderr
    assert lines[0].startswith("autoland: error: "), stderr
    return lines[0]


# fliers for injected faults: module level, so that worker processes can unpickle them


def hanging_in_c_flier(task):
    """Member 2 hangs inside C code (a regular expression that backtracks for ever):
    no Python signal handler can stop it, only ending its process."""
    if task.job.member == 2:
        re.match(r"(a+)+$", "a" * 64 + "b")
    return fly(task)


def sleeping_flier(task):
    """Member 1 never finishes (a Python loop)."""
    if task.job.member == 1:
        while True:
            time.sleep(0.01)
    return fly(task)


def faulty_flier(task):
    """Member 1 hangs (in C), member 3 kills its worker."""
    if task.job.member == 3:
        os.kill(os.getpid(), signal.SIGKILL)
    if task.job.member == 1:
        re.match(r"(a+)+$", "a" * 64 + "b")
    return fly(task)


def dies_once_flier(task):
    """Member 2 kills its worker the first time it flies, then lands."""
    marker = Path(task.job.scenario_file).parent / "member-2-died"
    if task.job.member == 2 and not marker.exists():
        marker.touch()
        os.kill(os.getpid(), signal.SIGKILL)
    return fly(task)


# ----------------------------------------------------------------------------- 1: run ids


def test_scenario_files_named_dots_get_safe_run_ids_and_write_only_inside_out(tmp_path):
    scen, parent = tmp_path / "scen", tmp_path / "parent"
    scen.mkdir()
    parent.mkdir()
    for name in ("...yaml", "..yaml"):
        shutil.copy(FLARE, scen / name)
    mine = {"summary.csv": b"mine", "fig.png": b"mine", "data.json": b"{}",
            "index.html": b"<p>mine</p>"}
    for name, data in mine.items():
        (parent / name).write_bytes(data)
    out = parent / "out"
    r = invoke("batch", scen, "--out", out, "--workers", 1, "--figures", "none")
    assert r.exit_code == 0, r.output
    assert {p.name: p.read_bytes() for p in parent.iterdir() if p.is_file()} == mine
    assert sorted(p.name for p in parent.iterdir()) == sorted([*mine, "out"])
    rows = read_csv(out / "summary.csv")
    assert sorted(row["run_id"] for row in rows) == ["_", "__"]
    for row in rows:
        assert (out / row["run_id"] / "summary.json").is_file()
    assert sorted(p.name for p in scen.iterdir()) == ["...yaml", "..yaml"]


def test_autoland_run_of_a_file_named_dots_writes_into_reports(tmp_path, monkeypatch):
    work = tmp_path / "work"
    work.mkdir()
    shutil.copy(FLARE, work / "...yaml")
    monkeypatch.chdir(work)
    r = invoke("-q", "run", "...yaml")
    assert r.exit_code == 0, r.output
    assert sorted(p.name for p in work.iterdir()) == ["...yaml", "reports"]
    assert (work / "reports" / "__" / "summary.json").is_file()
    assert sorted(p.name for p in (work / "reports").iterdir()) == ["__"]


def test_folder_discovery_goes_deep_without_recursion_and_skips_links_and_specials(tmp_path):
    root = tmp_path / "root"
    deep = str(root)
    os.mkdir(deep)
    for _ in range(400):
        deep += "/d"
        os.mkdir(deep)
    shutil.copy(FLARE, Path(deep) / "deep.yaml")
    (root / "loop").symlink_to(root)                       # a link back up: not followed
    os.mkfifo(root / "fifo.yaml")                          # never opened
    (root / "zero.yaml").symlink_to("/dev/zero")
    found = find_scenarios([root])
    assert [f.name for f, _ in found] == ["deep.yaml"]
    job, = build_plan([root]).jobs
    assert len(job.run_id) <= 120 and job.run_id.startswith("d.d.d.")


# ----------------------------------------------------------------------------- 2: timeouts


def test_a_run_that_hangs_in_a_worker_times_out_and_the_batch_goes_on(tmp_path):
    plan = build_plan([campaign(tmp_path, 6)])
    t0 = time.perf_counter()
    result = run_batch(plan, tmp_path / "out", process_pool(2), flier=hanging_in_c_flier,
                       figures="none", timeout_s=2)
    assert time.perf_counter() - t0 < 60
    by_member = {r["member"]: r for r in result.records}
    assert sorted(by_member) == list(range(6)) and not result.aborted
    assert by_member[2]["status"] == "failed" and by_member[2]["fault"] == "timed_out"
    assert by_member[2]["reason"].startswith("timed out after 2 s")
    assert all(by_member[k]["status"] == "ok" for k in (0, 1, 3, 4, 5))
    assert result.timed_out == 1 and result.worker_deaths == 0
    saved = json.loads((tmp_path / "out" / "mc.m0002" / "summary.json").read_text())
    assert saved["batch"]["fault"] == "timed_out" and saved["batch"]["wall_s"] == 2


def test_a_run_that_hangs_in_this_process_times_out_between_steps(tmp_path):
    plan = build_plan([campaign(tmp_path, 4)])
    result = run_batch(plan, tmp_path / "out", serial(), flier=sleeping_flier, figures="none",
                       timeout_s=1)
    by_member = {r["member"]: r for r in result.records}
    assert by_member[1]["reason"].startswith("timed out after 1 s")
    assert by_member[1]["fault"] == "timed_out" and result.timed_out == 1
    assert all(by_member[k]["status"] == "ok" for k in (0, 2, 3))


def test_the_default_limit_is_30_s_plus_twice_the_simulated_time(tmp_path):
    plan = build_plan([campaign(tmp_path, 1)])
    task = FlightTask(plan.jobs[0], plan.scenario(plan.jobs[0]))
    assert task.scenario.sim.duration_s == 15.0
    assert run_limit_s(None, task) == 60.0
    assert run_limit_s(0, task) == 0.0 and run_limit_s(7.5, task) == 7.5
    r = invoke("batch", campaign(tmp_path, 1), "--timeout-s", "-1")
    assert r.exit_code == 2 and "--timeout-s" in r.output


def test_a_limit_changes_no_number_of_the_runs_that_finish(tmp_path):
    p = campaign(tmp_path, 8)
    outs = []
    for limit in (None, "0"):
        out = tmp_path / f"out-{limit}"
        args = ["batch", p, "--out", out, "--workers", 2, "--figures", "none"]
        r = invoke(*args, *(["--timeout-s", limit] if limit else []))
        assert r.exit_code in (0, 1), r.output
        outs.append(out)
    assert (outs[0] / "summary.csv").read_bytes() == (outs[1] / "summary.csv").read_bytes()


# ----------------------------------------------------------------------------- 4: links


def test_outputs_that_are_links_or_devices_are_refused_and_left_alone(tmp_path):
    p = campaign(tmp_path, 2)
    precious = tmp_path / "precious.xml"
    precious.write_text("keep")
    link = tmp_path / "junit.xml"
    link.symlink_to(precious)
    r = invoke("batch", p, "--out", tmp_path / "out", "--junit", link, "--workers", 1)
    assert r.exit_code == 2 and "is a symbolic link" in r.output, r.output
    assert link.is_symlink() and precious.read_text() == "keep"
    assert not list((tmp_path / "out").glob("mc.m*"))                # nothing flew
    fifo = tmp_path / "fifo.xml"
    os.mkfifo(fifo)
    r = invoke("batch", p, "--out", tmp_path / "out", "--junit", fifo, "--workers", 1)
    assert r.exit_code == 2 and "not a regular file" in r.output, r.output
    run_out = tmp_path / "run"
    run_out.mkdir()
    (run_out / "summary.json").symlink_to(precious)
    proc = cli("-q", "run", FLARE, "--out", run_out)
    assert proc.returncode == 2, proc.stderr
    assert "summary.json: is a symbolic link" in one_error_line(proc.stderr)
    assert (run_out / "summary.json").is_symlink() and precious.read_text() == "keep"
    assert not hidden_files(run_out)


# ----------------------------------------------------------------------------- 5: the lock


def test_a_second_batch_on_the_same_out_says_it_is_in_use(tmp_path):
    p, out = campaign(tmp_path, 2), tmp_path / "out"
    out.mkdir()
    with FolderLock(out):
        r = invoke("batch", p, "--out", out, "--workers", 1)
    assert r.exit_code == 2
    assert f"--out {out}: in use by another autoland batch (pid {os.getpid()})" in r.output
    assert not list(out.glob("mc.m*")) and not (out / "summary.csv").exists()
    assert invoke("batch", p, "--out", out, "--workers", 1).exit_code in (0, 1)
    assert not (out / LOCK_NAME).exists()


def test_two_batches_started_together_one_flies_the_other_is_refused(tmp_path):
    p, out = campaign(tmp_path, 400), tmp_path / "out"
    first = subprocess.Popen([sys.executable, "-m", "autoland.cli", "-q", "batch", str(p),
                              "--out", str(out), "--workers", "1", "--figures", "none"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60
        while not (out / LOCK_NAME).exists() and time.monotonic() < deadline:
            time.sleep(0.02)
        second = cli("-q", "batch", p, "--out", out, "--workers", 1, "--figures", "none")
        assert first.poll() is None, "the first batch ended before the second one started"
    finally:
        first.send_signal(signal.SIGINT)
        _, first_err = first.communicate(timeout=60)
    assert second.returncode == 2
    assert f"in use by another autoland batch (pid {first.pid})" in one_error_line(
        second.stderr)
    assert first.returncode == 130 and "Traceback" not in first_err
    rows = read_csv(out / "summary.csv")
    assert [row["run_id"] for row in rows] == sorted(q.parent.name
                                                     for q in out.glob("*/summary.json"))
    assert not hidden_files(out)


def test_a_result_deletes_only_files_autoland_wrote_there(tmp_path):
    out = tmp_path / "out"
    job_rec = {"run_id": "r1"}

    def outcome(names):
        return RunOutcome(dict(job_rec), {n: b"x" for n in names} | {"summary.json": b"{}"})

    write_outcome(out, outcome(["index.html", "timeseries.csv", "fig13_flare_path.png"]))
    folder = out / "r1"
    (folder / "notes.csv").write_text("mine")                    # the user's
    (folder / ".summary.json.k2j3.json").write_text("another batch's temporary file")
    write_outcome(out, outcome(["scenario.json"]))
    assert sorted(p.name for p in folder.iterdir()) == [
        ".summary.json.k2j3.json", "manifest.json", "notes.csv", "scenario.json",
        "summary.json"]
    assert json.loads((folder / "manifest.json").read_text())["files"] == [
        "manifest.json", "scenario.json", "summary.json"]


def test_a_folder_from_before_manifests_loses_only_its_own_result_files(tmp_path):
    folder = tmp_path / "out" / "r1"
    folder.mkdir(parents=True)
    (folder / "summary.json").write_text(json.dumps({"batch": {"run_id": "r1"}}))
    (folder / "index.html").write_text("old report")
    (folder / ".tmp.json").write_text("someone's")
    write_outcome(tmp_path / "out", RunOutcome({"run_id": "r1"}, {"summary.json": b"{}"}))
    assert sorted(p.name for p in folder.iterdir()) == [".tmp.json", "manifest.json",
                                                        "summary.json"]
    other = tmp_path / "out" / "r2"                 # not this run's: nothing deleted
    other.mkdir()
    (other / "index.html").write_text("someone's page")
    write_outcome(tmp_path / "out", RunOutcome({"run_id": "r2"}, {"summary.json": b"{}"}))
    assert (other / "index.html").read_text() == "someone's page"


# ----------------------------------------------------------------------------- 6: writes


def test_an_unwritable_out_or_junit_is_found_before_anything_flies(tmp_path, monkeypatch):
    p = campaign(tmp_path, 2)
    (tmp_path / "file").write_text("")
    r = invoke("batch", p, "--out", tmp_path / "file" / "out", "--workers", 1)
    assert r.exit_code == 2
    assert r.output.strip().endswith("cannot write there: Not a directory"), r.output
    r = invoke("batch", p, "--out", "/sys/autoland-out", "--workers", 1)   # not permitted
    assert r.exit_code == 2 and "--out /sys/autoland-out: cannot write there: " in r.output
    out = tmp_path / "out"
    r = invoke("batch", p, "--out", out, "--junit", "/proc/autoland/junit.xml", "--workers", 1)
    assert r.exit_code == 2, r.output
    assert "--junit /proc/autoland/junit.xml: cannot write in /proc/autoland: " in r.output
    assert not list(out.glob("mc.m*"))

    def no_flying(*args, **kwargs):
        raise AssertionError("flew before checking the output folder")

    monkeypatch.setattr("autoland.sim.build.simulate", no_flying)
    r = invoke("run", FLARE, "--out", tmp_path / "file" / "run")
    assert r.exit_code == 2 and "cannot write there: Not a directory" in r.output, r.output


def _file_size_limit(limit: int):
    def set_limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return set_limit


def test_a_disk_that_fills_during_a_batch_is_one_line_and_leaves_nothing_half_written(
        tmp_path):
    scen = tmp_path / "scen"
    scen.mkdir()
    shutil.copy(FLARE, scen / "a.yaml")
    text = FLARE.read_text()
    i, j = text.index("description: >"), text.index("plant:")
    (scen / "b.yaml").write_text(text[:i] + "description: " + "x" * 30_000 + "\n" + text[j:])
    out = tmp_path / "out"
    proc = cli("-q", "batch", scen, "--out", out, "--workers", 1, "--figures", "none",
               preexec_fn=_file_size_limit(16_000))          # b's scenario.json is 33 kB
    assert proc.returncode == 1, proc.stderr
    line = one_error_line(proc.stderr)
    assert f"{out / 'b' / 'scenario.json'}: cannot write: File too large" in line
    assert line.endswith(f"1 of 2 runs kept in {out}")
    assert json.loads((out / "a" / "summary.json").read_text())["status"] == "ok"
    assert not (out / "b" / "summary.json").exists() and not (out / "b" / "scenario.json"
                                                               ).exists()
    assert not hidden_files(out)
    assert [row["run_id"] for row in read_csv(out / "summary.csv")] == ["a"]
    proc = cli("-q", "run", FLARE, "--out", tmp_path / "run",
               preexec_fn=_file_size_limit(16_000))           # timeseries.csv is larger
    assert proc.returncode == 2
    assert "timeseries.csv: cannot write: File too large" in one_error_line(proc.stderr)
    assert os.listdir(tmp_path / "run") == []


# ----------------------------------------------------------------------------- 7: resume


def test_resume_flies_again_the_runs_whose_worker_died_or_that_timed_out(tmp_path):
    plan = build_plan([campaign(tmp_path, 6)])
    out = tmp_path / "out"
    first = run_batch(plan, out, process_pool(2), flier=faulty_flier, figures="none",
                      timeout_s=2)
    by_member = {r["member"]: r for r in first.records}
    assert by_member[1]["fault"] == "timed_out" and by_member[3]["reason"] == WORKER_DIED
    seen = []
    again = run_batch(plan, out, serial(), figures="none", resume=True,
                      on_record=lambda rec, flown: seen.append((rec["member"], flown)))
    assert sorted(seen) == [(0, False), (1, True), (2, False), (3, True), (4, False),
                            (5, False)]
    assert again.kept == 4 and again.flown == 2
    assert all(r["status"] == "ok" for r in again.records)


def test_a_worker_death_is_reported_also_when_its_run_passed_when_flown_again(tmp_path,
                                                                            capsys):
    from autoland.cli.batch import _print_result

    p = campaign(tmp_path, 6)
    plan = build_plan([p])
    out, junit = tmp_path / "out", tmp_path / "junit.xml"
    result = run_batch(plan, out, process_pool(2), flier=dies_once_flier, figures="none")
    assert result.worker_deaths == 1 and result.passed and not result.aborted
    hit = {r["run_id"]: r for r in result.records if r.get("worker_deaths")}
    assert "mc.m0002" in hit and all(r["passed"] for r in hit.values())
    saved = json.loads((out / "mc.m0002" / "summary.json").read_text())
    assert saved["batch"]["worker_deaths"] == 1
    write_outputs(out, plan, result, junit, figures=False)
    page = (out / "index.html").read_text()
    assert "A worker died while it was in flight (1 time); flown again, it passed" in page
    cases = {c.get("name"): c for c in ET.parse(junit).getroot().iter("testcase")}
    assert "flown again, it passed" in cases["mc.m0002"].find("system-out").text
    _print_result(plan, result, out)
    console = capsys.readouterr().out
    assert "worker deaths: 1; runs in flight then: " in console
    assert "mc.m0002 (passed when flown again)" in console
    header = (out / "summary.csv").read_text().splitlines()[0]
    assert "worker" not in header               # the numbers do not depend on the executor


# ----------------------------------------------------------------------------- 8: text


NASTY = "bad\x01\x02\x1b[31m \ud800 \ufffe name <&> ]]>"


def test_junit_is_well_formed_for_any_text():
    records = [{"run_id": f"r{k}", "scenario_file": f"f{NASTY}.yaml", "passed": False,
                "status": "failed" if k else "ok", "reason": f"boom {NASTY}",
                "specs": [{"name": NASTY, "value": 1.0, "limit": 0.5, "passed": False}],
                "wall_s": 0.1} for k in range(2)]
    root = ET.fromstring(junit_xml(records, {f"f{NASTY}.yaml": f"id{NASTY}"}))
    messages = [f.get("message") for f in root.iter("failure")]
    assert messages[0].startswith("bad\\x01\\x02\\x1b[31m \\ud800 \\ufffe name <&> ]]>")
    assert messages[1] == "run failed: boom bad\\x01\\x02\\x1b[31m \\ud800 \\ufffe name <&> ]]>"
    assert root.find("testsuite").get("name").startswith("idbad\\x01")


def test_a_batch_with_control_characters_and_formulas_in_names_writes_safe_files(tmp_path):
    text = FLARE.read_text().replace("name: paper flare, linear transport",
                                     'name: "=HYPERLINK(\\"http://evil\\")"')
    text = text.replace("{name: flare path followed,", '{name: "@SUM(1)\\x01\\e[2J",')
    (tmp_path / "s.yaml").write_text(text)
    out, junit = tmp_path / "out", tmp_path / "junit.xml"
    r = invoke("batch", tmp_path / "s.yaml", "--out", out, "--junit", junit, "--workers", 1,
               "--figures", "none")
    assert r.exit_code == 0, r.output
    ET.parse(junit)                                       # well-formed
    rows = list(csv.reader(io.StringIO((out / "summary.csv").read_text())))
    header, row = rows
    assert "'@SUM(1)\x01\x1b[2J:value" in header
    assert row[header.index("scenario")] == "'=HYPERLINK(\"http://evil\")"
    assert not any(cell.startswith(("=", "+", "@")) for cell in header + row)


@pytest.mark.parametrize("value, cell", [("=1+1", "'=1+1"), ("+1", "'+1"), ("-1", "'-1"),
                                         ("@x", "'@x"), ("\tx", "'\tx"), ("ok", "ok")])
def test_csv_text_cells_are_neutralized_and_numbers_are_not(value, cell):
    rec = {"run_id": value, "scenario_file": "f", "scenario": "s", "member": -1, "seed": 3,
           "member_seed": 4, "status": "ok", "reason": "", "passed": True, "frames": 10,
           "values": {"initial.theta_rad": -0.04}, "specs": [], "touchdown": None}
    header, row = list(csv.reader(io.StringIO(csv_text([rec]))))
    cells = dict(zip(header, row, strict=True))
    assert cells["run_id"] == cell
    assert cells["member"] == "-1" and cells["disp:initial.theta_rad"] == "-0.04"


# ----------------------------------------------------------------------------- SIGTERM


def test_sigterm_while_run_writes_its_files_leaves_no_hidden_file(tmp_path):
    scenario = PROJECT_DIR / "scenarios" / "paper" / "glide_linear.yaml"   # 8 figures
    for attempt in range(6):
        out = tmp_path / f"out{attempt}"
        proc = subprocess.Popen([sys.executable, "-m", "autoland.cli", "-q", "run",
                                 str(scenario), "--out", str(out)],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        caught = False
        deadline = time.monotonic() + 120
        while proc.poll() is None and time.monotonic() < deadline:
            if out.is_dir() and hidden_files(out):
                proc.send_signal(signal.SIGTERM)
                caught = True
                break
            time.sleep(0.002)
        _, stderr = proc.communicate(timeout=60)
        if caught and proc.returncode == 0:
            # the last file was renamed into place and the run ended before the signal
            # reached it: a finished run, complete and with no hidden file; try again
            assert not hidden_files(out) and "Traceback" not in stderr, stderr
            caught = False
            continue
        if caught:
            break
    assert caught, "never caught a run while it wrote a file"
    assert proc.returncode == 130 and "Traceback" not in stderr, stderr
    assert stderr.strip().splitlines()[-1] == "autoland: interrupted"
    assert not hidden_files(out)
