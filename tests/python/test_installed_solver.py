"""The C++ program crutchgait-solve, installed into a virtual environment, finds the models that pip put into
site-packages/crutchgait/models next to it, without the source tree and without CRUTCHGAIT_MODELS_DIR.

The program is copied into a fake venv layout in a temporary folder (so the source tree's models/, which the
program also knows, cannot be what it finds); --check of a configuration with muscle torque generators
loads the MTG sets from the models folder.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

MODELS = Path(__file__).resolve().parents[2] / "models"
MTG_CONFIG = '[actuation]\ntype = "mtg"\n'


def _cmeel_prefix() -> Path:
    """The cmeel.prefix of this Python's packages (cmeel-cppad, a runtime dependency, lives there)."""
    for entry in sys.path:
        prefix = Path(entry or ".") / "cmeel.prefix"
        if (prefix / "lib").is_dir():
            return prefix
    pytest.skip("cmeel-cppad is not installed next to this Python")


def _fake_venv(root: Path, solver: Path) -> tuple[Path, Path]:
    """(program, models folder) of a venv layout: bin/crutchgait-solve (a copy of `solver`),
    lib/python3.X/site-packages/... with the packages a real one has: crutchgait's models and cmeel-cppad
    (linked, not copied)."""
    (root / "bin").mkdir(parents=True)
    program = root / "bin" / "crutchgait-solve"
    shutil.copy2(solver, program)
    site_packages = root / "lib" / f"python3.{sys.version_info.minor}" / "site-packages"
    models = site_packages / "crutchgait" / "models"
    shutil.copytree(MODELS, models)
    (site_packages / "cmeel.prefix").symlink_to(_cmeel_prefix())
    return program, models


def _check(program: Path, config: Path, **env):
    environment = {k: v for k, v in os.environ.items() if k != "CRUTCHGAIT_MODELS_DIR"} | env
    return subprocess.run(
        [str(program), "--check", str(config)], capture_output=True, text=True, env=environment, timeout=120
    )


@pytest.fixture()
def venv(tmp_path, solve_program):
    program, models = _fake_venv(tmp_path / "venv", solve_program)
    config = tmp_path / "mtg.toml"
    config.write_text(MTG_CONFIG)
    return program, models, config


def test_installed_program_uses_the_models_next_to_it(venv):
    program, models, config = venv
    run = _check(program, config)
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("OK: ")
    # Proof that it read this copy: spoil the copy's MTG sets and the check names the copy's file.
    for file in (models / "mtg").glob("*.toml"):
        file.write_text("not = [valid toml\n")
    run = _check(program, config)
    assert run.returncode != 0
    assert str(models / "mtg") in run.stderr, run.stderr


def test_the_environment_variable_wins_and_a_wrong_one_is_reported(venv, tmp_path):
    program, models, config = venv
    for file in (models / "mtg").glob("*.toml"):
        file.write_text("not = [valid toml\n")
    run = _check(program, config, CRUTCHGAIT_MODELS_DIR=str(MODELS))  # the intact source tree's models
    assert run.returncode == 0, run.stderr
    wrong = tmp_path / "nowhere"
    run = _check(program, config, CRUTCHGAIT_MODELS_DIR=str(wrong))
    assert run.returncode == 2 and len(run.stderr.splitlines()) == 1  # a user error: one line, exit code 2
    assert f"CRUTCHGAIT_MODELS_DIR: value '{wrong}': expected a crutchgait models folder" in run.stderr
