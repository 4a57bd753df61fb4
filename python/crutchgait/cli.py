"""The `crutchgait` command line."""

from __future__ import annotations

import argparse
import sys


def _info(_args) -> int:
    from . import __version__, reference_subjects

    print(f"crutchgait {__version__}")
    print("reference subjects: " + ", ".join(reference_subjects()))
    return 0


def _demo(args) -> int:
    from .demo import run

    run(args.output, subject=args.subject)
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="crutchgait", description="Predictive simulation of crutch gait.")
    sub = parser.add_subparsers(dest="command", required=True)
    info = sub.add_parser("info", help="versions and models")
    info.set_defaults(run=_info)
    demo = sub.add_parser("demo", help="the model demo: build, check, export and draw the default subject")
    demo.add_argument("-o", "--output", default="results/demo", help="output folder (default: results/demo)")
    demo.add_argument("--subject", default="female_160cm_60kg", help="reference subject")
    demo.set_defaults(run=_demo)
    args = parser.parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
