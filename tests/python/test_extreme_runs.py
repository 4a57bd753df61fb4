"""Guards for valid but extreme runs, in both command lines: solver.max_wall_time ends a real solve with its
own status and a complete result folder (exit code 3); a run estimated to need more than 2 GB of memory is
warned about before it starts, also by check, which solves nothing."""

import subprocess
import sys
import time

import pytest
from cli_runs import CLIS, ITERATING, QUICK, assert_complete, run

LIMIT_S = 3.0


@pytest.mark.parametrize("cli", CLIS)
def test_the_wall_time_limit_ends_a_real_solve_with_its_status_and_a_complete_folder(
    cli, solve_program, tmp_path
):
    config = tmp_path / "run.toml"
    config.write_text(ITERATING.replace("[solver]\n", f"[solver]\nmax_wall_time = {LIMIT_S}\n"))
    start = time.monotonic()
    p = run(cli, solve_program, config, "-o", tmp_path / "run", cwd=tmp_path)
    elapsed = time.monotonic() - start
    assert p.returncode == 3, (p.stdout[-2000:], p.stderr)
    assert "Traceback" not in p.stderr and p.stderr.strip() == "", p.stderr
    meta = assert_complete(tmp_path / "run")
    assert meta["status"] == "wall-time limit reached" and not meta["success"]
    assert meta["solver"]["stop_reason"] == "wall-time limit"
    assert meta["iterations"] < 3000  # on a loaded machine the build may take the whole limit
    assert meta["config"]["solver"]["max_wall_time"] == LIMIT_S
    assert "status: wall-time limit reached" in p.stdout
    assert elapsed < LIMIT_S + 60  # the limit, the build before it and the writing after it


@pytest.mark.parametrize("cli", CLIS)
def test_a_tiny_wall_time_stops_at_the_first_iteration(cli, solve_program, tmp_path):
    config = tmp_path / "run.toml"
    config.write_text(QUICK.replace("max_iterations = 2", "max_iterations = 50\nmax_wall_time = 1e-9"))
    p = run(cli, solve_program, config, "-o", tmp_path / "run", cwd=tmp_path)
    assert p.returncode == 3, p.stderr
    meta = assert_complete(tmp_path / "run")
    assert meta["status"] == "wall-time limit reached" and meta["iterations"] == 0


HUGE = "[mesh]\nintervals = 2000\ndegree = 10\n"


@pytest.mark.parametrize("cli", CLIS)
def test_check_warns_of_a_run_that_needs_gigabytes_without_solving_it(cli, solve_program, tmp_path):
    config = tmp_path / "huge.toml"
    config.write_text(HUGE)
    program = (
        [str(solve_program), "--check"] if cli == "cpp" else [sys.executable, "-m", "crutchgait", "check"]
    )
    p = subprocess.run([*program, str(config)], capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    warning, ok = p.stdout.strip().splitlines()
    assert warning.startswith("warning: this run is estimated to need ") and " GB of memory" in warning
    assert float(warning.split("need ")[1].split(" GB")[0]) > 2
    assert "mesh.intervals = 2000 x mesh.degree = 10" in warning
    assert ok.startswith("OK: ")


def test_a_run_of_ordinary_size_gets_no_memory_warning(solve_program, tmp_path):
    config = tmp_path / "run.toml"
    config.write_text(QUICK)
    p = subprocess.run(
        [str(solve_program), "--check", str(config)], capture_output=True, text=True, timeout=120
    )
    assert p.returncode == 0 and p.stdout.startswith("OK: "), (p.stdout, p.stderr)
