"""Obstacle evidence as both maps count it (navigation's grid, the safety layer's memory)."""

from sarbot.navigation.evidence import one_more_hit


def test_evidence_grows_by_one_up_to_its_clamp_and_keeps_what_lies_above():
    assert one_more_hit(0.0, 12) == 1.0
    assert one_more_hit(11.0, 12) == 12.0
    assert one_more_hit(12.0, 12) == 12.0  # clamped: a few frames seeing through the cell clear it again
    assert one_more_hit(2.5, 3) == 3.0
    assert one_more_hit(15.0, 12) == 15.0  # above the clamp (a lower one before): neither grows nor drops
