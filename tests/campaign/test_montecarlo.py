"""Monte Carlo campaigns: the ``monte_carlo:`` schema and its errors, reproducible members,
and the statistics (peaks-over-threshold tail fit) against distributions whose exceedance
probabilities are known."""

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.stats import norm

from autoland.batch.montecarlo import (
    draw,
    load_campaign,
    member_rng,
    member_seed,
    truncated_standard_normal,
)
from autoland.batch.stats import (
    campaign_statistics,
    normal_exceedance,
    pot_exceedance,
    side_value,
)
from autoland.errors import ScenarioError
from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR
from autoland.scenario.model import Dispersion, SpecConfig

ROOT = PROJECT_DIR
FLARE = ROOT / "scenarios" / "paper" / "flare_linear.yaml"


def campaign_file(tmp_path: Path, dispersions: str, runs: int = 10, seed: int = 7,
                  name: str = "mc.yaml") -> Path:
    """A campaign of the paper's flare (copied beside it as its base) with ``dispersions``
    (YAML lines, 4-space indented)."""
    shutil.copy(FLARE, tmp_path / "flare_linear.yaml")
    p = tmp_path / name
    p.write_text("extends: flare_linear.yaml\nname: flare campaign\nmonte_carlo:\n"
                 f"  runs: {runs}\n  seed: {seed}\n  dispersions:\n{dispersions}")
    return p


def line_of(path: Path, text: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if text in line)


# ----------------------------------------------------------------------------- schema


@pytest.mark.parametrize("dispersion, message", [
    ("    initial.hx_ft: {normal: {std: 1.0}}\n", "initial has no key 'hx_ft'"),
    ("    initial: {normal: {std: 1.0}}\n", "initial is a section, not a value"),
    ("    autopilot.levels: {normal: {std: 1.0}}\n", "takes int, not a real number"),
    ("    name: {choice: [a, b]}\n", "name cannot be dispersed"),
    ("    initial.h_ft: {gauss: {std: 1.0}}\n", "unknown key"),
    ("    initial.h_ft: {normal: {std: 1.0}, uniform: {low: 1, high: 2}}\n",
     "give exactly one distribution"),
    ("    initial.h_ft: {uniform: {low: 2.0, high: 1.0}}\n", "must be below high"),
    ("    initial.h_ft: {normal: {std: -1.0}}\n", "greater than or equal to 0"),
])
def test_a_bad_dispersion_is_an_error_at_its_line_and_key(tmp_path, dispersion, message):
    p = campaign_file(tmp_path, dispersion)
    line = line_of(p, dispersion.strip())
    with pytest.raises(ScenarioError, match=message) as err:
        load_campaign(p)
    assert str(err.value).startswith(f"{p}:{line}: monte_carlo.dispersions.")
    with pytest.raises(ScenarioError, match=message):      # autoland run/validate too
        load_scenario(p)


@pytest.mark.parametrize("dispersion, message", [
    ("    autopilot.flare.pitch.su: {normal: {mean: 1.0, std: 5.0}}\n",
     r"member \d+ \(seed 7\) draws -[0-9.]+, which the scenario refuses: "
     r"autopilot.flare.pitch.su: Input should be greater than or equal to 1e-09"),
    ("    plant.cg_frac_cbar: {normal: {mean: 0.3, std: 0.01}}\n",
     "member 0 .* plant.linear.cg_frac_cbar: unknown key"),
    ("    guidance.gamma_d_rad: {uniform: {low: -0.3, high: -0.01}}\n",
     "guidance.gamma_d_rad: Input should be (greater|less) than"),
])
def test_a_member_whose_value_the_schema_refuses_names_the_dispersion(tmp_path, dispersion,
                                                                      message):
    p = campaign_file(tmp_path, dispersion, runs=50)
    _, campaign = load_campaign(p)          # the nominal is fine
    key = dispersion.split(":")[0].strip()
    with pytest.raises(ScenarioError, match=message) as err:
        for k in range(campaign.runs):
            campaign.member(k)
    assert str(err.value).startswith(f"{p}:{line_of(p, key)}: monte_carlo.dispersions.{key}:")


def test_a_missing_section_cannot_be_dispersed_into(tmp_path):
    shutil.copy(ROOT / "scenarios" / "paper" / "glide_linear.yaml", tmp_path / "glide.yaml")
    p = tmp_path / "mc.yaml"
    p.write_text("extends: glide.yaml\nmonte_carlo:\n  runs: 3\n  seed: 1\n  dispersions:\n"
                 "    guidance.flare.aim_ft: {uniform: {low: 0.1, high: 1.0}}\n")
    with pytest.raises(ScenarioError, match="the scenario has no guidance.flare section") as e:
        load_campaign(p)
    assert str(e.value).startswith(f"{p}:6: monte_carlo.dispersions.guidance.flare.aim_ft:")


def test_the_schema_documents_the_monte_carlo_block():
    from autoland.cli.reports import scenario_schema

    s = scenario_schema()
    mc = s["$defs"]["MonteCarloConfig"]
    assert set(mc["properties"]) == {"runs", "seed", "dispersions"}
    assert mc["additionalProperties"] is False
    assert all(p.get("description") for p in mc["properties"].values())
    assert set(s["$defs"]["Dispersion"]["properties"]) == {"normal", "uniform",
                                                          "truncated_normal", "choice"}


def test_autoland_run_flies_the_nominal_of_a_campaign(tmp_path):
    p = campaign_file(tmp_path, "    initial.h_ft: {normal: {std: 5.0}}\n")
    sc = load_scenario(p)
    assert sc.initial.h_ft == 30.0 and sc.monte_carlo.runs == 10


# ----------------------------------------------------------------------------- members


def test_member_values_depend_on_seed_index_and_key_only(tmp_path):
    disp = ("    initial.h_ft: {normal: {std: 0.5}}\n"
            "    initial.dvt_fps: {uniform: {low: -2.0, high: 2.0}}\n")
    _, few = load_campaign(campaign_file(tmp_path, disp, runs=5, name="few.yaml"))
    _, many = load_campaign(campaign_file(tmp_path, disp, runs=1000, name="many.yaml"))
    more = disp + "    autopilot.flare.pitch.su: {normal: {std: 1.0}}\n"
    _, wider = load_campaign(campaign_file(tmp_path, more, runs=5, name="wider.yaml"))
    _, other = load_campaign(campaign_file(tmp_path, disp, runs=5, seed=8, name="other.yaml"))
    for k in (0, 3, 4):
        v = few.values(k)
        assert many.values(k) == v                     # however many members
        assert {key: wider.values(k)[key] for key in v} == v   # whatever else is dispersed
        assert other.values(k) != v                    # another seed, other values
        m = few.member(k)
        assert m.scenario.initial.h_ft == v["initial.h_ft"]
        assert m.scenario.initial.dvt_fps == v["initial.dvt_fps"]
        assert m.seed == member_seed(7, k) and 0 <= m.seed <= 2**31 - 1
    assert few.values(1) != few.values(2)
    assert few.member(2).scenario.name == "flare campaign (member 2)"
    assert few.member(2).scenario.monte_carlo is None


def test_the_draws_follow_their_distributions():
    n = 4000
    normal = Dispersion(normal={"mean": 10.0, "std": 2.0})
    x = np.array([draw(normal, member_rng(3, k, "a.b")) for k in range(n)])
    assert abs(x.mean() - 10.0) < 4 * 2.0 / np.sqrt(n)
    assert abs(x.std() / 2.0 - 1.0) < 0.05
    default_mean = Dispersion(normal={"std": 1.0})
    y = np.array([draw(default_mean, member_rng(3, k, "a.b"), nominal=30.0) for k in range(500)])
    assert abs(y.mean() - 30.0) < 4 / np.sqrt(500)
    uni = Dispersion(uniform={"low": -1.0, "high": 3.0})
    u = np.array([draw(uni, member_rng(3, k, "c")) for k in range(n)])
    assert u.min() >= -1.0 and u.max() <= 3.0 and abs(u.mean() - 1.0) < 0.08
    tn = Dispersion(truncated_normal={"mean": 0.0, "std": 1.0, "low": -0.5, "high": 2.0})
    t = np.array([draw(tn, member_rng(3, k, "d")) for k in range(n)])
    assert t.min() >= -0.5 and t.max() <= 2.0
    from scipy.stats import truncnorm
    assert abs(t.mean() - truncnorm.mean(-0.5, 2.0)) < 4 * truncnorm.std(-0.5, 2.0) / np.sqrt(n)
    ch = Dispersion(choice=[1, 2, 3])
    c = [draw(ch, member_rng(3, k, "e")) for k in range(3000)]
    assert set(c) == {1, 2, 3} and all(900 < c.count(v) < 1100 for v in (1, 2, 3))


def test_the_truncated_normal_inverse_cdf_matches_scipy_far_in_the_tails():
    from scipy.stats import truncnorm

    for a, b in [(-1.0, 1.0), (-3.0, 0.5), (2.0, 6.0), (8.0, 9.0), (-9.0, -8.0)]:
        for u in (0.0, 0.1, 0.5, 0.9, 0.999):
            assert truncated_standard_normal(a, b, u) == pytest.approx(
                truncnorm.ppf(u, a, b), rel=1e-9, abs=1e-12)


def test_the_members_of_a_turbulent_scenario_get_their_own_turbulence_seed(tmp_path):
    import yaml

    from autoland.batch.montecarlo import load_with_data

    _, data, _ = load_with_data(ROOT / "scenarios" / "f16" / "glide_jsbsim.yaml")
    data["environment"] = {"turbulence": {"model": "dryden", "seed": 3}}
    data["monte_carlo"] = {"runs": 5, "seed": 11,
                           "dispersions": {"initial.y_ft": {"normal": {"std": 10.0}}}}
    p = tmp_path / "turbulent.yaml"
    p.write_text(yaml.safe_dump(data))
    _, campaign = load_campaign(p)
    seeds = [campaign.member(k).scenario.environment.turbulence.seed for k in range(5)]
    assert seeds == [member_seed(11, k) for k in range(5)] and len(set(seeds)) == 5
    data["environment"] = {}                          # still air: the seed is left alone
    p.write_text(yaml.safe_dump(data))
    _, still = load_campaign(p)
    assert still.member(0).scenario.environment.turbulence.seed == 0


def test_a_bad_member_is_exit_2_on_one_line_before_anything_flies(tmp_path):
    p = campaign_file(tmp_path, "    autopilot.flare.pitch.su: {normal: {mean: 1.0, std: 5.0}}\n",
                      runs=50)
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "autoland.cli", "batch", str(p), "--out",
                           str(out), "--workers", "1"], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr
    assert f"{p}:{line_of(p, 'pitch.su')}: monte_carlo.dispersions.autopilot.flare.pitch.su:" \
        in proc.stderr
    assert not out.exists()


# ----------------------------------------------------------------------------- statistics


def test_the_tail_fit_recovers_an_exponential_exceedance_probability():
    """Exp(1) beyond 5: P = e^-5 = 6.7e-3, from 2000 runs (so about 13 observed). The
    generalized Pareto family contains the exponential (shape 0), so the estimate is
    unbiased: over 30 seeds its median is within 15 % of the truth and every one within a
    factor 2 (200 seeds give a 95 % range of 0.54-1.44 times the truth). A normal fit to
    the same samples is wrong by more than 5x: the reason for the tail fit."""
    truth = np.exp(-5.0)
    ratios, shapes, normal = [], [], []
    for seed in range(30):
        z = np.random.default_rng(seed).exponential(1.0, 2000) - 5.0
        est = pot_exceedance(z)
        assert est.method == "GPD" and est.n == 2000 and est.exceedances == 200
        ratios.append(est.p / truth)
        shapes.append(est.shape)
        normal.append(normal_exceedance(z) / truth)
    assert 0.85 < np.median(ratios) < 1.15
    assert 0.5 < min(ratios) and max(ratios) < 2.0
    assert abs(np.median(shapes)) < 0.1
    assert np.median(normal) < 0.2


def test_the_tail_fits_note_names_its_threshold_in_the_quantitys_units():
    """z = value - limit: the 90 % threshold of Exp(1) - 5 is ln 10 - 5 = -2.70, i.e.
    2.70 inside the limit (the page's reader sees the threshold, not a negative z)."""
    z = np.random.default_rng(3).exponential(1.0, 2000) - 5.0
    est = pot_exceedance(z)
    inside = -float(np.quantile(z, 0.9))
    assert inside == pytest.approx(5.0 - np.log(10.0), abs=0.1)
    assert est.note == (f"GPD fit to 200 exceedances of 2000 runs over a threshold "
                        f"{inside:.4g} inside the limit")
    bounded = pot_exceedance(np.random.default_rng(4).uniform(0.0, 1.0, 2000) - 1.5)
    assert bounded.shape < 0 and "the limit is beyond the fitted tail's end" in bounded.note


def test_the_tail_fit_and_the_normal_fit_on_normal_samples():
    """N(0, 1) beyond 3: P = 1.35e-3 from 5000 runs. The GPD approximates the normal tail
    (shape -> 0 slowly): median within 30 % over 30 seeds. The normal fit is the exact
    model here: within 25 % on each seed."""
    truth = norm.sf(3.0)
    tail, normal = [], []
    for seed in range(30):
        z = np.random.default_rng(1000 + seed).normal(0.0, 1.0, 5000) - 3.0
        tail.append(pot_exceedance(z).p / truth)
        normal.append(normal_exceedance(z) / truth)
    assert 0.7 < np.median(tail) < 1.3
    assert 0.75 < min(normal) and max(normal) < 1.25


def test_the_tail_fit_says_when_it_is_unavailable():
    rng = np.random.default_rng(0)
    few = pot_exceedance(rng.normal(size=40) - 3)
    assert few.p is None and "40 runs, it needs at least 50" in few.note
    thin = pot_exceedance(np.r_[np.zeros(95), np.full(5, 1.0)] - 3)
    assert thin.p is None and "5 exceedances over the 90% threshold" in thin.note
    ties = pot_exceedance(np.r_[np.zeros(90), np.full(10, 1.0)] - 3)
    assert ties.p is None and "all equal" in ties.note
    z = rng.normal(size=200)                                # half the runs beyond the limit
    failing = pot_exceedance(z)
    assert failing.method == "observed" and failing.p == np.mean(z > 0)


def test_campaign_statistics_per_spec_side():
    specs = [SpecConfig(name="sink", quantity="touchdown.sink_rate_fps", min=0.5, max=2.0),
             SpecConfig(name="throttle", quantity="throttle_cmd", min=0.0, max=1.0),
             SpecConfig(name="rate", quantity="elevator_rate_dps", abs_max=40.0)]
    rng = np.random.default_rng(5)
    sink = rng.normal(1.2, 0.3, 120)
    recs = []
    for i, s in enumerate(sink):
        recs.append({"specs": [
            {"name": "sink", "value": float(s), "passed": bool(0.5 <= s <= 2.0)},
            {"name": "throttle", "value": [0.1, 0.5 + i / 1000], "passed": True},
            {"name": "rate", "value": 30.0 + i / 10, "passed": 30.0 + i / 10 <= 40.0}]})
    recs.append({"specs": []})                          # a run that gave no verdicts
    stats = {(s.name, s.side): s for s in campaign_statistics(recs, specs)}
    assert set(stats) == {("sink", "min"), ("sink", "max"), ("throttle", "min"),
                          ("throttle", "max"), ("rate", "max")}
    lo = stats[("sink", "min")]
    assert lo.runs == 121 and lo.n == 120
    assert lo.mean == pytest.approx(sink.mean()) and lo.std == pytest.approx(sink.std(ddof=1))
    assert lo.percentiles[95] == pytest.approx(np.percentile(sink, 95))
    assert lo.beyond == int(np.sum(sink < 0.5))
    assert lo.failures == int(np.sum((sink < 0.5) | (sink > 2.0))) + 1
    assert stats[("throttle", "max")].mean == pytest.approx(0.5 + 0.0595)
    assert stats[("throttle", "min")].percentiles[50] == pytest.approx(0.1)
    rate = stats[("rate", "max")]
    assert rate.beyond == sum(30.0 + i / 10 > 40.0 for i in range(120))
    assert rate.tail.available and rate.tail.n == 120
    assert side_value([1.0, 3.0], "max") == 3.0 and side_value([1.0, 3.0], "min") == 1.0
    assert side_value(None, "max") is None and side_value(float("nan"), "max") is None
