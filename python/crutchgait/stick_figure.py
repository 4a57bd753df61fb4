"""Stick figures of a model drawn from its own topology: a line from each body's joint to its children's
joints, and from each body to its named points (feet outlines, crutch tips)."""

from __future__ import annotations

import numpy as np

# Views as (horizontal axis, vertical axis) indices of world coordinates (x forward, y up, z right).
VIEWS = {"sagittal": (0, 1), "frontal": (2, 1), "transverse": (0, 2)}


def segments(model, q):
    """World line segments [(start, end, body_name)] of the model at configuration q (nq,)."""
    poses = model.forward_kinematics(np.asarray(q, dtype=float))
    points = model.point_positions(np.asarray(q, dtype=float))
    out = []
    for body in model.bodies:
        parent = body["parent"]
        if parent != "ground":
            out.append((poses[parent]["position"], poses[body["name"]]["position"], body["name"]))
    for name, info in model.points.items():
        out.append((poses[info["body"]]["position"], points[name], info["body"]))
    return out


def side_of(name: str) -> str:
    if name.endswith("_r"):
        return "right"
    if name.endswith("_l"):
        return "left"
    return "centre"


SIDE_COLOURS = {"right": "tab:red", "left": "tab:blue", "centre": "0.2"}


def draw(ax, model, q, view="sagittal", alpha=1.0, linewidth=2.0):
    """Draw the stick figure of configuration q on matplotlib axes in the given view."""
    h, v = VIEWS[view]
    for start, end, body in segments(model, q):
        colour = "tab:green" if "crutch" in body else SIDE_COLOURS[side_of(body)]
        ax.plot(
            [start[h], end[h]],
            [start[v], end[v]],
            color=colour,
            lw=linewidth,
            alpha=alpha,
            solid_capstyle="round",
        )
    ax.set_aspect("equal")
    ax.axhline(0.0, color="0.6", lw=0.8) if view != "transverse" else None
    labels = {0: "x forward [m]", 1: "y up [m]", 2: "z right [m]"}
    ax.set_xlabel(labels[h])
    ax.set_ylabel(labels[v])
    ax.set_title(view)
