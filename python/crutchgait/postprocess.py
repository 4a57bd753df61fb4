"""Post-processing of a solved result folder: the plots (PNG), the animation and the frame strip, one after
the other, in less time than the default case's solve. The figures as PDF and the one-page report are left
to `crutchgait plot` (each would add about half the plotting time). Every file appears complete or not at
all (`atomic_files`); files of these names left from an earlier run into the same folder are removed
first, so what the folder holds is this run's. When the work stops (Ctrl-C or an error) what is finished
stays, and result.json records under "postprocessing" which files were written and which were not."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from .atomic_files import update_json
from .interruption import interruption_in


class PostprocessingInterrupted(KeyboardInterrupt):
    """Ctrl-C during post-processing; `not_written` lists the planned files that were not written."""

    def __init__(self, not_written: list[str]):
        super().__init__(f"post-processing interrupted; not written: {', '.join(not_written) or 'nothing'}")
        self.not_written = not_written


@dataclass
class Output:
    """One step of post-processing: its name, the files it writes (relative to the result folder) and the
    function that writes them, which returns {file: reason} for files it skipped on purpose."""

    name: str
    files: list[str]
    write: Callable[[], dict[str, str]]


@dataclass
class Record:
    """What post-processing did, as written into result.json."""

    written: list[str] = field(default_factory=list)
    not_written: list[str] = field(default_factory=list)
    skipped: dict[str, str] = field(default_factory=dict)
    seconds: dict[str, float] = field(default_factory=dict)
    interrupted: bool = False
    error: str = ""

    def as_json(self) -> dict:
        return {
            "written": self.written,
            "not_written": self.not_written,
            "skipped": self.skipped,
            "seconds": self.seconds,
            "interrupted": self.interrupted,
            "error": self.error,
        }


def _plots(result) -> Output:
    from . import plots

    files = [f"plots/{stem}.png" for stem in plots.figure_stems([result])]

    def write():
        plots.plot_all(result, result.path / "plots", formats=("png",))
        return {}

    return Output("plots", files, write)


def _animation(result) -> Output:
    from .animation import animate

    def write():
        skipped = animate(result, result.path, formats=("gif", "mp4"))["skipped"]
        return {f"animation.{fmt}": reason for fmt, reason in skipped.items()}

    return Output("animation", ["animation.gif", "animation.mp4"], write)


def _frame_strip(result) -> Output:
    from .animation import frame_strip

    def write():
        frame_strip(result, result.path / "frames.png")
        return {}

    return Output("frame strip", ["frames.png"], write)


def planned_outputs(result, *, plots: bool = True, animation: bool = True) -> list[Output]:
    """The post-processing steps of a result in their order: plots, then the animation and frames.png."""
    outputs = [_plots(result)] if plots else []
    if animation:
        outputs += [_animation(result), _frame_strip(result)]
    return outputs


def _remove_stale(folder: Path, outputs: list[Output]):
    for output in outputs:
        for file in output.files:
            (folder / file).unlink(missing_ok=True)


def _write_record(record: Record, folder: Path, outputs: list[Output]):
    """Which planned files are in the folder (complete: each appears only when written), into result.json."""
    planned = [f for o in outputs for f in o.files]
    record.written = [f for f in planned if (folder / f).is_file()]
    record.not_written = [f for f in planned if f not in record.written]
    update_json(folder / "result.json", "postprocessing", record.as_json())


def record_not_run(result, outputs: list[Output]) -> Record:
    """Records in result.json that none of the outputs was written: the run was interrupted before them."""
    record = Record(interrupted=True)
    _write_record(record, result.path, outputs)
    return record


def postprocess(
    result,
    outputs: list[Output] | Callable[[], list[Output]],
    *,
    show: Callable[[str], None] | None = print,
) -> Record:
    """Run the outputs in order and record the outcome in result.json. `outputs` may be a planner
    (planned_outputs with its arguments), called here so that Ctrl-C while it imports the plotting modules
    is an interruption of post-processing too. Ctrl-C prints one line on stderr and raises
    PostprocessingInterrupted; another error is recorded and raised."""
    record = Record()
    current = None
    planner = outputs if callable(outputs) else None
    try:
        if planner is not None:
            outputs = []
            outputs = planner()
        _remove_stale(result.path, outputs)
        for current in outputs:
            start = time.perf_counter()
            record.skipped.update(current.write())
            record.seconds[current.name] = round(time.perf_counter() - start, 3)
            if show:
                show(f"wrote the {current.name} in {record.seconds[current.name]:.1f} s")
    except KeyboardInterrupt:
        record.interrupted = True
    except Exception as e:
        if interruption_in(e) is None:
            step = current.name if current else "planning or removing earlier files"
            record.error = f"{step}: {type(e).__name__}: {e}"
            raise
        record.interrupted = True  # Ctrl-C during an import reaches here wrapped in another exception
    finally:
        _write_record(record, result.path, outputs)
    if record.interrupted:
        unfinished = [o.name for o in outputs if o.name not in record.seconds]
        step = f"the {unfinished[0]}" if unfinished else "post-processing"
        print(
            f"interrupted during {step}: kept {len(record.written)} finished files; not written "
            f"(listed in result.json): {', '.join(record.not_written) or 'what was planned'}",
            file=sys.stderr,
        )
        raise PostprocessingInterrupted(record.not_written)
    return record
