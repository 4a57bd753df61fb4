"""The Python tests import the test fixtures from crutchgait_test_support, a module of the build tree (see
tests/support/find_test_support.py); a missing module stops the run with an error saying how to build it."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1] / "support"))
import find_test_support  # noqa: E402

find_test_support.add_to_path()
