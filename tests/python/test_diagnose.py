"""`crutchgait diagnose` (and `crutchgait-solve --diagnose`): a configuration file at its initial guess and
a result folder of a coarse, few-iteration solve at its final iterate are diagnosed (exit 0, every section
printed, the figures consistent); both programs print the same report; a bad path is a one-line user error."""

from __future__ import annotations

import re
import subprocess
import sys

import crutchgait
import pytest

COARSE = "[mesh]\nintervals = 6\n[solver]\nmax_iterations = 3\n"
SECTIONS = ("point: ", "worst violations", "active set: ", "  rank ", "degrees of freedom: ", "active bounds")


def run(*args):
    return subprocess.run(
        [sys.executable, "-m", "crutchgait", "diagnose", *map(str, args)], capture_output=True, text=True
    )


@pytest.fixture(scope="module")
def config_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("diagnose_config") / "coarse.toml"
    path.write_text(COARSE)
    return path


@pytest.fixture(scope="module")
def result_folder(tmp_path_factory):
    out = tmp_path_factory.mktemp("diagnose_result") / "run"
    result = crutchgait.solve(COARSE, out, progress=False, plots=False, animation=False)
    assert result.status == "maximum iterations"
    return out


def figures(text: str) -> dict[str, int]:
    """The counts of the active-set section."""
    rows = re.search(r"active set: (\d+) rows .* of (\d+) variables", text)
    rank = re.search(r"  rank (\d+) .*dependent rows: (\d+)", text)
    freedom = re.search(r"degrees of freedom: (\d+) variables - rank (\d+) = (\d+)", text)
    assert rows and rank and freedom, text
    return {
        "active_rows": int(rows[1]),
        "variables": int(rows[2]),
        "rank": int(rank[1]),
        "dependent": int(rank[2]),
        "freedom": int(freedom[3]),
    }


def check_report(text: str):
    for section in SECTIONS:
        assert section in text, f"{section!r} missing from:\n{text}"
    f = figures(text)
    assert 0 < f["rank"] <= min(f["active_rows"], f["variables"])
    assert f["dependent"] == f["active_rows"] - f["rank"]
    assert f["freedom"] == f["variables"] - f["rank"]


def test_a_configuration_is_diagnosed_at_its_initial_guess(config_file):
    p = run(config_file)
    assert p.returncode == 0, p.stderr
    assert "the initial guess" in p.stdout
    check_report(p.stdout)


def test_a_result_folder_is_diagnosed_at_its_final_iterate(result_folder):
    p = run(result_folder)
    assert p.returncode == 0, p.stderr
    assert "the final iterate of the result folder" in p.stdout
    assert "recorded status: maximum iterations" in p.stdout
    check_report(p.stdout)
    assert re.search(r"objective (\S+) \(recorded \1\)", p.stdout), p.stdout
    # The rebuilt point is the recorded one, to the last bit (the tables keep every double).
    d = crutchgait._core.diagnose(str(result_folder))
    recorded = crutchgait.load_result(result_folder).metadata
    assert d["objective"] == recorded["objective"]
    assert d["max_violation"] == recorded["max_violation"]
    assert d["worst_violations"][0]["name"] == recorded["worst_violations"][0]["name"]
    assert run(result_folder / "result.json").stdout == p.stdout.replace(
        str(result_folder), str(result_folder / "result.json"), 1
    )


def test_derivatives_are_checked_on_request(result_folder):
    p = run(result_folder, "--derivatives")
    assert p.returncode == 0, p.stderr
    assert re.search(r"derivative check: \d+ entries, .* \(passed\)", p.stdout), p.stdout
    assert "derivative check" not in run(result_folder).stdout


def test_the_python_function_gives_the_figures_of_the_report(config_file):
    d = crutchgait._core.diagnose(str(config_file))
    assert d["rank"] + d["dependent_count"] == d["active_rows"]
    assert d["degrees_of_freedom"] == d["variables"] - d["rank"]
    assert d["text"].count("\n") > 5
    assert d["derivatives_passed"] is None


def test_both_programs_print_the_same_report(config_file, solve_program):
    cpp = subprocess.run(
        [str(solve_program), "--diagnose", str(config_file)], capture_output=True, text=True, timeout=600
    )
    assert cpp.returncode == 0, cpp.stderr
    assert cpp.stdout == run(config_file).stdout


def test_a_bad_path_is_a_one_line_user_error(tmp_path):
    missing = tmp_path / "missing"
    p = run(missing)
    assert p.returncode == 2
    assert len(p.stderr.strip().splitlines()) == 1 and str(missing) in p.stderr
    assert "Traceback" not in p.stderr
    p = run(tmp_path)  # a folder that is not a result folder
    assert p.returncode == 2 and "not a result folder: it has no config.toml" in p.stderr
