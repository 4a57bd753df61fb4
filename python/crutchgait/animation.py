"""Stick-figure animation of a result in true time: frames at uniform times (real time by default) with the
pose and contact forces evaluated from the collocation polynomials between the samples (`interpolation`),
the injured and healthy sides and the crutches in the colours of their key, contact forces as arrows, the
frontal view only when the model moves out of the sagittal plane. Every frame is rendered once and handed to
every format: MP4 through the ffmpeg program bundled by the imageio-ffmpeg package (a dependency), GIF
through Pillow. Each file is written under a temporary name and renamed when complete. `frame_strip` draws
a PNG of a few frames for reports with the same artists."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .animation_writers import FORMATS, frame_writers  # noqa: E402
from .interpolation import interpolator  # noqa: E402
from .limbs import FORCE_COLOUR, ROLE_COLOURS, LimbKey  # noqa: E402
from .panel_grid import PanelFigure, PanelGrid  # noqa: E402
from .stick_figure import ARROW_M_PER_BW, VIEWS, StickFigure  # noqa: E402

DEFAULT_FPS = 20
#: Pixels per inch of the frames; with the figure sizes below, frame sizes are multiples of 16 pixels.
DPI = 96
#: Height of the axes of each view [in].
VIEW_HEIGHT = 4.0
#: Range of out-of-plane (z) motion of the model's points above which the frontal view is drawn [m].
FRONTAL_MOTION_M = 1e-3


@dataclass
class Motion:
    """A result evaluated at frame times: configurations and contact forces (in body weights) and points."""

    time: np.ndarray
    percent: np.ndarray
    q: np.ndarray
    forces_bw: dict[str, np.ndarray]
    points: dict[str, np.ndarray]

    def frame(self, i: int):
        return (
            self.q[i],
            {n: f[i] for n, f in self.forces_bw.items()},
            {n: p[i] for n, p in self.points.items()},
        )


def frame_times(
    result, fps: float = DEFAULT_FPS, speed: float = 1.0, frames: int | None = None
) -> np.ndarray:
    """Uniform frame times over the cycle [t0, t0 + duration): one every speed / fps seconds (real time for
    speed 1), or `frames` of them when given. The last frame stops short of the end, whose pose is the first
    one a stride ahead, so the animation loops."""
    if fps <= 0 or speed <= 0:
        raise ValueError(f"frame_times: fps {fps} and speed {speed} must be positive")
    t0 = float(result.time[0])
    if frames is not None:
        if frames < 1:
            raise ValueError(f"frame_times: {frames} frames: expected at least 1")
        return t0 + result.duration * np.arange(frames) / frames
    step = speed / fps
    return t0 + step * np.arange(max(1, round(result.duration / step)))


def resample(result, model, times) -> Motion:
    """The result's pose and contact forces at `times`, from the collocation polynomials."""
    at = interpolator(result)
    times = np.asarray(times, dtype=float)
    weight = result.body_weight_n
    return Motion(
        time=times,
        percent=result.cycle_percent(times),
        q=at(result.configuration_matrix(model.coordinate_names), times),
        forces_bw={n: at(g["force"], times) / weight for n, g in result.grf.items()},
        points={n: at(g["point"], times) for n, g in result.grf.items()},
    )


def has_frontal_motion(model, q) -> bool:
    """Whether any point of the model moves sideways (z) by more than FRONTAL_MOTION_M over the motion."""
    for positions in model.point_positions(q).values():
        z = np.atleast_2d(positions)[:, 2]
        if z.max() - z.min() > FRONTAL_MOTION_M:
            return True
    return False


def _limits(model, q):
    """Fixed axis limits per view covering the whole motion (all point positions plus a margin)."""
    points = model.point_positions(q)
    stacked = np.concatenate([np.atleast_2d(p) for p in points.values()], axis=0)
    lo, hi = np.minimum(stacked.min(axis=0), 0.0) - 0.15, stacked.max(axis=0) + 0.15
    return {view: ((lo[h], hi[h]), (min(lo[v], -0.05), hi[v])) for view, (h, v) in VIEWS.items()}


def _span(limits) -> float:
    return limits[1] - limits[0]


def _whole_blocks(inches: float, block_pixels: int = 16) -> float:
    """`inches` rounded up to a whole number of blocks of pixels at DPI."""
    return math.ceil(inches * DPI / block_pixels) * block_pixels / DPI


def colour_key(key: LimbKey) -> list:
    """Legend handles: each side by its role, the crutches, the trunk and the force arrows."""
    from matplotlib.lines import Line2D

    handles = [
        Line2D([], [], color=key.colour(s), lw=2.5, label=key.words(s, "side")) for s in key.sides_by_role()
    ]
    handles.append(Line2D([], [], color=ROLE_COLOURS["crutch"], lw=2.5, label="crutches"))
    handles.append(Line2D([], [], color=ROLE_COLOURS["centre"], lw=2.5, label="pelvis and trunk"))
    handles.append(
        Line2D(
            [],
            [],
            color=FORCE_COLOUR,
            lw=1.6,
            marker=">",
            label=f"contact force ({ARROW_M_PER_BW:g} m per body weight)",
        )
    )
    return handles


class AnimationScene:
    """The figure of the animation: one axes per view, the stick figure and arrows on each, a colour key."""

    def __init__(self, result, model, motion: Motion):
        self.motion = motion
        views = ["sagittal", "frontal"] if has_frontal_motion(model, motion.q) else ["sagittal"]
        limits = _limits(model, motion.q)
        # Axes as tall as VIEW_HEIGHT with the aspect of their limits; the figure around them rounded up
        # to whole 16-pixel blocks, as the video encoder wants.
        widths = [VIEW_HEIGHT * _span(limits[v][0]) / _span(limits[v][1]) for v in views]
        margins = {"left": 0.8, "right": 0.3, "top": 0.75, "bottom": 1.05, "gap": 0.8}
        width = _whole_blocks(
            max(6.0, sum(widths) + margins["left"] + margins["right"] + margins["gap"] * (len(views) - 1))
        )
        height = _whole_blocks(VIEW_HEIGHT + margins["top"] + margins["bottom"])
        self.fig, axes = plt.subplots(
            1,
            len(views),
            figsize=(width, height),
            dpi=DPI,
            squeeze=False,
            gridspec_kw={"width_ratios": widths},
        )
        key = LimbKey.of(result)
        self.figures = []
        for ax, view in zip(axes[0], views, strict=True):
            self.figures.append(StickFigure(ax, model, view, key, contacts=list(result.grf), animated=True))
            (x0, x1), (y0, y1) = limits[view]
            ax.set_xlim(x0, x1)
            ax.set_ylim(y0, y1)
            ax.set_title(view)
        self.fig.legend(handles=colour_key(key), loc="lower center", ncol=3, frameon=False, fontsize="small")
        self.clock = self.fig.suptitle("", animated=True)
        used = sum(widths) + margins["gap"] * (len(views) - 1)
        side = (width - used) / 2
        self.fig.subplots_adjust(
            left=side / width,
            right=1 - side / width,
            top=1 - margins["top"] / height,
            bottom=margins["bottom"] / height,
            wspace=margins["gap"] / (sum(widths) / len(views)),
        )
        # Axes, ticks and the key drawn once; each frame draws only the moving artists over them.
        self.fig.canvas.draw()
        self.background = self.fig.canvas.copy_from_bbox(self.fig.bbox)

    def render(self, i: int, speed_words: str) -> np.ndarray:
        """Frame i as an (height, width, 3) uint8 RGB image."""
        q, forces, points = self.motion.frame(i)
        canvas = self.fig.canvas
        canvas.restore_region(self.background)
        for figure in self.figures:
            figure.pose(q, forces, points)
            for artist in figure.artists:
                self.fig.draw_artist(artist)
        self.clock.set_text(
            f"t = {self.motion.time[i]:.2f} s, {self.motion.percent[i]:.0f} % of the gait cycle "
            f"({speed_words})"
        )
        self.fig.draw_artist(self.clock)
        return np.asarray(canvas.buffer_rgba())[:, :, :3].copy()

    def close(self):
        plt.close(self.fig)


def _speed_words(speed: float, frames: int | None) -> str:
    if frames is not None:
        return f"{frames} frames per cycle"
    return "real time" if speed == 1.0 else f"{speed:g} x real time"


def animate(
    result,
    out_dir: str | Path | None = None,
    *,
    fps: float = DEFAULT_FPS,
    speed: float = 1.0,
    frames: int | None = None,
    formats=("gif", "mp4"),
    stem: str = "animation",
) -> dict:
    """Write the animation; returns {'written': [paths], 'skipped': {format: reason}, 'frames': count}.

    Frames are `speed` / `fps` seconds of the motion apart (real time by default), or `frames` spread
    uniformly over the cycle. A format that cannot be written (MP4 without an ffmpeg program) is listed in
    'skipped' with the reason; the CLI prints it."""
    for fmt in formats:
        if fmt not in FORMATS:
            raise ValueError(f"animate: format '{fmt}': expected 'gif' or 'mp4'")
    out = Path(out_dir) if out_dir is not None else result.path
    out.mkdir(parents=True, exist_ok=True)
    model = result.model()
    motion = resample(result, model, frame_times(result, fps, speed, frames))
    scene = AnimationScene(result, model, motion)
    words = _speed_words(speed, frames)
    try:
        first = scene.render(0, words)
        size = (first.shape[1], first.shape[0])
        with frame_writers({fmt: out / f"{stem}.{fmt}" for fmt in formats}, size, fps) as writers:
            writers.add(first)
            for i in range(1, len(motion.time)):
                writers.add(scene.render(i, words))
    finally:
        scene.close()
    return {"written": writers.written, "skipped": writers.skipped, "frames": len(motion.time)}


def frame_strip(
    result, out_path: str | Path | None = None, *, frames: int = 6, view: str = "sagittal"
) -> Path:
    """A row of `frames` stick figures at uniform times over the cycle, from its start (one panel each, with
    the contact forces and the colour key of the animation), as a PNG."""
    from .atomic_files import written_atomically

    path = Path(out_path) if out_path is not None else result.path / "frames.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    model = result.model()
    times = frame_times(result, frames=max(1, frames))
    motion = resample(result, model, times)
    limits = _limits(model, motion.q)
    key = LimbKey.of(result)
    panels = PanelFigure(len(times), len(times), PanelGrid(panel=(2.2, 2.3), left=0.6, column_gap=0.25))
    h, _ = VIEWS[view]
    pelvis = model.coordinate_names.index("pelvis_tx")
    for i, ax in enumerate(panels.axes):
        StickFigure(ax, model, view, key, contacts=list(result.grf)).pose(*motion.frame(i))
        # A window of the same width around each frame's pelvis, so the figures stay large.
        centre = motion.q[i, pelvis] if h == 0 else 0.0
        ax.set_xlim(centre - 0.9, centre + 0.9)
        ax.set_ylim(*limits[view][1])
        ax.set_title(f"{motion.percent[i]:.0f} % ({motion.time[i]:.2f} s)")
        if i > 0:
            ax.set_ylabel("")
            ax.tick_params(labelleft=False)
    panels.legend(colour_key(key), columns=5)
    panels.title(f"{view} view over the gait cycle")
    try:
        with written_atomically(path) as partial:
            panels.fig.savefig(partial, dpi=110, format="png")
    finally:
        plt.close(panels.fig)
    return path
