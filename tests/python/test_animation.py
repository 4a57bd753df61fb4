"""Animation export: frames uniform in time (real time by default) rendered once and written as MP4 (the
ffmpeg bundled with imageio-ffmpeg) and GIF with the same frames; a clear reason when no ffmpeg is found
(never a silent skip); the frontal view only for models that move out of the sagittal plane; a colour key
naming the injured and healthy sides."""

import crutchgait
import crutchgait_test_support as fixtures
import imageio_ffmpeg
import numpy as np
import pytest
from crutchgait import animation, animation_writers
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


def _gif(path) -> tuple[int, int, tuple[int, int]]:
    """(frame count, total duration [ms], size) of a GIF."""
    with Image.open(path) as image:
        total = 0
        for i in range(image.n_frames):
            image.seek(i)
            total += image.info["duration"]
        return image.n_frames, total, image.size


def test_real_time_by_default_in_both_formats(result, tmp_path):
    files = animation.animate(result, tmp_path, fps=10)
    gif, mp4 = tmp_path / "animation.gif", tmp_path / "animation.mp4"
    frames = round(result.duration * 10)
    assert files == {"written": [gif, mp4], "skipped": {}, "frames": frames}
    gif_frames, gif_ms, gif_size = _gif(gif)
    assert gif_frames == frames
    assert gif_ms == pytest.approx(1000 * frames / 10, abs=10)  # plays as long as the motion lasts
    assert _decoded_frames(mp4) == (frames, gif_size)  # the same frames, two encoders


def test_frame_times_are_uniform_and_loop():
    class Cycle:
        time = np.array([0.0, 0.4, 1.7])
        duration = 1.7

    times = animation.frame_times(Cycle(), fps=20)
    assert len(times) == round(1.7 * 20)
    assert np.diff(times) == pytest.approx(np.full(len(times) - 1, 0.05))
    assert times[-1] < 1.7  # the end is the start a stride ahead: left out so the animation loops
    slow = animation.frame_times(Cycle(), fps=20, speed=0.5)
    assert len(slow) == 2 * len(times) and np.diff(slow)[0] == pytest.approx(0.025)
    assert list(animation.frame_times(Cycle(), frames=4)) == pytest.approx([0.0, 0.425, 0.85, 1.275])


def test_requested_frame_count(result, tmp_path):
    files = animation.animate(result, tmp_path, fps=10, frames=7)
    assert files["frames"] == 7
    assert _gif(tmp_path / "animation.gif")[0] == 7
    assert _decoded_frames(tmp_path / "animation.mp4")[0] == 7


def test_frames_come_from_the_interpolated_motion(result):
    model = result.model()
    times = animation.frame_times(result, fps=25)
    motion = animation.resample(result, model, times)
    knee = model.coordinate_names.index("knee_angle_r")
    assert motion.q[:, knee] == pytest.approx(
        np.interp(times, result.time, result.coordinates["knee_angle_r"])
    )
    weight = result.body_weight_n
    assert motion.forces_bw["foot_l"][0] == pytest.approx(result.grf["foot_l"]["force"][0] / weight)
    assert motion.percent[-1] == pytest.approx(100 * times[-1] / result.duration)


def test_gif_delays_keep_the_frame_rate_on_average():
    delays = animation_writers.gif_durations_ms(30, fps=30)
    assert all(d in (30, 40) for d in delays)  # GIF counts hundredths of a second
    assert sum(delays) == 1000
    assert animation_writers.gif_durations_ms(3, fps=20) == [50, 50, 50]


def test_2d_has_one_view_3d_two_and_a_colour_key(result, tmp_path):
    model = result.model()
    motion = animation.resample(result, model, animation.frame_times(result, frames=3))
    flat = animation.AnimationScene(result, model, motion)
    assert [f.view for f in flat.figures] == ["sagittal"]
    key = [t.get_text() for t in flat.fig.legends[0].get_texts()]
    assert key[:3] == ["injured side (right)", "healthy side (left)", "crutches"]
    assert any("contact force" in k for k in key)
    frame = flat.render(0, "real time")
    assert frame.shape[0] % 16 == 0 and frame.shape[1] % 16 == 0 and frame.dtype == np.uint8
    flat.close()
    fixtures.write_synthetic_result(str(tmp_path / "3d"), dimension="3d", nodes=9)
    spatial = crutchgait.load_result(tmp_path / "3d")
    model3 = spatial.model()
    scene = animation.AnimationScene(
        spatial, model3, animation.resample(spatial, model3, animation.frame_times(spatial, frames=3))
    )
    assert [f.view for f in scene.figures] == ["sagittal", "frontal"]
    scene.close()


def test_force_arrows_scale_with_body_weight(result):
    import matplotlib.pyplot as plt
    from crutchgait.stick_figure import ARROW_HEAD, ARROW_M_PER_BW, StickFigure

    fig, ax = plt.subplots()
    model = result.model()
    figure = StickFigure(ax, model, "sagittal", contacts=["foot_l", "crutch_r"])
    point = np.array([0.3, 0.0, 0.1])
    figure.pose(
        model.default_configuration(),
        {"foot_l": [0.1, 1.0, 0.0], "crutch_r": [0, 0.001, 0]},
        {"foot_l": point, "crutch_r": point},
    )
    start, tip = figure.arrows["foot_l"]._posA_posB
    assert start == pytest.approx((0.3, 0.0)) and tip == pytest.approx(
        (0.3 + 0.1 * ARROW_M_PER_BW, ARROW_M_PER_BW)
    )
    assert not figure.arrows["crutch_r"].get_visible()  # a force of 0.1 % body weight draws no arrow
    assert figure.arrows["foot_l"].get_mutation_scale() == ARROW_HEAD
    figure.pose(
        model.default_configuration(),
        {"foot_l": [0, 0.3, 0], "crutch_r": [0, 0, 0]},
        {"foot_l": point, "crutch_r": point},
    )
    assert figure.arrows["foot_l"].get_mutation_scale() == pytest.approx(ARROW_HEAD * 0.3 / 0.5)
    plt.close(fig)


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


def test_an_interrupted_animation_leaves_no_file(result, tmp_path, monkeypatch):
    calls = []

    def interrupt_at_the_third_frame(self, i, words):
        calls.append(i)
        if i == 2:
            raise KeyboardInterrupt
        return original(self, i, words)

    original = animation.AnimationScene.render
    monkeypatch.setattr(animation.AnimationScene, "render", interrupt_at_the_third_frame)
    with pytest.raises(KeyboardInterrupt):
        animation.animate(result, tmp_path, frames=5)
    assert calls == [0, 1, 2]
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # no partial GIF or MP4 left behind


def test_unknown_format_is_refused(result, tmp_path):
    with pytest.raises(ValueError, match="format 'avi': expected 'gif' or 'mp4'"):
        animation.animate(result, tmp_path, frames=2, formats=("avi",))


def test_strip_spans_the_cycle(result, tmp_path):
    strip = animation.frame_strip(result, tmp_path / "strip.png", frames=5)
    with Image.open(strip) as image:
        assert image.width > 2.5 * image.height  # five panels side by side
    assert [p.name for p in tmp_path.iterdir()] == ["strip.png"]  # no temporary file left
