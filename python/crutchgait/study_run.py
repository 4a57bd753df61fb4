"""Running a study (docs/studies.md): every point validated first, then solved in continuation order
(`study_plan`), each in its own process (`study_point`), on local worker threads or on a Dask cluster,
into STUDY/points/NAME; then the table (`study_table`) and the study's figures (`study_plots`).

Re-running a study skips its finished points. Ctrl-C (or SIGTERM) stops the points being solved (through
the study's stop file, which every point's solver watches, locally or on any machine), keeps every finished
point, writes the table of what is done and raises the interruption."""

from __future__ import annotations

import concurrent.futures
import json
import multiprocessing
import os
import shutil
import socket
from collections.abc import Callable
from pathlib import Path

from . import _core
from .atomic_files import write_text_atomically
from .config import UserError, _value
from .study import Point, Study, load_study
from .study_plan import Plan, continuation_plan
from .study_point import config_file, is_finished, point_folder, solve_point
from .study_progress import StudyProgress
from .study_table import columns_of, study_rows, write_study_table

STOP_FILE = ".stop"
LOCK_FILE = ".crutchgait-study"
DEFINITION_FILE = "study_definition.json"


def sweep(
    study: str | Path,
    output: str | Path,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
    plots: bool = True,
):
    """Solve every point of the study file `study` into the folder `output` and return its table as a
    pandas DataFrame (one row per point; also written as study.csv and study.json). `workers` local
    processes at a time (default: the number of cores), or the workers of the Dask scheduler at `scheduler`
    ("tcp://host:8786"; they need crutchgait and `output` on a shared filesystem)."""
    import pandas

    definition = load_study(study)
    out = Path(output).resolve()
    if out.exists() and not out.is_dir():
        raise UserError(f"output: value '{output}': expected a folder (it is a file)")
    if workers is not None and workers < 1:
        raise UserError(f"workers: value {workers}: expected a positive integer")
    out.mkdir(parents=True, exist_ok=True)
    with _StudyLock(out):
        rows = _run_study(definition, out, workers or os.cpu_count() or 1, scheduler, progress, plots)
    return pandas.DataFrame(rows, columns=columns_of(rows))


def _run_study(study: Study, out: Path, workers: int, scheduler, progress: bool, plots: bool) -> list[dict]:
    _claim(study, out)
    todo = [p for p in study.points if not is_finished(out, p.name)]
    say = StudyProgress(len(study.points), len(study.points) - len(todo), progress)
    say.say(f"study {study.source}: {len(study.points)} points, {len(todo)} to solve, in {out}")
    _write_point_configs(study, out, todo, workers, say.say)
    unfinished: dict[str, str] = {}
    try:
        if todo:
            with _executor(scheduler, workers) as executor:
                chains = study.chains or executor.slots
                plan = continuation_plan(study.points, study.axes, chains, study.mode)
                _solve_points(plan, todo, executor, out, say, unfinished)
    finally:
        (out / STOP_FILE).unlink(missing_ok=True)
        shutil.rmtree(out / ".partial", ignore_errors=True)
        rows = study_rows(study, out, unfinished)
        write_study_table(rows, study, out)
    if plots:
        from .study_plots import plot_study

        plot_study(rows, study, out)
    say.say(f"wrote {out / 'study.csv'} and {out / 'study.json'}")
    return rows


def _claim(study: Study, out: Path) -> None:
    """The folder holds this study or none; leftovers of a killed run (partial folders, a stop file) go."""
    file = out / DEFINITION_FILE
    definition = study.definition()
    del definition["chains"]  # another chain count continues the same study
    if file.is_file() and json.loads(file.read_text()) != definition:
        raise UserError(
            f"output: value '{out}': the folder holds another study (its {DEFINITION_FILE} has another base "
            "configuration, axes or mode): give another folder"
        )
    write_text_atomically(file, json.dumps(definition, indent=2) + "\n")
    write_text_atomically(out / "study.toml", study.source.read_text())
    (out / STOP_FILE).unlink(missing_ok=True)
    shutil.rmtree(out / ".partial", ignore_errors=True)


def _write_point_configs(study: Study, out: Path, points: list[Point], workers: int, say) -> None:
    """Every point's configuration checked as `crutchgait check` does (its files, solver options, output),
    in parallel, before any solve; then written to STUDY/configs/NAME.toml."""
    texts = {p.name: _point_toml(study, out, p) for p in points}
    base_dir = str(Path(study.base.source).parent)
    context = multiprocessing.get_context("fork")
    processes = max(1, min(workers, len(points)))
    with concurrent.futures.ProcessPoolExecutor(processes, mp_context=context) as pool:
        source = str(study.source)
        checks = {n: pool.submit(_check_point, text, source, base_dir) for n, text in texts.items()}
        warnings = set()
        for name, check in checks.items():
            try:
                warnings.update(check.result())
            except UserError as e:
                raise UserError(f"{study.source}: point {name}: {e}") from None
    for warning in sorted(warnings):
        say(f"warning: {warning}")
    for name, text in texts.items():
        file = config_file(out, name)
        file.parent.mkdir(parents=True, exist_ok=True)
        write_text_atomically(file, text)


def _point_toml(study: Study, out: Path, point: Point) -> str:
    config = study.point_config(point)
    settings = [
        f"output.folder={_value(str(point_folder(out, point.name)))}",
        f"solver.stop_file={_value(str(out / STOP_FILE))}",
    ]
    return _core.config_with_overrides(config.to_toml(), settings, config.source)


def _check_point(text: str, source: str, base_dir: str) -> list[str]:
    return list(_core.check_config(text, source, base_dir))


def _solve_points(plan: Plan, todo: list[Point], executor, out: Path, say, unfinished: dict) -> None:
    """Each chain's points one after the other, the chains side by side; on Ctrl-C the running points stop
    through the stop file and the interruption is raised once they have."""
    succeeded = {p.name: _succeeded(out, p.name) for c in plan.chains for p in c if is_finished(out, p.name)}
    waiting = [[p for p in chain if p in todo] for chain in plan.chains]
    running: dict = {}
    try:
        while True:
            for chain in waiting:
                if chain and not any(p in chain for p in running.values()):
                    point = chain[0]
                    warm = plan.neighbours(point, lambda n: succeeded.get(n, False))
                    running[executor.submit(solve_point, str(out), point.name, warm)] = point
            if not running:
                return
            for future in executor.wait_any(list(running)):
                point = running.pop(future)
                _take(point, future, waiting, succeeded, unfinished, out, say)
    except KeyboardInterrupt:
        (out / STOP_FILE).touch()
        say.say(f"stopping: waiting for the {len(running)} points being solved to stop")
        for future in executor.wait_all(list(running)):
            _take(running.pop(future), future, waiting, succeeded, unfinished, out, say)
        raise


def _take(point: Point, future, waiting, succeeded: dict, unfinished: dict, out: Path, say) -> None:
    for chain in waiting:
        if point in chain:
            chain.remove(point)
    try:
        outcome = future.result()
    except Exception as e:  # a Dask task whose workers all died, say: the point stays to solve
        outcome = {"outcome": "failed", "detail": f"{type(e).__name__}: {e}"}
    if outcome["outcome"] == "finished":
        succeeded[point.name] = _succeeded(out, point.name)
        record = json.loads((point_folder(out, point.name) / "study_point.json").read_text())
        start = record["start"] + (f" from {record['warm_start_from']}" if record["warm_start_from"] else "")
        result = json.loads((point_folder(out, point.name) / "result.json").read_text())
        say.point_done(f"{point.name}: {result['status']}, {result['iterations']} iterations ({start})")
    else:
        unfinished[point.name] = f"{outcome['outcome']}: {outcome['detail']}"
        say.say(f"{point.name}: {unfinished[point.name]}")


def _succeeded(out: Path, name: str) -> bool:
    return bool(json.loads((point_folder(out, name) / "result.json").read_text())["success"])


def _executor(scheduler: str | None, workers: int):
    return _DaskExecutor(scheduler) if scheduler else _LocalExecutor(workers)


class _LocalExecutor:
    """Worker threads, each waiting on its point's solve process."""

    def __init__(self, workers: int):
        self.slots = workers
        self._pool = concurrent.futures.ThreadPoolExecutor(workers)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._pool.shutdown(wait=True, cancel_futures=True)

    def submit(self, function: Callable, *args):
        return self._pool.submit(function, *args)

    def wait_any(self, futures: list) -> set:
        return concurrent.futures.wait(futures, return_when=concurrent.futures.FIRST_COMPLETED).done

    def wait_all(self, futures: list) -> set:
        return concurrent.futures.wait(futures).done


class _DaskExecutor:
    """The workers of a Dask scheduler (dask.distributed); the same tasks as local ones."""

    def __init__(self, address: str):
        import distributed

        self._distributed = distributed
        try:
            self._client = distributed.Client(address, timeout=30)
        except (OSError, TimeoutError) as e:
            raise UserError(f"--scheduler: value '{address}': no Dask scheduler answers ({e})") from None
        workers = self._client.scheduler_info(n_workers=-1)["workers"].values()
        self.slots = max(1, sum(w.get("nthreads", 1) for w in workers))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._client.close()

    def submit(self, function: Callable, *args):
        return self._client.submit(function, *args, pure=False)

    def wait_any(self, futures: list) -> set:
        return self._distributed.wait(futures, return_when="FIRST_COMPLETED").done

    def wait_all(self, futures: list) -> set:
        return self._distributed.wait(futures).done


class _StudyLock:
    """One run of a study folder at a time: STUDY/.crutchgait-study holds the running one's host and process
    id; a lock whose process is gone (a killed run) is taken over."""

    def __init__(self, folder: Path):
        self.file = folder / LOCK_FILE
        self.owner = f"{socket.gethostname()} {os.getpid()}"

    def __enter__(self):
        try:
            descriptor = os.open(self.file, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
        except FileExistsError:
            if self._holder_alive():
                raise UserError(
                    f"output: value '{self.file.parent}': another study run "
                    f"({self.file.read_text().strip()}) is writing this folder"
                ) from None
            descriptor = os.open(self.file, os.O_CREAT | os.O_TRUNC | os.O_WRONLY)
        os.write(descriptor, self.owner.encode())
        os.close(descriptor)
        return self

    def __exit__(self, *exc):
        self.file.unlink(missing_ok=True)

    def _holder_alive(self) -> bool:
        host, _, pid = self.file.read_text().strip().partition(" ")
        if host != socket.gethostname() or not pid.isdigit():
            return True  # another machine's run: it cannot be checked, so it is respected
        try:
            os.kill(int(pid), 0)
        except ProcessLookupError:
            return False
        except PermissionError:
            pass
        return True
