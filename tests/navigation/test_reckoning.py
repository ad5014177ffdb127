"""Dead reckoning for the obstacle map: the wheels' position, the pose's offset from it in whole cells."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sarbot import msgs
from sarbot.navigation.planner import OccupancyGrid
from sarbot.navigation.reckoning import DeadReckoning

NS = msgs.NS_PER_S


def _pose(x, y, yaw, t):
    return msgs.Pose(x_m=x, y_m=y, yaw_rad=yaw, stamp_ns=int(round(t * NS)))


def _odom(x, y, yaw, t):
    return msgs.Odometry(x_m=x, y_m=y, yaw_rad=yaw, stamp_ns=int(round(t * NS)))


def _drive(rot=0.7, jitter=0.3, seed=0, n=80):
    """A robot driving east at 1 m/s for n/10 s: odometry in an odom frame turned by ``rot`` from the
    map's, the pose the truth plus ``jitter`` m of white noise per axis, and a bias of 0.5 m east."""
    rng = np.random.default_rng(seed)
    odo, poses = [], []
    c, s = math.cos(-rot), math.sin(-rot)
    for k in range(n):
        t, x = k / 10, k / 10
        odo.append(_odom(c * x, s * x, -rot, t))
        e = rng.normal(0, jitter, 2)
        poses.append(_pose(x + 0.5 + e[0], e[1], 0.0, t))
    return odo, poses


def test_the_wheels_position_is_smooth_where_the_pose_jitters_and_the_offset_is_the_pose_s():
    odo, poses = _drive()
    r = DeadReckoning(0.25)
    for k in range(len(odo)):
        r.update([odo[k]], [poses[k]])
    # dead-reckoned from the first pose on: the true track, moved by the first pose's error
    x0, y0 = poses[0].x_m, poses[0].y_m
    for k in (10, 40, 79):
        x, y = r.at(odo[k].stamp_ns)
        assert (x - x0, y - y0) == pytest.approx((k / 10, 0.0), abs=1e-9)
    # the offset (cells) is where the pose puts the robot against the wheels, to within the hysteresis
    d = np.array([poses[-1].x_m - r.at(poses[-1].stamp_ns)[0], poses[-1].y_m - r.at(poses[-1].stamp_ns)[1]]) / 0.25
    assert np.all(np.abs(d - np.array(r.offset)) < 0.75 + 1e-9)


def test_without_odometry_the_position_follows_the_pose_and_the_offset_stays():
    _, poses = _drive()
    r = DeadReckoning(0.25)
    shifts = [r.update([], [p]) for p in poses]
    assert all(s == (0, 0) for s in shifts) and r.offset == (0, 0)
    assert r.at(poses[-1].stamp_ns) == pytest.approx((poses[-1].x_m, poses[-1].y_m))


def test_a_jump_of_the_odom_frame_is_not_taken_as_a_drive():
    odo, poses = _drive(jitter=0.0)
    # the odom frame restarted elsewhere at 4.0 s (4.0 and 4.1 s are both its new start)
    odo[40:] = [_odom(50.0 + (o.x_m - odo[41].x_m), 50.0 + (o.y_m - odo[41].y_m), o.yaw_rad, o.stamp_ns / NS)
                for o in odo[40:]]
    odo[40] = _odom(50.0, 50.0, odo[40].yaw_rad, 4.0)
    r = DeadReckoning(0.25)
    for k in range(len(odo)):
        r.update([odo[k]], [poses[k]])
    assert r.resets == 1
    x, _ = r.at(odo[-1].stamp_ns)
    assert abs(x - poses[-1].x_m) == pytest.approx(0.2, abs=1e-6)  # two increments lost (0.1 m each), no 50-m leap


def test_the_offset_moves_only_past_the_hysteresis():
    r = DeadReckoning(0.25, hysteresis=0.75)
    r.update([_odom(0, 0, 0, 0)], [_pose(0, 0, 0, 0)])
    assert r.update([_odom(0, 0, 0, 0.1)], [_pose(0.18, 0, 0, 0.1)]) == (0, 0)  # 0.72 of a cell
    assert r.update([_odom(0, 0, 0, 0.2)], [_pose(0.2, -0.5, 0, 0.2)]) == (1, -2)
    assert r.update([_odom(0, 0, 0, 0.3)], [_pose(0.1, -0.5, 0, 0.3)]) == (0, 0)  # back 0.6 of a cell: stays
    assert r.offset == (1, -2)


def test_bad_settings_are_refused():
    with pytest.raises(ValueError, match="cell_m > 0"):
        DeadReckoning(0.0)
    with pytest.raises(ValueError, match="no dead-reckoned position yet"):
        DeadReckoning(0.25).at(0)


def test_the_grid_shifts_its_obstacles_by_whole_cells_and_keeps_its_discs():
    g = OccupancyGrid(10.0, 0.5)
    g.mark(np.array([[0.25, 0.25], [4.75, 4.75]]))
    g.confirm(np.array([[0.25, 0.25]]))
    g.set_keepout("v", 1.0, 1.0, 0.5)
    v = g.version
    g.shift(2, -1)  # 1 m east, 0.5 m south
    assert g.occupied[g.cell(1.25, -0.25)] and g.confirmed[g.cell(1.25, -0.25)]
    assert g.occupied.sum() == 1  # the corner cell went off the grid
    assert g.keepout["v"] == (1.0, 1.0, 0.5) and g.version > v
    g.shift(-2, 1)
    assert g.occupied[g.cell(0.25, 0.25)] and g.occupied.sum() == 1
