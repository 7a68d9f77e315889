"""A design flown with a few keys changed: the scenario ``extends`` the design and adds
``body`` (YAML), written to ``tmp_path``; the run must fly (status ok)."""

from pathlib import Path

from autoland.scenario import load_scenario
from autoland.sim.build import simulate


def fly_variant(tmp_path: Path, design: Path, name: str, body: str):
    """The run of ``design`` with ``body`` (YAML keys) over it, named ``name``."""
    p = tmp_path / f"{name.replace(' ', '_')}.yaml"
    p.write_text(f"extends: {design}\nname: {name}\n{body}")
    run = simulate(load_scenario(p))
    assert run.status == "ok", run.reason
    return run
