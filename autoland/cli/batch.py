"""``autoland batch``: fly many scenarios and Monte Carlo campaigns, in parallel.

A click command, registered on the ``autoland`` group by the CLI
(``main.add_command(batch)``). Every scenario file (and every Monte Carlo member) is
checked before anything flies: a bad one raises :class:`~autoland.errors.InputError`
(one line naming file, line and key; exit 2), and so does an output that cannot be
written (``--out``, ``--junit``) or a ``--out`` another batch is using (its lock). Exit 0
when every run passes every spec, 1 when a spec or a run failed (or the results could not
all be written, after some were), 130 when interrupted (the finished results and their
summary are kept; ``--resume`` flies the rest).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import click

from autoland.batch.policy import DEFAULT_POLICY, parse_policy
from autoland.cli.app import EXIT_FAIL, EXIT_INPUT, error_line, is_quiet
from autoland.cli.progress import BatchProgress
from autoland.errors import InputError, OutputError
from autoland.fsutil import safe_name
from autoland.textfmt import one_line

_EPILOG = """
\b
Example (the paper's flare as a 200-member Monte Carlo campaign, on every core):
  autoland batch scenarios/paper/flare_mc.yaml --out reports/flare_mc
  # then open reports/flare_mc/index.html; reports/flare_mc/summary.csv has a row a run

\b
PATHS are scenario files or folders (searched recursively for *.yaml scenarios); a
scenario with a monte_carlo: section flies its members. Each run's result goes into
OUT/<run-id>/ as it finishes (summary.json, scenario.json; and timeseries.csv, the
figures and index.html for the runs --figures selects). Then OUT/summary.csv,
OUT/index.html (the runs, and per campaign its statistics and distributions) and, with
--junit, JUnit XML. --resume flies only the runs whose result is missing, partial or
another scenario's, and those whose worker died or that timed out. --timeout-s limits each
run's wall time (default 30 s + 2 x its simulated duration; 0: no limit): a run past it
fails "timed out after N s" and the batch goes on. One batch at a time in an OUT folder.
--scheduler tcp://HOST:PORT flies on a Dask cluster (pip install 'autoland[cluster]').
"""

MAX_FAILURES_SHOWN = 10


def default_workers() -> int:
    """One worker per core this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:        # not Linux
        return max(1, os.cpu_count() or 1)


@click.command("batch", epilog=_EPILOG)
@click.argument("paths", nargs=-1, required=True, type=click.Path(path_type=Path))
@click.option("--workers", type=click.IntRange(min=1), default=None,
              help="Worker processes (default: one per core; 1: in this process).")
@click.option("--out", "out_dir", type=click.Path(path_type=Path), default=None,
              help="Folder for the results (default: reports/batch-<scenario file name>, "
                   "or reports/batch for several paths).")
@click.option("--resume", is_flag=True,
              help="Keep the complete results already in OUT; fly only the others.")
@click.option("--junit", "junit_file", type=click.Path(path_type=Path), default=None,
              help="Also write JUnit XML (one test case a run) to FILE.")
@click.option("--scheduler", default=None, metavar="ADDRESS",
              help="Fly on the Dask cluster of this scheduler (tcp://host:port).")
@click.option("--figures", default=DEFAULT_POLICY, show_default=True, metavar="POLICY",
              help="Which runs get a full report with figures: none, failed, all, or "
                   "worst:N (the N worst failed runs, flown again with their reports).")
@click.option("--timeout-s", "timeout_s", type=click.FloatRange(min=0.0), default=None,
              help="Wall-time limit of each run [s] (default: 30 + 2 x its simulated "
                   "duration; 0: no limit).")
@click.option("--quiet", "-q", is_flag=True, help="Print nothing but errors.")
def batch(paths: tuple[Path, ...], workers: int | None, out_dir: Path | None, resume: bool,
          junit_file: Path | None, scheduler: str | None, figures: str,
          timeout_s: float | None, quiet: bool) -> None:
    """Fly the scenarios and Monte Carlo campaigns in PATHS and report on them all."""
    from autoland.batch import executors
    from autoland.batch.plan import build_plan
    from autoland.folderlock import FolderLock
    from autoland.fsutil import check_writable_dir, check_writable_file

    quiet = is_quiet(quiet)
    policy, worst_n = parse_policy(figures)
    out = out_dir if out_dir is not None else (
        Path("reports") / (f"batch-{safe_name(paths[0].stem, 'scenario')}" if len(paths) == 1
                           else "batch"))
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out}: exists and is not a folder")
    if junit_file is not None and junit_file.is_dir():
        raise InputError(f"--junit {junit_file}: is a folder; give a file name")
    if scheduler is not None and workers is not None:
        raise InputError("--workers and --scheduler: give one (the cluster has its workers)")
    if scheduler is not None:
        source = executors.dask(scheduler)
    else:       # a process pool's server starts importing now, while the plan is checked
        n = workers if workers is not None else default_workers()
        source = executors.serial() if n == 1 else executors.process_pool(n)
    lock = FolderLock(out, "--out")
    try:
        plan = build_plan(paths)
        check_writable_dir(out, "--out")          # every output, before anything flies
        if junit_file is not None:
            check_writable_file(junit_file, "--junit")
        lock.acquire()
    except BaseException:
        source.close()
        raise
    try:
        from autoland.batch.outputs import write_outputs  # after the input is checked
        from autoland.batch.reports import fly, merged, report_worst
        from autoland.batch.runner import run_batch

        if not quiet:
            click.echo(f"batch: {len(plan.jobs)} runs from {len(plan.sources)} scenario "
                       f"file{'s' * (len(plan.sources) > 1)} on {source.name}, into {out}",
                       err=True)
        bar = BatchProgress(len(plan.jobs), enabled=not quiet)
        try:
            result = run_batch(plan, out, source, flier=fly,
                               figures="none" if policy == "worst" else policy, resume=resume,
                               on_record=bar, timeout_s=timeout_s)
            bar.close()
            if worst_n and not (result.interrupted or result.aborted or result.output_error):
                bar = BatchProgress(min(worst_n, len(result.failed_ids)),
                                    "reports of the worst", enabled=not quiet)
                again = report_worst(plan, out, source, result.records, worst_n,
                                     on_record=bar, timeout_s=timeout_s)
                result.records = merged(result.records, again.records)
                result.interrupted = again.interrupted
        finally:
            bar.close()
            source.close()
        try:
            write_outputs(out, plan, result, junit_file)
            unwritten = ""
        except OutputError as exc:
            unwritten = str(exc)
    finally:
        lock.release()
    if not quiet:
        _print_result(plan, result, out)
    kept = f"{len(result.records)} of {result.total} runs kept in {out}"
    if result.output_error or unwritten:
        problem = result.output_error or unwritten
        also = f" (and the summary: {unwritten})" if result.output_error and unwritten else ""
        click.echo(error_line(f"{problem}{also}; {kept}"), err=True)
        sys.exit(EXIT_FAIL if result.records else EXIT_INPUT)
    if result.interrupted:
        click.echo(f"autoland: interrupted: {len(result.records)} of {result.total} runs "
                   f"finished and kept in {out} (summary.csv, index.html); run again with "
                   "--resume to fly the rest", err=True)
        sys.exit(130)
    if result.aborted:
        click.echo(error_line(f"{result.aborted}; {kept}"), err=True)
        sys.exit(1)
    sys.exit(0 if result.passed else 1)


def _print_result(plan, result, out: Path) -> None:
    from autoland.batch.junit import failure_text
    from autoland.batch.stats import (
        campaign_statistics,
        judges_touchdown,
        no_touchdown,
        paper_target,
    )

    recs = result.records
    n_pass = sum(r["passed"] for r in recs)
    n_run = sum(r["status"] != "ok" for r in recs)
    kept = f", {result.kept} kept from before" if result.kept else ""
    click.echo(f"{len(recs)} of {result.total} runs: {n_pass} passed, "
               f"{len(recs) - n_pass - n_run} failed a spec, {n_run} failed to fly "
               f"({result.flown} flown in {result.wall_s:.1f} s{kept})")
    failed = [r for r in recs if not r["passed"]]
    for r in failed[:MAX_FAILURES_SHOWN]:
        click.echo(f"  FAIL  {r['run_id']}: {one_line(failure_text(r))}")
    if len(failed) > MAX_FAILURES_SHOWN:
        click.echo(f"  ... and {len(failed) - MAX_FAILURES_SHOWN} more (summary.csv)")
    if result.worker_deaths:
        hit = {r["run_id"]: r for r in recs if r.get("worker_deaths")}
        shown = ", ".join(f"{rid} ({'passed' if r['passed'] else 'failed'} when flown again)"
                          if r.get("fault") != "worker_died" else f"{rid} (its own)"
                          for rid, r in list(hit.items())[:MAX_FAILURES_SHOWN])
        more = f" and {len(hit) - MAX_FAILURES_SHOWN} more" if len(hit) > MAX_FAILURES_SHOWN \
            else ""
        click.echo(f"  worker deaths: {result.worker_deaths}"
                   + (f"; runs in flight then: {shown}{more}" if hit else
                      " (no run was in flight)"))
    if result.timed_out:
        click.echo(f"  timed out: {result.timed_out} run{'s' * (result.timed_out > 1)} "
                   "(failed; --resume flies them again)")
    by_file: dict[str, list[dict]] = {}
    for r in recs:
        by_file.setdefault(r["scenario_file"], []).append(r)
    for src in plan.sources:
        members = by_file.get(src.path, [])
        if src.campaign is None or not members:
            continue
        click.echo(f"{src.nominal.name}: {len(members)} members; P(beyond) observed, "
                   "by the tail fit (GPD) and by a normal fit, a run without a value "
                   "counted as beyond:")
        if judges_touchdown(src.nominal.specs):
            nt = no_touchdown(members)
            click.echo(f"  P(no touchdown): {nt.count}/{nt.runs} = {nt.p_observed:.3g}"
                       + ("  (each fails every touchdown spec)" if nt.count else ""))
            pt = paper_target(members)
            click.echo(f"  the paper's target, sink rate < 2 ft/s at touchdown: "
                       f"{pt.count}/{pt.runs} = {pt.share:.3g}")
        stats = campaign_statistics(members, src.nominal.specs)
        width = max((len(s.name) for s in stats), default=0)
        bound_width = max((len(s.bound) for s in stats), default=0)
        for s in stats:
            tail_text = f"{s.p_tail:.2g}" if s.p_tail is not None else "n/a"
            normal = f"{s.p_normal_runs:.2g}" if s.p_normal_runs is not None else "n/a"
            count = f"{s.beyond}+{s.missing} missing/{s.runs}" if s.missing else \
                f"{s.beyond}/{s.runs}"
            click.echo(f"  {s.name:<{width}} {s.bound:<{bound_width}} {count:>20}  "
                       f"tail {tail_text:>8}  normal {normal:>8}")
    verdict = "PASSED" if result.passed else ("INCOMPLETE" if result.interrupted or
                                              result.aborted else "FAILED")
    click.echo(f"{verdict}; report in {out / 'index.html'}")


__all__ = ["batch", "default_workers"]
