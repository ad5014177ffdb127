"""Path planning around obstacles already seen: an ENU occupancy grid and A* on it.

The grid covers a square of the map frame (ENU at the datum: x east, y north,
metres); cell (row, col) has its centre at (x0 + (col + ½)·res, y0 + (row + ½)·res).
Obstacles seen by the robot are marked and kept, so a dead end that was seen
once is planned around ever after. Unknown cells count as free (optimistic).
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import cv2
import numpy as np

SQRT2 = math.sqrt(2.0)


def astar(cost: np.ndarray, start: tuple[int, int], goal: tuple[int, int]) -> list[tuple[int, int]] | None:
    """Cheapest 8-connected path on a cost grid, or ``None`` when the goal cannot be reached.

    ``cost`` (rows, cols), float: per-cell cost ≥ 1 of entering it (inf = blocked).
    A step costs its length in cells (1 or √2) times the mean cost of the two
    cells; diagonal steps may not cut the corner of a blocked cell. The octile
    heuristic is admissible because costs are ≥ 1, so the path is optimal.
    Returns the cells from ``start`` to ``goal`` inclusive.
    """
    cost = np.asarray(cost, dtype=float)
    if cost.ndim != 2 or cost.size == 0:
        raise ValueError(f"cost must be a non-empty 2-D array, got shape {cost.shape}")
    if np.any(cost[np.isfinite(cost)] < 1.0) or np.isnan(cost).any():
        raise ValueError("cost cells must be >= 1 (or inf for blocked), no NaN")
    rows, cols = cost.shape
    for name, (r, c) in (("start", start), ("goal", goal)):
        if not (0 <= r < rows and 0 <= c < cols):
            raise ValueError(f"{name} cell {(r, c)} outside the grid {cost.shape}")
    if not np.isfinite(cost[goal]) or not np.isfinite(cost[start]):
        return None
    flat = cost.ravel().tolist()
    s, g = start[0] * cols + start[1], goal[0] * cols + goal[1]
    gr, gc = goal
    best = {s: 0.0}
    parent = {s: -1}
    closed = set()
    heap = [(0.0, 0.0, s)]
    steps = [(-1, 0, 1.0), (1, 0, 1.0), (0, -1, 1.0), (0, 1, 1.0),
             (-1, -1, SQRT2), (-1, 1, SQRT2), (1, -1, SQRT2), (1, 1, SQRT2)]
    inf = math.inf
    while heap:
        _, gcost, u = heapq.heappop(heap)
        if u in closed:
            continue
        if u == g:
            break
        closed.add(u)
        ur, uc = divmod(u, cols)
        cu = flat[u]
        for dr, dc, length in steps:
            vr, vc = ur + dr, uc + dc
            if not (0 <= vr < rows and 0 <= vc < cols):
                continue
            v = vr * cols + vc
            cv = flat[v]
            if cv == inf or v in closed:
                continue
            if dr and dc and (flat[ur * cols + vc] == inf or flat[vr * cols + uc] == inf):
                continue
            ng = gcost + length * 0.5 * (cu + cv)
            if ng < best.get(v, inf):
                best[v] = ng
                parent[v] = u
                ddr, ddc = abs(gr - vr), abs(gc - vc)
                h = (ddr + ddc) + (SQRT2 - 2.0) * min(ddr, ddc)
                heapq.heappush(heap, (ng + h, ng, v))
    if g not in parent:
        return None
    path = []
    u = g
    while u != -1:
        path.append(divmod(u, cols))
        u = parent[u]
    return path[::-1]


NEAREST_DRIVE_WEIGHT = 0.5  # m of nearness to an unreachable goal given up per m of the robot's distance


@dataclass(frozen=True)
class PlannedPath:
    """A planned trajectory in the map frame: points (M, 2) [x east, y north] in metres."""

    points: np.ndarray
    length_m: float
    inflate_m: float | None = None  # the inflation it was planned with, when not the planner's own
    confirmed_only: bool = False  # planned round the grid's confirmed cells only (a squeeze)
    short_m: float = 0.0  # how far its end lies from the goal asked for (> 0: the goal cannot be reached on the map)

    def lookahead_point(self, x_m: float, y_m: float, lookahead_m: float) -> tuple[float, float, float]:
        """The trajectory point ``lookahead_m`` further along the path than the robot's projection onto it.

        Returns (x, y, remaining path length from the robot's projection to the end);
        the end point when less than ``lookahead_m`` remains.
        """
        q, remaining = self.lookahead_points(x_m, y_m, np.array([lookahead_m], dtype=float))
        return float(q[0, 0]), float(q[0, 1]), remaining

    def lookahead_points(self, x_m: float, y_m: float, lookahead_m: np.ndarray) -> tuple[np.ndarray, float]:
        """:meth:`lookahead_point` for several distances (K,) from one projection of the robot onto the
        path: the points (K, 2) and the remaining path length (m)."""
        pts = self.points
        d = np.asarray(lookahead_m, dtype=float).reshape(-1)
        if len(pts) == 1:
            return np.repeat(pts[:1].astype(float), len(d), axis=0), float(np.hypot(pts[0, 0] - x_m, pts[0, 1] - y_m))
        a, b = pts[:-1], pts[1:]
        ab = b - a
        seg = np.hypot(ab[:, 0], ab[:, 1])
        t = np.clip(((x_m - a[:, 0]) * ab[:, 0] + (y_m - a[:, 1]) * ab[:, 1]) / np.maximum(seg**2, 1e-12), 0.0, 1.0)
        proj = a + t[:, None] * ab
        k = int(np.argmin(np.hypot(proj[:, 0] - x_m, proj[:, 1] - y_m)))
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        s0 = cum[k] + t[k] * seg[k]
        s1 = np.minimum(s0 + d, cum[-1])
        j = np.clip(np.searchsorted(cum, s1, side="right") - 1, 0, len(seg) - 1)
        u = np.where(seg[j] > 0, (s1 - cum[j]) / np.where(seg[j] > 0, seg[j], 1.0), 0.0)
        return a[j] + u[:, None] * ab[j], float(cum[-1] - s0)


class OccupancyGrid:
    """Obstacles seen so far, on a square ENU grid of ``size_m`` centred at (cx, cy), ``resolution_m`` cells."""

    def __init__(self, size_m: float, resolution_m: float, center_m: tuple[float, float] = (0.0, 0.0)):
        if not (resolution_m > 0 and size_m > resolution_m):
            raise ValueError(f"need size_m > resolution_m > 0, got size {size_m}, resolution {resolution_m}")
        self.res = float(resolution_m)
        self.n = int(math.ceil(size_m / resolution_m))
        self.x0 = center_m[0] - self.n * self.res / 2
        self.y0 = center_m[1] - self.n * self.res / 2
        self.occupied = np.zeros((self.n, self.n), dtype=bool)
        # cells seen in many frames (the map's keeper confirms them; None: it does not, all occupied count)
        self.confirmed: np.ndarray | None = None
        self.keepout: dict[object, tuple[float, float, float]] = {}  # key -> (x m, y m, radius m)
        self.fence: tuple[float, float, float, float] | None = None  # (x min, y min, x max, y max) m
        self.version = 0  # bumped whenever a new cell becomes occupied or a keep-out disc changes

    def cell(self, x_m: float, y_m: float) -> tuple[int, int]:
        """(row, col) of a map point, clipped into the grid."""
        c = int(np.clip((x_m - self.x0) // self.res, 0, self.n - 1))
        r = int(np.clip((y_m - self.y0) // self.res, 0, self.n - 1))
        return r, c

    def center(self, r: int, c: int) -> tuple[float, float]:
        return self.x0 + (c + 0.5) * self.res, self.y0 + (r + 0.5) * self.res

    def _cells_under(self, points_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(rows, cols) of the grid cells under map points (K, 2); points off the grid are left out."""
        pts = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        cols = np.floor((pts[:, 0] - self.x0) / self.res).astype(int)
        rows = np.floor((pts[:, 1] - self.y0) / self.res).astype(int)
        ok = (rows >= 0) & (rows < self.n) & (cols >= 0) & (cols < self.n)
        return rows[ok], cols[ok]

    def mark(self, points_xy: np.ndarray) -> int:
        """Mark obstacle points (K, 2) in the map frame; returns how many cells were new."""
        rows, cols = self._cells_under(points_xy)
        new = int((~self.occupied[rows, cols]).sum())
        if new:
            self.occupied[rows, cols] = True
            self.version += 1
        return new

    def clear(self, points_xy: np.ndarray) -> int:
        """Unmark the cells under points (K, 2) in the map frame (seen free again); returns how many
        were occupied."""
        rows, cols = self._cells_under(points_xy)
        gone = int(self.occupied[rows, cols].sum())
        if gone:
            self.occupied[rows, cols] = False
            if self.confirmed is not None:
                self.confirmed[rows, cols] = False
            self.version += 1
        return gone

    def shift(self, east_cells: int, north_cells: int) -> None:
        """Move every obstacle cell (occupied and confirmed) by whole cells east and north: the map of
        what was seen follows a change of where the pose puts the robot. Cells moved off the grid are
        lost, those moved in are free; keep-out discs and the fence stay where they are in the map frame."""
        dx, dy = int(east_cells), int(north_cells)
        if not (dx or dy):
            return
        for layer in (self.occupied, self.confirmed):
            if layer is None:
                continue
            moved = np.zeros_like(layer)
            src = layer[max(0, -dy):self.n - max(0, dy), max(0, -dx):self.n - max(0, dx)]
            moved[max(0, dy):max(0, dy) + src.shape[0], max(0, dx):max(0, dx) + src.shape[1]] = src
            layer[...] = moved
        self.version += 1

    def keep_confirmed(self) -> None:
        """Keep a layer of confirmed cells (none yet) from now on: a squeeze plans round those only."""
        if self.confirmed is None:
            self.confirmed = np.zeros(self.occupied.shape, dtype=bool)

    def centers(self, cells: np.ndarray) -> np.ndarray:
        """Map points (K, 2) at the centres of the True cells of an (n, n) mask."""
        rows, cols = np.nonzero(cells)
        return np.column_stack([self.x0 + (cols + 0.5) * self.res, self.y0 + (rows + 0.5) * self.res])

    def confirm(self, points_xy: np.ndarray, on: bool = True) -> int:
        """Mark the cells under points (K, 2) as confirmed (seen in many frames; ``on`` False: no longer),
        keeping the layer from then on; a confirmed cell is occupied. Returns how many cells changed."""
        self.keep_confirmed()
        rows, cols = self._cells_under(points_xy)
        changed = int((self.confirmed[rows, cols] != on).sum())
        if changed:
            self.confirmed[rows, cols] = on
            if on:
                self.occupied[rows, cols] = True
            self.version += 1
        return changed

    def set_keepout(self, key, x_m: float, y_m: float, radius_m: float) -> bool:
        """Put (or move) keep-out disc ``key`` (a victim: nobody drives over a person) at (x, y) with
        ``radius_m``; it blocks and costs like an obstacle of that radius. True when it changed by at
        least a cell (smaller moves are not worth a new plan)."""
        if not (math.isfinite(x_m) and math.isfinite(y_m) and math.isfinite(radius_m) and radius_m >= 0):
            raise ValueError(f"a keep-out disc needs finite x, y and radius >= 0 m, got {x_m}, {y_m}, {radius_m}")
        old = self.keepout.get(key)
        if old is not None and math.hypot(old[0] - x_m, old[1] - y_m) < self.res and abs(old[2] - radius_m) < 1e-9:
            return False
        self.keepout[key] = (float(x_m), float(y_m), float(radius_m))
        self.version += 1
        return True

    def drop_keepout(self, key) -> bool:
        """Take keep-out disc ``key`` away; True when there was one."""
        if self.keepout.pop(key, None) is None:
            return False
        self.version += 1
        return True

    def set_fence(self, x_min: float, y_min: float, x_max: float, y_max: float) -> None:
        """Keep paths inside this rectangle of the map frame (m): the cells whose centre lies outside
        are blocked (a geofence round the mission area)."""
        box = tuple(float(v) for v in (x_min, y_min, x_max, y_max))
        if not (all(math.isfinite(v) for v in box) and box[0] < box[2] and box[1] < box[3]):
            raise ValueError(f"a geofence needs finite x_min < x_max and y_min < y_max, got {box}")
        if box != self.fence:
            self.fence = box
            self.version += 1

    def outside_fence(self) -> np.ndarray:
        """(n, n) bool: cells whose centre lies outside the geofence (none without one)."""
        if self.fence is None:
            return np.zeros(self.occupied.shape, dtype=bool)
        xs = self.x0 + (np.arange(self.n) + 0.5) * self.res
        ys = self.y0 + (np.arange(self.n) + 0.5) * self.res
        x0, y0, x1, y1 = self.fence
        return ((xs[None, :] < x0) | (xs[None, :] > x1)) | ((ys[:, None] < y0) | (ys[:, None] > y1))

    def obstacle_distance(self, confirmed_only: bool = False) -> np.ndarray:
        """Metres from each cell centre to the nearest occupied cell (``confirmed_only``: confirmed cell,
        when the grid keeps them) or keep-out disc (inf: none)."""
        dist = np.full(self.occupied.shape, np.inf)
        occ = self.confirmed if confirmed_only and self.confirmed is not None else self.occupied
        if occ.any():
            free = (~occ).astype(np.uint8)
            dist = cv2.distanceTransform(free, cv2.DIST_L2, 5).astype(float) * self.res
        if self.keepout:
            xs = self.x0 + (np.arange(self.n) + 0.5) * self.res
            ys = self.y0 + (np.arange(self.n) + 0.5) * self.res
            for x, y, r in self.keepout.values():
                d = np.maximum(np.hypot(xs[None, :] - x, ys[:, None] - y) - r, 0.0)
                np.minimum(dist, d, out=dist)
        return dist

    def cost_map(self, inflate_m: float, margin_m: float, margin_cost: float, confirmed_only: bool = False) -> np.ndarray:
        """Cost per cell: inf within ``inflate_m`` of an obstacle (``confirmed_only``: of a confirmed one)
        or keep-out disc and outside the geofence, 1 + up to ``margin_cost`` in the margin beyond obstacles."""
        cost = np.ones(self.occupied.shape)
        if self.occupied.any() or self.keepout:
            dist = self.obstacle_distance(confirmed_only)  # m to the nearest obstacle
            if margin_m > 0:
                t = np.clip((inflate_m + margin_m - dist) / margin_m, 0.0, 1.0)
                cost += margin_cost * t
            cost[dist <= inflate_m] = np.inf
        cost[self.outside_fence()] = np.inf
        return cost


class PathPlanner:
    """Plans from the robot to the current waypoint on an :class:`OccupancyGrid` with :func:`astar`.

    When the robot itself stands within the inflation of an obstacle, the blocked
    cells near it (but not the occupied ones) are opened so it can leave; a goal
    inside an obstacle's inflation moves to the nearest open cell within 2 m.
    When no path exists with ``inflate_m``, one is looked for with ``tight_inflate_m``
    (the margin's cost then spans both, keeping the path in the middle of a gap): stereo
    noise on a doorway's edges narrows it on the map, and 2 × 0.55 m of inflation closed
    doorways 1.6–2.4 m wide to a 0.8 m wide robot (passages seeds 1, 2).
    When the goal cannot be reached even so (it lies on what the map holds as an obstacle, e.g.
    the steep bank of a ditch, or beyond a wall with no way round inside the geofence), ``plan``
    returns the path to the reachable cell nearest the goal, its ``short_m`` how far that is from
    the goal: the robot gets as near as the map lets it instead of driving blind at the waypoint.
    ``plan`` returns ``None`` only when the robot cannot move on the grid at all.
    A path at ``squeeze_inflate_m`` round the confirmed cells only (seen in many frames, when the
    grid keeps them) shorter by ``squeeze_saving_m`` than the one found is taken instead: each
    frame's marks are placed with that frame's GPS-noisy pose, so a doorway's two wall ends smear
    into it from both sides in marks of a few frames each, and a detour round a wall is long;
    at the doorway the stereo sees whether it is open (the safety layer holds the robot off what
    it sees), and a doorway truly shut is confirmed soon and blocks the path again.
    """

    def __init__(self, grid: OccupancyGrid, inflate_m: float, margin_m: float, margin_cost: float,
                 tight_inflate_m: float | None = None, squeeze_inflate_m: float | None = None,
                 squeeze_saving_m: float = 6.0):
        self.grid = grid
        self.inflate = float(inflate_m)
        self.margin = float(margin_m)
        self.margin_cost = float(margin_cost)
        self.tight = None if tight_inflate_m is None or tight_inflate_m >= inflate_m else float(tight_inflate_m)
        self.squeeze = None if squeeze_inflate_m is None or squeeze_inflate_m >= inflate_m else float(squeeze_inflate_m)
        if not squeeze_saving_m > 0:
            raise ValueError(f"squeeze_saving_m must be > 0, got {squeeze_saving_m}")
        self.squeeze_saving = float(squeeze_saving_m)
        self._cost: dict[tuple[float, bool], tuple[int, np.ndarray]] = {}  # (inflation m, confirmed only) -> (grid version, cost map)

    @classmethod
    def from_config(cls, cfg, center_m=(0.0, 0.0)) -> "PathPlanner":
        """From a :class:`sarbot.config.PlannerConfig`."""
        return cls(OccupancyGrid(cfg.size_m, cfg.resolution_m, center_m), cfg.inflate_m, cfg.margin_m, cfg.margin_cost,
                   cfg.tight_inflate_m, cfg.squeeze_inflate_m, cfg.squeeze_saving_m)

    def _costs(self, inflate_m: float | None = None, confirmed_only: bool = False) -> np.ndarray:
        inflate = self.inflate if inflate_m is None else float(inflate_m)
        got = self._cost.get((inflate, confirmed_only))
        if got is None or got[0] != self.grid.version:
            margin = self.margin + (self.inflate - inflate)  # a tight plan still pays to pass near
            got = (self.grid.version, self.grid.cost_map(inflate, margin, self.margin_cost, confirmed_only))
            self._cost[(inflate, confirmed_only)] = got
        return got[1]

    def blocked(self, path: PlannedPath) -> bool:
        """Whether a path now crosses a blocked cell (new obstacles were seen on it), at the inflation
        it was planned with."""
        cost = self._costs(path.inflate_m, path.confirmed_only)
        pts = path.points
        return not all(self._line_clear(cost, a, b) for a, b in zip(pts[:-1], pts[1:]))

    def _line_clear(self, cost: np.ndarray, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the segment from map point ``a`` to ``b`` (m), sampled every half cell after ``a``,
        crosses no blocked (infinite-cost) cell of ``cost``."""
        g = self.grid
        n = max(int(np.ceil(np.hypot(*(b - a)) / (0.5 * g.res))), 1)
        q = a + np.linspace(0.0, 1.0, n + 1)[1:, None] * (b - a)
        cols = np.clip(((q[:, 0] - g.x0) // g.res).astype(int), 0, g.n - 1)
        rows = np.clip(((q[:, 1] - g.y0) // g.res).astype(int), 0, g.n - 1)
        return bool(np.all(np.isfinite(cost[rows, cols])))

    def in_sight(self, path: PlannedPath, start_xy: tuple[float, float], ends_xy: np.ndarray) -> np.ndarray:
        """For each point of ``ends_xy`` (K, 2) (map frame, m), whether the straight line from ``start_xy``
        to it keeps off the cells blocked at ``path``'s inflation, the robot's own surroundings opened as
        for planning (it may stand in an obstacle's inflation): a chord across a bend of the path must not
        cut its corner. Returns (K,) bool."""
        g = self.grid
        inflate = self.inflate if path.inflate_m is None else path.inflate_m
        cost = self._start_costs(g.cell(*start_xy), inflate, path.confirmed_only)
        a = np.asarray(start_xy, dtype=float)
        return np.array([self._line_clear(cost, a, b) for b in np.asarray(ends_xy, dtype=float).reshape(-1, 2)], dtype=bool)

    def plan(self, start_xy: tuple[float, float], goal_xy: tuple[float, float]) -> PlannedPath | None:
        path = self._plan(start_xy, goal_xy, self.inflate)
        if path is None and self.tight is not None:
            path = self._plan(start_xy, goal_xy, self.tight)
        if path is None:
            path = self._plan_nearest(start_xy, goal_xy, self.inflate if self.tight is None else self.tight)
        if self.squeeze is not None and path is not None:
            straight = math.hypot(goal_xy[0] - start_xy[0], goal_xy[1] - start_xy[1])
            # (a path with short_m > 0 does not get there at all: any squeeze path that does is worth it)
            if path.short_m > 0 or path.length_m > straight + self.squeeze_saving:
                sq = self._plan(start_xy, goal_xy, self.squeeze, confirmed_only=True)
                if sq is not None and sq.short_m == 0 and (path.short_m > 0 or sq.length_m < path.length_m - self.squeeze_saving):
                    path = sq
        return path

    def _start_costs(self, s: tuple[int, int], inflate: float, confirmed_only: bool = False) -> np.ndarray:
        """The cost map with the blocked (not occupied) cells round the start cell ``s`` opened when the
        robot stands in an obstacle's inflation, so it can leave."""
        g = self.grid
        cost = self._costs(inflate, confirmed_only)
        if not np.isfinite(cost[s]):
            cost = cost.copy()
            k = int(math.ceil((inflate + g.res) / g.res))
            r0, c0 = s
            sl = (slice(max(r0 - k, 0), r0 + k + 1), slice(max(c0 - k, 0), c0 + k + 1))
            patch = cost[sl]
            patch[~np.isfinite(patch) & ~g.occupied[sl]] = 1.0 + self.margin_cost
        return cost

    def _plan_nearest(self, start_xy: tuple[float, float], goal_xy: tuple[float, float], inflate: float) -> PlannedPath | None:
        """The path to the cell nearest ``goal_xy`` among those reachable from the start (4-connected,
        which A*'s no-corner-cutting 8-connected moves always reach; nearness is the goal's distance plus
        ``NEAREST_DRIVE_WEIGHT`` × the start's), or None when the start is shut in."""
        g = self.grid
        s = g.cell(*start_xy)
        cost = self._start_costs(s, inflate)
        free = np.isfinite(cost)
        if not free[s]:
            return None
        _, labels = cv2.connectedComponents(free.astype(np.uint8), connectivity=4)
        rr, cc = np.nonzero(labels == labels[s])
        xy = np.column_stack([g.x0 + (cc + 0.5) * g.res, g.y0 + (rr + 0.5) * g.res])
        d = np.hypot(xy[:, 0] - goal_xy[0], xy[:, 1] - goal_xy[1])
        # nearest the goal, but a metre nearer is not worth two more of driving: by the goal's distance
        # alone the end flipped from one side of a ditch to the other as cells were seen (field 16)
        j = int(np.argmin(d + NEAREST_DRIVE_WEIGHT * np.hypot(xy[:, 0] - start_xy[0], xy[:, 1] - start_xy[1])))
        t = (int(rr[j]), int(cc[j]))
        cells = astar(cost, s, t) if t != s else [s]
        if cells is None:
            return None
        pts = np.array([g.center(r, c) for r, c in cells], dtype=float).reshape(-1, 2)
        pts[0] = start_xy
        pts = _simplify(pts)
        length = float(np.hypot(*np.diff(pts, axis=0).T).sum()) if len(pts) > 1 else 0.0
        return PlannedPath(pts, length, None if inflate == self.inflate else inflate, short_m=float(d[j]))

    def _plan(self, start_xy: tuple[float, float], goal_xy: tuple[float, float], inflate: float,
              confirmed_only: bool = False) -> PlannedPath | None:
        g = self.grid
        s, t = g.cell(*start_xy), g.cell(*goal_xy)
        cost = self._start_costs(s, inflate, confirmed_only)
        if not np.isfinite(cost[t]):
            rr, cc = np.nonzero(np.isfinite(cost))
            if rr.size == 0:
                return None
            d = np.hypot(rr - t[0], cc - t[1]) * g.res
            j = int(np.argmin(d))
            if d[j] > 2.0:
                return None
            t = (int(rr[j]), int(cc[j]))
        cells = astar(cost, s, t)
        if cells is None:
            return None
        pts = np.array([g.center(r, c) for r, c in cells])
        pts[0] = start_xy
        short = 0.0
        if t == g.cell(*goal_xy):
            pts[-1] = goal_xy
        else:  # the goal's cell is blocked: the path ends at the nearest open cell (within 2 m)
            short = float(np.hypot(pts[-1, 0] - goal_xy[0], pts[-1, 1] - goal_xy[1]))
        pts = _simplify(pts)
        length = float(np.hypot(*np.diff(pts, axis=0).T).sum()) if len(pts) > 1 else 0.0
        return PlannedPath(pts, length, None if inflate == self.inflate else inflate, confirmed_only, short_m=short)


def _simplify(pts: np.ndarray) -> np.ndarray:
    """Drop interior points that lie on a straight run (keeps corners only)."""
    if len(pts) <= 2:
        return pts
    d = np.diff(pts, axis=0)
    turn = np.abs(d[1:, 0] * d[:-1, 1] - d[1:, 1] * d[:-1, 0]) > 1e-9
    keep = np.concatenate([[True], turn, [True]])
    return pts[keep]
