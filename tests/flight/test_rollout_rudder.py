"""The rollout's rudder gain (``guidance.rollout.rudder_gain``, beyond the paper): on the
ground the yaw FLC's output, the rudder and the nose wheel it steers, is multiplied by the
gain, an output scaling factor switched at the rollout's lateral law. Table 1 answers a
large heading error at zero yaw rate with half its output, so the yaw FLC of the air would
take out the crab left at touchdown with half the rudder's travel. Flown on the transport's
design in a steady 25-kt crosswind from the right, with the gain 1 and 2: it touches down
15 ft left of the centreline crabbed 9.7 deg into the wind, and the crab carries it across;
with the gain 1 the heading comes within 1 deg of the runway's 2.8 s later and the rollout
swings 14.1 ft to the right, with the gain 2 in 2.1 s and 4.8 ft."""

import math

import numpy as np
import pytest
from flight_variant import fly_variant

from autoland.scenario.loader import PROJECT_DIR as ROOT

DESIGN = ROOT / "scenarios" / "transport" / "autoland_jsbsim.yaml"


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("rollout_rudder")
    return {gain: fly_variant(tmp, DESIGN, f"rollout rudder gain {gain:g}",
                              "environment:\n  wind: {headwind_kt: 0.0, crosswind_kt: 25.0}\n"
                              f"guidance:\n  rollout: {{rudder_gain: {gain}}}\n")
            for gain in (1.0, 2.0)}


def _ground(run):
    ts = run.timeseries
    return ts[ts.t_s >= run.touchdown["t_s"]]


def test_the_flight_is_the_same_until_the_wheels_touch(runs):
    a, b = (r.timeseries for r in (runs[1.0], runs[2.0]))
    td = runs[1.0].touchdown["t_s"]
    assert td == runs[2.0].touchdown["t_s"]
    n = int((a.t_s < td).sum())
    assert n > 0 and int((b.t_s < td).sum()) == n
    for col in ("rudder_cmd_deg", "aileron_cmd_deg", "psi_rad", "y_ft"):
        np.testing.assert_array_equal(a[col].to_numpy()[:n], b[col].to_numpy()[:n])


def test_on_the_ground_the_rudder_is_the_gain_times_the_yaw_loop(runs):
    trim_deg = runs[1.0].timeseries.rudder_cmd_deg.iloc[0]
    first = [_ground(runs[g]).iloc[0] for g in (1.0, 2.0)]
    assert first[0].t_s == first[1].t_s
    d1, d2 = (f.rudder_cmd_deg - trim_deg for f in first)
    assert abs(d1) > 2.0, d1              # the crab is being taken out
    assert math.isclose(d2, 2.0 * d1, rel_tol=1e-9, abs_tol=1e-9), (d1, d2)


def test_the_crab_comes_out_sooner_and_the_rollout_stays_nearer_the_centreline(runs):
    psi_td_deg = math.degrees(runs[1.0].timeseries.psi_rad[
        runs[1.0].timeseries.t_s >= runs[1.0].touchdown["t_s"]].iloc[0])
    assert abs(psi_td_deg) > 4.0, psi_td_deg

    def aligned_after_s(run):
        g = _ground(run)
        ok = np.abs(np.degrees(g.psi_rad.to_numpy())) < 1.0
        return float(g.t_s.to_numpy()[np.argmax(ok)] - run.touchdown["t_s"])

    def overshoot_ft(run):
        """The largest offset on the far side, once the crab has carried it across."""
        y = _ground(run).y_ft.to_numpy()
        crossed = np.sign(y) != np.sign(y[0])
        assert crossed.any()
        return float(np.abs(y[np.argmax(crossed):]).max())

    assert aligned_after_s(runs[2.0]) < aligned_after_s(runs[1.0])
    assert overshoot_ft(runs[2.0]) < 0.5 * overshoot_ft(runs[1.0])
