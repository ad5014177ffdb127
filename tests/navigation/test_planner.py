import math

import numpy as np
import pytest

from sarbot.navigation.planner import OccupancyGrid, PathPlanner, PlannedPath, astar


def test_astar_empty_grid_is_octile_optimal():
    cost = np.ones((20, 30))
    path = astar(cost, (2, 3), (12, 25))
    assert path[0] == (2, 3) and path[-1] == (12, 25)
    steps = np.diff(np.array(path), axis=0)
    length = sum(math.hypot(*s) for s in steps)
    assert length == pytest.approx(12 + 10 * math.sqrt(2))  # 22 cols, 10 rows: 10 diagonal + 12 straight


def test_astar_goes_around_a_wall_and_reports_no_path():
    cost = np.ones((11, 11))
    cost[:9, 5] = np.inf  # wall with a gap at rows 9-10
    path = astar(cost, (0, 0), (0, 10))
    assert path is not None and all(np.isfinite(cost[c]) for c in path)
    assert max(r for r, _ in path) >= 9
    cost[:, 5] = np.inf
    assert astar(cost, (0, 0), (0, 10)) is None
    with pytest.raises(ValueError, match="outside the grid"):
        astar(cost, (0, 0), (0, 11))
    with pytest.raises(ValueError, match=">= 1"):
        astar(np.zeros((3, 3)), (0, 0), (2, 2))


def test_no_corner_cutting():
    cost = np.ones((2, 2))
    cost[0, 1] = cost[1, 0] = np.inf
    assert astar(cost, (0, 0), (1, 1)) is None


def test_planner_plans_around_a_seen_dead_end_and_keeps_clearance():
    g = OccupancyGrid(40.0, 0.25)
    ys = np.arange(-3, 3.01, 0.1)
    xs = np.arange(4, 8.01, 0.1)
    wall = np.vstack([np.column_stack([np.full(ys.size, 8.0), ys]), np.column_stack([xs, np.full(xs.size, 3.0)]),
                      np.column_stack([xs, np.full(xs.size, -3.0)])])
    pl = PathPlanner(g, inflate_m=0.5, margin_m=0.0, margin_cost=4.0)
    straight = pl.plan((0.0, 0.0), (14.0, 0.0))
    assert straight.length_m == pytest.approx(14.0, abs=0.15)  # nothing seen yet: straight (cell centres)
    assert g.mark(wall) > 0 and g.mark(wall) == 0  # marking twice adds nothing
    assert pl.blocked(straight)
    around = pl.plan((0.0, 0.0), (14.0, 0.0))
    assert around.length_m > 16.0
    # every path point keeps the inflation distance from the wall points
    dense = np.vstack([np.linspace(a, b, 20) for a, b in zip(around.points[:-1], around.points[1:])])
    d = np.hypot(dense[:, None, 0] - wall[None, :, 0], dense[:, None, 1] - wall[None, :, 1]).min()
    assert d > 0.5 - 0.25


def test_lookahead_point_along_the_path():
    p = PlannedPath(np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0]]), 8.0)
    assert p.lookahead_point(0.0, 0.0, 1.5) == pytest.approx((1.5, 0.0, 8.0))
    assert p.lookahead_point(3.5, 0.2, 1.5) == pytest.approx((4.0, 1.0, 4.5))
    assert p.lookahead_point(4.0, 3.9, 1.5) == pytest.approx((4.0, 4.0, 0.1))


def test_a_keepout_disc_blocks_like_an_obstacle_of_its_radius_and_can_move():
    g = OccupancyGrid(40.0, 0.25)
    pl = PathPlanner(g, inflate_m=0.5, margin_m=0.0, margin_cost=4.0)
    straight = pl.plan((0.0, 0.0), (14.0, 0.0))
    assert g.set_keepout("victim 1", 7.0, 0.0, 1.0)
    assert not g.set_keepout("victim 1", 7.1, 0.0, 1.0)  # less than a cell: not worth a new plan
    assert pl.blocked(straight)
    around = pl.plan((0.0, 0.0), (14.0, 0.0))
    dense = np.vstack([np.linspace(a, b, 20) for a, b in zip(around.points[:-1], around.points[1:])])
    assert np.hypot(dense[:, 0] - 7.0, dense[:, 1]).min() > 1.0 + 0.5 - 0.25  # disc + inflation, within a cell
    assert not g.occupied.any()  # a keep-out is not an obstacle seen
    assert g.set_keepout("victim 1", 7.0, 10.0, 1.0)  # the report moved away: the straight line is open again
    assert not pl.blocked(straight)
    with pytest.raises(ValueError, match="keep-out"):
        g.set_keepout("victim 2", float("nan"), 0.0, 1.0)


def test_a_geofence_keeps_paths_inside_its_box():
    grid = OccupancyGrid(40.0, 0.25)
    planner = PathPlanner(grid, inflate_m=0.5, margin_m=0.0, margin_cost=0.0)
    wall = np.column_stack([np.full(121, 0.0), np.linspace(-15.0, 15.0, 121)])  # a wall x = 0, |y| <= 15
    grid.mark(wall)
    free = planner.plan((-5.0, 0.0), (5.0, 0.0))
    assert free is not None and np.abs(free.points[:, 1]).max() > 15.0  # round an end of the wall
    grid.set_fence(-10.0, -10.0, 10.0, 10.0)  # the ends lie outside: no way round
    near = planner.plan((-5.0, 0.0), (5.0, 0.0))  # no way: as near as the map lets it, on this side
    assert near is not None and near.short_m > 5.0 and -1.5 < near.points[-1, 0] < 0.0
    assert near.short_m == pytest.approx(np.hypot(near.points[-1, 0] - 5.0, near.points[-1, 1]))
    p = planner.plan((-5.0, -5.0), (-5.0, 5.0))
    assert p is not None and np.all(np.abs(p.points) <= 10.0)
    with pytest.raises(ValueError, match="geofence"):
        grid.set_fence(1.0, 0.0, 0.0, 1.0)


def test_a_gap_closed_by_the_inflation_is_planned_through_with_the_tight_one():
    grid = OccupancyGrid(40.0, 0.25)
    ys = np.arange(-15.0, 15.0, 0.05)
    grid.mark(np.column_stack([np.zeros((np.abs(ys) >= 0.5).sum()), ys[np.abs(ys) >= 0.5]]))  # a 1 m gap at y = 0
    grid.set_fence(-10.0, -10.0, 10.0, 10.0)  # no way round the wall
    wide = PathPlanner(grid, inflate_m=0.55, margin_m=0.6, margin_cost=4.0)
    assert wide.plan((-5.0, 0.0), (5.0, 0.0)).short_m > 4.0  # the gap's cells lie 0.5 m from the wall's
    tight = PathPlanner(grid, inflate_m=0.55, margin_m=0.6, margin_cost=4.0, tight_inflate_m=0.45)
    p = tight.plan((-5.0, 0.0), (5.0, 3.0))
    assert p is not None and p.inflate_m == 0.45
    crossing = np.interp(0.0, p.points[:, 0], p.points[:, 1])  # where it crosses the wall's line
    assert abs(crossing) < 0.25
    assert not tight.blocked(p)  # checked at the inflation it was planned with, so it is not replanned each tick
    grid.mark(np.array([[0.0, 0.1]]))  # the gap closes
    assert tight.blocked(p) and tight.plan((-5.0, 0.0), (5.0, 3.0)).short_m > 4.0
    assert p.short_m == 0.0


def test_a_goal_inside_an_obstacle_gets_the_path_to_the_nearest_reachable_cell():
    """A waypoint on the far bank of a ditch the map holds as a 6 × 12 m obstacle: the path ends at the
    reachable cell nearest it; walled in, the robot gets as near as it can inside the wall."""
    grid = OccupancyGrid(40.0, 0.25)
    xs, ys = np.meshgrid(np.arange(2.0, 8.0, 0.1), np.arange(-6.0, 6.0, 0.1))
    grid.mark(np.column_stack([xs.ravel(), ys.ravel()]))
    planner = PathPlanner(grid, inflate_m=0.5, margin_m=0.0, margin_cost=0.0, tight_inflate_m=0.4)
    p = planner.plan((-3.0, 0.0), (5.0, 0.0))
    assert p is not None and p.short_m == pytest.approx(np.hypot(p.points[-1, 0] - 5.0, p.points[-1, 1]))
    assert 1.3 < p.points[-1, 0] < 2.0 and abs(p.points[-1, 1]) < 0.3 and 3.0 < p.short_m < 3.7
    assert planner.plan((-3.0, 0.0), (-3.0, 5.0)).short_m == 0.0  # a goal it can reach: the whole way
    ring = np.array([[10.0 + 1.5 * np.cos(a), 10.0 + 1.5 * np.sin(a)] for a in np.linspace(0, 2 * np.pi, 200)])
    grid.mark(ring)
    inside = planner.plan((10.0, 10.0), (-3.0, 0.0))  # walled in: as near as it can get inside the ring
    assert inside.short_m > 14.0 and np.hypot(*(inside.points - 10.0).T).max() < 1.5 - 0.4


def test_of_two_ends_near_an_unreachable_goal_the_one_beside_the_robot_wins_over_a_nearer_far_one():
    """The goal inside a 7 × 12 m blob, 2.9 m from its east face and 4.9 m from its west face, where the
    robot stands: it stays at the west face instead of driving round the blob for 2 m of nearness."""
    grid = OccupancyGrid(40.0, 0.25)
    xs, ys = np.meshgrid(np.arange(2.0, 9.0, 0.1), np.arange(-6.0, 6.0, 0.1))
    grid.mark(np.column_stack([xs.ravel(), ys.ravel()]))
    planner = PathPlanner(grid, inflate_m=0.5, margin_m=0.0, margin_cost=0.0, tight_inflate_m=0.4)
    p = planner.plan((1.2, 2.5), (6.5, 2.5))
    assert p.length_m < 1.0 and p.points[-1, 0] < 2.0 and 4.6 < p.short_m < 5.2
    far = planner.plan((12.0, 2.5), (6.5, 2.5))  # from the east, the east face
    assert far.points[-1, 0] > 9.0 and far.short_m < 3.2


# The evidence the robot held of a wall's 1.7 m doorway 13 s into passages seed 26: frames that hit
# each 0.25 m cell, net of misses ("#" 10 or more; top row y -13.5 m, rows south; columns east from
# x = -14 m). The wall stands at x = -12 m (placed about 0.5 m west by the pose's GPS bias) with its
# gap at y -16.23 to -14.51 m; marks of each wall end, placed with each frame's noisy pose, smear
# into it from both sides and shut it on the map (on from 2 hits), but in few frames each.
DOORWAY_HITS_13S = """\
.....##1.45.....
.....#74841.....
.....###0.......
....4##6........
......07........
.......52.......
.......2........
.......0........
.......0........
.....4#41.1.....
....###4........
....###50.......
....5##1........
....7##.2.......
....##84........
....##8..11....."""


def _doorway_grid(wall_to_m: float, confirm_hits: int | None = 8) -> OccupancyGrid:
    grid = OccupancyGrid(60.0, 0.25)
    on, sure = [], []
    for r, row in enumerate(DOORWAY_HITS_13S.splitlines()):
        for c, ch in enumerate(row):
            hits = 10 if ch == "#" else (int(ch) if ch.isdigit() else 0)
            xy = (-14.0 + (c + 0.5) * 0.25, -13.5 + 0.125 - r * 0.25)
            if hits >= 2:
                on.append(xy)
            if confirm_hits is not None and hits >= confirm_hits:
                sure.append(xy)
    wall = [(-12.4, y) for y in np.concatenate([np.arange(-wall_to_m, -17.4, 0.1), np.arange(-13.3, wall_to_m - 15.0, 0.1)])]
    grid.mark(np.array(on + wall))
    if confirm_hits is not None:
        grid.confirm(np.array(sure + wall))
    return grid


def test_a_doorway_the_pose_noise_shut_on_the_map_is_squeezed_through_when_the_way_round_is_long():
    start, goal = (-15.4, -15.5), (-9.0, -15.37)
    grid = _doorway_grid(wall_to_m=30.0)  # the wall runs on 15 m past the doorway each way
    plain = PathPlanner(grid, inflate_m=0.55, margin_m=0.6, margin_cost=4.0, tight_inflate_m=0.45)
    round_ = plain.plan(start, goal)
    assert round_.short_m == 0.0 and round_.length_m > 20.0  # round the wall's end
    squeeze = PathPlanner(grid, inflate_m=0.55, margin_m=0.6, margin_cost=4.0, tight_inflate_m=0.45,
                          squeeze_inflate_m=0.3, squeeze_saving_m=6.0)
    p = squeeze.plan(start, goal)
    assert p.confirmed_only and p.inflate_m == 0.3 and p.short_m == 0.0 and p.length_m < 9.0
    crossing = np.interp(-12.4, p.points[:, 0], p.points[:, 1])
    assert -16.0 < crossing < -14.5  # through the doorway's confirmed opening
    assert not squeeze.blocked(p)
    grid.confirm(np.array([[-12.4, y] for y in np.arange(-16.3, -14.4, 0.1)]))  # seen shut in many frames
    assert squeeze.blocked(p) and squeeze.plan(start, goal).length_m > 20.0


def test_without_confirmed_cells_a_squeeze_keeps_off_every_mark():
    """A grid that keeps no confirmed cells (a planner used alone): the squeeze plans round all marks."""
    grid = _doorway_grid(wall_to_m=30.0, confirm_hits=None)
    squeeze = PathPlanner(grid, inflate_m=0.55, margin_m=0.6, margin_cost=4.0, tight_inflate_m=0.45,
                          squeeze_inflate_m=0.3, squeeze_saving_m=6.0)
    assert squeeze.plan((-15.4, -15.5), (-9.0, -15.37)).length_m > 20.0


def test_a_short_way_round_is_kept_over_a_squeeze():
    start, goal = (-15.4, -15.5), (-9.0, -15.37)
    grid = _doorway_grid(wall_to_m=18.0)  # the patch's wall alone, ~2 m past the doorway each way
    squeeze = PathPlanner(grid, inflate_m=0.55, margin_m=0.6, margin_cost=4.0, tight_inflate_m=0.45,
                          squeeze_inflate_m=0.3, squeeze_saving_m=6.0)
    p = squeeze.plan(start, goal)
    assert p.inflate_m is None and not p.confirmed_only and p.length_m < 6.4 + 6.0
    with pytest.raises(ValueError, match="squeeze_saving_m"):
        PathPlanner(grid, inflate_m=0.55, margin_m=0.6, margin_cost=4.0, squeeze_saving_m=0.0)


def test_confirmed_cells_leave_with_the_cell_or_on_their_own():
    grid = OccupancyGrid(10.0, 0.25)
    assert grid.confirmed is None and grid.confirm(np.array([[1.0, 1.0], [2.0, 2.0]])) == 2
    assert grid.occupied[grid.cell(1.0, 1.0)] and grid.confirmed[grid.cell(2.0, 2.0)]
    v = grid.version
    assert grid.confirm(np.array([[1.0, 1.0]])) == 0 and grid.version == v  # no change, no new plan
    assert grid.confirm(np.array([[1.0, 1.0]]), on=False) == 1 and grid.occupied[grid.cell(1.0, 1.0)]
    assert grid.clear(np.array([[2.0, 2.0]])) == 1 and not grid.confirmed[grid.cell(2.0, 2.0)]
