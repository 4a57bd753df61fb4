"""The numeric side of `crutchgait compare`: every result's metrics (`result_metrics`: peak and impulse of
the vertical force per contact, weight bearing, joint loads, objective terms) beside the first result's,
and each one's difference from the first. Written as compare.csv and printed as an aligned table."""

from __future__ import annotations

import csv
import io
from pathlib import Path

from .atomic_files import write_text_atomically
from .result_metrics import result_metrics, unit_of


def comparison_rows(results, labels: list[str]) -> list[dict]:
    """One row per metric of any result: metric, unit, each result's value (None where it has none) and
    `<label> - <first label>` for every result after the first."""
    metrics = [result_metrics(r) for r in results]
    names = list(dict.fromkeys(n for m in metrics for n in m))
    rows = []
    for name in names:
        row = {"metric": name, "unit": unit_of(name)}
        values = [m.get(name) for m in metrics]
        row.update(zip(labels, values, strict=True))
        for label, value in zip(labels[1:], values[1:], strict=True):
            row[f"{label} - {labels[0]}"] = None if value is None or values[0] is None else value - values[0]
        rows.append(row)
    return rows


def write_comparison(rows: list[dict], path: Path) -> Path:
    text = io.StringIO()
    writer = csv.DictWriter(text, list(rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows({k: "" if v is None else (repr(v) if isinstance(v, float) else v) for k, v in r.items()} for r in rows)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomically(path, text.getvalue())
    return path


def format_comparison(rows: list[dict]) -> str:
    """The table as aligned text, numbers to 4 significant digits."""
    columns = list(rows[0])
    cells = [columns] + [[_cell(r[c]) for c in columns] for r in rows]
    widths = [max(len(line[i]) for line in cells) for i in range(len(columns))]
    lines = ["  ".join(cell.ljust(w) if i < 2 else cell.rjust(w) for i, (cell, w) in enumerate(zip(line, widths, strict=True))) for line in cells]
    return "\n".join(line.rstrip() for line in lines) + "\n"


def _cell(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)
