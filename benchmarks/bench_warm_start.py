"""Benchmark of warm starts from a result folder (guess.type = "solution"; not a test).

Per configuration (examples/<name>.toml): a cold solve from the parametric guess, then solves from its
result folder
- of the same configuration ("same"), and
- of a neighbour on the same mesh, the speed changed by --speed-change ("speed"),
each twice: with the folder's NLP iterate (nlp_iterate.csv: every value and multiplier) and without it
(the file removed: the states and controls of the tables, interpolated, and Ipopt's default start, as
before the iterate was written). The neighbour is also solved cold, from the parametric guess. Prints
iterations, status, objective and wall time of every solve. One `crutchgait-solve` process per solve
(single-threaded linear algebra), so the iteration counts repeat exactly.

Run:   python benchmarks/bench_warm_start.py [--only NAME ...] [--speed-change 0.05] [--keep DIR]
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from solve_runner import solver_program

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
CASES = ["swing_through_2d", "three_point_2d", "four_point_2d", "two_point_2d"]


def set_key(config: str, table: str, key: str, value: str) -> str:
    """`config` (a result folder's config.toml: every key, one per line) with `[table] key = value`."""
    pattern = re.compile(rf"(^\[{re.escape(table)}\]\n(?:(?!\[).*\n)*?){re.escape(key)} = .*\n", re.M)
    changed, count = pattern.subn(lambda m: f"{m.group(1)}{key} = {value}\n", config)
    if count != 1:
        sys.exit(f"bench_warm_start: no key '{key}' in the table [{table}] of the configuration")
    return changed


def solve(program: str, config: str, folder: Path) -> dict:
    """Writes `config` next to `folder`, solves it into `folder`; returns result.json plus wall time."""
    config_file = folder.with_suffix(".toml")
    config_file.write_text(config)
    start = time.perf_counter()
    with open(folder.with_suffix(".log"), "w") as log:
        subprocess.run(
            [program, str(config_file), "-o", str(folder), "--overwrite"],
            stdout=log,
            stderr=subprocess.STDOUT,
        )
    wall = time.perf_counter() - start
    result_file = folder / "result.json"
    if not result_file.is_file():
        return {"status": f"no result (see {folder.with_suffix('.log')})", "iterations": -1, "wall": wall}
    result = json.loads(result_file.read_text())
    result["wall"] = wall
    return result


def from_folder(config: str, folder: Path) -> str:
    return set_key(set_key(config, "guess", "type", "'solution'"), "guess", "file", f"'{folder}'")


def row(case: str, start: str, r: dict) -> str:
    objective = r.get("objective")
    objective_text = f"{objective:.6g}" if isinstance(objective, float) else "-"
    return f"| {case} | {start} | {r['iterations']} | {r['status']} | {objective_text} | {r['wall']:.1f} |"


def run_case(program: str, case: str, out: Path, speed_change: float) -> list[str]:
    cold = solve(program, (EXAMPLES / f"{case}.toml").read_text(), out / case)
    rows = [row(case, "parametric (cold)", cold)]
    folder = out / case
    config = (folder / "config.toml").read_text()
    without = out / f"{case}_without_iterate"
    shutil.copytree(folder, without, dirs_exist_ok=True)
    (without / "nlp_iterate.csv").unlink()
    speed = float(re.search(r"^speed = (.*)$", config, re.M).group(1)) * (1.0 + speed_change)
    neighbour = set_key(config, "gait", "speed", repr(speed))
    label = f"speed {speed_change:+.0%}"
    for start, text, name in [
        ("same, with iterate", from_folder(config, folder), "same_with"),
        ("same, without iterate", from_folder(config, without), "same_without"),
        (f"{label}, parametric (cold)", neighbour, "speed_cold"),
        (f"{label}, with iterate", from_folder(neighbour, folder), "speed_with"),
        (f"{label}, without iterate", from_folder(neighbour, without), "speed_without"),
    ]:
        rows.append(row(case, start, solve(program, text, out / f"{case}_{name}")))
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="+", choices=CASES, help="these configurations only")
    parser.add_argument("--speed-change", type=float, default=0.05, help="relative speed change (0.05)")
    parser.add_argument("--keep", type=Path, help="leave the result folders in this folder")
    args = parser.parse_args()
    program = solver_program()
    out = args.keep or Path(tempfile.mkdtemp(prefix="bench_warm_start_"))
    out.mkdir(parents=True, exist_ok=True)
    print("| configuration | start | iterations | status | objective | wall [s] |")
    print("|---|---|---|---|---|---|")
    try:
        for case in args.only or CASES:
            for line in run_case(program, case, out, args.speed_change):
                print(line, flush=True)
    finally:
        if not args.keep:
            shutil.rmtree(out, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
