"""Values of a result between its samples, from the collocation polynomials.

A result is sampled at the state nodes of a Legendre-Gauss-Radau mesh: each interval holds `degree` nodes
(its start and its collocation points) and shares its end node with the next interval, so the samples come
in groups of degree + 1 whose normalised times are the LGR support points. Through each group passes the
state polynomial of that interval; `SampleInterpolator` evaluates it at any time. Samples laid out
otherwise (a result not written by the collocation, e.g. a uniformly sampled one) are interpolated linearly,
and `SampleInterpolator.method` says which of the two it does."""

from __future__ import annotations

import numpy as np
from numpy.polynomial import legendre

#: Largest gap between a sample's normalised time and its LGR support point that still counts as that point.
SUPPORT_TOLERANCE = 1e-6


def lgr_support(degree: int) -> np.ndarray:
    """The degree + 1 support points of one interval on [0, 1]: 0, the interior collocation points, 1.

    The collocation points are the roots of P_{degree-1} + P_degree on [-1, 1] (the first is -1)."""
    if degree < 1:
        raise ValueError(f"lgr_support: degree {degree}: expected at least 1")
    coefficients = np.zeros(degree + 1)
    coefficients[degree - 1 :] = 1.0
    roots = np.sort(legendre.legroots(coefficients).real)
    return np.append(0.5 * (roots + 1.0), 1.0)


def _lagrange_basis(nodes: np.ndarray, at: np.ndarray) -> np.ndarray:
    """(len(at), len(nodes)): the Lagrange basis polynomials of `nodes` evaluated at `at`."""
    basis = np.ones((len(at), len(nodes)))
    for j, xj in enumerate(nodes):
        for k, xk in enumerate(nodes):
            if k != j:
                basis[:, j] *= (at - xk) / (xj - xk)
    return basis


def collocation_groups(time: np.ndarray, degree: int) -> list[np.ndarray] | None:
    """The sample indices of each mesh interval (degree + 1 each, neighbours sharing one), or None when the
    samples are not laid out as LGR state nodes of that degree."""
    time = np.asarray(time, dtype=float)
    if degree < 1 or len(time) < degree + 1 or (len(time) - 1) % degree:
        return None
    support = lgr_support(degree)
    groups = []
    for start in range(0, len(time) - 1, degree):
        index = np.arange(start, start + degree + 1)
        t = time[index]
        span = t[-1] - t[0]
        if span <= 0 or np.max(np.abs((t - t[0]) / span - support)) > SUPPORT_TOLERANCE:
            return None
        groups.append(index)
    return groups


class SampleInterpolator:
    """Evaluates sampled trajectories of one result at other times (within the sampled span)."""

    def __init__(self, time, degree: int | None):
        self.time = np.asarray(time, dtype=float)
        self.groups = collocation_groups(self.time, degree) if degree else None
        self.method = "collocation" if self.groups is not None else "linear"

    def __call__(self, values, at) -> np.ndarray:
        """`values` (samples, ...) at the times `at` (m,): an (m, ...) array."""
        values = np.asarray(values, dtype=float)
        at = np.clip(np.asarray(at, dtype=float), self.time[0], self.time[-1])
        flat = values.reshape(len(self.time), -1)
        if self.groups is None:
            out = np.column_stack([np.interp(at, self.time, column) for column in flat.T])
        else:
            out = self._polynomials(flat, at)
        return out.reshape((len(at), *values.shape[1:]))

    def _polynomials(self, flat: np.ndarray, at: np.ndarray) -> np.ndarray:
        starts = np.array([self.time[g[0]] for g in self.groups])
        interval = np.clip(np.searchsorted(starts, at, side="right") - 1, 0, len(self.groups) - 1)
        out = np.empty((len(at), flat.shape[1]))
        for k in np.unique(interval):
            rows = interval == k
            nodes = self.time[self.groups[k]]
            out[rows] = _lagrange_basis(nodes, at[rows]) @ flat[self.groups[k]]
        return out


def interpolator(result) -> SampleInterpolator:
    """The interpolator of a result's samples, with the collocation degree of its configuration."""
    degree = result.metadata.get("config", {}).get("mesh", {}).get("degree")
    return SampleInterpolator(result.time, int(degree) if isinstance(degree, int) else None)
