"""Dead reckoning for the obstacle map: where the wheels alone put the robot, and how far the pose has moved from it.

The pose (map frame) carries the GPS's error, which wanders by decimetres between camera frames
a second apart. Obstacles placed with it smear: the two ends of a 2 m doorway, seen in frames
whose poses differ by 0.3 m, land a cell or two into the doorway from both sides, and the map
holds it shut (passages 46, 50). Placed by dead reckoning instead (odometry increments turned into
the map's axes by the pose's heading, which the compass keeps right), a doorway's frames agree to
centimetres; the map as a whole is then shifted, in whole cells, by the dead-reckoned position's
offset from the pose, so that it still lies where the GPS says the robot is (the map → odom
correction of REP 105, its translation only).
"""

from __future__ import annotations

import bisect
import math
from collections import deque

from sarbot import msgs


class DeadReckoning:
    """``cell_m`` the map's cell; the offset moves (to the nearest whole cell) once the pose has moved
    ``hysteresis`` of a cell from it, so that a pose jittering on a cell's edge does not shift the map
    to and fro; an odometry increment over ``max_step_m`` is a reset of the odom frame (not taken);
    with no odometry for ``odometry_timeout_s`` (none at all, or it stopped) the position follows the
    pose. Positions are (x, y) in the map's axes, m."""

    def __init__(self, cell_m: float, hysteresis: float = 0.75, max_step_m: float = 1.0,
                 odometry_timeout_s: float = 0.5, keep: int = 512):
        if not (cell_m > 0 and 0.5 <= hysteresis < 1.5 and max_step_m > 0 and odometry_timeout_s > 0):
            raise ValueError(f"need cell_m > 0, 0.5 <= hysteresis < 1.5, max_step_m > 0 and odometry_timeout_s > 0, got "
                             f"{cell_m}, {hysteresis}, {max_step_m}, {odometry_timeout_s}")
        self.cell_m, self.hysteresis, self.max_step_m = float(cell_m), float(hysteresis), float(max_step_m)
        self.timeout_ns = int(round(odometry_timeout_s * msgs.NS_PER_S))
        self.offset = (0, 0)  # cells (east, north): a map cell = a dead-reckoned cell + offset
        self.resets = 0  # odometry increments not taken (the odom frame jumped)
        self._stamps: deque[int] = deque(maxlen=keep)
        self._track: deque[tuple[float, float]] = deque(maxlen=keep)
        self._pose: msgs.Pose | None = None
        self._odom: msgs.Odometry | None = None

    @property
    def position(self) -> tuple[float, float] | None:
        """The latest dead-reckoned position (m; None before the first pose)."""
        return self._track[-1] if self._track else None

    def _record(self, stamp_ns: int, x: float, y: float) -> None:
        if self._stamps and stamp_ns < self._stamps[-1]:
            stamp_ns = self._stamps[-1]  # kept in order, for at()
        self._stamps.append(int(stamp_ns))
        self._track.append((x, y))

    def update(self, odometry: list[msgs.Odometry], poses: list[msgs.Pose]) -> tuple[int, int]:
        """Take the new messages (in any order; each kind's stamps rising); returns the shift of the
        offset this made, in cells (east, north): (0, 0) mostly."""
        events = sorted([(o.stamp_ns, 0, k, o) for k, o in enumerate(odometry)]
                        + [(p.stamp_ns, 1, k, p) for k, p in enumerate(poses)], key=lambda e: e[:3])
        for stamp, kind, _, m in events:
            if kind == 1:
                last = self._pose
                self._pose = m
                if self.position is None:
                    self._record(stamp, m.x_m, m.y_m)
                elif self._odom is None or stamp - self._odom.stamp_ns > self.timeout_ns:
                    x, y = self.position  # no wheels: follow the pose (the offset stays as it is)
                    self._record(stamp, x + m.x_m - last.x_m, y + m.y_m - last.y_m)
                continue
            prev, self._odom = self._odom, m
            if prev is None or self._pose is None or self.position is None:
                continue
            dx, dy = m.x_m - prev.x_m, m.y_m - prev.y_m
            if math.hypot(dx, dy) > self.max_step_m:
                self.resets += 1
                continue
            # odom's axes into the map's: the pose's heading less the odometry's (the compass keeps it)
            rot = self._pose.yaw_rad - m.yaw_rad
            c, s = math.cos(rot), math.sin(rot)
            x, y = self.position
            self._record(stamp, x + c * dx - s * dy, y + s * dx + c * dy)
        if self._pose is None or self.position is None:
            return (0, 0)
        ax, ay = self.at(self._pose.stamp_ns)
        want = [(self._pose.x_m - ax) / self.cell_m, (self._pose.y_m - ay) / self.cell_m]
        new = tuple(round(w) if abs(w - o) >= self.hysteresis else o for w, o in zip(want, self.offset))
        shift = (new[0] - self.offset[0], new[1] - self.offset[1])
        self.offset = (int(new[0]), int(new[1]))
        return shift

    def at(self, stamp_ns: int) -> tuple[float, float]:
        """The dead-reckoned position at the record nearest ``stamp_ns`` (m); the pose-less start is an error."""
        if not self._stamps:
            raise ValueError("no dead-reckoned position yet (no pose has come)")
        i = bisect.bisect_left(self._stamps, stamp_ns)
        if i == len(self._stamps) or (i > 0 and stamp_ns - self._stamps[i - 1] <= self._stamps[i] - stamp_ns):
            i -= 1
        return self._track[i]
