"""Stick-figure animation of a result: segments, feet, crutches and GRF arrows, sagittal and frontal views
side by side. GIF through matplotlib's PillowWriter; MP4 through matplotlib's FFMpegWriter with the ffmpeg
program bundled by the imageio-ffmpeg package (a dependency), so MP4 works on a fresh machine; a frame-strip
PNG for reports."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import animation as mpl_animation  # noqa: E402

from .stick_figure import VIEWS, draw  # noqa: E402

#: Arrow length per body weight of force [m].
ARROW_M_PER_BW = 0.4
VIEW_NAMES = ("sagittal", "frontal")


def ffmpeg_executable() -> tuple[str | None, str]:
    """(path of the ffmpeg program for MP4, '') or (None, why there is none).

    imageio-ffmpeg looks at $IMAGEIO_FFMPEG_EXE, then its bundled binary, then an ffmpeg on the PATH."""
    try:
        import imageio_ffmpeg
    except ImportError:
        return None, "the package imageio-ffmpeg is not installed (pip install imageio-ffmpeg) for MP4"
    try:
        return imageio_ffmpeg.get_ffmpeg_exe(), ""
    except RuntimeError as e:
        return None, f"imageio-ffmpeg found no ffmpeg program for MP4 ({e})"


def _frames(result, model, frames: int | None):
    q = result.configuration_matrix(model.coordinate_names)
    count = len(result.time) if frames is None else max(1, min(frames, len(result.time)))
    index = np.unique(np.linspace(0, len(result.time) - 1, count).round().astype(int))
    return q, index


def _limits(result, model, q):
    """Fixed axis limits per view covering the whole motion (all point positions plus a margin)."""
    points = model.point_positions(q)
    stacked = np.concatenate([np.atleast_2d(p) for p in points.values()], axis=0)
    lo, hi = stacked.min(axis=0), stacked.max(axis=0)
    lo, hi = np.minimum(lo, 0.0) - 0.15, hi + 0.15
    return {view: ((lo[h], hi[h]), (min(lo[v], -0.05), hi[v])) for view, (h, v) in VIEWS.items()}


def draw_frame(axes, result, model, q_row, k: int, limits):
    """Draw sample k of the result on the (sagittal, frontal) axes."""
    for ax, view in zip(axes, VIEW_NAMES, strict=True):
        ax.cla()
        draw(ax, model, q_row, view=view)
        h, v = VIEWS[view]
        for name, g in result.grf.items():
            force, point = g["force"][k], g["point"][k]
            if np.linalg.norm(force) < 1e-6 * result.body_weight_n:
                continue
            scale = ARROW_M_PER_BW / result.body_weight_n
            colour = "tab:green" if result.contact_info(name)["kind"] == "crutch" else "tab:purple"
            ax.annotate(
                "",
                xy=(point[h] + scale * force[h], point[v] + scale * force[v]),
                xytext=(point[h], point[v]),
                arrowprops={"arrowstyle": "->", "color": colour, "lw": 1.5},
            )
        (x0, x1), (y0, y1) = limits[view]
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_title(f"{view} — {result.gait_cycle_percent[k]:.0f}% gait cycle")


def animate(
    result,
    out_dir: str | Path | None = None,
    *,
    fps: int = 20,
    frames: int | None = None,
    formats=("gif", "mp4"),
    stem: str = "animation",
) -> dict:
    """Write the animation; returns {'written': [paths], 'skipped': {format: reason}, 'frames': count}.

    A format that cannot be written (MP4 without an ffmpeg program) is listed in 'skipped' with the reason;
    the CLI prints it."""
    for fmt in formats:
        if fmt not in ("gif", "mp4"):
            raise ValueError(f"animate: format '{fmt}': expected 'gif' or 'mp4'")
    out = Path(out_dir) if out_dir is not None else result.path
    out.mkdir(parents=True, exist_ok=True)
    model = result.model()
    q, index = _frames(result, model, frames)
    limits = _limits(result, model, q)
    fig, axes = plt.subplots(1, 2, figsize=(11, 5), gridspec_kw={"width_ratios": [2, 1]})
    anim = mpl_animation.FuncAnimation(
        fig,
        lambda i: draw_frame(axes, result, model, q[index[i]], index[i], limits),
        frames=len(index),
        blit=False,
    )
    written, skipped = [], {}
    for fmt in formats:
        path = out / f"{stem}.{fmt}"
        if fmt == "gif":
            anim.save(path, writer=mpl_animation.PillowWriter(fps=fps))
            written.append(path)
        elif fmt == "mp4":
            ffmpeg, reason = ffmpeg_executable()
            if ffmpeg is None:
                skipped["mp4"] = reason
                continue
            with matplotlib.rc_context({"animation.ffmpeg_path": ffmpeg}):
                anim.save(path, writer=mpl_animation.FFMpegWriter(fps=fps))
            written.append(path)
    plt.close(fig)
    return {"written": written, "skipped": skipped, "frames": len(index)}


def frame_strip(
    result, out_path: str | Path | None = None, *, frames: int = 6, view: str = "sagittal"
) -> Path:
    """A row of `frames` stick figures evenly spread over the cycle (one panel each), as a PNG."""
    path = Path(out_path) if out_path is not None else result.path / "frames.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    model = result.model()
    q, index = _frames(result, model, frames)
    limits = _limits(result, model, q)
    fig, axes = plt.subplots(1, len(index), figsize=(2.6 * len(index), 4.2), squeeze=False)
    h, v = VIEWS[view]
    for ax, k in zip(axes[0], index, strict=True):
        draw(ax, model, q[k], view=view)
        for g in result.grf.values():
            force, point = g["force"][k], g["point"][k]
            scale = ARROW_M_PER_BW / result.body_weight_n
            ax.annotate(
                "",
                xy=(point[h] + scale * force[h], point[v] + scale * force[v]),
                xytext=(point[h], point[v]),
                arrowprops={"arrowstyle": "->", "color": "tab:purple", "lw": 1.2},
            )
        # A window of the same width around each frame's pelvis, so the figures stay large.
        (_, _), (y0, y1) = limits[view]
        centre = q[k, model.coordinate_names.index("pelvis_tx")] if h == 0 else 0.0
        ax.set_xlim(centre - 0.9, centre + 0.9)
        ax.set_ylim(y0, y1)
        ax.set_title(f"{result.gait_cycle_percent[k]:.0f}%")
    fig.suptitle(f"{view} view over the gait cycle")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
