"""Animation export: MP4 through the ffmpeg bundled with imageio-ffmpeg, with the expected number of frames;
a clear reason when no ffmpeg is found (never a silent skip)."""

import crutchgait
import crutchgait_test_support as fixtures
import imageio_ffmpeg
import pytest
from crutchgait import animation
from PIL import Image


@pytest.fixture(scope="module")
def result(tmp_path_factory):
    folder = tmp_path_factory.mktemp("animation")
    fixtures.write_synthetic_result(str(folder), nodes=15)
    return crutchgait.load_result(folder)


def _decoded_frames(path) -> tuple[int, tuple[int, int]]:
    """(frame count, frame size) of a video, by decoding every frame with imageio-ffmpeg's ffmpeg."""
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    return sum(1 for _ in reader), tuple(meta["size"])


def test_mp4_and_gif_have_the_requested_frames(result, tmp_path):
    files = animation.animate(result, tmp_path, fps=10, frames=7)
    gif, mp4 = tmp_path / "animation.gif", tmp_path / "animation.mp4"
    assert files == {"written": [gif, mp4], "skipped": {}, "frames": 7}
    with Image.open(gif) as image:
        assert image.n_frames == 7
        gif_size = image.size
    assert mp4.stat().st_size > 0
    frames, size = _decoded_frames(mp4)
    assert frames == 7
    assert size == gif_size  # the same figure, two encoders


def test_every_sample_is_a_frame_by_default(result, tmp_path):
    files = animation.animate(result, tmp_path, formats=("mp4",))
    assert files["written"] == [tmp_path / "animation.mp4"]
    assert _decoded_frames(tmp_path / "animation.mp4")[0] == files["frames"] == len(result.time)


def test_mp4_without_ffmpeg_is_skipped_with_the_reason(result, tmp_path, monkeypatch):
    def no_ffmpeg():
        raise RuntimeError("No ffmpeg exe could be found")

    monkeypatch.setattr(imageio_ffmpeg, "get_ffmpeg_exe", no_ffmpeg)
    files = animation.animate(result, tmp_path, frames=3)
    assert files["written"] == [tmp_path / "animation.gif"]
    assert files["skipped"] == {
        "mp4": "imageio-ffmpeg found no ffmpeg program for MP4 (No ffmpeg exe could be found)"
    }
    assert not (tmp_path / "animation.mp4").exists()


def test_unknown_format_is_refused(result, tmp_path):
    with pytest.raises(ValueError, match="format 'avi': expected 'gif' or 'mp4'"):
        animation.animate(result, tmp_path, frames=2, formats=("avi",))
