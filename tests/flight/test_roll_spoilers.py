"""Roll spoilers on the transport (beyond the published model; ``plant.roll_spoilers``):
each wing's spoilers move from their symmetric position by the gain times the aileron's
position, up on the wing that goes down, within the symmetric position's room either way,
so the lift and drag stay the symmetric position's.

Checked against the model's documented law, rebuilt here from the properties JSBSim
reports: the wings' positions, their difference and mean for aileron inside and beyond the
room; the rolling and yawing moments term by term (the Roskam 747 derivatives plus the
spoilers' 0.0675 and 0.00675 a unit of difference); no change at all without the gain.
Behaviour: members of the campaign's dispersions in moderate turbulence that failed the
lateral specs without roll spoilers, the ailerons held at their stop near the ground, flown
again with them."""

import math

import pytest

from autoland.plants.jsbsim.conditions import Configuration, JSBSimInitialCondition
from autoland.plants.jsbsim.plant import JSBSimPlant
from autoland.scenario.loader import PROJECT_DIR as ROOT

DESIGN = ROOT / "scenarios" / "transport" / "envelope_mc.yaml"
GAIN = 0.3
BIAS = 0.2


def _plant(gain):
    config = Configuration(flaps=0.7, spoilers=BIAS, roll_spoilers=gain)
    plant = JSBSimPlant("transport", ic=JSBSimInitialCondition(vt_fps=255.0), config=config)
    plant.reset()
    return plant


def _set_aileron(plant, norm: float, frames: int = 120) -> None:
    fdm = plant.fdm
    for _ in range(frames):
        fdm["fcs/aileron-cmd-norm"] = norm
        fdm.run()


def _roll_moment_ftlb(fdm, spoiler_term: bool) -> float:
    cl = (-0.281 * fdm["aero/beta-rad"]
          + fdm["aero/bi2vel"] * (-0.502 * fdm["velocities/p-aero-rad_sec"]
                                  + 0.195 * fdm["velocities/r-aero-rad_sec"])
          + 0.053 * fdm["fcs/aileron-pos-rad"])
    if spoiler_term:
        cl += 0.0675 * fdm["fcs/spoiler-diff-norm"]
    return fdm["aero/qbar-psf"] * fdm["metrics/Sw-sqft"] * fdm["metrics/bw-ft"] * cl


@pytest.fixture(scope="module")
def with_gain():
    return _plant(GAIN)


@pytest.mark.parametrize("norm", [0.25, -0.5, 1.0, -1.0])
def test_the_wings_move_by_the_gain_times_the_aileron_within_the_room(with_gain, norm):
    fdm = with_gain.fdm
    _set_aileron(with_gain, norm)
    s = fdm["fcs/spoiler-pos-norm"]
    assert s == pytest.approx(BIAS, abs=1e-12)
    want = max(-min(s, 1 - s), min(min(s, 1 - s), GAIN * fdm["fcs/aileron-pos-deg"] / 20.0))
    right, left = fdm["fcs/right-spoiler-pos-norm"], fdm["fcs/left-spoiler-pos-norm"]
    assert right == pytest.approx(s + want, abs=1e-12)
    assert left == pytest.approx(s - want, abs=1e-12)
    assert fdm["fcs/mean-spoiler-pos-norm"] == pytest.approx(s, abs=1e-12)   # the lift kept
    assert fdm["fcs/spoiler-diff-norm"] == pytest.approx(2 * want, abs=1e-12)
    if abs(norm) == 1.0:        # full aileron is beyond the room: one wing's panels down
        assert min(right, left) == pytest.approx(0.0, abs=1e-12)
    assert math.copysign(1.0, right - left) == math.copysign(1.0, norm)


def _yaw_moment_ftlb(fdm, spoiler_term: bool) -> float:
    cn = (0.184 * fdm["aero/beta-rad"]
          + fdm["aero/bi2vel"] * (-0.222 * fdm["velocities/p-aero-rad_sec"]
                                  - 0.36 * fdm["velocities/r-aero-rad_sec"])
          + 0.0083 * fdm["fcs/aileron-pos-rad"] - 0.113 * fdm["fcs/rudder-pos-rad"])
    if spoiler_term:
        cn += 0.00675 * fdm["fcs/spoiler-diff-norm"]
    return fdm["aero/qbar-psf"] * fdm["metrics/Sw-sqft"] * fdm["metrics/bw-ft"] * cn


def test_the_moments_are_the_derivatives_plus_the_spoilers_difference(with_gain):
    fdm = with_gain.fdm
    _set_aileron(with_gain, 0.5)
    diff = fdm["fcs/spoiler-diff-norm"]
    assert diff == pytest.approx(2 * GAIN * fdm["fcs/aileron-pos-deg"] / 20.0, abs=1e-12)
    assert diff == pytest.approx(0.3, abs=1e-3)          # the servo has settled
    qsb = fdm["aero/qbar-psf"] * fdm["metrics/Sw-sqft"] * fdm["metrics/bw-ft"]
    assert fdm["aero/moment/roll"] == pytest.approx(_roll_moment_ftlb(fdm, True), rel=1e-9)
    assert fdm["aero/moment/yaw"] == pytest.approx(_yaw_moment_ftlb(fdm, True), rel=1e-9)
    # the spoilers add 0.0675 x 0.3 of Cl, 2.2 times what the 10 deg of aileron gives
    spoilers = fdm["aero/moment/roll"] - _roll_moment_ftlb(fdm, False)
    assert spoilers / qsb == pytest.approx(0.0675 * diff, rel=1e-9)
    assert spoilers / qsb / (0.053 * math.radians(10.0)) == pytest.approx(2.19, abs=0.01)


def test_without_the_gain_the_spoilers_stay_symmetric():
    plant = _plant(None)
    fdm = plant.fdm
    _set_aileron(plant, 1.0)
    assert fdm["fcs/roll-spoiler-gain"] == 0.0
    assert fdm["fcs/left-spoiler-pos-norm"] == fdm["fcs/right-spoiler-pos-norm"] == BIAS
    assert fdm["fcs/spoiler-diff-norm"] == 0.0
    assert fdm["aero/moment/roll"] == pytest.approx(_roll_moment_ftlb(fdm, False), rel=1e-9)
    assert fdm["aero/moment/yaw"] == pytest.approx(_yaw_moment_ftlb(fdm, False), rel=1e-9)


#: Members of 500 in moderate turbulence (the campaign's dispersions, seed 1717) that failed
#: the lateral specs with the design less its roll spoilers (offset, bank, rollout; the
#: ailerons at their 20-deg stop for much of the last 100 ft), flown as they were chosen:
#: the slip limited to the runway (with the heading aligned from 6 ft, member 160 lands
#: inside the lateral specs without roll spoilers too).
LATERAL = (53, 152, 160, 313, 317)


@pytest.fixture(scope="module")
def members(tmp_path_factory):
    from flight_variant import MODERATE_1717, SLIP_TO_THE_RUNWAY, campaign_members

    from autoland.sim.build import simulate

    out = {}
    for i, sc in campaign_members(tmp_path_factory.mktemp("roll_spoilers"), DESIGN,
                                  SLIP_TO_THE_RUNWAY + MODERATE_1717, LATERAL).items():
        without = sc.model_copy(update={"plant": sc.plant.model_copy(
            update={"roll_spoilers": None})})
        out[i] = {"with": simulate(sc), "without": simulate(without)}
    return out


def _saturated_share(run) -> float:
    """The share of the last 100 ft in the air with the aileron command at its stop."""
    ts = run.timeseries
    low = ts[ts.phase.isin(["capture", "track", "flare"]) & (ts.h_ft < 100.0)]
    return float((low.aileron_cmd_deg.abs() >= 20.0).mean())


LATERAL_SPECS = ("lateral offset at touchdown", "bank at touchdown",
                 "on the centreline on the rollout")


def test_the_lateral_failures_land_on_the_centreline_with_roll_spoilers(members):
    for i, runs in members.items():
        failed = {v.name for v in runs["without"].verdicts if not v.passed}
        assert failed & set(LATERAL_SPECS), (i, failed)
        kept = [v for v in runs["with"].verdicts if v.name in LATERAL_SPECS]
        assert len(kept) == 3 and all(v.passed for v in kept), (i, kept)
        # the roll control at its stop: 0.33-0.61 of the last 100 ft without, 0.07-0.15 with
        assert _saturated_share(runs["with"]) < min(0.25, 0.6 * _saturated_share(runs["without"]))
