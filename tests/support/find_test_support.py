"""Where the test-support module crutchgait_test_support was built, put first on sys.path.

The module holds the test fixtures (random models, analytic optimal control problems, synthetic results)
and is built with the C++ tests (CRUTCHGAIT_BUILD_TESTS=ON) into <build tree>/test_support, never into the
installed package. $CRUTCHGAIT_TEST_SUPPORT_DIR names that folder (scripts/bootstrap.sh sets it); without it
the most recently built build/*/test_support of the repository is used.
"""

import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
MODULE = "crutchgait_test_support"


def _modules(folder: Path) -> list[Path]:
    return [*folder.glob(f"{MODULE}.*.so"), *folder.glob(f"{MODULE}.*.pyd")]


def test_support_dir() -> Path:
    """The folder holding the built module; raises RuntimeError naming what was searched."""
    given = os.environ.get("CRUTCHGAIT_TEST_SUPPORT_DIR")
    if given:
        if _modules(Path(given)):
            return Path(given)
        raise RuntimeError(f"CRUTCHGAIT_TEST_SUPPORT_DIR={given!r} holds no {MODULE} module")
    built = [module for folder in ROOT.glob("build/*/test_support") for module in _modules(folder)]
    if not built:
        raise RuntimeError(
            f"the test-support module {MODULE} was not found in {ROOT / 'build'}/*/test_support: build with "
            "-DCRUTCHGAIT_BUILD_TESTS=ON (bash scripts/bootstrap.sh build does) or set "
            "CRUTCHGAIT_TEST_SUPPORT_DIR to the folder holding it"
        )
    return max(built, key=lambda module: module.stat().st_mtime).parent


def add_to_path() -> Path:
    folder = test_support_dir()
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))
    return folder
