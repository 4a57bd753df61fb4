"""The gait patterns of the engine and their contact schedules, and a figure of them."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from . import _core

CONTACTS = ("foot_r", "foot_l", "crutch_r", "crutch_l")


@dataclass(frozen=True)
class GaitPattern:
    name: str  # as written in configuration files (gait.pattern)
    description: str
    swing: dict[str, list[tuple[float, float]]]  # contact -> swing windows, fractions of the cycle
    bears_weight: dict[str, bool]  # False: the contact never touches the ground


def gait_patterns(injured_side: str = "right") -> list[GaitPattern]:
    """Every pattern the engine knows, with its contact schedule for that injured side."""
    return [
        GaitPattern(
            p["name"], p["description"], {k: list(v) for k, v in p["swing"].items()}, p["bears_weight"]
        )
        for p in _core.gait_patterns(injured_side)
    ]


def plot_contact_schedules(path: str | Path, injured_side: str = "right") -> Path:
    """Draws each pattern's stance (filled) and swing (empty) of every contact over the cycle."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    patterns = gait_patterns(injured_side)
    injured = "foot_r" if injured_side == "right" else "foot_l"
    labels = {c: c + (" (injured)" if c == injured else "") for c in CONTACTS}
    fig, axes = plt.subplots(len(patterns), 1, figsize=(7.0, 1.35 * len(patterns)), sharex=True)
    for ax, pattern in zip(axes, patterns, strict=True):
        for row, contact in enumerate(CONTACTS):
            y = len(CONTACTS) - 1 - row
            colour = "tab:blue" if contact.startswith("foot") else "tab:orange"
            if pattern.bears_weight[contact]:
                ax.broken_barh([(0.0, 1.0)], (y - 0.35, 0.7), color=colour, alpha=0.85)
                for start, end in pattern.swing[contact]:
                    ax.broken_barh([(start, end - start)], (y - 0.35, 0.7), color="white", ec=colour)
            else:
                ax.broken_barh([(0.0, 1.0)], (y - 0.35, 0.7), color="white", ec=colour, hatch="//")
        ax.set_yticks(range(len(CONTACTS)), [labels[c] for c in reversed(CONTACTS)], fontsize=8)
        ax.set_title(f"{pattern.name}: {pattern.description}", fontsize=8, loc="left")
        ax.set_xlim(0.0, 1.0)
    axes[-1].set_xlabel("gait cycle (filled: stance, empty: swing, hatched: never loaded)")
    fig.tight_layout()
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
