import tomllib
from pathlib import Path

import crutchgait


def test_version_matches_pyproject():
    pyproject = tomllib.loads((Path(__file__).parents[2] / "pyproject.toml").read_text())
    assert crutchgait.__version__ == pyproject["project"]["version"]
