"""Solving a configuration: the C++ engine builds, solves and writes the result folder; then the plots and
the animation are added (unless the configuration turns them off; `postprocess`)."""

from __future__ import annotations

import threading
from collections.abc import Callable
from pathlib import Path

from . import _core
from .config import Config, load_config, parse_config
from .postprocess import planned_outputs, postprocess
from .results import Result, load_result

# One solve at a time per process: the engine's derivative taping (CppAD) and the linear solver (MUMPS) keep
# process-wide state, and two solves from two threads crashed the interpreter. Parallel runs use processes.
_SOLVE_LOCK = threading.Lock()


def _print_at_once(line: str):
    print(line, flush=True)


def _as_config(config) -> Config:
    if isinstance(config, Config):
        return config
    text = str(config)
    if "\n" in text or "=" in text:
        return parse_config(text)
    path = Path(text)
    # A past run re-runs exactly from its folder or its result.json: the config.toml written next to them.
    if path.is_dir():
        path = path / "config.toml"
    elif path.suffix == ".json":
        path = path.parent / "config.toml"
    return load_config(path)


def solve(
    config,
    output: str | Path | None = None,
    *,
    overwrite: bool = False,
    progress: bool = True,
    plots: bool | None = None,
    animation: bool | None = None,
    on_solved: Callable[[Result], None] | None = None,
) -> Result:
    """Solve a configuration (a Config, a file path, or TOML text) and return its result.

    The result folder is `output` (default: the configuration's output.folder); an existing, non-empty one
    is never replaced unless `overwrite` (a numbered sibling is made instead). A failed or interrupted
    solve still writes its result, with its status: check `result.success` and `result.status`. Solves
    from several threads of one process run one after the other; run processes for parallel solves.
    `on_solved(result)` is called as soon as the solve's folder is read, before any post-processing (the
    CLI prints its summary there). Ctrl-C during post-processing keeps the finished files, records the
    others in result.json and raises `postprocess.PostprocessingInterrupted` (a KeyboardInterrupt).
    """
    cfg = _as_config(config)
    source = Path(cfg.source)
    base_dir = str(source.parent) if source.is_file() else "."
    with _SOLVE_LOCK:
        summary = _core.solve_config(
            cfg.to_toml(), cfg.source, base_dir, "" if output is None else str(output), overwrite, progress
        )
    result = load_result(summary["folder"])
    if on_solved is not None:
        on_solved(result)
    outputs = planned_outputs(
        result,
        plots=cfg.output.plots if plots is None else plots,
        animation=cfg.output.animation if animation is None else animation,
    )
    if outputs:
        postprocess(result, outputs, show=_print_at_once if progress else None)
    return result
