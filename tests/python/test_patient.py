"""A virtual patient: a patient file reused by configurations, free weight bearing predicted with the
protection term, and the weight-bearing metrics of every result (result.json, summary, Result)."""

from __future__ import annotations

import json
import subprocess
import sys

import crutchgait
import pytest
from cli_runs import CLIS, command

PATIENT = """# 1.75 m man, left leg injured, weak left knee extensors, tolerates a fifth of his weight on it
[model]
subject = "custom"
height = 1.75
mass = 72.0
sex = "male"
[gait]
injured_side = "left"
[actuation.weakness]
knee_extension_l = 0.6
[weight_bearing]
mode = "free"
tolerated_load = 0.2
"""

THREE_POINT = """[patient]
file = "patient.toml"
[gait]
pattern = "three-point"
[actuation]
type = "mtg"
[mesh]
intervals = 20
"""


def test_patient_file_values_and_changes(tmp_path):
    (tmp_path / "patient.toml").write_text(PATIENT)
    (tmp_path / "run.toml").write_text(THREE_POINT + "[weight_bearing]\ntolerated_load = 0.25\n")
    c = crutchgait.load_config(tmp_path / "run.toml")
    assert c["model.mass"] == 72.0 and c["gait.injured_side"] == "left"
    assert c["actuation.weakness"] == {"knee_extension_l": 0.6}
    assert c["weight_bearing.tolerated_load"] == 0.25  # the configuration's own key wins
    assert "# file = " in c.to_toml()  # written out, the file recorded as a comment
    assert c.with_changes({"actuation.weakness": {"knee_extension_l": 0.3}})["actuation.weakness"] == {
        "knee_extension_l": 0.3
    }
    with pytest.raises(crutchgait.UserError, match="patient.file"):
        c.with_changes({"patient.file": "other.toml"})


@pytest.mark.parametrize("cli", CLIS)
def test_patient_file_mistake_is_one_line(cli, solve_program, tmp_path):
    (tmp_path / "patient.toml").write_text("[solver]\ntolerance = 1e-3\n")
    (tmp_path / "run.toml").write_text(THREE_POINT)
    args = ["--check", "run.toml"] if cli == "cpp" else ["run.toml"]
    p = subprocess.run(
        command(cli, solve_program, *args)
        if cli == "cpp"
        else [sys.executable, "-m", "crutchgait", "check", *args],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        timeout=120,
    )
    assert p.returncode == 2, (p.stdout, p.stderr)
    assert "patient.toml: solver.tolerance: is no patient key" in p.stderr
    assert "Traceback" not in p.stderr


def test_free_weight_bearing_is_predicted_and_reported(solve_program, tmp_path):
    """The injured foot's load follows from the tolerated load (not a bound): above it only as far as the
    protection term allows; the metrics are in result.json, the summary and Result.weight_bearing."""
    (tmp_path / "patient.toml").write_text(PATIENT)
    (tmp_path / "run.toml").write_text(THREE_POINT)
    p = subprocess.run(
        [str(solve_program), "run.toml", "-o", "out"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        timeout=600,
    )
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr
    assert "weight bearing [mean in stance (BW), share of vertical impulse]: foot_r" in p.stdout
    meta = json.loads((tmp_path / "out" / "result.json").read_text())
    assert meta["success"], meta["status"]
    assert meta["config"]["patient"]["file"] == str((tmp_path / "patient.toml").resolve())
    assert "protection" in meta["objective_terms"] and meta["objective_terms"]["protection"] >= 0.0
    bearing = crutchgait.load_result(tmp_path / "out").weight_bearing
    assert set(bearing) == {"foot_r", "foot_l", "crutch_r", "crutch_l"}
    injured = bearing["foot_l"]
    assert injured["role"] == "injured"
    # Free: no bound holds it (3 BW), yet it stays near the tolerated 0.2 BW instead of a normal gait's ~1 BW.
    assert 0.1 < injured["mean_stance_bw"] < 0.3, injured
    assert injured["peak_bw"] < 0.4, injured
    assert bearing["foot_r"]["peak_bw"] > 0.9
    shares = [b["impulse_share"] for b in bearing.values()]
    assert sum(shares) == pytest.approx(1.0)
    # The share is the impulse over all contacts' impulse (the cycle's vertical impulse carries the weight).
    total = sum(b["impulse_bw_s"] for b in bearing.values())
    assert injured["impulse_share"] == pytest.approx(injured["impulse_bw_s"] / total)
    weight_bw = meta["system_weight_n"] / meta["body_weight_n"]
    assert total == pytest.approx(meta["duration_s"] * weight_bw, rel=0.02)
