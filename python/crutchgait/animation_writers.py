"""Writers that take rendered RGB frames one at a time and write them into every requested format: MP4
(H.264) through imageio-ffmpeg's bundled ffmpeg, GIF through Pillow. Each writes under a temporary name,
renamed when the last frame is in; an exception (Ctrl-C) removes the partial files and writes nothing."""

from __future__ import annotations

import contextlib
from pathlib import Path

import numpy as np

from .atomic_files import partial_path, replace_partial

FORMATS = ("gif", "mp4")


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


def gif_durations_ms(frames: int, fps: float) -> list[int]:
    """Per-frame GIF delays [ms]. GIF counts delays in hundredths of a second, so each delay is rounded such
    that the running total stays within 5 ms of frame / fps: the GIF keeps the frame rate on average."""
    ends = np.round(100.0 * np.arange(1, frames + 1) / fps)
    return [int(10 * d) for d in np.diff(np.concatenate([[0.0], ends]))]


class Mp4Writer:
    def __init__(self, path: Path, size: tuple[int, int], fps: float):
        import imageio_ffmpeg

        self.path, self.partial = path, partial_path(path)
        self.stream = imageio_ffmpeg.write_frames(
            str(self.partial), size, fps=fps, quality=7, ffmpeg_log_level="error"
        )
        self.stream.send(None)

    def add(self, frame: np.ndarray):
        self.stream.send(np.ascontiguousarray(frame))

    def finish(self):
        self.stream.close()
        replace_partial(self.partial, self.path)

    def abort(self):
        with contextlib.suppress(Exception):
            self.stream.close()
        self.partial.unlink(missing_ok=True)


class GifWriter:
    """Frames quantised to the palette of the first one (it shows every colour of the key), saved at once."""

    def __init__(self, path: Path, fps: float):
        self.path, self.partial, self.fps = path, partial_path(path), fps
        self.images = []

    def add(self, frame: np.ndarray):
        from PIL import Image

        image = Image.fromarray(frame)
        if not self.images:
            self.images.append(image.quantize(colors=96))
        else:
            self.images.append(image.quantize(palette=self.images[0], dither=Image.Dither.NONE))

    def finish(self):
        first, *rest = self.images
        first.save(
            self.partial,
            format="GIF",
            save_all=True,
            append_images=rest,
            duration=gif_durations_ms(len(self.images), self.fps),
            loop=0,
        )
        replace_partial(self.partial, self.path)

    def abort(self):
        self.images.clear()
        self.partial.unlink(missing_ok=True)


class FrameWriters:
    """One writer per requested format; `written` the finished files, `skipped` {format: reason}."""

    def __init__(self, paths: dict[str, Path], size: tuple[int, int], fps: float):
        self.writers, self.skipped, self.written = {}, {}, []
        for fmt, path in paths.items():
            if fmt == "mp4":
                ffmpeg, reason = ffmpeg_executable()
                if ffmpeg is None:
                    self.skipped["mp4"] = reason
                    continue
                self.writers[fmt] = Mp4Writer(path, size, fps)
            else:
                self.writers[fmt] = GifWriter(path, fps)

    def add(self, frame: np.ndarray):
        for writer in self.writers.values():
            writer.add(frame)

    def finish(self):
        pending = list(self.writers.values())
        try:
            while pending:
                pending[0].finish()
                self.written.append(pending.pop(0).path)
        except BaseException:
            for writer in pending:
                writer.abort()
            raise

    def abort(self):
        for writer in self.writers.values():
            writer.abort()


@contextlib.contextmanager
def frame_writers(paths: dict[str, Path], size: tuple[int, int], fps: float):
    """FrameWriters for the block: finished (files renamed into place) when it completes, aborted (partial
    files removed) when it raises."""
    writers = FrameWriters(paths, size, fps)
    try:
        yield writers
    except BaseException:
        writers.abort()
        raise
    writers.finish()
