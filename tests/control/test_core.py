import numpy as np
import pytest

from sarbot.config import ControlConfig
from sarbot.control.core import ControlCore, ControlInputs
from sarbot.msgs import NS_PER_S as NS
from sarbot.msgs import FusedCommand, Goal, Joystick, MotorCommand, Pose, Traversability

ALPHA = np.linspace(0.57, -0.57, 64)


def _free(t):
    """Nothing in view."""
    return Traversability(alpha_rad=ALPHA, f=np.ones(64), nearest_m=np.full(64, np.inf), stamp_ns=t)


def _goal_ahead(t):
    return Goal(x_m=0.0, y_m=0.0, yaw_rad=0.0, target_x_m=10.0, target_y_m=0.0, distance_m=10.0, stamp_ns=t)


def test_teleop_tick_then_the_command_goes_stale():
    core = ControlCore(ControlConfig(), strategy="weighted-sum")
    assert core.command_at(0).v_mps == 0.0
    out = core.step(ControlInputs(0, joystick=Joystick(v_mps=0.6, alpha_rad=0.1, stamp_ns=0), traversability=_free(0)))
    assert isinstance(out.motor, MotorCommand) and isinstance(out.fused, FusedCommand)
    assert out.motor.stamp_ns == out.fused.stamp_ns == 0
    # the avoidance behaviour is active too, so this is a fused choice near the stick
    assert out.fused.active["obey_joystick"] and out.fused.active["avoid_obstacles"]
    assert abs(out.motor.alpha_rad - 0.1) < 0.2 and out.motor.v_mps > 0.3
    assert out.fused.v_mps == out.fusion.v_mps and out.fused.weights == out.fusion.weights
    assert core.command_at(int(0.1 * NS)).v_mps == out.motor.v_mps
    stale = core.command_at(int(1.0 * NS))
    assert stale.v_mps == 0.0 and stale.reason == "command stale"
    core.set_strategy("reliability")
    assert core.step(ControlInputs(NS)).fused.strategy == "reliability"


def test_set_strategy_changes_lambda_at_run_time():
    core = ControlCore(ControlConfig(), strategy="weighted-sum")
    core.set_strategy("combined", lam=0.2)
    assert core.step(ControlInputs(0, goal=_goal_ahead(0))).fused.lam == 0.2


def test_a_point_seen_earlier_and_now_out_of_view_still_caps_the_speed():
    cfg = ControlConfig()
    s = cfg.safety
    core, fresh = ControlCore(cfg, strategy="weighted-sum"), ControlCore(cfg, strategy="weighted-sum")
    # first ticks: the robot at (0, 0) facing east sees an obstacle point 2.2 m to its left (north),
    # in as many frames as the memory needs to believe it
    for _ in range(s.memory_min_hits):
        core.step(ControlInputs(0, traversability=_free(0), goal=_goal_ahead(0),
                                pose=Pose(x_m=0.0, y_m=0.0, yaw_rad=0.0, stamp_ns=0), odometer_m=0.0,
                                obstacle_points=np.array([[0.0, 2.2]])))
    # tick 1: it has turned north (the point is now 1.2 m straight ahead) but the camera reports nothing
    t = NS // 10
    pose = Pose(x_m=0.0, y_m=1.0, yaw_rad=np.pi / 2, stamp_ns=t)
    goal = Goal(x_m=0.0, y_m=1.0, yaw_rad=np.pi / 2, target_x_m=0.0, target_y_m=11.0, distance_m=10.0, stamp_ns=t)
    inputs = ControlInputs(t, traversability=_free(t), goal=goal, pose=pose, odometer_m=1.0)
    out, free = core.step(inputs), fresh.step(inputs)
    cap = np.sqrt(2 * s.decel_mps2 * (1.2 - s.stop_distance_m))  # the remembered point 1.2 m ahead: 0.775 m/s
    assert out.motor.v_mps == pytest.approx(cap) and out.motor.reason == "remembered obstacle at 1.20 m"
    assert free.motor.v_mps == 1.0  # without the memory nothing caps it: v_max of the grid
    # once the robot has driven memory_distance_m further, the point is forgotten
    later = ControlInputs(t, traversability=_free(t), goal=goal, pose=pose, odometer_m=1.0 + s.memory_distance_m + 0.1)
    assert core.step(later).motor.v_mps == 1.0


def _held_by(core, cfg, ahead_m, goal_xy):
    """The robot at (0, 0) facing east remembers an obstacle ``ahead_m`` straight ahead; its goal is at ``goal_xy``."""
    pose = Pose(x_m=0.0, y_m=0.0, yaw_rad=0.0, stamp_ns=0)
    goal = Goal(x_m=0.0, y_m=0.0, yaw_rad=0.0, target_x_m=goal_xy[0], target_y_m=goal_xy[1],
                distance_m=float(np.hypot(*goal_xy)), stamp_ns=0)
    out = None
    for _ in range(cfg.safety.memory_min_hits):
        out = core.step(ControlInputs(0, traversability=_free(0), goal=goal, pose=pose, odometer_m=0.0,
                                      obstacle_points=np.array([[ahead_m, 0.0]])))
    return out


def test_held_by_an_obstacle_ahead_it_turns_in_place_towards_its_goal_or_backs_off_when_too_close():
    cfg = ControlConfig()
    s = cfg.safety
    # the obstacle within the stop distance ahead caps every direction to 0 (the heading's corridor):
    # the fusion stands still and, at v = 0, turns nowhere; the goal lies to the left
    assert s.turn_clearance_m < 0.85 < s.stop_distance_m
    out = _held_by(ControlCore(cfg), cfg, 0.85, (0.0, 10.0))
    assert out.motor.v_mps == 0.0
    assert out.motor.alpha_rad == pytest.approx(np.pi / 2) and "turning in place" in out.motor.reason
    # too close to turn without sweeping into it: it backs off straight
    core = ControlCore(cfg)
    close = _held_by(core, cfg, s.turn_clearance_m - 0.1, (0.0, 10.0))
    assert close.motor.v_mps == -s.backup_speed_mps and close.motor.alpha_rad == 0.0 and "backing off" in close.motor.reason
    assert core.command_at(int(0.05 * NS)).v_mps == -s.backup_speed_mps  # between ticks too, until stale
    assert core.command_at(int(1.0 * NS)).v_mps == 0.0
    # once begun, the back-off goes on though the way ahead looks free again (0.3 m back the obstacle
    # is 1.0 m ahead: beyond the stop distance and the turning clearance), for backup_time_s or, the
    # obstacle being remembered in the camera's blind zone, until it is look_again_m ahead
    first = s.turn_clearance_m - 0.1
    backing_s = (s.look_again_m - first) / s.backup_speed_mps
    assert backing_s > 2 * s.backup_time_s  # the look-again rule sets the time here

    def at(t_s, x_m):
        t = int(t_s * NS)
        pose = Pose(x_m=x_m, y_m=0.0, yaw_rad=0.0, stamp_ns=t)
        goal = Goal(x_m=x_m, y_m=0.0, yaw_rad=0.0, target_x_m=0.0, target_y_m=10.0, distance_m=10.0, stamp_ns=t)
        return core.step(ControlInputs(t, traversability=_free(t), goal=goal, pose=pose, odometer_m=abs(x_m)))

    assert at(0.5 * s.backup_time_s, -0.3).motor.v_mps == -s.backup_speed_mps
    assert at(1.5 * s.backup_time_s, -0.5).motor.v_mps == -s.backup_speed_mps  # past backup_time_s: still
    assert at(0.95 * backing_s, -1.3).motor.v_mps == -s.backup_speed_mps
    # after it, the obstacle look_again_m ahead, there is room to turn
    after = at(1.05 * backing_s, first - s.look_again_m)
    assert after.motor.v_mps >= 0.0 and "backing" not in after.motor.reason
    # held by what the camera sees now, nothing remembered, it backs off backup_time_s only
    seen = ControlCore(cfg)
    near = Traversability(alpha_rad=ALPHA, f=np.ones(64), nearest_m=np.full(64, first), stamp_ns=0)
    out = seen.step(ControlInputs(0, traversability=near, goal=_goal_ahead(0), pose=Pose(x_m=0.0, y_m=0.0, yaw_rad=0.0, stamp_ns=0)))
    assert out.motor.v_mps == -s.backup_speed_mps
    t_end = int(1.1 * s.backup_time_s * NS)
    far = Traversability(alpha_rad=ALPHA, f=np.ones(64), nearest_m=np.full(64, 5.0), stamp_ns=t_end)
    later = seen.step(ControlInputs(t_end, traversability=far, goal=_goal_ahead(t_end), pose=Pose(x_m=-0.4, y_m=0.0, yaw_rad=0.0, stamp_ns=t_end)))
    assert later.motor.v_mps >= 0.0 and "backing" not in later.motor.reason
    # ... unless it remembers something behind it as well: then it stays put
    boxed = ControlCore(cfg)
    for _ in range(s.memory_min_hits):
        boxed.memory.add(np.array([[-(s.stop_distance_m - 0.1), 0.0]]), 0.0)
    held = _held_by(boxed, cfg, s.turn_clearance_m - 0.1, (0.0, 10.0))
    assert held.motor.v_mps == 0.0 and "backing" not in held.motor.reason and "turning" not in held.motor.reason
    # the goal straight ahead behind the obstacle: nothing to turn towards
    ahead = _held_by(ControlCore(cfg), cfg, 0.85, (10.0, 0.0))
    assert ahead.motor.v_mps == 0.0 and "turning in place" not in ahead.motor.reason


@pytest.mark.parametrize("strategy", ["weighted-sum", "interval-weights", "goal-programming", "reliability", "combined"])
def test_teleop_stick_at_rest_stands_and_a_sideways_stick_turns_in_place(strategy):
    """At v = 0 the fusion's α means nothing (every behaviour scores v = 0 alike): with an obstacle on
    the right pulling the avoidance left, a released stick (v 0, α 0) must not turn the base in place,
    neither on the tick nor in what the motors repeat between ticks; a stick held sideways at v 0 does."""
    f = np.where(ALPHA < 0, 0.1, 1.0)
    near = np.where(ALPHA < 0, 1.5, np.inf)
    trav = Traversability(alpha_rad=ALPHA, f=f, nearest_m=near, stamp_ns=0)
    core = ControlCore(ControlConfig(), strategy=strategy)
    out = core.step(ControlInputs(0, joystick=Joystick(v_mps=0.0, alpha_rad=0.0, stamp_ns=0), traversability=trav))
    assert out.motor.v_mps == 0.0 and out.motor.alpha_rad == 0.0, out.motor
    assert core.command_at(int(0.1 * NS)).alpha_rad == 0.0
    out = core.step(ControlInputs(NS // 10, joystick=Joystick(v_mps=0.0, alpha_rad=-0.4, stamp_ns=NS // 10),
                                  traversability=trav))
    assert out.motor.v_mps == 0.0 and out.motor.alpha_rad == pytest.approx(-0.4), out.motor
    assert core.command_at(int(0.15 * NS)).alpha_rad == pytest.approx(-0.4)


def _blind(t):
    """A frame not trusted: every column's nearest obstacle unknown."""
    return Traversability(alpha_rad=ALPHA, f=np.zeros(64), nearest_m=np.full(64, np.nan), stamp_ns=t)


def test_a_view_it_cannot_read_holds_it_still_unless_an_obstacle_it_remembers_ahead_is_too_close_to_see():
    cfg = ControlConfig()
    s = cfg.safety
    pose = Pose(x_m=0.0, y_m=0.0, yaw_rad=0.0, stamp_ns=0)
    goal = Goal(x_m=0.0, y_m=0.0, yaw_rad=0.0, target_x_m=0.0, target_y_m=10.0, distance_m=10.0, stamp_ns=0)

    def blind_with(points):
        core = ControlCore(cfg)
        for _ in range(s.memory_min_hits):
            core.memory.add(np.array(points, dtype=float).reshape(-1, 2), 0.0)
        return core.step(ControlInputs(0, traversability=_blind(0), goal=goal, pose=pose, odometer_m=0.0)).motor

    # a wall remembered 1.2 m ahead (inside blind_backoff_m, beyond the turning clearance): backs off
    near = blind_with([[1.2, y] for y in (-0.2, 0.0, 0.2)])
    assert s.turn_clearance_m < 1.2 <= s.blind_backoff_m
    assert near.v_mps == -s.backup_speed_mps and near.alpha_rad == 0.0 and "too close to see" in near.reason
    # nothing remembered near ahead (a camera that failed in the open): stands, not turning
    for points in ([], [[s.blind_backoff_m + 0.5, 0.0]]):
        far = blind_with(points)
        assert far.v_mps == 0.0 and far.alpha_rad == 0.0 and "obstacles unknown" in far.reason
    # a wall ahead and something behind: stays put
    boxed = blind_with([[1.2, 0.0], [-(s.stop_distance_m - 0.1), 0.0]])
    assert boxed.v_mps == 0.0 and "obstacles unknown" in boxed.reason


@pytest.mark.parametrize("strategy", ["weighted-sum", "interval-weights", "goal-programming", "reliability", "combined"])
def test_with_no_goal_and_the_stick_gone_stale_it_stands_without_turning(strategy):
    """Teleoperation after the stick's stop has aged past the joystick's timeout: nothing asks for a move."""
    core = ControlCore(ControlConfig(), strategy=strategy)
    core.step(ControlInputs(0, joystick=Joystick(v_mps=0.0, alpha_rad=0.0, stamp_ns=0), traversability=_free(0)))
    t = int(1.0 * NS)  # the stick 1 s old: stale
    out = core.step(ControlInputs(t, joystick=Joystick(v_mps=0.0, alpha_rad=0.0, stamp_ns=0), traversability=_free(t)))
    assert out.motor.v_mps == 0.0 and out.motor.alpha_rad == 0.0 and "no goal, no stick" in out.motor.reason
    assert core.command_at(t + NS // 20).alpha_rad == 0.0
