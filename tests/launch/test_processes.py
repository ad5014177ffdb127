"""The launcher restarts what dies: a real node process on the bus, SIGKILLed, comes back and publishes again."""

from __future__ import annotations

import io
import signal
import sys
from pathlib import Path

import pytest

from sarbot.bus import Bus
from sarbot.launch.processes import Launcher
from tests.launch.helpers import free_port, wait_until

SARBOT = str(Path(sys.executable).with_name("sarbot"))
pytestmark = pytest.mark.faults




def test_a_command_that_keeps_dying_is_reported_and_restarted_with_a_growing_delay():
    log = io.StringIO()
    with Launcher({"flaky": [sys.executable, "-c", "import sys; sys.exit(3)"]}, restart_delay_s=0.05, max_delay_s=0.2,
                  log=log) as launcher:
        assert wait_until(lambda: len(launcher.children["flaky"].exits) >= 4, 10)
    c = launcher.children["flaky"]
    assert set(c.exits) == {3} and c.starts >= 4
    assert "flaky exited with code 3" in log.getvalue()
    assert "restarting in 0.2 s" in log.getvalue()  # the delay doubled up to its cap


def test_a_killed_node_process_is_restarted_and_talks_again():
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    got = []
    log = io.StringIO()
    with Bus("robot", listen=[endpoint]) as bus:
        bus.subscribe("control/motors", got.append)  # the control node commands standing still at 10 Hz
        with Launcher({"control": [SARBOT, "node", "control", "--connect", endpoint]}, restart_delay_s=0.2, log=log) as launcher:
            assert wait_until(lambda: len(got) >= 5, 60), "the control node never spoke"
            launcher.children["control"].process.send_signal(signal.SIGKILL)
            assert wait_until(lambda: launcher.children["control"].starts == 2, 20), log.getvalue()
            n = len(got)
            assert wait_until(lambda: len(got) >= n + 5, 60), "the restarted node did not speak"
    assert launcher.children["control"].exits[0] == -signal.SIGKILL
    assert "control exited with code -9" in log.getvalue()
    assert all(m.v_mps == 0.0 for m in got)  # no goal, no joystick: it stands still


def test_sarbot_nodes_runs_node_processes_until_told_to_stop():
    import subprocess

    endpoint = f"tcp/127.0.0.1:{free_port()}"
    got = []
    with Bus("robot", listen=[endpoint]) as bus:
        bus.subscribe("control/fused", got.append)
        proc = subprocess.Popen([sys.executable, "-m", "sarbot", "nodes", "control", "--connect", endpoint],
                                stdin=subprocess.DEVNULL, stderr=subprocess.PIPE)
        try:
            assert wait_until(lambda: len(got) >= 3, 60), "no node process spoke"
        finally:
            proc.send_signal(signal.SIGTERM)
            _, err = proc.communicate(timeout=30)
    assert proc.returncode == 0, err.decode()
    assert got[-1].strategy == "combined"  # the config's fusion strategy, from the child's own config
