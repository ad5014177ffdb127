import numpy as np
import pytest

from types import SimpleNamespace

from sarbot.config import SafetyConfig
from sarbot.control.safety import SafetyLayer, speed_cap
from sarbot.msgs import NS_PER_S as NS
from sarbot.msgs import MotorCommand, Traversability


def _layer(**over) -> SafetyLayer:
    return SafetyLayer.from_config(SafetyConfig(**over))


def _bad(stamp=0):
    """Malformed obstacle data (a Traversability message refuses these shapes)."""
    return SimpleNamespace(alpha_rad=np.zeros(3), f=np.ones(3), nearest_m=np.ones(4), stamp_ns=stamp)


def _obs(stamp=0):
    alpha = np.linspace(0.5, -0.5, 51)
    nearest = np.full(51, np.inf)
    nearest[np.abs(alpha - 0.2) < 0.05] = 1.5  # an obstacle 1.5 m away, 0.2 rad to the left
    return Traversability(alpha_rad=alpha, f=np.ones(51), nearest_m=nearest, stamp_ns=stamp)


def test_speed_cap_formula():
    assert speed_cap(1.5, 0.7, 0.6) == pytest.approx(np.sqrt(2 * 0.6 * 0.8))
    assert speed_cap(0.5, 0.7, 0.6) == 0.0
    assert speed_cap(np.inf, 0.7, 0.6) == np.inf


def test_cap_only_in_the_direction_of_the_obstacle():
    s = _layer(decel_mps2=0.6, stop_distance_m=0.7, window_rad=0.1)
    towards = s.apply(1.0, 0.2, 0, _obs(), 0)
    assert isinstance(towards, MotorCommand) and towards.stamp_ns == 0 and towards.frame_id == "base_link"
    assert towards.v_mps == pytest.approx(np.sqrt(2 * 0.6 * 0.8)) and "1.50 m" in towards.reason
    away = s.apply(1.0, -0.2, 0, _obs(), 0)
    assert away.v_mps == 1.0 and away.reason == ""
    assert towards.alpha_rad == 0.2


def test_stale_command_gives_zero_speed():
    s = _layer(command_timeout_s=0.3)
    out = s.apply(1.0, -0.2, 0, _obs(int(0.4 * NS)), int(0.4 * NS))
    assert out.v_mps == 0.0 and out.reason == "command stale" and out.stamp_ns == int(0.4 * NS)
    assert s.apply(1.0, -0.2, None, _obs(), 0).v_mps == 0.0


def test_unknown_directions_and_stale_obstacles_are_slow():
    s = _layer(v_unknown_mps=0.3, obstacle_timeout_s=0.5)
    assert s.apply(1.0, 1.2, 0, _obs(), 0).v_mps == 0.3  # outside the field of view
    now = int(0.6 * NS)
    assert s.apply(1.0, -0.2, now, _obs(0), now).v_mps == 0.3
    assert s.apply(1.0, -0.2, 0, None, 0).v_mps == 0.3
    assert s.apply(1.0, 0.0, 0, _bad(), 0).v_mps == 0.0


def test_parameters_validated():
    with pytest.raises(ValueError, match="decel_mps2"):
        SafetyLayer(0.0, 0.7, 0.12, 0.3, 0.3, 0.5, 0.5)


def test_speed_limits_agree_with_apply_and_use_remembered_points():
    s = _layer(decel_mps2=0.6, stop_distance_m=0.7, window_rad=0.1, v_unknown_mps=0.3)
    alphas = np.linspace(-1.5, 1.5, 31)
    known = np.array([[0.3, 0.8], [1.2, -0.2]])  # beside the robot (left) and ahead-right
    lim = s.speed_limits(alphas, _obs(), 0, known)
    for a, l in zip(alphas, lim):
        out = s.apply(5.0, a, 0, _obs(), 0, known)
        assert out.v_mps == pytest.approx(min(5.0, l))
    # the remembered point 1.2 m ahead (0.2 m to the right) is in the heading corridor: caps every direction
    assert np.all(lim <= np.sqrt(2 * 0.6 * 0.5) + 1e-9)
    assert s.speed_limits(alphas, None, 0).tolist() == [0.3] * 31
    assert np.all(s.speed_limits(alphas, _bad(), 0) == 0.0)


def test_obstacle_memory_forgets_by_distance_driven():
    from sarbot.control.safety import ObstacleMemory

    m = ObstacleMemory(keep_distance_m=5.0, radius_m=3.0)
    m.add(np.array([[2.0, 1.0], [10.0, 0.0]]), odometer_m=0.0)
    local = m.local((1.0, 1.0, np.pi / 2), odometer_m=1.0)  # facing north: (2, 1) is 1 m to the right
    assert local.shape == (1, 2) and local[0] == pytest.approx([0.0, -1.0])
    assert len(m.local((1.0, 1.0, 0.0), odometer_m=6.0)) == 0


def test_a_remembered_cell_counts_only_after_min_hits_frames():
    from sarbot.control.safety import ObstacleMemory

    mem = ObstacleMemory(keep_distance_m=20.0, radius_m=4.0, cell_m=0.25, min_hits=3)
    pose = (0.0, 0.0, 0.0)
    speckle, wall = np.array([[1.0, 0.0]]), np.array([[2.0, 1.0], [2.05, 1.02]])  # the wall's points share one cell
    mem.add(np.vstack([speckle, wall]), 0.0)  # frame 1
    mem.add(wall, 0.1)  # frame 2
    assert mem.local(pose, 0.1).shape == (0, 2)  # nothing seen in 3 frames yet
    mem.add(wall, 0.2)  # frame 3: the wall's cell counts, the speckle seen once does not
    got = mem.local(pose, 0.2)
    assert got.shape == (1, 2) and np.allclose(got[0], [2.05, 1.02])
    with pytest.raises(ValueError, match="min_hits"):
        ObstacleMemory(20.0, 4.0, min_hits=0)


def test_a_remembered_cell_seen_through_loses_its_evidence_and_is_forgotten():
    from sarbot.control.safety import ObstacleMemory

    mem = ObstacleMemory(keep_distance_m=20.0, radius_m=4.0, cell_m=0.25, min_hits=3)
    pose, pt = (0.0, 0.0, 0.0), np.array([[2.1, 0.1]])
    for _ in range(4):  # seen in 4 frames: evidence 4
        hit = mem.add(pt, 0.0)
    assert hit == {(8, 0)} and len(mem.local(pose, 0.0)) == 1
    assert mem.see_free({(8, 0), (3, 3)}, 0.5) == 0  # 3.5 counts; a cell it does not hold changes nothing
    assert mem.see_free({(8, 0)}, 0.5) == 0 and len(mem.local(pose, 0.0)) == 1  # 3.0 still counts
    assert mem.see_free({(8, 0)}, 0.5) == 1 and len(mem.local(pose, 0.0)) == 0  # 2.5 does not
    for _ in range(5):  # down to nothing: forgotten, so one more sighting starts again from 1
        mem.see_free({(8, 0)}, 0.5)
    mem.add(pt, 0.0)
    mem.add(pt, 0.0)
    assert len(mem.local(pose, 0.0)) == 0
    with pytest.raises(ValueError, match="weight"):
        mem.see_free({(8, 0)}, -1.0)


def test_obstacle_memory_evidence_is_clamped_so_a_cell_can_be_seen_away():
    from sarbot.control.safety import ObstacleMemory

    mem = ObstacleMemory(keep_distance_m=20.0, radius_m=4.0, cell_m=0.25, min_hits=3, max_hits=12)
    for _ in range(40):
        cells = mem.add(np.array([[2.0, 0.0]]), 0.0)
    frames = 0
    while len(mem.local((0.0, 0.0, 0.0), 0.0)) and frames < 200:
        mem.see_free(cells, 0.5)
        frames += 1
    assert frames == 19  # 12 → below 3 after 19 frames at 0.5 (40 hits unclamped: 75)
    with pytest.raises(ValueError, match="min_hits <= max_hits"):
        ObstacleMemory(20.0, 4.0, 0.25, min_hits=3, max_hits=2)
