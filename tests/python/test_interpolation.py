"""Values between the samples: the collocation polynomials through each interval's LGR nodes, a linear
fallback for other layouts."""

import crutchgait
import crutchgait_test_support as fixtures
import numpy as np
import pytest
from crutchgait import interpolation


def _lgr_times(edges, degree):
    support = interpolation.lgr_support(degree)
    inner = [a + (b - a) * support[:-1] for a, b in zip(edges[:-1], edges[1:], strict=True)]
    return np.concatenate([*inner, [edges[-1]]])


def test_lgr_support_points():
    # degree 3: the roots of P2 + P3 on [-1, 1] are -1 and (1 -+ sqrt(6)) / 5.
    expected = [0.0, (1 + (1 - np.sqrt(6)) / 5) / 2, (1 + (1 + np.sqrt(6)) / 5) / 2, 1.0]
    assert interpolation.lgr_support(3) == pytest.approx(expected, abs=1e-14)
    assert list(interpolation.lgr_support(1)) == [0.0, 1.0]


@pytest.mark.parametrize("degree", [1, 2, 3, 5])
def test_polynomials_of_the_degree_are_reproduced_on_a_nonuniform_mesh(degree):
    time = _lgr_times(np.array([0.0, 0.1, 0.25, 0.3, 0.6]), degree)
    interpolator = interpolation.SampleInterpolator(time, degree)
    assert interpolator.method == "collocation"
    # One polynomial per interval: a different cubic-or-lower in each, continuous at the mesh points.
    poly = np.poly1d(np.arange(1, degree + 2))
    values = np.column_stack([poly(time), 2.0 * poly(time)])
    at = np.linspace(0.0, 0.6, 77)
    assert interpolator(values, at) == pytest.approx(np.column_stack([poly(at), 2.0 * poly(at)]), rel=1e-12)


def test_samples_come_back_at_their_own_times():
    time = _lgr_times(np.linspace(0.0, 1.0, 5), 3)
    values = np.sin(7.0 * time)
    assert interpolation.SampleInterpolator(time, 3)(values, time) == pytest.approx(values, abs=1e-13)


def test_other_layouts_are_interpolated_linearly():
    time = np.linspace(0.0, 1.0, 13)  # uniform: not LGR nodes
    interpolator = interpolation.SampleInterpolator(time, 3)
    assert interpolator.method == "linear"
    assert interpolator(2.0 * time, [0.04, 0.5]) == pytest.approx([0.08, 1.0])
    assert interpolation.collocation_groups(_lgr_times(np.linspace(0, 1, 4), 3)[:-1], 3) is None


def test_a_synthetic_result_is_read_with_its_degree(tmp_path):
    fixtures.write_synthetic_result(str(tmp_path), nodes=9)
    r = crutchgait.load_result(tmp_path)
    interpolator = interpolation.interpolator(r)
    assert interpolator.method == "linear"  # the synthetic samples are uniform in time
    knee = r.coordinates["knee_angle_r"]
    assert interpolator(knee, r.time) == pytest.approx(knee)
