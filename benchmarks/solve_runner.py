"""Runs one configuration with the C++ program `crutchgait-solve` in its own process (single-threaded
linear algebra) and returns its result.json with wall time and peak memory: what the benchmarks share."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
import tomllib
from pathlib import Path


def solver_program() -> str:
    explicit = os.environ.get("CRUTCHGAIT_SOLVE")
    if explicit:
        return explicit
    found = shutil.which("crutchgait-solve") or shutil.which(
        "crutchgait-solve", path=str(Path(sys.executable).parent)
    )
    if not found:
        sys.exit("crutchgait-solve not found (install the package, or set CRUTCHGAIT_SOLVE)")
    return found


def run_config(program: str, config: Path, folder: Path) -> dict:
    """Solves `config` into `folder` (log next to it); result.json plus `wall` [s], `rss_mb`, `folder`."""
    log = folder.parent / f"{folder.name}.log"
    start = time.perf_counter()
    with open(log, "w") as stream:
        process = subprocess.Popen(
            [program, str(config), "-o", str(folder), "--overwrite"], stdout=stream, stderr=subprocess.STDOUT
        )
        _, exit_status, usage = os.wait4(process.pid, 0)
    wall = time.perf_counter() - start
    result_file = folder / "result.json"
    if not result_file.is_file():
        code = os.waitstatus_to_exitcode(exit_status)
        return {"status": f"no result (exit {code}, see {log})", "wall": wall}
    result = json.loads(result_file.read_text())
    result["wall"] = wall
    result["rss_mb"] = usage.ru_maxrss / 1024.0  # kB on Linux
    result["folder"] = folder
    result["exit_code"] = os.waitstatus_to_exitcode(exit_status)
    return result


def worst_joint(result: dict) -> str:
    """The coordinate longest within 1 degree of a range limit, with its share of the cycle."""
    limits = result.get("joint_limits", {})
    if not limits:
        return "-"
    name, row = max(limits.items(), key=lambda item: item[1]["at_limit_percent"])
    return f"{name} {row['at_limit_percent']:.0f}%"


def parse_setting(text: str) -> tuple[str, object]:
    """'actuation.passive_torques=false' -> ('actuation.passive_torques', False) (the value read as TOML)."""
    key, sep, value = text.partition("=")
    if not sep or "." not in key:
        sys.exit(f"--set {text!r}: expected SECTION.KEY=VALUE")
    return key.strip(), tomllib.loads(f"v = {value.strip()}")["v"]


def add_set_argument(parser) -> None:
    """--set KEY=VALUE (repeatable): a key changed in every configuration a benchmark solves."""
    parser.add_argument(
        "--set", action="append", default=[], metavar="KEY=VALUE", help="change a key of every configuration"
    )
