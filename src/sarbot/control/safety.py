"""Safety layer beyond the chapter (SPEC §3): speed cap from the nearest obstacle, stale-command stop.

Sits between the fusion's (v, α) and the motors: it reads the obstacle function as a
:class:`sarbot.msgs.Traversability` and gives a :class:`sarbot.msgs.MotorCommand`. v in
m/s, α in rad relative to the heading (positive = left), distances in metres from the
robot centre, stamps in integer nanoseconds. Parameters come from
:class:`sarbot.config.SafetyConfig` (``from_config``), where their defaults are written.
"""

from __future__ import annotations

import math

import numpy as np

from sarbot.msgs import NS_PER_S, MotorCommand, Traversability
from sarbot.navigation.evidence import one_more_hit


def speed_cap(distance_m: float, stop_distance_m: float, decel_mps2: float) -> float:
    """Largest speed that can still stop before ``stop_distance_m``: sqrt(2·a·max(d − d_stop, 0))."""
    if not decel_mps2 > 0:
        raise ValueError(f"decel_mps2 must be > 0, got {decel_mps2}")
    if np.isinf(distance_m):
        return float("inf")
    return float(np.sqrt(2.0 * decel_mps2 * max(distance_m - stop_distance_m, 0.0)))


class ObstacleMemory:
    """Obstacle points seen before, kept in one world-fixed frame (one per ``cell_m`` cell, newest wins):
    the map frame, or one dead-reckoned from the wheels (the caller places the points and the pose in it).

    ``add(points_xy, odometer_m)`` stores that frame's points (K, 2) with the distance
    the robot had driven when it saw them; ``local(pose, odometer_m)`` returns those
    seen less than ``keep_distance_m`` of driving ago (older ones have drifted with
    odometry) within ``radius_m`` of the robot, in base_link (x forward, y left,
    metres), for :meth:`SafetyLayer.apply`. A robot standing still forgets nothing.
    A cell counts only once ``min_hits`` calls of ``add`` (frames) have put a point in it:
    a speckle of stereo noise seen once must not stop the robot for good once it lies
    in the blind zone right in front of it, where the camera cannot see it cleared.
    ``see_free`` takes evidence off cells a frame saw through, by the rule the navigation
    map follows (:mod:`sarbot.navigation.evidence`); a cell's evidence stops growing at ``max_hits``.
    """

    def __init__(self, keep_distance_m: float, radius_m: float, cell_m: float = 0.1, min_hits: int = 1,
                 max_hits: float = math.inf):
        if not (keep_distance_m >= 0 and radius_m > 0 and cell_m > 0 and min_hits >= 1 and max_hits >= min_hits):
            raise ValueError(f"need keep_distance_m >= 0, radius_m > 0, cell_m > 0, 1 <= min_hits <= max_hits; "
                             f"got {keep_distance_m}, {radius_m}, {cell_m}, {min_hits}, {max_hits}")
        self.max_hits = float(max_hits)
        self.keep = float(keep_distance_m)
        self.radius = float(radius_m)
        self.cell = float(cell_m)
        self.min_hits = int(min_hits)
        self._pts: dict[tuple[int, int], tuple[float, float, float, int]] = {}

    @classmethod
    def from_config(cls, cfg) -> "ObstacleMemory":
        """From a :class:`sarbot.config.SafetyConfig` (``memory_distance_m``, ``memory_radius_m``,
        ``memory_cell_m``, ``memory_min_hits``, ``memory_max_hits``)."""
        return cls(cfg.memory_distance_m, cfg.memory_radius_m, cfg.memory_cell_m, cfg.memory_min_hits,
                   max(cfg.memory_max_hits, cfg.memory_min_hits))

    def add(self, points_xy: np.ndarray, odometer_m: float) -> set[tuple[int, int]]:
        """One frame's map-frame points (K, 2); returns the cells (keys floor(point / ``cell_m``)) they hit."""
        pts = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        frame: dict[tuple[int, int], tuple[float, float]] = {}
        for x, y in pts[np.all(np.isfinite(pts), axis=1)]:
            frame[(int(x // self.cell), int(y // self.cell))] = (float(x), float(y))
        for key, (x, y) in frame.items():
            hits = one_more_hit(self._pts[key][3], self.max_hits) if key in self._pts else 1.0
            self._pts[key] = (x, y, float(odometer_m), hits)
        old = [k for k, v in self._pts.items() if odometer_m - v[2] > self.keep]
        for k in old:
            del self._pts[k]
        return set(frame)

    def see_free(self, cells, weight: float) -> int:
        """Take ``weight`` of a hit off each remembered cell among ``cells`` (keys as :meth:`add`'s),
        which a frame saw through; a cell left with no evidence is forgotten. Returns how many cells
        stopped counting (fell below ``min_hits``)."""
        if not (weight >= 0):
            raise ValueError(f"weight must be >= 0, got {weight}")
        gone = 0
        for key in cells:
            v = self._pts.get(key)
            if v is None:
                continue
            hits = v[3] - weight
            gone += hits < self.min_hits <= v[3]
            if hits <= 0:
                del self._pts[key]
            else:
                self._pts[key] = (v[0], v[1], v[2], hits)
        return gone

    def local(self, pose: tuple[float, float, float], odometer_m: float) -> np.ndarray:
        if not self._pts:
            return np.zeros((0, 2))
        a = np.array(list(self._pts.values()))
        a = a[(odometer_m - a[:, 2] <= self.keep) & (a[:, 3] >= self.min_hits)]
        x, y, yaw = pose
        d = a[:, :2] - np.array([x, y])
        d = d[np.hypot(d[:, 0], d[:, 1]) <= self.radius]
        c, s = np.cos(yaw), np.sin(yaw)
        return np.column_stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]])


def nearest_in_corridor(points_base: np.ndarray, direction_rad: float, half_width_m: float) -> float:
    """Distance (m) along ``direction_rad`` to the nearest base_link point within ``half_width_m`` of that ray."""
    p = np.asarray(points_base, dtype=float).reshape(-1, 2)
    if p.size == 0:
        return float("inf")
    c, s = np.cos(direction_rad), np.sin(direction_rad)
    along = c * p[:, 0] + s * p[:, 1]
    lateral = np.abs(-s * p[:, 0] + c * p[:, 1])
    sel = (along > 0) & (lateral <= half_width_m)
    return float(along[sel].min()) if sel.any() else float("inf")


class SafetyLayer:
    """Caps the fused speed; never raises.

    * Command older than ``command_timeout_s`` (or no command): v = 0.
    * Obstacle data missing, malformed or older than ``obstacle_timeout_s``: v ≤ ``v_unknown_mps``.
    * Otherwise the nearest obstacle d among the camera columns within ``window_rad``
      of α, and of the current heading (α = 0: the base moves along its heading
      while it turns), gives v ≤ :func:`speed_cap` (d); a direction outside the field
      of view (no column within the window) gives v ≤ ``v_unknown_mps``.
    * Remembered obstacle points (``known_points``, base_link) in the corridor of
      half-width ``corridor_half_width_m`` along the heading or along α cap v the same way.
    """

    def __init__(self, decel_mps2: float, stop_distance_m: float, window_rad: float, v_unknown_mps: float,
                 command_timeout_s: float, obstacle_timeout_s: float, corridor_half_width_m: float):
        for name, val in (("decel_mps2", decel_mps2), ("command_timeout_s", command_timeout_s),
                          ("obstacle_timeout_s", obstacle_timeout_s)):
            if not val > 0:
                raise ValueError(f"{name} must be > 0, got {val}")
        for name, val in (("stop_distance_m", stop_distance_m), ("window_rad", window_rad), ("v_unknown_mps", v_unknown_mps)):
            if not val >= 0:
                raise ValueError(f"{name} must be >= 0, got {val}")
        self.decel = float(decel_mps2)
        self.stop = float(stop_distance_m)
        self.window = float(window_rad)
        self.v_unknown = float(v_unknown_mps)
        self.cmd_timeout = float(command_timeout_s)
        self.obs_timeout = float(obstacle_timeout_s)
        if not corridor_half_width_m >= 0:
            raise ValueError(f"corridor_half_width_m must be >= 0, got {corridor_half_width_m}")
        self.corridor = float(corridor_half_width_m)

    @classmethod
    def from_config(cls, cfg) -> "SafetyLayer":
        """From a :class:`sarbot.config.SafetyConfig`."""
        return cls(cfg.decel_mps2, cfg.stop_distance_m, cfg.window_rad, cfg.v_unknown_mps, cfg.command_timeout_s,
                   cfg.obstacle_timeout_s, cfg.corridor_half_width_m)

    def nearest_in_direction(self, obstacles: Traversability, alpha_rad: float) -> float | None:
        """Nearest obstacle distance (m) among the columns within the window of α; None outside the view."""
        a = np.asarray(obstacles.alpha_rad, dtype=float).ravel()
        d = np.asarray(obstacles.nearest_m, dtype=float).ravel()
        if a.shape != d.shape or a.size == 0:
            raise ValueError(f"alpha_rad and nearest_m must be non-empty and of one shape, got {a.shape}, {d.shape}")
        sel = np.abs(a - alpha_rad) <= self.window
        if not sel.any():
            return None
        d = d[sel]
        d = np.where(np.isnan(d), 0.0, d)  # an unreadable column is treated as blocked
        return float(d.min())

    def speed_limits(self, alpha_rad: np.ndarray, obstacles: Traversability | None, now_ns: int,
                     known_points: np.ndarray | None = None) -> np.ndarray:
        """The speed cap (m/s) of :meth:`apply` for each direction in ``alpha_rad`` (shape kept).

        Handed to the fusion as admissible speeds (as a dynamic window): the fusion then picks the
        best action the safety layer will let through, instead of one it would stop. Never raises:
        malformed obstacle data give 0 everywhere.
        """
        al = np.asarray(alpha_rad, dtype=float)
        flat = al.ravel()
        lim = np.full(flat.shape, np.inf)
        try:
            if obstacles is None or (now_ns - obstacles.stamp_ns) / NS_PER_S > self.obs_timeout:
                lim[:] = self.v_unknown
            else:
                ca = np.asarray(obstacles.alpha_rad, dtype=float).ravel()
                cd = np.asarray(obstacles.nearest_m, dtype=float).ravel()
                if ca.shape != cd.shape or ca.size == 0:
                    raise ValueError("alpha_rad and nearest_m must be non-empty and of one shape")
                cd = np.where(np.isnan(cd), 0.0, cd)
                near = np.abs(ca[None, :] - flat[:, None]) <= self.window  # (A, C)
                seen = near.any(axis=1)
                d = np.where(near, cd[None, :], np.inf).min(axis=1)
                lim = np.where(seen, self._caps(d), self.v_unknown)
                ahead = np.abs(ca) <= self.window
                if ahead.any():
                    lim = np.minimum(lim, self._caps(np.array([cd[ahead].min()]))[0])
            if known_points is not None and len(known_points):
                dk = np.array([nearest_in_corridor(known_points, a, self.corridor) for a in flat])
                d0 = nearest_in_corridor(known_points, 0.0, self.corridor)
                lim = np.minimum(lim, self._caps(np.minimum(dk, d0)))
        except (ValueError, TypeError, AttributeError):
            lim = np.zeros(flat.shape)
        return lim.reshape(al.shape)

    def _caps(self, d: np.ndarray) -> np.ndarray:
        d = np.asarray(d, dtype=float)
        return np.where(np.isinf(d), np.inf, np.sqrt(2.0 * self.decel * np.maximum(d - self.stop, 0.0)))

    def apply(self, v_mps: float, alpha_rad: float, command_stamp_ns: int | None, obstacles: Traversability | None,
              now_ns: int, known_points: np.ndarray | None = None) -> MotorCommand:
        """The capped command for ``now_ns`` (stamped ``now_ns``); ``known_points`` (K, 2) remembered
        obstacles in base_link."""
        now_ns = int(now_ns)

        def command(v: float, a: float, cap: float, reason: str) -> MotorCommand:
            return MotorCommand(v_mps=v, alpha_rad=a, cap_mps=cap, reason=reason, stamp_ns=now_ns)

        try:
            if command_stamp_ns is None or (now_ns - command_stamp_ns) / NS_PER_S > self.cmd_timeout \
                    or not np.isfinite(v_mps) or not np.isfinite(alpha_rad):
                return command(0.0, 0.0 if not np.isfinite(alpha_rad) else float(alpha_rad), 0.0, "command stale")
            v = max(float(v_mps), 0.0)
            a = float(alpha_rad)
            caps: list[tuple[float, str]] = []
            if obstacles is None or (now_ns - obstacles.stamp_ns) / NS_PER_S > self.obs_timeout:
                caps.append((self.v_unknown, "no fresh obstacle data"))
            else:
                d = self.nearest_in_direction(obstacles, a)
                if d is None:
                    caps.append((self.v_unknown, "direction outside the field of view"))
                else:
                    caps.append((speed_cap(d, self.stop, self.decel), f"obstacle at {d:.2f} m"))
                d0 = self.nearest_in_direction(obstacles, 0.0)
                if d0 is not None:
                    caps.append((speed_cap(d0, self.stop, self.decel), f"obstacle ahead at {d0:.2f} m"))
            if known_points is not None and len(known_points):
                dk = min(nearest_in_corridor(known_points, a, self.corridor),
                         nearest_in_corridor(known_points, 0.0, self.corridor))
                if np.isfinite(dk):
                    caps.append((speed_cap(dk, self.stop, self.decel), f"remembered obstacle at {dk:.2f} m"))
        except (ValueError, TypeError, AttributeError) as err:
            return command(0.0, float(alpha_rad), 0.0, f"malformed obstacle data: {err}")
        cap, why = min(caps, key=lambda c: c[0]) if caps else (float("inf"), "")
        if v > cap:
            return command(cap, a, cap, why)
        return command(v, a, cap, "")
