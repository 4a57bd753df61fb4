"""The `crutchgait` command line."""

import argparse
import sys


def main(argv=None):
    parser = argparse.ArgumentParser(prog="crutchgait")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("info", help="versions and models")
    args = parser.parse_args(argv)
    if args.command == "info":
        from . import __version__

        print(f"crutchgait {__version__}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
