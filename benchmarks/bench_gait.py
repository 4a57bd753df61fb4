"""Benchmark of the crutch-gait convergence matrix (not a test).

Solves every configuration of the convergence matrix (examples/*.toml) from its default initial guess
with the C++ program `crutchgait-solve` (one process per case, single-threaded linear algebra), and prints
per configuration:
status, iterations, wall time against its target, the share of NLP evaluations (functions + derivatives)
in the solve, peak memory (RSS) against its limit, the objective, the peak vertical force per foot and
crutch in body weights, and the physics checks of the solution. Then the loads against those the earlier
MATLAB/GPOPS-II formulation of predictive crutch gait reported (docs/sources.md): swing-through ~0.6 BW
per crutch and ~1.1 BW under the healthy foot; three-point (60 kg) ~200 N per crutch and ~200 N on the
feet at the same time, a little over body weight in total.

Run:   python benchmarks/bench_gait.py [--only NAME ...] [--quick] [--keep DIR] [--set KEY=VALUE ...]
       (--quick: the 2D cases only; --keep: leave the result folders in DIR; --set: change a key of every
       configuration, e.g. --set actuation.passive_torques=false)
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import crutchgait
import numpy as np
from solve_runner import add_set_argument, parse_setting, run_config, solver_program, worst_joint

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
NLP_SHARE_TARGET = 0.30


@dataclass
class Case:
    name: str  # examples/<name>.toml
    time_target_s: float | None  # solve-time target (2D default ≤ 10 s, 2.5D MTG ≤ 60 s, 3D MTG ≤ 300 s)
    rss_limit_mb: float


MATRIX = [
    Case("swing_through_2d", 10.0, 1024),
    Case("swing_through_2d_jerk", None, 1024),
    Case("swing_through_2d_mtg", None, 1024),
    Case("three_point_2d", None, 1024),
    Case("three_point_2d_jerk", None, 1024),
    Case("three_point_2d_mtg", None, 1024),
    Case("three_point_2d_left", None, 1024),
    Case("three_point_2d_male", None, 1024),
    Case("three_point_2.5d_jerk", None, 1024),
    Case("three_point_2.5d_mtg", 60.0, 1024),
    Case("three_point_3d_mtg", 300.0, 4096),
    Case("four_point_2d", None, 1024),
    Case("four_point_2d_mtg", None, 1024),
    Case("four_point_2.5d_mtg", None, 1024),
    Case("two_point_2d", None, 1024),
    Case("two_point_2d_mtg", None, 1024),
    Case("two_point_2.5d_mtg", None, 1024),
]


def run_case(program: str, case: Case, out_root: Path, settings: dict) -> dict:
    config = EXAMPLES / f"{case.name}.toml"
    if settings:  # the example with some keys changed, written next to its result
        changed = out_root / "configs" / config.name
        changed.parent.mkdir(parents=True, exist_ok=True)
        crutchgait.load_config(config).with_changes(settings).save(changed)
        config = changed
    return run_config(program, config, out_root / case.name)


def vertical_grf(folder: Path) -> dict[str, np.ndarray]:
    """Vertical GRF per contact over time [N], from the result's grf.mot."""
    r = crutchgait.load_result(folder)
    return {name: g["force"][:, 1] for name, g in r.grf.items()}


def reference_line(case: Case, result: dict) -> str:
    """The loads the earlier formulation reported (docs/sources.md), next to ours."""
    peaks = {k: v["vertical_bw"] for k, v in result.get("peaks", {}).items()}
    roles = {c["name"]: c for c in result.get("contacts", [])}
    crutch = max(v for k, v in peaks.items() if roles[k]["kind"] == "crutch")
    healthy = next(v for k, v in peaks.items() if roles[k].get("role") == "healthy")
    if result["config"]["gait"]["pattern"] == "swing-through":
        return f"peak per crutch {crutch:.2f} BW (ref ~0.6), healthy foot {healthy:.2f} BW (ref ~1.1)"
    # Three-point: while the healthy foot swings, the injured foot and both crutches carry the body.
    fy = vertical_grf(result["folder"])
    healthy_name = next(k for k, c in roles.items() if c.get("role") == "healthy")
    injured_name = next(k for k, c in roles.items() if c.get("role") == "injured")
    swing = fy[healthy_name] < 0.01 * result["body_weight_n"]
    crutches = sum(fy[k] for k, c in roles.items() if c["kind"] == "crutch")
    if not swing.any():
        return "three-point: the healthy foot never leaves the ground"
    return (
        f"healthy-foot swing: per crutch {crutches[swing].mean() / 2:.0f} N, injured foot "
        f"{fy[injured_name][swing].mean():.0f} N, "
        f"together {(crutches + fy[injured_name])[swing].mean():.0f} N "
        f"(ref for 60 kg: ~200 N per crutch and ~200 N on the feet, a little over BW in total); "
        f"peak per crutch {crutch:.2f} BW, healthy foot {healthy:.2f} BW"
    )


def print_row(case: Case, r: dict) -> None:
    if "iterations" not in r:
        print(f"{case.name:24s} {r['status']}")
        return
    share = r["nlp_evaluation_time_s"] / r["solve_time_s"] if r["solve_time_s"] > 0 else float("nan")
    target = "" if case.time_target_s is None else f"<={case.time_target_s:.0f}"
    time_ok = (
        "" if case.time_target_s is None else ("ok" if r["solve_time_s"] <= case.time_target_s else "MISS")
    )
    checks = r.get("physics_checks", [])
    failed = [c["name"] for c in checks if not c["passed"]]
    peaks = " ".join(f"{k}={v['vertical_bw']:.2f}" for k, v in r.get("peaks", {}).items())
    print(
        f"{case.name:24s} {r['status']:>10s} {r['iterations']:5d} {r['solve_time_s']:8.1f} {target:>5s}"
        f" {time_ok:>4s} {100 * share:5.0f}% {'ok' if share <= NLP_SHARE_TARGET else 'MISS':>4s}"
        f" {r['rss_mb']:7.0f}/{case.rss_limit_mb:<5.0f} {r['objective']:9.5f}  {peaks}"
        f"  checks {len(checks) - len(failed)}/{len(checks)}  at a limit: {worst_joint(r)}"
        + (f" FAILED {','.join(failed)}" if failed else "")
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="*", help="configuration names (examples/<name>.toml)")
    parser.add_argument("--quick", action="store_true", help="the 2D configurations only")
    parser.add_argument("--keep", help="write the result folders here and keep them")
    add_set_argument(parser)
    args = parser.parse_args()
    settings = dict(parse_setting(s) for s in args.set)
    cases = [
        c for c in MATRIX if (not args.only or c.name in args.only) and (not args.quick or "_2d" in c.name)
    ]
    program = solver_program()
    out_root = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="bench_gait_"))
    out_root.mkdir(parents=True, exist_ok=True)
    print(f"crutch-gait convergence matrix ({program}; results in {out_root})")
    print(
        f"{'configuration':24s} {'status':>10s} {'iter':>5s} {'time s':>8s} {'target':>10s}"
        f" {'NLP':>6s} {'<=30%':>4s}"
        f" {'RSS/limit MB':>13s} {'objective':>9s}  peak vertical force [BW]  physics checks"
    )
    results = {}
    for case in cases:
        results[case.name] = run_case(program, case, out_root, settings)
        print_row(case, results[case.name])
        sys.stdout.flush()
    print("\nloads against the earlier formulation's (docs/sources.md)")
    for case in cases:
        r = results[case.name]
        if r.get("success"):
            print(f"{case.name:24s} {reference_line(case, r)}")
    converged = sum(bool(r.get("success")) for r in results.values())
    print(f"\n{converged} of {len(cases)} configurations converged to 'optimal'")
    if not args.keep:
        shutil.rmtree(out_root, ignore_errors=True)
    return 0 if converged == len(cases) else 1


if __name__ == "__main__":
    sys.exit(main())
