"""Tables of rows (dicts) as CSV files, written atomically: numbers in the shortest form that reads back to
the same double, None (no value) as an empty cell."""

from __future__ import annotations

import csv
import io
from pathlib import Path

from .atomic_files import write_text_atomically


def write_csv(path: Path, columns: list[str], rows: list[dict]) -> Path:
    text = io.StringIO()
    writer = csv.DictWriter(text, columns, lineterminator="\n")
    writer.writeheader()
    writer.writerows({k: _cell(row.get(k)) for k in columns} for row in rows)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomically(path, text.getvalue())
    return path


def _cell(value):
    if value is None:
        return ""
    return repr(value) if isinstance(value, float) else value
