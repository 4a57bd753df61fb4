"""SIGINT and SIGTERM while Python works on a result folder (plots, animation): the step that was running is
undone (its files removed, so no half-written GIF is left), and result.json records the run as interrupted
with what was not written. The engine handles the signals itself while it solves and writes the folder."""

from __future__ import annotations

import json
import os
import signal
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path


class Interrupted(KeyboardInterrupt):
    """A stop requested by a signal; `signal_name` is "SIGINT" or "SIGTERM"."""

    def __init__(self, signal_name: str = "SIGINT"):
        super().__init__(signal_name)
        self.signal_name = signal_name


@contextmanager
def stop_on_signals() -> Iterator[None]:
    """Within it the first SIGINT or SIGTERM raises Interrupted and a second one ends the process at once,
    killed by that signal; the previous handlers come back at its end (main thread only: what the command
    line uses)."""
    seen: list[int] = []

    def handler(signum, _frame):
        if seen:
            signal.signal(signum, signal.SIG_DFL)
            os.kill(os.getpid(), signum)
            return
        seen.append(signum)
        raise Interrupted(signal.Signals(signum).name)

    previous = {signum: signal.signal(signum, handler) for signum in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for signum, old in previous.items():
            signal.signal(signum, old)


def interruption_in(error: BaseException) -> KeyboardInterrupt | None:
    """The KeyboardInterrupt (or Interrupted) that `error` is or was caused by: a signal during an import
    can reach the caller wrapped in another exception (Python 3.11 wraps one raised in __set_name__ in a
    RuntimeError)."""
    seen = set()
    while error is not None and id(error) not in seen:
        if isinstance(error, KeyboardInterrupt):
            return error
        seen.add(id(error))
        error = error.__cause__ or error.__context__
    return None


def signal_name(error: KeyboardInterrupt) -> str:
    return error.signal_name if isinstance(error, Interrupted) else "SIGINT"


def record_interruption(
    folder: str | Path, not_written: Sequence[str], stopped_by: str | None = None
) -> None:
    """Adds `not_written` to result.json's "not_written"; with `stopped_by` (a signal after the engine ended),
    also marks the run interrupted, keeping its earlier status in the solver's stop reason. result.json is
    replaced by a rename: it is never half-written."""
    path = Path(folder) / "result.json"
    meta = json.loads(path.read_text())
    if stopped_by and meta["status"] != "interrupted":
        meta["solver"]["stop_reason"] = f"{stopped_by} after the solve ended ({meta['status']})"
        meta["status"] = "interrupted"
        meta["success"] = False
    meta["not_written"] = [*meta.get("not_written", []), *not_written]
    partial = path.with_name(".result.json.partial")
    partial.write_text(json.dumps(meta, indent=2) + "\n")
    os.replace(partial, path)


def _entries(folder: Path) -> set[Path]:
    return set(folder.rglob("*"))


def _remove_new(folder: Path, before: set[Path]) -> None:
    """Removes what appeared in `folder` since `before` (deepest first, so folders are empty by then)."""
    for path in sorted(_entries(folder) - before, key=lambda p: len(p.parts), reverse=True):
        if path.is_dir() and not path.is_symlink():
            path.rmdir()
        else:
            path.unlink(missing_ok=True)


def run_steps(folder: str | Path, steps: Sequence[tuple[str, Callable[[], object]]]) -> str | None:
    """Runs the named steps in order, each writing into `folder`. A signal during one removes what that step
    had written, records it and every later step as not written, and returns the signal's name (None when
    all ran)."""
    folder = Path(folder)
    for k, (_name, step) in enumerate(steps):
        before = _entries(folder)
        try:
            step()
        except BaseException as e:
            stop = interruption_in(e)
            if stop is None:
                raise
            _remove_new(folder, before)
            stopped_by = signal_name(stop)
            record_interruption(folder, [name for name, _ in steps[k:]], stopped_by)
            return stopped_by
    return None
