"""Figures and animation: non-empty files with the expected panels and frames."""

import crutchgait
import crutchgait_test_support as fixtures
import matplotlib.pyplot as plt
import pytest
from crutchgait import animation, plots
from PIL import Image


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    mtg = tmp_path_factory.mktemp("mtg")
    torque = tmp_path_factory.mktemp("torque")
    fixtures.write_synthetic_result(str(mtg), mtg=True, nodes=21)
    fixtures.write_synthetic_result(str(torque), nodes=31)
    return crutchgait.load_result(mtg), crutchgait.load_result(torque)


def _panels(fig):
    return len([ax for ax in fig.axes if ax.get_visible()])


def test_figure_panels(results):
    r, _ = results
    joints = {plots._base(n) for n in r.coordinates if n in plots._rotations(r)}
    expected = {
        plots.grf_figure: 6,
        plots.joint_angles_figure: len(joints),
        plots.joint_torques_figure: len({plots._base(n) for n in r.torques_id}),
        plots.activations_figure: len({plots._base(n.split(":")[0]) for n in r.activations}),
        plots.residuals_figure: len(r.residuals),
        plots.convergence_figure: 2,
    }
    for make, panels in expected.items():
        fig = make(r)
        assert _panels(fig) == panels, make.__name__
        assert all(ax.lines for ax in fig.axes), make.__name__
        plt.close(fig)


def test_grf_in_body_weights_with_named_sides(results):
    r, _ = results
    fig = plots.grf_figure(r)
    vertical_foot = fig.axes[2]
    labels = {line.get_label(): line for line in vertical_foot.lines}
    assert "right foot (injured)" in labels and "left foot (healthy)" in labels
    y = labels["left foot (healthy)"].get_ydata()
    assert max(y) == pytest.approx(r.grf["foot_l"]["force"][:, 1].max() / r.body_weight_n)
    assert fig.axes[4].get_xlabel() == "gait cycle [%]"  # bottom row (shared x)
    plt.close(fig)


def test_convergence_marks_restoration(results):
    r, _ = results
    fig = plots.convergence_figure(r)
    assert fig.axes[1].get_yscale() == "log"
    assert any(p.get_label() == "restoration" for p in fig.axes[1].patches)
    plt.close(fig)


def test_plot_all_writes_png_and_pdf(results, tmp_path):
    mtg, torque = results
    written = plots.plot_all(mtg, tmp_path / "mtg")
    assert len(written) == 2 * len(plots.FIGURES)
    assert all(p.stat().st_size > 1000 for p in written)
    no_mtg = plots.plot_all(torque, tmp_path / "torque")
    assert len(no_mtg) == 2 * (len(plots.FIGURES) - 1)  # no activations without MTG


def test_compare_overlays_results(results, tmp_path):
    mtg, torque = results
    written = plots.compare([mtg, torque], tmp_path, labels=["MTG", "torque"])
    assert {p.name for p in written} >= {"compare_grf.png", "compare_joint_angles.pdf"}
    fig = plots.grf_figure(mtg, results=[mtg, torque], labels=["MTG", "torque"])
    labels = [line.get_label() for line in fig.axes[2].lines]
    assert "MTG: right foot (injured)" in labels and "torque: left foot (healthy)" in labels
    plt.close(fig)
    with pytest.raises(ValueError, match="labels"):
        plots.compare([mtg, torque], tmp_path, labels=["one"])


def test_animation_frames_and_strip(results, tmp_path):
    r, _ = results
    files = animation.animate(r, tmp_path, fps=10, frames=7)
    gif = tmp_path / "animation.gif"
    assert gif in files["written"] and files["frames"] == 7
    with Image.open(gif) as image:
        assert image.n_frames == 7
    if "mp4" in files["skipped"]:
        assert "ffmpeg" in files["skipped"]["mp4"]
    else:
        assert (tmp_path / "animation.mp4").stat().st_size > 0
    strip = animation.frame_strip(r, tmp_path / "strip.png", frames=5)
    with Image.open(strip) as image:
        assert image.width > 2.5 * image.height  # five panels side by side
