"""The continuation order of a study: the points in a serpentine walk over the grid (the axis with the most
values innermost, so consecutive points differ by one small step), cut into chains solved side by side.
Within a chain each point starts from the nearest earlier point of the chain that was a success (normalized
distance on the axes), or cold when there is none. The plan depends on the points and the number of chains
only, never on timing: a study gives the same results on any number of workers or machines."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from .study import Point


@dataclass(frozen=True)
class Plan:
    chains: list[list[Point]]

    def neighbours(self, point: Point, succeeded: Callable[[str], bool]) -> str | None:
        """The nearest earlier point of `point`'s chain for which `succeeded(name)` (the latest of equally
        near ones), or None: where its warm start comes from."""
        chain = next(c for c in self.chains if point in c)
        earlier = [p for p in chain[: chain.index(point)] if succeeded(p.name)]
        if not earlier:
            return None
        return min(reversed(earlier), key=lambda p: _distance(self._coordinates, p, point)).name

    @property
    def _coordinates(self) -> dict[str, dict[str, float]]:
        return _normalized([p for chain in self.chains for p in chain])


def continuation_plan(points: list[Point], axes: dict[str, list], chains: int, mode: str) -> Plan:
    """`chains` chains (at most one per point) of the points in continuation order."""
    ordered = points if mode == "zip" else _serpentine(points, axes)
    count = max(1, min(chains, len(ordered)))
    size = len(ordered) / count
    cuts = [round(k * size) for k in range(count + 1)]
    return Plan([ordered[cuts[k] : cuts[k + 1]] for k in range(count)])


def _serpentine(points: list[Point], axes: dict[str, list]) -> list[Point]:
    """The grid walked with the axis of the most values innermost, each axis reversing its direction
    whenever an outer one steps (a boustrophedon), so every point follows one of its grid neighbours."""
    keys = sorted(axes, key=lambda k: len(axes[k]))  # outermost first; ties keep the file's order
    index = {k: {repr(v): i for i, v in enumerate(axes[k])} for k in keys}

    def walk_key(point: Point) -> tuple[int, ...]:
        out, flips = [], 0
        for k in keys:
            i = index[k][repr(point.values[k])]
            n = len(axes[k])
            position = n - 1 - i if flips % 2 else i
            out.append(position)
            flips = flips * n + position  # reversal parity follows every outer position
        return tuple(out)

    return sorted(points, key=walk_key)


def _normalized(points: list[Point]) -> dict[str, dict[str, float]]:
    """Each point's axis values in [0, 1]: numbers scaled to their axis's range, other values by index."""
    keys = list(points[0].values) if points else []
    out: dict[str, dict[str, float]] = {p.name: {} for p in points}
    for k in keys:
        values = [p.values[k] for p in points]
        numeric = all(isinstance(v, int | float) and not isinstance(v, bool) for v in values)
        if numeric:
            low, high = min(values), max(values)
            scale = {repr(v): 0.0 if high == low else (v - low) / (high - low) for v in values}
        else:
            distinct = list(dict.fromkeys(repr(v) for v in values))
            steps = max(1, len(distinct) - 1)
            scale = {v: i / steps for i, v in enumerate(distinct)}
        for p in points:
            out[p.name][k] = scale[repr(p.values[k])]
    return out


def _distance(coordinates: dict[str, dict[str, float]], a: Point, b: Point) -> float:
    return math.dist(list(coordinates[a.name].values()), list(coordinates[b.name].values()))
