"""Stance of a contact: where its vertical force exceeds the threshold, the crossings placed between the
samples; and the words and colours of the sides with and without roles."""

import pytest
from crutchgait.limbs import LimbKey
from crutchgait.stance import stance_intervals


def test_stance_intervals_with_crossings_between_samples():
    percent = [0, 10, 20, 30, 40, 50]
    force = [0.5, 0.5, 0.0, 0.0, 0.3, 0.5]
    # Falls through 0.1 four fifths of the way from 10 % to 20 %, rises through it a third of the way on.
    intervals = stance_intervals(percent, force, threshold=0.1)
    assert [x for interval in intervals for x in interval] == pytest.approx([0, 18, 100 / 3, 50])
    assert stance_intervals(percent, [0.0] * 6, threshold=0.1) == []
    assert stance_intervals(percent, [1.0] * 6, threshold=0.1) == [(0, 50)]


def test_limb_key_with_and_without_roles():
    key = LimbKey({"right": "healthy", "left": "injured"})
    assert key.sides_by_role() == ["left", "right"]
    assert key.words("left", "foot") == "injured foot (left)"
    assert (key.colour("left"), key.style("left")) == ("tab:red", "-")
    assert (key.colour("right"), key.style("right")) == ("tab:blue", "--")
    assert key.body_colour("crutch_l") == "tab:green" and key.body_colour("femur_l") == "tab:red"
    plain = LimbKey({})
    assert plain.words("right", "side") == "right side" and plain.sides_by_role() == ["right", "left"]
