"""Models: the shipped reference subjects, subjects built from height/mass/sex, and model files."""

from __future__ import annotations

from pathlib import Path

from . import _core

Model = _core.Model
ModelError = _core.ModelError


def reference_subjects() -> list[str]:
    """Names of the shipped reference subjects (e.g. 'female_160cm_60kg')."""
    return list(_core.reference_subject_names())


def build_model(
    height: float,
    mass: float,
    sex: str = "female",
    dimension: str = "2d",
    *,
    crutch_length: float = 0.0,
    crutch_mass: float = 0.5,
    name: str = "subject",
) -> Model:
    """A crutch-gait model of a subject from height [m], mass [kg] and sex (de Leva 1996 segments).

    dimension: '2d', '2.5d' or '3d'. crutch_length: handgrip-to-tip [m], 0 = default from height.
    """
    return _core.build_model(height, mass, sex, dimension, crutch_length, crutch_mass, name)


def reference_model(subject: str = "female_160cm_60kg", dimension: str = "2d") -> Model:
    """The model of a shipped reference subject."""
    return _core.reference_model(subject, dimension)


def load_model(path: str | Path) -> Model:
    """A model from a TOML model file (see docs/model_format.md)."""
    return _core.load_model(str(path))
