"""Files that appear complete or not at all: written under a temporary name in the same folder, renamed
over the final name when complete (a rename within a folder is atomic), removed when writing fails or is
interrupted."""

from __future__ import annotations

import contextlib
import json
import os
from pathlib import Path


def partial_path(path: str | Path) -> Path:
    """The temporary name of `path` while it is written: hidden, same folder, same extension (so writers
    that pick the format by extension still do): plots/grf.png -> plots/.grf.partial.png."""
    path = Path(path)
    return path.with_name(f".{path.stem}.partial{path.suffix}")


def replace_partial(partial: Path, path: Path):
    os.replace(partial, path)


@contextlib.contextmanager
def written_atomically(path: str | Path):
    """Yields the temporary path to write; renames it to `path` when the block completes, removes it when
    the block raises."""
    partial = partial_path(path)
    try:
        yield partial
        replace_partial(partial, Path(path))
    finally:
        partial.unlink(missing_ok=True)


def write_text_atomically(path: str | Path, text: str):
    with written_atomically(path) as partial:
        partial.write_text(text)


def update_json(path: str | Path, key: str, value):
    """Set one top-level key of a JSON file, rewriting it atomically."""
    data = json.loads(Path(path).read_text())
    data[key] = value
    write_text_atomically(path, json.dumps(data, indent=2) + "\n")
