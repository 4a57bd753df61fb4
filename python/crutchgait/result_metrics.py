"""A result's outcome numbers as one flat mapping (a study's row, a comparison's column): peak vertical
force per contact in body weights, the weight-bearing metrics and the peak joint loads (read generically
from result.json when the result has them), the objective and its terms. A result written before
result.json had `weight_bearing` gets its vertical impulses computed from grf.mot, under the same names."""

from __future__ import annotations

import numpy as np

from .results import Result

#: Units of the metrics by the start or end of their name, for tables and axis labels.
UNITS = {
    "peaks.": "BW",
    "_bw": "BW",
    "_bw_s": "BW s",
    "_percent": "%",
    "_bw_height": "BW height",
    "_n": "N",
    "_nm": "N m",
}


def result_metrics(result: Result) -> dict[str, float]:
    """Name -> value: `peaks.<contact>.vertical_bw`, `weight_bearing.<contact>.<metric>` (at least
    `impulse_bw_s`), `joint_loads.<joint>.<metric>`, `objective`, `objective_terms.<term>`."""
    meta = result.metadata
    out: dict[str, float] = {}
    for contact, peak in meta.get("peaks", {}).items():
        out[f"peaks.{contact}.vertical_bw"] = peak["vertical_bw"]
    bearing = meta.get("weight_bearing") or {
        contact: {"impulse_bw_s": impulse} for contact, impulse in vertical_impulses_bw_s(result).items()
    }
    out.update(flat_numbers(bearing, "weight_bearing"))
    out.update(flat_numbers(meta.get("joint_loads", {}).get("peaks", {}), "joint_loads"))
    out["objective"] = meta.get("objective")
    out.update(flat_numbers(meta.get("objective_terms", {}), "objective_terms"))
    return out


def vertical_impulses_bw_s(result: Result) -> dict[str, float]:
    """Per contact, the time integral of its vertical force over the cycle (trapezoidal rule) [BW s]."""
    weight = result.body_weight_n
    return {name: _trapezoid(g["force"][:, 1], result.time) / weight for name, g in result.grf.items()}


def flat_numbers(tree: dict, prefix: str) -> dict[str, float]:
    """Every number of a nested dict as `prefix.key.subkey`; other values (names, lists) left out."""
    out: dict[str, float] = {}
    for key, value in tree.items():
        name = f"{prefix}.{key}"
        if isinstance(value, dict):
            out.update(flat_numbers(value, name))
        elif isinstance(value, int | float) and not isinstance(value, bool) or value is None:
            out[name] = value
    return out


def unit_of(metric: str) -> str:
    for pattern, unit in UNITS.items():
        if metric.startswith(pattern) or metric.endswith(pattern):
            return unit
    return ""


def _trapezoid(values: np.ndarray, time: np.ndarray) -> float:
    return float(np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(time)))
