"""The command line: exit codes 0 / 2 and messages without tracebacks."""

import subprocess
import sys

import crutchgait
import crutchgait_test_support as fixtures
import pytest
from PIL import Image


def run(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "crutchgait", *map(str, args)], capture_output=True, text=True, cwd=cwd
    )


@pytest.fixture(scope="module")
def result_dir(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cli_result")
    fixtures.write_synthetic_result(str(folder), nodes=11)
    return folder


def test_info():
    p = run("info")
    assert p.returncode == 0, p.stderr
    assert "linear solvers: mumps" in p.stdout
    assert "female_160cm_60kg" in p.stdout
    assert "MTG sets:" in p.stdout and "anderson2007" in p.stdout


def test_info_lists_the_muscle_groups_of_a_configuration(tmp_path):
    config = tmp_path / "mtg.toml"
    config.write_text('[actuation]\ntype = "mtg"\n')
    p = run("info", config)
    assert p.returncode == 0, p.stderr
    rows = dict(line.split() for line in p.stdout.splitlines() if line.startswith("  "))
    assert rows["knee_extension_r"] == '"knee_angle_r:extension"'
    assert rows["back_flexion"] == '"lumbar_extension:flexion"'


def test_check_ok_and_errors(tmp_path):
    good = tmp_path / "good.toml"
    good.write_text('[gait]\npattern = "three-point"\n')
    p = run("check", good)
    assert p.returncode == 0 and p.stdout.startswith("OK: ") and "three-point" in p.stdout
    bad = tmp_path / "bad.toml"
    bad.write_text("[gait]\nstride = -1.0\n")
    p = run("check", bad)
    assert p.returncode == 2
    assert "gait.stride" in p.stderr and "Traceback" not in p.stderr
    p = run("check", tmp_path / "missing.toml")
    assert p.returncode == 2 and "missing.toml" in p.stderr and "Traceback" not in p.stderr


def test_bad_arguments_exit_2():
    assert run("nonsense").returncode == 2
    assert run("plot").returncode == 2


def test_plot_animate_compare(result_dir, tmp_path):
    p = run("plot", result_dir, "-o", tmp_path / "plots", "--format", "png")
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "plots" / "grf.png").stat().st_size > 0
    assert (tmp_path / "plots" / "report.pdf").read_bytes().startswith(b"%PDF")
    p = run("animate", result_dir, "-o", tmp_path / "anim", "--frames", "4", "--no-mp4")
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "anim" / "animation.gif").is_file() and (tmp_path / "anim" / "frames.png").is_file()
    p = run("animate", result_dir, "-o", tmp_path / "slow", "--speed", "0.5", "--fps", "10", "--no-mp4")
    assert p.returncode == 0, p.stderr
    with Image.open(tmp_path / "slow" / "animation.gif") as gif:
        assert gif.n_frames == round(crutchgait.load_result(result_dir).duration * 10 / 0.5)
    p = run("animate", result_dir, "--fps", "0")
    assert p.returncode == 2 and "--fps: 0: expected a positive number" in p.stderr
    p = run("compare", result_dir, result_dir, "-o", tmp_path / "cmp", "--labels", "a", "b")
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "cmp" / "compare_grf.pdf").is_file()
    table = (tmp_path / "cmp" / "compare.csv").read_text().splitlines()
    assert table[0] == "metric,unit,a,b,b - a"
    assert all(line.endswith(",0.0") for line in table[1:] if line.startswith("peaks."))  # the same result
    assert "peaks.foot_r.vertical_bw" in p.stdout and "b - a" in p.stdout


def test_missing_result_folder_is_a_user_error(tmp_path):
    for command in ("plot", "animate"):
        p = run(command, tmp_path / "nothing")
        assert p.returncode == 2 and "no such result folder" in p.stderr and "Traceback" not in p.stderr
    p = run("compare", tmp_path, "-o", tmp_path / "out")
    assert p.returncode == 2 and "no result.json" in p.stderr
    p = run("compare", tmp_path, tmp_path, "--labels", "one")
    assert p.returncode == 2 and "--labels" in p.stderr


def test_the_solve_summary_prints_nan_for_numbers_written_as_null(result_dir, tmp_path, capsys):
    import json
    import shutil

    from crutchgait import load_result
    from crutchgait.cli import _print_summary

    folder = tmp_path / "nan_result"
    shutil.copytree(result_dir, folder)
    meta = json.loads((folder / "result.json").read_text())
    meta["objective"] = None  # a NaN objective, as the writer records it
    meta["objective_terms"] = {name: None for name in meta["objective_terms"]}
    (folder / "result.json").write_text(json.dumps(meta))
    _print_summary(load_result(folder))
    assert "objective nan = " in capsys.readouterr().out


@pytest.mark.parametrize(
    "args,fragment",
    [
        (["animate", "{result}", "--fps", "0", "--no-mp4"], "argument --fps: 0: expected a positive"),
        (["animate", "{result}", "--frames", "-3", "--no-mp4"], "argument --frames: -3: expected a positive"),
        (["plot", "{result}", "-o", "{file}"], "expected a folder (it is a file)"),
        (["animate", "{result}", "-o", "{file}"], "expected a folder (it is a file)"),
        (["compare", "{result}", "-o", "{file}"], "expected a folder (it is a file)"),
        (["demo", "-o", "{file}"], "expected a folder (it is a file)"),
        (["plot", "{truncated}"], "coordinates.mot"),
        (["nonsense"], "invalid choice: 'nonsense'"),
        (["solve"], "the following arguments are required: config"),
    ],
)
def test_misuse_is_one_line_and_exit_2(args, fragment, result_dir, tmp_path):
    import shutil

    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    truncated = tmp_path / "truncated"
    shutil.copytree(result_dir, truncated)
    table = (truncated / "coordinates.mot").read_text()
    (truncated / "coordinates.mot").write_text(table[: len(table) // 2])
    values = {"result": result_dir, "file": a_file, "truncated": truncated}
    p = run(*[a.format(**values) for a in args], cwd=tmp_path)
    assert p.returncode == 2, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and "Traceback" not in p.stderr, p.stderr
    assert fragment in p.stderr
    assert a_file.read_text() == "x"


def test_a_failure_that_is_no_user_error_is_one_line_and_exit_3(tmp_path, monkeypatch, capsys):
    """An engine error that is not the user's mistake (a std::exception other than UserError reaches Python
    as RuntimeError or ValueError) is reported as a failure, never as a traceback."""
    import importlib

    from crutchgait.cli import main

    def broken(*_args, **_kwargs):
        raise RuntimeError("the engine broke")

    monkeypatch.setattr(importlib.import_module("crutchgait.solve"), "check", broken)
    config = tmp_path / "run.toml"
    config.write_text("")
    assert main(["check", str(config)]) == 3
    err = capsys.readouterr().err
    assert err == "crutchgait check: failed: RuntimeError: the engine broke\n"
