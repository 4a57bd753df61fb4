"""Running both command lines (the C++ crutchgait-solve and the Python crutchgait solve) as a user does, and
checking what they leave: one-line errors, complete result folders."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

# A run that is quick to build and solve; ITERATING solves long enough to be stopped while it iterates.
QUICK = "[mesh]\nintervals = 10\n[solver]\nmax_iterations = 2\n"
ITERATING = '[mesh]\nintervals = 10\n[solver]\nmax_iterations = 3000\ncontinuation = "off"\n'
CLIS = ("cpp", "python")


def command(cli: str, solve_program: Path, *args, plots: bool = False) -> list[str]:
    """The solve command of `cli` ("cpp" or "python"); the Python one without plots and animation unless
    `plots`."""
    if cli == "cpp":
        return [str(solve_program), *map(str, args)]
    extra = [] if plots else ["--no-plots", "--no-animation"]
    return [sys.executable, "-m", "crutchgait", "solve", *map(str, args), *extra]


def run(cli: str, solve_program: Path, *args, cwd=None, plots: bool = False) -> subprocess.CompletedProcess:
    return subprocess.run(
        command(cli, solve_program, *args, plots=plots), capture_output=True, text=True, cwd=cwd, timeout=300
    )


def assert_one_line_error(p: subprocess.CompletedProcess, *fragments: str) -> None:
    """Exit code 2, one line on stderr containing every fragment, no traceback, no solver iteration."""
    assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    assert "Traceback" not in p.stderr
    for fragment in fragments:
        assert fragment in lines[0], (fragment, lines[0])
    assert "iter" not in p.stdout, p.stdout


def assert_user_error(p: subprocess.CompletedProcess, *fragments: str) -> None:
    """assert_one_line_error, found before any work: not even a result folder was claimed."""
    assert_one_line_error(p, *fragments)
    assert "result folder:" not in p.stdout, p.stdout


def assert_complete(folder: Path) -> dict:
    """result.json is there and lists every file of the folder (nothing half-written, nothing foreign); its
    content."""
    meta = json.loads((folder / "result.json").read_text())
    on_disk = {p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()}
    listed = set(meta["files"])
    extra = {p for p in on_disk - listed if not p.startswith("plots/")}
    extra -= {"animation.gif", "animation.mp4", "frames.png"}
    assert not extra, extra
    assert listed <= on_disk, listed - on_disk
    return meta
