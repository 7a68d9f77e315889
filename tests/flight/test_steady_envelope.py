"""Each aircraft's design of record at the corners of its autoland envelope in steady air
(issue 12), and the envelope approaches (``envelope_mc.yaml``; the F-16's: 158 KCAS, the
retard from 50 ft, the flare's attitude hold and the bank taper; the transport's: 151.3 KCAS
with the flaps at 0.7) judged by its class's specs: steady
winds at their limits (transport: headwind 25 kt, tailwind 10, crosswind
25; F-16: 25 / 10 / 15), a crosswind with a headwind in log shear, glide slopes of 2.5 and
3.5 deg, starts 300 ft above and 200 ft below the path. Every spec of the design's own
scenario passes (its class's landing specs and its stricter ones, such as the F-16's
|d| <= 5 ft on the path, which the shear of a steady 10-kt headwind broke when the
glide-slope gain programming began at 200 ft)."""

import pytest

from autoland.scenario import load_scenario
from autoland.scenario.loader import PROJECT_DIR as ROOT
from autoland.sim.build import simulate

DESIGNS = {"transport": ROOT / "scenarios" / "transport" / "autoland_jsbsim.yaml",
           "f16": ROOT / "scenarios" / "f16" / "landing_jsbsim.yaml",
           "f16 envelope": ROOT / "scenarios" / "f16" / "envelope_mc.yaml",
           "transport envelope": ROOT / "scenarios" / "transport" / "envelope_mc.yaml"}
CROSS_KT = {"transport": 25.0, "f16": 15.0, "f16 envelope": 15.0, "transport envelope": 25.0}
CONDITIONS = {
    "headwind 25 kt": "environment: {wind: {headwind_kt: 25.0, crosswind_kt: 0.0}}",
    "tailwind 10 kt": "environment: {wind: {headwind_kt: -10.0, crosswind_kt: 0.0}}",
    "crosswind": "environment: {wind: {headwind_kt: 0.0, crosswind_kt: CROSS}}",
    "crosswind from the left, log shear":
        "environment: {wind: {headwind_kt: 10.0, crosswind_kt: -CROSS, shear: log}}",
    "glide slope 2.5 deg": "guidance: {gamma_d_rad: -0.04363}",
    "glide slope 3.5 deg": "guidance: {gamma_d_rad: -0.06109}",
    "300 ft above the path": "initial: {d_ft: 300.0}",
    "200 ft below the path": "initial: {d_ft: -200.0}",
}


@pytest.mark.parametrize("condition", list(CONDITIONS))
@pytest.mark.parametrize("aircraft", list(DESIGNS))
def test_the_design_of_record_passes_every_spec(tmp_path, aircraft, condition):
    extra = CONDITIONS[condition].replace("CROSS", str(CROSS_KT[aircraft]))
    base = tmp_path / "calm.yaml"           # a campaign's nominal flies light turbulence
    base.write_text(f"extends: {DESIGNS[aircraft]}\nname: {aircraft}, calm\n"
                    "environment: {turbulence: {model: none}}\n")
    p = tmp_path / "steady.yaml"
    p.write_text(f"extends: {base}\nname: {aircraft}, {condition}\n{extra}\n")
    run = simulate(load_scenario(p))
    assert run.status == "ok", run.reason
    failed = [(v.name, v.value, v.limit) for v in run.verdicts if not v.passed]
    assert not failed, failed
    assert run.touchdown["bounces"] == 0
    assert [e.name for e in run.events][-3:] == ["touchdown", "rollout", "stop"]
