"""The C++ layers include each other without a cycle (scripts/check_layers.py), and the check finds one."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parents[2]
SCRIPT = ROOT / "scripts" / "check_layers.py"


def _check(root: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SCRIPT), str(root)], capture_output=True, text=True)


def test_the_layers_have_no_cycle():
    result = _check(ROOT)
    assert result.returncode == 0, result.stdout + result.stderr
    graph = dict(line.split(" -> ") for line in result.stdout.splitlines() if " -> " in line)
    assert not {"gait", "run"} & set(graph["io"].split(", "))  # io sits below gait and run
    assert "gait" in graph["run"] and "run" not in graph["gait"]


def _write(root: Path, relative: str, text: str) -> None:
    path = root / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def test_a_cycle_through_a_subfolder_is_reported(tmp_path):
    _write(tmp_path, "cpp/include/crutchgait/io/a.hpp", '#include "crutchgait/multibody/m.hpp"\n')
    _write(tmp_path, "cpp/src/io/a.cpp", '#include "crutchgait/gait/actuation/b.hpp"\n')
    _write(tmp_path, "cpp/src/gait/actuation/b.cpp", '#include "crutchgait/io/a.hpp"\n')
    _write(tmp_path, "cpp/include/crutchgait/multibody/m.hpp", "#pragma once\n")
    result = _check(tmp_path)
    assert result.returncode == 1
    assert "cycle: gait -> io -> gait" in result.stderr
    assert "io -> gait, multibody" in result.stdout
