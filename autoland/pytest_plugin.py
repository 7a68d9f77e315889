"""pytest plugin: scenario files are tests. ``pytest scenarios/`` flies every scenario.

Installed with the package (entry point ``pytest11``: ``autoland``; ``-p no:autoland``
turns it off). Which files: a ``.yaml``/``.yml`` file whose top level (column-0 keys,
read as text, so that a file with a YAML error is still recognized) has both ``plant:``
and ``autopilot:``, or has ``extends:`` naming a file that is a scenario by the same
rule. Any other YAML file is left alone.

Items of a scenario file ``f.yaml``:

* ``f.yaml::run``: the flight itself; fails with the run's reason when it diverged or
  could not start;
* ``f.yaml::<spec name>``: one per spec (``specs`` and the ``spec_defaults``); fails with
  the spec's quantity, the measured value and the limit, and fails on a run that failed
  (a flight that raised is shown in full once, by the run item);
* a file that does not load is one item, ``f.yaml::load``, failing with the loader's
  one-line ``file:line: key: message``.

The scenario is flown once per file, at the first of its items to run, and the run is
shared by all of them.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

SUFFIXES = (".yaml", ".yml")
MAX_EXTENDS_DEPTH = 32
SCAN_BYTES = 1_000_001
_TOP_KEY = re.compile(r"^(plant|autopilot|extends)[ \t]*:[ \t]*(.*)$", re.MULTILINE)


def is_scenario_file(path: Path, _depth: int = 0) -> bool:
    """Whether the YAML file at ``path`` is a scenario (the rule of the module docstring).
    Only a regular file is read, and only its first ``SCAN_BYTES`` (a larger one is then
    refused by the loader, as its ``::load`` item)."""
    from autoland.fsutil import NotReadable, read_regular

    try:
        text = read_regular(Path(path), SCAN_BYTES, prefix=True).decode("utf-8", "replace")
    except (OSError, NotReadable):
        return False
    keys = {m.group(1): m.group(2) for m in _TOP_KEY.finditer(text)}
    if "plant" in keys and "autopilot" in keys:
        return True
    base = keys.get("extends", "").split(" #")[0].strip().strip("\"'")
    if not base or _depth >= MAX_EXTENDS_DEPTH:
        return False
    target = path.parent / base
    return target.suffix in SUFFIXES and target.is_file() and is_scenario_file(target,
                                                                               _depth + 1)


def pytest_collect_file(file_path: Path, parent):
    """Collect ``file_path`` as a ``ScenarioFile`` when it is a scenario."""
    if file_path.suffix in SUFFIXES and is_scenario_file(file_path):
        return ScenarioFile.from_parent(parent, path=file_path)
    return None


class ScenarioFailure(Exception):
    """A scenario item's failure: its message is the whole report."""


def _shown(path: Path) -> str:
    try:
        return os.path.relpath(path)
    except ValueError:          # another drive (Windows)
        return str(path)


class ScenarioFile(pytest.File):
    """A scenario file: a run item and one item per spec, sharing one flight."""

    def collect(self):
        """The items of this file (see the module docstring)."""
        from autoland.errors import InputError
        from autoland.scenario import load_scenario

        self._flight = None
        try:
            self.scenario = load_scenario(_shown(self.path))
        except InputError as exc:
            from autoland.textfmt import one_line

            yield LoadItem.from_parent(self, name="load", error=one_line(exc))
            return
        yield RunItem.from_parent(self, name="run")
        seen: dict[str, int] = {"run": 1}
        for index, spec in enumerate(self.scenario.specs):
            n = seen.get(spec.name, 0) + 1
            seen[spec.name] = n
            name = spec.name if n == 1 else f"{spec.name} [{n}]"
            yield SpecItem.from_parent(self, name=name, index=index)

    def flight(self):
        """The run of this scenario (flown on the first call), or raise what stopped it."""
        if self._flight is None:
            from autoland.sim.build import simulate

            try:
                self._flight = simulate(self.scenario)
            except Exception as exc:  # kept, and raised again by every item
                self._flight = exc
        if isinstance(self._flight, Exception):
            raise self._flight
        return self._flight


class _ScenarioItem(pytest.Item):
    def repr_failure(self, excinfo, style=None):
        """A one-line report for scenario failures and autoland errors, else pytest's."""
        from autoland.errors import AutolandError

        if isinstance(excinfo.value, ScenarioFailure | AutolandError):
            return str(excinfo.value)
        return super().repr_failure(excinfo, style=style)

    def reportinfo(self):
        """(path, line, headline) for pytest's reports; the headline is not the node id's
        tail, which pytest would rewrite ('.' to '::') in its verbose lines."""
        return self.path, None, f"{_shown(self.path)}: {self.name}"


class LoadItem(_ScenarioItem):
    """A scenario file that does not load."""

    def __init__(self, *, error: str, **kwargs) -> None:
        super().__init__(**kwargs)
        self.error = error

    def runtest(self) -> None:
        """Fail with the loader's message."""
        raise ScenarioFailure(self.error)


class RunItem(_ScenarioItem):
    """The flight: passes when the run finished (status ok)."""

    def runtest(self) -> None:
        """Fly (or reuse the flight) and fail with the reason of a failed run."""
        run = self.parent.flight()
        self.user_properties.append(("status", run.status))
        if run.status != "ok":
            raise ScenarioFailure(f"run failed: {run.reason}")


def limit_text(spec) -> str:
    """A spec's bound and window as text, e.g. ``|d| <= 2 (during track, after capture +
    10 s)``."""
    from autoland.specs import window_text
    from autoland.textfmt import bound_text, short

    bound = bound_text(spec.quantity, spec.min, spec.max, spec.abs_max)
    window = window_text(spec, short)
    return bound + (f" ({window})" if window else "")


class SpecItem(_ScenarioItem):
    """One spec of the scenario, judged on the shared flight."""

    def __init__(self, *, index: int, **kwargs) -> None:
        super().__init__(**kwargs)
        self.index = index

    def runtest(self) -> None:
        """Fail unless the spec passed on a run that finished."""
        from autoland.textfmt import short

        spec = self.parent.scenario.specs[self.index]
        try:
            run = self.parent.flight()
        except Exception as exc:  # reported in full by the run item
            raise ScenarioFailure(f"spec {spec.name!r} not judged: the flight did not run "
                                  f"({type(exc).__name__}: {exc}; see ::run)") from None
        verdict = run.verdicts[self.index]
        value = verdict.detail if verdict.value is None else short(verdict.value)
        self.user_properties += [("quantity", spec.quantity), ("value", verdict.value),
                                 ("limit", verdict.limit)]
        measured = f"{spec.quantity} = {value}, limit {limit_text(spec)}"
        if run.status != "ok" and verdict.value is None:
            raise ScenarioFailure(f"spec {spec.name!r} not met: {measured}")
        if run.status != "ok":
            raise ScenarioFailure(f"spec {spec.name!r} not met: {measured}; on a run that "
                                  f"failed ({run.reason})")
        if not verdict.passed:
            raise ScenarioFailure(f"spec {spec.name!r} failed: {measured}")
