"""Running a study for real (2D three-point MTG at 15 intervals, 2 speeds x 2 knee-extensor strengths):
locally and on a Dask cluster of two workers started here, with the same table; a re-run skips finished
points; a point's process killed mid-solve and Ctrl-C of the study lose no finished point and leave no
half-written folder, and the next run completes the study to the same table."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import crutchgait
import pandas
import psutil
import pytest
from crutchgait.compare_table import comparison_rows, format_comparison, write_comparison
from crutchgait.result_metrics import result_metrics
from crutchgait.study_table import TIMING_COLUMNS

ROOT = Path(__file__).resolve().parents[2]
STUDY = """base = "base.toml"
[axes]
"gait.speed" = [0.6, 0.65]
"actuation.weakness.knee_extension_r" = [1.0, 0.8]
"""
BASE = (ROOT / "examples" / "three_point_2d_mtg.toml").read_text().replace("intervals = 30", "intervals = 15")
POINTS = [
    "speed_0.6__knee_extension_r_1.0",
    "speed_0.6__knee_extension_r_0.8",
    "speed_0.65__knee_extension_r_0.8",
    "speed_0.65__knee_extension_r_1.0",
]  # the continuation order: two chains of two, each from a cold seed


@pytest.fixture(scope="module")
def study_file(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("study")
    (folder / "base.toml").write_text(BASE)
    (folder / "study.toml").write_text(STUDY)
    return folder / "study.toml"


@pytest.fixture(scope="module")
def local(study_file) -> tuple[Path, pandas.DataFrame]:
    out = study_file.parent / "local"
    return out, crutchgait.sweep(study_file, out, workers=2, progress=False)


def comparable(table: pandas.DataFrame) -> pandas.DataFrame:
    return table.drop(columns=list(TIMING_COLUMNS)).sort_values("point").reset_index(drop=True)


def read_table(folder: Path) -> pandas.DataFrame:
    return pandas.read_csv(folder / "study.csv")


def test_a_local_study_solves_every_point_in_continuation_order(local):
    out, table = local
    assert list(table["point"]) == [POINTS[0], POINTS[1], POINTS[3], POINTS[2]]  # the study's order
    assert table["success"].all(), table[["point", "status"]]
    rows = table.set_index("point")
    assert rows.loc[POINTS[0], "start"] == "cold" and rows.loc[POINTS[2], "start"] == "cold"
    assert rows.loc[POINTS[1], "warm_start_from"] == POINTS[0]
    assert rows.loc[POINTS[3], "warm_start_from"] == POINTS[2]
    iterations = rows["iterations"]
    assert iterations[[POINTS[1], POINTS[3]]].max() < iterations[[POINTS[0], POINTS[2]]].min()
    for contact in ("foot_r", "foot_l", "crutch_r", "crutch_l"):
        assert (rows[f"peaks.{contact}.vertical_bw"] > 0.1).all()
        assert (rows[f"weight_bearing.{contact}.impulse_bw_s"] > 0.05).all()
        peaks = rows[f"weight_bearing.{contact}.peak_bw"] - rows[f"peaks.{contact}.vertical_bw"]
        assert (peaks.abs() < 1e-9).all()
    assert "objective_terms.effort" in rows
    for name in POINTS:
        folder = out / "points" / name
        result = crutchgait.load_result(folder)
        assert result.config()["gait.speed"] == rows.loc[name, "gait.speed"]
        assert result.iterations == rows.loc[name, "iterations"]
    written = read_table(out)
    assert list(written.columns) == list(table.columns) and list(written["point"]) == list(table["point"])
    document = json.loads((out / "study.json").read_text())
    assert [r["point"] for r in document["rows"]] == list(table["point"])
    assert {p.name for p in (out / "plots").iterdir()} == {
        "outcomes_vs_gait-speed.png",
        "outcomes_vs_actuation-weakness-knee_extension_r.png",
        "grf_overlay.png",
    }
    assert not (out / ".partial").exists()


def test_compare_tabulates_the_differences_from_the_first_result(local, tmp_path):
    out, table = local
    rows = table.set_index("point")
    strong, weak = POINTS[0], POINTS[1]
    results = [crutchgait.load_result(out / "points" / name) for name in (strong, weak)]
    compared = comparison_rows(results, ["strong", "weak"])
    assert "weak - strong" in format_comparison(compared).splitlines()[0]
    write_comparison(compared, tmp_path / "compare.csv")  # what crutchgait compare writes (test_cli)
    compared = pandas.read_csv(tmp_path / "compare.csv").set_index("metric")
    for metric in (
        "peaks.foot_l.vertical_bw",
        "weight_bearing.crutch_r.impulse_bw_s",
        "objective_terms.effort",
    ):
        assert compared.loc[metric, "strong"] == rows.loc[strong, metric]
        assert compared.loc[metric, "weak - strong"] == rows.loc[weak, metric] - rows.loc[strong, metric]
    assert compared.loc["peaks.foot_l.vertical_bw", "unit"] == "BW"


def test_a_result_without_weight_bearing_gets_its_impulses_from_the_grf(local):
    result = crutchgait.load_result(local[0] / "points" / POINTS[0])
    expected = result.metadata.pop("weight_bearing")  # as a folder written before it existed
    metrics = result_metrics(result)
    for contact, bearing in expected.items():
        impulse = metrics.pop(f"weight_bearing.{contact}.impulse_bw_s")
        assert impulse == pytest.approx(bearing["impulse_bw_s"], rel=1e-12, abs=1e-15)
    assert not [name for name in metrics if name.startswith("weight_bearing.")]


def test_a_rerun_skips_the_finished_points(local, study_file):
    out, table = local
    before = {p: (out / "points" / p / "result.json").stat().st_mtime_ns for p in POINTS}
    again = crutchgait.sweep(study_file, out, workers=2, progress=False, plots=False)
    assert {p: (out / "points" / p / "result.json").stat().st_mtime_ns for p in POINTS} == before
    assert again.equals(table)


def test_another_study_in_the_same_folder_is_refused(local, tmp_path):
    out, _ = local
    other = tmp_path / "other.toml"
    base = local[0].parent / "base.toml"
    other.write_text(STUDY.replace('"base.toml"', f'"{base}"').replace("0.65", "0.7"))
    with pytest.raises(crutchgait.UserError, match="the folder holds another study"):
        crutchgait.sweep(other, out, progress=False)


@pytest.fixture
def dask_cluster(tmp_path):
    """A `dask scheduler` and two single-threaded `dask worker`s on this machine; yields its address."""
    dask = Path(sys.executable).parent / "dask"
    scheduler_file = tmp_path / "scheduler.json"
    processes = [
        subprocess.Popen(
            [dask, "scheduler", "--scheduler-file", scheduler_file, "--port", "0", "--no-dashboard"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
    ]
    try:
        deadline = time.monotonic() + 60
        while not scheduler_file.is_file() and time.monotonic() < deadline:
            time.sleep(0.2)
        for _ in range(2):
            processes.append(
                subprocess.Popen(
                    [dask, "worker", "--scheduler-file", scheduler_file, "--nthreads", "1", "--no-dashboard"],
                    stdout=subprocess.DEVNULL,
                    stderr=subprocess.DEVNULL,
                )
            )
        import distributed

        address = json.loads(scheduler_file.read_text())["address"]
        with distributed.Client(address, timeout=60) as client:
            client.wait_for_workers(2, timeout=120)
        yield address
    finally:
        for process in reversed(processes):
            process.terminate()
        for process in processes:
            process.wait(timeout=60)


def test_a_dask_cluster_gives_the_local_table(local, study_file, dask_cluster):
    out = study_file.parent / "dask"
    table = crutchgait.sweep(study_file, out, scheduler=dask_cluster, progress=False, plots=False)
    pandas.testing.assert_frame_equal(comparable(table), comparable(local[1]))

    # A worker killed while it solves a point: its solve dies with it, Dask runs the task again.
    out = study_file.parent / "dask_killed_worker"
    without_a_seed(local[0], out)
    study = sweep_process(study_file, out, "--scheduler", dask_cluster)
    solve_process_of(study, out, POINTS[0]).parent().kill()
    _, stderr = study.communicate(timeout=300)
    assert study.returncode == 0, stderr
    pandas.testing.assert_frame_equal(comparable(read_table(out)), comparable(read_table(local[0])))


def sweep_process(study_file: Path, out: Path, *where: str) -> subprocess.Popen:
    command = [sys.executable, "-m", "crutchgait", "sweep", study_file, "-o", out]
    command += where or ["--workers", "2"]
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def solve_process_of(study: subprocess.Popen, out: Path, point: str) -> psutil.Process:
    """The point's `crutchgait solve` process (started by the study or by a Dask worker), once its solver
    has iterated for a while."""
    log = out / "logs" / f"{point}.log"
    config = str(out / "configs" / f"{point}.toml")
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline:
        if log.is_file() and "\n  10 " in log.read_text():
            for process in psutil.process_iter(["cmdline"]):
                if config in (process.info["cmdline"] or []):
                    return process
        time.sleep(0.1)
    raise AssertionError(f"{point} never iterated: {study.communicate(timeout=60)}")


def without_a_seed(local: Path, out: Path) -> None:
    """`out`: the local study with the first chain's cold seed to solve again."""
    shutil.copytree(local, out)
    shutil.rmtree(out / "points" / POINTS[0])


def assert_no_half_written_folder(out: Path, missing: str) -> None:
    assert not (out / "points" / missing).exists()
    assert sorted(p.name for p in (out / "points").iterdir()) == sorted(set(POINTS) - {missing})
    assert not (out / ".partial").exists()
    for name in set(POINTS) - {missing}:
        assert (out / "points" / name / "result.json").is_file()


def test_a_killed_point_or_ctrl_c_loses_no_finished_point(local, study_file):
    """The cold seed of a chain solved again: its process killed mid-solve, then the study stopped by
    Ctrl-C mid-solve; each time the other points stay and the point has no folder; the third run completes
    the study to the first run's table."""
    out = study_file.parent / "interrupted"
    without_a_seed(local[0], out)

    study = sweep_process(study_file, out)
    solve_process_of(study, out, POINTS[0]).kill()
    _, stderr = study.communicate(timeout=300)
    assert study.returncode == 3, stderr
    assert f"{POINTS[0]}: crashed: no result (killed by SIGKILL" in stderr
    assert_no_half_written_folder(out, POINTS[0])
    assert read_table(out).set_index("point").loc[POINTS[0], "status"].startswith("crashed")

    study = sweep_process(study_file, out)
    solve_process_of(study, out, POINTS[0])
    os.kill(study.pid, signal.SIGINT)
    _, stderr = study.communicate(timeout=300)
    assert study.returncode == 3, stderr
    assert "interrupted (SIGINT)" in stderr
    assert_no_half_written_folder(out, POINTS[0])

    study = sweep_process(study_file, out)
    _, stderr = study.communicate(timeout=300)
    assert study.returncode == 0, stderr
    pandas.testing.assert_frame_equal(comparable(read_table(out)), comparable(read_table(local[0])))
