"""The world node: the simulator as the robot's hardware (stereo camera, GPS receiver, compass, wheels).

Each step advances MuJoCo's physics to the graph's clock with the latest drive command, in
whole control periods (``sim.control_period_s``), then publishes what the sensors report at
their rates (simulated time, from :class:`sarbot.config.MissionConfig`):

- ``camera/stereo``: the rectified pair (:class:`~sarbot.msgs.StereoFrame`, BGR uint8, with the rig);
- ``sensors/nmea``: the receiver's ``$GPGGA`` and ``$GPRMC`` sentences (:class:`~sarbot.msgs.NmeaSentence`);
- ``sensors/compass``: the noisy heading (:class:`~sarbot.msgs.Heading`, map frame);
- ``sensors/odometry``: wheel odometry (:class:`~sarbot.msgs.Odometry`, odom frame, drifting).

:meth:`WorldNode.drive` is the base's input (the motors node calls it). What the sensors send passes
through :attr:`WorldNode.output_filters` before any node sees it (a fault injector in simulated
missions, :mod:`sarbot.nodes.faults`). The simulator's truth
(true pose, path driven, collisions with obstacles and people, the people) stays here, for
scoring only (:meth:`WorldNode.truth`): no other node sees it.
"""

from __future__ import annotations

import math

import numpy as np

from sarbot import msgs
from sarbot.config import MissionConfig
from sarbot.nodes.base import Inbox, Node, Outbox
from sarbot.sim.gps import format_gga, format_rmc
from sarbot.sim.world import Simulator


class _Schedule:
    """Due every ``ticks`` ticks of the physics clock, from time 0 (integer ns, no drift)."""

    def __init__(self, rate_hz: float, tick_ns: int, what: str):
        if not rate_hz > 0:
            raise ValueError(f"{what} rate must be > 0 Hz, got {rate_hz}")
        ticks = round(1e9 / (rate_hz * tick_ns))
        if ticks < 1:
            raise ValueError(f"{what} rate {rate_hz} Hz is faster than the physics tick ({1e9 / tick_ns:g} Hz)")
        self.period_ns = ticks * tick_ns
        self.next_ns = 0

    def due(self, now_ns: int) -> bool:
        if now_ns < self.next_ns:
            return False
        while self.next_ns <= now_ns:
            self.next_ns += self.period_ns
        return True


class WorldNode(Node):
    """The simulated robot and site. ``sim`` is a :class:`Simulator` already :meth:`~Simulator.reset`;
    ``mission`` gives the sensors' rates; ``render=False`` publishes no camera (tests of the other sensors)."""

    name = "world"
    publishes = ("camera/stereo", "sensors/nmea", "sensors/compass", "sensors/odometry")

    def __init__(self, sim: Simulator, mission: MissionConfig | None = None, render: bool = True):
        if sim.model is None:
            raise ValueError("the simulator must be reset(seed=...) before it becomes the world node")
        m = mission or MissionConfig()
        self.sim = sim
        self.period_s = sim.sim_cfg.control_period_s
        self.tick_ns = int(round(self.period_s * msgs.NS_PER_S))
        self.render = bool(render)
        self._camera = _Schedule(m.camera_rate_hz, self.tick_ns, "camera")
        self._gps = _Schedule(m.gps_rate_hz, self.tick_ns, "GPS")
        self._compass = _Schedule(m.compass_rate_hz, self.tick_ns, "compass")
        self._odometry = _Schedule(m.odometry_rate_hz, self.tick_ns, "odometry")
        self._info = sim.rig.to_info()
        self.command = (0.0, 0.0)
        self.frames = 0
        x, y, yaw = sim.pose()
        self.trajectory: list[tuple[float, float, float, float]] = [(sim.time_s, x, y, yaw)]  # truth: t s, x, y, yaw
        self.path_length_m = 0.0
        # each called as f(now_ns, outbox) -> outbox on what the sensors send (faults); the truth stays
        self.output_filters: list = []

    def drive(self, v_mps: float, alpha_rad: float) -> None:
        """The base's command from now on: speed (m/s, base_link x) and direction (rad, positive = left).
        A non-finite command is taken as a stop."""
        if not (math.isfinite(v_mps) and math.isfinite(alpha_rad)):
            v_mps, alpha_rad = 0.0, 0.0
        self.command = (float(v_mps), float(alpha_rad))

    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        sim = self.sim
        n = (int(now_ns) - sim.stamp_ns + self.tick_ns // 2) // self.tick_ns
        if n > 0:
            sim.step(*self.command, n * self.period_s)
            x, y, yaw = sim.pose()
            px, py = self.trajectory[-1][1:3]
            self.path_length_m += math.hypot(x - px, y - py)
            self.trajectory.append((sim.time_s, x, y, yaw))
        now = int(now_ns)
        out: Outbox = []
        if self._odometry.due(now):
            ox, oy, oyaw = sim.odometry.update(*sim.pose())
            out.append(("sensors/odometry", msgs.Odometry(x_m=ox, y_m=oy, yaw_rad=oyaw, stamp_ns=now)))
        if self._compass.due(now):
            out.append(("sensors/compass", msgs.Heading(yaw_rad=sim.heading(), stamp_ns=now)))
        if self._gps.due(now):
            fix = sim.gps_fix()
            out += [("sensors/nmea", msgs.NmeaSentence(text=format_gga(fix), stamp_ns=now)),
                    ("sensors/nmea", msgs.NmeaSentence(text=format_rmc(fix), stamp_ns=now))]
        if self._camera.due(now) and self.render:
            left, right = sim.render_stereo()
            self.frames += 1
            out.append(("camera/stereo", msgs.StereoFrame(left=left, right=right, camera=self._info, stamp_ns=now)))
        for f in self.output_filters:
            out = f(now, out)
        return out

    # ------------------------------------------------------------------ truth, for scoring only
    def truth(self) -> dict:
        """What the simulator knows and the robot does not: the true path (T, 4: t s, x, y, yaw, map
        frame), its length, the collisions (obstacles, people) and the people (victims and responders)."""
        sim = self.sim
        return {
            "trajectory": np.array(self.trajectory),
            "path_length_m": self.path_length_m,
            "collisions": list(sim.collisions),
            "people": [{"id": p.index, "kind": p.kind, "victim": p.is_victim, "east_m": p.x, "north_m": p.y}
                       for p in sim.scenario.people],
            "waypoints": list(sim.scenario.waypoints),
            "warnings": sim.warnings(),
        }

    def status(self) -> dict:
        return {"sim_time_s": self.sim.time_s, "frames": self.frames, "command": self.command}

    def close(self) -> None:
        self.sim.close()
