"""The sink-rate flare's attitude hold near the runway (``guidance.flare.hold_height_ft``,
beyond the paper): below that wheel height the attitude command rises no more, so the
wheels meet the runway without a pitch rate that raises the lift as they do (the F-16
skipped off the runway when it touched down still pitching up). Flown on the F-16's design
in still air, with the hold and without it."""

import math

import numpy as np
import pytest
from flight_variant import fly_variant

from autoland.scenario.loader import PROJECT_DIR as ROOT

DESIGN = ROOT / "scenarios" / "f16" / "landing_jsbsim.yaml"
HOLD_FT = 5.0


def _fly(tmp_path, hold: bool):
    value = HOLD_FT if hold else "null"
    return fly_variant(tmp_path, DESIGN, f"flare hold {hold}",
                       f"guidance:\n  flare: {{hold_height_ft: {value}}}\n")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("hold")
    return {hold: _fly(tmp, hold) for hold in (False, True)}


def _last_feet(run):
    ts = run.timeseries
    td = run.touchdown["t_s"]
    return ts[(ts.t_s < td) & (ts.phase == "flare") & (ts.h_ft <= HOLD_FT)]


def test_below_the_hold_height_the_attitude_command_does_not_rise(runs):
    cmd = _last_feet(runs[True]).theta_cmd_rad.to_numpy()
    assert len(cmd) > 10
    assert np.all(np.diff(cmd) <= 0.0)
    # without the hold the law still asks for more attitude there
    free = _last_feet(runs[False]).theta_cmd_rad.to_numpy()
    assert np.max(np.diff(free)) > 0.0


def test_the_wheels_meet_the_runway_with_less_pitch_rate(runs):
    q_dps = {}
    for hold, run in runs.items():
        ts = run.timeseries
        row = ts[ts.t_s >= run.touchdown["t_s"]].iloc[0]
        q_dps[hold] = math.degrees(row.q_rps)
    assert q_dps[True] < q_dps[False] - 0.2, q_dps
    # and the touchdown is still inside the fighter class's sink rate with margin
    assert runs[True].touchdown["sink_rate_fps"] < 6.0, runs[True].touchdown
