"""The navigation node: obstacle points become grid cells at known map positions; goals, paths, state."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sarbot import msgs
from sarbot.config import MissionConfig, NavigationConfig
from sarbot.nodes.base import Inbox
from sarbot.nodes.navigation import NavigationNode, to_map, waypoint_list

NS = msgs.NS_PER_S
ONE_HIT = MissionConfig(map_min_hits=1)


def _pose(x, y, yaw, t_s=0.0):
    return msgs.Pose(x_m=x, y_m=y, yaw_rad=yaw, stamp_ns=int(round(t_s * NS)))


def _by_topic(out):
    got = {}
    for t, m in out:
        got.setdefault(t, []).append(m)
    return got


def test_to_map_rotates_and_translates_base_link_points():
    p = to_map(np.array([[2.0, 0.0], [3.0, 1.0]]), (10.0, 5.0, math.pi / 2))
    np.testing.assert_allclose(p, [[10.0, 7.0], [9.0, 8.0]], atol=1e-12)


def test_obstacle_points_land_in_the_grid_cells_under_their_map_positions():
    cfg = NavigationConfig()
    node = NavigationNode(waypoint_list([(20.0, 5.0), (20.0, 20.0)], cfg), cfg, ONE_HIT)
    box = Inbox(node.subscribes)
    box.put("localization/pose", _pose(10.0, 5.0, math.pi / 2))  # facing north
    # 2 m ahead, and 3 m ahead 1 m to the left (= west): map (10, 7) and (9, 8)
    box.put("perception/obstacles", msgs.ObstaclePoints(points_m=np.array([[2.0, 0.0], [3.0, 1.0]]), stamp_ns=0))
    got = _by_topic(node.step(0, box))
    grid = got["navigation/grid"][0]
    res, (x0, y0) = grid.resolution_m, grid.origin_m
    occupied = {(int(r), int(c)) for r, c in np.argwhere(grid.cells == 255)}
    want = {(int(math.floor((y - y0) / res)), int(math.floor((x - x0) / res))) for x, y in [(10.0, 7.0), (9.0, 8.0)]}
    assert occupied == want
    g = node.navigator.planner.grid
    for x, y in [(10.0, 7.0), (9.0, 8.0)]:
        assert g.occupied[g.cell(x, y)]
    # the goal is in the map frame, from the robot towards the first waypoint
    goal = got["navigation/goal"][0]
    assert (goal.x_m, goal.y_m) == pytest.approx((10.0, 5.0), abs=1e-6) and goal.target_x_m > 10.0
    assert got["mission/state"][0].waypoints_total == 2 and got["mission/state"][0].waypoint_index == 0
    assert len(got["navigation/path"]) == 1


def test_points_are_placed_with_the_pose_nearest_their_stamp():
    cfg = NavigationConfig()
    node = NavigationNode(waypoint_list([(20.0, 5.0)], cfg), cfg, ONE_HIT)
    box = Inbox(node.subscribes)
    box.put("localization/pose", _pose(0.0, 0.0, 0.0, 0.0))
    box.put("localization/pose", _pose(5.0, 0.0, 0.0, 0.5))
    box.put("perception/obstacles", msgs.ObstaclePoints(points_m=np.array([[2.0, 0.0]]), stamp_ns=0))
    node.step(int(0.5 * NS), box)
    g = node.navigator.planner.grid
    assert g.occupied[g.cell(2.0, 0.0)] and not g.occupied[g.cell(7.0, 0.0)]


def test_the_mission_is_done_at_the_last_waypoint_and_new_waypoints_keep_the_map():
    cfg = NavigationConfig()
    node = NavigationNode(None, cfg, ONE_HIT)
    box = Inbox(node.subscribes)
    box.put("operator/waypoints", waypoint_list([(3.0, 0.0)], cfg))
    box.put("localization/pose", _pose(0.0, 0.0, 0.0))
    box.put("perception/obstacles", msgs.ObstaclePoints(points_m=np.array([[1.5, 2.0]]), stamp_ns=0))
    got = _by_topic(node.step(0, box))
    assert not got["mission/state"][-1].done
    box.clear_new()
    box.put("localization/pose", _pose(2.9, 0.0, 0.0, 1.0))
    got = _by_topic(node.step(NS, box))
    assert got["mission/state"][-1].done and "navigation/goal" not in got
    box.clear_new()
    box.put("operator/waypoints", waypoint_list([(3.0, 10.0)], cfg, stamp_ns=2 * NS))
    got = _by_topic(node.step(2 * NS, box))
    assert not got["mission/state"][-1].done and got["navigation/goal"]
    g = node.navigator.planner.grid
    assert g.occupied[g.cell(1.5, 2.0)]


def test_a_refused_waypoint_list_is_counted_and_the_mission_kept():
    cfg = NavigationConfig()
    node = NavigationNode(waypoint_list([(3.0, 0.0)], cfg), cfg)
    far = msgs.WaypointList(waypoints=(msgs.GeoPoint(lat_deg=10.0, lon_deg=10.0),), stamp_ns=0)  # thousands of km away
    box = Inbox(node.subscribes)
    box.put("operator/waypoints", far)
    node.step(0, box)
    assert node.counts["waypoint lists refused"] == 1 and len(node.navigator.waypoints) == 1


def test_a_cell_needs_hits_in_two_frames_and_far_points_stay_off_the_map():
    cfg = NavigationConfig()
    node = NavigationNode(waypoint_list([(20.0, 0.0)], cfg), cfg, MissionConfig(map_range_m=6.0, map_min_hits=2))
    box = Inbox(node.subscribes)
    box.put("localization/pose", _pose(0.0, 0.0, 0.0))
    g = None
    for k in range(2):
        # 2 m ahead, twice in one frame (one hit), and 8 m ahead (beyond the range)
        box.put("perception/obstacles", msgs.ObstaclePoints(points_m=np.array([[2.1, 0.1], [2.15, 0.12], [8.1, 0.1]]),
                                                            stamp_ns=k * NS // 10))
        node.step(k * NS // 10, box)
        box.clear_new()
        g = node.navigator.planner.grid
        assert g.occupied[g.cell(2.1, 0.1)] == (k == 1)
    assert not g.occupied[g.cell(8.1, 0.1)] and int(g.occupied.sum()) == 1


def test_the_path_goes_around_a_reported_victim():
    cfg = NavigationConfig()
    node = NavigationNode(waypoint_list([(20.0, 0.0)], cfg), cfg, ONE_HIT)
    box = Inbox(node.subscribes)
    box.put("localization/pose", _pose(0.0, 0.0, 0.0))
    first = _by_topic(node.step(0, box))["navigation/path"][0].points_m
    assert np.abs(first[:, 1]).max() < 0.2  # nothing known: straight east
    box.put("victims/reports", msgs.VictimReport(victim_id=3, kind="head-left", east_m=10.0, north_m=0.2, lat_deg=0.0,
                                                 lon_deg=0.0, confidence=0.9, first_seen_ns=0, last_seen_ns=0, sightings=2,
                                                 stamp_ns=int(0.05 * NS)))
    box.put("localization/pose", _pose(0.0, 0.0, 0.0, 0.1))
    path = _by_topic(node.step(int(0.1 * NS), box))["navigation/path"][0].points_m
    dense = np.vstack([np.linspace(a, b, 30) for a, b in zip(path[:-1], path[1:])])
    clear = cfg.planner.victim_clearance_m + cfg.planner.inflate_m
    assert np.hypot(dense[:, 0] - 10.0, dense[:, 1] - 0.2).min() > clear - cfg.planner.resolution_m


def _trav(nearest_m, t_ns, f=1.0):
    a = np.linspace(0.57, -0.57, 61)
    return msgs.Traversability(alpha_rad=a, f=np.full(61, f), nearest_m=np.full(61, nearest_m), stamp_ns=t_ns)


def test_a_cell_seen_through_leaves_the_map_and_one_behind_the_nearest_obstacle_stays():
    cfg, m = NavigationConfig(), MissionConfig()  # map_min_hits 2: two frames put a cell on the map

    def noise_then(frames, noise=m.map_min_hits):
        node = NavigationNode(waypoint_list([(20.0, 0.0)], cfg), cfg, m, camera_x_m=0.5)
        box = Inbox(node.subscribes)
        for k in range(noise):  # stereo noise 4 m ahead, seen in `noise` frames
            t = int(k * 0.1 * NS)
            box.put("localization/pose", _pose(0.0, 0.0, 0.0, k * 0.1))
            box.put("perception/obstacles", msgs.ObstaclePoints(points_m=np.array([[4.0, 0.0]]), stamp_ns=t))
            node.step(t, box.take())
        g = node.navigator.planner.grid
        assert g.occupied[g.cell(4.0, 0.0)]
        for k, (nearest, f) in enumerate(frames, start=noise):
            t = int(k * 0.1 * NS)
            box.put("localization/pose", _pose(0.0, 0.0, 0.0, k * 0.1))
            box.put("perception/traversability", _trav(nearest, t, f))
            node.step(t, box.take())
        return node, bool(g.occupied[g.cell(4.0, 0.0)])

    # every column sees an obstacle 3 m ahead of the camera: the cell behind it stays
    assert noise_then([(3.0, 1.0)])[1]
    # no obstacle in any column and the ground seen (f = 1): the cell is seen through and leaves
    # once its evidence (+1 a hit, -map_miss_weight seen free) is below map_min_hits: seen in 3
    # frames (3.0), it stays after two free frames (2.0) and leaves after three (1.5)
    assert (m.map_min_hits, m.map_miss_weight) == (2, 0.5)
    free = (np.inf, 1.0)
    assert noise_then([free, free], noise=3)[1]
    node, occupied = noise_then([(3.0, 1.0), free, free, free], noise=3)
    assert not occupied and node.counts["cells cleared"] == 1
    # no obstacle but not known free (f < 1: too few disparities): nothing is cleared
    assert noise_then([(np.inf, 0.5), (np.inf, 0.5)])[1]


def test_the_geofence_is_the_waypoints_box_with_its_margin_grown_a_little_round_the_start():
    """5 m round the waypoints' box, 2 m round where the robot was when they came (the start may lie near
    the site's edge: a 5 m margin there took the robot off the site)."""
    cfg = NavigationConfig()
    p = cfg.planner
    node = NavigationNode(waypoint_list([(20.0, 5.0), (30.0, 20.0)], cfg), cfg, ONE_HIT)
    box = Inbox(node.subscribes)
    box.put("localization/pose", _pose(-4.0, -6.0, 0.0))
    node.step(0, box)
    fence = node.navigator.planner.grid.fence
    m, s = p.geofence_margin_m, p.geofence_start_margin_m
    assert s < m
    assert fence == pytest.approx((-4.0 - s, -6.0 - s, 30.0 + m, 20.0 + m))
    # a later pose outside does not move it: the fence is set once per waypoint list
    box.put("localization/pose", _pose(-20.0, -6.0, 0.0, 1.0))
    node.step(NS, box)
    assert node.navigator.planner.grid.fence == fence


def test_a_pose_older_than_the_sensor_timeout_gives_no_goal_and_says_so():
    """Localization down: steering by where the robot was would drive it blind to its goal."""
    cfg = NavigationConfig()
    node = NavigationNode(None, cfg, MissionConfig(sensor_timeout_s=1.0))
    box = Inbox(node.subscribes)
    box.put("operator/waypoints", waypoint_list([(10.0, 0.0)], cfg))
    box.put("localization/pose", _pose(0.0, 0.0, 0.0))
    assert _by_topic(node.step(int(0.9 * NS), box)).get("navigation/goal")  # 0.9 s old: still taken
    assert node.status()["degraded"] == ""
    box.clear_new()
    got = _by_topic(node.step(int(1.2 * NS), box))
    assert "navigation/goal" not in got
    assert node.status()["degraded"] == "pose 1.2 s old: no goal" and got["mission/state"][-1].status == "pose 1.2 s old: no goal"
    box.put("localization/pose", _pose(0.5, 0.0, 0.0, 1.3))
    assert _by_topic(node.step(int(1.3 * NS), box)).get("navigation/goal") and node.status()["degraded"] == ""


def test_a_cell_hit_in_map_confirm_hits_frames_is_confirmed_and_seen_free_it_is_no_longer():
    """The squeeze through a doorway keeps off confirmed cells only: a cell is confirmed from
    mission.map_confirm_hits hits (net of misses), and drops back once seen free below it."""
    cfg, m = NavigationConfig(), MissionConfig(map_min_hits=2, map_confirm_hits=4, map_miss_weight=0.5)
    node = NavigationNode(waypoint_list([(20.0, 0.0)], cfg), cfg, m, camera_x_m=0.5)
    box = Inbox(node.subscribes)
    g = node.navigator.planner.grid
    seen = []
    for k in range(5):
        t = int(k * 0.1 * NS)
        box.put("localization/pose", _pose(0.0, 0.0, 0.0, k * 0.1))
        box.put("perception/obstacles", msgs.ObstaclePoints(points_m=np.array([[4.0, 0.0]]), stamp_ns=t))
        node.step(t, box.take())
        seen.append((bool(g.occupied[g.cell(4.0, 0.0)]), bool(g.confirmed[g.cell(4.0, 0.0)])))
    assert seen == [(False, False), (True, False), (True, False), (True, True), (True, True)]
    for k in range(5, 8):  # seen free: 5 → 4.5 → 4.0 (still confirmed) → 3.5 (no longer, still on the map)
        t = int(k * 0.1 * NS)
        box.put("localization/pose", _pose(0.0, 0.0, 0.0, k * 0.1))
        box.put("perception/traversability", _trav(np.inf, t))
        node.step(t, box.take())
        seen.append((bool(g.occupied[g.cell(4.0, 0.0)]), bool(g.confirmed[g.cell(4.0, 0.0)])))
    assert seen[5:] == [(True, True), (True, True), (True, False)]


@pytest.mark.parametrize("max_hits, frames_to_clear", [(12, 21), (1000, 77)])
def test_a_cell_hit_in_many_frames_is_seen_away_in_a_bounded_number_of_them(max_hits, frames_to_clear):
    """A doorway's gap filled by stereo in 40 frames seen aslant (passages 217): its evidence is
    clamped at mission.map_max_hits, so looking through it clears it in (12 - 2) / 0.5 + 1 frames,
    not in (40 - 2) / 0.5 + 1."""
    cfg = NavigationConfig()
    m = MissionConfig(map_min_hits=2, map_confirm_hits=8, map_miss_weight=0.5, map_max_hits=max_hits)
    node = NavigationNode(waypoint_list([(20.0, 0.0)], cfg), cfg, m, camera_x_m=0.5)
    box = Inbox(node.subscribes)
    g = node.navigator.planner.grid
    k = 0
    for k in range(40):
        box.put("localization/pose", _pose(0.0, 0.0, 0.0, k * 0.1))
        box.put("perception/obstacles", msgs.ObstaclePoints(points_m=np.array([[4.0, 0.0]]), stamp_ns=int(k * 0.1 * NS)))
        node.step(int(k * 0.1 * NS), box.take())
    assert g.occupied[g.cell(4.0, 0.0)] and g.confirmed[g.cell(4.0, 0.0)]
    seen_through = 0
    while g.occupied[g.cell(4.0, 0.0)] and seen_through < 200:
        k += 1
        t = int(k * 0.1 * NS)
        box.put("localization/pose", _pose(0.0, 0.0, 0.0, k * 0.1))
        box.put("perception/traversability", _trav(np.inf, t))
        node.step(t, box.take())
        seen_through += 1
    assert seen_through == frames_to_clear


@pytest.mark.parametrize("control", [msgs.OperatorControl(mode="autonomous", estop=True, stamp_ns=0),
                                     msgs.OperatorControl(mode="teleoperation", stamp_ns=0)])
def test_under_the_e_stop_or_in_teleoperation_no_waypoint_is_given_up_nor_the_robot_held(control):
    """An operator who holds the e-stop (or drives) for a minute gets the mission back as it was;
    autonomous again and standing, the waypoint is taken as held at held_s and given up at give_up_s."""
    cfg = NavigationConfig()
    node = NavigationNode(None, cfg, ONE_HIT)
    box = Inbox(node.subscribes)
    box.put("operator/waypoints", waypoint_list([(10.0, 0.0), (0.0, 10.0)], cfg))
    box.put("operator/control", control)
    for k in range(61):
        box.put("localization/pose", _pose(0.0, 0.0, 0.0, k))
        got = _by_topic(node.step(k * NS, box))
        box.clear_new()
    nav = node.navigator
    assert not nav.tracker.skipped and nav.held_count == 0 and got["mission/state"][-1].waypoint_index == 0
    box.put("operator/control", msgs.OperatorControl(mode="autonomous", stamp_ns=61 * NS))
    statuses = []
    for k in range(61, 61 + int(cfg.give_up_s) + 1):
        box.put("localization/pose", _pose(0.0, 0.0, 0.0, k))
        statuses += [s.status for s in _by_topic(node.step(k * NS, box)).get("mission/state", [])]
        box.clear_new()
    assert nav.held_count == int(cfg.give_up_s // cfg.held_s) and any("held 8 s" in s for s in statuses)
    assert nav.tracker.skipped == [0] and any("given up" in s for s in statuses)


@pytest.mark.parametrize("anchor", ["odometry", "pose"])
def test_a_wall_seen_with_a_jittering_pose_stays_one_cell_thick_when_the_wheels_place_the_frames(anchor):
    """A wall 12 m east with a 2 m doorway (north -1..1 m), seen over 8 s of driving east at 1 m/s in
    frames placed with a pose jittering 0.3 m per axis: placed by dead reckoning the wall is a line of
    cells where the pose puts the robot and the doorway's middle free; placed by each frame's pose it
    smears over a metre and more."""
    cfg = NavigationConfig()
    node = NavigationNode(waypoint_list([(20.0, 0.0)], cfg), cfg, MissionConfig(map_anchor=anchor))
    rng = np.random.default_rng(3)
    wall = np.array([(12.0, y) for y in np.arange(-4.0, 4.01, 0.1) if abs(y) >= 1.0])
    for k in range(81):
        t, x = k / 10, k / 10
        box = Inbox(node.subscribes)
        e = rng.normal(0, 0.3, 2)
        box.put("localization/pose", _pose(x + e[0], e[1], 0.0, t))
        # the odom frame turned a quarter turn from the map's: the wheels' axes are turned by the heading
        box.put("sensors/odometry", msgs.Odometry(x_m=0.0, y_m=-x, yaw_rad=-math.pi / 2, stamp_ns=int(round(t * NS))))
        box.put("perception/obstacles", msgs.ObstaclePoints(points_m=wall - [x, 0.0], stamp_ns=int(round(t * NS))))
        node.step(int(round(t * NS)), box)
    g = node.navigator.planner.grid
    pts = g.centers(g.occupied)
    spread = np.ptp(pts[:, 0])
    if anchor == "pose":
        assert spread >= 1.0, spread  # the smear the map had before
        return
    assert spread <= 0.5 and abs(np.median(pts[:, 0]) - 12.0) < 0.6, pts  # a line, within a cell or two of the truth
    assert not len(pts[np.abs(pts[:, 1]) < 0.75])  # the doorway's middle free
    assert node.counts["map shifts"] > 0
