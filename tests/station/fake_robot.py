"""A stand-in for the robot on the station's side of the bus, for the console's tests.

:class:`FakeBus` is what the bridge sees of the bus (``subscribe``, ``publish``, ``query``); what the
station publishes is kept, ``deliver`` plays a message from the robot. :class:`FakeRobot` drives a
simple robot on it: it heads for its waypoints at ``speed_mps`` (the operator's list replaces the
mission), in teleoperation drives as the operator's joystick says, stops while the e-stop is latched,
and sends its wheel odometry, the camera, detections, obstacles, the grid,
the fused weights and, after ``victim_after_s``, one victim report. Its clock runs with the wall clock.
"""

from __future__ import annotations

import math
import threading
import time

import cv2
import numpy as np

from sarbot import msgs
from sarbot.navigation.geodesy import LocalFrame

SITE_BOUNDS = (-10.0, -10.0, 10.0, 10.0)  # west, south, east, north (m, map frame) of site_picture()


def site_picture(px_per_m: int = 20) -> np.ndarray:
    """The stand-in's site from above (BGR, north up, over :data:`SITE_BOUNDS`): grass, a grey wall where
    the robot's grid has it (x 0..3 m, y 4..5.5 m), a person lying at the victim's place (4, 3) m and a
    white cross at the origin (where the robot starts)."""
    w, s, e, n = SITE_BOUNDS
    img = np.zeros((int((n - s) * px_per_m), int((e - w) * px_per_m), 3), np.uint8)
    img[:] = (60, 130, 80)

    def px(x, y):
        return round((x - w) * px_per_m), round((n - y) * px_per_m)

    cv2.rectangle(img, px(0.0, 5.5), px(3.0, 4.0), (150, 150, 150), -1)
    cv2.ellipse(img, px(4.0, 3.0), (int(0.9 * px_per_m), int(0.3 * px_per_m)), 0, 0, 360, (60, 60, 200), -1)
    cv2.line(img, px(-0.5, 0.0), px(0.5, 0.0), (255, 255, 255), 2)
    cv2.line(img, px(0.0, -0.5), px(0.0, 0.5), (255, 255, 255), 2)
    return img


class FakeBus:
    """The bridge's view of the bus: what it publishes is kept; ``deliver`` plays the robot; a query on
``victims/reports`` is answered with ``answers``, one on a topic in ``served`` with what its function gives."""

    def __init__(self, robot: str = "r1"):
        self.robot = robot
        self.published: list[tuple[str, msgs.Message]] = []
        self.subs: dict[str, list] = {}
        self.answers: list[msgs.Message] = []
        self.served: dict[str, object] = {}  # topic -> function giving the answer
        self.listeners: list = []  # called with (topic, msg) for what the station publishes
        self._lock = threading.Lock()

    def subscribe(self, topic, callback):
        self.subs.setdefault(topic, []).append(callback)

    def publish(self, topic, msg):
        msgs.encode(msg)  # it must go on the wire
        with self._lock:
            self.published.append((topic, msg))
        for f in self.listeners:
            f(topic, msg)

    def query(self, topic, timeout_s=2.0):
        if topic in self.served:
            return list(self.served[topic]())
        return list(self.answers) if topic == "victims/reports" else []

    def deliver(self, topic, msg):
        for cb in self.subs.get(topic, []):
            cb(msg)

    def on(self, topic):
        with self._lock:
            return [m for t, m in self.published if t == topic]


class FakeRobot:
    """A robot on ``bus`` that follows waypoints in the ``frame`` (see the module). It answers the
    station's queries for its waypoint list and mission state, as the robot does; ``announce``: it puts
    its own list on the bus at start (False: a station hears of it only by asking)."""

    def __init__(self, bus: FakeBus, frame: LocalFrame, waypoints=((6.0, 0.0), (6.0, 6.0), (0.0, 6.0)),
                 speed_mps: float = 0.8, victim_after_s: float = 1.0, victim_at=(4.0, 3.0), rate_hz: float = 10.0,
                 announce: bool = True):
        self.bus, self.frame = bus, frame
        self.x, self.y, self.yaw = 0.0, 0.0, 0.0
        self.waypoints = [tuple(map(float, w)) for w in waypoints]
        self.index = 0
        self.speed = speed_mps
        self.estop = False
        self.mode = "autonomous"
        self.victim_after_s, self.victim_at = victim_after_s, victim_at
        self.period = 1.0 / rate_hz
        self._stop = threading.Event()
        self._t0 = time.monotonic()
        self.grid_cells = np.zeros((40, 40), np.uint8)
        self.grid_cells[28:31, 20:26] = 255  # a wall seen north of the start
        self.announce = announce
        self.joysticks: list[msgs.Joystick] = []  # every one the station sent
        self._stick_at = 0.0  # when the last one came (monotonic s)
        self.following: msgs.WaypointList | None = None  # the list it follows, as the robot serves it
        self.state: msgs.MissionState | None = None
        bus.listeners.append(self._from_station)
        bus.served["operator/waypoints"] = lambda: [self.following] if self.following else []
        bus.served["mission/state"] = lambda: [self.state] if self.state else []
        self._thread = threading.Thread(target=self._run, name="fake-robot", daemon=True)

    def start(self) -> "FakeRobot":
        self._send_waypoints()
        self._thread.start()
        return self

    def _send_waypoints(self) -> None:
        pts = []
        for e, n in self.waypoints:
            lat, lon, _ = self.frame.to_geodetic(e, n)
            pts.append(msgs.GeoPoint(lat_deg=float(lat), lon_deg=float(lon)))
        self.following = msgs.WaypointList(waypoints=tuple(pts), stamp_ns=self.now_ns())
        if self.announce:
            self.bus.deliver("operator/waypoints", self.following)

    def _from_station(self, topic: str, msg: msgs.Message) -> None:
        if topic == "operator/control":
            self.estop, self.mode = msg.estop, msg.mode
        elif topic == "operator/joystick":
            self.joysticks.append(msg)
            self._stick_at = time.monotonic()
        elif topic == "operator/waypoints":
            self.waypoints = [tuple(float(v) for v in self.frame.to_enu(p.lat_deg, p.lon_deg)[:2]) for p in msg.waypoints]
            self.index = 0
            self.following = msg

    def now_ns(self) -> int:
        return int((time.monotonic() - self._t0) * 1e9) + 1

    def _frame(self, now: int) -> tuple[msgs.StereoFrame, msgs.Detections, msgs.Traversability]:
        w, h = 320, 240
        img = np.zeros((h, w, 3), np.uint8)
        img[: h // 2] = (200, 170, 120)  # sky (BGR)
        img[h // 2:] = (60, 120, 80)  # grass
        cv2.ellipse(img, (150, 170), (40, 12), 0, 0, 360, (60, 60, 200), -1)  # someone lying
        cv2.circle(img, (195, 168), 10, (150, 180, 220), -1)
        cv2.rectangle(img, (250, 110), (300, 200), (90, 90, 90), -1)  # a rock
        cam = msgs.CameraInfo(width=w, height=h, fx=250.0, fy=250.0, cx=159.5, cy=119.5, baseline_m=0.12)
        frame = msgs.StereoFrame(stamp_ns=now, left=img, right=img, camera=cam)
        dets = msgs.Detections(stamp_ns=now, detections=(msgs.Detection("head-left", 105, 150, 105, 35, 3.2),
                                                         msgs.Detection("upper-body", 20, 130, 40, 50, 0.6)))
        ob = np.zeros((h, w), np.uint8)
        ob[110:200, 250:300] = 255
        ob[: h // 3] = 128
        trav = msgs.Traversability(stamp_ns=now, alpha_rad=np.linspace(0.5, -0.5, 8), f=np.ones(8), nearest_m=np.full(8, 5.0),
                                   obstacle_image=ob)
        return frame, dets, trav

    def _run(self) -> None:
        k = 0
        sent_victim = False
        last = self.now_ns()
        while not self._stop.wait(self.period):
            now = self.now_ns()
            dt, last = (now - last) / 1e9, now  # it moves by the time that passed (a busy machine runs late)
            d = self.bus.deliver
            d("clock", msgs.Clock(stamp_ns=now))
            v = 0.0
            if self.mode == "teleoperation":
                if self.joysticks and not self.estop and time.monotonic() - self._stick_at < 0.5:  # a stale stick stops it
                    j = self.joysticks[-1]
                    v = j.v_mps
                    self.yaw += max(-1.0, min(1.0, j.alpha_rad)) * dt
                    self.x += v * dt * math.cos(self.yaw)
                    self.y += v * dt * math.sin(self.yaw)
            elif self.index < len(self.waypoints) and not self.estop:
                tx, ty = self.waypoints[self.index]
                dx, dy = tx - self.x, ty - self.y
                dist = math.hypot(dx, dy)
                if dist < 0.3:
                    self.index += 1
                else:
                    v = self.speed
                    self.yaw = math.atan2(dy, dx)
                    step = min(dist, v * dt)
                    self.x += step * dx / dist
                    self.y += step * dy / dist
            d("localization/pose", msgs.Pose(stamp_ns=now, x_m=self.x, y_m=self.y, yaw_rad=self.yaw))
            d("sensors/odometry", msgs.Odometry(stamp_ns=now, x_m=self.x, y_m=self.y, yaw_rad=self.yaw))
            done = self.index >= len(self.waypoints)
            status = "all waypoints reached" if done else f"to waypoint {self.index + 1}/{len(self.waypoints)}"
            self.state = msgs.MissionState(mode=self.mode, waypoint_index=min(self.index, len(self.waypoints)),
                                           waypoints_total=len(self.waypoints), done=done, estop=self.estop,
                                           status=status, stamp_ns=now)
            d("mission/state", self.state)
            d("control/motors", msgs.MotorCommand(stamp_ns=now, v_mps=v, alpha_rad=0.0, reason="e-stop" if self.estop else ""))
            t = now / 1e9
            wg = 0.5 + 0.3 * math.sin(t / 3)
            d("control/fused", msgs.FusedCommand(stamp_ns=now, v_mps=v, alpha_rad=0.0, strategy="combined", lam=0.5,
                                                 weights={"obey_joystick": 0.0, "avoid_obstacles": 1 - wg, "go_to_goal": wg},
                                                 shares={}))
            if not done:
                tx, ty = self.waypoints[self.index]
                d("navigation/path", msgs.Path(stamp_ns=now, points_m=np.array([[self.x, self.y], [tx, ty]])))
            if k % 2 == 0:
                frame, dets, trav = self._frame(now)
                d("camera/stereo", frame)
                d("perception/traversability", trav)
                d("victims/detections", dets)
            if k % 10 == 0:
                d("navigation/grid", msgs.OccupancyGrid(stamp_ns=now, cells=self.grid_cells, resolution_m=0.5,
                                                        origin_m=(-10.0, -10.0)))
            if not sent_victim and t >= self.victim_after_s:
                sent_victim = True
                e, n = self.victim_at
                lat, lon, _ = self.frame.to_geodetic(e, n)
                ok, jpg = cv2.imencode(".jpg", self._frame(now)[0].left[140:200, 100:215])
                d("victims/reports", msgs.VictimReport(stamp_ns=now, victim_id=1, kind="head-left", east_m=e, north_m=n,
                                                       lat_deg=float(lat), lon_deg=float(lon), confidence=0.87,
                                                       first_seen_ns=now, last_seen_ns=now, sightings=3,
                                                       position_sigma_m=0.6, snapshot=jpg.tobytes()))
            k += 1

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5)
