"""crutchgait: predictive simulation of crutch-assisted gait by optimal control."""

from ._core import __version__
from .config import Config, ConfigError, config_schema, default_config, load_config, parse_config
from .models import Model, ModelError, build_model, load_model, reference_model, reference_subjects
from .results import Result, ResultError, load_result

__all__ = [
    "__version__",
    "Config",
    "ConfigError",
    "Model",
    "ModelError",
    "Result",
    "ResultError",
    "build_model",
    "config_schema",
    "default_config",
    "load_config",
    "load_model",
    "load_result",
    "parse_config",
    "reference_model",
    "reference_subjects",
]
