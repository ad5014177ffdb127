"""The navigation node: the operator's waypoints, the map of obstacles seen, A*, the go-to-goal target.

Subscribes ``localization/pose`` (map frame), ``sensors/odometry`` (odom frame: with
``mission.map_anchor`` "odometry" each frame is placed by the position dead-reckoned from the wheels,
the map as a whole shifted in whole cells by the pose's offset from it, :mod:`sarbot.navigation.reckoning`;
"pose": by the pose nearest its stamp), ``perception/obstacles`` (ground points in
base_link, placed in the map frame with the pose of their stamp; a cell goes on the map once
points within ``mission.map_range_m`` of the robot hit it in ``mission.map_min_hits`` frames, so
one frame's far, noisy stereo does not wall the robot in), ``perception/traversability`` (each
column's ray up to its nearest obstacle was seen free: a frame takes ``mission.map_miss_weight`` of
a hit off each cell there from ``mission.map_clear_from_m`` on, so stereo noise, say in a doorway,
leaves the map again once seen through; the evidence is clamped at ``mission.map_max_hits``, so
that any cell can be seen away; a cell hit in ``mission.map_confirm_hits`` frames is
confirmed, the cells a squeeze through a doorway keeps off), ``victims/reports`` (each reported victim is a keep-out
disc of ``planner.victim_clearance_m`` on the map: the path goes around people),
paths stay inside a geofence ``planner.geofence_margin_m`` round the box of the waypoints, grown to
``planner.geofence_start_margin_m`` round the robot's position when they came,
``operator/waypoints`` (a new list replaces the mission; the map is kept) and ``operator/control``
(mode and e-stop, for the mission state).

Publishes ``navigation/goal`` (:class:`~sarbot.msgs.Goal`) each step while there is a waypoint to
go to, ``navigation/path`` when the path is replanned,
``navigation/grid`` (the occupancy grid, large) every ``grid_period_s`` and
``mission/state`` on every change and at least every ``state_period_s``.

The core is :class:`sarbot.navigation.navigator.Navigator`; it takes a receiver fix, so the
filtered pose goes in as the fix of base_link (its lat/lon at the datum). The map is a square
around the waypoints (its centre on a whole number of cells), at least ``navigation.planner.size_m``
wide.

With a :class:`~sarbot.navigation.progress.NavigationState` (the live robot's; never a headless
mission, which stays reproducible) the node keeps its mission progress on disk: the waypoint list,
the current waypoint, those given up and the map's evidence, written whole in one transaction on
every change of waypoint and at most every ``grid_period_s`` while the map changes, before that
step's messages go out. Started on the same mission and list it goes on from there (the waypoints
done stay done, the map is the one seen; the mission state says "resumed at waypoint k/n" until
the robot is on its way to another one); a failed write makes it say ``degraded`` once on stderr
and in :meth:`NavigationNode.status`, and it goes on (the next write that succeeds takes it all).
"""

from __future__ import annotations

import math
import sys
from collections import Counter, deque

import numpy as np

from sarbot import msgs
from sarbot.config import MissionConfig, NavigationConfig
from sarbot.navigation.evidence import free_cells, one_more_hit
from sarbot.navigation.geodesy import LocalFrame
from sarbot.navigation.navigator import Navigator
from sarbot.navigation.progress import NavigationState, Progress
from sarbot.navigation.reckoning import DeadReckoning
from sarbot.nodes.base import Inbox, Node, Outbox


def to_map(points_base: np.ndarray, pose: tuple[float, float, float]) -> np.ndarray:
    """Points (K, 2) in base_link (x forward, y left, m) into the map frame at ``pose`` (x, y, yaw)."""
    p = np.asarray(points_base, dtype=float).reshape(-1, 2)
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return np.column_stack([x + c * p[:, 0] - s * p[:, 1], y + s * p[:, 0] + c * p[:, 1]])


def waypoint_list(points_enu, nav: NavigationConfig, stamp_ns: int = 0) -> msgs.WaypointList:
    """A :class:`~sarbot.msgs.WaypointList` (lat/lon) of map-frame points (east, north), m."""
    frame = LocalFrame.from_config(nav)
    pts = []
    for e, n in points_enu:
        lat, lon, _ = frame.to_geodetic(float(e), float(n))
        pts.append(msgs.GeoPoint(lat_deg=float(lat), lon_deg=float(lon)))
    return msgs.WaypointList(waypoints=tuple(pts), stamp_ns=int(stamp_ns))


class NavigationNode(Node):
    """``waypoints`` the mission at start (a :class:`~sarbot.msgs.WaypointList`, or None: wait for
    ``operator/waypoints``); ``nav`` the navigation section; ``mission`` the rates; ``state`` the
    progress kept on disk (see the module; the node closes it)."""

    name = "navigation"
    subscribes = ("localization/pose", "sensors/odometry", "perception/obstacles", "perception/traversability",
                  "victims/reports", "operator/waypoints", "operator/control")
    publishes = ("navigation/goal", "navigation/path", "navigation/grid", "mission/state")

    def __init__(self, waypoints: msgs.WaypointList | None = None, nav: NavigationConfig | None = None,
                 mission: MissionConfig | None = None, camera_x_m: float = 0.0,
                 state: NavigationState | None = None):
        self.nav_cfg = nav or NavigationConfig()
        m = mission or MissionConfig()
        self.period_s = 1.0 / m.navigation_rate_hz
        self.grid_ns = int(round(m.grid_period_s * msgs.NS_PER_S))
        self.state_ns = int(round(m.state_period_s * msgs.NS_PER_S))
        self.pose_timeout_ns = int(round(m.sensor_timeout_s * msgs.NS_PER_S))
        self.degraded = ""
        self.frame = LocalFrame.from_config(self.nav_cfg)
        self.navigator: Navigator | None = None
        self.counts: Counter[str] = Counter()
        self.status_text = "no waypoints"
        self._poses: deque[msgs.Pose] = deque(maxlen=64)
        self.map_range_m = float(m.map_range_m)
        self.min_hits = int(m.map_min_hits)
        self.confirm_hits = max(int(m.map_confirm_hits), self.min_hits)
        self.max_hits = float(max(int(m.map_max_hits), self.confirm_hits))
        self.clear_from_m = float(m.map_clear_from_m)
        self.miss_weight = float(m.map_miss_weight)
        self.camera_x_m = float(camera_x_m)
        self._hits: Counter[tuple[int, int]] = Counter()  # evidence per cell (of the planner's size): +1 a hit, -miss_weight seen free
        # the cells are the dead-reckoned frame's (a map cell = a key + reckon.offset); None: the map frame's
        self.reckon = (DeadReckoning(self.nav_cfg.planner.resolution_m, odometry_timeout_s=m.sensor_timeout_s)
                       if m.map_anchor == "odometry" else None)
        self._fence: tuple[np.ndarray, np.ndarray, bool] | None = None  # fence box (m), robot yet to join it
        self._victims: dict[int, tuple[float, float]] = {}  # latest reported (east, north) m of each victim
        self._grid_at: int | None = None
        self._state_at: int | None = None
        self._state: tuple | None = None
        self.state = state
        self.resumed_at: int | None = None  # the waypoint index the mission resumed at (None: not resumed)
        self._runs = 1
        self._geo: list[tuple[float, float]] = []
        self._list_no = 0  # lists begun: a new one is a change to write
        self._saved_key: tuple | None = None
        self._saved_at: int | None = None
        self._map_dirty = False
        self._degraded = False
        if waypoints is not None:
            self.set_waypoints(waypoints)

    def set_waypoints(self, wl: msgs.WaypointList) -> bool:
        """Start a mission on these waypoints (the map seen so far is kept); False when they are refused."""
        geo = [(p.lat_deg, p.lon_deg) for p in wl.waypoints]
        try:
            enu = np.array([self.frame.to_enu(la, lo)[:2] for la, lo in geo], dtype=float).reshape(-1, 2)
            if not len(enu):
                raise ValueError("the waypoint list is empty")
            lo, hi = enu.min(axis=0), enu.max(axis=0)
            size = max(self.nav_cfg.planner.size_m, float((hi - lo).max()) + 2 * self.nav_cfg.planner.geofence_margin_m + 2.0)
            res = self.nav_cfg.planner.resolution_m
            center = tuple(float(v) for v in np.round((lo + hi) / 2 / (2 * res)) * 2 * res)  # cells of two lists align
            nav = Navigator.from_config(geo, self.nav_cfg, center, size_m=size)
        except ValueError as err:
            self.counts["waypoint lists refused"] += 1
            self.status_text = f"waypoints refused: {err}"
            return False
        if self.navigator is not None:
            old = self.navigator.planner.grid
            if (old.n, old.x0, old.y0, old.res) == (nav.planner.grid.n, nav.planner.grid.x0, nav.planner.grid.y0, nav.planner.grid.res):
                nav.planner.grid = old
            else:  # another square: carry the cells seen over
                nav.planner.grid.mark(old.centers(old.occupied))
                if old.confirmed is not None:
                    nav.planner.grid.confirm(old.centers(old.confirmed))
        margin = self.nav_cfg.planner.geofence_margin_m
        lo, hi = lo - margin, hi + margin
        self._fence = (lo, hi, True)  # the robot's next pose joins the box (it may start outside)
        nav.planner.grid.set_fence(lo[0], lo[1], hi[0], hi[1])
        nav.planner.grid.keep_confirmed()
        self.navigator = nav
        self.status_text = f"{len(nav.waypoints)} waypoints"
        self._geo, self._list_no, self.resumed_at, self._runs = geo, self._list_no + 1, None, 1
        if self.state is not None:
            self._resume(nav, self.state.begin(geo))
        return True

    # -- the progress on disk ----------------------------------------------------------------------
    def _resume(self, nav: Navigator, held: Progress | None) -> None:
        """Go on from ``held`` (the progress kept of this mission and list), if any: the waypoints done,
        the map's evidence (when it is of this map's cell size)."""
        if held is None:
            return
        n = len(nav.waypoints)
        nav.tracker.index = min(held.index, n)
        nav.tracker.skipped = [i for i in held.skipped if i < nav.tracker.index]
        cell_m = self.nav_cfg.planner.resolution_m
        kept = 0
        if held.cells and held.cell_m == cell_m:
            ox, oy = self._offset()
            cells = {(k[0] - ox, k[1] - oy): v for k, v in held.cells.items()}  # kept in map cells
            self._hits.update(cells)  # added to what came before the list (nothing, in a new process)
            on = [k for k in cells if self._hits[k] >= self.min_hits]
            if on:
                nav.planner.grid.mark(self._centres(on))
            sure = [k for k in cells if self._hits[k] >= self.confirm_hits]
            nav.planner.grid.confirm(self._centres(sure))
            kept = len(on)
        self.resumed_at, self._runs = nav.tracker.index, held.runs
        where = (f"resumed at waypoint {nav.tracker.index + 1}/{n}" if nav.tracker.index < n
                 else f"resumed with all {n} waypoints done")
        self.status_text = where
        print(f"sarbot: navigation node: {where} ({held.reached} reached, {len(nav.tracker.skipped)} given up before; "
              f"{kept} map cells kept; start {held.runs})", file=sys.stderr, flush=True)

    def _keep(self, now_ns: int) -> None:
        """Write the progress when the waypoint changed, or the map did and ``grid_period_s`` has passed
        since the last write; a failed write is said once (stderr, :meth:`status`) and retried at the next step."""
        nav = self.navigator
        if self.state is None or nav is None:
            return
        key = (self._list_no, nav.tracker.index, len(nav.tracker.skipped))
        due = key != self._saved_key or self._degraded or (
            self._map_dirty and (self._saved_at is None or now_ns - self._saved_at >= self.grid_ns - 1))
        if not due:
            return
        ox, oy = self._offset()
        cells = {(k[0] + ox, k[1] + oy): v for k, v in self._hits.items()}  # in map cells: the next start's frame
        ok = self.state.save(Progress(self._geo, nav.tracker.index, list(nav.tracker.skipped), cells,
                                      self.nav_cfg.planner.resolution_m, self._runs))
        if ok:
            self._saved_key, self._saved_at, self._map_dirty = key, now_ns, False
        if ok == self._degraded:  # a change: say it once
            self._degraded = not ok
            text = (f"degraded, the mission progress is no longer kept on disk: {self.state.error}" if not ok
                    else f"navigation state {self.state.path} written again")
            print(f"sarbot: navigation node: {text}", file=sys.stderr, flush=True)

    def _pose_at(self, stamp_ns: int) -> msgs.Pose | None:
        if not self._poses:
            return None
        return min(self._poses, key=lambda p: abs(p.stamp_ns - stamp_ns))

    def _offset(self) -> tuple[int, int]:
        """Cells (east, north) from a key of ``_hits`` to its map cell."""
        return self.reckon.offset if self.reckon is not None else (0, 0)

    def _centres(self, keys) -> np.ndarray:
        """Map points (K, 2) at the centres of the map cells of these ``_hits`` keys."""
        cell_m = self.nav_cfg.planner.resolution_m
        return (np.array(list(keys), dtype=float).reshape(-1, 2) + np.array(self._offset()) + 0.5) * cell_m

    def _placed(self, stamp_ns: int) -> tuple[float, float, float] | None:
        """The pose (x, y, yaw) a frame stamped ``stamp_ns`` is placed with, in the frame of ``_hits``' keys:
        the dead-reckoned position with the pose's heading, or the pose itself (``mission.map_anchor``)."""
        pose = self._pose_at(stamp_ns)
        if pose is None:
            return None
        if self.reckon is None:
            return pose.x_m, pose.y_m, pose.yaw_rad
        x, y = self.reckon.at(stamp_ns)
        return x, y, pose.yaw_rad

    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        now = int(now_ns)
        for wl in inbox.new("operator/waypoints"):
            self.set_waypoints(wl)
        new_poses = inbox.new("localization/pose")
        self._poses.extend(new_poses)
        if self.reckon is not None:
            shift = self.reckon.update(inbox.new("sensors/odometry"), new_poses)
            if shift != (0, 0) and self.navigator is not None:
                self.navigator.planner.grid.shift(*shift)  # the map follows where the pose puts the robot
                self.counts["map shifts"] += 1
        for rep in inbox.new("victims/reports"):
            self._victims[rep.victim_id] = (rep.east_m, rep.north_m)
        nav = self.navigator
        latest = inbox.latest("localization/pose")
        if nav is not None and self._fence is not None and self._fence[2] and latest is not None:
            p = np.array([latest.x_m, latest.y_m])
            if np.all(np.isfinite(p)):
                m = self.nav_cfg.planner.geofence_start_margin_m
                lo, hi = np.minimum(self._fence[0], p - m), np.maximum(self._fence[1], p + m)
                self._fence = (lo, hi, False)
                nav.planner.grid.set_fence(lo[0], lo[1], hi[0], hi[1])
        if nav is not None:
            for vid, (e, n) in self._victims.items():
                if math.isfinite(e) and math.isfinite(n):
                    nav.planner.grid.set_keepout(("victim", vid), e, n, self.nav_cfg.planner.victim_clearance_m)
        pts, sure, unsure = [], [], []
        hit_now: set[tuple[int, int]] = set()
        cell_m = self.nav_cfg.planner.resolution_m
        for obs in inbox.new("perception/obstacles"):
            placed = self._placed(obs.stamp_ns)
            if placed is None or not len(obs.points_m):
                continue
            near = obs.points_m[np.hypot(obs.points_m[:, 0], obs.points_m[:, 1]) <= self.map_range_m]
            p = to_map(near, placed)
            p = p[np.all(np.isfinite(p), axis=1)]
            for key in sorted(set(map(tuple, np.floor(p / cell_m).astype(np.int64).tolist()))):  # one hit per cell and frame
                hit_now.add(key)
                self._map_dirty = True
                before = self._hits[key]
                self._hits[key] = one_more_hit(before, self.max_hits)
                if before < self.min_hits <= before + 1.0:  # (again) on the map
                    pts.append(key)
                if before < self.confirm_hits <= before + 1.0:
                    sure.append(key)
        points = self._centres(pts) if pts else None
        cleared = []
        for tr in inbox.new("perception/traversability"):
            placed = self._placed(tr.stamp_ns)
            if placed is None or not tr.ground_line_found:
                continue
            seen = free_cells(tr, placed, cell_m, self.clear_from_m, self.map_range_m, self.camera_x_m)
            for key in seen - hit_now:
                n = self._hits.get(key, 0.0)
                if n <= 0:
                    continue
                self._hits[key] = max(n - self.miss_weight, 0.0)
                self._map_dirty = True
                if self._hits[key] < self.min_hits <= n:  # it was on the map: it leaves it
                    cleared.append(key)
                elif self._hits[key] < self.confirm_hits <= n:
                    unsure.append(key)
        if cleared and nav is not None:
            self.counts["cells cleared"] += nav.planner.grid.clear(self._centres(cleared))
        if nav is not None and (sure or unsure):
            nav.planner.grid.confirm(self._centres(sure))
            nav.planner.grid.confirm(self._centres(unsure), on=False)
        out: Outbox = []
        pose = inbox.latest("localization/pose")
        self.degraded = ""
        if pose is not None and now - pose.stamp_ns > self.pose_timeout_ns:
            # no pose for mission.sensor_timeout_s (localization down): no goal, so control stops
            # rather than steering by where the robot was
            self.degraded = f"pose {(now - pose.stamp_ns) / msgs.NS_PER_S:.1f} s old: no goal"
            self.counts["steps with a stale pose"] += 1
            pose = None
        ctl = inbox.latest("operator/control")
        mode, estop = (ctl.mode, ctl.estop) if ctl is not None else ("autonomous", False)
        if nav is None:
            index, total, done = 0, 0, False
        else:
            fix = None
            yaw = 0.0
            if pose is not None:
                lat, lon, _ = self.frame.to_geodetic(pose.x_m, pose.y_m)
                fix = msgs.GnssFix(sentence="GGA", valid=True, lat_deg=float(lat), lon_deg=float(lon), stamp_ns=pose.stamp_ns)
                yaw = pose.yaw_rad
            res = nav.step(fix, yaw, points, now, driving=mode == "autonomous" and not estop)
            if fix is None:
                res_status = self.degraded or "no pose yet"
            else:
                skipped = len(nav.tracker.skipped)
                done_text = "all waypoints reached" if not skipped else f"all waypoints done, {skipped} given up"
                res_status = done_text if res.done else (res.status if res.status != "no fix" else "")
            self.status_text = res_status or f"to waypoint {res.waypoint_index + 1}/{len(nav.waypoints)}"
            if self.resumed_at == res.waypoint_index and not res.done and res_status in ("", "no pose yet"):
                self.status_text = f"resumed at waypoint {res.waypoint_index + 1}/{len(nav.waypoints)}"
            if res.goal is not None and not self.degraded:
                out.append(("navigation/goal", res.goal))
            if res.replanned and res.path is not None:
                out.append(("navigation/path", msgs.Path(points_m=np.asarray(res.path.points, dtype=float),
                                                         waypoint_index=res.waypoint_index, stamp_ns=now)))
            if self._grid_at is None or now - self._grid_at >= self.grid_ns - 1:
                g = nav.planner.grid
                self._grid_at = now
                out.append(("navigation/grid", msgs.OccupancyGrid(cells=g.occupied.astype(np.uint8) * 255, resolution_m=g.res,
                                                                  origin_m=(float(g.x0), float(g.y0)), stamp_ns=now)))
            index, total, done = res.waypoint_index, len(nav.waypoints), res.done
        state = (mode, index, total, done, estop, self.status_text)
        if state != self._state or self._state_at is None or now - self._state_at >= self.state_ns - 1:
            self._state, self._state_at = state, now
            out.append(("mission/state", msgs.MissionState(mode=mode, waypoint_index=index, waypoints_total=total,
                                                           done=done, estop=estop, status=self.status_text, stamp_ns=now)))
        self._keep(now)
        return out

    def status(self) -> dict:
        nav = self.navigator
        return {"status": self.status_text, "counts": dict(self.counts), "degraded": self.degraded,
                "replans": nav.replans if nav else 0,
                "occupied_cells": int(nav.planner.grid.occupied.sum()) if nav else 0,
                "state": "off" if self.state is None else (f"degraded: {self.state.error}" if self._degraded else "kept"),
                "resumed_at": self.resumed_at}

    def close(self) -> None:
        if self.state is not None:
            self.state.close()
