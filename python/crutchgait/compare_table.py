"""The numeric side of `crutchgait compare`: every result's metrics (`result_metrics`: peak and impulse of
the vertical force per contact, weight bearing, joint loads, objective terms) beside the first result's,
and each one's difference from the first. Written as compare.csv and printed as an aligned table."""

from __future__ import annotations

from pathlib import Path

from .csv_tables import write_csv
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
    return write_csv(path, list(rows[0]), rows)


def format_comparison(rows: list[dict]) -> str:
    """The table as aligned text, numbers to 4 significant digits."""
    columns = list(rows[0])
    cells = [columns] + [[_cell(r[c]) for c in columns] for r in rows]
    widths = [max(len(line[i]) for line in cells) for i in range(len(columns))]
    lines = []
    for line in cells:  # names left-aligned, numbers right-aligned
        pairs = enumerate(zip(line, widths, strict=True))
        padded = [cell.ljust(w) if i < 2 else cell.rjust(w) for i, (cell, w) in pairs]
        lines.append("  ".join(padded).rstrip())
    return "\n".join(lines) + "\n"


def _cell(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)
