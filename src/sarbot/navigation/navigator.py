"""The navigation node's core: GPS fix → pose → waypoint → A* path → the go-to-goal target.

:class:`Navigator` holds the datum, the waypoint tracker and the planner's map.
``step(fix, yaw_rad, obstacle_points, now_ns)`` takes a parsed receiver report
(:class:`sarbot.msgs.GnssFix`), the heading from the pose source (rad, ENU: from
east towards north), the obstacle points seen this tick (map frame, metres) and
returns a :class:`NavOutput` with the go-to-goal input, a :class:`sarbot.msgs.Goal`
(frame ``map``). Its parameters come from :class:`sarbot.config.NavigationConfig`
(:meth:`Navigator.from_config`), where their defaults are written.
It never raises on a bad fix: without a valid fix it keeps the last position
and says so; with no position yet there is no goal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sarbot.msgs import GnssFix, Goal
from sarbot.navigation.geodesy import LocalFrame
from sarbot.navigation.planner import PathPlanner, PlannedPath
from sarbot.navigation.waypoints import Waypoint, WaypointTracker, validate_waypoints


@dataclass(frozen=True)
class NavOutput:
    """One navigation tick. ``goal`` is None when there is no position yet or the mission is done."""

    goal: Goal | None
    position: tuple[float, float] | None  # map frame (ENU), metres
    waypoint_index: int
    done: bool
    replanned: bool
    path: PlannedPath | None
    status: str = ""


class Navigator:
    """Waypoints (lat/lon, validated), reached one after the other; the path is replanned on the map of
    obstacles seen so far every ``replan_period_s``, when the waypoint changes, or when new obstacles
    block it. The go-to-goal target is the path point ``lookahead_m`` ahead; without a path on the map
    it is the waypoint itself. A waypoint the map holds no way to (``PlannedPath.short_m`` > 0: the
    path ends at the reachable point nearest it) is given up once the robot is within the reach radius
    of that point. A waypoint whose distance along the path (straight, without one) has
    not come down by ``give_up_progress_m`` in ``give_up_s`` is given up (``tracker.skipped``) and the
    next one taken: the robot tells the operator and goes on with the mission.

    Held (driving itself, it moved less than ``held_move_m`` in ``held_s``: the safety layer holds it
    before something the map does not show where it is, or it rocks between two ways round), the path
    ``held_block_ahead_m`` ahead is taken as blocked: a keep-out disc of ``held_block_radius_m`` there
    (forgotten after ``held_forget_s``, when the waypoint changes, or as the oldest of more than
    ``held_max_blocks``: more round a robot that stands on box it in), and a new plan, which goes
    another way. Not driving itself (``driving`` False: teleoperation or the e-stop) neither counts as
    held nor as no progress: both clocks start anew when it drives itself again."""

    def __init__(self, waypoints_latlon, frame: LocalFrame, planner: PathPlanner, reach_radius_m: float,
                 max_radius_m: float, min_separation_m: float, lookahead_m: float, replan_period_s: float,
                 give_up_s: float, give_up_progress_m: float, held_s: float, held_move_m: float,
                 held_block_ahead_m: float, held_block_radius_m: float, held_forget_s: float, held_max_blocks: int):
        self.frame = frame
        self.waypoints: list[Waypoint] = validate_waypoints(waypoints_latlon, frame, max_radius_m, min_separation_m)
        self.tracker = WaypointTracker(self.waypoints, reach_radius_m)
        self.planner = planner
        if not lookahead_m > 0 or not replan_period_s > 0:
            raise ValueError(f"lookahead_m and replan_period_s must be > 0, got {lookahead_m}, {replan_period_s}")
        if not (give_up_s > 0 and give_up_progress_m > 0):
            raise ValueError(f"give_up_s and give_up_progress_m must be > 0, got {give_up_s}, {give_up_progress_m}")
        self.give_up_ns = int(round(give_up_s * 1e9))
        self.give_up_progress = float(give_up_progress_m)
        held = (held_s, held_move_m, held_block_ahead_m, held_block_radius_m, held_forget_s)
        if not all(v > 0 and math.isfinite(v) for v in held):
            raise ValueError("held_s, held_move_m, held_block_ahead_m, held_block_radius_m and held_forget_s "
                             f"must be finite and > 0, got {held}")
        self.held_ns, self.held_move = int(round(held_s * 1e9)), float(held_move_m)
        self.held_ahead, self.held_radius = float(held_block_ahead_m), float(held_block_radius_m)
        self.held_forget_ns = int(round(held_forget_s * 1e9))
        if not held_max_blocks >= 1:
            raise ValueError(f"held_max_blocks must be >= 1, got {held_max_blocks}")
        self.held_max = int(held_max_blocks)
        self._anchor: tuple[float, float, int] | None = None  # (x m, y m, since ns): where the robot was last found
        self._moved_at: int | None = None  # when it last moved held_move_m from there (ns)
        # n -> (x m, y m, placed ns, waypoint index): the discs in place
        self.held_blocks: dict[int, tuple[float, float, int, int]] = {}
        self.held_count = 0  # times held so far (each a disc and a new plan)
        self._best: tuple[int, float, int] | None = None  # (waypoint index, least distance to go m, since ns)
        self.lookahead = float(lookahead_m)
        self.replan_ns = int(replan_period_s * 1e9)
        self.position: tuple[float, float] | None = None
        self.path: PlannedPath | None = None
        self.replans = 0
        self._planned_at: int | None = None
        self._planned_for = -1
        self.last_given_up = ""

    @classmethod
    def from_config(cls, waypoints_latlon, nav_cfg, center_m=(0.0, 0.0), size_m: float | None = None) -> "Navigator":
        """From a :class:`sarbot.config.NavigationConfig`; the map is centred at ``center_m``."""
        pcfg = nav_cfg.planner if size_m is None else nav_cfg.planner.model_copy(update={"size_m": size_m})
        return cls(waypoints_latlon, LocalFrame.from_config(nav_cfg), PathPlanner.from_config(pcfg, center_m),
                   nav_cfg.reach_radius_m, nav_cfg.max_radius_m, nav_cfg.min_separation_m, pcfg.lookahead_m,
                   pcfg.replan_period_s, nav_cfg.give_up_s, nav_cfg.give_up_progress_m, nav_cfg.held_s,
                   nav_cfg.held_move_m, nav_cfg.held_block_ahead_m, nav_cfg.held_block_radius_m, nav_cfg.held_forget_s,
                   nav_cfg.held_max_blocks)

    def step(self, fix: GnssFix | None, yaw_rad: float, obstacle_points: np.ndarray | None, now_ns: int,
             driving: bool = True) -> NavOutput:
        """One tick: ``driving`` False while the robot does not drive itself (teleoperation, e-stop)."""
        status = ""
        if fix is not None and fix.valid and fix.lat_deg is not None:
            try:
                e, n, _ = self.frame.to_enu(fix.lat_deg, fix.lon_deg)
                self.position = (float(e), float(n))
            except ValueError as err:
                status = f"fix rejected: {err}"
        else:
            status = "no fix"
        if obstacle_points is not None and len(obstacle_points):
            self.planner.grid.mark(obstacle_points)
        if self.position is None:
            return NavOutput(None, None, self.tracker.index, self.tracker.done, False, None, status or "no position yet")
        x, y = self.position
        if not driving:  # no clock runs: progress and being held count anew once it drives itself
            self._best = self._anchor = self._moved_at = None
        current = self.tracker.update(x, y)
        self._forget_blocks(now_ns)
        if current is not None and self._given_up(now_ns):
            status, current = self._give_up(f"no progress in {self.give_up_ns / 1e9:g} s")
        if current is None:
            return NavOutput(None, self.position, self.tracker.index, True, False, self.path, "all waypoints reached")
        replanned = False
        due = self._planned_at is None or now_ns - self._planned_at >= self.replan_ns
        if self.path is None or self._planned_for != self.tracker.index or due or self.planner.blocked(self.path):
            self._plan(x, y, current, now_ns)
            replanned = True
        if self.path is not None and self.path.short_m > 0:
            tx, ty, remaining = self.path.lookahead_point(x, y, self.lookahead)
            if remaining <= self.tracker.radius:
                # as near as the map lets it: waiting give_up_s there, held at an obstacle, helps nothing
                near = math.hypot(current.east_m - x, current.north_m - y)
                status, current = self._give_up(f"unreachable on the map, came within {near:.1f} m")
                if current is None:
                    return NavOutput(None, self.position, self.tracker.index, True, False, None, "all waypoints reached")
                self._plan(x, y, current, now_ns)
                replanned = True
            else:
                status = status or (f"waypoint {self.tracker.index + 1}/{len(self.waypoints)} unreachable on the map: "
                                    f"to the nearest reachable point, {self.path.short_m:.1f} m short")
        if driving and self.path is not None and self._held(x, y, now_ns):
            bx, by, _ = self.path.lookahead_point(x, y, self.held_ahead)
            self.held_count += 1
            if len(self.held_blocks) >= self.held_max:
                self._drop_block(min(self.held_blocks))
            self.held_blocks[self.held_count] = (bx, by, int(now_ns), self.tracker.index)
            self.planner.grid.set_keepout(("held", self.held_count), bx, by, self.held_radius)
            self._plan(x, y, current, now_ns)
            replanned = True
            status = status or (f"held {self.held_ns / 1e9:g} s: the way {self.held_ahead:g} m ahead taken as blocked "
                                f"(E {bx:.1f} N {by:.1f} m), replanned")
        if self.path is not None:
            tx, ty, remaining = self._target(x, y)
        else:
            tx, ty = current.east_m, current.north_m
            remaining = math.hypot(tx - x, ty - y)
            status = status or "no path on the map: heading for the waypoint"
        if driving:
            self._progress(remaining, now_ns, replanned)
        goal = Goal(x_m=x, y_m=y, yaw_rad=float(yaw_rad), target_x_m=float(tx), target_y_m=float(ty),
                    distance_m=float(remaining), stamp_ns=int(now_ns))
        return NavOutput(goal, self.position, self.tracker.index, False, replanned, self.path, status)

    def _target(self, x: float, y: float) -> tuple[float, float, float]:
        """The go-to-goal target: the path point ``lookahead_m`` ahead, or nearer, a grid cell at a time,
        until the straight line to it keeps off the blocked cells (:meth:`PathPlanner.in_sight`; the
        nearest candidate, a cell ahead, if none does). The full look-ahead cut the corner of an obstacle
        the path bends round: go-to-goal then pointed at it, and the safety layer held the robot off it
        (rubble 32: 25 s before a barrel). Returns (x, y, m still to go along the path)."""
        cand, remaining = self.path.lookahead_points(x, y, np.arange(self.lookahead, 0.0, -self.planner.grid.res))
        seen = self.planner.in_sight(self.path, (x, y), cand)
        k = int(np.argmax(seen)) if seen.any() else len(cand) - 1
        return float(cand[k, 0]), float(cand[k, 1]), remaining

    def _held(self, x: float, y: float, now_ns: int) -> bool:
        """Whether the robot has stayed within ``held_move_m`` of one place for ``held_s`` (then the place
        counts anew, so a robot held on counts again ``held_s`` later)."""
        a = self._anchor
        if a is None or math.hypot(x - a[0], y - a[1]) > self.held_move:
            self._anchor = (x, y, int(now_ns))
            self._moved_at = int(now_ns)
            return False
        if now_ns - a[2] < self.held_ns:
            return False
        self._anchor = (x, y, int(now_ns))
        return True

    def _forget_blocks(self, now_ns: int | None = None) -> None:
        """Take away the discs placed for another waypoint than the current, and (``now_ns`` given) those
        placed ``held_forget_s`` ago."""
        for n, (_, _, at, index) in list(self.held_blocks.items()):
            if index != self.tracker.index or (now_ns is not None and now_ns - at >= self.held_forget_ns):
                self._drop_block(n)

    def _drop_block(self, n: int) -> None:
        del self.held_blocks[n]
        self.planner.grid.drop_keepout(("held", n))

    def _give_up(self, why: str) -> tuple[str, Waypoint | None]:
        """Give the current waypoint up (the path with it); the status saying so and the next waypoint."""
        status = f"waypoint {self.tracker.index + 1}/{len(self.waypoints)} given up: {why}"
        self.last_given_up = status
        self.path = None
        nxt = self.tracker.skip()
        self._forget_blocks()
        return status, nxt

    def _plan(self, x: float, y: float, current: Waypoint, now_ns: int) -> None:
        self.path = self.planner.plan((x, y), (current.east_m, current.north_m))
        self._planned_at, self._planned_for = now_ns, self.tracker.index
        self.replans += 1

    def _progress(self, to_go_m: float, now_ns: int, replanned: bool) -> None:
        """Note the distance still to go to the current waypoint (m, along the path); a new plan longer
        by twice the progress asked for is a detour round something newly seen: progress counts anew,
        unless the robot stands (it has not moved ``held_move_m`` in ``held_s``): held on, each new way
        round its discs was such a detour, and a robot that stood on never gave the waypoint up."""
        b = self._best
        moving = self._moved_at is not None and now_ns - self._moved_at < self.held_ns
        if b is None or b[0] != self.tracker.index or to_go_m <= b[1] - self.give_up_progress \
                or (replanned and moving and to_go_m > b[1] + 2 * self.give_up_progress):
            self._best = (self.tracker.index, float(to_go_m), int(now_ns))

    def _given_up(self, now_ns: int) -> bool:
        """Whether the current waypoint saw no progress for ``give_up_s`` (see :meth:`_progress`)."""
        b = self._best
        return b is not None and b[0] == self.tracker.index and now_ns - b[2] >= self.give_up_ns
