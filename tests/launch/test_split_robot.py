"""The robot split across processes: nodes left out of its graph (``sarbot robot --external NAME``) run
as real node processes on a loopback Zenoh link, on the robot's clock (``--sim-time``), and the robot
drives on what they send; and ``run_node`` on that clock, in one process."""

from __future__ import annotations

import ast
import json
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from sarbot import msgs
from sarbot.bus import Bus
from sarbot.cli import main
from sarbot.nodes.base import Inbox, Node, Outbox
from sarbot.nodes.runner import run_node
from tests.launch.helpers import free_port, wait_until

SARBOT = [sys.executable, "-m", "sarbot"]
MS = 1_000_000




# --- run_node on the robot's clock -------------------------------------------------------------------

class _Ticker(Node):
    """Every 0.1 s of its clock: a heading stamped with its ``now``."""

    name = "ticker"
    publishes = ("sensors/compass",)
    period_s = 0.1

    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        return [("sensors/compass", msgs.Heading(yaw_rad=0.0, stamp_ns=now_ns))]


class _Echo(Node):
    """On each heading: an odometry stamped with its ``now``."""

    name = "echo"
    subscribes = ("sensors/compass",)
    publishes = ("sensors/odometry",)
    trigger = "sensors/compass"

    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        return [("sensors/odometry", msgs.Odometry(x_m=0.0, y_m=0.0, yaw_rad=0.0, stamp_ns=now_ns))]


def _running(node: Node, bus: Bus, sim_time: bool):
    stop = threading.Event()
    counts: dict = {}
    thread = threading.Thread(target=lambda: counts.update(run_node(node, bus, stop, sim_time=sim_time)), daemon=True)
    thread.start()
    return stop, thread, counts


def test_a_periodic_node_on_the_robots_clock_steps_and_stamps_by_it():
    got: list[int] = []
    with Bus("robot") as bus:  # one session: what it publishes reaches its own subscribers
        bus.subscribe("sensors/compass", lambda m: got.append(m.stamp_ns))
        stop, thread, counts = _running(_Ticker(), bus, sim_time=True)
        try:
            time.sleep(0.3)
            assert got == []  # no clock heard yet: no step, although 0.3 s passed on the wall clock

            def clock(ms: int, then: list[int]) -> None:
                bus.publish("clock", msgs.Clock(stamp_ns=ms * MS))
                if len(then) > len(got):
                    assert wait_until(lambda: len(got) == len(then), 10), (ms, got)
                else:
                    time.sleep(0.2)
                assert got == [t * MS for t in then], (ms, got)

            clock(0, [0])
            clock(50, [0])  # not due: 50 ms of its 100 ms period on the robot's clock
            clock(100, [0, 100])
            clock(150, [0, 100])
            clock(260, [0, 100, 260])
            clock(300, [0, 100, 260])
            clock(20, [0, 100, 260, 20])  # the clock went back (the robot started again): a new schedule
        finally:
            stop.set()
            thread.join(10)
    assert not thread.is_alive()
    assert counts["clock_ns"] == 20 * MS and counts["clock_restarts"] == 1 and counts["errors"] == 0


def test_a_triggered_node_waits_for_the_clock_and_stamps_by_it_and_on_the_wall_clock_by_that():
    got: list[int] = []
    with Bus("robot") as bus:
        bus.subscribe("sensors/odometry", lambda m: got.append(m.stamp_ns))
        stop, thread, _ = _running(_Echo(), bus, sim_time=True)
        try:
            time.sleep(0.2)  # its subscriptions are up
            bus.publish("sensors/compass", msgs.Heading(yaw_rad=0.0, stamp_ns=1))
            time.sleep(0.3)
            assert got == []  # the message waits for a clock
            bus.publish("clock", msgs.Clock(stamp_ns=7_000 * MS))
            assert wait_until(lambda: got == [7_000 * MS], 10), got
        finally:
            stop.set()
            thread.join(10)
        got.clear()
        stop, thread, counts = _running(_Echo(), bus, sim_time=False)
        try:
            time.sleep(0.2)
            before = time.time_ns()
            bus.publish("sensors/compass", msgs.Heading(yaw_rad=0.0, stamp_ns=1))
            assert wait_until(lambda: len(got) == 1, 10), got
            assert before <= got[0] <= time.time_ns()  # the wall clock (epoch ns), the clock not listened to
        finally:
            stop.set()
            thread.join(10)
    assert "clock_ns" not in counts


def test_the_topics_of_an_external_node_are_those_it_publishes():
    from sarbot.config import Config
    from sarbot.launch.robot import external_topics
    from sarbot.nodes.build import NODE_NAMES, build_node

    topics = external_topics(reversed(NODE_NAMES))
    assert list(topics) == list(NODE_NAMES)  # in the graph's order
    for name in ("localization", "navigation", "control"):  # cheap to build
        node = build_node(name, Config())
        assert node.name == name and topics[name] == node.publishes
    assert topics["traversability"] == ("perception/traversability", "perception/disparity", "perception/obstacles")
    assert topics["victims"] == ("victims/detections", "victims/reports")


# --- the command line --------------------------------------------------------------------------------

@pytest.mark.parametrize("argv, says", [
    (["--external", "world"], "--external: world cannot run in another process"),
    (["--external", "traversability", "motors"], "--external: motors cannot run in another process"),
    (["--external", "planner"], "--external: no node 'planner'; expected some of traversability, victims"),
    (["--external", "traversability", "--fast"], "--external needs real time, not --fast"),
])
def test_robot_refuses_what_cannot_run_elsewhere(argv, says, capsys):
    assert main(["robot", "--listen", "tcp/127.0.0.1:1", *argv]) == 2
    err = capsys.readouterr().err
    assert says in err and len(err.strip().splitlines()) == 1, err


# --- end to end: robot and node processes -------------------------------------------------------------

def _start(argv: list[str], log: Path) -> subprocess.Popen:
    with log.open("ab") as out:  # the child keeps its own copy of the descriptor
        return subprocess.Popen(argv, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)


def _stop(proc: subprocess.Popen) -> int:
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
    try:
        return proc.wait(30)
    except subprocess.TimeoutExpired:
        proc.kill()
        return proc.wait(10)


def _split_run(tmp_path: Path, node_argv: list[str], external: list[str], time_limit_s: float) -> tuple[dict, str]:
    """The node process(es) up first, then the robot to its time limit; the robot's report and the node log."""
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    node_log, robot_log, report = tmp_path / "node.log", tmp_path / "robot.log", tmp_path / "robot.json"
    node = _start([*SARBOT, *node_argv, "--connect", endpoint, "--sim-time"], node_log)
    try:
        assert wait_until(lambda: "on the bus as robot robot, on the robot's clock" in node_log.read_text(), 90), node_log.read_text()
        with robot_log.open("wb") as out:
            robot = subprocess.run([*SARBOT, "robot", "--listen", endpoint, "--external", *external,
                                    "--resolution", "160x120", "--time-limit", str(time_limit_s), "--report", str(report)],
                                   stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, timeout=300, check=False,
                                   cwd=tmp_path)  # its victims state (mission.victims_state_path) there, not the repo's
        assert robot.returncode == 0, robot_log.read_text()[-3000:]
    finally:
        code = _stop(node)
    assert code == 0, node_log.read_text()[-3000:]
    return json.loads(report.read_text()), node_log.read_text()


def _stopped_counts(log: str, name: str) -> dict:
    line = next(ln for ln in log.splitlines() if ln.startswith(f"sarbot node {name}: stopped "))
    return ast.literal_eval(line.split(": stopped ", 1)[1])


def test_traversability_in_another_process_feeds_the_robots_graph(tmp_path):
    rep, node_log = _split_run(tmp_path, ["node", "traversability"], ["traversability"], 10)
    ext, n = rep["external"], rep["messages"]
    assert ext["nodes"] == ["traversability"]
    assert "traversability" not in ext["graph_nodes"] and {"world", "victims", "control", "motors"} <= set(ext["graph_nodes"])
    frames = n["camera/stereo"]
    for topic in ("perception/traversability", "perception/disparity", "perception/obstacles"):
        # every one the graph saw came in from the node process, one per frame at most (none echoed back
        # in from the robot's own bus session), and it kept up with most frames
        assert frames >= n.get(topic, 0) == ext["received"][topic] >= frames // 4 > 0, (topic, n, ext)
    assert n["operator/waypoints"] == 1  # the mission's, sent out once; its copy from the bus not taken back in
    assert n["victims/detections"] > 0  # the graph's victims node found the frame of each disparity's stamp
    assert rep["node_errors"] == {}
    assert rep["path_length_m"] > 1.0, rep
    counts = _stopped_counts(node_log, "traversability")
    assert counts["errors"] == 0 and counts["steps"] >= ext["received"]["perception/traversability"]
    assert rep["sim_time_s"] - 1.0 <= counts["clock_ns"] / 1e9 <= rep["sim_time_s"]  # it heard the robot's clock to the end


def test_control_in_another_process_drives_the_robot_on_its_clock(tmp_path):
    # on the wall clock its inputs (stamped in simulated time) would all look stale: it would stand still
    rep, node_log = _split_run(tmp_path, ["nodes", "control"], ["control"], 8)
    ext, n = rep["external"], rep["messages"]
    assert "control" not in ext["graph_nodes"]
    assert n["control/motors"] == ext["received"]["control/motors"] >= 0.5 * rep["sim_time_s"] * 10  # 10 Hz of 10
    assert rep["node_errors"] == {}
    assert rep["path_length_m"] > 1.0, rep
    assert _stopped_counts(node_log, "control")["errors"] == 0
