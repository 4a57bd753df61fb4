"""A one-page PDF report of a result (A3 landscape): what was solved and how it ended, the objective's
terms, the physics checks and the convergence on top; below them one small panel per vertical ground
reaction force (feet, crutches, all contacts), per joint torque, per joint reaction force, per OCP state and
per OCP control, both sides of a joint on one panel in the colours of `limbs`, x axis the gait cycle."""

from __future__ import annotations

import re
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.gridspec import GridSpec  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from .atomic_files import written_atomically  # noqa: E402
from .limbs import side_of  # noqa: E402
from .plot_lines import LineStyler  # noqa: E402

PAGE = (16.54, 11.69)  # A3 landscape [in]
COLUMNS = 12
HEADER_ROWS = 2  # rows of the grid the summary panels take
SIDE_MARK = re.compile(r"_[rl](?=_|$)")
#: The joints whose loads crutch users' clinical problems come from (the summary's peak line).
UPPER_BODY_JOINTS = ("crutch_grip", "wrist", "elbow", "shoulder", "back")
SUMMARY_WIDTH = 95  # characters of a summary line within its panel


def _series_groups(names) -> dict[str, list[str]]:
    """Names grouped with their other side: hip_flexion_r_speed, hip_flexion_l_speed -> hip_flexion_speed."""
    groups: dict[str, list[str]] = {}
    for name in names:
        groups.setdefault(SIDE_MARK.sub("", name), []).append(name)
    return groups


def _side(name: str) -> str:
    found = SIDE_MARK.search(name)
    return side_of(found.group(0)) if found else "centre"


def _force_magnitude(result, joint: str) -> np.ndarray:
    return np.linalg.norm(result.joint_loads[joint]["in_ground"]["force"], axis=1)


def _series(result) -> list[tuple[str, np.ndarray, dict[str, np.ndarray]]]:
    """(panel title, gait-cycle percent, {name: values}) of every small panel, in page order."""
    panels = []
    weight = result.body_weight_n
    for kind in ("foot", "crutch"):
        forces = {
            n: g["force"][:, 1] / weight
            for n, g in result.grf.items()
            if result.contact_info(n)["kind"] == kind
        }
        if forces:
            panels.append((f"vertical GRF, {kind} [BW]", result.gait_cycle_percent, forces))
    total = sum(g["force"][:, 1] for g in result.grf.values()) / weight
    panels.append(("vertical GRF, all [BW]", result.gait_cycle_percent, {"total": total}))
    for joint, names in _series_groups(result.torques_actuator).items():
        panels.append(
            (
                f"{joint} net torque [N·m]",
                result.gait_cycle_percent,
                {n: result.torques_actuator[n] for n in names},
            )
        )
    for joint, names in _series_groups(result.joint_loads).items():
        if joint.startswith("ground"):  # the root's free joint: the pelvis residuals
            continue
        panels.append(
            (
                f"{joint} joint force [BW]",
                result.gait_cycle_percent,
                {n: _force_magnitude(result, n) / weight for n in names},
            )
        )
    for time, table, file in (
        (result.state_time, result.states, "states.sto"),
        (result.control_time, result.controls, "controls.sto"),
    ):
        percent = result.cycle_percent(time)
        for group, names in _series_groups(table).items():
            unit = result.unit(file, names[0])
            panels.append((group + (f" [{unit}]" if unit else ""), percent, {n: table[n] for n in names}))
    return panels


def _small_panel(ax, styler: LineStyler, title: str, percent, series: dict[str, np.ndarray], x_labels: bool):
    for name, values in series.items():
        side = _side(name)
        ax.plot(percent, values, styler.keys[0].style(side), color=styler.colour(0, side), lw=0.9)
    ax.set_title(title.replace("_", " "), fontsize=6, pad=2)
    ax.set_xlim(0, 100)
    ax.set_xticks([0, 50, 100])
    ax.yaxis.set_major_locator(MaxNLocator(3))
    ax.tick_params(labelsize=5, length=2, pad=1, labelbottom=x_labels)


def _summary_text(result) -> str:
    m, cfg = result.metadata, result.metadata.get("config", {})
    gait = cfg.get("gait", {})
    lines = [
        f"crutchgait report of {result.path.name}: {m.get('model', '')}",
        f"{gait.get('pattern', '')} gait, injured side {gait.get('injured_side', '')}, "
        f"{gait.get('speed', 0):g} m/s, stride {gait.get('stride', 0):g} m, "
        f"actuation {cfg.get('actuation', {}).get('type', '')}",
        f"status: {result.status} ({'success' if result.success else 'no success'})",
        f"{result.iterations} iterations, solve {m.get('solve_time_s', 0):.1f} s",
        f"objective {result.objective:.6g}",
        "peak vertical force [BW]: "
        + ", ".join(f"{k} {v['vertical_bw']:.2f}" for k, v in m.get("peaks", {}).items()),
    ]
    upper = {k: v for k, v in result.joint_load_peaks.items() if k.startswith(UPPER_BODY_JOINTS)}
    if upper:
        peaks = ", ".join(f"{k} {v['force_bw']:.2f}" for k, v in upper.items())
        lines += textwrap.wrap(f"peak joint force [BW]: {peaks}", SUMMARY_WIDTH, subsequent_indent="    ")
    lines += [f"warning: {w}" for w in m.get("warnings", [])[:3]]
    lines.append("lines: injured side red solid, healthy side blue dashed, pelvis and trunk grey")
    lines.append(
        "x axes: gait cycle [%]; panels: vertical GRF, joint torques, joint forces, OCP states, OCP controls"
    )
    return "\n".join(lines)


def _objective_terms(ax, result):
    terms = result.objective_terms
    names = list(terms)
    ax.barh(range(len(names)), [terms[n] for n in names], color="tab:gray")
    ax.set_yticks(range(len(names)), [n.replace("_", " ") for n in names], fontsize=6)
    ax.invert_yaxis()
    ax.set_title(f"objective terms (sum {result.objective:.4g})", fontsize=7)
    ax.tick_params(labelsize=6)


def _physics_checks(ax, result):
    ax.axis("off")
    rows = [
        f"{'pass' if c['passed'] else 'FAIL'}  {name}: {c['value']:.3g} (limit {c['limit']:.3g} {c['unit']})"
        for name, c in result.physics_checks.items()
    ]
    ax.text(0, 1, "physics checks\n" + "\n".join(rows), va="top", fontsize=6, family="monospace")


def _convergence(ax_objective, ax_infeasibility, result):
    h = result.history
    if h:
        ax_objective.plot(h["iteration"], h["objective"], color="C0", lw=1)
        ax_infeasibility.semilogy(h["iteration"], h["inf_pr"], color="C0", lw=1, label="primal")
        ax_infeasibility.semilogy(h["iteration"], h["inf_du"], ":", color="C0", lw=1, label="dual")
        ax_infeasibility.legend(fontsize=5)
    ax_objective.set_title("objective per iteration (linear)", fontsize=7)
    ax_infeasibility.set_title("infeasibility per iteration (log)", fontsize=7)
    for ax in (ax_objective, ax_infeasibility):
        ax.tick_params(labelsize=6)


def report_figure(result):
    """The report page as a matplotlib Figure."""
    panels = _series(result)
    rows = HEADER_ROWS + -(-len(panels) // COLUMNS)
    fig = plt.figure(figsize=PAGE)
    grid = GridSpec(
        rows, COLUMNS, figure=fig, left=0.03, right=0.99, top=0.97, bottom=0.03, hspace=0.7, wspace=0.45
    )
    text = fig.add_subplot(grid[:HEADER_ROWS, 0:4])
    text.axis("off")
    text.text(0, 1, _summary_text(result), va="top", fontsize=8)
    _objective_terms(fig.add_subplot(grid[:HEADER_ROWS, 5:7]), result)
    _physics_checks(fig.add_subplot(grid[:HEADER_ROWS, 7:10]), result)
    _convergence(fig.add_subplot(grid[0, 10:]), fig.add_subplot(grid[1, 10:]), result)
    styler = LineStyler([result])
    for k, (title, percent, series) in enumerate(panels):
        ax = fig.add_subplot(grid[HEADER_ROWS + k // COLUMNS, k % COLUMNS])
        _small_panel(ax, styler, title, percent, series, x_labels=k + COLUMNS >= len(panels))
    return fig


def write_report(result, path: str | Path | None = None) -> Path:
    """Write the report (default: <result folder>/report.pdf), complete or not at all."""
    path = Path(path) if path is not None else result.path / "report.pdf"
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = report_figure(result)
    try:
        with written_atomically(path) as partial:
            fig.savefig(partial, format="pdf")
    finally:
        plt.close(fig)
    return path
