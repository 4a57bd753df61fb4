"""A study file (docs/studies.md): a base configuration and axes of values for some of its keys; the points
are the product of the axes (or, with mode = "zip", their values side by side). Every point is a complete,
validated configuration, named after its axis values."""

from __future__ import annotations

import itertools
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

from . import _core
from .config import Config, UserError, _value, load_config, parse_config

STUDY_KEYS = ("base", "axes", "mode", "chains")
MODES = ("product", "zip")
#: Configuration keys that name files relative to their configuration file (run::withAbsoluteFiles).
FILE_KEYS = ("model.file", "guess.file")


@dataclass(frozen=True)
class Point:
    """One configuration of a study: its axis values (axis key -> value) and its folder name."""

    name: str
    values: dict


@dataclass(frozen=True)
class Study:
    source: Path
    base: Config
    axes: dict[str, list]
    mode: str
    chains: int | None  # None: as many as the workers
    points: list[Point]

    def point_config(self, point: Point) -> Config:
        """The point's configuration: the base with the point's axis values (a UserError names the axis)."""
        return _with_values(self, point.values)

    def definition(self) -> dict:
        """What makes two runs of a study the same study (a study folder holds one)."""
        return {
            "base": self.base.to_toml(),
            "axes": self.axes,
            "mode": self.mode,
            "chains": self.chains,
        }


def load_study(path: str | Path) -> Study:
    """Read and validate a study file: its keys, the base configuration and every axis value (unknown keys
    and bad values are UserErrors naming them, e.g. `axes."gait.sped"`)."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: no such study file")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise UserError(f"{path}: not valid TOML ({e})") from None
    unknown = [k for k in data if k not in STUDY_KEYS]
    if unknown:
        raise UserError(f"{path}: {unknown[0]}: unknown key; valid keys: {', '.join(STUDY_KEYS)}")
    base = _base_config(path, data)
    mode = data.get("mode", "product")
    if mode not in MODES:
        raise UserError(f"{path}: mode: value {mode!r}: expected one of {', '.join(map(repr, MODES))}")
    axes = _axes(path, data, mode)
    chains = data.get("chains")
    if chains is not None and (isinstance(chains, bool) or not isinstance(chains, int) or chains < 1):
        raise UserError(f"{path}: chains: value {chains!r}: expected a positive integer")
    study = Study(path, base, axes, mode, chains, _points(path, axes, mode))
    for key, values in axes.items():  # each value alone over the base: the error names its axis
        for value in values:
            _with_values(study, {key: value})
    return study


def _base_config(path: Path, data: dict) -> Config:
    base = data.get("base")
    if not isinstance(base, str) or not base:
        given = "missing" if base is None else f"value {base!r}"
        raise UserError(f"{path}: base: {given}: expected a configuration file")
    file = (path.parent / base).resolve()
    if not file.is_file():
        raise UserError(f"{path}: base: value {base!r}: no such configuration file ({file})")
    config = load_config(file)
    text = _core.config_with_overrides(config.to_toml(), _absolute_files(config, file.parent), str(file))
    return parse_config(text, str(file))


def _absolute_files(config: Config, base_dir: Path) -> list[str]:
    """Overrides that make the configuration's file keys absolute, so its TOML runs from any folder."""
    out = []
    for key in FILE_KEYS:
        if config[key]:
            out.append(f"{key}={_value(str((base_dir / config[key]).resolve()))}")
    return out


def _axes(path: Path, data: dict, mode: str) -> dict[str, list]:
    axes = data.get("axes")
    if not isinstance(axes, dict) or not axes:
        raise UserError(f"{path}: axes: expected a table of at least one 'key = [values]'")
    for key, values in axes.items():
        where = f'{path}: axes."{key}"'
        if isinstance(values, dict):
            raise UserError(f'{where}: a table: write the key in quotes, axes."{key}.<key>"')
        if not isinstance(values, list) or not values:
            raise UserError(f"{where}: value {values!r}: expected a non-empty list of values")
        if any(isinstance(v, dict | list) for v in values):
            raise UserError(f"{where}: value {values!r}: expected numbers, strings or booleans")
        repeated = len({_value(v) for v in values}) != len(values)
        if mode == "product" and repeated:  # with zip, repeated values are fine: a point twice is not
            raise UserError(f"{where}: value {values!r}: a value appears twice")
    return {key: list(values) for key, values in axes.items()}


def _points(path: Path, axes: dict[str, list], mode: str) -> list[Point]:
    keys = list(axes)
    if mode == "zip":
        lengths = {len(v) for v in axes.values()}
        if len(lengths) > 1:
            sizes = ", ".join(f'"{k}": {len(v)}' for k, v in axes.items())
            raise UserError(
                f'{path}: axes: mode = "zip" pairs the axes\' values: expected lists of one length ({sizes})'
            )
        combos = list(zip(*axes.values(), strict=True))
    else:
        combos = list(itertools.product(*axes.values()))
    labels = _axis_labels(keys)
    points = []
    seen: dict[str, dict] = {}
    for combo in combos:
        values = dict(zip(keys, combo, strict=True))
        name = "__".join(f"{labels[k]}_{_safe(v)}" for k, v in values.items())
        if name in seen:
            raise UserError(f"{path}: axes: the points {seen[name]} and {values} share the name '{name}'")
        seen[name] = values
        points.append(Point(name, values))
    return points


def _axis_labels(keys: list[str]) -> dict[str, str]:
    """An axis's name in folder names: its last key ('knee_extension_r'), the whole key if two share it."""
    last = {k: k.rsplit(".", 1)[-1] for k in keys}
    counts = {name: list(last.values()).count(name) for name in last.values()}
    return {k: (last[k] if counts[last[k]] == 1 else k.replace(".", "-")) for k in keys}


def _safe(value) -> str:
    text = _value(value).strip('"') if isinstance(value, str) else _value(value)
    return re.sub(r"[^A-Za-z0-9.+-]", "-", text)


def _with_values(study: Study, values: dict) -> Config:
    config = study.base
    for key, value in values.items():
        if key in FILE_KEYS and isinstance(value, str) and value:  # a file named in the study file
            value = str((study.source.parent / value).resolve())
        try:
            text = _core.config_with_overrides(config.to_toml(), [f"{key}={_value(value)}"], config.source)
        except UserError as e:
            message = str(e).removeprefix("--set: ").removeprefix(f"{key}: ")
            raise UserError(f'{study.source}: axes."{key}": {message}') from None
        config = parse_config(text, config.source)
    return config
