"""The gait patterns as the engine registers them: names, contact schedules and their figure."""

import crutchgait
from crutchgait.patterns import CONTACTS, gait_patterns, plot_contact_schedules


def test_every_pattern_is_listed_with_a_schedule_for_every_contact():
    patterns = gait_patterns("right")
    assert [p.name for p in patterns] == ["swing-through", "three-point", "four-point", "two-point"]
    schema = {k["path"]: k for k in crutchgait.config_schema()}
    for p in patterns:
        assert p.name in schema["gait.pattern"]["expected"]
        assert set(p.swing) == set(CONTACTS)
        for windows in p.swing.values():
            assert all(0.0 <= a < b <= 1.0 for a, b in windows)
    four = next(p for p in patterns if p.name == "four-point")
    # One limb at a time: no two swing windows overlap, and each limb is loaded most of the cycle.
    spans = sorted(w for windows in four.swing.values() for w in windows)
    assert all(a[1] <= b[0] for a, b in zip(spans, spans[1:], strict=False))
    assert all(sum(b - a for a, b in w) <= 0.25 for w in four.swing.values())
    two = next(p for p in patterns if p.name == "two-point")
    assert two.swing["crutch_l"] == two.swing["foot_r"] and two.swing["crutch_r"] == two.swing["foot_l"]
    swing = next(p for p in patterns if p.name == "swing-through")
    assert swing.bears_weight["foot_r"] is False  # the injured foot never touches the ground


def test_the_schedule_follows_the_injured_side():
    right = {p.name: p for p in gait_patterns("right")}
    left = {p.name: p for p in gait_patterns("left")}
    assert right["four-point"].swing["foot_r"] == left["four-point"].swing["foot_l"]
    assert right["four-point"].swing["crutch_l"] == left["four-point"].swing["crutch_r"]


def test_the_contact_schedule_figure_is_written(tmp_path):
    out = plot_contact_schedules(tmp_path / "schedules.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 10_000


def test_an_unknown_side_is_a_user_error():
    import pytest

    expected = "injured_side: value 'middle': expected 'right' or 'left'"
    with pytest.raises(crutchgait.UserError, match=expected):
        gait_patterns("middle")
