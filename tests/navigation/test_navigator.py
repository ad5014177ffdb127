import numpy as np
import pytest

from sarbot.config import NavigationConfig
from sarbot.navigation.geodesy import LocalFrame
from sarbot.navigation.navigator import Navigator
from sarbot.navigation.nmea import GnssFix

CFG = NavigationConfig()
FRAME = LocalFrame.from_config(CFG)


def _fix(x, y):
    lat, lon, _ = FRAME.to_geodetic(x, y)
    return GnssFix("GGA", True, lat, lon, 0.0, 1)


def test_no_position_no_goal_then_target_along_the_path():
    nav = Navigator.from_config([FRAME.to_geodetic(10.0, 0.0)[:2]], CFG, size_m=40.0)
    out = nav.step(GnssFix("GGA", False), 0.0, None, 0)
    assert out.goal is None and out.status == "no fix"
    out = nav.step(_fix(0.0, 0.0), 0.3, None, 1)
    assert out.replanned and out.goal is not None
    g = out.goal
    assert (g.x_m, g.y_m) == pytest.approx((0.0, 0.0), abs=1e-6) and g.yaw_rad == 0.3
    assert np.hypot(g.target_x_m, g.target_y_m) == pytest.approx(CFG.planner.lookahead_m, abs=0.2)
    assert g.distance_m == pytest.approx(10.0, abs=0.2)
    # a lost fix keeps the last position
    out = nav.step(GnssFix("RMC", False), 0.3, None, 2)
    assert out.position == pytest.approx((0.0, 0.0), abs=1e-6) and out.status == "no fix"


def test_wall_seen_on_the_path_triggers_a_replan_around_it():
    nav = Navigator.from_config([FRAME.to_geodetic(10.0, 0.0)[:2]], CFG, size_m=40.0)
    nav.step(_fix(0.0, 0.0), 0.0, None, 0)
    wall = np.column_stack([np.full(41, 5.0), np.linspace(-2, 2, 41)])
    out = nav.step(_fix(0.1, 0.0), 0.0, wall, 10**6)  # well before the replan period
    assert out.replanned and out.path.length_m > 10.5


def test_mission_done_after_the_last_waypoint():
    nav = Navigator.from_config([FRAME.to_geodetic(3.0, 0.0)[:2]], CFG, size_m=40.0)
    out = nav.step(_fix(2.5, 0.0), 0.0, None, 0)
    assert out.done and out.goal is None and nav.tracker.reached == 1
