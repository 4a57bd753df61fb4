"""Stance and swing of each contact: a contact is in stance while its vertical force exceeds a small share
of body weight (the contact laws are smooth, so the force is never exactly zero in swing)."""

from __future__ import annotations

import numpy as np

#: Vertical force, in body weights, above which a foot or crutch is in stance.
STANCE_THRESHOLD_BW = 0.02


def stance_intervals(
    percent, vertical_bw, threshold: float = STANCE_THRESHOLD_BW
) -> list[tuple[float, float]]:
    """The (start, end) gait-cycle percents where vertical_bw > threshold; crossings are placed by linear
    interpolation between the samples."""
    x, f = np.asarray(percent, dtype=float), np.asarray(vertical_bw, dtype=float) - threshold
    loaded = f > 0
    intervals = []
    start = x[0] if loaded[0] else None
    for k in range(1, len(x)):
        if loaded[k] == loaded[k - 1]:
            continue
        crossing = x[k - 1] + (x[k] - x[k - 1]) * f[k - 1] / (f[k - 1] - f[k])
        if loaded[k]:
            start = crossing
        else:
            intervals.append((start, crossing))
            start = None
    if start is not None:
        intervals.append((start, x[-1]))
    return intervals


def contact_stances(result, threshold: float = STANCE_THRESHOLD_BW) -> dict[str, list[tuple[float, float]]]:
    """Stance intervals in gait-cycle percent per contact of a result."""
    return {
        name: stance_intervals(result.gait_cycle_percent, g["force"][:, 1] / result.body_weight_n, threshold)
        for name, g in result.grf.items()
    }
