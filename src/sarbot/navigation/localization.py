"""The robot's pose in the map frame from wheel odometry, GPS fixes and the compass (an EKF).

State: the base_link pose in the map frame (ENU at the datum, REP 105): east,
north (m) and yaw (rad, from east counter-clockwise). Odometry poses (odom frame,
continuous but drifting) predict; GPS fixes of the antenna (``antenna_m``, in
base_link, x forward / y left) and compass headings correct. The filter trusts
odometry over short distances and GPS over long ones, so a victim seen from
successive frames lands in one place despite the fixes' scatter; the map → odom
transform (:attr:`PoseFilter.map_to_odom`) is what REP 105 publishes.

Bad sensor data never raises in the loop: a non-finite value or a fix that the
χ² gate finds implausible is rejected and counted in :attr:`PoseFilter.rejected`;
after ``max_rejections`` GPS rejections in a row, spanning at least ``restart_after_s``
of the fixes' stamps when they are given, the filter restarts from the fixes (it had
lost itself, e.g. after the robot was carried); a shorter run of rejected fixes (a
GPS jump) is ridden out on odometry and the compass.

The filter's algorithm works on plain (x, y, yaw) tuples; at its edges it takes an
:class:`sarbot.msgs.Odometry` (:meth:`PoseFilter.predict_odometry`) and gives a
:class:`sarbot.msgs.Pose` with its covariance (:meth:`PoseFilter.to_msg`).
"""

from __future__ import annotations

import math
from collections import Counter, deque

import numpy as np

from sarbot.geometry import compose, invert, pose_delta, wrap_angle
from sarbot.msgs import Odometry, Pose

Pose2D = tuple[float, float, float]  # (east or x m, north or y m, yaw rad)


class GpsOdometryCheck:
    """Whether the GPS's displacement agrees with the wheels' over the last ``window_s`` (s).

    A slow GPS drift stays inside the filter's gate fix by fix, so the pose follows it; against
    odometry it shows. Fed the dead-reckoned track (:meth:`move`: map-frame increments of base_link,
    m) and each fix of base_link (:meth:`fix`: map frame, m, its stamp in ns): a fix's verdict
    compares the mean of the last ``k`` fixes with the mean of ``k`` fixes ``window_s`` earlier, each
    against the track at the same fixes. The gap between the two displacements (m) is allowed up to
    ``threshold_m`` + ``per_m`` × the distance driven between (the GPS bias wandering, odometry's
    relative error). Which of the two sensors is wrong it cannot tell: its user decides.
    """

    def __init__(self, window_s: float, threshold_m: float, per_m: float, k: int = 5):
        if not (window_s > 0 and threshold_m > 0 and per_m >= 0 and k >= 1):
            raise ValueError(f"GpsOdometryCheck needs window_s > 0, threshold_m > 0, per_m >= 0, k >= 1; "
                             f"got {window_s}, {threshold_m}, {per_m}, {k}")
        self.window_ns, self.threshold_m, self.per_m, self.k = int(window_s * 1e9), threshold_m, per_m, k
        self._track = (0.0, 0.0)
        self._dist = 0.0
        self._fixes: deque = deque()  # (stamp ns, fix e, fix n, track e, track n, distance driven)

    def reset(self) -> None:
        """Forget the history (the track starts again)."""
        self._fixes.clear()

    def move(self, de: float, dn: float) -> None:
        """The robot moved by (``de``, ``dn``) m in the map frame, by odometry."""
        if math.isfinite(de) and math.isfinite(dn):
            self._track = (self._track[0] + de, self._track[1] + dn)
            self._dist += math.hypot(de, dn)

    def fix(self, stamp_ns: int, east: float, north: float) -> tuple[float, float] | None:
        """Take a fix of base_link (m, map frame); return (gap m, allowed m) over the window, or None
        while the history is shorter than it (or has a hole at its start)."""
        if not (math.isfinite(east) and math.isfinite(north)):
            return None
        fx = self._fixes
        if fx and stamp_ns <= fx[-1][0]:
            return None
        fx.append((int(stamp_ns), float(east), float(north), *self._track, self._dist))
        k, start = self.k, stamp_ns - self.window_ns
        while len(fx) > k and fx[k][0] <= start:  # keep k fixes at or before the window's start
            fx.popleft()
        if len(fx) < 2 * k or fx[k - 1][0] > start or start - fx[0][0] > self.window_ns // 4:
            return None
        kept = list(fx)
        old, new = kept[:k], kept[-k:]
        mean = [sum(f[i] for f in new) / k - sum(f[i] for f in old) / k for i in (1, 2, 3, 4, 5)]
        gap = math.hypot(mean[0] - mean[2], mean[1] - mean[3])
        return gap, self.threshold_m + self.per_m * mean[4]


def antenna_offset(antenna_m: tuple[float, float], yaw: float) -> tuple[float, float]:
    """(east, north) in metres from base_link to a GPS antenna ``antenna_m`` (forward, left) at ``yaw``."""
    e, n, _ = compose((0.0, 0.0, yaw), (antenna_m[0], antenna_m[1], 0.0))
    return e, n


class PoseFilter:
    """EKF on (east, north, yaw); ``cfg`` a :class:`sarbot.config.LocalizationConfig`."""

    def __init__(self, cfg):
        self.cfg = cfg
        self.x: np.ndarray | None = None  # [east m, north m, yaw rad], map frame
        self.P = np.zeros((3, 3))
        self._odom: Pose2D | None = None
        self._odom_at_x: Pose2D | None = None
        self._misses = 0
        self._first_miss_ns: int | None = None  # stamp of the first of the rejected fixes in a row
        self.rejected: Counter = Counter()

    @property
    def ready(self) -> bool:
        """True once a GPS fix and a heading have placed the robot."""
        return self.x is not None

    @property
    def pose(self) -> Pose2D:
        """The base_link pose in the map frame (east m, north m, yaw rad)."""
        if self.x is None:
            raise RuntimeError("the pose filter has had no GPS fix and heading yet")
        return float(self.x[0]), float(self.x[1]), float(self.x[2])

    @property
    def map_to_odom(self) -> Pose2D:
        """The odom frame's origin in the map frame (REP 105's map → odom), once odometry is in."""
        if self.x is None or self._odom_at_x is None:
            raise RuntimeError("the map → odom transform needs a placed filter and an odometry pose")
        return compose(self.pose, invert(self._odom_at_x))

    def to_msg(self, stamp_ns: int) -> Pose | None:
        """The pose as a :class:`sarbot.msgs.Pose` (map frame, covariance over x, y, yaw); None while
        the robot is not placed."""
        if self.x is None:
            return None
        x, y, yaw = self.pose
        return Pose(x_m=x, y_m=y, yaw_rad=yaw, covariance=tuple(float(c) for c in self.P.ravel()), stamp_ns=int(stamp_ns))

    def predict_odometry(self, msg: Odometry) -> None:
        """:meth:`predict` with a wheel-odometry message (odom frame)."""
        self.predict((msg.x_m, msg.y_m, msg.yaw_rad))

    def reset(self) -> None:
        """Forget the pose (the next fix and heading place the robot afresh)."""
        self.x, self._odom, self._odom_at_x, self._misses, self._first_miss_ns = None, None, None, 0, None

    # ------------------------------------------------------------------ odometry
    def predict(self, odom: Pose2D) -> None:
        """Move by the increment since the last odometry pose (odom frame, m and rad)."""
        if len(odom) != 3 or not all(math.isfinite(v) for v in odom):
            self.rejected["odometry not finite"] += 1
            return
        odom = tuple(float(v) for v in odom)
        prev, self._odom = self._odom, odom
        if self.x is None:
            return
        self._odom_at_x = odom
        if prev is None:
            return
        f, l, dyaw = pose_delta(prev, odom)
        cfg = self.cfg
        c, s = math.cos(self.x[2]), math.sin(self.x[2])
        F = np.array([[1.0, 0.0, -s * f - c * l], [0.0, 1.0, c * f - s * l], [0.0, 0.0, 1.0]])
        G = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        dist = math.hypot(f, l)
        q = np.array([(cfg.odom_trans_sigma * f) ** 2 + cfg.slip_sigma_m ** 2,
                      (cfg.odom_trans_sigma * l) ** 2 + cfg.slip_sigma_m ** 2,
                      (cfg.odom_yaw_sigma_per_m * dist + cfg.odom_yaw_sigma_per_rad * abs(dyaw)) ** 2])
        self.x = np.array(compose(self.pose, (f, l, dyaw)))
        self.P = F @ self.P @ F.T + G @ np.diag(q) @ G.T

    # ------------------------------------------------------------------ corrections
    def _antenna(self, yaw: float) -> tuple[float, float]:
        return antenna_offset(self.cfg.gps_antenna_m, yaw)

    def _correct(self, innovation: np.ndarray, H: np.ndarray, R: np.ndarray, gate: float | None) -> bool:
        S = H @ self.P @ H.T + R
        if gate is not None and float(innovation @ np.linalg.solve(S, innovation)) > gate:
            return False
        K = self.P @ H.T @ np.linalg.inv(S)
        self.x = self.x + K @ innovation
        self.x[2] = wrap_angle(self.x[2])
        I_KH = np.eye(3) - K @ H
        self.P = I_KH @ self.P @ I_KH.T + K @ R @ K.T  # Joseph form: stays symmetric, positive
        return True

    @property
    def misses(self) -> int:
        """GPS fixes rejected in a row (beyond the gate) since the last one taken."""
        return self._misses

    def _gps_innovation(self, east: float, north: float) -> tuple[np.ndarray, np.ndarray]:
        ax, ay = self.cfg.gps_antenna_m
        yaw = self.x[2]
        c, s = math.cos(yaw), math.sin(yaw)
        ae, an = self._antenna(yaw)
        innovation = np.array([east - (self.x[0] + ae), north - (self.x[1] + an)])
        return innovation, np.array([[1.0, 0.0, -s * ax - c * ay], [0.0, 1.0, c * ax - s * ay]])

    def gps_within_gate(self, east: float, north: float) -> bool:
        """Whether a fix of the antenna (map frame, m) would pass the χ² gate now (nothing changed);
        False before the robot is placed or for a value not finite."""
        if self.x is None or not (math.isfinite(east) and math.isfinite(north)):
            return False
        innovation, H = self._gps_innovation(east, north)
        S = H @ self.P @ H.T + np.eye(2) * self.cfg.gps_sigma_m ** 2
        return float(innovation @ np.linalg.solve(S, innovation)) <= self.cfg.gate_chi2

    def update_gps(self, east: float, north: float, heading: float | None = None, stamp_ns: int | None = None) -> bool:
        """Correct with a GPS fix of the antenna (map frame, m); the first fix needs ``heading`` (rad)
        to place the robot. ``stamp_ns`` (the fix's time, ns) times the run of rejected fixes for the
        restart (``restart_after_s``); without it the count alone decides. Returns False when the fix
        was rejected (not finite, or beyond the gate)."""
        if not (math.isfinite(east) and math.isfinite(north)):
            self.rejected["GPS fix not finite"] += 1
            return False
        cfg = self.cfg
        if self.x is None:
            if heading is None or not math.isfinite(heading):
                return False
            ae, an = self._antenna(heading)
            self.x = np.array([east - ae, north - an, wrap_angle(heading)])
            self.P = np.diag([cfg.gps_sigma_m ** 2, cfg.gps_sigma_m ** 2, cfg.heading_sigma_rad ** 2])
            self._odom_at_x, self._misses, self._first_miss_ns = self._odom, 0, None
            return True
        innovation, H = self._gps_innovation(east, north)
        if self._correct(innovation, H, np.eye(2) * cfg.gps_sigma_m ** 2, cfg.gate_chi2):
            self._misses, self._first_miss_ns = 0, None
            return True
        self.rejected["GPS fix beyond the gate"] += 1
        self._misses += 1
        if self._first_miss_ns is None and stamp_ns is not None:
            self._first_miss_ns = int(stamp_ns)
        long_enough = (stamp_ns is None or self._first_miss_ns is None
                       or (int(stamp_ns) - self._first_miss_ns) / 1e9 >= cfg.restart_after_s)
        if self._misses >= cfg.max_rejections and long_enough:  # lost: start again from the fixes
            self.rejected["restarts"] += 1
            odom = self._odom
            self.reset()
            self._odom = odom
            return self.update_gps(east, north, heading, stamp_ns)
        return False

    def update_heading(self, yaw: float) -> bool:
        """Correct with a compass heading (rad, from east counter-clockwise)."""
        if not math.isfinite(yaw):
            self.rejected["heading not finite"] += 1
            return False
        if self.x is None:
            return False
        innovation = np.array([wrap_angle(yaw - self.x[2])])
        H = np.array([[0.0, 0.0, 1.0]])
        if self._correct(innovation, H, np.eye(1) * self.cfg.heading_sigma_rad ** 2, self.cfg.gate_chi2):
            return True
        self.rejected["heading beyond the gate"] += 1
        return False

    def step(self, odom: Pose2D | None, gps_en: tuple[float, float] | None, heading: float | None) -> Pose2D | None:
        """One cycle: predict with ``odom`` (if any), then correct with the fix and the heading (if any);
        returns the pose, or None while the robot is not placed yet."""
        placed = self.ready
        if odom is not None:
            self.predict(odom)
        if gps_en is not None:
            self.update_gps(gps_en[0], gps_en[1], heading)
        if heading is not None and placed:  # a heading that just placed the robot is not used twice
            self.update_heading(heading)
        return self.pose if self.x is not None else None
