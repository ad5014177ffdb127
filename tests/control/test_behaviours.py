import numpy as np
import pytest

from sarbot.control.behaviours import (NS, AvoidObstacles, GoalInput, GoToGoal, JoystickInput, ObeyJoystick,
                                       ObstacleInput)
from sarbot.control.grid import ActionGrid
from sarbot.geometry import wrap_angle

GRID = ActionGrid(1.0, 1.0, 41, 61)


def test_grid_ranges_and_wrap():
    assert GRID.v[0] == 0.0 and GRID.v[-1] == 1.0 and GRID.v.shape == (41,)
    assert GRID.alpha[0] == -1.0 and GRID.alpha[-1] == 1.0 and GRID.alpha.shape == (61,)
    assert wrap_angle(np.pi) == pytest.approx(np.pi)
    assert wrap_angle(-np.pi) == pytest.approx(np.pi)
    assert wrap_angle(3 * np.pi / 2) == pytest.approx(-np.pi / 2)
    with pytest.raises(ValueError, match="alpha_max_rad"):
        ActionGrid(1.0, 4.0)


def test_joystick_gaussian_peak_at_stick_and_sigmas():
    b = ObeyJoystick(GRID, sigma_v_mps=0.1, sigma_alpha_rad=0.2)
    out = b.update(JoystickInput(0.5, -0.3, 0), 0)
    assert out.active and out.preferred == (0.5, -0.3)
    iv, ia = np.unravel_index(np.argmax(out.objective), GRID.shape)
    assert GRID.v[iv] == pytest.approx(0.5) and GRID.alpha[ia] == pytest.approx(-0.3)
    assert out.objective.max() == pytest.approx(1.0)
    # one sigma away in v: exp(-1/2); in alpha: the same with its own sigma
    assert out.evaluate(np.array(0.6), np.array(-0.3)) == pytest.approx(np.exp(-0.5))
    assert out.evaluate(np.array(0.5), np.array(-0.1)) == pytest.approx(np.exp(-0.5))


def test_joystick_stale_missing_and_garbage_are_inactive_not_errors():
    b = ObeyJoystick(GRID, timeout_s=0.5)
    assert not b.update(None, 0).active
    stale = b.update(JoystickInput(0.5, 0.0, 0), int(0.6 * NS))
    assert not stale.active and "stale" in stale.reason
    bad = b.update(JoystickInput(float("nan"), 0.0, 0), 0)
    assert not bad.active and "malformed" in bad.reason
    assert not b.update("not an input", 0).active


def test_avoid_eq_4_6_and_prior_outside_fov():
    b = AvoidObstacles(GRID, c_mps=0.5, prior_outside_fov=0.2)
    alpha = np.linspace(0.5, -0.5, 101)  # image left to right: alpha decreasing
    f = np.ones(101)
    f[(alpha > 0.1) & (alpha < 0.3)] = 0.0  # an obstacle on the left
    out = b.update(ObstacleInput(alpha, f, np.where(f < 1, 1.0, np.inf), 0), 0)
    assert out.active
    fg = b.f_on_grid(alpha, f)
    assert np.all(fg[GRID.alpha > 0.6] == 0.2) and np.all(fg[GRID.alpha < -0.6] == 0.2)
    assert np.all(fg[(GRID.alpha > 0.12) & (GRID.alpha < 0.28)] == 0.0)
    assert fg[np.argmin(np.abs(GRID.alpha + 0.2))] == 1.0
    # eq. 4.6 at f = 1: 1 / (1 + v / c)
    a0 = np.array(-0.2)
    assert out.evaluate(np.array(0.5), a0) == pytest.approx(1.0 / (1.0 + 0.5 / 0.5))
    assert out.evaluate(np.array(0.9), np.array(0.2)) == 0.0
    v, a = out.preferred
    assert v == 0.0 and abs(a) <= GRID.alpha_step_rad / 2  # freest, nearest straight ahead


def test_avoid_narrow_obstacle_between_grid_directions_is_kept():
    b = AvoidObstacles(GRID)
    alpha = np.linspace(0.5, -0.5, 640)
    f = np.ones(640)
    step = GRID.alpha_step_rad
    between = GRID.alpha[35] + step / 2 - 1e-3  # just off a grid node
    f[np.abs(alpha - between) < 0.004] = 0.0
    fg = b.f_on_grid(alpha, f)
    assert fg[35] == 0.0


def test_avoid_mismatched_arrays_inactive():
    b = AvoidObstacles(GRID)
    out = b.update(ObstacleInput(np.zeros(5), np.zeros(4), np.zeros(5), 0), 0)
    assert not out.active and "malformed" in out.reason


def test_goal_bearing_speed_branches_and_wrap():
    b = GoToGoal(GRID, beta_rad=0.3, slow_distance_m=2.0)
    # robot at origin facing +y (yaw pi/2); target at (-1, 1) is 45 degrees to the left
    out = b.update(GoalInput(0.0, 0.0, np.pi / 2, -1.0, 1.0, 0, distance_m=10.0), 0)
    iv, ia = np.unravel_index(np.argmax(out.objective), GRID.shape)
    assert GRID.v[iv] == 1.0 and GRID.alpha[ia] == pytest.approx(np.pi / 4, abs=GRID.alpha_step_rad / 2)
    assert out.preferred[1] == pytest.approx(np.pi / 4)
    th = np.pi / 4
    assert out.evaluate(np.array(0.5), np.array(th + 0.3)) == pytest.approx(0.5 * 0.25)  # o^a = 1/2, o^v = 1/4
    near = b.update(GoalInput(0.0, 0.0, np.pi / 2, -1.0, 1.0, 0, distance_m=1.0), 0)
    assert near.evaluate(np.array(1.0), np.array(th)) == pytest.approx(0.5)  # 1 / (1 + 1)
    assert near.preferred[0] == 0.0
    # goal behind: (alpha - theta) is wrapped, so alpha = 3.1 and -3.1 are equally close to theta = pi
    wide = ActionGrid(1.0, np.pi, 11, 181)
    behind = GoToGoal(wide).update(GoalInput(0.0, 0.0, 0.0, -5.0, 0.0, 0), 0)
    assert behind.evaluate(np.array(1.0), np.array(3.1)) == pytest.approx(behind.evaluate(np.array(1.0), np.array(-3.1)))
    assert behind.evaluate(np.array(1.0), np.array(3.1)) > 0.9
