"""A result folder re-runs the same problem from any working directory, in both command lines: its
config.toml records the configuration's files as absolute paths, and both accept the folder or its
result.json in place of a configuration."""

import shutil
from pathlib import Path

import pytest
from cli_runs import CLIS, QUICK, assert_complete, run

MODELS = Path(__file__).parents[2] / "models"


@pytest.mark.parametrize("cli", CLIS)
def test_a_run_with_a_relative_model_file_re_runs_from_elsewhere_identically(cli, solve_program, tmp_path):
    project = tmp_path / "project"
    project.mkdir()
    shutil.copy(MODELS / "female_160cm_60kg_2d.toml", project / "subject.toml")
    (project / "run.toml").write_text(QUICK + '[model]\nfile = "subject.toml"\n')
    first = run(cli, solve_program, "run.toml", "-o", tmp_path / "first", cwd=project)
    assert first.returncode == 3, first.stderr
    meta = assert_complete(tmp_path / "first")
    assert meta["config"]["model"]["file"] == str(project / "subject.toml")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    for k, argument in enumerate([tmp_path / "first", tmp_path / "first" / "result.json"]):
        again = run(cli, solve_program, argument, "-o", tmp_path / f"again{k}", cwd=elsewhere)
        assert again.returncode == 3, again.stderr
        for table in ("coordinates.csv", "torques.csv", "grf.csv", "config.toml"):
            assert (tmp_path / f"again{k}" / table).read_bytes() == (tmp_path / "first" / table).read_bytes()
