"""The control node's core: behaviours → fusion → safety layer, one ``step`` per tick.

Runs the same in-process, in its own node, or in a test: ``step(inputs)`` takes
the latest joystick, obstacle function and go-to-goal target (any may be None
or stale: those behaviours are then inactive) and returns the capped motor
command with the fusion result that explains it. ``command_at(now_ns)`` is
what the motor side sends when no new tick came: the last command re-checked,
so it turns into zero speed once it is older than the safety timeout.
"""

from __future__ import annotations

from dataclasses import dataclass

from sarbot.control.behaviours import GoalInput, JoystickInput, ObstacleInput
from sarbot.control.fusion import FusionResult, fusion_from_config
from sarbot.control.safety import SafeCommand, SafetyLayer


@dataclass(frozen=True)
class ControlInputs:
    """The latest input of each behaviour; ``now_ns`` the tick's time (integer ns)."""

    now_ns: int
    joystick: JoystickInput | None = None
    obstacles: ObstacleInput | None = None
    goal: GoalInput | None = None


@dataclass(frozen=True)
class ControlOutputs:
    command: SafeCommand  # to the base: v (m/s, base_link x), α (rad, positive = left)
    fusion: FusionResult  # why: weights, shares, strategy, λ
    stamp_ns: int


class ControlCore:
    """Behaviours, fusion (strategy by name, switchable at run time) and safety from a ``ControlConfig``."""

    def __init__(self, cfg, strategy: str | None = None, lam: float | None = None):
        self.fusion = fusion_from_config(cfg, strategy, lam)
        self.safety = SafetyLayer.from_config(cfg.safety)
        self.last: ControlOutputs | None = None
        self._obstacles: ObstacleInput | None = None

    def set_strategy(self, name: str, lam: float | None = None) -> None:
        self.fusion.set_strategy(name, lam)

    def step(self, inputs: ControlInputs) -> ControlOutputs:
        now = int(inputs.now_ns)
        obstacles = inputs.obstacles
        res = self.fusion.tick({"obey_joystick": inputs.joystick, "avoid_obstacles": obstacles,
                                "go_to_goal": inputs.goal}, now,
                               speed_limit=lambda a: self.safety.speed_limits(a, obstacles, now))
        self._obstacles = inputs.obstacles
        cmd = self.safety.apply(res.v_mps, res.alpha_rad, now, inputs.obstacles, now)
        self.last = ControlOutputs(cmd, res, now)
        return self.last

    def command_at(self, now_ns: int) -> SafeCommand:
        """The last command as the motors may use it at ``now_ns`` (zero speed once stale or before any tick)."""
        if self.last is None:
            return SafeCommand(0.0, 0.0, 0.0, "no command yet")
        f = self.last.fusion
        return self.safety.apply(f.v_mps, f.alpha_rad, self.last.stamp_ns, self._obstacles, int(now_ns))
