"""Measuring script of the reliability corpus (not a test): runs every bad input of
tests/python/bad_inputs.py through each of its commands (`crutchgait check`, `crutchgait solve`,
`crutchgait-solve --check`, `crutchgait-solve`, and the command-line misuse cases' own commands), each in
a fresh folder, and prints the counts: inputs tried, runs, clear errors (exit code 2 with one line that
names what is wrong), tracebacks, hangs (no end within the timeout), runs that did not refuse the input,
other unclear answers, data lost (a file of the case changed or went) and results left behind; then every
run that was no clear error.

Run:   python benchmarks/bench_bad_inputs.py [--solve-program build/dev/crutchgait-solve] [--jobs 2]
       [--kind "model file"]
(with PYTHONPATH=python and CRUTCHGAIT_MODELS_DIR=models when crutchgait is not installed)
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))
from bad_inputs import CORPUS, run_case  # noqa: E402


def answers(case, solve_program: Path) -> list:
    with tempfile.TemporaryDirectory() as name:
        return run_case(case, solve_program, Path(name))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--solve-program", type=Path, default=ROOT / "build" / "dev" / "crutchgait-solve")
    parser.add_argument("--jobs", type=int, default=2, help="cases run at the same time (default: 2)")
    parser.add_argument("--kind", help="only the cases of this kind ('model file', 'command line', ...)")
    args = parser.parse_args()
    cases = [c for c in CORPUS if args.kind is None or c.kind == args.kind]
    start = time.monotonic()
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = list(pool.map(lambda c: answers(c, args.solve_program), cases))
    wall = time.monotonic() - start

    counts = Counter()
    unclear = []
    for case, runs in zip(cases, results, strict=True):
        for answer in runs:
            command, problems = answer.outcome.command, answer.problems
            counts["runs"] += 1
            counts["clear errors"] += not problems
            for problem in problems:
                counts[problem.split()[0] if problem.startswith(("exit", "lines")) else problem] += 1
            if problems:
                shown = command[1:] if "crutchgait-solve" in command[0] else command[2:]
                unclear.append(f"  {case.name}: {' '.join(shown)}: {', '.join(problems)}")
    kinds = Counter(c.kind for c in cases)
    print(f"inputs tried: {len(cases)} ({', '.join(f'{n} {k}' for k, n in kinds.most_common())})")
    print(f"runs: {counts['runs']} in {wall:.0f} s")
    print(f"clear errors (exit 2, one line naming what is wrong, nothing left): {counts['clear errors']}")
    print(f"tracebacks: {counts['traceback']}")
    print(f"hangs (no end within the timeout): {counts['hang']}")
    print(f"data lost: {counts['data lost']}; results left behind: {counts['result left']}")
    print(f"not refused (exit 0 or 3): {counts['ran']}; solved: {counts['solved']}")
    print(
        f"other exit codes: {counts['exit']}; not one line: {counts['lines']}; line misses the name: "
        f"{counts['unnamed']}"
    )
    if unclear:
        print("not a clear error:")
        print("\n".join(unclear))
    return 0


if __name__ == "__main__":
    sys.exit(main())
