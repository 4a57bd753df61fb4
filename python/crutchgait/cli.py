"""The `crutchgait` command line (also `python -m crutchgait`).

Exit codes: 0 success (`diagnose`: it ran, whatever it found), 2 user error (bad configuration, arguments
or missing files: a message, no traceback), 3 no success (`solve`): the solver did not converge, or it
converged to a result that fails a physics check (the result folder is written either way, with its
status), also when SIGINT or SIGTERM stopped the solve (the folder is written from the current iterate,
status "interrupted"), and when Ctrl-C or SIGTERM stopped the plots or the animation (the summary is
printed before them; the finished files stay and result.json lists the others): an interrupted run is no
success, at whatever moment; also when the run reached solver.max_wall_time, and when the program failed
(an error that is no mistake of the user: one line "failed: ..."). A second signal ends the program at
once."""

from __future__ import annotations

import argparse
import platform
import sys
from pathlib import Path

from ._core import UserError  # a mistake of the user: reported as one line, exit code 2

EXIT_OK = 0
EXIT_USER_ERROR = 2
EXIT_SOLVER_FAILURE = 3
EXIT_INTERRUPTED = EXIT_SOLVER_FAILURE  # Ctrl-C or SIGTERM during post-processing: no success either


def models_dir() -> Path | None:
    """The shipped models/ folder: inside the installed package, or at the repository root."""
    from . import _core

    here = Path(__file__).resolve().parent
    for candidate in (here / "models", here.parents[1] / "models", Path(_core.MODELS_DIR)):
        if (candidate / "mtg").is_dir():
            return candidate
    return None


def _info(_args) -> int:
    import matplotlib
    import numpy

    from . import __version__, _core, reference_subjects

    print(f"crutchgait {__version__}")
    print(
        f"python {platform.python_version()}, numpy {numpy.__version__}, matplotlib {matplotlib.__version__}"
    )
    print(f"ipopt {_core.ipopt_version()}, linear solvers: " + ", ".join(_core.available_linear_solvers()))
    print("reference subjects: " + ", ".join(reference_subjects()))
    folder = models_dir()
    if folder is None:
        print("models folder: not found")
    else:
        sets = sorted(p.stem for p in (folder / "mtg").glob("*.toml"))
        print(f"models folder: {folder}")
        print("MTG sets: " + ", ".join(s for s in sets if not s.startswith("passive_")))
        print("passive-torque sets: " + ", ".join(s for s in sets if s.startswith("passive_")))
    print(f"result format version: {_core.RESULT_FORMAT_VERSION}")
    if _args.config:
        _print_weakness_names(Path(_args.config))
    return EXIT_OK


def _print_weakness_names(config: Path) -> None:
    """The names [actuation.weakness] accepts for the configuration's model: muscle group and generator."""
    from . import _core
    from .config import load_config

    summary = load_config(config).summary()  # a bad configuration is a user error before the model is built
    text = config.read_text()
    names = _core.weakness_names(text, str(config), str(config.parent))
    model = summary.split(",")[0]
    print(f"\nmuscle groups and generators of {model} ([actuation.weakness] takes either name):")
    width = max(len(group) for group, _ in names)
    for group, generator in names:
        print(f'  {group:{width}s}  "{generator}"')


def _demo(args) -> int:
    from .demo import run

    run(args.output, subject=args.subject)
    return EXIT_OK


def _solve(args) -> int:
    from .postprocess import PostprocessingInterrupted
    from .solve import solve

    try:
        result = solve(
            Path(args.config),  # a path, whatever characters it holds
            args.output,
            overwrite=args.overwrite,
            progress=not args.quiet,
            plots=False if args.no_plots else None,
            animation=False if args.no_animation else None,
            on_solved=_print_summary,
            stop_file=args.stop_file,
            overrides=args.set,
            progress_every=1 if args.verbose else 10,
        )
    except PostprocessingInterrupted:
        return EXIT_INTERRUPTED  # the summary and the interruption's line are printed
    return EXIT_OK if result.success else EXIT_SOLVER_FAILURE


def _print_summary(result) -> None:
    """The summary both CLIs print (run::runSummary), the moment the solve ends, before any plot."""
    from . import _core

    print(_core.run_summary(str(result.path)), end="", flush=True)  # seen at once, also through a pipe


def _check(args) -> int:
    from .solve import check

    config = check(Path(args.config), overrides=args.set, on_warning=lambda w: print(f"warning: {w}"))
    print(f"OK: {config.summary()}")
    return EXIT_OK


def _diagnose(args) -> int:
    from . import _core

    print(_core.diagnose(str(args.path), derivatives=args.derivatives)["text"], end="")
    return EXIT_OK


def _load(folder: str):
    from .results import load_result

    return load_result(folder)


def _plot(args) -> int:
    from .plots import plot_all
    from .report import write_report

    result = _load(args.result_dir)
    written = plot_all(result, args.output, formats=args.format)
    written.append(write_report(result, Path(args.output or result.path / "plots") / "report.pdf"))
    print(f"wrote {len(written)} files into {written[0].parent if written else args.output}")
    return EXIT_OK


def _animate(args) -> int:
    from .animation import animate, frame_strip

    result = _load(args.result_dir)
    formats = ["gif"] if args.no_mp4 else ["gif", "mp4"]
    files = animate(result, args.output, fps=args.fps, speed=args.speed, frames=args.frames, formats=formats)
    strip = frame_strip(result, Path(args.output) / "frames.png" if args.output else None)
    for path in [*files["written"], strip]:
        print(f"wrote {path}")
    for fmt, reason in files["skipped"].items():
        print(f"skipped {fmt}: {reason}")
    return EXIT_OK


def _compare(args) -> int:
    from .plots import compare

    if args.labels and len(args.labels) != len(args.result_dirs):
        raise UserError(f"--labels: {len(args.labels)} labels for {len(args.result_dirs)} result folders")
    from .compare_table import comparison_rows, format_comparison, write_comparison

    results = [_load(d) for d in args.result_dirs]
    labels = args.labels or [r.path.name for r in results]
    written = compare(results, args.output, labels=labels)
    rows = comparison_rows(results, labels)
    print(format_comparison(rows), end="")
    written.append(write_comparison(rows, Path(args.output) / "compare.csv"))
    print(f"wrote {len(written)} files into {args.output}")
    return EXIT_OK


def _sweep(args) -> int:
    from .study_run import sweep

    table = sweep(
        Path(args.study), args.output, workers=args.workers, scheduler=args.scheduler, progress=not args.quiet
    )
    return EXIT_OK if bool(table["success"].all()) else EXIT_SOLVER_FAILURE


def _replay(args) -> int:
    import numpy as np

    result = _load(args.result_dir)
    r = result.replay()
    intervals = r["intervals"]
    worst = sorted(intervals, key=lambda e: -e["relative_error"])[:5]
    duration = result.duration
    print(f"interval by interval ({len(intervals)} intervals, each from its own collocation state):")
    for e in worst:
        where = f"{100 * e['t_start_s'] / duration:.1f}-{100 * e['t_end_s'] / duration:.1f} % of the cycle"
        print(
            f"  interval {e['interval']} ({where}): relative error {e['relative_error']:.3g}, "
            f"{e['state']} off by {_state_size(result, e['state'], e['absolute_error'])}"
            + (f" ({e['failure']})" if e["failure"] else "")
        )
    print("whole cycle from the initial state (open loop: the drift grows):")
    drift = sorted(r["drift"].items(), key=lambda kv: -kv[1])[:5]
    for name, d in drift:
        size = _state_size(result, name, d)
        departs = r["departure_time_s"][name]
        when = f"beyond at {100 * departs / duration:.1f} %"
        if np.isnan(departs):
            when = "never beyond 1 deg / 1 cm"
        print(f"  {name}: largest drift {size}, {when}")
    if r["failure"]:
        print(f"  the integration stopped early (the drift is that of the part before): {r['failure']}")
    return EXIT_OK


def _state_size(result, state: str, value: float) -> str:
    """A coordinate's or speed's error in the units a reader thinks in: degrees or centimetres (per s)."""
    import numpy as np

    coordinate = state.removesuffix("_speed")
    rate = "/s" if coordinate != state else ""
    if result.unit("coordinates.mot", coordinate) == "m":
        return f"{100 * value:.3g} cm{rate}"
    return f"{np.degrees(value):.3g} deg{rate}"


def _positive(convert):
    """An argparse type: the text as `convert` (int or float), which must be positive."""
    noun = "an integer" if convert is int else "a number"

    def parse(text: str):
        try:
            value = convert(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not {noun}") from None
        if not value > 0:
            raise argparse.ArgumentTypeError(f"{text}: expected a positive {noun.split()[1]}")
        return value

    return parse


def _folder(text: str) -> str:
    """An output folder argument: a name that is not an existing file."""
    if not text:
        raise argparse.ArgumentTypeError("value '': expected a folder name")
    if Path(text).exists() and not Path(text).is_dir():
        raise argparse.ArgumentTypeError(f"value '{text}': expected a folder (it is a file)")
    return text


def _add_set_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a configuration key over the file's, TOML value (--set solver.max_iterations=50, "
        "--set 'gait.pattern=\"three-point\"'); repeatable",
    )


class _Parser(argparse.ArgumentParser):
    """argparse with every mistake in one line ("crutchgait animate: error: argument --fps: ..."), exit code
    2, and the usage left to --help."""

    def error(self, message: str):
        self.exit(EXIT_USER_ERROR, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    parser = _Parser(prog="crutchgait", description="Predictive simulation of crutch gait.")
    parser.add_argument("--version", action="version", version=f"crutchgait {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    info = sub.add_parser(
        "info", help="versions, linear solvers, subjects and MTG sets; with CONFIG its model's muscle groups"
    )
    info.add_argument("config", nargs="?", help="a configuration: list its muscle groups and generators")
    info.set_defaults(run=_info)

    demo = sub.add_parser("demo", help="the model demo: build, check, export and draw the default subject")
    demo.add_argument(
        "-o", "--output", type=_folder, default="results/demo", help="output folder (default: results/demo)"
    )
    demo.add_argument("--subject", default="female_160cm_60kg", help="reference subject")
    demo.set_defaults(run=_demo)

    solve = sub.add_parser(
        "solve", help="solve a configuration, or re-run a past result (its folder or result.json)"
    )
    solve.add_argument("config", help="a configuration file (TOML), or a result folder's config.toml")
    solve.add_argument("-o", "--output", default=None, help="result folder (default: the configuration's)")
    solve.add_argument("--overwrite", action="store_true", help="replace an existing result folder")
    solve.add_argument("--no-plots", action="store_true", help="do not write the plots")
    solve.add_argument("--no-animation", action="store_true", help="do not write the animation")
    solve.add_argument(
        "--stop-file",
        help="stop cleanly when this file appears, as Ctrl-C does (default: the configuration's "
        "solver.stop_file)",
    )
    _add_set_option(solve)
    loudness = solve.add_mutually_exclusive_group()
    loudness.add_argument("-q", "--quiet", action="store_true", help="no progress, only the summary")
    loudness.add_argument(
        "-v", "--verbose", action="store_true", help="a progress line every iteration (default: every 10)"
    )
    solve.set_defaults(run=_solve)
    check = sub.add_parser(
        "check",
        help="validate a configuration and every file and option a solve of it uses, without solving",
    )
    check.add_argument("config", help="a configuration file (TOML), or a result folder or its result.json")
    _add_set_option(check)
    check.set_defaults(run=_check)

    diagnose = sub.add_parser(
        "diagnose",
        help="why a configuration fails: worst violations, dependent constraints and active bounds by name",
    )
    diagnose.add_argument(
        "path",
        help="a result folder (diagnosed at its final iterate) or a configuration file (its initial guess)",
    )
    diagnose.add_argument(
        "--derivatives",
        action="store_true",
        help="also check the exact derivatives against finite differences (dense: coarse meshes only)",
    )
    diagnose.set_defaults(run=_diagnose)

    replay = sub.add_parser(
        "replay",
        help="forward-simulate a result with the contact laws: mesh error per interval and whole-cycle drift",
    )
    replay.add_argument("result_dir", help="a result folder (or its result.json)")
    replay.set_defaults(run=_replay)

    plot = sub.add_parser("plot", help="all figures of a result folder (PNG and PDF) and its one-page report")
    plot.add_argument("result_dir")
    plot.add_argument("-o", "--output", type=_folder, help="output folder (default: RESULT_DIR/plots)")
    plot.add_argument("--format", nargs="+", default=["png", "pdf"], choices=["png", "pdf", "svg"])
    plot.set_defaults(run=_plot)

    anim = sub.add_parser("animate", help="stick-figure animation (GIF and MP4) and a frame strip")
    anim.add_argument("result_dir")
    anim.add_argument("-o", "--output", type=_folder, help="output folder (default: RESULT_DIR)")
    anim.add_argument("--fps", type=_positive(float), default=20, help="frames per second (default: 20)")
    anim.add_argument(
        "--speed", type=_positive(float), default=1.0, help="playback speed, 1 = real time (default: 1)"
    )
    anim.add_argument(
        "--frames", type=_positive(int), help="frames spread uniformly over the cycle (default: real time)"
    )
    anim.add_argument("--no-mp4", action="store_true", help="GIF only")
    anim.set_defaults(run=_animate)

    study = sub.add_parser(
        "sweep", help="solve a study: a base configuration over axes of values (docs/studies.md)"
    )
    study.add_argument("study", help="a study file (TOML): base, [axes], mode")
    study.add_argument("-o", "--output", type=_folder, required=True, help="the study folder")
    where = study.add_mutually_exclusive_group()
    where.add_argument(
        "--workers", type=_positive(int), help="points solved at a time, a process each (default: the cores)"
    )
    where.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="solve on the workers of this Dask scheduler (tcp://HOST:8786; DIR on a shared filesystem)",
    )
    study.add_argument("-q", "--quiet", action="store_true", help="no progress lines")
    study.set_defaults(run=_sweep)

    comp = sub.add_parser(
        "compare", help="overlay several results on the same axes and tabulate their differences"
    )
    comp.add_argument("result_dirs", nargs="+", metavar="DIR")
    comp.add_argument(
        "-o",
        "--output",
        type=_folder,
        default="results/compare",
        help="output folder (default: results/compare)",
    )
    comp.add_argument("--labels", nargs="+", help="legend label per result (default: folder names)")
    comp.set_defaults(run=_compare)
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)  # argparse itself exits with 2 on bad arguments
    from . import ModelError
    from .interruption import interruption_in, signal_name, stop_on_signals
    from .results import ResultError

    try:
        with stop_on_signals():
            return args.run(args)
    except (
        UserError,
        ResultError,
        ModelError,
        FileNotFoundError,
        NotADirectoryError,
    ) as e:
        print(f"crutchgait {args.command}: error: {e}", file=sys.stderr)
        return EXIT_USER_ERROR
    except BaseException as e:  # a signal, also one that reached here wrapped in another exception
        stop = interruption_in(e)
        if stop is None and isinstance(e, Exception):  # no mistake of the user: a failure, in one line
            print(f"crutchgait {args.command}: failed: {type(e).__name__}: {e}", file=sys.stderr)
            return EXIT_SOLVER_FAILURE
        if stop is None:
            raise
        print(f"crutchgait {args.command}: interrupted ({signal_name(stop)})", file=sys.stderr)
        return EXIT_SOLVER_FAILURE


if __name__ == "__main__":
    sys.exit(main())
