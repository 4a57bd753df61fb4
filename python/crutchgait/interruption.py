"""SIGINT and SIGTERM while Python works (the command line around the engine, post-processing): the first
raises Interrupted (a KeyboardInterrupt, whatever the signal), a second ends the process at once. The engine
handles the signals itself while it builds, solves and writes the result folder."""

from __future__ import annotations

import os
import signal
from collections.abc import Iterator
from contextlib import contextmanager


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
