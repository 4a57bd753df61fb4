"""crutchgait: predictive simulation of crutch-assisted gait by optimal control."""

import os as _os
from pathlib import Path as _Path

# The C++ engine finds the shipped models (MTG sets, model files) here when installed.
if (_Path(__file__).parent / "models" / "mtg").is_dir():
    _os.environ.setdefault("CRUTCHGAIT_MODELS_DIR", str(_Path(__file__).parent / "models"))

from ._core import __version__  # noqa: E402
from .config import (  # noqa: E402
    Config,
    ConfigError,
    UserError,
    config_schema,
    default_config,
    load_config,
    parse_config,
)
from .models import (  # noqa: E402
    Model,
    ModelError,
    build_model,
    load_model,
    reference_model,
    reference_subjects,
)
from .results import Result, ResultError, load_result  # noqa: E402
from .solve import solve  # noqa: E402
from .study_run import sweep  # noqa: E402

__all__ = [
    "__version__",
    "Config",
    "ConfigError",
    "Model",
    "ModelError",
    "Result",
    "ResultError",
    "UserError",
    "build_model",
    "config_schema",
    "default_config",
    "load_config",
    "load_model",
    "load_result",
    "parse_config",
    "reference_model",
    "reference_subjects",
    "solve",
    "sweep",
]
