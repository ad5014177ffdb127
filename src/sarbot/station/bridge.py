"""The station's side of the bus: what the robot says, kept for the page; the operator's commands out.

The bridge subscribes to the robot's topics and keeps the latest of each; every victim report goes
into the :class:`~sarbot.station.store.VictimStore`. At start, and every ``resync_s`` after, it asks
the robot for every report so far, the waypoint list it follows and its mission state (``bus.query``),
so a station that starts late, restarts, or lost the link for a while still ends up with every
report, none twice, and shows the waypoints the robot has even when another station (or the mission
itself) sent them. The robot's answer replaces the station's list, except for ``resync_s`` and at
least 3 s after the station sent one of its own, while the robot's answer is older than it (it may
not have arrived yet).

The operator's commands (:mod:`sarbot.station.commands`, already checked) go on the bus as the
robot's typed messages: ``operator/joystick`` (:class:`~sarbot.msgs.Joystick`),
``operator/waypoints`` (:class:`~sarbot.msgs.WaypointList`) and ``operator/control``
(:class:`~sarbot.msgs.OperatorControl`: mode, e-stop, fusion strategy and λ, always all of them, as
the station holds them). They are stamped with the robot's clock (the latest ``clock`` heard), so
the robot's timeouts judge them in its own time. Once the operator has switched anything, the
control goes out again every ``control_period_s``: a robot that restarts, or missed a message, gets
the e-stop back. The switches, the waypoints sent and the mission's last state are kept in the
store, so a restarted station carries on with them.
"""

from __future__ import annotations

import collections
import json
import logging
import math
import threading
import time

from sarbot import msgs
from sarbot.bus import Bus
from sarbot.navigation.geodesy import LocalFrame
from sarbot.station import commands as cmds
from sarbot.station.store import VictimStore

log = logging.getLogger("sarbot.station")

WATCHED = ("camera/stereo", "localization/pose", "mission/state", "victims/detections", "navigation/path",
           "operator/waypoints", "control/fused", "control/motors", "navigation/grid", "perception/traversability",
           "sensors/odometry")
ODOMETRY_WINDOW_NS = 500_000_000  # the base's speed: over this much of the robot's time of wheel odometry
_RECENT = ("camera/stereo", "victims/detections", "perception/traversability")  # kept by stamp, to match up
BEHAVIOURS = ("obey_joystick", "avoid_obstacles", "go_to_goal")


def base_speed(odometry: list[tuple[int, float, float, float]]) -> tuple[float, float] | None:
    """What the base does, from wheel odometry samples (stamp ns, x m, y m, yaw rad; odom frame) over
    the last :data:`ODOMETRY_WINDOW_NS`: its speed along its heading (m/s, negative = backwards) and its
    turn rate (rad/s, positive = left); None with fewer than two samples."""
    if len(odometry) < 2 or odometry[-1][0] <= odometry[0][0]:
        return None
    (t0, x0, y0, a0), (t1, x1, y1, a1) = odometry[0], odometry[-1]
    dt = (t1 - t0) / msgs.NS_PER_S
    turn = math.atan2(math.sin(a1 - a0), math.cos(a1 - a0))
    mid = a0 + turn / 2
    return ((x1 - x0) * math.cos(mid) + (y1 - y0) * math.sin(mid)) / dt, turn / dt


class StationBridge:
    """Keeps the robot's latest messages (``latest``), the robot's track (map frame, m) and its victim
    reports (``store``); ``resync_s``: how often to ask the robot for every report again. ``frame``:
    the site's datum (lat/lon ↔ map frame; default the navigation section's default); ``limits``:
    what commands the console accepts (:class:`~sarbot.station.commands.Limits`)."""

    def __init__(self, bus: Bus, store: VictimStore, resync_s: float = 2.0, track_points: int = 5000,
                 frame: LocalFrame | None = None, limits: cmds.Limits | None = None, control_period_s: float = 1.0,
                 weights_s: float = 120.0):
        from sarbot.config import Config

        self.bus = bus
        self.store = store
        self.robot = bus.robot
        if frame is None or limits is None:
            cfg = Config()
            frame = frame or LocalFrame.from_config(cfg.navigation)
            limits = limits or cmds.Limits.from_config(cfg)
        self.frame = frame
        self.limits = limits
        self.latest: dict[str, msgs.Message] = {}
        self.received_ns: dict[str, int] = {}
        self.recent: dict[str, collections.OrderedDict[int, msgs.Message]] = {t: collections.OrderedDict() for t in _RECENT}
        self.track: list[tuple[float, float]] = []
        self.weights: collections.deque[tuple[float, dict[str, float]]] = collections.deque()
        self.frame_times: collections.deque[int] = collections.deque(maxlen=30)
        self.frame_received: collections.OrderedDict[int, int] = collections.OrderedDict()  # camera stamp -> when it came
        self.camera_seq = 0  # goes up with every camera frame or detections (the image to show may change)
        self.odometry: collections.deque[tuple[int, float, float, float]] = collections.deque()  # stamp, x, y, yaw
        self.robot_clock_ns: int | None = None
        self.heard_ns: int | None = None  # when the robot last said anything (station's clock)
        self.refusals: collections.deque[tuple[int, str]] = collections.deque(maxlen=20)
        self.sent: collections.Counter[str] = collections.Counter()
        self.control = {"mode": "autonomous", "estop": False, "strategy": None, "lam": None}
        self._control_live = False  # the operator switched something: send it again periodically
        self._control_sent = 0.0  # when it last went out (monotonic s)
        self._weights_s = float(weights_s)
        self._track_points = track_points
        self._state_key: tuple | None = None
        self._sent_waypoints: tuple[float, int] | None = None  # when the station last sent a list (monotonic s), its stamp
        self._grace_s = max(3.0, float(resync_s))
        self._victims_version = 0
        self._datum_checked = False
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._restore()
        self._keepers = {topic: self._keeper(topic) for topic in WATCHED}
        for topic, keep in self._keepers.items():
            bus.subscribe(topic, keep)
        bus.subscribe("victims/reports", self._on_report)
        bus.subscribe("clock", self._on_clock)
        self._resync = threading.Thread(target=self._link_loop, args=(resync_s, control_period_s), name="station-resync",
                                        daemon=True)
        self._resync.start()

    # --- from the store at start -----------------------------------------------------------------

    def _restore(self) -> None:
        kept = self.store.mission(self.robot)
        try:
            if "state" in kept:
                self.latest["mission/state"] = msgs.decode_json(kept["state"], msgs.MissionState)
            if "waypoints" in kept:
                self.latest["operator/waypoints"] = msgs.decode_json(kept["waypoints"], msgs.WaypointList)
            if "control" in kept:
                c = json.loads(kept["control"])
                self.control.update({k: c[k] for k in self.control if k in c})
                self._control_live = True
        except (msgs.MessageError, ValueError, KeyError) as err:
            log.warning("station: the kept mission state could not be read, starting without it (%s)", err)

    # --- from the robot ---------------------------------------------------------------------------

    def _keeper(self, topic: str):
        def keep(msg: msgs.Message) -> None:
            now = time.time_ns()
            with self._lock:
                self.latest[topic] = msg
                self.received_ns[topic] = now
                self.heard_ns = now
                if topic in self.recent:
                    kept = self.recent[topic]
                    kept[msg.stamp_ns] = msg
                    while len(kept) > 12:
                        kept.popitem(last=False)
                if topic in ("camera/stereo", "victims/detections"):
                    self.camera_seq += 1
                if topic == "camera/stereo":
                    self.frame_times.append(now)
                    self.frame_received[msg.stamp_ns] = now
                    while len(self.frame_received) > 12:
                        self.frame_received.popitem(last=False)
                elif topic == "sensors/odometry":
                    odo = self.odometry
                    if odo and msg.stamp_ns <= odo[-1][0]:
                        odo.clear()  # the robot's clock went back: a new mission
                    odo.append((msg.stamp_ns, msg.x_m, msg.y_m, msg.yaw_rad))
                    while len(odo) > 2 and odo[-1][0] - odo[1][0] >= ODOMETRY_WINDOW_NS:
                        odo.popleft()
                elif topic == "localization/pose":
                    self.track.append((msg.x_m, msg.y_m))
                    del self.track[:-self._track_points]
                elif topic == "control/fused":
                    t = msg.stamp_ns / msgs.NS_PER_S
                    if not self.weights or t - self.weights[-1][0] >= 0.2 or t < self.weights[-1][0]:
                        if self.weights and t < self.weights[-1][0]:
                            self.weights.clear()  # the robot's clock went back: a new mission
                        self.weights.append((t, {b: float(msg.weights.get(b, 0.0)) for b in BEHAVIOURS}))
                        while self.weights and t - self.weights[0][0] > self._weights_s:
                            self.weights.popleft()
            if topic == "mission/state":
                key = (msg.mode, msg.waypoint_index, msg.waypoints_total, msg.done, msg.estop, msg.status)
                if key != self._state_key:
                    self._state_key = key
                    self._keep("state", msg)
            elif topic == "operator/waypoints":
                self._keep("waypoints", msg)
        return keep

    def _keep(self, key: str, msg: msgs.Message) -> None:
        try:
            self.store.put_mission(self.robot, key, msgs.encode_json(msg).decode(), time.time_ns())
        except Exception as err:  # noqa: BLE001 - a full disk must not stop the bridge
            log.warning("station: could not keep the mission's %s: %s", key, err)

    def _on_clock(self, msg: msgs.Clock) -> None:
        self.robot_clock_ns = msg.stamp_ns
        self.heard_ns = time.time_ns()

    def _check_datum(self, report: msgs.VictimReport) -> None:
        """Say once if the robot's reports place victims elsewhere than this station's datum would
        (the station converts the operator's waypoints with it)."""
        if self._datum_checked:
            return
        self._datum_checked = True
        try:
            e, n, _ = self.frame.to_enu(report.lat_deg, report.lon_deg)
        except ValueError:
            return
        off = ((e - report.east_m) ** 2 + (n - report.north_m) ** 2) ** 0.5
        if off > 1.0:
            log.warning("station: the robot's map frame is %.0f m off this station's datum (%.6f, %.6f): its waypoints "
                        "would land elsewhere; give the station the robot's navigation config", off,
                        self.frame.lat0_deg, self.frame.lon0_deg)

    def _on_report(self, report: msgs.VictimReport) -> None:
        self.heard_ns = time.time_ns()
        self._check_datum(report)
        if self.store.upsert(self.robot, report, time.time_ns()):
            self._victims_version += 1

    def resync(self) -> int:
        """Ask the robot for every report so far, then for its waypoint list and mission state
        (:meth:`resync_mission`); returns how many reports it answered with."""
        reports = self.bus.query("victims/reports")
        now = time.time_ns()
        for r in reports:
            if self.store.upsert(self.robot, r, now):
                self._victims_version += 1
        self.resync_mission()
        return len(reports)

    def resync_mission(self) -> dict[str, bool]:
        """Ask the robot for the waypoint list it follows and its mission state; each answer is taken
        as if it had come live (see the module for when the station's own list holds); returns which
        answers were taken."""
        taken = {}
        for wl in self.bus.query("operator/waypoints")[-1:]:
            with self._lock:
                mine = self.latest.get("operator/waypoints")
            sent = self._sent_waypoints
            waiting = sent is not None and time.monotonic() - sent[0] < self._grace_s and wl.stamp_ns < sent[1]
            taken["operator/waypoints"] = not waiting and (mine is None or msgs.encode(mine) != msgs.encode(wl))
            if taken["operator/waypoints"]:
                self._keepers["operator/waypoints"](wl)
        for st in self.bus.query("mission/state")[-1:]:
            with self._lock:
                mine, live = self.latest.get("mission/state"), "mission/state" in self.received_ns
            # the live state comes at least every second: the answer only stands in for it until then
            taken["mission/state"] = not live or mine is None or st.stamp_ns > mine.stamp_ns
            if taken["mission/state"]:
                self._keepers["mission/state"](st)
        return taken

    def _link_loop(self, resync_s: float, control_s: float) -> None:
        next_resync = 0.0
        while not self._stop.is_set():
            t = time.monotonic()
            if t >= next_resync:
                next_resync = t + resync_s
                try:
                    self.resync()
                except Exception:  # noqa: BLE001 - the link may be down; try again next period
                    pass
            if self._control_live and t - self._control_sent >= control_s:
                try:
                    self._publish_control()
                except Exception:  # noqa: BLE001
                    pass
            self._stop.wait(0.1)

    # --- to the robot -----------------------------------------------------------------------------

    def robot_now_ns(self) -> int:
        """The robot's time as last heard on ``clock`` (0 before any): the stamp of the operator's messages."""
        return self.robot_clock_ns or 0

    def refuse(self, reason: str, source: str = "console") -> None:
        """Count and log a refused command (it went nowhere)."""
        log.warning("station: refused a command from the %s: %s", source, reason)
        with self._lock:
            self.refusals.append((time.time_ns(), reason))

    def _publish_control(self) -> msgs.OperatorControl:
        with self._lock:
            c = dict(self.control)
        msg = msgs.OperatorControl(mode=c["mode"], estop=c["estop"], strategy=c["strategy"], lam=c["lam"],
                                   stamp_ns=self.robot_now_ns())
        self._control_sent = time.monotonic()
        self.bus.publish("operator/control", msg)
        self.sent["operator/control"] += 1
        return msg

    def _set_control(self, **changes) -> None:
        with self._lock:
            self.control.update(changes)
            self._control_live = True
            text = json.dumps(self.control)
        try:
            self.store.put_mission(self.robot, "control", text, time.time_ns())
        except Exception as err:  # noqa: BLE001 - the command still goes out
            log.warning("station: could not keep the operator's switches: %s", err)
        self._publish_control()

    def execute(self, cmd: cmds.Command) -> dict:
        """Carry out a checked command; returns what the page is told (``ok`` and details). A decision
        on an unknown victim raises :class:`~sarbot.station.commands.CommandError`."""
        if isinstance(cmd, cmds.Joystick):
            self.bus.publish("operator/joystick", msgs.Joystick(v_mps=cmd.v_mps, alpha_rad=cmd.alpha_rad,
                                                                 stamp_ns=self.robot_now_ns()))
            self.sent["operator/joystick"] += 1
            return {"ok": True}
        if isinstance(cmd, cmds.Waypoints):
            wl = msgs.WaypointList(waypoints=tuple(msgs.GeoPoint(lat_deg=a, lon_deg=o) for a, o in cmd.points),
                                   stamp_ns=self.robot_now_ns())
            self.bus.publish("operator/waypoints", wl)
            self.sent["operator/waypoints"] += 1
            self._sent_waypoints = (time.monotonic(), wl.stamp_ns)
            with self._lock:
                self.latest["operator/waypoints"] = wl
            self._keep("waypoints", wl)
            return {"ok": True, "waypoints": len(cmd.points)}
        if isinstance(cmd, cmds.Mode):
            self._set_control(mode=cmd.mode)
            return {"ok": True, "mode": cmd.mode}
        if isinstance(cmd, cmds.EStop):
            self._set_control(estop=cmd.engaged)
            return {"ok": True, "estop": cmd.engaged}
        if isinstance(cmd, cmds.Fusion):
            self._set_control(strategy=cmd.strategy, lam=cmd.lam)
            return {"ok": True, "strategy": cmd.strategy, "lam": cmd.lam}
        if isinstance(cmd, cmds.Decision):
            try:
                self.store.decide(self.robot, cmd.victim_id, cmd.decision, time.time_ns())
            except KeyError:
                raise cmds.CommandError(f"decision: no victim {cmd.victim_id} has been reported") from None
            self._victims_version += 1
            return {"ok": True, "victim_id": cmd.victim_id, "decision": cmd.decision}
        if isinstance(cmd, cmds.Ping):
            return {"ok": True, "t": cmd.t}
        raise cmds.CommandError(f"cannot carry out {type(cmd).__name__}")  # pragma: no cover

    # --- for the page -----------------------------------------------------------------------------

    @property
    def victims_version(self) -> int:
        """Goes up whenever a stored report or a decision changes."""
        return self._victims_version

    def snapshot(self) -> dict:
        """The latest messages and the track, copied under the lock (for the page)."""
        with self._lock:
            return {"latest": dict(self.latest), "received_ns": dict(self.received_ns), "track": list(self.track),
                    "weights": list(self.weights), "frame_times": list(self.frame_times), "heard_ns": self.heard_ns,
                    "control": dict(self.control), "refusals": list(self.refusals), "robot_clock_ns": self.robot_clock_ns,
                    "odometry": list(self.odometry)}

    def frame_received_ns(self, stamp_ns: int) -> int | None:
        """When (station's wall clock, ns) the camera frame of ``stamp_ns`` came off the bus, if still known."""
        with self._lock:
            return self.frame_received.get(stamp_ns)

    def recent_of(self, topic: str) -> dict[int, msgs.Message]:
        """The last few messages of a camera-rate topic, by stamp."""
        with self._lock:
            return dict(self.recent[topic])

    def close(self) -> None:
        self._stop.set()
        self._resync.join(timeout=5)
