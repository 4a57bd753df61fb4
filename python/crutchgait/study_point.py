"""Solving one point of a study, in its own `crutchgait solve` process (the C++ solve is single-threaded,
and a process per point also isolates a crash), on whatever machine runs it: a local worker thread or a Dask
worker (the study folder on a filesystem both see).

The solve writes into a hidden folder of its own under STUDY/.partial; only a complete, uninterrupted one is
renamed to STUDY/points/NAME (a rename within a filesystem is atomic), with `study_point.json` (how it was
started) written before. So a point folder is finished or absent: a killed process, a lost machine or Ctrl-C
leave at most a hidden partial folder, removed by the next run. A warm start that is no success is retried
cold (also one that ended without a folder, unless a signal killed it); the warm attempt's complete folder
is kept in STUDY/warm_failed/NAME."""

from __future__ import annotations

import ctypes
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import uuid
from pathlib import Path

from .atomic_files import write_text_atomically

POINT_RECORD = "study_point.json"
_PR_SET_PDEATHSIG = 1


def point_folder(study_dir: Path, name: str) -> Path:
    return study_dir / "points" / name


def config_file(study_dir: Path, name: str, warm: bool = False) -> Path:
    return study_dir / "configs" / f"{name}{'.warm' if warm else ''}.toml"


def is_finished(study_dir: Path, name: str) -> bool:
    return (point_folder(study_dir, name) / POINT_RECORD).is_file()


def solve_point(study_dir: str, name: str, warm_from: str | None) -> dict:
    """Solve the point `name` (its configuration is STUDY/configs/NAME.toml), warm-started from the point
    folder of `warm_from` when given; returns {"name", "outcome": finished | interrupted | crashed, "detail"}.
    A point already finished (a Dask task run twice) is left as it is."""
    study = Path(study_dir)
    if is_finished(study, name):
        return {"name": name, "outcome": "finished", "detail": "already finished"}
    record: dict = {"point": name, "start": "cold", "warm_start_from": ""}
    if warm_from is not None:
        warm = _attempt(study, name, _warm_config(study, name, warm_from))
        if warm["outcome"] == "interrupted" or warm.get("killed"):
            return warm
        record.update(start="warm", warm_start_from=warm_from)
        if warm["outcome"] == "finished" and warm["success"]:
            return _finish(study, name, warm, record)
        record.update(
            start="cold after a failed warm start",
            warm_attempt_status=warm["detail"],
            warm_attempt_iterations=warm.get("iterations"),
        )
        if warm["outcome"] == "finished":
            _keep_failed_warm_start(study, name, warm["folder"])
    cold = _attempt(study, name, config_file(study, name))
    return cold if cold["outcome"] != "finished" else _finish(study, name, cold, record)


def _warm_config(study: Path, name: str, warm_from: str) -> Path:
    from . import _core
    from .config import _value

    cold = config_file(study, name)
    guess = point_folder(study, warm_from).resolve()
    text = _core.config_with_overrides(
        cold.read_text(), ['guess.type="solution"', f"guess.file={_value(str(guess))}"], str(cold)
    )
    warm = config_file(study, name, warm=True)
    write_text_atomically(warm, text)
    return warm


def _attempt(study: Path, name: str, config: Path) -> dict:
    """One `crutchgait solve` of `config` into a fresh partial folder; its log beside the configurations."""
    partial = study / ".partial" / f"{name}-{uuid.uuid4().hex[:12]}"
    partial.parent.mkdir(parents=True, exist_ok=True)
    log = study / "logs" / f"{config.stem}.log"
    log.parent.mkdir(parents=True, exist_ok=True)
    command = [sys.executable, "-m", "crutchgait", "solve", str(config), "-o", str(partial)]
    command += ["--no-plots", "--no-animation"]
    start = time.perf_counter()
    with open(log, "w") as stream:
        process = subprocess.Popen(
            command, stdout=stream, stderr=subprocess.STDOUT, cwd=study, preexec_fn=_death_signal()
        )
        _, exit_status, usage = os.wait4(process.pid, 0)
        process.returncode = os.waitstatus_to_exitcode(exit_status)
    out = {
        "name": name,
        "wall_time_s": time.perf_counter() - start,
        "cpu_time_s": usage.ru_utime + usage.ru_stime,
        "peak_memory_mb": usage.ru_maxrss / 1024,  # kB on Linux
    }
    result_file = partial / "result.json"
    if not result_file.is_file():
        shutil.rmtree(partial, ignore_errors=True)
        code = process.returncode
        why = f"killed by {signal.Signals(-code).name}" if code < 0 else f"exit code {code}"
        return {**out, "outcome": "crashed", "killed": code < 0, "detail": f"no result ({why}; log {log})"}
    result = json.loads(result_file.read_text())
    if result["status"] == "interrupted":
        shutil.rmtree(partial, ignore_errors=True)
        return {**out, "outcome": "interrupted", "detail": result["solver"].get("stop_reason", "")}
    return {
        **out,
        "outcome": "finished",
        "folder": partial,
        "success": bool(result["success"]),
        "status": result["status"],
        "iterations": result["iterations"],
        "detail": result["status"],
    }


def _death_signal():
    """What the child runs before its program: ask for SIGKILL when the thread that started it ends (a
    killed worker takes its solve along, so no orphan writes on after a retry began elsewhere); Linux only,
    None elsewhere. The function is looked up here, in the parent: the child only calls it (no loading
    between fork and exec, where another thread may hold the loader's lock)."""
    try:
        prctl = ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None
    return lambda: prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)


def _keep_failed_warm_start(study: Path, name: str, folder: Path) -> None:
    kept = study / "warm_failed" / name
    kept.parent.mkdir(parents=True, exist_ok=True)
    shutil.rmtree(kept, ignore_errors=True)
    os.rename(folder, kept)


def _finish(study: Path, name: str, attempt: dict, record: dict) -> dict:
    """Record how the point started, then move its folder into place (atomic: all of it or nothing)."""
    folder: Path = attempt["folder"]
    record.update({k: attempt[k] for k in ("wall_time_s", "cpu_time_s", "peak_memory_mb")})
    write_text_atomically(folder / POINT_RECORD, json.dumps(record, indent=2) + "\n")
    final = point_folder(study, name)
    final.parent.mkdir(parents=True, exist_ok=True)
    try:
        os.rename(folder, final)
    except OSError:  # finished meanwhile by another run of this task: keep that one
        shutil.rmtree(folder, ignore_errors=True)
    summary = {k: attempt[k] for k in ("name", "success", "status", "iterations", "detail")}
    return {**summary, "outcome": "finished", "start": record["start"]}
