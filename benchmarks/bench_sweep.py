"""Benchmark of a study (`crutchgait sweep`; not a test): 2D three-point gait with MTGs at the example's
settings (examples/three_point_2d_mtg.toml), 5 right knee-extensor strengths x 10 speeds = 50 points, on
--workers processes. Prints the wall time, points per minute, the successes, the mean iterations per point
with continuation (each point warm-started from its nearest solved neighbour) and the peak memory of a
point's process; then solves a sample of the points cold (each from the built-in guess, as a study whose
every point is its own chain) and prints their mean iterations beside the same points' with continuation.
A re-run with --keep DIR skips the finished points of DIR (its wall time is then not the study's).

Run:   python benchmarks/bench_sweep.py [--workers 2] [--cold-sample 10] [--keep DIR]
       (--cold-sample 0: every point cold as well; twice the time)
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
import time
from pathlib import Path

import crutchgait

ROOT = Path(__file__).resolve().parents[1]
BASE = ROOT / "examples" / "three_point_2d_mtg.toml"
STRENGTHS = [1.0, 0.85, 0.7, 0.55, 0.4]
SPEEDS = [round(0.5 + 0.05 * k, 2) for k in range(10)]
KNEE = "actuation.weakness.knee_extension_r"


def study_text(speeds, strengths, zipped: bool = False, chains: int | None = None) -> str:
    lines = [f'base = "{BASE}"']
    if zipped:
        lines.append('mode = "zip"')
    if chains:
        lines.append(f"chains = {chains}")
    lines += ["[axes]", f'"gait.speed" = {list(speeds)}']
    lines.append(f'"{KNEE}" = {list(strengths)}')
    return "\n".join(lines) + "\n"


def timed_sweep(text: str, folder: Path, workers: int):
    study = folder.with_suffix(".toml")
    study.write_text(text)
    start = time.perf_counter()
    table = crutchgait.sweep(study, folder, workers=workers, plots=False)
    return table, time.perf_counter() - start


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2, help="points solved at a time (2)")
    parser.add_argument("--cold-sample", type=int, default=10, help="points also solved cold (10; 0: all)")
    parser.add_argument("--keep", type=Path, help="leave the study folders in this folder")
    args = parser.parse_args()
    out = args.keep or Path(tempfile.mkdtemp(prefix="bench_sweep_"))
    out.mkdir(parents=True, exist_ok=True)
    try:
        table, wall = timed_sweep(study_text(SPEEDS, STRENGTHS), out / "continuation", args.workers)
        points = len(table)
        print(f"study: {points} points (5 knee-extensor strengths x 10 speeds), {args.workers} workers")
        print(f"wall time {wall / 60:.1f} min, {points / (wall / 60):.1f} points per minute")
        print(f"successes {int(table['success'].sum())} of {points}")
        print(f"mean iterations per point with continuation: {table['iterations'].mean():.1f}")
        print(f"peak memory of a point's process: {table['peak_memory_mb'].max():.0f} MB")
        cpu = table["cpu_time_s"].sum()
        per_worker = cpu / 60 / args.workers
        print(f"CPU time of the points' processes: {cpu / 60:.1f} min ({per_worker:.1f} min per worker)")
        count = min(args.cold_sample or points, points)
        sample = table.sample(count, random_state=0).sort_index()  # spread over both axes, the same each run
        cold, cold_wall = timed_sweep(
            study_text(sample["gait.speed"], sample[KNEE], True, len(sample)),
            out / "cold",
            args.workers,
        )
        which = "every point" if count == points else f"a sample of {count} points (random, seed 0)"
        print(f"cold starts, {which}: {cold_wall / 60:.1f} min, successes {int(cold['success'].sum())}")
        print(
            f"mean iterations per point, same points: cold {cold['iterations'].mean():.1f}, "
            f"with continuation {sample['iterations'].mean():.1f}"
        )
    finally:
        if not args.keep:
            shutil.rmtree(out, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
