"""The control loop the robot runs: behaviours → fusion → safety layer, one ``step`` per tick.

Messages in, messages out (:mod:`sarbot.msgs`): ``step(inputs)`` takes the latest
:class:`~sarbot.msgs.Joystick`, :class:`~sarbot.msgs.Traversability` and
:class:`~sarbot.msgs.Goal` (any may be None or stale: those behaviours are then
inactive), the robot's :class:`~sarbot.msgs.Pose`, the distance it has driven and
the obstacle points seen this tick, and returns the capped
:class:`~sarbot.msgs.MotorCommand` with the :class:`~sarbot.msgs.FusedCommand`
that explains it (and the full :class:`~sarbot.control.fusion.FusionResult`, with
the grids when asked for, for pictures).

The obstacle points go into an :class:`~sarbot.control.safety.ObstacleMemory`
(the frame of the inputs' ``memory_pose``: one dead-reckoned from the wheels, or the map frame;
forgotten after ``safety.memory_distance_m`` of driving): the points
remembered near the robot cap the speed as the camera's columns do, both in the
fusion's admissible actions and in the safety layer's cap, so an obstacle seen
earlier and now beside or behind the camera's view still slows the robot.

``command_at(now_ns)`` is what the motor side sends when no new tick came: the
last command re-checked, so it turns into zero speed once it is older than the
safety timeout. The same loop runs in-process (the 2-D demo,
:func:`sarbot.control.demo.run_demo`), in its own node, or in a test.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import msgspec
import numpy as np

from sarbot.control.fusion import FusionResult, fusion_from_config
from sarbot.geometry import wrap_angle
from sarbot.control.safety import ObstacleMemory, SafetyLayer, nearest_in_corridor
from sarbot.msgs import FusedCommand, Goal, Joystick, MotorCommand, Pose, Traversability


@dataclass(frozen=True)
class ControlInputs:
    """One tick's inputs; ``now_ns`` the tick's time (integer ns).

    ``pose`` (map frame), ``odometer_m`` (distance driven so far, m: the memory's
    clock) and ``obstacle_points`` ((K, 2) points seen this tick, in the memory's frame) feed
    the obstacle memory; ``memory_pose`` (x m, y m, yaw rad) is the robot in the memory's frame (None:
    the pose's, the map frame), and ``free_cells`` (the memory's cell keys a frame saw through,
    :func:`sarbot.navigation.evidence.free_cells`) take ``miss_weight`` off those it holds;
    ``people`` ((P, 2) map-frame positions of reported victims) are discs of
    ``safety.person_clearance_m`` the safety layer keeps off like remembered obstacles;
    without a pose the memory is neither fed nor used.
    ``keep_maps`` asks the fusion to keep its grids (heat maps).
    """

    now_ns: int
    joystick: Joystick | None = None
    traversability: Traversability | None = None
    goal: Goal | None = None
    pose: Pose | None = None
    memory_pose: tuple[float, float, float] | None = None
    odometer_m: float = 0.0
    obstacle_points: np.ndarray | None = field(default=None, repr=False)
    free_cells: frozenset = frozenset()
    people: np.ndarray | None = field(default=None, repr=False)
    keep_maps: bool = False


@dataclass(frozen=True)
class ControlOutputs:
    """One tick's outputs: ``motor`` to the base, ``fused`` why (both stamped with the tick's time);
    ``fusion`` the full result (preferred actions, activities, the grids when kept)."""

    motor: MotorCommand
    fused: FusedCommand
    fusion: FusionResult

    @property
    def stamp_ns(self) -> int:
        return self.motor.stamp_ns


class ControlCore:
    """Behaviours, fusion (strategy by name, switchable at run time), obstacle memory and safety from a
    :class:`sarbot.config.ControlConfig`; ``strategy`` (a name) instead of ``cfg.fusion.strategy``;
    ``miss_weight`` the evidence a cell seen free loses (0: the memory forgets by driving only)."""

    def __init__(self, cfg, strategy: str | None = None, miss_weight: float = 0.0):
        if not (math.isfinite(miss_weight) and miss_weight >= 0):
            raise ValueError(f"miss_weight must be >= 0, got {miss_weight}")
        self.miss_weight = float(miss_weight)
        self.fusion = fusion_from_config(cfg, strategy)
        self.safety = SafetyLayer.from_config(cfg.safety)
        self.memory = ObstacleMemory.from_config(cfg.safety)
        self.last: ControlOutputs | None = None
        self._traversability: Traversability | None = None
        self._known = np.zeros((0, 2))
        self._hold: tuple[float, float, str] | None = None  # (v, α, what) while unholding
        self.turn_clearance = float(cfg.safety.turn_clearance_m)
        self.backup_speed = float(cfg.safety.backup_speed_mps)
        self.blind_backoff = float(cfg.safety.blind_backoff_m)
        self.backup_time_s = float(cfg.safety.backup_time_s)
        self.look_again = float(cfg.safety.look_again_m)
        self._backing_until: int | None = None  # ns: a back-off under way goes on until then
        self.alpha_max = float(cfg.grid.alpha_max_rad)
        self.person_clearance = float(cfg.safety.person_clearance_m)
        # offsets filling a disc of that radius: a point every 0.2 m (finer than the 0.5 m corridor) and its rim
        r = self.person_clearance
        g = np.arange(-r, r + 1e-9, 0.2) if r > 0 else np.zeros(1)
        gx, gy = np.meshgrid(g, g)
        inside = np.hypot(gx, gy) <= r + 1e-9
        rim = np.linspace(0.0, 2.0 * np.pi, 32, endpoint=False)
        self._disc = np.vstack([np.column_stack([gx[inside], gy[inside]]), r * np.column_stack([np.cos(rim), np.sin(rim)])])

    def set_strategy(self, name: str, lam: float | None = None) -> None:
        """Switch the fusion strategy (and λ) at run time, e.g. from the operator console."""
        self.fusion.set_strategy(name, lam)

    def known_points(self, inputs: ControlInputs) -> np.ndarray:
        """Feed the memory with this tick's points; the remembered points near the robot, (K, 2) base_link."""
        if inputs.pose is None:
            return np.zeros((0, 2))
        hit = self.memory.add(inputs.obstacle_points, inputs.odometer_m) if inputs.obstacle_points is not None else set()
        if inputs.free_cells and self.miss_weight > 0:
            self.memory.see_free(inputs.free_cells - hit, self.miss_weight)  # what this tick hit stays
        p = inputs.pose
        known = self.memory.local(inputs.memory_pose or (p.x_m, p.y_m, p.yaw_rad), inputs.odometer_m)
        if inputs.people is not None and len(inputs.people):
            known = np.vstack([known, self._people_points(inputs.people, (p.x_m, p.y_m, p.yaw_rad))])
        return known

    def _people_points(self, people: np.ndarray, pose: tuple[float, float, float]) -> np.ndarray:
        """Points filling a disc of ``person_clearance_m`` round each victim (map frame, (P, 2)) near the
        robot, in base_link: what the corridor checks see as an obstacle."""
        ppl = np.asarray(people, dtype=float).reshape(-1, 2)
        ppl = ppl[np.all(np.isfinite(ppl), axis=1)]
        x, y, yaw = pose
        ppl = ppl[np.hypot(ppl[:, 0] - x, ppl[:, 1] - y) <= self.memory.radius + self.person_clearance]
        if not len(ppl):
            return np.zeros((0, 2))
        pts = (ppl[:, None, :] + self._disc[None, :, :]).reshape(-1, 2) - np.array([x, y])
        c, s = math.cos(yaw), math.sin(yaw)
        return np.column_stack([c * pts[:, 0] + s * pts[:, 1], -s * pts[:, 0] + c * pts[:, 1]])

    def step(self, inputs: ControlInputs) -> ControlOutputs:
        now = int(inputs.now_ns)
        trav = inputs.traversability
        known = self.known_points(inputs)
        res = self.fusion.tick({"obey_joystick": inputs.joystick, "avoid_obstacles": trav, "go_to_goal": inputs.goal},
                               now, keep_maps=inputs.keep_maps,
                               speed_limit=lambda a: self.safety.speed_limits(a, trav, now, known))
        motor = self.safety.apply(res.v_mps, res.alpha_rad, now, trav, now, known)
        self._hold = None
        teleop = res.weights.get("obey_joystick", 0.0) > 0.0
        if teleop:
            self._backing_until = None
            if motor.v_mps == 0.0 and inputs.joystick is not None:
                # at v = 0 every behaviour scores α alike, so the fusion's α is noise and the base would
                # turn in place on it: standing, the robot turns only as the operator's stick asks
                a = float(np.clip(inputs.joystick.alpha_rad, -self.alpha_max, self.alpha_max))
                self._hold = (0.0, a, "turning in place on the stick" if a else "stick at rest")
        elif self._backing_until is not None and now < self._backing_until and self._clear_behind(known):
            # a back-off goes on for backup_time_s once begun: one tick back and the next forward
            # again would rock the robot in place for good
            self._hold = (-self.backup_speed, 0.0, "backing off to turn")
        else:
            self._backing_until = None
            if motor.v_mps <= 0.0 and inputs.goal is None:
                # no goal and no fresh stick (teleoperation once the stick's stop has aged, a mission
                # done, no pose): at v = 0 the fusion's α is noise, and the base would turn in place on it
                self._hold = (0.0, 0.0, "standing: no goal, no stick")
            elif motor.v_mps <= 0.0:
                self._hold = self._unhold(inputs.goal, trav, known)
                if self._hold is not None and self._hold[0] < 0.0:
                    self._backing_until = now + int(round(self._backup_duration_s(known) * 1e9))
        if self._hold is not None:
            v, a, what = self._hold
            motor = msgspec.structs.replace(motor, v_mps=v, alpha_rad=a, reason=f"{motor.reason or 'held'}: {what}")
        self._traversability, self._known = trav, known
        self.last = ControlOutputs(motor, res.to_msg(now), res)
        return self.last

    def _unhold(self, goal: Goal | None, trav: Traversability | None, known: np.ndarray) -> tuple[float, float, str] | None:
        """(v m/s, α rad, what) to get a robot held still by an obstacle going again, or None.

        The fusion's best action at v = 0 turns nowhere (every behaviour scores v = 0 alike whatever
        α), so a robot held by an obstacle ahead would stay held for good. It turns in place towards
        its goal when the goal is off its heading by more than ``window_rad`` and nothing seen or
        remembered is within ``safety.turn_clearance_m`` of its centre (turning sweeps the footprint's
        corners); too close to turn, it backs off at ``safety.backup_speed_mps`` (for
        ``safety.backup_time_s`` or until what it remembers ahead is ``safety.look_again_m`` off,
        see :meth:`step`) if nothing remembered lies behind within
        ``safety.stop_distance_m`` (the camera looks forward: behind is what it drove through).
        Columns whose nearest obstacle is unknown (NaN: a frame not trusted, the camera blind) hold
        it still, not turning either (the fusion's α at v = 0 is noise), unless a remembered obstacle
        lies within ``safety.blind_backoff_m`` ahead: then the view is taken as too close to see and it
        backs off (as above)."""
        if goal is None:
            return None
        theta = wrap_angle(math.atan2(goal.target_y_m - goal.y_m, goal.target_x_m - goal.x_m) - goal.yaw_rad)
        if not math.isfinite(theta):
            return None
        near = float(np.hypot(known[:, 0], known[:, 1]).min()) if len(known) else math.inf
        if trav is not None:
            seen = np.asarray(trav.nearest_m, dtype=float)
            if seen.size and np.isnan(seen).any():  # unreadable columns: do not move blind, nor turn ...
                if (self.backup_speed > 0 and len(known) and self._clear_behind(known)
                        and nearest_in_corridor(known, 0.0, self.safety.corridor) <= self.blind_backoff):
                    return -self.backup_speed, 0.0, "backing off: too close to see"  # ... unless too close to see
                return 0.0, 0.0, "standing: obstacles unknown"
            if seen.size:
                near = min(near, float(seen.min()))
        if near > self.turn_clearance:
            if abs(theta) <= self.safety.window:
                return None
            return 0.0, float(np.clip(theta, -self.alpha_max, self.alpha_max)), "turning in place towards the goal"
        if self.backup_speed > 0 and self._clear_behind(known):
            return -self.backup_speed, 0.0, "backing off to turn"
        return None

    def _backup_duration_s(self, known: np.ndarray) -> float:
        """How long a back-off lasts (s): ``safety.backup_time_s``, or longer if a remembered obstacle
        ahead in the corridor is nearer than ``safety.look_again_m``, until backing at
        ``backup_speed_mps`` puts it that far (the camera cannot see the ground nearer, so without
        this a remembered obstacle there, real or a phantom, is never seen again)."""
        d = nearest_in_corridor(known, 0.0, self.safety.corridor) if len(known) else math.inf
        if not (math.isfinite(d) and d < self.look_again):
            return self.backup_time_s
        return max(self.backup_time_s, (self.look_again - d) / self.backup_speed)

    def _clear_behind(self, known: np.ndarray) -> bool:
        """Nothing remembered behind within the stop distance (the camera looks forward: behind is
        what the robot drove through)."""
        return not len(known) or nearest_in_corridor(known, math.pi, self.safety.corridor) > self.safety.stop

    def command_at(self, now_ns: int) -> MotorCommand:
        """The last command as the motors may use it at ``now_ns`` (zero speed once stale or before any tick)."""
        if self.last is None:
            return MotorCommand(v_mps=0.0, alpha_rad=0.0, cap_mps=0.0, reason="no command yet", stamp_ns=int(now_ns))
        f = self.last.fused
        cmd = self.safety.apply(f.v_mps, f.alpha_rad, f.stamp_ns, self._traversability, int(now_ns), self._known)
        if self._hold is not None and cmd.v_mps <= 0.0 and cmd.reason != "command stale":
            cmd = msgspec.structs.replace(cmd, v_mps=self._hold[0], alpha_rad=self._hold[1], reason=self.last.motor.reason)
        return cmd
