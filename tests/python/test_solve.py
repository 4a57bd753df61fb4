"""Solving from Python and from the CLI: the result folder is always written, with its status; a past run
re-runs from its folder; Ctrl-C stops cleanly."""

import json
import signal
import subprocess
import sys
import time

import crutchgait

SHORT = "[mesh]\nintervals = 6\n[solver]\nmax_iterations = 3\n"


def test_solve_writes_a_complete_result_even_when_stopped_early(tmp_path):
    result = crutchgait.solve(SHORT, tmp_path / "run", progress=False, animation=False)
    assert not result.success
    assert result.status == "maximum iterations"
    assert result.metadata["iterations"] == 3
    assert result.mesh_error is None  # estimated for converged solutions only
    assert (tmp_path / "run" / "plots" / "grf.png").stat().st_size > 0
    assert set(result.grf) == {"foot_r", "foot_l", "crutch_r", "crutch_l"}
    assert (
        result.time[-1]
        == result.metadata["config"]["gait"]["stride"] / result.metadata["config"]["gait"]["speed"]
    )


def test_a_solve_writes_its_animation_and_frame_strip(tmp_path):
    result = crutchgait.solve(SHORT, tmp_path / "run", progress=False, plots=False)
    for name in ("animation.gif", "animation.mp4", "frames.png"):
        assert (result.path / name).stat().st_size > 0, name


def test_a_result_folder_is_never_overwritten_silently(tmp_path):
    first = crutchgait.solve(SHORT, tmp_path / "run", progress=False, plots=False, animation=False)
    second = crutchgait.solve(SHORT, tmp_path / "run", progress=False, plots=False, animation=False)
    assert first.path != second.path
    assert second.path.name == "run-2"


def test_cli_solve_exit_code_and_rerun_from_result_json(tmp_path):
    config = tmp_path / "run.toml"
    config.write_text(SHORT)
    cmd = [
        sys.executable,
        "-m",
        "crutchgait",
        "solve",
        str(config),
        "-o",
        str(tmp_path / "a"),
        "--no-animation",
    ]
    first = subprocess.run(cmd, capture_output=True, text=True)
    assert first.returncode == 3, first.stderr  # the solver did not converge (iteration limit)
    assert "status: maximum iterations" in first.stdout
    again = subprocess.run(
        [
            sys.executable,
            "-m",
            "crutchgait",
            "solve",
            str(tmp_path / "a" / "result.json"),
            "-o",
            str(tmp_path / "b"),
            "--no-plots",
            "--no-animation",
        ],
        capture_output=True,
        text=True,
    )
    assert again.returncode == 3, again.stderr
    a = json.loads((tmp_path / "a" / "result.json").read_text())
    b = json.loads((tmp_path / "b" / "result.json").read_text())
    assert a["config"] == b["config"]
    assert a["objective"] == b["objective"]  # deterministic: the same input gives the same output


def test_cli_solve_user_error_is_one_line_and_exit_2(tmp_path):
    config = tmp_path / "bad.toml"
    config.write_text("[gait]\nstrid = 1.0\n")
    run = subprocess.run(
        [sys.executable, "-m", "crutchgait", "solve", str(config)], capture_output=True, text=True
    )
    assert run.returncode == 2
    assert "gait.strid: unknown key (did you mean 'gait.stride'?)" in run.stderr
    assert "Traceback" not in run.stderr


def test_ctrl_c_stops_the_solve_cleanly_and_still_writes_the_result(tmp_path):
    config = tmp_path / "long.toml"
    config.write_text("[mesh]\nintervals = 20\n[solver]\nmax_iterations = 3000\n")
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "crutchgait",
            "solve",
            str(config),
            "-o",
            str(tmp_path / "c"),
            "--no-plots",
            "--no-animation",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.time() + 120
    out = ""
    while time.time() < deadline:  # wait for the first progress line: the solver is running
        line = proc.stdout.readline()
        out += line
        if line.strip().startswith("0 ") or line.strip().startswith("10 "):
            break
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 3, stderr
    meta = json.loads((tmp_path / "c" / "result.json").read_text())
    assert meta["status"] == "interrupted"
    assert not meta["success"]
