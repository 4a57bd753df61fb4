"""Stick figures of a model drawn from its own topology: a line from each body's joint to its children's
joints, and from each body to its named points (feet outlines, crutch tips); contact forces as arrows. The
artists are made once and moved (`StickFigure.pose`), so an animation redraws nothing but the canvas."""

from __future__ import annotations

import numpy as np
from matplotlib.patches import FancyArrowPatch

from .limbs import FORCE_COLOUR, LimbKey

# Views as (horizontal axis, vertical axis) indices of world coordinates (x forward, y up, z right).
VIEWS = {"sagittal": (0, 1), "frontal": (2, 1), "transverse": (0, 2)}
AXIS_LABELS = {0: "x forward [m]", 1: "y up [m]", 2: "z right [m]"}

#: Arrow length per body weight of force [m].
ARROW_M_PER_BW = 0.4
#: Size of an arrow head [points] for forces of half a body weight and more.
ARROW_HEAD = 14.0
#: Forces below this share of body weight draw no arrow.
ARROW_MIN_BW = 0.01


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


class StickFigure:
    """The segments of a model (and optionally one force arrow per contact) on matplotlib axes in one view."""

    def __init__(
        self,
        ax,
        model,
        view="sagittal",
        key: LimbKey | None = None,
        contacts=(),
        linewidth=2.0,
        animated=False,
    ):
        """`animated` artists are left out of the canvas's own draw: an animation draws them on a saved
        background (blitting)."""
        self.model, self.view = model, view
        self.axes_indices = VIEWS[view]
        key = key or LimbKey({})
        bodies = [body for _, _, body in segments(model, model.default_configuration())]
        self.lines = [
            ax.plot(
                [], [], color=key.body_colour(b), lw=linewidth, solid_capstyle="round", animated=animated
            )[0]
            for b in bodies
        ]
        self.arrows = {}
        for name in contacts:
            arrow = FancyArrowPatch(
                (0, 0),
                (0, 0),
                arrowstyle="-|>",
                mutation_scale=ARROW_HEAD,
                shrinkA=0,
                shrinkB=0,  # from the contact point to the tip exactly
                color=FORCE_COLOUR,
                lw=2.0,
                zorder=3,
                animated=animated,
            )
            ax.add_patch(arrow)
            self.arrows[name] = arrow
        ax.set_aspect("equal")
        if view != "transverse":
            ax.axhline(0.0, color="0.6", lw=0.8)
        h, v = self.axes_indices
        ax.set_xlabel(AXIS_LABELS[h])
        ax.set_ylabel(AXIS_LABELS[v])

    @property
    def artists(self) -> list:
        return [*self.lines, *self.arrows.values()]

    def pose(self, q, forces_bw=None, points=None):
        """Move the segments to configuration q; forces_bw/points: {contact: (3,)} in body weights / m."""
        h, v = self.axes_indices
        for line, (start, end, _) in zip(self.lines, segments(self.model, q), strict=True):
            line.set_data([start[h], end[h]], [start[v], end[v]])
        for name, arrow in self.arrows.items():
            force, point = np.asarray(forces_bw[name]), np.asarray(points[name])
            size = np.linalg.norm(force)
            arrow.set_visible(bool(size >= ARROW_MIN_BW))
            if size >= ARROW_MIN_BW:
                tip = point + ARROW_M_PER_BW * force
                arrow.set_positions((point[h], point[v]), (tip[h], tip[v]))
                # A short arrow gets a smaller head, so that the head never hides how long it is.
                arrow.set_mutation_scale(float(np.clip(ARROW_HEAD * size / 0.5, 4.0, ARROW_HEAD)))


def draw(ax, model, q, view="sagittal", key: LimbKey | None = None, linewidth=2.0):
    """Draw the stick figure of configuration q on matplotlib axes in the given view."""
    StickFigure(ax, model, view, key, linewidth=linewidth).pose(q)
    ax.relim()
    ax.autoscale_view()
    ax.set_title(view)
