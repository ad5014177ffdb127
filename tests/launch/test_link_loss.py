"""The operator's link drops while they drive the robot (teleoperation): the robot, in its own process,
stops once the last joystick message is stale (``control.joystick.timeout_s``, 0.5 s) and stands within
0.5 s more of its time, and drove on the joystick before."""

from __future__ import annotations

import math
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from sarbot import msgs
from sarbot.bus import Bus
from sarbot.config import Config
from tests.fault_rows import record
from tests.launch.helpers import free_port, stop, wait_until

SARBOT = str(Path(sys.executable).with_name("sarbot"))


@pytest.mark.faults
def test_in_teleoperation_the_robot_stops_when_the_operators_link_drops(tmp_path):
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    log = tmp_path / "robot.log"
    with log.open("wb") as out:
        robot = subprocess.Popen([SARBOT, "robot", "--listen", endpoint, "--scenario", "field", "--seed", "3",
                                  "--resolution", "160x120", "--time-limit", "120", "--fast", "--victims-state", ""],
                                 stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, cwd=tmp_path)
    odom: list[msgs.Odometry] = []
    clock = {"ns": None}
    lock = threading.Lock()
    watcher = operator = None
    try:
        watcher = Bus(connect=[endpoint])  # the robot's own side: it stays when the operator's link drops

        def on_odom(m: msgs.Odometry) -> None:
            with lock:
                odom.append(m)

        def on_clock(m: msgs.Clock) -> None:
            clock["ns"] = m.stamp_ns

        watcher.subscribe("sensors/odometry", on_odom)
        watcher.subscribe("clock", on_clock)
        assert wait_until(lambda: clock["ns"] is not None, 120), log.read_text()[-2000:]
        operator = Bus(connect=[endpoint])  # the station's link

        def send(v: float) -> int:
            now = clock["ns"]
            operator.publish("operator/control", msgs.OperatorControl(mode="teleoperation", stamp_ns=now))
            operator.publish("operator/joystick", msgs.Joystick(v_mps=v, alpha_rad=0.0, stamp_ns=now))
            return now

        start = clock["ns"]
        last = start
        while clock["ns"] - start < 4 * msgs.NS_PER_S and robot.poll() is None:  # 4 s of the robot's time, forward
            last = send(0.6)
            time.sleep(0.05)
        operator.close()  # the link drops: no message from the operator after `last`
        operator = None
        assert wait_until(lambda: clock["ns"] - last > 3 * msgs.NS_PER_S or robot.poll() is not None, 120)
        assert robot.poll() is None, log.read_text()[-2000:]
    finally:
        if operator is not None:
            operator.close()
        if watcher is not None:
            watcher.close()
        stop(robot, 20)
    with lock:
        od = sorted(odom, key=lambda m: m.stamp_ns)

    def pos(t_ns: int) -> tuple[float, float]:
        m = min(od, key=lambda m: abs(m.stamp_ns - t_ns))
        return m.x_m, m.y_m

    def dist(a, b) -> float:
        return math.hypot(a[0] - b[0], a[1] - b[1])

    second = msgs.NS_PER_S
    # it drove on the joystick: over 1 m in the last 2 s before the drop (0.6 m/s asked)
    assert dist(pos(last - 2 * second), pos(last)) > 0.8, od[-5:]
    # the stick's last message counts until it is control.joystick.timeout_s old; then control asks a stop on
    # its next tick (0.1 s) and the base brakes (~2.5 cm, 0.3 s from 0.6 m/s): 0.5 s after the timeout it stands
    settle = int((Config().control.joystick.timeout_s + 0.5) * second)
    crept = dist(pos(last + settle), pos(last + 3 * second))
    stood = next((t - last for t in range(last, last + 3 * second, second // 20)
                  if dist(pos(t), pos(t + second // 2)) < 0.02), None)  # first 50-ms step from which it moved < 2 cm in 0.5 s
    record("link-teleop-drop", group="link", fault="operator's link dropped in teleoperation", injected=1, completed=True,
           lost=None, doubled=None,
           safe_stop=(f"stood {stood / second:.2f} s after the last joystick message" if stood is not None else "did not stand")
           + f"; moved {crept * 100:.1f} cm from {settle / second:.1f} to 3 s after it",
           recover="- (the operator takes the stick again)", test="tests/launch/test_link_loss.py")
    # and stood by then: at most the brake's settling from then to 3 s after the last message
    assert stood is not None and stood <= settle, (stood, od[-5:])
    assert crept < 0.03, crept
