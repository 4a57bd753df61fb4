"""Inputs that are not what they claim, and what `check` must find without solving: both command lines
answer each with one line naming the file or key, exit code 2, no traceback and no hang."""

import os
import subprocess
import sys

import pytest
from cli_runs import QUICK, assert_one_line_error, assert_user_error

CHECKS = ("cpp", "python")


def check(cli, solve_program, config, cwd=None):
    cmd = [str(solve_program), "--check"] if cli == "cpp" else [sys.executable, "-m", "crutchgait", "check"]
    return subprocess.run([*cmd, str(config)], capture_output=True, text=True, cwd=cwd, timeout=60)


def solve(cli, solve_program, config, cwd=None):
    cmd = [str(solve_program)] if cli == "cpp" else [sys.executable, "-m", "crutchgait", "solve"]
    extra = [] if cli == "cpp" else ["--no-plots", "--no-animation"]
    return subprocess.run([*cmd, str(config), *extra], capture_output=True, text=True, cwd=cwd, timeout=60)


@pytest.fixture()
def fifo(tmp_path):
    path = tmp_path / "fifo.toml"
    os.mkfifo(path)
    return path


@pytest.mark.parametrize("cli", CHECKS)
@pytest.mark.parametrize("run", [check, solve], ids=["check", "solve"])
def test_a_config_that_is_no_regular_file_is_refused_before_reading(cli, run, solve_program, tmp_path, fifo):
    (tmp_path / "a_folder").mkdir()  # a folder is taken for a result folder, to re-run
    assert_user_error(run(cli, solve_program, tmp_path / "a_folder"), "a_folder", "holds no config.toml")
    (tmp_path / "a_folder" / "config.toml").mkdir()
    assert_user_error(run(cli, solve_program, tmp_path / "a_folder"), "config.toml", "is a folder")
    assert_user_error(run(cli, solve_program, fifo), "fifo.toml", "is a FIFO")
    assert_user_error(run(cli, solve_program, "/dev/zero"), "/dev/zero", "is a device")
    big = tmp_path / "big.toml"
    big.write_text("# " + "x" * (17 << 20) + "\n")
    assert_user_error(
        run(cli, solve_program, big), "big.toml", "bytes, expected a configuration file of at most"
    )


MOTION = "walk\nversion=1\ninDegrees={unit}\nendheader\ntime\thip_flexion_r\n0\t{first}\n1\t10\n"
MOTION_GUESS = '[guess]\ntype = "motion"\nfile = "walk.mot"\n'

REFERENCED = [
    ('[model]\nfile = "/dev/zero"\n', ["/dev/zero", "is a device"]),
    ('[model]\nfile = "missing_model.toml"\n', ["missing_model.toml", "no such file"]),
    ('[model]\nfile = "."\n', ["is a folder"]),
    ('[actuation]\ntype = "mtg"\nmtg_set = "no_such_set"\n', ["actuation.mtg_set", "no_such_set"]),
    ('[guess]\ntype = "motion"\nfile = "missing.mot"\n', ["missing.mot"]),
    ('[guess]\ntype = "solution"\nfile = "no_result_here"\n', ["no_result_here"]),
    ("[solver.ipopt]\nno_such_option = 1\n", ["solver.ipopt.no_such_option"]),
    ("[solver.ipopt]\nmu_strategy = 5\n", ["solver.ipopt.mu_strategy", "5"]),
    ('[solver.ipopt]\nmu_strategy = "sometimes"\n', ["solver.ipopt.mu_strategy", "sometimes"]),
    ('linear_solver = "ma57"\n', ["solver.linear_solver", "ma57"]),  # QUICK ends in [solver]
    ("[solver.ipopt]\nmax_iter = 5\n", ["solver.ipopt.max_iter", "solver.max_iterations"]),
    ("[solver.ipopt]\nmu_init = nan\n", ["solver.ipopt.mu_init", "a finite number"]),
    (MOTION_GUESS, ["walk.mot", "data row 1, column 'hip_flexion_r'", "nan"], {"first": "nan"}),
    (MOTION_GUESS, ["walk.mot", "column 'hip_flexion_r'", "inf", "a finite number"], {"first": "inf"}),
    (MOTION_GUESS, ["walk.mot", "1e+308", "an angle within 360 degrees"], {"first": "1e308"}),
    (MOTION_GUESS, ["walk.mot", "line 6", "'26.08abc'", "a number"], {"first": "26.08abc"}),
    (MOTION_GUESS, ["walk.mot", "inDegrees=no", "2 pi radians"], {"first": "30", "unit": "no"}),
    (MOTION_GUESS, ["walk.mot", "inDegrees=maybe", "inDegrees=yes or inDegrees=no"], {"unit": "maybe"}),
]


@pytest.mark.parametrize("cli", CHECKS)
@pytest.mark.parametrize("case", REFERENCED, ids=[f"case{k}" for k in range(len(REFERENCED))])
def test_check_reads_every_referenced_file_and_option(cli, case, solve_program, tmp_path):
    text, fragments, *motion = case
    if motion:
        (tmp_path / "walk.mot").write_text(MOTION.format(**{"unit": "yes", "first": "5", **motion[0]}))
    config = tmp_path / "run.toml"
    config.write_text(QUICK + text)
    assert_user_error(check(cli, solve_program, config, cwd=tmp_path), *fragments)


def test_a_json_that_is_no_result_is_refused_by_the_python_command_line(tmp_path):
    other = tmp_path / "other.json"
    other.write_text('{"some": "data"}')
    (tmp_path / "config.toml").write_text(QUICK)  # a configuration next to it is not taken instead
    for command in ("check", "solve"):
        p = subprocess.run(
            [sys.executable, "-m", "crutchgait", command, str(other)],
            capture_output=True,
            text=True,
            timeout=60,
        )
        assert_user_error(p, "other.json", "expected a configuration (.toml), a result folder or its")


def test_a_file_name_with_an_equals_sign_is_a_file_not_toml_text(tmp_path):
    config = tmp_path / "speed=0.7.toml"
    config.write_text(QUICK)
    p = subprocess.run(
        [sys.executable, "-m", "crutchgait", "check", str(config)], capture_output=True, text=True, timeout=60
    )
    assert p.returncode == 0 and p.stdout.startswith("OK: "), p.stderr


@pytest.mark.parametrize("cli", CHECKS)
def test_a_motion_guess_that_is_not_finite_stops_the_solve_with_a_user_error(cli, solve_program, tmp_path):
    (tmp_path / "walk.mot").write_text(MOTION.format(unit="yes", first="nan"))
    config = tmp_path / "run.toml"
    config.write_text(QUICK + MOTION_GUESS)
    p = solve(cli, solve_program, config, cwd=tmp_path)
    assert_one_line_error(p, "walk.mot", "a finite number")
    assert not (tmp_path / "results" / "crutchgait").exists()  # the folder claimed for it is gone again
