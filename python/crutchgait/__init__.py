"""crutchgait: predictive simulation of crutch-assisted gait by optimal control."""

from ._core import __version__
from .models import Model, ModelError, build_model, load_model, reference_model, reference_subjects

__all__ = [
    "__version__",
    "Model",
    "ModelError",
    "build_model",
    "load_model",
    "reference_model",
    "reference_subjects",
]
