"""Benchmark of robustness across virtual patients (not a test): the grid of benchmarks/grid.py.

Solves every configuration of the grid from the default guess with default settings, one
`crutchgait-solve` process per configuration, and prints per configuration its status, the solves it took
(direct, or the iterations of each continuation stage), Ipopt iterations in all (against the budget), solve
time, failed physics checks, the smallest objective term (every term must be non-negative) and the joint
that spends the longest within 1 degree of a range limit. Then the totals: how many are a success
(converged and physical) within the iteration budget.

Run:   python benchmarks/bench_grid.py [--only SUBSTRING ...] [--ci] [--jobs N] [--keep DIR] [--set K=V ...]
       (--ci: the rows that also run as tests; --jobs: solves at a time, default 1 — iterations do not
       depend on it, times do)
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import crutchgait
from grid import GRID, ITERATION_BUDGET, GridCase
from solve_runner import add_set_argument, parse_setting, run_config, solver_program, worst_joint


def solve_case(program: str, case: GridCase, out_root: Path, settings: dict) -> dict:
    config = out_root / "configs" / f"{case.name}.toml"
    config.write_text(case.toml())
    if settings:
        crutchgait.load_config(config).with_changes(settings).save(config)
    return run_config(program, config, out_root / case.name)


def solve_path(r: dict) -> str:
    """'direct', or the iterations of each stage of a continuation: '100+130+93'."""
    stages = r.get("stages", [])
    if len(stages) <= 1:
        return "direct"
    return "+".join(str(s["iterations"]) for s in stages)


def row_text(case: GridCase, r: dict) -> str:
    if "iterations" not in r:
        return f"{case.name:52s} {r['status']}"
    failed = [c["name"] for c in r.get("physics_checks", []) if not c["passed"]]
    smallest = min(r["objective_terms"].values(), default=0.0)
    verdict = "ok" if r["success"] and r["iterations"] <= ITERATION_BUDGET else "FAIL"
    return (
        f"{case.name:52s} {verdict:>4s} {r['solver_status'][:18]:>18s} {solve_path(r):>14s}"
        f" {r['iterations']:5d}"
        f" {r['solve_time_s']:7.1f} {smallest:10.3g} {worst_joint(r):>24s}  {','.join(failed) or '-'}"
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="*", help="run the rows whose name contains one of these")
    parser.add_argument("--ci", action="store_true", help="the rows that also run as tests")
    parser.add_argument("--jobs", type=int, default=1, help="solves at a time")
    parser.add_argument("--keep", help="write the result folders here and keep them")
    add_set_argument(parser)
    args = parser.parse_args()
    settings = dict(parse_setting(s) for s in args.set)
    cases = [
        c for c in GRID if (not args.only or any(s in c.name for s in args.only)) and (not args.ci or c.ci)
    ]
    program = solver_program()
    out_root = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="bench_grid_"))
    (out_root / "configs").mkdir(parents=True, exist_ok=True)
    print(f"robustness grid: {len(cases)} configurations ({program}; results in {out_root})")
    print(
        f"{'configuration':52s} {'':>4s} {'solver status':>18s} {'solves':>14s} {'iter':>5s} {'time s':>7s}"
        f" {'min term':>10s} {'longest at a limit':>24s}  failed checks"
    )
    with ThreadPoolExecutor(max_workers=max(args.jobs, 1)) as pool:
        futures = [pool.submit(solve_case, program, c, out_root, settings) for c in cases]
        results = []
        for case, future in zip(cases, futures, strict=True):
            results.append(future.result())
            print(row_text(case, results[-1]))
            sys.stdout.flush()
    solved = [r for r in results if "iterations" in r]
    good = sum(r["success"] and r["iterations"] <= ITERATION_BUDGET for r in solved)
    negative = sum(min(r["objective_terms"].values(), default=0.0) < 0 for r in solved)
    iterations = sorted(r["iterations"] for r in solved)
    print(
        f"\n{good} of {len(cases)} configurations a success within {ITERATION_BUDGET} iterations; "
        f"{negative} with a negative objective term; iterations "
        f"{iterations[0] if iterations else 0}-{iterations[-1] if iterations else 0}, "
        f"median {iterations[len(iterations) // 2] if iterations else 0}; "
        f"solve time {sum(r['solve_time_s'] for r in solved):.0f} s in all"
    )
    if not args.keep:
        shutil.rmtree(out_root, ignore_errors=True)
    return 0 if good == len(cases) else 1


if __name__ == "__main__":
    sys.exit(main())
