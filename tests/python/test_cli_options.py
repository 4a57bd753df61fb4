"""Both command lines' options: --version, --set, --quiet/--verbose, a path that is always a path, the
progress phases and the one summary format (run::runSummary) both print."""

import subprocess
import sys

import pytest
from crutchgait import _core

TINY = "[mesh]\nintervals = 6\n[solver]\nmax_iterations = 3\n[output]\nplots = false\nanimation = false\n"


def python_cli(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "crutchgait", *map(str, args)], capture_output=True, text=True, cwd=cwd
    )


def cpp_cli(program, *args, cwd=None):
    return subprocess.run([str(program), *map(str, args)], capture_output=True, text=True, cwd=cwd)


@pytest.fixture(params=["python", "c++"])
def cli(request, solve_program):
    """One of the two CLIs, called with crutchgait's subcommands ("check", "solve")."""
    if request.param == "python":
        return python_cli

    def run(command, *args, cwd=None):
        return cpp_cli(solve_program, *(["--check"] if command == "check" else []), *args, cwd=cwd)

    return run


def test_version_of_both_programs(solve_program):
    p = python_cli("--version")
    assert p.returncode == 0 and p.stdout.strip() == f"crutchgait {_core.__version__}"
    p = cpp_cli(solve_program, "--version")
    assert p.returncode == 0 and p.stdout.strip() == f"crutchgait-solve {_core.__version__}"


def test_info_names_the_ipopt_version_and_the_linear_solvers():
    p = python_cli("info")
    assert p.returncode == 0, p.stderr
    assert f"ipopt {_core.ipopt_version()}, linear solvers: mumps" in p.stdout
    assert _core.ipopt_version().startswith("3.")


def test_set_overrides_a_key_and_is_checked_like_the_file(cli, tmp_path):
    config = tmp_path / "run.toml"
    config.write_text('[gait]\npattern = "three-point"\n')
    p = cli("check", config, "--set", 'gait.pattern="swing-through"', "--set", "gait.speed=0.9")
    assert p.returncode == 0, p.stderr
    assert "swing-through" in p.stdout and "three-point" not in p.stdout
    mtg = tmp_path / "mtg.toml"
    mtg.write_text('[actuation]\ntype = "mtg"\n')
    p = cli("check", mtg, "--set", "actuation.weakness.knee_extension_r=0.5")  # valid with the file's keys
    assert p.returncode == 0, p.stderr
    p = cli("check", mtg, "--set", "actuation.weakness.knee_extension_r=-0.5")
    assert p.returncode == 2 and p.stderr.count("--set") == 1 and "knee_extension_r" in p.stderr, p.stderr
    for assignment, fragments in [
        ("solver.max_iteratons=5", ["--set", "solver.max_iteratons"]),
        ("gait.speed=-1", ["--set", "gait.speed", "-1"]),
        ("gait.pattern=three-point", ["--set", "gait.pattern", "'three-point'", "in quotes"]),
        ("gait.speed", ["--set", "'gait.speed'", "key=value"]),
    ]:
        p = cli("check", config, "--set", assignment)
        assert p.returncode == 2, (assignment, p.stdout)
        assert len(p.stderr.strip().splitlines()) == 1 and "Traceback" not in p.stderr, p.stderr
        for fragment in fragments:
            assert fragment in p.stderr, (assignment, p.stderr)


def test_a_config_argument_is_always_a_path(cli, tmp_path):
    named = tmp_path / "speed=1.2"  # no .toml suffix and an "=": still a file
    named.write_text("[gait]\nspeed = 1.2\n")
    p = cli("check", named)
    assert p.returncode == 0 and p.stdout.startswith("OK: "), p.stderr
    p = cli("check", "gait.speed=1.2", cwd=tmp_path)  # no such file: not taken for TOML text
    assert p.returncode == 2 and "gait.speed=1.2" in p.stderr
    assert "Traceback" not in p.stderr


def test_quiet_prints_the_summary_only_the_same_in_both_programs(cli, tmp_path):
    config = tmp_path / "tiny.toml"
    config.write_text(TINY)
    p = cli("solve", config, "-o", tmp_path / "run", "--quiet", cwd=tmp_path)
    assert p.returncode == 3, p.stderr  # 3 iterations: no convergence
    assert p.stdout == _core.run_summary(str(tmp_path / "run")), p.stdout
    assert "status: maximum iterations after 3 iterations" in p.stdout
    loads = next(line for line in p.stdout.splitlines() if line.startswith("peak joint loads"))
    assert all(f" {joint}_r " in loads for joint in ("crutch_grip", "wrist", "elbow", "shoulder")), loads
    assert " back " in loads and "knee" not in loads, loads
    assert p.stdout.endswith(f"result: {tmp_path / 'run'}\n")


def test_progress_names_the_phases_and_the_problem_size_verbose_every_iteration(cli, tmp_path):
    config = tmp_path / "tiny.toml"
    config.write_text(TINY)
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "earlier.txt").write_text("an earlier run's file")
    p = cli("solve", config, "-o", tmp_path / "run", "--verbose", cwd=tmp_path)
    assert p.returncode == 3, p.stderr
    out = p.stdout
    assert f"result folder: {tmp_path / 'run-2'}" in out  # the folder in use: says where it writes instead
    phases = ["== building the problem", "== taping the derivatives", "== solving", "== writing the result"]
    positions = [out.index(phase) for phase in phases]
    assert positions == sorted(positions)
    size = next(line for line in out.splitlines() if line.startswith("problem: "))
    assert all(part in size for part in (" variables, ", " constraints, ", " Jacobian and ", " Hessian "))
    assert "infeasibility = largest constraint violation" in out and "optimality = dual infeasibility" in out
    header = next(line for line in out.splitlines() if line.startswith("iter "))
    assert "infeasibility" in header and "optimality" in header and header.endswith("elapsed")
    rows = [line for line in out.splitlines() if line[:4].strip().isdigit() and line.rstrip().endswith("s")]
    assert [int(r[:4]) for r in rows] == [0, 1, 2, 3]  # every iteration with --verbose
    assert out.endswith(_core.run_summary(str(tmp_path / "run-2")))


def test_quiet_and_verbose_exclude_each_other(cli, tmp_path):
    config = tmp_path / "tiny.toml"
    config.write_text(TINY)
    p = cli("solve", config, "--quiet", "--verbose", cwd=tmp_path)
    assert p.returncode == 2 and "Traceback" not in p.stderr
    assert not (tmp_path / "results").exists()
