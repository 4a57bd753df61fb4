"""Solving a configuration: the C++ engine builds, solves and writes the result folder; then the plots and
the animation are added (unless the configuration turns them off; `postprocess`)."""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence
from functools import partial
from pathlib import Path

from . import _core
from .config import Config, load_config, parse_config
from .postprocess import planned_outputs, postprocess, record_not_run
from .results import Result, load_result

# One solve at a time per process: the engine's derivative taping (CppAD) and the linear solver (MUMPS) keep
# process-wide state, and two solves from two threads crashed the interpreter. Parallel runs use processes.
_SOLVE_LOCK = threading.Lock()


def _print_at_once(line: str):
    print(line, flush=True)


def _is_toml_text(config) -> bool:
    """TOML text rather than a file name: a str of several lines (a Path, or a str of one line, is always a
    path, whatever characters it holds)."""
    return isinstance(config, str) and "\n" in config


def _as_config(config, overrides: Sequence[str] = ()) -> Config:
    if isinstance(config, Config):
        cfg = config
    elif _is_toml_text(config):
        cfg = parse_config(config)
    else:
        # A past run re-runs exactly from its folder or its result.json: the config.toml written next to them.
        cfg = load_config(_core.config_file_of(str(config)))
    if not overrides:
        return cfg
    return parse_config(_core.config_with_overrides(cfg.to_toml(), list(overrides), cfg.source), cfg.source)


def _base_dir(cfg: Config) -> str:
    """The folder the configuration's relative files are relative to."""
    source = Path(cfg.source)
    return str(source.parent) if source.is_file() else "."


def check(
    config, *, overrides: Sequence[str] = (), on_warning: Callable[[str], None] | None = None
) -> Config:
    """Validate a configuration (as `solve` takes it, `overrides` too) and everything a solve of it reads
    (model, MTG and guess files) and uses (Ipopt options, the linear solver, the stop file, the output
    folder), without solving; a UserError names the file, the key and what was expected. `on_warning` gets
    each warning a solve would print before it starts (a run estimated to need more than 2 GB of memory)."""
    cfg = _as_config(config, overrides)
    for warning in _core.check_config(cfg.to_toml(), cfg.source, _base_dir(cfg)):
        if on_warning is not None:
            on_warning(warning)
    return cfg


def solve(
    config,
    output: str | Path | None = None,
    *,
    overwrite: bool = False,
    progress: bool = True,
    plots: bool | None = None,
    animation: bool | None = None,
    on_solved: Callable[[Result], None] | None = None,
    stop_file: str | Path | None = None,
    overrides: Sequence[str] = (),
    progress_every: int = 10,
) -> Result:
    """Solve a configuration (a Config, a file path, or TOML text of several lines) and return its result.

    A Path, or a str of one line, is always a file path (a result folder or its result.json re-runs that
    result); TOML text is a str of several lines (or `parse_config(text)`). `overrides` are `key=value`
    settings over the configuration's (TOML values, as `--set` takes them: `"solver.max_iterations=50"`), each
    checked as a configuration key. With `progress`, a progress line every `progress_every` iterations.

    The result folder is `output` (default: the configuration's output.folder), claimed before the solve;
    an existing, non-empty one is never replaced unless `overwrite` (which empties it first; otherwise a
    numbered sibling is made). A failed or interrupted solve still writes its result, with its status:
    check `result.success` and `result.status`. SIGINT, SIGTERM or `stop_file` appearing (default: the
    configuration's solver.stop_file) while the engine works stop it: the folder is written from the
    current iterate with status "interrupted", and no post-processing follows (result.json lists its files
    as not written). Solves from several threads of one process run one after the other; run processes for
    parallel solves. `on_solved(result)` is called as soon as the solve's folder is read, before any
    post-processing (the CLI prints its summary there). Ctrl-C during post-processing keeps the finished
    files, records the others in result.json and raises `postprocess.PostprocessingInterrupted` (a
    KeyboardInterrupt).
    """
    if output is not None and not str(output):
        raise _core.UserError("output: value '': expected a folder name")
    cfg = _as_config(config, overrides)
    with _SOLVE_LOCK:
        summary = _core.solve_config(
            cfg.to_toml(),
            cfg.source,
            _base_dir(cfg),
            "" if output is None else str(output),
            overwrite,
            progress,
            "" if stop_file is None else str(stop_file),
            progress_every,
        )
    result = load_result(summary["folder"])
    if on_solved is not None:
        on_solved(result)
    wanted = {
        "plots": cfg.output.plots if plots is None else plots,
        "animation": cfg.output.animation if animation is None else animation,
    }
    if any(wanted.values()) and summary["interrupted"]:  # a stopped run ends now
        record_not_run(result, planned_outputs(result, **wanted))
    elif any(wanted.values()):
        plan = partial(planned_outputs, result, **wanted)  # planned where Ctrl-C is post-processing's
        postprocess(result, plan, show=_print_at_once if progress else None)
    return result
