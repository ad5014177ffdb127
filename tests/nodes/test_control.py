"""The control node: the goal drives it in autonomous mode, not in teleoperation; strategy switched live."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sarbot import msgs
from sarbot.config import ControlConfig
from sarbot.nodes.base import Inbox
from sarbot.nodes.control import ControlNode

NS = msgs.NS_PER_S


def _free(now):
    a = np.linspace(0.57, -0.57, 33)
    return msgs.Traversability(alpha_rad=a, f=np.ones(33), nearest_m=np.full(33, np.inf), stamp_ns=now)


def _inputs(now, target=(10.0, 0.0), mode=None, **ctl):
    box = Inbox(ControlNode.subscribes)
    box.put("perception/traversability", _free(now))
    box.put("localization/pose", msgs.Pose(x_m=0.0, y_m=0.0, yaw_rad=0.0, stamp_ns=now))
    box.put("navigation/goal", msgs.Goal(x_m=0.0, y_m=0.0, yaw_rad=0.0, target_x_m=target[0], target_y_m=target[1],
                                         distance_m=math.hypot(*target), stamp_ns=now))
    if mode is not None or ctl:
        box.put("operator/control", msgs.OperatorControl(mode=mode or "autonomous", stamp_ns=now, **ctl))
    return box


def _cmds(out):
    got = dict(out)
    return got["control/motors"], got["control/fused"]


def test_a_free_way_to_a_goal_ahead_drives_straight_at_speed():
    node = ControlNode(ControlConfig(), "weighted-sum")
    motor, fused = _cmds(node.step(0, _inputs(0)))
    assert motor.v_mps > 0.5 and abs(motor.alpha_rad) < 0.06
    assert fused.strategy == "weighted-sum" and fused.active["go_to_goal"]


def test_a_goal_to_the_left_steers_left():
    node = ControlNode(ControlConfig(), "weighted-sum")
    motor, _ = _cmds(node.step(0, _inputs(0, target=(5.0, 5.0))))
    assert 0.3 < motor.alpha_rad < 1.2


def test_in_teleoperation_the_goal_is_ignored():
    node = ControlNode(ControlConfig(), "weighted-sum")
    motor, fused = _cmds(node.step(0, _inputs(0, mode="teleoperation")))
    assert not fused.active["go_to_goal"]
    assert motor.v_mps == 0.0  # no joystick, nothing else asks to move
    box = _inputs(NS // 10)
    box.put("operator/joystick", msgs.Joystick(v_mps=0.4, alpha_rad=0.3, stamp_ns=NS // 10))
    motor, fused = _cmds(node.step(NS // 10, box))
    assert fused.active["obey_joystick"] and not fused.active["go_to_goal"]
    assert abs(motor.v_mps - 0.4) < 0.1 and abs(motor.alpha_rad - 0.3) < 0.1


def test_the_strategy_and_lambda_switch_live_and_an_unknown_one_is_refused():
    node = ControlNode(ControlConfig(), "weighted-sum")
    _, fused = _cmds(node.step(0, _inputs(0, strategy="combined", lam=0.2)))
    assert fused.strategy == "combined" and fused.lam == 0.2 and node.strategy == ("combined", 0.2)
    _, fused = _cmds(node.step(NS // 10, _inputs(NS // 10, strategy="no-such-thing")))
    assert fused.strategy == "combined" and node.counts["strategy refused"] == 1
    assert "no-such-thing" in node.last_refusal


def test_the_odometer_counts_the_wheels_distance():
    node = ControlNode(ControlConfig())
    box = Inbox(node.subscribes)
    for k, x in enumerate([0.0, 0.3, 0.3, 1.0]):
        box.put("sensors/odometry", msgs.Odometry(x_m=x, y_m=0.0, yaw_rad=0.0, stamp_ns=k))
    node.step(10, box)
    assert abs(node.odometer_m - 1.0) < 1e-12


def test_remembered_stereo_noise_seen_through_stops_holding_the_robot():
    """Noise 1.5 m ahead put in the memory by three frames holds the robot; frames that then see the
    ground free beyond the camera's blind zone through that cell take it off (as on the navigation map)."""
    from sarbot.config import MissionConfig

    m = MissionConfig(map_clear_from_m=1.0)  # the test's camera sees the ground from 1 m
    node = ControlNode(ControlConfig(), "weighted-sum", m)
    t = 0
    for _ in range(3):
        box = _inputs(t)
        box.put("perception/obstacles", msgs.ObstaclePoints(points_m=np.array([[1.1, 0.0]]), stamp_ns=t))
        motor, _ = _cmds(node.step(t, box))
        t += NS // 10
    assert motor.v_mps < 0.8  # held back by what it remembers 1.1 m ahead
    held = motor.v_mps
    for _ in range(6):  # the ground seen free in every column (f = 1, no obstacle)
        motor, _ = _cmds(node.step(t, _inputs(t)))
        t += NS // 10
    assert motor.v_mps > held + 0.2 and motor.reason == ""
    # without the clearing (miss weight 0) the noise holds it still
    node = ControlNode(ControlConfig(), "weighted-sum", MissionConfig(map_clear_from_m=1.0, map_miss_weight=0.0))
    t = 0
    for k in range(9):
        box = _inputs(t)
        if k < 3:
            box.put("perception/obstacles", msgs.ObstaclePoints(points_m=np.array([[1.1, 0.0]]), stamp_ns=t))
        motor, _ = _cmds(node.step(t, box))
        t += NS // 10
    assert "remembered obstacle" in motor.reason


def test_a_reported_victim_ahead_stops_the_robot_though_stereo_sees_nothing():
    """A body lying flat is below the roughness: the columns see the way free. Its report still holds
    the robot short of it (the disc of person_clearance_m, then the stop distance)."""
    cfg = ControlConfig()
    node = ControlNode(cfg, "weighted-sum")
    box = _inputs(0)
    box.put("victims/reports", msgs.VictimReport(victim_id=4, kind="head-left", east_m=2.4, north_m=0.1, lat_deg=0.0,
                                                 lon_deg=0.0, confidence=0.9, first_seen_ns=0, last_seen_ns=0,
                                                 sightings=3, stamp_ns=0))
    motor, _ = _cmds(node.step(0, box))
    # the disc's near edge is 2.4 - 1.2 = 1.2 m ahead: the cap is sqrt(2 a (1.2 - stop)) at most
    cap = math.sqrt(2 * cfg.safety.decel_mps2 * (2.4 - cfg.safety.person_clearance_m - cfg.safety.stop_distance_m))
    assert cap > 0
    assert motor.v_mps <= cap + 1e-6 and "remembered obstacle" in motor.reason
    free, _ = _cmds(ControlNode(cfg, "weighted-sum").step(0, _inputs(0)))
    assert free.v_mps > motor.v_mps + 0.2
    # the same victim 3 m to the side does not slow it
    box = _inputs(NS // 10)
    box.put("victims/reports", msgs.VictimReport(victim_id=4, kind="head-left", east_m=2.4, north_m=3.0, lat_deg=0.0,
                                                 lon_deg=0.0, confidence=0.9, first_seen_ns=0, last_seen_ns=0,
                                                 sightings=4, stamp_ns=NS // 10))
    motor, _ = _cmds(node.step(NS // 10, box))
    assert motor.v_mps == pytest.approx(free.v_mps, abs=0.05)


@pytest.mark.parametrize("anchor", ["odometry", "pose"])
def test_the_memory_keeps_an_obstacle_where_the_wheels_say_when_the_gps_jumps(anchor):
    """Standing, the robot remembers an obstacle 1.5 m ahead; then a GPS fix moves its pose 1 m to the
    left while the wheels say it has not moved. Placed by dead reckoning the obstacle is still ahead and
    holds it; placed by the pose it has slid 1 m to the right, out of the way (the smear this removes)."""
    from sarbot.config import MissionConfig

    node = ControlNode(ControlConfig(), "weighted-sum", MissionConfig(map_anchor=anchor, map_miss_weight=0.0))
    t = 0
    for k in range(8):
        box = _inputs(t)
        box.put("sensors/odometry", msgs.Odometry(x_m=5.0, y_m=-2.0, yaw_rad=0.3, stamp_ns=t))  # its own frame
        if k >= 5:
            box.put("localization/pose", msgs.Pose(x_m=0.0, y_m=1.0, yaw_rad=0.0, stamp_ns=t))
        if k < 3:
            box.put("perception/obstacles", msgs.ObstaclePoints(points_m=np.array([[1.5, 0.0]]), stamp_ns=t))
        motor, _ = _cmds(node.step(t, box))
        if k == 4:
            assert "remembered obstacle" in motor.reason, motor
        t += NS // 10
    if anchor == "odometry":
        assert "remembered obstacle" in motor.reason and node.reckon.position == (0.0, 0.0)
    else:
        assert motor.reason == "" and motor.v_mps > 0.5, motor
