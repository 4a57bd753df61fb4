"""Inputs that are not what they claim, and what `check` must find without solving: both command lines
answer each of the corpus (bad_inputs.py) with one line naming the file or key, exit code 2, no
traceback, no hang, before any solve, and leave nothing that claims to be a result."""

import subprocess
import sys

import pytest
from bad_inputs import CORPUS, QUICK, run_case


@pytest.mark.parametrize("case", CORPUS, ids=[case.name for case in CORPUS])
def test_every_bad_input_of_the_corpus_is_one_clear_line_before_any_solve(case, solve_program, tmp_path):
    for answer in run_case(case, solve_program, tmp_path, workers=4):
        o = answer.outcome
        assert not answer.problems, (
            answer.problems,
            o.command[-4:],
            o.returncode,
            o.stderr,
            o.stdout[-1500:],
        )


def test_the_corpus_holds_every_kind_of_bad_input():
    kinds = {case.kind for case in CORPUS}
    assert len(CORPUS) >= 100
    assert {
        "configuration",
        "configuration file",
        "model file",
        "MTG set",
        "motion file",
        "result folder",
        "Ipopt option",
        "environment",
        "command line",
    } <= kinds
    assert len({case.name for case in CORPUS}) == len(CORPUS)


def test_a_file_name_with_an_equals_sign_is_a_file_not_toml_text(tmp_path):
    config = tmp_path / "speed=0.7.toml"
    config.write_text(QUICK)
    p = subprocess.run(
        [sys.executable, "-m", "crutchgait", "check", str(config)], capture_output=True, text=True, timeout=60
    )
    assert p.returncode == 0 and p.stdout.startswith("OK: "), p.stderr
