import numpy as np
import pytest

from sarbot.config import NavigationConfig
from sarbot.navigation.geodesy import LocalFrame
from sarbot.navigation.navigator import Navigator
from sarbot.msgs import GnssFix, Goal

CFG = NavigationConfig()
FRAME = LocalFrame.from_config(CFG)


def _fix(x, y):
    lat, lon, _ = FRAME.to_geodetic(x, y)
    return GnssFix(sentence="GGA", valid=True, lat_deg=lat, lon_deg=lon, alt_m=0.0, quality=1, stamp_ns=0)


def test_no_position_no_goal_then_target_along_the_path():
    nav = Navigator.from_config([FRAME.to_geodetic(10.0, 0.0)[:2]], CFG, size_m=40.0)
    out = nav.step(GnssFix(sentence="GGA", valid=False, stamp_ns=0), 0.0, None, 0)
    assert out.goal is None and out.status == "no fix"
    out = nav.step(_fix(0.0, 0.0), 0.3, None, 1)
    assert out.replanned and out.goal is not None
    g = out.goal
    assert isinstance(g, Goal) and g.frame_id == "map" and g.stamp_ns == 1
    assert (g.x_m, g.y_m) == pytest.approx((0.0, 0.0), abs=1e-6) and g.yaw_rad == 0.3
    assert np.hypot(g.target_x_m, g.target_y_m) == pytest.approx(CFG.planner.lookahead_m, abs=0.2)
    assert g.distance_m == pytest.approx(10.0, abs=0.2)
    # a lost fix keeps the last position
    out = nav.step(GnssFix(sentence="RMC", valid=False, stamp_ns=2), 0.3, None, 2)
    assert out.position == pytest.approx((0.0, 0.0), abs=1e-6) and out.status == "no fix"


def test_wall_seen_on_the_path_triggers_a_replan_around_it():
    nav = Navigator.from_config([FRAME.to_geodetic(10.0, 0.0)[:2]], CFG, size_m=40.0)
    nav.step(_fix(0.0, 0.0), 0.0, None, 0)
    wall = np.column_stack([np.full(41, 5.0), np.linspace(-2, 2, 41)])
    out = nav.step(_fix(0.1, 0.0), 0.0, wall, 10**6)  # well before the replan period
    assert out.replanned and out.path.length_m > 10.5


def test_the_target_keeps_in_sight_round_a_bend_of_the_path():
    """Round a wall's end, from points on the path and beside it (a robot off its path), the target is the
    farthest path point within the look-ahead that the straight line reaches without crossing a blocked
    cell; where the full look-ahead point is cut off, it comes nearer."""
    nav = Navigator.from_config([FRAME.to_geodetic(10.0, 0.0)[:2]], CFG, size_m=40.0)
    nav.step(_fix(0.0, 0.0), 0.0, None, 0)
    wall = np.column_stack([np.full(41, 5.0), np.linspace(-2, 2, 41)])
    nav.step(_fix(0.0, 0.0), 0.0, wall, 1)
    path, look = nav.path, CFG.planner.lookahead_m
    assert path.length_m > 10.5  # round the wall's end
    pts = path.points
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    sight = nav.planner.in_sight
    nearer = k = 0
    for s in np.arange(0.0, path.length_m - look, 0.25):
        j = min(int(np.searchsorted(cum, s, side="right") - 1), len(seg) - 1)
        u = (pts[j + 1] - pts[j]) / seg[j]
        for off in (0.0, 0.6, -0.6):  # on the path, and beside it on either side (the fusion smooths its corners)
            x, y = pts[j] + (s - cum[j]) * u + off * np.array([-u[1], u[0]])
            k += 1
            g = nav.step(_fix(x, y), 0.0, None, 2 + k).goal
            assert nav.path is path  # the same plan all along (no replan is due)
            full = path.lookahead_point(g.x_m, g.y_m, look)
            assert g.distance_m == pytest.approx(full[2])  # still to go: along the path, whatever the target
            reach = np.hypot(g.target_x_m - g.x_m, g.target_y_m - g.y_m)
            assert reach <= look + abs(off) + 1e-6
            further = np.array([path.lookahead_point(g.x_m, g.y_m, d)[:2] for d in np.arange(look, 0.0, -0.05)])
            ok = sight(path, (g.x_m, g.y_m), further)
            if not ok.any():
                continue  # nothing ahead in sight: the nearest candidate (checked below not to be far)
            assert sight(path, (g.x_m, g.y_m), np.array([[g.target_x_m, g.target_y_m]]))[0], (x, y)
            # no path point further along (within the look-ahead, a grid cell's worth) is in sight
            along = np.hypot(further[:, 0] - g.target_x_m, further[:, 1] - g.target_y_m)
            k_t = int(np.argmin(along))
            assert not ok[:max(k_t - 5, 0)].any(), (x, y)
            if not ok[0]:
                nearer += 1
                assert reach < look - 0.2
    assert nearer >= 1  # beside the path the full look-ahead point was cut off, and the target came nearer


def test_mission_done_after_the_last_waypoint():
    nav = Navigator.from_config([FRAME.to_geodetic(3.0, 0.0)[:2]], CFG, size_m=40.0)
    out = nav.step(_fix(2.5, 0.0), 0.0, None, 0)
    assert out.done and out.goal is None and nav.tracker.reached == 1


def test_parameters_come_from_the_navigation_config():
    cfg = NavigationConfig.model_validate({"reach_radius_m": 3.0, "planner": {"lookahead_m": 2.5}})
    nav = Navigator.from_config([FRAME.to_geodetic(3.0, 0.0)[:2]], cfg, size_m=40.0)
    assert nav.tracker.radius == 3.0 and nav.lookahead == 2.5
    # a waypoint 2.5 m away is reached with a 3 m radius (it is not with the default 1.5 m)
    assert nav.step(_fix(0.5, 0.0), 0.0, None, 0).done
    with pytest.raises(TypeError):
        Navigator([], FRAME, nav.planner)  # no defaults restated in the constructor


def test_a_waypoint_without_progress_is_given_up_and_the_next_one_taken():
    cfg = NavigationConfig.model_validate({"give_up_s": 10.0, "give_up_progress_m": 1.0})
    wps = [FRAME.to_geodetic(10.0, 0.0)[:2], FRAME.to_geodetic(0.0, 10.0)[:2]]
    nav = Navigator.from_config(wps, cfg, size_m=40.0)
    s = 10**9
    out = None
    for k in range(10):  # 0.9 m of progress in 9 s: not enough, but not 10 s yet
        out = nav.step(_fix(0.1 * k, 0.0), 0.0, None, k * s)
    assert out.waypoint_index == 0 and not nav.tracker.skipped
    out = nav.step(_fix(0.9, 0.0), 0.0, None, 10 * s)  # 10 s without coming 1 m nearer
    assert out.waypoint_index == 1 and nav.tracker.skipped == [0] and "given up" in out.status
    assert nav.tracker.reached == 0 and not out.done
    assert np.hypot(out.goal.target_x_m - 0.9, out.goal.target_y_m - 10.0) < np.hypot(0.9, 10.0)  # heads for the next
    for k in range(11, 20):  # driving towards the next one: progress, nothing given up
        out = nav.step(_fix(0.9, 1.0 * (k - 10)), 1.57, None, k * s)
    assert nav.tracker.skipped == [0] and out.waypoint_index == 1
    out = nav.step(_fix(0.0, 9.8), 1.57, None, 21 * s)
    assert out.done and nav.tracker.reached == 1 and nav.tracker.skipped == [0]


def test_a_detour_round_something_newly_seen_restarts_the_progress_count():
    cfg = NavigationConfig.model_validate({"give_up_s": 10.0})
    nav = Navigator.from_config([FRAME.to_geodetic(10.0, 0.0)[:2]], cfg, size_m=40.0)
    s = 10**9
    nav.step(_fix(0.0, 0.0), 0.0, None, 0)
    nav.step(_fix(2.0, 0.0), 0.0, None, 4 * s)  # 2 m of progress at t = 4 s
    wall = np.column_stack([np.full(81, 5.0), np.linspace(-4, 4, 81)])
    out = nav.step(_fix(2.0, 0.0), 0.0, wall, 5 * s)  # a wall: the path is now much longer
    assert out.replanned and out.path.length_m > 10.0
    out = nav.step(_fix(2.0, 0.5), 0.0, None, 14 * s)  # 10 s after the last progress, 9 s into the detour
    assert not nav.tracker.skipped
    out = nav.step(_fix(2.0, 0.5), 0.0, None, 15.5 * s)
    assert nav.tracker.skipped == [0]


def test_a_waypoint_the_map_holds_no_way_to_is_given_up_once_the_robot_is_as_near_as_it_can_get():
    cfg = NavigationConfig()
    wps = [FRAME.to_geodetic(8.0, 0.0)[:2], FRAME.to_geodetic(0.0, 8.0)[:2]]
    nav = Navigator.from_config(wps, cfg, size_m=40.0)
    xs, ys = np.meshgrid(np.arange(5.0, 11.0, 0.1), np.arange(-8.0, 8.0, 0.1))  # the waypoint lies in it
    out = nav.step(_fix(0.0, 0.0), 0.0, np.column_stack([xs.ravel(), ys.ravel()]), 0)
    assert out.path is not None and out.path.short_m > 2.0 and "unreachable on the map" in out.status
    end = out.path.points[-1]
    assert end[0] < 5.0 and not nav.tracker.skipped
    assert 0.0 < out.goal.target_x_m < end[0] and out.goal.distance_m == pytest.approx(out.path.length_m, abs=0.3)
    out = nav.step(_fix(end[0] - 0.5, end[1]), 0.0, None, 10**9)  # 0.5 m from it, within the reach radius
    assert nav.tracker.skipped == [0] and out.waypoint_index == 1 and not out.done
    assert "waypoint 1/2 given up: unreachable on the map, came within" in out.status
    assert out.path is not None and out.path.short_m == 0.0  # and on to the next one


def _path_clearance(path, x, y) -> float:
    """Least distance (m) from the point (x, y) to the polyline of ``path``."""
    a, b = path.points[:-1], path.points[1:]
    ab = b - a
    t = np.clip(((x - a[:, 0]) * ab[:, 0] + (y - a[:, 1]) * ab[:, 1]) / np.maximum((ab ** 2).sum(1), 1e-12), 0, 1)
    q = a + t[:, None] * ab
    return float(np.hypot(q[:, 0] - x, q[:, 1] - y).min())


def test_a_robot_held_in_place_takes_the_way_ahead_as_blocked_and_goes_another_way():
    cfg = NavigationConfig()
    wps = [FRAME.to_geodetic(10.0, 0.0)[:2], FRAME.to_geodetic(10.0, 10.0)[:2]]
    nav = Navigator.from_config(wps, cfg, size_m=40.0)
    s = 10**9
    for k in range(8):  # held at (2, 0), jittering a little (the pose filter): nothing yet
        out = nav.step(_fix(2.0 + 0.05 * (k % 2), 0.0), 0.0, None, k * s)
        assert not nav.held_blocks and "held" not in out.status
    assert _path_clearance(out.path, 3.2, 0.0) < 0.2  # straight on through where it is held
    out = nav.step(_fix(2.0, 0.05), 0.0, None, 8 * s)  # 8 s (navigation.held_s) within 0.5 m
    assert out.replanned and "held 8 s" in out.status and len(nav.held_blocks) == 1
    bx, by, at, index = nav.held_blocks[1]
    assert (bx, by) == pytest.approx((2.0 + cfg.held_block_ahead_m, 0.0), abs=0.15) and (at, index) == (8 * s, 0)
    # the new way keeps the disc and the planner's inflation off, and gets there
    clear = _path_clearance(out.path, bx, by)
    assert clear >= cfg.held_block_radius_m + cfg.planner.inflate_m - cfg.planner.resolution_m, clear
    assert np.allclose(out.path.points[-1], (10.0, 0.0), atol=0.01) and out.path.short_m == 0
    # held on: another disc 8 s later, where the new way was blocked; then the oldest goes as the
    # navigation.held_max_blocks + 1-th comes (more round a robot that stands box it in)
    for k in range(9, 16):
        nav.step(_fix(2.0, 0.05), 0.0, None, k * s)
    assert len(nav.held_blocks) == 1
    nav.step(_fix(2.0, 0.05), 0.0, None, 16 * s)
    assert list(nav.held_blocks) == [1, 2]
    assert not nav.tracker.skipped  # 16 s: not yet given up
    # standing on, the new ways round its discs do not count as detours that restart the progress count:
    # given up navigation.give_up_s after the last progress (t = 0), the discs of that waypoint with it
    for k in range(17, int(cfg.give_up_s)):
        nav.step(_fix(2.0, 0.05), 0.0, None, k * s)
        assert not nav.tracker.skipped and len(nav.held_blocks) <= cfg.held_max_blocks
    assert nav.held_count == 3 and len(nav.held_blocks) == 3
    out = nav.step(_fix(2.0, 0.05), 0.0, None, int(cfg.give_up_s) * s)
    assert nav.tracker.skipped == [0] and out.waypoint_index == 1 and not nav.held_blocks
    assert not [k for k in nav.planner.grid.keepout if k[0] == "held"]


def test_held_discs_are_forgotten_after_held_forget_s():
    cfg = NavigationConfig.model_validate({"give_up_s": 1000.0})
    nav = Navigator.from_config([FRAME.to_geodetic(10.0, 0.0)[:2]], cfg, size_m=40.0)
    s = 10**9
    for k in range(9):
        nav.step(_fix(2.0, 0.0), 0.0, None, k * s)
    assert len(nav.held_blocks) == 1
    # driving on (round the disc), it is forgotten navigation.held_forget_s after it was placed
    t = 8 * s + int(cfg.held_forget_s * s)
    for k, x in enumerate(np.linspace(2.0, 6.0, 9)):
        nav.step(_fix(x, 1.5), 0.0, None, 9 * s + k * s)
    nav.step(_fix(7.0, 1.0), 0.0, None, t - 1)
    assert len(nav.held_blocks) == 1 and ("held", 1) in nav.planner.grid.keepout
    nav.step(_fix(7.2, 1.0), 0.0, None, t)
    assert not nav.held_blocks and ("held", 1) not in nav.planner.grid.keepout


def test_no_clock_runs_while_the_robot_does_not_drive_itself():
    """Teleoperation or the e-stop for a minute: nothing given up, nothing taken as held; driving itself
    again, the waypoint gets its whole give_up_s anew."""
    cfg = NavigationConfig.model_validate({"give_up_s": 10.0})
    nav = Navigator.from_config([FRAME.to_geodetic(10.0, 0.0)[:2], FRAME.to_geodetic(0.0, 10.0)[:2]], cfg, size_m=40.0)
    s = 10**9
    for k in range(61):
        out = nav.step(_fix(0.0, 0.0), 0.0, None, k * s, driving=False)
    assert not nav.tracker.skipped and not nav.held_blocks and out.waypoint_index == 0
    for k in range(61, 71):  # driving itself again, held where it stands: a disc at 8 s, given up at 10 s
        out = nav.step(_fix(0.0, 0.0), 0.0, None, k * s)
        assert not nav.tracker.skipped, k
    assert len(nav.held_blocks) == 1
    out = nav.step(_fix(0.0, 0.0), 0.0, None, 71 * s)
    assert nav.tracker.skipped == [0] and out.waypoint_index == 1
