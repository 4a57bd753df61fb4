"""The shipped example configurations: each passes `crutchgait check` (the one validator, in C++) and
`crutchgait-solve --check` (which also builds the gait problem), and examples/README.md lists each one with
the pattern, dimension, actuation, subject and injured side it really has."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import crutchgait
import pytest
from crutchgait import cli
from crutchgait.patterns import gait_patterns

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
CONFIGS = sorted(EXAMPLES.glob("*.toml"))
ROW = re.compile(r"^\| `(?P<file>[^`]+\.toml)` \|(?P<cells>.*)\|\s*$")


def _readme_table() -> dict[str, list[str]]:
    rows = {}
    for line in (EXAMPLES / "README.md").read_text().splitlines():
        match = ROW.match(line)
        if match:
            assert match["file"] not in rows, f"{match['file']} is listed twice in examples/README.md"
            rows[match["file"]] = [cell.strip() for cell in match["cells"].split("|")]
    return rows


def test_there_are_examples_for_every_pattern_and_actuation():
    configs = [crutchgait.load_config(path) for path in CONFIGS]
    combinations = {(c.gait.pattern, c.actuation.type) for c in configs}
    actuations = {"torque_tau", "torque_jerk", "mtg"}
    for pattern in ("swing-through", "three-point"):
        assert {(pattern, a) for a in actuations} <= combinations
    # Every registered pattern has its examples with ideal torques and with MTGs.
    for pattern in gait_patterns():
        assert {(pattern.name, "torque_tau"), (pattern.name, "mtg")} <= combinations


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_example_passes_crutchgait_check(path, capsys):
    assert cli.main(["check", str(path)]) == cli.EXIT_OK
    out = capsys.readouterr()
    assert out.out.startswith("OK: "), out.err


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_example_passes_the_cpp_check(path):
    solver = Path(os.environ.get("CRUTCHGAIT_SOLVE") or Path(sys.executable).parent / "crutchgait-solve")
    if not solver.is_file():
        solver = Path(shutil.which("crutchgait-solve") or "")
    if not solver.is_file():
        pytest.skip("crutchgait-solve is not installed")
    run = subprocess.run([str(solver), "--check", str(path)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith(f"OK: {path}")


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_example_is_listed_in_the_readme_as_it_is(path):
    table = _readme_table()
    assert path.name in table, f"examples/README.md does not list {path.name}"
    c = crutchgait.load_config(path)
    assert table[path.name] == [
        c.gait.pattern,
        c.model.dimension,
        c.actuation.type,
        f"{c.model.subject}, {c.gait.injured_side}",
    ]
    # What the README says of all of them.
    assert c.mesh.intervals == 30
    assert c.output.folder == f"results/{path.stem}"


def test_readme_lists_no_missing_file():
    assert sorted(_readme_table()) == sorted(p.name for p in CONFIGS)
