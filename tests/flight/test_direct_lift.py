"""Direct lift in the flare (beyond the paper; ``autopilot.flare.lift`` with
``plant.spoilers``), on the transport's envelope approach: the aircraft is trimmed with its
spoilers at the bias, flies the approach with them there, and in the sink-rate flare the
lift FLC (Table 1, the flare path loop's inputs: e = -(h + aim)/tau - h_dot [ft/s] and its
filtered rate) moves them about it, a lift that answers a gust within the spoilers' travel
time instead of the ~1.5 s the attitude takes to turn the path.

Checked: the trim (the published lift law: 0.6 of C_L a unit of spoiler, so the envelope
approach's 0.3 of spoiler costs 0.18 / 0.085 = 2.12 deg of alpha, less the share the
thrust's tilt carries); the
command, frame by frame, against Table 1's FLC evaluated on the logged sink-rate error; and
the five hardest landings of the campaign (seed 2026) flown without direct lift (and with
the former flare law, tau 4.5 s aiming 6.75 ft below), 9.6 to 11.1 ft/s in moderate
turbulence, flown again with it: 1.6 to 5.2 ft/s."""

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest
from flight_variant import PATH_GAIN_200, STANDARD_DAY, fly_variant

from autoland.batch.montecarlo import load_campaign
from autoland.environment import KT_TO_FPS
from autoland.fuzzy import FuzzyPD
from autoland.kernel.layout import SINK_RATE_FILTER_S
from autoland.plots.flare import flare_figures
from autoland.scenario.loader import PROJECT_DIR as ROOT
from autoland.sim.build import simulate
from autoland.sim.figfacts import figure_facts

DESIGN = ROOT / "scenarios" / "transport" / "envelope_mc.yaml"
STILL = ("environment:\n  turbulence: {model: none}\n"
         "  wind: {headwind_kt: 0.0, crosswind_kt: 0.0}\n")
NO_LIFT = "autopilot:\n  flare: {lift: null}\n"
NO_SPOILERS = "plant: {spoilers: null, roll_spoilers: null}\n"
#: The five members of the campaign (seed 2026) that land hardest without direct lift.
HARDEST = (5, 42, 175, 535, 931)


@pytest.fixture(scope="module")
def still(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("direct_lift")
    return {"lift": fly_variant(tmp, DESIGN, "direct lift", STILL),
            "bias": fly_variant(tmp, DESIGN, "spoilers at the bias", STILL + NO_LIFT),
            "none": fly_variant(tmp, DESIGN, "no spoilers",
                                STILL + NO_LIFT + NO_SPOILERS)}


def test_the_trim_carries_the_spoilers_lift_loss_in_alpha(still):
    alpha_deg = {k: math.degrees(r.timeseries.alpha_rad.iloc[0]) for k, r in still.items()}
    assert alpha_deg["lift"] == alpha_deg["bias"]
    bias = still["lift"].scenario_data["plant"]["spoilers"]
    # 0.6 x the bias of C_L at 0.085 a degree; the thrust, tilted up with alpha, carries ~2 %
    assert alpha_deg["lift"] - alpha_deg["none"] == pytest.approx(0.6 * bias / 0.085, abs=0.05)
    first = still["lift"].timeseries.iloc[:120]
    assert (first.hdot_fps - first.hdot_fps.iloc[0]).abs().max() < 0.05   # trimmed, no transient


def test_the_spoilers_hold_the_bias_until_the_flare_and_deploy_on_the_ground(still):
    for run in (still["lift"], still["bias"]):
        ts = run.timeseries
        before = ts[ts.phase.isin(["capture", "track"])]
        bias = run.scenario_data["plant"]["spoilers"]
        assert len(before) > 1000 and (before.spoiler_cmd == bias).all()
        assert (ts[ts.t_s >= run.touchdown["t_s"]].spoiler_cmd == 1.0).all()
    a, b = (still[k].timeseries for k in ("lift", "bias"))
    n = int(a.phase.isin(["capture", "track"]).sum())
    np.testing.assert_array_equal(a.elevator_cmd_deg.to_numpy()[:n],
                                  b.elevator_cmd_deg.to_numpy()[:n])
    assert (b[b.phase == "flare"].spoiler_cmd == bias).all()


def test_in_the_flare_the_spoilers_are_the_bias_plus_table_1_on_the_sink_rate_error(still):
    sc = still["lift"]
    ts = sc.timeseries
    flare = ts[ts.phase == "flare"]
    data = sc.scenario_data
    law, cfg = data["guidance"]["flare"], data["autopilot"]["flare"]["lift"]
    # the law's constant at the logged ground speed (guidance.flare.ground_speed_ref_kt)
    tau_s = law["tau_s"] * law["ground_speed_ref_kt"] * KT_TO_FPS / flare.vg_fps.to_numpy()
    e = -(flare.h_ft.to_numpy() + law["aim_ft"]) / tau_s - flare.hdot_fps.to_numpy()
    dt = data["sim"]["dt_s"]
    edot = np.zeros_like(e)
    for k in range(1, len(e)):
        edot[k] = edot[k - 1] + ((e[k] - e[k - 1]) / dt - edot[k - 1]) * dt / (
            SINK_RATE_FILTER_S + dt)
    flc = FuzzyPD(cfg["s1_e"], cfg["s1_edot"], cfg["su"], levels=data["autopilot"]["levels"])
    bias = data["plant"]["spoilers"]
    want = np.clip(bias + np.array([flc(x, y) for x, y in zip(e, edot, strict=True)]), 0.0, 1.0)
    assert len(flare) > 500
    np.testing.assert_allclose(flare.spoiler_cmd.to_numpy(), want, rtol=0, atol=1e-12)
    assert flare.spoiler_cmd.min() < bias - 0.05  # the law's sink is reached with lift


def _touchdown_sinks(design_text: str, tmp_path) -> list[float]:
    p = tmp_path / "design.yaml"
    then = tmp_path / "as_then.yaml"     # the campaign as it was when direct lift was chosen
    then.write_text(f"extends: {DESIGN}\n{PATH_GAIN_200}monte_carlo:\n  dispersions:\n"
                    f"{STANDARD_DAY}")
    p.write_text(f"extends: {then}\n{design_text}")
    _, campaign = load_campaign(p)
    return [simulate(campaign.member(i).scenario).touchdown["sink_rate_fps"] for i in HARDEST]


def test_the_campaigns_hardest_landings_without_it_land_at_most_70_percent_as_hard(tmp_path):
    before = (NO_SPOILERS + "guidance:\n  flare: {tau_s: 4.5, aim_ft: 6.75, pitch_min_deg: null,"
              " ground_speed_ref_kt: null}\n"
              "autopilot:\n  flare: {lift: null, pitch: {s1_edot: 7.5}}\n"
              "  lateral: {decrab_sideslip_max_deg: 2.5}\n")
    without = _touchdown_sinks(before, tmp_path)
    assert min(without) > 9.5, without           # the design before direct lift
    with_lift = _touchdown_sinks("", tmp_path)
    # measured: 9.6-11.1 ft/s -> 1.6-5.2 (all five now under the class's 6 ft/s)
    for w, wo in zip(with_lift, without, strict=True):
        assert w < 0.7 * wo, (with_lift, without)
    assert max(with_lift) < 6.0, with_lift


def test_the_flare_figure_shows_the_spoilers_where_direct_lift_moved_them(still):
    panels = {}
    for k in ("lift", "bias"):
        run = still[k]
        drawn = flare_figures(run.timeseries, run.events, figure_facts(run))
        controls = [d for d in drawn if d.name.endswith("elevator_throttle")]
        assert len(controls) == 1, [d.name for d in drawn]
        panels[k] = [ax.get_ylabel() for ax in controls[0].figure.axes]
        for d in drawn:
            plt.close(d.figure)
    assert panels["lift"][-1] == "spoilers [0-1]" and len(panels["lift"]) == 3
    assert "spoilers [0-1]" not in panels["bias"] and len(panels["bias"]) == 2
