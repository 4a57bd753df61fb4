"""The CI rows of the robustness grid (benchmarks/grid.py): virtual patients and gaits away from the example
matrix, from the default guess with default settings. Each must be a success — Ipopt converged and every
physics check passed — within the iteration budget, with every objective term non-negative.

The solves run two at a time, each in its own `crutchgait-solve` process (one process solves one problem at
a time); `python benchmarks/bench_grid.py` runs the whole grid and prints it.
"""

from __future__ import annotations

import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import crutchgait
import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
from grid import ITERATION_BUDGET, ci_cases  # noqa: E402

CASES = ci_cases()


@pytest.fixture(scope="module")
def results(tmp_path_factory, solve_program):
    root = tmp_path_factory.mktemp("grid")

    def solve(case):
        config = root / f"{case.name}.toml"
        config.write_text(case.toml())
        folder = root / case.name
        subprocess.run(
            [str(solve_program), str(config), "-o", str(folder)], capture_output=True, text=True, check=False
        )
        return crutchgait.load_result(folder)

    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(zip((c.name for c in CASES), pool.map(solve, CASES), strict=True))


def test_the_ci_rows_cover_every_pattern_and_actuation():
    assert len(CASES) >= 10
    assert {c.pattern for c in CASES} == {"swing-through", "three-point", "four-point", "two-point"}
    assert {c.actuation for c in CASES} >= {"torque_tau", "mtg"}


@pytest.mark.parametrize("name", [c.name for c in CASES])
def test_grid_row_is_a_physical_success_within_budget(results, name):
    r = results[name]
    failed = [c["name"] for c in r.physics_checks.values() if not c["passed"]]
    assert r.success, f"{name}: {r.status}; failed checks {failed}"
    assert r.metadata["iterations"] <= ITERATION_BUDGET
    # Every solve of the run is recorded; the budget counts them all (a continuation's stages included).
    assert r.stages[0]["name"] == "direct"
    assert sum(s["iterations"] for s in r.stages) == r.iterations
    terms = r.metadata["objective_terms"]
    assert all(v >= 0.0 for v in terms.values()), terms
    # Every converged run carries its mesh error estimate, one finite entry per mesh interval.
    intervals = r.mesh_error["intervals"]
    assert len(intervals) == r.metadata["config"]["mesh"]["intervals"]
    assert all(np.isfinite(e["relative_error"]) and not e["failure"] for e in intervals), name
    assert r.mesh_error["max_relative_error"] == max(e["relative_error"] for e in intervals)
