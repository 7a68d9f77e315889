"""A design flown with a few keys changed: the scenario ``extends`` the design and adds
``body`` (YAML), written to ``tmp_path``; the run must fly (status ok). And members of a
campaign over a design, for the flight tests that fly the members a change was made for."""

from pathlib import Path

from autoland.batch.montecarlo import load_campaign
from autoland.scenario import load_scenario
from autoland.sim.build import simulate


def fly_variant(tmp_path: Path, design: Path, name: str, body: str):
    """The run of ``design`` with ``body`` (YAML keys) over it, named ``name``."""
    p = tmp_path / f"{name.replace(' ', '_')}.yaml"
    p.write_text(f"extends: {design}\nname: {name}\n{body}")
    run = simulate(load_scenario(p))
    assert run.status == "ok", run.reason
    return run


#: A dispersion line: the campaign's members on the standard day, as they were flown when
#: the choices the flight tests check were made (the day's temperature came later).
STANDARD_DAY = "    environment.isa_dev_c: {uniform: null, choice: [0.0]}\n"

#: The transport's envelope approach with the path FLC's gain programmed down from 200 ft,
#: as it was when the flare's choices the flight tests check were made (it is 50 ft now).
PATH_GAIN_200 = "autopilot: {path_gain_height_ft: 200.0}\n"

#: The envelope approach with the limited decrab's slip held to the runway, as it was when
#: the lateral choices the flight tests check were made (it aligns the heading from 6 ft now).
SLIP_TO_THE_RUNWAY = "autopilot:\n  lateral: {decrab_align_height_ft: null}\n"

#: The transport's envelope flare with one time constant at every ground speed, as it was
#: when the flare's choices the flight tests check were made (it is one length over the
#: ground now: guidance.flare.ground_speed_ref_kt).
TIME_FLARE = "guidance:\n  flare: {ground_speed_ref_kt: null}\n"

#: The transport's envelope lift FLC's rate scaling [per ft/s^2] as it was when the flare's
#: choices the flight tests check were made (it is 0.228 now: tests/flight/test_lift_rate.py).
LIFT_RATE_AS_CHOSEN = 0.057


def lift_as_chosen(sc):
    """The transport envelope scenario ``sc`` with its lift FLC's rate scaling as it was
    when the flare's choices were made (``LIFT_RATE_AS_CHOSEN``)."""
    ap = sc.autopilot
    lift = ap.flare.lift.model_copy(update={"s1_edot": LIFT_RATE_AS_CHOSEN})
    flare = ap.flare.model_copy(update={"lift": lift})
    return sc.model_copy(update={"autopilot": ap.model_copy(update={"flare": flare})})


#: The campaign's dispersions in moderate turbulence only, 500 members of seed 1717: the
#: members the envelope designs' choices were made on.
MODERATE_1717 = ("monte_carlo:\n  runs: 500\n  seed: 1717\n  dispersions:\n"
                 "    environment.turbulence.severity: {choice: [moderate]}\n" + STANDARD_DAY)


def campaign_members(tmp_path: Path, design: Path, body: str, ids) -> dict:
    """The scenarios of members ``ids`` of the campaign that extends ``design`` with
    ``body`` (its ``monte_carlo`` section), by member index."""
    p = tmp_path / "campaign.yaml"
    p.write_text(f"extends: {design}\n{body}")
    _, camp = load_campaign(p)
    return {i: camp.member(i).scenario for i in ids}
