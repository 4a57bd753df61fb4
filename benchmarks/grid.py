"""The robustness grid: virtual patients and gaits away from the example matrix.

Each row is a configuration a user would write (patient, gait, actuation, model dimension, weight-bearing
cap) and nothing else: the default guess, mesh and solver settings. The rows cover speeds 0.4-1.2 m/s,
strides 0.6-1.4 m (cycle durations 0.6-2.5 s), both reference subjects and custom subjects of 1.50-1.95 m
and 45-110 kg of both sexes, both injured sides, every pattern, all three actuations, 2D and 2.5D and a few
3D models, and injured-foot caps 0.1-0.5 body weights. None of them was used to tune the solver. Rows
marked `ci` also run as tests (tests/python/test_grid.py); `benchmarks/bench_grid.py` runs them all.
"""

from __future__ import annotations

from dataclasses import dataclass

REFERENCE_FEMALE = "female_160cm_60kg"
REFERENCE_MALE = "male_185cm_80kg"
DEFAULT_INJURED_FOOT_MIN = 0.15  # body weights, the configuration default


@dataclass(frozen=True)
class GridCase:
    pattern: str
    actuation: str
    dimension: str
    subject: str | tuple[float, float, str]  # a reference subject, or (height m, mass kg, sex)
    side: str
    speed: float
    stride: float
    cap: float | None = None  # weight_bearing.injured_foot_max [BW]; None: the default
    ci: bool = False

    @property
    def name(self) -> str:
        if isinstance(self.subject, str):
            who = "F" if self.subject == REFERENCE_FEMALE else "M"
        else:
            height, mass, sex = self.subject
            who = f"{sex[0].upper()}{round(100 * height)}-{round(mass)}"
        cap = "" if self.cap is None else f"_cap{self.cap:g}"
        return (
            f"{self.pattern}_{self.actuation}_{self.dimension}_{who}_{self.side[0]}"
            f"_v{self.speed:g}_s{self.stride:g}{cap}"
        )

    def toml(self) -> str:
        lines = ["[model]", f'dimension = "{self.dimension}"']
        if isinstance(self.subject, str):
            lines.append(f'subject = "{self.subject}"')
        else:
            height, mass, sex = self.subject
            lines += ['subject = "custom"', f"height = {height}", f"mass = {mass}", f'sex = "{sex}"']
        lines += [
            "[gait]",
            f'pattern = "{self.pattern}"',
            f'injured_side = "{self.side}"',
            f"speed = {self.speed}",
            f"stride = {self.stride}",
            "[actuation]",
            f'type = "{self.actuation}"',
        ]
        if self.cap is not None:
            lines += ["[weight_bearing]", f"injured_foot_max = {self.cap}"]
            if self.cap < DEFAULT_INJURED_FOOT_MIN:
                lines.append(f"injured_foot_min = {self.cap / 2}")
        return "\n".join(lines) + "\n"


F, M = REFERENCE_FEMALE, REFERENCE_MALE
ST, TP, FP, WP = "swing-through", "three-point", "four-point", "two-point"

GRID: list[GridCase] = [
    # swing-through
    GridCase(ST, "torque_tau", "2d", F, "right", 0.4, 1.0, ci=True),
    GridCase(ST, "torque_tau", "2d", F, "right", 0.8, 1.0, ci=True),
    GridCase(ST, "torque_tau", "2d", F, "right", 1.2, 1.4),
    GridCase(ST, "torque_tau", "2d", M, "left", 0.6, 0.6, ci=True),
    GridCase(ST, "torque_tau", "2d", (1.50, 45.0, "female"), "right", 0.5, 0.8),
    GridCase(ST, "torque_tau", "2d", (1.95, 110.0, "male"), "left", 1.0, 1.3),
    GridCase(ST, "torque_tau", "2d", F, "right", 1.2, 0.8),
    GridCase(ST, "torque_jerk", "2d", F, "right", 0.6123, 1.0),
    GridCase(ST, "torque_jerk", "2d", (1.70, 70.0, "male"), "right", 0.9, 1.2),
    GridCase(ST, "mtg", "2d", F, "left", 0.7, 1.1),
    GridCase(ST, "mtg", "2d", (1.80, 95.0, "male"), "right", 0.5, 0.9),
    GridCase(ST, "mtg", "2.5d", F, "right", 0.6, 1.0),
    GridCase(ST, "torque_tau", "2.5d", M, "right", 0.8, 1.2),
    GridCase(ST, "torque_tau", "3d", F, "right", 0.6, 1.0),
    # three-point
    GridCase(TP, "torque_tau", "2d", F, "right", 0.4, 0.6, cap=0.1, ci=True),
    GridCase(TP, "torque_tau", "2d", F, "left", 0.8, 1.0, cap=0.5, ci=True),
    GridCase(TP, "torque_tau", "2d", M, "right", 1.0, 1.2, cap=0.3),
    GridCase(TP, "torque_tau", "2d", (1.55, 50.0, "female"), "left", 0.5, 0.7, cap=0.2, ci=True),
    GridCase(TP, "torque_tau", "2d", (1.90, 105.0, "male"), "right", 0.7, 1.1, cap=0.4),
    GridCase(TP, "torque_tau", "2d", F, "right", 0.4, 1.0, cap=0.3),
    GridCase(TP, "torque_jerk", "2d", F, "right", 0.6, 1.0, cap=0.3),
    GridCase(TP, "torque_jerk", "2d", (1.65, 80.0, "female"), "left", 0.9, 1.3, cap=0.25),
    GridCase(TP, "mtg", "2d", M, "left", 0.6, 0.9, cap=0.3, ci=True),
    GridCase(TP, "mtg", "2d", (1.75, 60.0, "male"), "right", 0.8, 1.0, cap=0.15),
    GridCase(TP, "mtg", "2.5d", F, "right", 0.5, 0.8, cap=0.3),
    GridCase(TP, "torque_jerk", "2.5d", M, "left", 0.7, 1.1, cap=0.4),
    GridCase(TP, "mtg", "3d", F, "right", 0.6, 1.0, cap=0.3),
    GridCase(TP, "mtg", "3d", (1.85, 90.0, "male"), "left", 0.8, 1.2, cap=0.2),
    # four-point
    GridCase(FP, "torque_tau", "2d", F, "right", 0.4, 0.6, ci=True),
    GridCase(FP, "torque_tau", "2d", M, "left", 0.6, 1.0, cap=0.5),
    GridCase(FP, "torque_tau", "2d", (1.60, 75.0, "female"), "right", 0.5, 0.8, cap=0.3),
    GridCase(FP, "torque_jerk", "2d", F, "left", 0.5, 0.9),
    GridCase(FP, "mtg", "2d", (1.70, 55.0, "female"), "right", 0.6, 1.0, cap=0.2, ci=True),
    GridCase(FP, "mtg", "2.5d", M, "right", 0.5, 0.8),
    GridCase(FP, "torque_tau", "2.5d", F, "left", 0.7, 1.2),
    GridCase(FP, "mtg", "3d", (1.68, 65.0, "female"), "left", 0.5, 0.8),
    # two-point
    GridCase(WP, "torque_tau", "2d", F, "right", 0.8, 1.2, ci=True),
    GridCase(WP, "torque_tau", "2d", M, "left", 1.0, 1.4, cap=0.4),
    GridCase(WP, "torque_tau", "2d", (1.52, 48.0, "female"), "right", 0.6, 0.9, cap=0.3),
    GridCase(WP, "torque_jerk", "2d", (1.88, 100.0, "male"), "left", 0.7, 1.0),
    GridCase(WP, "mtg", "2d", F, "left", 0.6, 1.0, cap=0.1),
    GridCase(WP, "mtg", "2.5d", (1.78, 85.0, "male"), "right", 0.9, 1.3),
    GridCase(WP, "torque_tau", "2.5d", F, "right", 1.2, 1.4),
    GridCase(WP, "mtg", "3d", M, "right", 0.8, 1.1),
]

ITERATION_BUDGET = 300  # Ipopt iterations per configuration, every solve it takes included


def ci_cases() -> list[GridCase]:
    return [c for c in GRID if c.ci]
