"""The autobrake (``guidance.rollout.autobrake``, beyond the paper): on the rollout the
wheel brakes hold a deceleration, the setting's, or where that would not stop the aircraft
``stop_margin_ft`` before the runway's end, the one that does.

Flown on the F-16's envelope approach on an 8,000-ft runway: member 34 of 200 (seed 8080)
touches down 2,534 ft past the threshold at 335 ft/s over the ground (a 9-kt tailwind, a
runway 4,556 ft up); with the fixed brake (0.5) it rolls off the far end. The brake
command is checked frame by frame against the law written again here from the logged
ground speed and position."""

import math

import numpy as np
import pytest
from flight_variant import campaign_members, fly_variant

from autoland.kernel.layout import DECEL_FILTER_S
from autoland.scenario.loader import PROJECT_DIR as ROOT
from autoland.sim.build import simulate

DESIGN = ROOT / "scenarios" / "f16" / "envelope_mc.yaml"
LENGTH_FT, MARGIN_FT, DECEL_FPS2 = 8000.0, 1000.0, 6.0
CAMPAIGN = (f"runway: {{length_ft: {LENGTH_FT}}}\n"
            "monte_carlo: {runs: 200, seed: 8080}\n")
AUTOBRAKE = (f"guidance:\n  rollout:\n    autobrake: {{decel_fps2: {DECEL_FPS2}, "
             f"stop_margin_ft: {MARGIN_FT}}}\n")
FIXED = "guidance:\n  rollout:\n    autobrake: null\n    brake: 0.5\n"
MEMBER = 34


def _member(tmp_path, brakes: str):
    sc = campaign_members(tmp_path, DESIGN, CAMPAIGN + brakes, [MEMBER])[MEMBER]
    return simulate(sc)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    return {k: _member(tmp_path_factory.mktemp(k), body)
            for k, body in (("fixed", FIXED), ("auto", AUTOBRAKE))}


def _rollout(ts):
    return ts[(ts.phase == "rollout").to_numpy()]


def _law(ts, decel_fps2, stop_x_ft, kp=0.02, ki=0.3, top=1.0):
    """The brake command of each rollout frame, from the logged ground speed and x."""
    dt = float(ts.t_s.iloc[1] - ts.t_s.iloc[0])
    vg, x = ts.vg_fps.to_numpy(), ts.x_ft.to_numpy()
    out, prev, dec, integ = [], math.nan, 0.0, 0.0
    for v, xi in zip(vg, x, strict=True):
        if prev == prev:
            dec += ((prev - v) / dt - dec) * dt / (DECEL_FILTER_S + dt)
        prev = v
        left = stop_x_ft - xi
        if left <= 0.0:
            integ = top
            out.append(top)
            continue
        short = max(decel_fps2, v * v / (2.0 * left)) - dec
        integ = min(top, max(0.0, integ + ki * short * dt))
        out.append(min(top, max(0.0, integ + kp * short)))
    return np.array(out)


def test_the_fixed_brake_runs_off_the_end_of_the_runway(runs):
    run = runs["fixed"]
    verdict = {v.name: v for v in run.verdicts}
    assert not run.passed
    assert run.status == "failed" or not verdict["stopped on the runway"].passed
    assert float(run.timeseries.x_ft.max()) > LENGTH_FT


def test_the_autobrake_stops_it_before_its_margin(runs):
    run = runs["auto"]
    assert run.status == "ok" and run.passed, [v.name for v in run.verdicts if not v.passed]
    ts = run.timeseries
    assert float(ts.x_ft.max()) <= LENGTH_FT - MARGIN_FT
    assert any(e.name == "stop" for e in run.events)
    assert run.touchdown["x_ft"] > 2500.0           # the long landing this member is


def test_the_brake_command_is_the_law_frame_by_frame(runs):
    ts = _rollout(runs["auto"].timeseries)
    cmd = ts.brake_cmd.to_numpy()
    assert cmd == pytest.approx(_law(ts, DECEL_FPS2, LENGTH_FT - MARGIN_FT), abs=1e-9)
    assert 0.0 <= cmd.min() and cmd.max() <= 1.0
    assert cmd.max() > 0.5                           # more than the fixed brake gave


def test_on_a_long_runway_it_holds_the_setting(tmp_path):
    run = fly_variant(tmp_path, ROOT / "scenarios" / "f16" / "landing_jsbsim.yaml",
                      "autobrake setting", "guidance:\n  rollout:\n    autobrake: "
                      "{decel_fps2: 6.0, stop_margin_ft: null}\n")
    ts = _rollout(run.timeseries)
    t, vg = ts.t_s.to_numpy(), ts.vg_fps.to_numpy()
    settled = t > t[0] + 3.0
    slope, _ = np.polyfit(t[settled], vg[settled], 1)
    assert -slope == pytest.approx(DECEL_FPS2, abs=0.3)   # the PI's integral holds it
    assert ts.brake_cmd.to_numpy()[settled].max() < 1.0  # inside the tyres' reach
