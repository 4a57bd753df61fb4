"""The Python tests import the test fixtures from crutchgait_test_support, a module of the build tree (see
tests/support/find_test_support.py); a missing module stops the run with an error saying how to build it."""

import os
import shutil
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parents[1] / "support"))
import find_test_support  # noqa: E402

find_test_support.add_to_path()


@pytest.fixture(scope="session")
def solve_program() -> Path:
    """The crutchgait-solve under test: $CRUTCHGAIT_SOLVE (a build tree's), else the one next to Python."""
    if os.environ.get("CRUTCHGAIT_SOLVE"):
        return Path(os.environ["CRUTCHGAIT_SOLVE"])
    found = Path(sys.executable).parent / "crutchgait-solve"
    if not found.is_file():
        found = Path(shutil.which("crutchgait-solve") or "")
    if not found.is_file():
        pytest.skip("crutchgait-solve is not installed (pip install . puts it next to python)")
    return found
