"""The campaign summary a batch prints: each spec's name in full, in one column, whatever
its length (they were cut at 30 characters: "on the centreline on the rollo")."""

from click.testing import CliRunner

from autoland.cli import main
from autoland.scenario.loader import PROJECT_DIR

FLARE_MC = PROJECT_DIR / "tests" / "cases" / "flare_mc.yaml"


def test_the_console_names_each_spec_in_full_in_one_column(tmp_path):
    p = tmp_path / "long_mc.yaml"
    long_name = "sink rate at touchdown, the paper's own target of 2 ft/s"     # 56 chars
    p.write_text(f"extends: {FLARE_MC}\nname: long names\nmonte_carlo: {{runs: 3}}\n"
                 "specs:\n"
                 f"  - {{name: \"{long_name}\", quantity: touchdown.sink_rate_fps, max: 2.0}}\n"
                 "  - {name: elevator rate, quantity: elevator_rate_dps, abs_max: 40.0}\n",
                 encoding="utf-8")
    r = CliRunner().invoke(main, ["batch", str(p), "--out", str(tmp_path / "out"),
                                  "--workers", "1", "--figures", "none"])
    assert r.exit_code in (0, 1), r.output
    rows = [line for line in r.output.splitlines()
            if line.startswith("  ") and "  tail " in line and "  normal " in line]
    width = len(long_name)
    assert [row[2:2 + width].rstrip() for row in rows] == [long_name, "elevator rate"]
    assert all(row[2 + width] == " " for row in rows)        # one column after the names
