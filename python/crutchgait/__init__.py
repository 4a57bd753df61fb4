"""crutchgait: predictive simulation of crutch-assisted gait by optimal control."""

from ._core import __version__

__all__ = ["__version__"]
