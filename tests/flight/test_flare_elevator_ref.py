"""The sink-rate flare's elevator reference (``autopilot.flare_elevator_filter_s``, beyond
the paper): the flare's pitch FLC works about the glide's elevator command low-passed over
that time constant, not the command of the entry frame, which in turbulence carries that
instant's gust moment through the whole flare; the entry frame's difference from it fades
out over the same time, so the hand-over is bumpless.

Flown on the F-16's campaign member 40 (seed 2026, moderate turbulence, a 21-kt headwind):
with the entry frame's command as reference its flare started 5 deg of elevator nose-down
of trim, the pitch FLC's authority (half its output range at zero pitch rate) ran out with
the attitude 6.6 deg under its command, and it landed at 15.3 ft/s."""

import numpy as np
import pytest
from flight_variant import campaign_members

from autoland.scenario.loader import PROJECT_DIR as ROOT
from autoland.sim.build import simulate

CAMPAIGN = ROOT / "scenarios" / "f16" / "envelope_mc.yaml"
MEMBER = 40


def _fly(tmp_path, filter_s: float):
    body = f"autopilot: {{flare_elevator_filter_s: {filter_s}}}\n"
    sc = campaign_members(tmp_path, CAMPAIGN, body, [MEMBER])[MEMBER]
    run = simulate(sc)
    assert run.status == "ok", run.reason
    return run


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    return {f: _fly(tmp_path_factory.mktemp(f"ref{f}"), f) for f in (0.0, 1.0)}


def _entry(ts):
    return int(np.flatnonzero((ts.phase == "flare").to_numpy())[0])


def test_the_reference_is_the_glides_command_low_passed_and_the_entry_is_bumpless(runs):
    ts = runs[1.0].timeseries
    k = _entry(ts)
    cmd = ts.elevator_cmd_deg.to_numpy()
    trim = float((ts.elevator_cmd_deg - ts.de_cmd_deg).iloc[0])
    dt = float(ts.t_s.iloc[1] - ts.t_s.iloc[0])
    lp = cmd[0]
    for c in cmd[1:k]:
        lp += (c - lp) * dt / (1.0 + dt)
    de2 = ts.de2_deg.to_numpy()
    # at entry the flare's sum starts from the last command (no step beyond the FLC's)
    assert de2[k] == pytest.approx(cmd[k - 1] - trim, abs=1e-9)
    # one filter time later the reference is the low-passed command alone
    late = k + int(round(1.5 / dt))
    assert ts.phase.iloc[late] == "flare"
    assert de2[late] == pytest.approx(lp - trim, abs=1e-6)
    # the two differ by the gust moment the entry frame carried
    assert abs(cmd[k - 1] - lp) > 1.0, (cmd[k - 1], lp)


def test_the_entry_frames_command_no_longer_sets_the_flare(runs):
    ts0 = runs[0.0].timeseries
    k = _entry(ts0)
    de2 = ts0.de2_deg.to_numpy()
    trim = float((ts0.elevator_cmd_deg - ts0.de_cmd_deg).iloc[0])
    assert de2[k + 300] == pytest.approx(ts0.elevator_cmd_deg.iloc[k - 1] - trim, abs=1e-9)
    assert runs[0.0].touchdown["sink_rate_fps"] > 10.0, runs[0.0].touchdown
    assert runs[1.0].touchdown["sink_rate_fps"] < 8.0, runs[1.0].touchdown
    assert runs[1.0].touchdown["bounces"] == 0
