"""Print the include directory of CppAD shipped by the PyPI package cmeel-cppad (exit 1 if absent)."""

import pathlib
import sys

for entry in sys.path:
    include = pathlib.Path(entry or ".") / "cmeel.prefix" / "include"
    if (include / "cppad" / "cppad.hpp").is_file():
        print(include.resolve())
        sys.exit(0)
sys.exit(1)
