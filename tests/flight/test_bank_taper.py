"""The bank limit's taper near the ground (``autopilot.lateral.bank_taper_height_ft``,
beyond the paper): below the taper height the localizer's bank command is held within a
limit that falls in proportion to the wheel height, from ``bank_limit_deg`` to
``bank_limit_ground_deg`` at the runway, so the wings come level for the touchdown while the
localizer still steers (the F-16's envelope approach, ``envelope_mc.yaml``, has it). Flown
on the F-16's design with the taper and without it (``null``) and a 15-kt gust across the
runway at 60 ft, which makes the localizer ask for more bank than the taper allows in the
last seconds."""

import math

import numpy as np
import pytest
from flight_variant import fly_variant

from autoland.scenario.loader import PROJECT_DIR as ROOT

DESIGN = ROOT / "scenarios" / "f16" / "landing_jsbsim.yaml"
LIMIT_DEG, GROUND_DEG, TAPER_FT = 5.0, 1.0, 50.0


def _fly(tmp_path, taper: bool):
    lateral = (f"  lateral: {{bank_limit_deg: {LIMIT_DEG}, bank_taper_height_ft: {TAPER_FT}, "
               f"bank_limit_ground_deg: {GROUND_DEG}}}\n" if taper else
               f"  lateral: {{bank_limit_deg: {LIMIT_DEG}, bank_taper_height_ft: null}}\n")
    return fly_variant(tmp_path, DESIGN, f"bank taper {taper}",
                       "environment:\n  gusts:\n    - {at_height_ft: 60.0, rise_s: 1.0, "
                       "hold_s: 30.0, fall_s: 1.0, speed_kt: 15.0, from_deg: 90.0, "
                       f"relative_to: runway}}\nautopilot:\n{lateral}")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("taper")
    return {taper: _fly(tmp, taper) for taper in (False, True)}


def _low(run):
    ts = run.timeseries
    td = run.touchdown["t_s"]
    return ts[(ts.t_s < td) & (ts.h_ft < TAPER_FT)]


def _tapered_limit_deg(h_ft):
    return np.maximum(GROUND_DEG, LIMIT_DEG * np.clip(h_ft, 0.0, None) / TAPER_FT)


def test_the_bank_command_stays_inside_the_tapered_limit(runs):
    low = _low(runs[True])
    cmd_deg = np.degrees(np.abs(low.phi_cmd_rad.to_numpy()))
    assert np.all(cmd_deg <= _tapered_limit_deg(low.h_ft.to_numpy()) + 1e-9)
    # and the limit is what holds it: the command sits on it somewhere below 50 ft
    assert np.any(np.isclose(cmd_deg, _tapered_limit_deg(low.h_ft.to_numpy()), atol=1e-9))


def test_without_the_taper_the_localizer_asks_for_more(runs):
    low = _low(runs[False])
    cmd_deg = np.degrees(np.abs(low.phi_cmd_rad.to_numpy()))
    assert np.all(cmd_deg <= LIMIT_DEG + 1e-9)
    assert np.any(cmd_deg > _tapered_limit_deg(low.h_ft.to_numpy()) + 0.5)


def test_the_wings_are_nearer_level_at_touchdown(runs):
    bank = {taper: abs(run.touchdown["bank_deg"]) for taper, run in runs.items()}
    assert bank[True] < bank[False], bank
    assert math.isfinite(bank[True]) and bank[True] < GROUND_DEG + 1.0, bank
