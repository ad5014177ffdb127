"""The localization node: wheel odometry, GPS (NMEA) and compass fused by the pose filter.

Subscribes ``sensors/odometry`` (odom frame), ``sensors/nmea`` (the receiver's sentences,
parsed with :func:`sarbot.navigation.nmea.parse_nmea`) and ``sensors/compass``; publishes
``localization/pose`` (:class:`~sarbot.msgs.Pose`, map frame = ENU at the navigation datum, with
the filter's covariance) once a GGA fix and a heading have placed the robot.

Each step takes the messages new since the last one in stamp order (odometry predicts; a
heading, then a GGA fix, correct; at equal stamps in that order, so the heading that places the
robot with the first fix is not used twice). RMC sentences carry the same position as GGA and
are parsed (so a bad one is counted) but not fused twice. A sentence that does not parse, a fix
without position and a value the filter rejects are counted (:meth:`LocalizationNode.status`),
never raised.

A message stamped more than ``mission.stamp_tolerance_s`` ahead of the node's clock or behind it
(a sensor's clock stepped, a message held up) is dropped and counted ("stamps from the future",
"stamps too old"). ``status()["degraded"]`` says what the robot's pose rests on when the GPS is not
taken: "GPS silent", "GPS without fix", "GPS fixes rejected" or "GPS drifting from odometry" (its
displacement over ``navigation.localization.drift_window_s`` against the wheels',
:class:`~sarbot.navigation.localization.GpsOdometryCheck`; the fixes are taken again once they agree
for ``drift_trust_after_s``) for how long (the pose goes on from
odometry and the compass: dead reckoning), and sensor stamps dropped in the last
``mission.sensor_timeout_s``; empty when all is well.
"""

from __future__ import annotations

import math
from collections import Counter

from sarbot import msgs
from sarbot.config import MissionConfig, NavigationConfig
from sarbot.navigation.geodesy import LocalFrame
from sarbot.geometry import pose_delta
from sarbot.navigation.localization import GpsOdometryCheck, PoseFilter, antenna_offset
from sarbot.navigation.nmea import parse_nmea
from sarbot.nodes.base import Inbox, Node, Outbox

_ORDER = {"sensors/odometry": 0, "sensors/compass": 1, "sensors/nmea": 2}


class LocalizationNode(Node):
    """``nav`` a :class:`sarbot.config.NavigationConfig` (the datum and ``localization``); runs at
    ``rate_hz``; ``mission`` gives ``stamp_tolerance_s`` and ``sensor_timeout_s`` (see the module)."""

    name = "localization"
    subscribes = ("sensors/odometry", "sensors/nmea", "sensors/compass")
    publishes = ("localization/pose",)

    def __init__(self, nav: NavigationConfig | None = None, rate_hz: float = 25.0, mission: MissionConfig | None = None):
        nav = nav or NavigationConfig()
        m = mission or MissionConfig()
        if not rate_hz > 0:
            raise ValueError(f"rate_hz must be > 0, got {rate_hz}")
        self.period_s = 1.0 / rate_hz
        self.frame = LocalFrame.from_config(nav)
        self.filter = PoseFilter(nav.localization)
        lc = nav.localization
        self.check = (GpsOdometryCheck(lc.drift_window_s, lc.drift_threshold_m, lc.drift_per_m)
                      if lc.drift_window_s > 0 else None)
        self.trust_after_ns = int(round(lc.drift_trust_after_s * msgs.NS_PER_S))
        self._odom: tuple[float, float, float] | None = None  # the last odometry pose (odom frame)
        self._drift_ns: int | None = None  # node clock of the last fix that disagreed with odometry
        self._drift_gap_m = 0.0
        self.heading: float | None = None
        self.counts: Counter[str] = Counter()
        self.tolerance_ns = int(round(m.stamp_tolerance_s * msgs.NS_PER_S))
        self.timeout_ns = int(round(m.sensor_timeout_s * msgs.NS_PER_S))
        self.degraded = ""
        self._now_ns = 0
        self._fix_ns: int | None = None  # node clock of the last fix taken, of the last sentence, of the last drop
        self._sentence_ns: int | None = None
        self._dropped_ns: int | None = None
        self._dropped_by_s = 0.0  # how far off the clock the last dropped stamp was (s, + ahead)
        self._gps_why = ""  # why the last GGA was not taken

    def _gga(self, msg: msgs.NmeaSentence) -> None:
        self._sentence_ns = self._now_ns
        try:
            fix = parse_nmea(msg.text, msg.stamp_ns)
        except ValueError:
            self.counts["bad sentences"] += 1
            return
        if fix.sentence != "GGA":
            self.counts["RMC"] += 1
            return
        if not fix.valid:
            self.counts["GGA without fix"] += 1
            self._gps_why = "GPS without fix"
            return
        try:
            e, n, _ = self.frame.to_enu(fix.lat_deg, fix.lon_deg)
        except ValueError:
            self.counts["fix outside the map"] += 1
            self._gps_why = "GPS fix outside the map"
            return
        self.counts["GGA"] += 1
        if self._drifting(msg.stamp_ns, float(e), float(n)):
            self.counts["GGA drifting from odometry"] += 1
            return
        if self.filter.update_gps(float(e), float(n), self.heading, msg.stamp_ns):
            self._fix_ns, self._gps_why = self._now_ns, ""
        elif self.filter.ready:
            self._gps_why = f"GPS fixes rejected ({self.filter.misses} in a row beyond the gate)"

    def _move(self, m: msgs.Odometry) -> None:
        """Carry the odometry increment into the drift check's track, turned by the filter's yaw."""
        odom, self._odom = self._odom, (m.x_m, m.y_m, m.yaw_rad)
        if self.check is None or odom is None or not self.filter.ready:
            return
        f, l, _ = pose_delta(odom, self._odom)
        yaw = self.filter.pose[2]
        c, s = math.cos(yaw), math.sin(yaw)
        self.check.move(c * f - s * l, s * f + c * l)

    def _drifting(self, stamp_ns: int, e: float, n: float) -> bool:
        """Whether the fix (antenna, map frame) is left out because the GPS disagrees with odometry.
        A fix beyond the filter's gate is a jump, the gate's to reject: it empties the check's window
        (whose ends it would otherwise make disagree until the window has passed it)."""
        if self.check is None or not self.filter.ready:
            return False
        if not self.filter.gps_within_gate(e, n) and not self._drift_recent():
            self.check.reset()
            return False
        ae, an = antenna_offset(self.filter.cfg.gps_antenna_m, self.filter.pose[2])
        verdict = self.check.fix(stamp_ns, e - ae, n - an)
        if verdict is not None and verdict[0] > verdict[1]:
            self._drift_ns, self._drift_gap_m = self._now_ns, verdict[0]
        if not self._drift_recent():
            return False
        window_s = self.check.window_ns / msgs.NS_PER_S
        self._gps_why = f"GPS drifting from odometry ({self._drift_gap_m:.1f} m over {window_s:.0f} s)"
        return True

    def _drift_recent(self) -> bool:
        return self._drift_ns is not None and self._now_ns - self._drift_ns < self.trust_after_ns

    def _fresh(self, topic: str, m: msgs.Message, now: int) -> bool:
        """Whether ``m`` is stamped within the tolerance of the node's clock; if not it is counted."""
        off = m.stamp_ns - now
        if abs(off) <= self.tolerance_ns:
            return True
        self.counts["stamps from the future" if off > 0 else "stamps too old"] += 1
        self._dropped_ns, self._dropped_by_s = now, off / msgs.NS_PER_S
        return False

    def _degraded(self, now: int) -> str:
        why = []
        if self.filter.ready and (self._fix_ns is None or now - self._fix_ns > self.timeout_ns):
            since = (now - (self._fix_ns or 0)) / msgs.NS_PER_S
            silent = self._sentence_ns is None or now - self._sentence_ns > self.timeout_ns
            what = "GPS silent" if silent else (self._gps_why or "GPS not taken")
            why.append(f"{what} for {since:.1f} s: dead reckoning")
        if self._dropped_ns is not None and now - self._dropped_ns <= self.timeout_ns:
            why.append(f"sensor stamps {self._dropped_by_s:+.1f} s off the clock: dropped")
        return "; ".join(why)

    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        now = self._now_ns = int(now_ns)
        events = [(m.stamp_ns, _ORDER[t], k, t, m) for t in self.subscribes for k, m in enumerate(inbox.new(t))
                  if self._fresh(t, m, now)]
        for _, _, _, topic, m in sorted(events, key=lambda e: e[:3]):
            if topic == "sensors/odometry":
                self._move(m)
                self.filter.predict_odometry(m)
            elif topic == "sensors/compass":
                self.heading = m.yaw_rad
                self.filter.update_heading(m.yaw_rad)
            else:
                self._gga(m)
        if self.filter.ready and self._fix_ns is None:
            self._fix_ns = now  # placed by this step's first fix
        self.degraded = self._degraded(now)
        pose = self.filter.to_msg(now_ns)
        return [] if pose is None else [("localization/pose", pose)]

    def status(self) -> dict:
        return {"placed": self.filter.ready, "sentences": dict(self.counts), "rejected": dict(self.filter.rejected),
                "degraded": self.degraded}
