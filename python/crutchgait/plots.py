"""Figures of crutch-gait results (matplotlib, headless): GRF per foot and crutch in body weights, joint
angles, joint torques (inverse dynamics vs actuators), MTG activations, residuals, convergence history, and
overlays of several results. x axis: percent of the gait cycle. Every function returns the Figure;
plot_all/compare write PNG and PDF files."""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COMPONENTS = (("x", 0, "anterior-posterior"), ("y", 1, "vertical"), ("z", 2, "medio-lateral"))
KINDS = ("foot", "crutch")
SIDE_STYLE = {"right": "-", "left": "--"}
SIDE_COLOUR = {"right": "tab:red", "left": "tab:blue"}
CYCLE_LABEL = "gait cycle [%]"
FORMATS = ("png", "pdf")


def _side(name: str) -> str:
    return "right" if name.endswith("_r") else "left" if name.endswith("_l") else ""


def _base(name: str) -> str:
    return re.sub(r"_[rl]$", "", name)


def _title(name: str) -> str:
    return name.replace("_", " ")


def _grid(n: int, columns: int = 4, size=(3.2, 2.4)):
    rows = max(1, -(-n // columns))
    cols = min(columns, max(n, 1))
    fig, axes = plt.subplots(rows, cols, figsize=(size[0] * cols, size[1] * rows), squeeze=False)
    flat = list(axes.ravel())
    for ax in flat[n:]:
        fig.delaxes(ax)
    return fig, flat[:n]


def _finish(fig, title: str):
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def _role_of(result, side: str) -> str:
    for c in result.contacts:
        if c.get("kind") == "foot" and c.get("side") == side:
            return c.get("role", "")
    return ""


def _side_label(result, side: str) -> str:
    role = _role_of(result, side)
    return f"{side} ({role})" if role else side


def _groups(names: Sequence[str]) -> dict[str, list[str]]:
    """Coordinates grouped by joint: hip_flexion -> [hip_flexion_r, hip_flexion_l]."""
    groups: dict[str, list[str]] = {}
    for n in names:
        groups.setdefault(_base(n), []).append(n)
    return groups


def _rotations(result) -> list[str]:
    units = result.metadata.get("tables", {}).get("coordinates.mot", {})
    names, kinds = units.get("columns", [])[1:], units.get("units", [])[1:]
    return [n for n, u in zip(names, kinds, strict=True) if u == "deg"] or list(result.coordinates)


# --- single-result figures ---------------------------------------------------------------------------------


def grf_figure(result, results=None, labels=None):
    """GRF per foot (left column) and per crutch (right column), three components (rows), in body weights."""
    results = results or [result]
    labels = labels or [None] * len(results)
    fig, axes = plt.subplots(3, 2, figsize=(10, 8), sharex=True, squeeze=False)
    for ri, (r, label) in enumerate(zip(results, labels, strict=True)):
        x = r.gait_cycle_percent
        for name, g in r.grf.items():
            info = r.contact_info(name)
            col = KINDS.index(info["kind"]) if info["kind"] in KINDS else 0
            side = info.get("side", "")
            text = r.contact_label(name) if label is None else f"{label}: {r.contact_label(name)}"
            for row, (_, axis, _) in enumerate(COMPONENTS):
                axes[row, col].plot(
                    x,
                    g["force"][:, axis] / r.body_weight_n,
                    SIDE_STYLE.get(side, "-"),
                    color=f"C{ri}" if len(results) > 1 else SIDE_COLOUR.get(side, "0.3"),
                    label=text,
                )
    for row, (axis, _, words) in enumerate(COMPONENTS):
        for col, kind in enumerate(KINDS):
            ax = axes[row, col]
            ax.set_ylabel(f"F{axis} {words} [BW]")
            ax.set_title(f"{kind} — {words}")
            ax.axhline(0.0, color="0.7", lw=0.6)
            if row == 2:
                ax.set_xlabel(CYCLE_LABEL)
            if row == 0 and ax.lines:
                ax.legend(fontsize="small")
    return _finish(fig, "Ground reaction forces (body weights)")


def joint_angles_figure(result, results=None, labels=None):
    """Joint angles [deg], right and left on the same panel."""
    results = results or [result]
    groups = _groups(_rotations(result))
    fig, axes = _grid(len(groups))
    for ax, (joint, names) in zip(axes, groups.items(), strict=True):
        for ri, r in enumerate(results):
            for n in names:
                if n in r.coordinates:
                    side = _side(n)
                    ax.plot(
                        r.gait_cycle_percent,
                        np.degrees(r.coordinates[n]),
                        SIDE_STYLE.get(side, "-"),
                        color=f"C{ri}" if len(results) > 1 else SIDE_COLOUR.get(side, "0.2"),
                        label=_legend(r, side, labels, ri),
                    )
        ax.set_title(_title(joint))
        ax.set_ylabel("angle [deg]")
        ax.set_xlabel(CYCLE_LABEL)
    _legend_once(axes)
    return _finish(fig, "Joint angles")


def _legend(r, side, labels, ri):
    side_text = _side_label(r, side) if side else "centre"
    return side_text if not labels else f"{labels[ri]}: {side_text}"


def _legend_once(axes):
    for ax in axes:
        if ax.lines:
            ax.legend(fontsize="x-small")
            return


def _unit_of_torque(result, name: str) -> str:
    cols = result.metadata.get("tables", {}).get("torques.sto", {})
    for c, u in zip(cols.get("columns", []), cols.get("units", []), strict=True):
        if c.startswith(name + "_"):
            return u or "N m"
    return "N m"


def joint_torques_figure(result, results=None, labels=None):
    """Joint torques: inverse dynamics (solid) vs actuators (dotted), right/left colours."""
    results = results or [result]
    groups = _groups(list(result.torques_id) or list(result.torques_actuator))
    fig, axes = _grid(len(groups))
    for ax, (joint, names) in zip(axes, groups.items(), strict=True):
        for ri, r in enumerate(results):
            for n in names:
                side = _side(n)
                colour = f"C{ri}" if len(results) > 1 else SIDE_COLOUR.get(side, "0.2")
                who = _legend(r, side, labels, ri)
                if n in r.torques_id:
                    ax.plot(r.gait_cycle_percent, r.torques_id[n], "-", color=colour, label=f"{who} ID")
                if n in r.torques_actuator:
                    ax.plot(
                        r.gait_cycle_percent,
                        r.torques_actuator[n],
                        ":",
                        color=colour,
                        lw=2,
                        label=f"{who} actuator",
                    )
        ax.set_title(_title(joint))
        ax.set_ylabel(f"torque [{_unit_of_torque(result, names[0])}]")
        ax.set_xlabel(CYCLE_LABEL)
    _legend_once(axes)
    return _finish(fig, "Joint torques: inverse dynamics vs actuators")


def activations_figure(result, results=None, labels=None):
    """MTG activations per joint: flexor (solid), extensor (dashed), right/left colours; None without MTG."""
    results = results or [result]
    if not result.activations:
        return None
    groups: dict[str, list[str]] = {}
    for name in result.activations:
        coordinate = name.split(":")[0]
        groups.setdefault(_base(coordinate), []).append(name)
    fig, axes = _grid(len(groups))
    for ax, (joint, names) in zip(axes, groups.items(), strict=True):
        for ri, r in enumerate(results):
            for n in names:
                if n not in r.activations:
                    continue
                coordinate, _, direction = n.partition(":")
                side = _side(coordinate)
                colour = f"C{ri}" if len(results) > 1 else SIDE_COLOUR.get(side, "0.2")
                style = "--" if direction.startswith("ext") else "-"
                who = _legend(r, side, labels, ri)
                ax.plot(
                    r.gait_cycle_percent, r.activations[n], style, color=colour, label=f"{who} {direction}"
                )
        ax.set_title(_title(joint))
        ax.set_ylabel("activation [-]")
        ax.set_ylim(bottom=0.0)
        ax.set_xlabel(CYCLE_LABEL)
    _legend_once(axes)
    return _finish(fig, "MTG activations (flexor solid, extensor dashed)")


def residuals_figure(result, results=None, labels=None):
    """Pelvis residual forces [N] and moments [N m]."""
    results = results or [result]
    names = list(result.residuals)
    fig, axes = _grid(max(len(names), 1), columns=3)
    for ax, name in zip(axes, names, strict=False):
        for ri, r in enumerate(results):
            if name in r.residuals:
                ax.plot(
                    r.gait_cycle_percent,
                    r.residuals[name],
                    color=f"C{ri}",
                    label=labels[ri] if labels else None,
                )
        ax.set_title(_title(name))
        ax.set_ylabel(f"residual [{_unit_of_torque(result, name)}]")
        ax.set_xlabel(CYCLE_LABEL)
    if labels:
        _legend_once(axes)
    return _finish(fig, "Residual actuators")


def convergence_figure(result, results=None, labels=None):
    """Objective and infeasibilities per iteration (log scale); restoration iterations shaded."""
    results = results or [result]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), squeeze=False)
    ax_obj, ax_inf = axes[0]
    for ri, r in enumerate(results):
        h = r.history
        if not h:
            continue
        it = h["iteration"]
        prefix = f"{labels[ri]}: " if labels else ""
        objective = h["objective"]
        ax_obj.plot(it, np.abs(objective), color=f"C{ri}", label=f"{prefix}|objective|")
        ax_inf.plot(it, h["inf_pr"], "-", color=f"C{ri}", label=f"{prefix}primal infeasibility")
        ax_inf.plot(it, h["inf_du"], "--", color=f"C{ri}", label=f"{prefix}dual infeasibility")
        restoration = it[h["restoration"] > 0]
        for k, i in enumerate(restoration):
            for ax in (ax_obj, ax_inf):
                ax.axvspan(
                    i - 0.5, i + 0.5, color="orange", alpha=0.3, lw=0, label="restoration" if k == 0 else None
                )
    for ax, ylabel in ((ax_obj, "objective"), (ax_inf, "infeasibility")):
        if ax.lines:
            ax.set_yscale("log")
            ax.legend(fontsize="small")
        ax.set_xlabel("iteration")
        ax.set_ylabel(ylabel)
    ax_obj.set_title("objective")
    ax_inf.set_title("primal and dual infeasibility")
    status = ", ".join(f"{r.status} in {r.iterations} it." for r in results)
    return _finish(fig, f"Convergence ({status})")


FIGURES = {
    "grf": grf_figure,
    "joint_angles": joint_angles_figure,
    "joint_torques": joint_torques_figure,
    "activations": activations_figure,
    "residuals": residuals_figure,
    "convergence": convergence_figure,
}


def save(fig, out_dir: str | Path, stem: str, formats: Sequence[str] = FORMATS) -> list[Path]:
    """Write a figure as <stem>.png / .pdf into out_dir and close it."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for fmt in formats:
        path = out / f"{stem}.{fmt}"
        fig.savefig(path, dpi=120)
        paths.append(path)
    plt.close(fig)
    return paths


def plot_all(result, out_dir: str | Path | None = None, formats: Sequence[str] = FORMATS) -> list[Path]:
    """Every figure of one result into out_dir (default: <result folder>/plots); returns the files written."""
    out = Path(out_dir) if out_dir is not None else result.path / "plots"
    written = []
    for stem, make in FIGURES.items():
        fig = make(result)
        if fig is not None:
            written += save(fig, out, stem, formats)
    return written


def compare(results, out_dir: str | Path, labels: Sequence[str] | None = None, formats=FORMATS) -> list[Path]:
    """Overlay several results (e.g. MTG vs torque-driven, two patients) on the same axes, one colour per
    result; writes compare_<figure>.png/.pdf into out_dir and returns the files."""
    results = list(results)
    if len(results) < 1:
        raise ValueError("compare: expected at least one result")
    labels = list(labels) if labels else [r.path.name for r in results]
    if len(labels) != len(results):
        raise ValueError(f"compare: {len(labels)} labels for {len(results)} results")
    written = []
    for stem, make in FIGURES.items():
        if stem == "activations" and not all(r.activations for r in results):
            continue
        fig = make(results[0], results=results, labels=labels)
        if fig is not None:
            written += save(fig, out_dir, f"compare_{stem}", formats)
    return written
