"""Benchmark of post-processing beside the solve (not a test).

Solves a configuration (default: the main job's examples/swing_through_2d.toml) in this process without
plots or animation, or loads a result folder with --result, then runs the post-processing exactly as
`crutchgait solve` does (`postprocess.planned_outputs` + `postprocess.postprocess`: plots, animation,
frame strip) --repeat times on copies of the folder, and prints per step the wall time and the CPU time of
this process and its children (ffmpeg), the first run including the imports of matplotlib and Pillow as a
fresh `crutchgait solve` pays them. Each run's total compares post-processing with the solve, in wall
time and (for a fresh solve) in CPU time, which depends less on what else the machine runs.

Run:   python benchmarks/bench_postprocess.py [--config FILE | --result DIR] [--repeat 2] [--keep DIR]
"""

from __future__ import annotations

import argparse
import resource
import shutil
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def cpu_seconds() -> float:
    """User + system time of this process and its finished children [s]."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def solved_folder(args, work: Path) -> tuple[Path, float, float | None]:
    """(result folder, solve wall time, solve CPU time [s]) of a fresh solve of --config, or of --result
    (its recorded solve time; CPU time unknown)."""
    import crutchgait

    if args.result:
        result = crutchgait.load_result(args.result)
        return result.path, float(result.metadata["solve_time_s"]), None
    wall, cpu = time.perf_counter(), cpu_seconds()
    result = crutchgait.solve(args.config, work / "solved", plots=False, animation=False, progress=False)
    return result.path, time.perf_counter() - wall, cpu_seconds() - cpu


def timed(output, times: dict):
    """The output with its write measured into times[name] = (wall, cpu)."""
    from crutchgait.postprocess import Output

    def write():
        wall, cpu = time.perf_counter(), cpu_seconds()
        skipped = output.write()
        times[output.name] = (time.perf_counter() - wall, cpu_seconds() - cpu)
        return skipped

    return Output(output.name, output.files, write)


def postprocess_once(folder: Path) -> dict[str, tuple[float, float]]:
    import crutchgait
    from crutchgait.postprocess import planned_outputs, postprocess

    result = crutchgait.load_result(folder)
    times: dict[str, tuple[float, float]] = {}
    postprocess(result, [timed(o, times) for o in planned_outputs(result)], show=None)
    return times


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    source = parser.add_mutually_exclusive_group()
    source.add_argument("--config", default=str(ROOT / "examples" / "swing_through_2d.toml"))
    source.add_argument("--result", help="a result folder to post-process instead of solving")
    parser.add_argument("--repeat", type=int, default=2, help="post-processing runs (default: 2)")
    parser.add_argument("--keep", help="keep the result folders in this folder")
    args = parser.parse_args()
    work = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="bench_postprocess_"))
    work.mkdir(parents=True, exist_ok=True)
    try:
        folder, solve_s, solve_cpu = solved_folder(args, work)
        cpu_words = f", {solve_cpu:.1f} s CPU" if solve_cpu is not None else ""
        print(f"solve: {solve_s:.1f} s wall{cpu_words} ({folder})")
        print(f"{'run':>4} {'step':<12} {'wall s':>7} {'cpu s':>7}")
        for run in range(1, args.repeat + 1):
            copy = work / f"postprocessed-{run}"
            shutil.rmtree(copy, ignore_errors=True)
            shutil.copytree(folder, copy)
            times = postprocess_once(copy)
            for name, (wall, cpu) in times.items():
                print(f"{run:>4} {name:<12} {wall:>7.2f} {cpu:>7.2f}")
            total_wall = sum(w for w, _ in times.values())
            total_cpu = sum(c for _, c in times.values())
            ratios = f"{total_wall / solve_s:.2f} x the solve's wall time"
            if solve_cpu:
                ratios += f", {total_cpu / solve_cpu:.2f} x its CPU time"
            print(f"{run:>4} {'total':<12} {total_wall:>7.2f} {total_cpu:>7.2f}   = {ratios}")
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
