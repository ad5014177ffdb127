import math

import numpy as np
import pytest

from sarbot.geometry import compose, invert, pose_delta, wrap_angle


def test_delta_then_compose_returns_the_pose():
    a, b = (1.0, -2.0, 2.8), (-3.5, 0.5, -2.9)
    assert compose(a, pose_delta(a, b)) == pytest.approx(b)


def test_delta_is_in_the_first_pose_frame():
    # facing north (yaw π/2), a point 1 m north is 1 m forward, one 1 m west is 1 m left
    assert pose_delta((0, 0, math.pi / 2), (0, 1, math.pi / 2)) == pytest.approx((1, 0, 0))
    assert pose_delta((0, 0, math.pi / 2), (-1, 0, math.pi / 2)) == pytest.approx((0, 1, 0))


def test_invert_composes_to_identity():
    p = (2.0, 3.0, 1.1)
    assert compose(p, invert(p)) == pytest.approx((0, 0, 0), abs=1e-12)


def test_wrap_angle():
    assert wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert wrap_angle(-math.pi) == pytest.approx(math.pi)
    assert np.allclose(wrap_angle(np.array([0.0, 2 * math.pi + 0.1])), [0.0, 0.1])
