import numpy as np

from sarbot.config import ControlConfig
from sarbot.control.behaviours import NS, JoystickInput, ObstacleInput
from sarbot.control.core import ControlCore, ControlInputs


def test_teleop_tick_then_the_command_goes_stale():
    core = ControlCore(ControlConfig(), strategy="weighted-sum")
    assert core.command_at(0).v_mps == 0.0
    alpha = np.linspace(0.57, -0.57, 64)
    obs = ObstacleInput(alpha, np.ones(64), np.full(64, np.inf), 0)
    out = core.step(ControlInputs(0, joystick=JoystickInput(0.6, 0.1, 0), obstacles=obs))
    # the avoidance behaviour is active too, so this is a fused choice near the stick
    assert out.fusion.active["obey_joystick"] and out.fusion.active["avoid_obstacles"]
    assert abs(out.command.alpha_rad - 0.1) < 0.2 and out.command.v_mps > 0.3
    assert core.command_at(int(0.1 * NS)).v_mps == out.command.v_mps
    stale = core.command_at(int(1.0 * NS))
    assert stale.v_mps == 0.0 and stale.reason == "command stale"
    core.set_strategy("reliability")
    assert core.step(ControlInputs(NS)).fusion.strategy == "reliability"
