"""The control node: the three behaviours, the fusion and the safety layer (:class:`ControlCore`).

Subscribes ``operator/joystick``, ``perception/traversability`` (f(α), nearest obstacle per
column), ``navigation/goal``, ``localization/pose``, ``perception/obstacles`` (base_link points
within ``memory_range_m`` for the obstacle memory), ``sensors/odometry`` (the distance
driven, the memory's clock: the wheels', so a pose corrected by GPS does not age the memory) and
``operator/control`` and ``victims/reports`` (every reported victim is a disc of
``safety.person_clearance_m`` the safety layer keeps off). Each traversability frame's rays take ``mission.map_miss_weight`` off the
memory's cells they saw through, as on the navigation map (:mod:`sarbot.navigation.evidence`).
With ``mission.map_anchor`` "odometry" the memory is kept in the frame dead-reckoned from the wheels
(:class:`~sarbot.navigation.reckoning.DeadReckoning`, the pose's heading): a frame's obstacles go in,
and come out round the robot, at its dead-reckoned position, so the GPS's jitter between frames does
not smear them; "pose" places and reads them with the pose. Victims stay in the map frame (the pose).
In ``teleoperation`` the goal is ignored (the joystick and obstacle
avoidance drive); a ``strategy`` or λ in it switches the fusion live (an unknown strategy is
counted and ignored). Publishes ``control/fused`` (why it moved) and ``control/motors`` (the
capped command) each step. Stale inputs make their behaviours inactive (their timeouts in
``control``); with none active the command is to stand still.
"""

from __future__ import annotations

import math
from collections import Counter

import numpy as np

from sarbot import msgs
from sarbot.config import ControlConfig, MissionConfig
from sarbot.control.core import ControlCore, ControlInputs
from sarbot.nodes.base import Inbox, Node, Outbox
from sarbot.navigation.evidence import free_cells
from sarbot.navigation.reckoning import DeadReckoning
from sarbot.nodes.navigation import to_map


class ControlNode(Node):
    """``control`` the control section; ``strategy`` a fusion strategy name instead of its
    ``fusion.strategy``; ``mission`` the rate (``control_rate_hz``) and the obstacle evidence
    (``map_range_m``, ``map_clear_from_m``, ``map_miss_weight``); ``camera_x_m`` the camera's offset
    ahead of base_link (m)."""

    name = "control"
    subscribes = ("operator/joystick", "perception/traversability", "navigation/goal", "localization/pose",
                  "perception/obstacles", "sensors/odometry", "operator/control", "victims/reports")
    publishes = ("control/fused", "control/motors")

    def __init__(self, control: ControlConfig | None = None, strategy: str | None = None,
                 mission: MissionConfig | None = None, camera_x_m: float = 0.0):
        m = mission or MissionConfig()
        if not math.isfinite(camera_x_m):
            raise ValueError(f"camera_x_m must be finite, got {camera_x_m}")
        self.memory_range_m = float(m.map_range_m)
        self.clear_from_m = float(m.map_clear_from_m)
        self.camera_x_m = float(camera_x_m)
        self.period_s = 1.0 / m.control_rate_hz
        self.core = ControlCore(control or ControlConfig(), strategy, miss_weight=m.map_miss_weight)
        self.reckon = (DeadReckoning(self.core.memory.cell, odometry_timeout_s=m.sensor_timeout_s)
                       if m.map_anchor == "odometry" else None)
        self.mode = "autonomous"
        self.odometer_m = 0.0
        self._odom: msgs.Odometry | None = None
        self.counts: Counter[str] = Counter()
        self.last_refusal = ""
        self._people: dict[int, tuple[float, float]] = {}  # latest reported (east, north) m of each victim

    @property
    def strategy(self) -> tuple[str, float | None]:
        s = self.core.fusion.strategy
        return s.name, s.lam

    def _operator(self, ctl: msgs.OperatorControl) -> None:
        self.mode = ctl.mode
        if ctl.strategy is None and ctl.lam is None:
            return
        name, lam = self.strategy
        want = (ctl.strategy or name, ctl.lam if ctl.lam is not None else lam)
        if want == (name, lam):
            return
        try:
            self.core.set_strategy(want[0], ctl.lam)
            self.counts["strategy switches"] += 1
        except (ValueError, KeyError) as err:
            self.counts["strategy refused"] += 1
            self.last_refusal = str(err)

    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        now = int(now_ns)
        for ctl in inbox.new("operator/control"):
            self._operator(ctl)
        for rep in inbox.new("victims/reports"):
            self._people[rep.victim_id] = (rep.east_m, rep.north_m)
        odometry = inbox.new("sensors/odometry")
        for od in odometry:
            if self._odom is not None:
                self.odometer_m += math.hypot(od.x_m - self._odom.x_m, od.y_m - self._odom.y_m)
            self._odom = od
        if self.reckon is not None:
            self.reckon.update(odometry, inbox.new("localization/pose"))
        pose = inbox.latest("localization/pose")
        pts = None
        free: set[tuple[int, int]] = set()
        held = None  # where the memory has the robot: (x, y, yaw) in its frame
        if pose is not None:
            there = self.reckon.position if self.reckon is not None else None
            held = (pose.x_m, pose.y_m, pose.yaw_rad) if there is None else (*there, pose.yaw_rad)
            seen = [o.points_m[np.hypot(o.points_m[:, 0], o.points_m[:, 1]) <= self.memory_range_m]
                    for o in inbox.new("perception/obstacles") if len(o.points_m)]
            if seen:
                pts = to_map(np.concatenate(seen), held)
            for tr in inbox.new("perception/traversability"):
                if tr.ground_line_found:
                    free |= free_cells(tr, held, self.core.memory.cell, self.clear_from_m,
                                       self.memory_range_m, self.camera_x_m)
        goal = inbox.latest("navigation/goal") if self.mode == "autonomous" else None
        out = self.core.step(ControlInputs(
            now_ns=now, joystick=inbox.latest("operator/joystick"), traversability=inbox.latest("perception/traversability"),
            goal=goal, pose=pose, memory_pose=held, odometer_m=self.odometer_m, obstacle_points=pts, free_cells=frozenset(free),
            people=np.array(list(self._people.values()), dtype=float).reshape(-1, 2)))
        return [("control/fused", out.fused), ("control/motors", out.motor)]

    def status(self) -> dict:
        name, lam = self.strategy
        return {"mode": self.mode, "strategy": name, "lambda": lam, "odometer_m": round(self.odometer_m, 3),
                "counts": dict(self.counts), "last_refusal": self.last_refusal}
