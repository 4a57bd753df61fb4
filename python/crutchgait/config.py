"""Run configurations: the same TOML files and the same validator (in C++) as the crutchgait-solve program.
A Config is a validated, complete configuration (every key, defaults filled in) read by section:
`config.gait.stride`, `config["solver.tolerance"]`."""

from __future__ import annotations

import tomllib
from pathlib import Path
from types import MappingProxyType

from . import _core

UserError = _core.UserError
ConfigError = UserError  # the name of UserError before every layer used it


class _Section:
    """Read-only attribute view of one table of the configuration."""

    def __init__(self, name: str, values: dict):
        self._name = name
        self._values = MappingProxyType(values)

    def __getattr__(self, key: str):
        try:
            return self._values[key]
        except KeyError:
            raise AttributeError(f"configuration section [{self._name}] has no key '{key}'") from None

    def __getitem__(self, key: str):
        return self._values[key]

    def keys(self):
        return self._values.keys()

    def __repr__(self) -> str:
        return f"[{self._name}] " + ", ".join(f"{k} = {v!r}" for k, v in self._values.items())


class Config:
    """A validated crutch-gait configuration."""

    def __init__(self, normalized_toml: str, source: str = "<python>"):
        self._toml = normalized_toml
        self.source = source
        self._data = tomllib.loads(normalized_toml)

    def __getattr__(self, section: str) -> _Section:
        data = self.__dict__.get("_data", {})
        if section in data:
            return _Section(section, data[section])
        raise AttributeError(f"configuration has no section [{section}] (sections: {', '.join(data)})")

    def __getitem__(self, path: str):
        """A value by its key path, e.g. config['gait.stride']."""
        section, _, key = path.partition(".")
        try:
            return self._data[section][key]
        except KeyError:
            raise KeyError(f"no configuration key '{path}'") from None

    @property
    def sections(self) -> list[str]:
        return list(self._data)

    def as_dict(self) -> dict:
        """Every key with its value, as nested dicts (a copy)."""
        return tomllib.loads(self._toml)

    def to_toml(self) -> str:
        """The complete configuration as TOML; running it gives the same simulation."""
        return self._toml

    def save(self, path: str | Path) -> None:
        Path(path).write_text(self._toml)

    def with_changes(self, changes: dict) -> Config:
        """A new validated configuration with some keys changed: {'gait.stride': 1.2, ...}."""
        data = self.as_dict()
        if "patient.file" in changes or "patient" in changes:
            raise UserError(
                f"{self.source}: patient.file: a patient file is read with the configuration file that names "
                "it; set patient.file there, or change the patient's keys themselves"
            )
        for path, value in changes.items():
            section, _, key = path.partition(".")
            if not key:
                raise UserError(f"<python>: {path}: expected a key path 'section.key'")
            data.setdefault(section, {})[key] = value
        return parse_config(_to_toml(data), source=f"{self.source} (changed)")

    def summary(self) -> str:
        """One line: subject, dimension, pattern, actuation, stride and speed, mesh, output folder."""
        d = self._data
        model = d["model"]
        subject = model["file"] or (
            model["subject"]
            if model["subject"] != "custom"
            else f"custom {model['height']} m {model['mass']} kg {model['sex']}"
        )
        dimension = f" {model['dimension']}" if "dimension" in model else ""  # a model file decides it
        g = d["gait"]
        return (
            f"{subject}{dimension}, {g['pattern']} (injured {g['injured_side']}), "
            f"{d['actuation']['type']}, stride {g['stride']} m at {g['speed']} m/s, "
            f"mesh {d['mesh']['intervals']} x {d['mesh']['degree']}, output {d['output']['folder']}"
        )

    def __repr__(self) -> str:
        return f"<crutchgait.Config from {self.source}: {self.summary()}>"


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int | float):
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }"
    raise UserError(f"<python>: value {v!r}: expected a string, number, boolean or table")


def _key(k: str) -> str:
    return k if k.replace("_", "").replace("-", "").isalnum() else _value(k)


def _to_toml(data: dict) -> str:
    lines = []
    for section, values in data.items():
        lines.append(f"[{section}]")
        lines += [f"{_key(k)} = {_value(v)}" for k, v in values.items()]
    return "\n".join(lines) + "\n"


def parse_config(text: str, source: str = "<python>") -> Config:
    """Validate configuration TOML text; a UserError names the key, the value and what was expected."""
    return Config(_core.parse_config(text, source), source)


def load_config(path: str | Path) -> Config:
    """Read and validate a configuration file (a missing file is a UserError too)."""
    return Config(_core.read_config(str(path)), str(path))


def default_config() -> Config:
    return Config(_core.default_config_toml(), "<defaults>")


def config_schema() -> list[dict]:
    """Every key of the file format: path, type, default, expected, doc."""
    return list(_core.config_schema())
