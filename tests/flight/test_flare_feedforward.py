"""The sink-rate flare's feedforward (``guidance.flare.feedforward``, beyond the paper): the
attitude command carries the law's path-angle change since entry, so the path loop corrects
only what its lag and the air leave. Flown on the transport in still air: the command is
not stepped at entry, the climb rate follows the law more closely than without it, and the
touchdown comes at the law's rate, aim / tau."""

import math

import numpy as np
import pytest

from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR as ROOT
from autoland.sim.build import simulate

DESIGN = ROOT / "scenarios" / "transport" / "autoland_jsbsim.yaml"
TAU_S, AIM_FT = 4.0, 8.0


def _fly(tmp_path, feedforward: bool):
    p = tmp_path / f"ff_{feedforward}.yaml"
    p.write_text(f"extends: {DESIGN}\nname: feedforward {feedforward}\nguidance:\n"
                 f"  flare: {{tau_s: {TAU_S}, aim_ft: {AIM_FT}, "
                 f"feedforward: {str(feedforward).lower()}}}\n")
    run = simulate(load_scenario(p))
    assert run.status == "ok", run.reason
    return run


def _flare(run):
    ts = run.timeseries
    tf, td = run.event_time_s("flare"), run.touchdown["t_s"]
    return ts, ts[(ts.t_s >= tf) & (ts.t_s < td)]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ff")
    return {ff: _fly(tmp, ff) for ff in (False, True)}


def test_the_attitude_command_is_not_stepped_at_flare_entry(runs):
    ts, fl = _flare(runs[True])
    k = fl.index[0]
    step_deg = math.degrees(abs(ts.theta_cmd_rad[k] - ts.theta_cmd_rad[k - 1]))
    assert step_deg < 0.05        # the feedforward is zero at entry; the FLC's first frame


def test_the_climb_rate_follows_the_law_more_closely(runs):
    err = {}
    for ff, run in runs.items():
        _, fl = _flare(run)
        law_fps = -(fl.h_ft + AIM_FT) / TAU_S
        err[ff] = float(np.sqrt(np.mean((fl.hdot_fps - law_fps) ** 2)))
    # measured: 1.67 ft/s rms without, 1.30 with (still air, the 4-s law aiming 8 ft
    # below); at touchdown 3.38 ft/s without against the law's 2.0, 2.12 with
    assert err[True] < 0.8 * err[False], err


def test_the_touchdown_comes_at_the_laws_rate(runs):
    law_fps = AIM_FT / TAU_S
    with_ff = runs[True].touchdown["sink_rate_fps"]
    without = runs[False].touchdown["sink_rate_fps"]
    assert abs(with_ff - law_fps) < 0.6 and abs(with_ff - law_fps) < abs(without - law_fps)
    assert all(v.passed for v in runs[True].verdicts)
