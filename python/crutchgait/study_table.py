"""A study's table, one row per point, read from the point folders (so a re-run's table holds every point
solved by any run): the axis values, how the point started, status, success, iterations, solve time, peak
memory and the result's metrics (`result_metrics`). Written as STUDY/study.csv and STUDY/study.json."""

from __future__ import annotations

import json
from pathlib import Path

from .atomic_files import write_text_atomically
from .csv_tables import write_csv
from .result_metrics import result_metrics
from .results import load_result
from .study import Study
from .study_point import POINT_RECORD, point_folder

#: Columns that measure the machine, not the result: they differ between two runs of one study.
TIMING_COLUMNS = ("solve_time_s", "wall_time_s", "cpu_time_s", "peak_memory_mb")


def study_rows(study: Study, study_dir: Path, unfinished: dict[str, str] | None = None) -> list[dict]:
    """Every point's row, in the study's order; a point without a folder has status 'not solved' (or the
    reason in `unfinished`: interrupted, crashed) and no outcome."""
    rows = []
    for point in study.points:
        row = {"point": point.name, **point.values}
        folder = point_folder(study_dir, point.name)
        if (folder / POINT_RECORD).is_file():
            row.update(_solved(folder))
        else:
            row.update(status=(unfinished or {}).get(point.name, "not solved"), success=False)
        rows.append(row)
    return rows


def _solved(folder: Path) -> dict:
    result = load_result(folder)
    record = json.loads((folder / POINT_RECORD).read_text())
    meta = result.metadata
    return {
        "status": result.status,
        "success": result.success,
        "iterations": result.iterations,
        "start": record["start"],
        "warm_start_from": record["warm_start_from"],
        "warm_attempt_status": record.get("warm_attempt_status", ""),
        "warm_attempt_iterations": record.get("warm_attempt_iterations"),
        "stages": len(meta.get("stages", [])),
        "solve_time_s": meta.get("solve_time_s"),
        "wall_time_s": record["wall_time_s"],
        "cpu_time_s": record["cpu_time_s"],
        "peak_memory_mb": record["peak_memory_mb"],
        **result_metrics(result),
    }


def columns_of(rows: list[dict]) -> list[str]:
    """Every key of the rows, in the order they first appear."""
    return list(dict.fromkeys(k for row in rows for k in row))


def write_study_table(rows: list[dict], study: Study, study_dir: Path) -> None:
    columns = columns_of(rows)
    write_csv(study_dir / "study.csv", columns, rows)
    document = {
        "study": str(study.source),
        "axes": study.axes,
        "mode": study.mode,
        "columns": columns,
        "rows": rows,
    }
    write_text_atomically(study_dir / "study.json", json.dumps(document, indent=2) + "\n")
