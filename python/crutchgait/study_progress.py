"""A study's progress on stderr: one line per finished point with the points done, the time elapsed and an
estimate of the time left (the mean time per point of this run so far, over the points left)."""

from __future__ import annotations

import sys
import time


class StudyProgress:
    def __init__(self, total: int, done: int, enabled: bool = True, stream=None):
        self.total = total
        self.done = done
        self._done_at_start = done
        self._start = time.monotonic()
        self._enabled = enabled
        self._stream = stream or sys.stderr

    def say(self, text: str) -> None:
        if self._enabled:
            print(text, file=self._stream, flush=True)

    def point_done(self, text: str) -> None:
        self.done += 1
        elapsed = time.monotonic() - self._start
        solved = self.done - self._done_at_start
        left = (self.total - self.done) * elapsed / solved
        self.say(f"[{self.done}/{self.total}] {_duration(elapsed)} elapsed, ~{_duration(left)} left: {text}")


def _duration(seconds: float) -> str:
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"
