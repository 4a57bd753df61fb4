"""A study's figures in STUDY/plots (PNG): per axis, every outcome against that axis's values, one line per
combination of the other axes' values (`outcomes_vs_<axis>.png`); and the vertical force of every contact
over the cycle, every solved point overlaid (`grf_overlay.png`)."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from .panel_grid import PanelFigure  # noqa: E402
from .plots import CYCLE_LABEL, save  # noqa: E402
from .result_metrics import unit_of  # noqa: E402
from .results import load_result  # noqa: E402
from .study import Study  # noqa: E402
from .study_point import point_folder  # noqa: E402

#: Row columns plotted as outcomes besides the result metrics, with their units.
RUN_OUTCOMES = {"iterations": "", "solve_time_s": "s"}
#: Result metrics plotted as outcomes (objective terms are left to the table): by their name's start; and
#: those left out by their end (the same peak in newtons, where in the cycle a peak falls).
METRIC_PREFIXES = ("objective", "peaks.", "weight_bearing.", "joint_loads.")
LEFT_OUT = ("_n", "_nm", "_gait_cycle_percent")


def plot_study(rows: list[dict], study: Study, study_dir: Path) -> list[Path]:
    out = study_dir / "plots"
    solved = [r for r in rows if "iterations" in r]
    if not solved:
        return []
    written = []
    for key in study.axes:
        stem = f"outcomes_vs_{key.replace('.', '-')}"
        written += save(outcomes_figure(solved, study, key), out, stem, ["png"])
    written += save(grf_overlay_figure(solved, study_dir), out, "grf_overlay", ["png"])
    return written


def outcomes(rows: list[dict]) -> list[str]:
    names = list(dict.fromkeys(k for r in rows for k in r))
    metrics = [
        n
        for n in names
        if n.startswith(METRIC_PREFIXES) and not n.startswith("objective_terms.") and not n.endswith(LEFT_OUT)
    ]
    return [*RUN_OUTCOMES, *metrics]


def outcomes_figure(rows: list[dict], study: Study, key: str):
    """Every outcome against the axis `key`: a line (markers at the points, failures hollow) per
    combination of the other axes' values."""
    names = outcomes(rows)
    figure = PanelFigure(len(names), columns=min(4, len(names)))
    others = [k for k in study.axes if k != key]
    groups: dict[tuple, list[dict]] = {}
    for row in rows:
        groups.setdefault(tuple(repr(row[k]) for k in others), []).append(row)
    colours = plt.get_cmap("viridis")(np.linspace(0, 0.9, max(1, len(groups))))
    handles = []
    for colour, (group, members) in zip(colours, groups.items(), strict=True):
        members = sorted(members, key=lambda r: study.axes[key].index(r[key]))
        x = _positions(study.axes[key], [r[key] for r in members])
        for ax, name in zip(figure.axes, names, strict=True):
            y = np.array([np.nan if r.get(name) is None else r[name] for r in members], dtype=float)
            ax.plot(x, y, "-", color=colour)
            success = np.array([bool(r["success"]) for r in members])
            ax.plot(x[success], y[success], "o", color=colour)
            ax.plot(x[~success], y[~success], "o", mfc="none", color=colour)
        label = ", ".join(f"{_label(k)} = {v}" for k, v in zip(others, group, strict=True)) or "all points"
        handles.append(Line2D([], [], color=colour, marker="o", label=label))
    handles.append(Line2D([], [], color="grey", marker="o", mfc="none", ls="none", label="no success"))
    for ax, name in zip(figure.axes, names, strict=True):
        unit = RUN_OUTCOMES.get(name, unit_of(name))
        ax.set_title(name, fontsize="small")
        ax.set_xlabel(key)
        ax.set_ylabel(f"[{unit}]" if unit else "")
        _axis_ticks(ax, study.axes[key])
    figure.legend(handles, columns=3)
    figure.title(f"{study.source.name}: outcomes against {key}")
    return figure.fig


def grf_overlay_figure(rows: list[dict], study_dir: Path):
    """The vertical force of each contact [BW] over the gait cycle, one line per solved point (colour: the
    point's place in the study; dashed: no success)."""
    results = [(r, load_result(point_folder(study_dir, r["point"]))) for r in rows]
    contacts = list(dict.fromkeys(c for _, res in results for c in res.grf))
    figure = PanelFigure(len(contacts), columns=min(4, len(contacts)))
    colours = plt.get_cmap("viridis")(np.linspace(0, 0.9, len(results)))
    for colour, (row, result) in zip(colours, results, strict=True):
        for ax, contact in zip(figure.axes, contacts, strict=True):
            if contact in result.grf:
                force = result.grf[contact]["force"][:, 1] / result.body_weight_n
                style = "-" if row["success"] else "--"
                ax.plot(result.gait_cycle_percent, force, style, color=colour, lw=0.8)
    for ax, contact in zip(figure.axes, contacts, strict=True):
        ax.set_title(f"{contact}: vertical force", fontsize="small")
        ax.set_xlabel(CYCLE_LABEL)
        ax.set_ylabel("[BW]")
    first, last = rows[0]["point"], rows[-1]["point"]
    handles = [
        Line2D([], [], color=colours[0], label=f"first: {first}"),
        Line2D([], [], color=colours[-1], label=f"last: {last}"),
        Line2D([], [], color="grey", ls="--", label="no success"),
    ]
    figure.legend(handles, columns=1)
    figure.title(f"vertical GRF of {len(results)} points")
    return figure.fig


def _positions(values: list, members: list) -> np.ndarray:
    """x of the axis's values: the numbers themselves, other values at their index."""
    if all(isinstance(v, int | float) and not isinstance(v, bool) for v in values):
        return np.array(members, dtype=float)
    return np.array([values.index(v) for v in members], dtype=float)


def _axis_ticks(ax, values: list) -> None:
    if not all(isinstance(v, int | float) and not isinstance(v, bool) for v in values):
        ax.set_xticks(range(len(values)), [str(v) for v in values])
    elif len(values) <= 12 and all(math.isfinite(v) for v in values):
        ax.set_xticks(values)


def _label(key: str) -> str:
    return key.rsplit(".", 1)[-1]
