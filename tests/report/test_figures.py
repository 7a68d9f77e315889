"""A run's figures: numbered as the paper numbers them for each case, over the interval
that matters, every spec bound drawn on the panel it bounds over its window, event labels
that never overlap, the runway on the ground track, captions naming aircraft and case,
and the file formats."""

from __future__ import annotations

import itertools
import json
import math

import numpy as np
import pytest
from matplotlib.collections import LineCollection
from matplotlib.patches import Rectangle
from matplotlib.text import Annotation

from autoland.plots import draw_figures
from autoland.report.figures import write_figures
from autoland.report.files import write_run
from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR
from autoland.sim.build import simulate
from autoland.sim.figfacts import figure_facts

SCENARIOS = PROJECT_DIR / "scenarios"


@pytest.fixture(scope="module")
def f16():
    """The F-16's last 400 ft: capture, flare, touchdown, braked rollout, lateral loops."""
    return simulate(load_scenario(SCENARIOS / "f16" / "final_jsbsim.yaml"))


@pytest.fixture(scope="module")
def f16_figures(f16):
    return {d.name: d for d in draw_figures("auto", f16.timeseries, f16.events,
                                            figure_facts(f16))}


@pytest.fixture(scope="module")
def glide():
    return simulate(load_scenario(SCENARIOS / "paper" / "glide_linear.yaml"))


def _t(run, name):
    return run.event_time_s(name)


def test_the_f16_run_writes_the_papers_figs_17_to_24_and_names_the_rest(f16_figures):
    names = list(f16_figures)
    assert names[:8] == ["fig17_glide_path", "fig18_deviation", "fig19_alpha_theta",
                         "fig20_velocity", "fig21_bank_yaw", "fig22_rates", "fig23_elevator",
                         "fig24_aileron_rudder"]
    assert names[8:] == ["throttle", "flare_path", "flare_pitch", "flare_sink_rate",
                         "flare_elevator_throttle", "profile", "ground_track", "rollout"]
    for n, name in zip(range(17, 25), names[:8], strict=True):
        assert f16_figures[name].figure.get_suptitle().startswith(f"Fig. {n} - ")
    assert not any(f16_figures[n].figure.get_suptitle().startswith("Fig.") for n in names[8:])
    for d in f16_figures.values():           # a caption for every figure, aircraft and case
        assert d.caption.count("F-16 on JSBSim") == 1 and len(d.caption) > 60
    assert "numbered as the paper's section IV.B" in f16_figures["fig18_deviation"].caption


def test_the_f16_throttle_does_not_claim_the_transports_lag(f16_figures):
    labels = f16_figures["throttle"].figure.axes[0].get_legend_handles_labels()[1]
    assert "throttle position" in labels and not any("lag" in x for x in labels)


def test_the_transport_keeps_figs_7_to_16_with_its_5_s_lag(glide):
    drawn = draw_figures("auto", glide.timeseries, glide.events, figure_facts(glide))
    assert [d.name[:5] for d in drawn] == [f"fig{n:02d}" for n in range(7, 13)]
    throttle = next(d for d in drawn if d.name == "fig11_throttle")
    assert "throttle (after the 5-s lag)" in throttle.figure.axes[0].get_legend_handles_labels()[1]
    assert all("Linear transport model (the paper's section IV.A)" in d.caption for d in drawn)


def test_the_approach_ends_at_the_flare_and_the_flare_just_after_the_touchdown(f16,
                                                                              f16_figures):
    t_flare, t_td = _t(f16, "flare"), _t(f16, "touchdown")
    for name in ("fig17_glide_path", "fig18_deviation", "fig20_velocity", "fig23_elevator"):
        assert f16_figures[name].figure.axes[0].get_xlim() == pytest.approx((0.0, t_flare))
    for name in ("flare_path", "flare_sink_rate"):
        assert f16_figures[name].figure.axes[0].get_xlim() == pytest.approx(
            (t_flare - 3.0, t_td + 3.0))
    for name in ("fig21_bank_yaw", "fig24_aileron_rudder"):       # lateral: to the touchdown
        assert f16_figures[name].figure.axes[0].get_xlim() == pytest.approx((0.0, t_td))
    rollout = f16_figures["rollout"].figure
    assert rollout.axes[0].get_xlim() == pytest.approx((t_td, f16.timeseries["t_s"].iloc[-1]))
    assert [ax.get_ylabel() for ax in rollout.axes] == [
        "right of the centreline [ft]", "ground speed [kt]", "wheel brakes [0-1]",
        "steering [-1..1, + right]"]


def _limit_lines(ax):
    """(label, y values, x spans) of each bound drawn on ``ax`` (a labelled collection of
    lines and the unlabelled ones after it)."""
    out = []
    for c in ax.collections:
        if isinstance(c, LineCollection) and c.get_label() and not c.get_label().startswith("_"):
            out.append((c.get_label(), [], []))
        if isinstance(c, LineCollection) and out:
            for seg in c.get_segments():
                if seg[0][1] not in out[-1][1]:
                    out[-1][1].append(float(seg[0][1]))
                if (seg[0][0], seg[1][0]) not in out[-1][2]:
                    out[-1][2].append((float(seg[0][0]), float(seg[1][0])))
    return [(label, sorted(ys), spans) for label, ys, spans in out]


def test_every_spec_bound_is_drawn_on_the_panel_it_bounds_over_its_window(f16, f16_figures,
                                                                         glide):
    elevator = next(d for d in draw_figures("auto", glide.timeseries, glide.events,
                                            figure_facts(glide)) if d.name == "fig12_elevator")
    rate = _limit_lines(elevator.figure.axes[1])       # 33 deg/s against 40: drawn
    assert [(label, ys) for label, ys, _ in rate] == [
        ("elevator rate: |elevator_rate| \u2264 40 deg/s", [-40.0, 40.0])]
    (label, ys, spans), = _limit_lines(elevator.figure.axes[0])
    assert label == "elevator inside servo limit: |de_cmd| \u2264 20.5 deg" and ys == [-20.5, 20.5]
    d_dev = next(d for d in draw_figures("auto", glide.timeseries, glide.events,
                                         figure_facts(glide)) if d.name == "fig08_deviation")
    (label, ys, spans), = _limit_lines(d_dev.figure.axes[0])
    assert label.startswith("deviation settled") and ys == [-2.0, 2.0]
    assert spans[0][0] == pytest.approx(_t(glide, "capture") + 10.0, abs=0.03)   # its window
    assert "after capture + 10 s" in d_dev.caption
    notes = [t.get_text() for t in f16_figures["fig23_elevator"].figure.axes[1].texts]
    assert notes == [f"{arrow} off scale: elevator rate |elevator_rate| \u2264 60 deg/s"
                     for arrow in ("\u2191", "\u2193")]  # +-4 against 60
    t_td, t_end = _t(f16, "touchdown"), f16.timeseries["t_s"].iloc[-1]
    (label, ys, spans), = _limit_lines(f16_figures["rollout"].figure.axes[0])
    assert label.startswith("on the centreline on the rollout") and ys == [-27.0, 27.0]
    (x0, x1), = spans                        # during touchdown and rollout: the whole figure
    assert x0 == pytest.approx(t_td, abs=0.01) and x1 == pytest.approx(t_end)
    (label, ys, spans), = _limit_lines(f16_figures["flare_pitch"].figure.axes[0])
    assert label.startswith("pitch at touchdown") and ys == [0.0, 15.0]  # a bar at touchdown
    assert all(a < t_td < b and b - a < 1.0 for a, b in spans)
    assert "Dashed red: pitch at touchdown" in f16_figures["flare_pitch"].caption


def test_a_bound_far_from_the_data_is_named_not_drawn(tmp_path):
    sc = load_scenario(SCENARIOS / "paper" / "glide_linear.yaml")
    deviation = next(s for s in sc.specs if s.name == "deviation settled")
    sc = sc.model_copy(update={"specs": [*sc.specs, deviation.model_copy(
        update={"name": "loose", "abs_max": 5000.0, "after": None})]})
    run = simulate(sc)
    dev = next(d for d in draw_figures("auto", run.timeseries, run.events, figure_facts(run))
               if d.name == "fig08_deviation").figure.axes[0]
    assert dev.get_ylim()[1] < 400.0                      # the curve keeps its scale
    notes = [t.get_text() for t in dev.texts]
    assert any(n.startswith("\u2191 off scale: loose |d| \u2264 5000 ft") for n in notes)


def test_event_labels_never_overlap(f16_figures):
    for d in f16_figures.values():
        fig = d.figure
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        boxes = [a.get_window_extent(renderer) for ax in fig.axes for a in ax.texts
                 if isinstance(a, Annotation)]
        for a, b in itertools.combinations(boxes, 2):
            assert not a.overlaps(b), f"{d.name}: event labels overlap"
    labels = [a.get_text() for a in f16_figures["rollout"].figure.axes[0].texts]
    assert labels == ["touchdown", "rollout", "stop"]      # close together, all shown


def test_the_ground_track_shows_the_runway_threshold_zone_and_touchdown(f16, f16_figures):
    ax = f16_figures["ground_track"].figure.axes[1]
    rects = {p.get_label(): p for p in ax.patches if isinstance(p, Rectangle)}
    runway = rects["runway 10,000 x 150 ft"]
    assert (runway.get_x(), runway.get_y(), runway.get_width(), runway.get_height()) == (
        0.0, -75.0, 10000.0, 150.0)
    zone = rects["touchdown zone (spec)"]
    assert (zone.get_x(), zone.get_x() + zone.get_width(), zone.get_y(),
            zone.get_height()) == (200.0, 2500.0, -10.0, 20.0)
    lines = {ln.get_label(): ln for ln in ax.lines}
    assert lines["threshold"].get_xdata().tolist() == [0.0, 0.0]
    td, = (ln for label, ln in lines.items() if label.startswith("touchdown at x = "))
    assert td.get_xdata()[0] == pytest.approx(f16.touchdown["x_ft"])


def test_the_profile_has_the_glide_path_through_the_gpip(f16_figures):
    ax = f16_figures["profile"].figure.axes[0]
    path = next(ln for ln in ax.lines if ln.get_label().startswith("glide path"))
    x, h = path.get_xdata(), path.get_ydata()
    assert x[-1] == 1000.0 and h[-1] == pytest.approx(0.0)
    assert (h[0] - h[-1]) / (x[-1] - x[0]) == pytest.approx(math.tan(0.045))
    cg = next(ln for ln in ax.lines if ln.get_label() == "cg (from d)")
    assert np.nanmax(np.abs(cg.get_ydata() - np.interp(cg.get_xdata(), x, h))[:100]) < 5.0


def test_no_lateral_figures_without_lateral_control(glide, tmp_path):
    assert not any(d.name.endswith(("bank_yaw", "rates", "aileron_rudder"))
                   for d in draw_figures("auto", glide.timeseries, glide.events,
                                         figure_facts(glide)))
    sc = load_scenario(SCENARIOS / "f16" / "final_jsbsim.yaml")
    plain = sc.model_copy(update={"autopilot": sc.autopilot.model_copy(update={"lateral": None})})
    run = simulate(plain.model_copy(update={"specs": []}))
    names = [d.name for d in draw_figures("auto", run.timeseries, run.events, figure_facts(run))]
    assert "fig21_bank_yaw" not in names and "ground_track" in names


@pytest.mark.parametrize("fmt", ["png", "svg", "pdf"])
def test_formats_and_the_manifest(glide, tmp_path, fmt):
    paths = write_figures(glide, tmp_path, fmt=fmt, dpi=200)
    manifest = json.loads((tmp_path / "figures.json").read_text())
    assert manifest["format"] == fmt and len(manifest["figures"]) == 6
    assert [p.name for p in paths[:-1]] == [f["file"] for f in manifest["figures"]]
    head = (tmp_path / manifest["figures"][0]["file"]).read_bytes()[:8]
    assert head.startswith({"png": b"\x89PNG", "svg": b"<?xml", "pdf": b"%PDF"}[fmt])
    if fmt == "png":                              # 7 in x 4.3 in at 200 dpi
        w, h = (int.from_bytes(head_bytes, "big") for head_bytes in (
            (tmp_path / paths[0].name).read_bytes()[16:20],
            (tmp_path / paths[0].name).read_bytes()[20:24]))
        assert (w, h) == (1400, 860)
    again = write_figures(glide, tmp_path, fmt=fmt, dpi=200)   # the same bytes again
    assert [p.read_bytes() for p in again[:2]] == [p.read_bytes() for p in paths[:2]]


def test_a_rebuild_removes_the_figures_no_longer_drawn(glide, tmp_path):
    write_run(glide, tmp_path)
    write_figures(glide, tmp_path, kind="glide", fmt="svg")
    assert not list(tmp_path.glob("*.png")) and len(list(tmp_path.glob("*.svg"))) == 6


def _lateral_history(aileron_deg, rudder_deg):
    import pandas as pd

    t = np.arange(len(aileron_deg)) * 0.1
    zero = np.zeros_like(t)
    return pd.DataFrame({"t_s": t, "phi_rad": zero, "phi_cmd_rad": zero, "psi_rad": zero,
                         "beta_rad": zero, "p_rps": zero, "q_rps": zero, "r_rps": zero,
                         "aileron_cmd_deg": aileron_deg, "rudder_cmd_deg": rudder_deg})


def test_the_surfaces_travel_is_drawn_where_the_command_nears_it_and_named_where_far():
    from autoland.plots import Case, FigureFacts, Travel
    from autoland.plots.lateral import lateral_figures

    n = 200
    swing = 15.0 * np.sin(np.linspace(0.0, 6.0 * math.pi, n))     # within 2 ranges of 20
    ts = _lateral_history(swing, 0.5 * np.sin(np.linspace(0.0, 4.0, n)))
    facts = FigureFacts(case=Case("Transport on JSBSim"), lateral=True,
                        travel=(Travel("aileron_cmd_deg", "aileron", -20.0, 20.0),
                                Travel("rudder_cmd_deg", "rudder", -25.0, 25.0)))
    fig = next(d for d in lateral_figures(ts, [], facts) if d.name == "aileron_rudder")
    aileron, rudder = fig.figure.axes
    drawn = [ln for ln in aileron.lines if ln.get_linestyle() == "-."]
    assert sorted(float(ln.get_ydata()[0]) for ln in drawn) == [-20.0, 20.0]
    assert [ln.get_label() for ln in drawn][0] == "aileron travel"
    lo, hi = aileron.get_ylim()
    assert lo < -20.0 and hi > 20.0                            # both lines inside the panel
    assert not [ln for ln in rudder.lines if ln.get_linestyle() == "-."]   # 50 ranges away
    assert [t.get_text() for t in rudder.texts] == ["\u2191 off scale: rudder travel 25 deg",
                                                    "\u2193 off scale: rudder travel -25 deg"]
    assert rudder.get_ylim()[1] < 2.0                          # the curve keeps its scale
    assert "Dash-dot grey: the surfaces' travel (aileron \u00b120 deg; rudder \u00b125 deg)." \
        in fig.caption


def test_the_travel_is_the_plant_profiles_and_only_where_one_is_written():
    from autoland.plants.jsbsim.profiles import PROFILES
    from autoland.sim.figfacts import travel_of

    for name, stock in (("transport", False), ("f16", False), ("c172x", True)):
        p = PROFILES[(name, stock)]
        got = {t.column: (t.lo_deg, t.hi_deg) for t in
               travel_of({"kind": "jsbsim", "aircraft": name, "stock": stock})}
        assert got == {"aileron_cmd_deg": p.aileron.travel_deg,
                       "rudder_cmd_deg": p.rudder.travel_deg}
    assert travel_of({"kind": "jsbsim", "aircraft": "transport"})[0].text == "aileron \u00b120 deg"
    c172 = travel_of({"kind": "jsbsim", "aircraft": "c172x", "stock": True})[0]
    assert c172.text == "aileron -20 to 15 deg"                     # asymmetric
    assert travel_of({"kind": "linear"}) == ()
    assert travel_of({"kind": "jsbsim", "aircraft": "f16", "aircraft_dir": "/models"}) == ()
    assert travel_of({"kind": "jsbsim", "aircraft": "glider", "stock": True}) == ()


def test_the_f16_aileron_and_rudder_figure_states_their_travel(f16_figures):
    caption = f16_figures["fig24_aileron_rudder"].caption
    assert "the surfaces' travel (aileron \u00b121.5 deg; rudder \u00b130 deg)" in caption
