"""Result folders from both command lines: claimed before the solve (concurrent runs never share one), an
unusable destination is a one-line user error before any work, --overwrite leaves nothing of the earlier
run."""

import json
import subprocess

import pytest
from cli_runs import CLIS, QUICK, assert_complete, assert_user_error, command, run


@pytest.fixture()
def config(tmp_path):
    path = tmp_path / "run.toml"
    path.write_text(QUICK)
    return path


@pytest.mark.parametrize("cli", CLIS)
def test_unusable_destinations_are_one_line_errors_before_any_work(cli, solve_program, config, tmp_path):
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    notes = tmp_path / "notes"
    notes.mkdir()
    (notes / "thesis.tex").write_text("x")
    stop = tmp_path / "stop"
    stop.write_text("")
    cases = [
        (["-o", a_file / "run"], ["is a file", str(a_file)]),
        (["-o", a_file, "--overwrite"], ["a result folder to replace", "is a file"]),
        (["-o", notes, "--overwrite"], ["holds files but no result.json"]),
        (["-o", "/"], ["not the filesystem root"]),
        (["-o", "."], ["'.'", "is the folder it is in"]),
        (["-o", ".."], ["'..'", "is the folder it is in"]),
        (["-o", ""], ["expected a folder name"]),
        (["-o", "/proc/crutchgait_run"], ["a folder that can be created", "/proc/crutchgait_run"]),
        (["-o", tmp_path / "out", "--stop-file", stop], ["stop", "a file that does not exist yet"]),
    ]
    for args, fragments in cases:
        assert_user_error(run(cli, solve_program, config, *args, cwd=tmp_path), *fragments)
    assert (notes / "thesis.tex").is_file() and a_file.read_text() == "x"
    assert not (tmp_path / "out").exists() and not (tmp_path / "-2").exists()


def test_an_output_folder_from_the_configuration_is_named_with_its_key(solve_program, tmp_path):
    config = tmp_path / "run.toml"
    config.write_text(QUICK + '[output]\nfolder = "/"\n')
    for cli in CLIS:
        assert_user_error(run(cli, solve_program, config), f"{config}: output.folder: value '/'")


@pytest.mark.parametrize("cli", CLIS)
def test_two_runs_started_together_into_one_folder_get_distinct_folders(cli, solve_program, tmp_path):
    strides = (1.0, 1.1)
    procs = []
    for stride in strides:
        config = tmp_path / f"stride_{stride}.toml"
        config.write_text(QUICK + f"[gait]\nstride = {stride}\n")
        procs.append(
            subprocess.Popen(
                command(cli, solve_program, config, "-o", tmp_path / "run"),
                stdout=subprocess.PIPE,
                stderr=subprocess.PIPE,
                text=True,
            )
        )
    outputs = [p.communicate(timeout=300) for p in procs]
    for p, (_, err) in zip(procs, outputs, strict=True):
        assert p.returncode == 3, err  # the iteration limit
    folders = {tmp_path / "run", tmp_path / "run-2"}
    assert {child for child in tmp_path.iterdir() if child.is_dir()} == folders
    found = {assert_complete(f)["config"]["gait"]["stride"] for f in folders}
    assert found == set(strides)
    notes = [out for out, _ in outputs if "run-2 (" in out]
    assert len(notes) == 1 and ("is being written by another run" in notes[0] or "is not empty" in notes[0])


@pytest.mark.parametrize("cli", CLIS)
def test_overwrite_leaves_none_of_the_earlier_runs_files(cli, solve_program, config, tmp_path):
    earlier = tmp_path / "run"
    (earlier / "plots").mkdir(parents=True)
    for name in ("activations.sto", "activations.csv", "mtg_components.sto", "plots/activations.png"):
        (earlier / name).write_text("of an earlier MTG run")
    (earlier / "result.json").write_text(json.dumps({"status": "optimal", "files": ["activations.sto"]}))
    p = run(cli, solve_program, config, "-o", earlier, "--overwrite")
    assert p.returncode == 3, p.stderr
    meta = assert_complete(earlier)
    assert meta["status"] == "maximum iterations"
    assert {"joint_loads.sto", "joint_loads.csv"} <= set(meta["files"])  # written unconverged too
    assert not list(earlier.glob("activations.*")) and not (earlier / "plots").exists()
    assert not (earlier / ".crutchgait-run").exists()


def test_a_run_that_fails_before_writing_leaves_no_folder(solve_program, tmp_path):
    config = tmp_path / "run.toml"
    config.write_text(QUICK + '[model]\nfile = "missing_model.toml"\n')
    for cli in CLIS:
        p = run(cli, solve_program, config, "-o", tmp_path / "run")
        assert p.returncode in (1, 2) and "Traceback" not in p.stderr, p.stderr
        assert not (tmp_path / "run").exists()
