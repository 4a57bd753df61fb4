"""SIGINT and SIGTERM sent to running solves of both command lines, at several moments: each run ends within
seconds with a complete result folder recording the interruption (exit code 3, while the engine works and
during Python's post-processing alike); a second signal ends it at once; the stop file does what Ctrl-C
does."""

import json
import signal
import subprocess
import time
from pathlib import Path

import pytest
from cli_runs import CLIS, ITERATING, QUICK, assert_complete, command

SIGNALS = (signal.SIGINT, signal.SIGTERM)
SECONDS_TO_STOP = 10  # measured: under 2 s; generous for a loaded CI machine


def start(cli, solve_program, config_text, tmp_path, *args, plots=False):
    config = tmp_path / "run.toml"
    config.write_text(config_text)
    return subprocess.Popen(
        command(cli, solve_program, config, "-o", tmp_path / "run", *args, plots=plots),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def wait_for_line(proc, starts_with: str, timeout: float = 120) -> None:
    deadline = time.time() + timeout
    while time.time() < deadline:
        line = proc.stdout.readline()
        if not line and proc.poll() is not None:
            raise AssertionError(f"ended before printing '{starts_with}': {proc.stderr.read()}")
        if line.lstrip().startswith(starts_with):
            return
    raise AssertionError(f"no line '{starts_with}' within {timeout} s")


def wait_for_file(proc, path: Path, timeout: float = 120) -> None:
    deadline = time.time() + timeout
    while not path.exists():
        assert proc.poll() is None and time.time() < deadline, f"no {path}"
        time.sleep(0.005)


def stop(proc, signum) -> tuple[str, str, float]:
    """Sends `signum`; stdout, stderr and the seconds until the process ended."""
    sent = time.time()
    proc.send_signal(signum)
    out, err = proc.communicate(timeout=120)
    return out, err, time.time() - sent


def assert_interrupted(proc, err: str, seconds: float, folder: Path, signum) -> dict:
    assert proc.returncode == 3, err
    assert "Traceback" not in err, err
    assert seconds < SECONDS_TO_STOP, seconds
    meta = assert_complete(folder)
    assert meta["status"] == "interrupted" and not meta["success"]
    reason = meta["solver"]["stop_reason"]
    assert reason.startswith(signal.Signals(signum).name), reason
    assert not (folder / ".crutchgait-run").exists()
    return meta


@pytest.mark.parametrize("cli", CLIS)
@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_a_signal_while_the_problem_is_built(cli, signum, solve_program, tmp_path):
    proc = start(cli, solve_program, ITERATING, tmp_path)
    wait_for_line(proc, "result folder:")  # claimed; the problem is being built and taped now
    out, err, seconds = stop(proc, signum)
    meta = assert_interrupted(proc, err, seconds, tmp_path / "run", signum)
    assert meta["iterations"] <= 1
    if cli == "python":
        assert meta["not_written"] == []  # plots and animation were off


@pytest.mark.parametrize("cli", CLIS)
@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_a_signal_while_the_solver_iterates(cli, signum, solve_program, tmp_path):
    proc = start(cli, solve_program, ITERATING, tmp_path, plots=True)
    wait_for_line(proc, "iter")
    out, err, seconds = stop(proc, signum)
    meta = assert_interrupted(proc, err, seconds, tmp_path / "run", signum)
    if cli == "python":  # no post-processing after a stop: its files recorded as not written
        record = meta["postprocessing"]
        assert record["interrupted"] and record["written"] == []
        assert {"animation.gif", "frames.png"} <= set(record["not_written"])
        assert not (tmp_path / "run" / "plots").exists() and not (tmp_path / "run" / "animation.gif").exists()


@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
@pytest.mark.parametrize("moment", ["result:", "wrote the plots"])  # importing or plotting; animating
def test_a_signal_while_python_plots_or_animates(moment, signum, solve_program, tmp_path):
    proc = start("python", solve_program, QUICK, tmp_path, plots=True)
    folder = tmp_path / "run"
    wait_for_line(proc, moment)
    time.sleep(0.2)
    _, err, seconds = stop(proc, signum)
    assert proc.returncode == 3, err
    assert "Traceback" not in err and seconds < SECONDS_TO_STOP, err
    assert err.startswith("interrupted during ") and err.count("\n") == 1, err
    if moment == "wrote the plots":
        assert err.startswith("interrupted during the animation") and (folder / "plots" / "grf.png").is_file()
    meta = assert_complete(folder)
    assert meta["status"] == "maximum iterations"  # the solve itself was not interrupted
    record = meta["postprocessing"]
    assert record["interrupted"]  # not_written is empty when the steps were still being planned (imports)
    if moment == "wrote the plots":
        assert "animation.gif" in record["not_written"]
    assert all((folder / f).is_file() for f in record["written"])
    assert not any((folder / f).exists() for f in record["not_written"])
    assert not [p for p in folder.rglob("*") if ".partial" in p.name]


@pytest.mark.parametrize("cli", CLIS)
def test_a_second_signal_ends_the_run_at_once(cli, solve_program, tmp_path):
    proc = start(cli, solve_program, ITERATING, tmp_path)
    wait_for_line(proc, "iter")
    proc.send_signal(signal.SIGINT)
    proc.stderr.readline()  # the first is handled ("stop requested"): the second is no duplicate of it
    _, err, seconds = stop(proc, signal.SIGINT)
    assert proc.returncode == -signal.SIGINT, err
    assert seconds < 2 and "Traceback" not in err


@pytest.mark.parametrize("cli", CLIS)
@pytest.mark.parametrize("where", ["option", "config"])
def test_the_stop_file_stops_the_run_like_ctrl_c(cli, where, solve_program, tmp_path):
    stop_file = tmp_path / "stop"
    text = ITERATING + f'stop_file = "{stop_file}"\n' if where == "config" else ITERATING
    args = ["--stop-file", stop_file] if where == "option" else []
    proc = start(cli, solve_program, text, tmp_path, *args)
    wait_for_line(proc, "iter")
    sent = time.time()
    stop_file.write_text("")
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 3, err
    meta = json.loads((tmp_path / "run" / "result.json").read_text())
    assert meta["status"] == "interrupted" and meta["solver"]["stop_reason"] == f"stop file {stop_file}"
    assert time.time() - sent < SECONDS_TO_STOP
