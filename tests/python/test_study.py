"""Study files and the continuation plan, without solving: every mistake in a study file is a UserError
naming its key before any solve; the points, their folder names and their continuation order."""

from __future__ import annotations

from pathlib import Path

import crutchgait
import pytest
from crutchgait.study import load_study
from crutchgait.study_plan import continuation_plan

ROOT = Path(__file__).resolve().parents[2]
BASE = ROOT / "examples" / "three_point_2d_mtg.toml"


def study_file(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "study.toml"
    path.write_text(f'base = "{BASE}"\n' + text)
    return path


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ('[axes]\n"gait.sped" = [0.5]\n', "axes.\"gait.sped\": unknown key (did you mean 'gait.speed'?)"),
        ('[axes]\n"gait.speed" = []\n', 'axes."gait.speed": value []: expected a non-empty list'),
        ('[axes]\n"gait.speed" = [0.5, 9.0]\n', 'axes."gait.speed": value 9.0: expected a number in'),
        ('[axes]\n"gait.speed" = [0.5, 0.5]\n', 'axes."gait.speed": value [0.5, 0.5]: a value appears twice'),
        ('[axes]\n"gait.speed" = 0.5\n', 'axes."gait.speed": value 0.5: expected a non-empty list'),
        ('mode = "grid"\n[axes]\n"gait.speed" = [0.5]\n', "mode: value 'grid': expected one of 'product'"),
        ('chains = 0\n[axes]\n"gait.speed" = [0.5]\n', "chains: value 0: expected a positive integer"),
        ('speed = 1\n[axes]\n"gait.speed" = [0.5]\n', "speed: unknown key; valid keys: base, axes, mode"),
        ("[axes]\n", "axes: expected a table of at least one"),
        (
            'mode = "zip"\n[axes]\n"gait.speed" = [0.5, 0.6]\n"gait.stride" = [1.0]\n',
            'expected lists of one length ("gait.speed": 2, "gait.stride": 1)',
        ),
    ],
)
def test_a_bad_study_file_names_the_key(tmp_path, text, fragment):
    with pytest.raises(crutchgait.UserError) as error:
        load_study(study_file(tmp_path, text))
    assert fragment in str(error.value)


def test_a_missing_base_names_it(tmp_path):
    path = tmp_path / "study.toml"
    path.write_text('base = "nowhere.toml"\n[axes]\n"gait.speed" = [0.5]\n')
    with pytest.raises(crutchgait.UserError, match="base: value 'nowhere.toml': no such configuration file"):
        load_study(path)


def test_every_point_is_checked_before_any_solve(tmp_path):
    """An unknown muscle group is known only with the model: the check of every point (crutchgait check)
    finds it, names the point, and nothing is solved."""
    path = study_file(tmp_path, '[axes]\n"actuation.weakness.knee_extension_x" = [0.5]\n')
    with pytest.raises(crutchgait.UserError, match="point knee_extension_x_0.5: .*knee_extension_x"):
        crutchgait.sweep(path, tmp_path / "out", workers=1, progress=False)
    assert not (tmp_path / "out" / "points").exists()


def test_the_shipped_study_loads():
    study = load_study(ROOT / "examples" / "studies" / "knee_weakness_speed.toml")
    assert len(study.points) == 9
    assert study.base.source == str(BASE)


def test_points_are_the_product_or_the_zip_of_the_axes(tmp_path):
    axes = '[axes]\n"gait.speed" = [0.5, 0.6]\n"actuation.weakness.knee_extension_r" = [1.0, 0.7]\n'
    product = load_study(study_file(tmp_path, axes))
    assert [p.name for p in product.points] == [
        "speed_0.5__knee_extension_r_1.0",
        "speed_0.5__knee_extension_r_0.7",
        "speed_0.6__knee_extension_r_1.0",
        "speed_0.6__knee_extension_r_0.7",
    ]
    config = product.point_config(product.points[1])
    assert config["gait.speed"] == 0.5
    assert config["actuation.weakness"] == {"knee_extension_r": 0.7}
    zipped = load_study(study_file(tmp_path, 'mode = "zip"\n' + axes))
    assert [p.values for p in zipped.points] == [
        {"gait.speed": 0.5, "actuation.weakness.knee_extension_r": 1.0},
        {"gait.speed": 0.6, "actuation.weakness.knee_extension_r": 0.7},
    ]


def test_string_values_give_filesystem_safe_names(tmp_path):
    study = load_study(study_file(tmp_path, '[axes]\n"gait.pattern" = ["three-point", "swing-through"]\n'))
    assert [p.name for p in study.points] == ["pattern_three-point", "pattern_swing-through"]


def grid_study(tmp_path, speeds: int, strengths: int):
    speed = ", ".join(f"{0.5 + 0.05 * k:.2f}" for k in range(speeds))
    strength = ", ".join(f"{1.0 - 0.1 * k:.1f}" for k in range(strengths))
    text = f'[axes]\n"actuation.weakness.knee_extension_r" = [{strength}]\n"gait.speed" = [{speed}]\n'
    return load_study(study_file(tmp_path, text))


def test_the_serpentine_steps_one_grid_neighbour_at_a_time(tmp_path):
    """The axis of the most values innermost, reversed on every outer step: consecutive points differ by
    one step on one axis."""
    study = grid_study(tmp_path, speeds=4, strengths=3)
    (chain,) = continuation_plan(study.points, study.axes, 1, study.mode).chains
    speeds, strengths = study.axes["gait.speed"], study.axes["actuation.weakness.knee_extension_r"]
    knee = "actuation.weakness.knee_extension_r"
    index = [(strengths.index(p.values[knee]), speeds.index(p.values["gait.speed"])) for p in chain]
    assert index[:5] == [(0, 0), (0, 1), (0, 2), (0, 3), (1, 3)]
    assert sorted(index) == [(i, j) for i in range(3) for j in range(4)]
    assert all(abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1 for a, b in zip(index, index[1:], strict=False))


def test_chains_cover_every_point_once_and_warm_start_from_a_success(tmp_path):
    study = grid_study(tmp_path, speeds=10, strengths=5)
    plan = continuation_plan(study.points, study.axes, 2, study.mode)
    assert [len(c) for c in plan.chains] == [25, 25]
    assert sorted(p.name for c in plan.chains for p in c) == sorted(p.name for p in study.points)
    first, second, third = plan.chains[0][:3]
    assert plan.neighbours(first, lambda n: True) is None  # a seed starts cold
    assert plan.neighbours(second, lambda n: True) == first.name
    assert plan.neighbours(third, lambda n: n != second.name) == first.name  # the failed one is skipped
    assert plan.neighbours(third, lambda n: False) is None
    assert continuation_plan(study.points, study.axes, 2, study.mode) == plan  # the same plan every time
