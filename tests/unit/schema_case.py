"""Helpers of the scenario-schema tests: a scenario from YAML text, what the kernel's
autopilot record holds for it, and the one-line refusal of a bad one."""

from pathlib import Path

import pytest

from autoland.errors import ScenarioError
from autoland.scenario import load_scenario
from autoland.sim.build import build_autopilot, build_plant


def load_text(tmp_path: Path, text: str):
    """The scenario of YAML ``text``, written to ``tmp_path / "s.yaml"`` and loaded."""
    p = tmp_path / "s.yaml"
    p.write_text(text)
    return load_scenario(p)


def kernel_ap(sc, key: str) -> float:
    """The autopilot record's field ``key`` (kernel units) as built for scenario ``sc``."""
    return float(build_autopilot(sc, build_plant(sc))._w[0].ap[key])


def refused(tmp_path: Path, text: str) -> ScenarioError:
    """The ``ScenarioError`` loading ``text`` raises, checked to be one line."""
    with pytest.raises(ScenarioError) as err:
        load_text(tmp_path, text)
    assert "\n" not in str(err.value)
    return err.value


def refused_at(tmp_path: Path, text: str, key: str, line: int, words: str) -> None:
    """Loading ``text`` is refused in one line naming the file, ``line`` and ``key``, its
    detail saying ``words``."""
    e = refused(tmp_path, text)
    assert (e.key, e.line) == (key, line) and words in e.detail, str(e)
    assert e.path.endswith("s.yaml"), str(e)
