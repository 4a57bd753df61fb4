"""Figures: the expected panels (none without data), one legend per figure below the panels naming the
injured and healthy sides with their anatomical side, stance bars, totals and units, and overlays that
group the sides of several results by injured and healthy."""

import json
import shutil

import crutchgait
import crutchgait_test_support as fixtures
import matplotlib.pyplot as plt
import numpy as np
import pytest
from crutchgait import plots
from crutchgait.limbs import base_name
from crutchgait.stance import contact_stances


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    mtg = tmp_path_factory.mktemp("mtg")
    torque = tmp_path_factory.mktemp("torque")
    fixtures.write_synthetic_result(str(mtg), mtg=True, nodes=21)
    fixtures.write_synthetic_result(str(torque), nodes=31)
    return crutchgait.load_result(mtg), crutchgait.load_result(torque)


@pytest.fixture(scope="module")
def injured_left(results, tmp_path_factory):
    """The torque-driven result with the roles of the feet exchanged: the left side injured."""
    folder = tmp_path_factory.mktemp("left") / "run"
    shutil.copytree(results[1].path, folder)
    meta = json.loads((folder / "result.json").read_text())
    for c in meta["contacts"]:
        if c["kind"] == "foot":
            c["role"] = "injured" if c["side"] == "left" else "healthy"
    (folder / "result.json").write_text(json.dumps(meta))
    return crutchgait.load_result(folder)


def _legend(fig) -> list[str]:
    assert len(fig.legends) == 1, "one legend for the whole figure"
    assert all(ax.get_legend() is None for ax in fig.axes), "no legend on a panel"
    return [t.get_text() for t in fig.legends[0].get_texts()]


def _titles(fig) -> list[str]:
    return [ax.get_title() for ax in fig.axes if ax.get_title()]


def _line(ax, label):
    (line,) = [line for line in ax.lines if line.get_label() == label]
    return line


def test_figure_panels(results):
    r, _ = results
    expected = {
        plots.joint_angles_figure: len({base_name(n) for n in plots._rotations(r)}),
        plots.joint_torques_figure: len({base_name(n) for n in r.torques_actuator}),
        plots.activations_figure: len({base_name(n.split(":")[0]) for n in r.activations}),
        plots.convergence_figure: 2,
    }
    for make, panels in expected.items():
        fig = make(r)
        assert len(_titles(fig)) == panels, make.__name__
        assert all(ax.lines for ax in fig.axes if ax.get_title()), make.__name__
        plt.close(fig)


def test_every_figure_names_injured_and_healthy_sides(results):
    r, _ = results
    for make in (plots.joint_angles_figure, plots.joint_torques_figure, plots.activations_figure):
        fig = make(r)
        legend = _legend(fig)
        assert any(t.startswith("injured side (right)") for t in legend), make.__name__
        assert any(t.startswith("healthy side (left)") for t in legend), make.__name__
        assert legend.index(next(t for t in legend if "injured" in t)) == 0  # the injured side first
        plt.close(fig)
    fig = plots.grf_figure(r)
    assert {"injured foot (right)", "healthy foot (left)", "right crutch", "all contacts"} <= set(
        _legend(fig)
    )
    plt.close(fig)


def test_2d_grf_has_no_medio_lateral_panel_and_a_total(results):
    r, _ = results
    assert np.all(r.grf["foot_r"]["force"][:, 2] == 0)  # a 2D model
    fig = plots.grf_figure(r)
    titles = _titles(fig)
    assert not any("medio-lateral" in t for t in titles)
    assert titles == [
        "feet: anterior-posterior",
        "crutches: anterior-posterior",
        "all contacts: anterior-posterior",
        "feet: vertical",
        "crutches: vertical",
        "all contacts: vertical",
    ]
    vertical_feet, total = fig.axes[3], fig.axes[5]
    healthy = _line(vertical_feet, "healthy foot (left)").get_ydata()
    assert max(healthy) == pytest.approx(r.grf["foot_l"]["force"][:, 1].max() / r.body_weight_n)
    expected = sum(g["force"][:, 1] for g in r.grf.values()) / r.body_weight_n
    assert _line(total, "all contacts").get_ydata() == pytest.approx(expected)
    system = _line(total, "system weight (body and crutches)").get_ydata()
    assert system[0] == pytest.approx(r.system_weight_n / r.body_weight_n)
    assert fig.axes[4].get_xlabel() == "gait cycle [%]"
    plt.close(fig)


def test_3d_grf_keeps_its_medio_lateral_panels(tmp_path):
    fixtures.write_synthetic_result(str(tmp_path), dimension="3d", nodes=11)
    r = crutchgait.load_result(tmp_path)
    fig = plots.grf_figure(r)
    assert sum("medio-lateral" in t for t in _titles(fig)) == 3
    plt.close(fig)


def test_stance_bars_per_foot_and_crutch(results):
    r, _ = results
    fig = plots.joint_angles_figure(r)
    ax = fig.axes[0]
    bars = {p.get_label(): p for p in ax.patches if not p.get_label().startswith("_")}
    assert set(bars) == {
        "injured foot (right) stance",
        "healthy foot (left) stance",
        "right crutch stance",
        "left crutch stance",
    }
    stances = contact_stances(r)
    assert stances["foot_l"], "the synthetic healthy foot has a stance"
    start, end = stances["foot_l"][0]
    x = bars["healthy foot (left) stance"].get_x()
    assert x == pytest.approx(start) and bars["healthy foot (left) stance"].get_width() == pytest.approx(
        end - start
    )
    # The bars sit in a band below the data, not over it.
    data_low = min(line.get_ydata().min() for line in ax.lines)
    low, high = ax.get_ylim()
    assert low + 4 * 0.035 * (high - low) <= data_low + 1e-9
    plt.close(fig)


def test_torques_in_newton_metres_and_per_kilogram(results):
    r, _ = results
    fig = plots.joint_torques_figure(r)
    knee = next(ax for ax in fig.axes if ax.get_title() == "knee angle")
    assert knee.get_ylabel() == "torque [N·m]"
    (right,) = knee.child_axes
    assert right.get_ylabel() == "[N·m/kg]"
    fig.canvas.draw()
    per_kg = right.get_ylim()
    assert np.array(per_kg) * r.body_mass_kg == pytest.approx(np.array(knee.get_ylim()))
    assert r.body_mass_kg == pytest.approx(r.body_weight_n / 9.81, rel=1e-3)
    plt.close(fig)


def test_joint_loads_force_in_body_weights_moment_in_body_weight_heights(results):
    r, _ = results
    fig = plots.joint_loads_figure(r)
    titles = _titles(fig)
    groups = {base_name(j) for j in r.joint_loads if not j.startswith("ground")}
    assert len(titles) == 2 * len(groups)  # a force and a moment panel per joint, the root's left out
    assert titles[:4] == ["crutch grip: force", "crutch grip: moment", "wrist: force", "wrist: moment"]
    assert {"shoulder: force", "back: moment", "knee: force"} <= set(titles)
    shoulder = next(ax for ax in fig.axes if ax.get_title() == "shoulder: force")
    assert shoulder.get_ylabel() == "|F| [BW]"
    force = np.linalg.norm(r.joint_loads["shoulder_l"]["in_ground"]["force"], axis=1)
    assert _line(shoulder, "healthy side (left)").get_ydata() == pytest.approx(force / r.body_weight_n)
    knee = next(ax for ax in fig.axes if ax.get_title() == "knee: moment")
    assert knee.get_ylabel() == "|M| [BW·height]"
    moment = np.linalg.norm(r.joint_loads["knee_r"]["in_ground"]["moment"], axis=1)
    expected = moment / (r.body_weight_n * r.body_height_m)
    assert _line(knee, "injured side (right)").get_ydata() == pytest.approx(expected)
    assert any(t.startswith("injured side (right)") for t in _legend(fig))
    plt.close(fig)


def test_joint_load_moments_in_newton_metres_when_the_height_is_unknown(results, monkeypatch):
    r, _ = results
    monkeypatch.setitem(r.metadata["joint_loads"], "body_height_m", None)  # a run on a model file
    fig = plots.joint_loads_figure(r)
    knee = next(ax for ax in fig.axes if ax.get_title() == "knee: moment")
    assert knee.get_ylabel() == "|M| [N·m]"
    moment = np.linalg.norm(r.joint_loads["knee_r"]["in_ground"]["moment"], axis=1)
    assert _line(knee, "injured side (right)").get_ydata() == pytest.approx(moment)
    plt.close(fig)


def test_empty_residual_panels_are_dropped(results):
    r, _ = results
    fig = plots.residuals_figure(r)
    with_data = [n for n in r.residuals if np.abs(r.residuals[n]).max() > plots.EMPTY]
    assert len(_titles(fig)) == len(with_data)
    plt.close(fig)


def test_convergence_objective_linear_infeasibility_log(results):
    r, _ = results
    fig = plots.convergence_figure(r)
    objective, infeasibility = fig.axes
    assert objective.get_yscale() == "linear"
    assert infeasibility.get_yscale() == "log"
    assert _line(objective, "objective").get_ydata() == pytest.approx(r.history["objective"])  # signed
    assert any(p.get_label() == "restoration" for p in infeasibility.patches)
    plt.close(fig)


def test_plot_all_writes_png_and_pdf(results, tmp_path):
    mtg, torque = results
    written = plots.plot_all(mtg, tmp_path / "mtg")
    assert len(written) == 2 * len(plots.FIGURES)
    assert all(p.stat().st_size > 1000 for p in written)
    no_mtg = plots.plot_all(torque, tmp_path / "torque")
    assert len(no_mtg) == 2 * (len(plots.FIGURES) - 1)  # no activations without MTG
    assert sorted(p.name for p in (tmp_path / "torque").iterdir()) == sorted(p.name for p in no_mtg)


def test_compare_groups_sides_by_injured_and_healthy(results, injured_left, tmp_path):
    _, right = results
    written = plots.compare([right, injured_left], tmp_path, labels=["R", "L"])
    assert {p.name for p in written} >= {"compare_grf.png", "compare_joint_angles.pdf"}
    fig = plots.joint_angles_figure(right, results=[right, injured_left], labels=["R", "L"])
    hip = next(ax for ax in fig.axes if ax.get_title() == "hip flexion")
    injured_r, injured_l = _line(hip, "R: injured side (right)"), _line(hip, "L: injured side (left)")
    assert injured_r.get_linestyle() == injured_l.get_linestyle() == "-"  # the injured legs share a style
    assert _line(hip, "L: healthy side (right)").get_linestyle() == "--"
    assert injured_l.get_ydata() == pytest.approx(np.degrees(injured_left.coordinates["hip_flexion_l"]))
    assert injured_r.get_color() != injured_l.get_color()  # one colour per result
    legend = _legend(fig)
    assert legend[:4] == [
        "R: injured side (right)",
        "L: injured side (left)",
        "R: healthy side (left)",
        "L: healthy side (right)",
    ]
    plt.close(fig)
    with pytest.raises(ValueError, match="labels"):
        plots.compare([right, injured_left], tmp_path, labels=["one"])
