"""Figures of crutch-gait results (matplotlib, headless): GRF per foot and crutch and their total in body
weights, joint angles, joint torques (N·m and N·m/kg; inverse dynamics under the actuators), joint loads
(reaction force in BW, moment in BW·height), MTG
activations, residuals, convergence history, and overlays of several results. x axis: percent of the gait
cycle. Every figure keys its lines in one legend below the panels: injured and healthy sides (with their
anatomical side) in the colours and styles of `limbs`, and, for one result, bars at the foot of each panel
that mark the stance of each foot and crutch (`stance`). Panels without data (all zero) are left out.
Every function returns the Figure; plot_all/compare write PNG and PDF files, each under a temporary name
renamed when complete."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from .atomic_files import written_atomically  # noqa: E402
from .limbs import base_name, side_of  # noqa: E402
from .panel_grid import PanelFigure, PanelGrid  # noqa: E402
from .plot_lines import LineStyler, finish  # noqa: E402

COMPONENTS = (("x", 0, "anterior-posterior"), ("y", 1, "vertical"), ("z", 2, "medio-lateral"))
KIND_TITLES = {"foot": "feet", "crutch": "crutches", "total": "all contacts"}
CYCLE_LABEL = "gait cycle [%]"
FORMATS = ("png", "pdf")
#: Pixels per inch of the PNG figures.
DPI = 100
#: Values at most this large (in the plotted unit) count as no data: such panels are left out.
EMPTY = 1e-9


def _title(name: str) -> str:
    return name.replace("_", " ")


def _has_data(*arrays) -> bool:
    return any(np.nanmax(np.abs(a), initial=0.0) > EMPTY for a in arrays)


def _rotations(result) -> list[str]:
    units = result.metadata.get("tables", {}).get("coordinates.mot", {})
    names, kinds = units.get("columns", [])[1:], units.get("units", [])[1:]
    return [n for n, u in zip(names, kinds, strict=True) if u == "deg"] or list(result.coordinates)


def _groups(names: Sequence[str]) -> dict[str, list[str]]:
    """Names grouped by joint: hip_flexion -> [hip_flexion_r, hip_flexion_l]."""
    groups: dict[str, list[str]] = {}
    for n in names:
        groups.setdefault(base_name(n), []).append(n)
    return groups


def _cycle_axes(ax, ylabel: str, title: str):
    ax.set_title(title)
    ax.set_ylabel(ylabel)
    ax.set_xlabel(CYCLE_LABEL)
    ax.set_xlim(0.0, 100.0)


# --- single-result figures ---------------------------------------------------------------------------------


def _grf_panels(results) -> list[tuple[str, int, str]]:
    """(kind, component axis, words) of every GRF panel with data: feet, crutches and all contacts, per
    component that any contact exerts."""
    panels = []
    for _, axis, words in COMPONENTS:
        forces = [g["force"][:, axis] for r in results for g in r.grf.values()]
        if not _has_data(*forces):
            continue
        for kind in ("foot", "crutch", "total"):
            present = kind == "total" or any(
                r.contact_info(n)["kind"] == kind for r in results for n in r.grf
            )
            if present:
                panels.append((kind, axis, words))
    return panels


def _total_force_bw(result, axis: int) -> np.ndarray:
    return sum(g["force"][:, axis] for g in result.grf.values()) / result.body_weight_n


def grf_figure(result, results=None, labels=None):
    """GRF in body weights: feet, crutches and the total of all contacts (columns), per force component with
    data (rows: anterior-posterior, vertical, medio-lateral; a 2D model has no medio-lateral row). The total
    vertical panel marks the system weight (body and crutches), which its cycle mean equals."""
    styler = LineStyler(results or [result], labels)
    panels = _grf_panels(styler.results)
    columns = len({kind for kind, _, _ in panels})
    figure = PanelFigure(len(panels), columns, PanelGrid(panel=(3.6, 2.4)))
    for ax, (kind, axis, words) in zip(figure.axes, panels, strict=True):
        for ri, r in styler:
            if kind == "total":
                ax.plot(
                    r.gait_cycle_percent,
                    _total_force_bw(r, axis),
                    color=styler.colour(ri, "centre"),
                    lw=2,
                    label=f"{labels[ri]}: all contacts" if labels else "all contacts",
                )
                continue
            for name, g in r.grf.items():
                info = r.contact_info(name)
                if info["kind"] != kind:
                    continue
                force = g["force"][:, axis] / r.body_weight_n
                if kind == "crutch":
                    styler.plot_crutch(ax, ri, info.get("side", ""), r.gait_cycle_percent, force)
                else:
                    styler.plot(ax, ri, info.get("side", ""), r.gait_cycle_percent, force, "foot")
        if kind == "total" and axis == 1:
            ax.axhline(
                styler.results[0].system_weight_n / styler.results[0].body_weight_n,
                color="0.4",
                ls=":",
                label="system weight (body and crutches)",
            )
        ax.axhline(0.0, color="0.75", lw=0.6)
        _cycle_axes(ax, f"F{'xyz'[axis]} [BW]", f"{KIND_TITLES[kind]}: {words}")
    return finish(figure, "Ground reaction forces (body weights)", styler)


def joint_angles_figure(result, results=None, labels=None):
    """Joint angles [deg] of each joint, both sides on the same panel."""
    styler = LineStyler(results or [result], labels)
    groups = _groups(_rotations(result))
    figure = PanelFigure(len(groups), 4)
    for ax, (joint, names) in zip(figure.axes, groups.items(), strict=True):
        for ri, r in styler:
            for n in names:
                if n in r.coordinates:
                    styler.plot(ax, ri, side_of(n), r.gait_cycle_percent, np.degrees(r.coordinates[n]))
        _cycle_axes(ax, "angle [deg]", _title(joint))
    return finish(figure, "Joint angles", styler)


def _is_rotation(result, name: str) -> bool:
    """Whether a coordinate's torque column is a moment (N m), not a force (N: a translation's residual)."""
    table = result.metadata.get("tables", {}).get("torques.sto", {})
    column = next((c for c in table.get("columns", []) if c.startswith(name + "_")), "")
    return result.unit("torques.sto", column) != "N"


def _per_kilogram_axis(ax, mass_kg: float):
    """A right-hand axis in N·m/kg for a panel in N·m."""
    right = ax.secondary_yaxis("right", functions=(lambda t: t / mass_kg, lambda t: t * mass_kg))
    right.set_ylabel("[N·m/kg]")


def joint_torques_figure(result, results=None, labels=None):
    """Joint torques: the actuators' (incl. passive) as lines, inverse dynamics as a wide light line under
    them (they agree wherever the dynamics hold); N·m on the left axis, N·m/kg of body mass on the right."""
    styler = LineStyler(results or [result], labels)
    torques = result.torques_actuator or result.torques_id
    groups = {j: n for j, n in _groups(list(torques)).items() if _has_data(*(torques[x] for x in n))}
    per_kilogram = len(styler.results) == 1
    grid = PanelGrid(column_gap=1.45, right=0.75) if per_kilogram else PanelGrid()
    figure = PanelFigure(len(groups), 4, grid)
    for ax, (joint, names) in zip(figure.axes, groups.items(), strict=True):
        for ri, r in styler:
            for n in names:
                if n in r.torques_id:
                    styler.plot(
                        ax,
                        ri,
                        side_of(n),
                        r.gait_cycle_percent,
                        r.torques_id[n],
                        lw=4,
                        alpha=0.25,
                        label=None,
                    )
                if n in r.torques_actuator:
                    styler.plot(ax, ri, side_of(n), r.gait_cycle_percent, r.torques_actuator[n], lw=1.4)
        rotation = _is_rotation(result, names[0])
        _cycle_axes(ax, "torque [N·m]" if rotation else "force [N]", _title(joint))
        if rotation and per_kilogram:
            _per_kilogram_axis(ax, result.body_mass_kg)
    legend = [
        Line2D([], [], color="0.3", lw=1.4, label="actuators (incl. passive)"),
        Line2D([], [], color="0.3", lw=4, alpha=0.25, label="inverse dynamics"),
    ]
    return finish(figure, "Joint torques: actuators and inverse dynamics", styler, legend)


#: The joints' panel order: from the crutch up the arm, the lumbar joint, down the leg; others after these.
JOINT_LOAD_ORDER = ("crutch_grip", "wrist", "elbow", "shoulder", "back", "hip", "knee", "ankle", "mtp")


def _joint_load_groups(result) -> dict[str, list[str]]:
    """Joints grouped with their other side (crutch_grip -> [crutch_grip_r, crutch_grip_l]) in the order of
    JOINT_LOAD_ORDER, the root's free joint (ground_*, whose load is the pelvis residuals) left out."""
    groups = _groups([j for j in result.joint_loads if not j.startswith("ground")])
    rank = {name: k for k, name in enumerate(JOINT_LOAD_ORDER)}
    return dict(sorted(groups.items(), key=lambda item: rank.get(item[0], len(rank))))


def _load_scales(result) -> tuple[float, float, str]:
    """Divisors of the force and moment and the moment's unit: BW and BW·height (N·m without a height)."""
    height = result.body_height_m
    if height:
        return result.body_weight_n, result.body_weight_n * height, "BW·height"
    return result.body_weight_n, 1.0, "N·m"


def joint_loads_figure(result, results=None, labels=None):
    """Per joint the magnitude of its reaction force [BW] and moment [BW·height] on the child body (the
    joint's load incl. its actuator torque, joint_loads.sto), both sides on one panel; None without joint
    loads."""
    styler = LineStyler(results or [result], labels)
    groups = _joint_load_groups(result)
    if not groups:
        return None
    figure = PanelFigure(2 * len(groups), 4, PanelGrid(column_gap=1.1))
    for k, (joint, names) in enumerate(groups.items()):
        force_ax, moment_ax = figure.axes[2 * k], figure.axes[2 * k + 1]
        for ri, r in styler:
            force_scale, moment_scale, moment_unit = _load_scales(r)
            for n in names:
                if n not in r.joint_loads:
                    continue
                load = r.joint_loads[n]["in_ground"]
                for ax, values in (
                    (force_ax, np.linalg.norm(load["force"], axis=1) / force_scale),
                    (moment_ax, np.linalg.norm(load["moment"], axis=1) / moment_scale),
                ):
                    styler.plot(ax, ri, side_of(n), r.gait_cycle_percent, values)
        _cycle_axes(force_ax, "|F| [BW]", f"{_title(joint)}: force")
        _cycle_axes(moment_ax, f"|M| [{_load_scales(result)[2]}]", f"{_title(joint)}: moment")
        for ax in (force_ax, moment_ax):
            ax.set_ylim(bottom=0.0)
    return finish(figure, "Joint loads on the child body (resultant force and moment)", styler)


def activations_figure(result, results=None, labels=None):
    """MTG activations per joint: flexor (solid), extensor (dotted), in the colours of the sides; None
    without MTG."""
    styler = LineStyler(results or [result], labels)
    if not result.activations:
        return None
    groups: dict[str, list[str]] = {}
    for name in result.activations:
        groups.setdefault(base_name(name.split(":")[0]), []).append(name)
    figure = PanelFigure(len(groups), 4)
    for ax, (joint, names) in zip(figure.axes, groups.items(), strict=True):
        for ri, r in styler:
            for n in names:
                if n in r.activations:
                    coordinate, _, direction = n.partition(":")
                    style = ":" if direction.startswith("ext") else "-"
                    side = side_of(coordinate)
                    ax.plot(
                        r.gait_cycle_percent,
                        r.activations[n],
                        style,
                        color=styler.colour(ri, side),
                        label=styler.label(ri, f"{styler.side_words(ri, side)} {direction}"),
                        gid=styler.keys[ri].role(side),
                    )
        _cycle_axes(ax, "activation [-]", _title(joint))
        ax.set_ylim(bottom=0.0)
    return finish(figure, "MTG activations (flexor solid, extensor dotted)", styler)


def residuals_figure(result, results=None, labels=None):
    """Pelvis residual forces [N] and moments [N·m], one panel per residual that is not zero throughout."""
    styler = LineStyler(results or [result], labels)
    names = [n for n in result.residuals if _has_data(*(r.residuals.get(n, 0) for r in styler.results))]
    figure = PanelFigure(max(len(names), 1), 3)
    for ax, name in zip(figure.axes, names, strict=False):
        for ri, r in styler:
            if name in r.residuals:
                ax.plot(
                    r.gait_cycle_percent,
                    r.residuals[name],
                    color=f"C{ri}",
                    label=labels[ri] if labels else None,
                )
        unit = "N·m" if _is_rotation(result, name) else "N"
        _cycle_axes(ax, f"residual [{unit}]", _title(name))
    return finish(figure, "Residual actuators at the pelvis", styler)


def convergence_figure(result, results=None, labels=None):
    """Objective per iteration (linear axis: it may be negative and need not fall), primal and dual
    infeasibilities (log axis); restoration iterations shaded."""
    styler = LineStyler(results or [result], labels)
    figure = PanelFigure(2, 2, PanelGrid(panel=(4.6, 3.0), left=1.0, column_gap=1.0))
    fig, (ax_obj, ax_inf) = figure.fig, figure.axes
    for ri, r in styler:
        h = r.history
        if not h:
            continue
        it = h["iteration"]
        prefix = f"{labels[ri]}: " if labels else ""
        ax_obj.plot(it, h["objective"], color=f"C{ri}", label=f"{prefix}objective")
        ax_inf.plot(it, h["inf_pr"], "-", color=f"C{ri}", label=f"{prefix}primal infeasibility")
        ax_inf.plot(it, h["inf_du"], ":", color=f"C{ri}", label=f"{prefix}dual infeasibility")
        for k, i in enumerate(it[h["restoration"] > 0]):
            for ax in (ax_obj, ax_inf):
                ax.axvspan(
                    i - 0.5, i + 0.5, color="orange", alpha=0.3, lw=0, label="restoration" if k == 0 else None
                )
    if ax_inf.lines:
        ax_inf.set_yscale("log")
    for ax, ylabel, title in (
        (ax_obj, "objective", "objective (linear axis)"),
        (ax_inf, "infeasibility", "primal and dual infeasibility (log axis)"),
    ):
        ax.set_xlabel("iteration")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        if ax.lines:
            ax.legend(fontsize="small")
    status = ", ".join(f"{r.status} in {r.iterations} it." for r in styler.results)
    figure.title(f"Convergence ({status})")
    return fig


def mesh_error_figure(result, results=None, labels=None):
    """Per mesh interval, the relative error of the collocation states against the model's forward dynamics
    integrated across the interval (log axis), over the gait cycle; the worst intervals named."""
    styler = LineStyler(results or [result], labels)
    figure = PanelFigure(1, 1, PanelGrid(panel=(7.5, 3.0), left=1.0))
    fig, ax = figure.fig, figure.axes[0]
    for ri, r in styler:
        intervals = (r.mesh_error or {}).get("intervals", [])
        if not intervals:
            continue
        starts = [e["t_start_s"] for e in intervals] + [intervals[-1]["t_end_s"]]
        edges = [100.0 * t / r.duration for t in starts]
        values = [max(float(e["relative_error"]), 1e-16) for e in intervals]
        ax.stairs(values, edges, color=f"C{ri}", label=labels[ri] if labels else None)
        for e in sorted(intervals, key=lambda e: -float(e["relative_error"]))[:3]:
            mid = 50.0 * (e["t_start_s"] + e["t_end_s"]) / r.duration
            ax.annotate(
                e["state"],
                (mid, max(float(e["relative_error"]), 1e-16)),
                fontsize="x-small",
                rotation=20,
                ha="right" if mid > 75.0 else "left",
                va="bottom",
                color=f"C{ri}",
            )
    if ax.patches or ax.lines:
        ax.set_yscale("log")
    _cycle_axes(ax, "relative error", "integrated forward dynamics vs collocation, per interval")
    if labels:
        ax.legend(fontsize="small")
    worst = ", ".join(f"{r.mesh_error['max_relative_error']:.2g}" for r in styler.results if r.mesh_error)
    figure.title(f"Mesh error (largest {worst})" if worst else "Mesh error (not estimated)")
    return fig


FIGURES = {
    "grf": grf_figure,
    "joint_angles": joint_angles_figure,
    "joint_torques": joint_torques_figure,
    "joint_loads": joint_loads_figure,
    "activations": activations_figure,
    "residuals": residuals_figure,
    "convergence": convergence_figure,
    "mesh_error": mesh_error_figure,
}


def figure_stems(results) -> list[str]:
    """The figures that apply to the results (activations only when every result has MTG activations, the mesh
    error only when every result has its estimate)."""
    applies = {
        "activations": all(r.activations for r in results),
        "mesh_error": all(r.mesh_error for r in results),
        "joint_loads": all(r.joint_loads for r in results),
    }
    return [s for s in FIGURES if applies.get(s, True)]


def save(fig, out_dir: str | Path, stem: str, formats: Sequence[str] = FORMATS) -> list[Path]:
    """Write a figure as <stem>.png / .pdf into out_dir (each complete or not at all) and close it."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    try:
        for fmt in formats:
            path = out / f"{stem}.{fmt}"
            with written_atomically(path) as partial:
                fig.savefig(partial, dpi=DPI, format=fmt)
            paths.append(path)
    finally:
        plt.close(fig)
    return paths


def plot_all(result, out_dir: str | Path | None = None, formats: Sequence[str] = FORMATS) -> list[Path]:
    """Every figure of one result into out_dir (default: <result folder>/plots); returns the files written."""
    out = Path(out_dir) if out_dir is not None else result.path / "plots"
    written = []
    for stem in figure_stems([result]):
        written += save(FIGURES[stem](result), out, stem, formats)
    return written


def compare(results, out_dir: str | Path, labels: Sequence[str] | None = None, formats=FORMATS) -> list[Path]:
    """Overlay several results (e.g. MTG vs torque-driven, two patients) on the same axes, one colour per
    result, the injured and healthy sides of every result in the same two styles (whichever anatomical side
    is injured); writes compare_<figure>.png/.pdf into out_dir and returns the files."""
    results = list(results)
    if len(results) < 1:
        raise ValueError("compare: expected at least one result")
    labels = list(labels) if labels else [r.path.name for r in results]
    if len(labels) != len(results):
        raise ValueError(f"compare: {len(labels)} labels for {len(results)} results")
    written = []
    for stem in figure_stems(results):
        written += save(
            FIGURES[stem](results[0], results=results, labels=labels), out_dir, f"compare_{stem}", formats
        )
    return written
