"""Each of the robot's nodes that runs in a process of its own SIGKILLed once mid-mission and started
again by the launcher (``sarbot nodes``): the mission goes on to its end, the node talks again, the
victims and navigation nodes go on from their state files (no victim reported twice, the waypoint
being driven to kept), and no node fails.

The robot (``sarbot robot --external``) holds the world, the motors, the recorder's tap and the bus
bridge; those die with its process (``test_robot_restart.py``, ``test_robot_resume.py``). The test writes
its figures to ``build/faults/node_kills.json`` (``pytest tests/launch/test_node_kills.py -s`` prints them)."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from sarbot.bus import Bus
from tests.fault_rows import record
from tests.launch.helpers import free_port, stop, wait_until



SARBOT = [sys.executable, "-m", "sarbot"]
NODES = ("traversability", "victims", "localization", "navigation", "control")
SPOKEN = {"traversability": "perception/traversability", "victims": "victims/detections",
          "localization": "localization/pose", "navigation": "navigation/goal", "control": "control/motors"}
FIRST_KILL_S, BETWEEN_S, TIME_LIMIT_S = 12.0, 9.0, 70.0  # robot time of the first kill; wall s between kills
OUT = Path(__file__).resolve().parents[2] / "build" / "faults" / "node_kills.json"


def _children(parent: int) -> dict[str, int]:
    """The node processes (``sarbot node NAME``) the launcher ``parent`` runs, by node name."""
    out = {}
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            stat = (d / "stat").read_text()
            argv = (d / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if int(stat.rsplit(")", 1)[1].split()[1]) != parent:
            continue
        args = [a.decode() for a in argv if a]
        if "node" in args and args.index("node") + 1 < len(args):
            out[args[args.index("node") + 1]] = int(d.name)
    return out


class _Watch:
    """What the test hears on the bus: when each node's topic was last heard (wall), the robot's clock,
    and the odometry's speed (m/s, over the last 0.5 s of robot time)."""

    def __init__(self, bus: Bus):
        self.lock = threading.Lock()
        self.heard: dict[str, list[float]] = {t: [] for t in SPOKEN.values()}
        self.clock_s = 0.0
        self.odom: list[tuple[float, float, float]] = []
        self.reports: dict[int, tuple[float, float, float]] = {}  # victim id -> (first heard, wall; east m, north m)
        for t in SPOKEN.values():
            bus.subscribe(t, self._on(t))
        bus.subscribe("clock", self._clock)
        bus.subscribe("sensors/odometry", self._odometry)
        bus.subscribe("victims/reports", self._report)

    def _report(self, m):
        with self.lock:
            first = self.reports.get(m.victim_id, (time.monotonic(),))[0]
            self.reports[m.victim_id] = (first, m.east_m, m.north_m)

    def _on(self, topic):
        def put(_msg):
            with self.lock:
                self.heard[topic].append(time.monotonic())
        return put

    def _clock(self, m):
        with self.lock:
            self.clock_s = m.stamp_ns / 1e9

    def _odometry(self, m):
        with self.lock:
            self.odom.append((m.stamp_ns / 1e9, m.x_m, m.y_m))

    def heard_after(self, topic: str, t: float) -> float | None:
        with self.lock:
            later = [h for h in self.heard[topic] if h > t]
        return later[0] if later else None

    def speeds(self, t0: float, t1: float) -> list[tuple[float, float]]:
        """(robot time s, speed m/s) between robot times ``t0`` and ``t1``."""
        with self.lock:
            od = [o for o in self.odom if t0 - 0.5 <= o[0] <= t1]
        out, j = [], 0
        for i, (t, x, y) in enumerate(od):
            while od[j][0] < t - 0.5:
                j += 1
            if t >= t0 and t - od[j][0] > 0.3:
                out.append((t, math.hypot(x - od[j][1], y - od[j][2]) / (t - od[j][0])))
        return out


@pytest.mark.faults
def test_each_node_killed_once_is_restarted_and_the_mission_goes_on(tmp_path):
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    nodes_log, robot_log, report = tmp_path / "nodes.log", tmp_path / "robot.log", tmp_path / "robot.json"
    state_dir = tmp_path / "state"
    state_dir.mkdir()
    with nodes_log.open("ab") as out:
        launcher = subprocess.Popen([*SARBOT, "nodes", *NODES, "--connect", endpoint, "--sim-time", "--state-dir", str(state_dir)],
                                    stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    robot = None
    rows = []
    victims_killed_at = math.inf
    try:
        assert wait_until(lambda: nodes_log.read_text().count("on the bus as robot") == len(NODES), 120), nodes_log.read_text()
        with robot_log.open("ab") as out:
            robot = subprocess.Popen([*SARBOT, "robot", "--listen", endpoint, "--external", *NODES, "--scenario", "field",
                                      "--seed", "3", "--resolution", "160x120", "--time-limit", str(TIME_LIMIT_S),
                                      "--report", str(report)], stdout=out, stderr=subprocess.STDOUT,
                                     stdin=subprocess.DEVNULL, cwd=tmp_path)
        with Bus("robot", connect=[endpoint]) as bus:
            watch = _Watch(bus)
            assert wait_until(lambda: watch.clock_s >= FIRST_KILL_S, 120), robot_log.read_text()[-2000:]
            for name in NODES:
                pids = _children(launcher.pid)
                assert name in pids, (name, pids, nodes_log.read_text()[-2000:])
                topic = SPOKEN[name]
                assert watch.heard_after(topic, time.monotonic() - 5.0) is not None, f"{name} was not talking before"
                killed_at, robot_s = time.monotonic(), watch.clock_s
                if name == "victims":
                    victims_killed_at = killed_at
                os.kill(pids[name], signal.SIGKILL)
                assert wait_until(lambda: name in _children(launcher.pid) and _children(launcher.pid)[name] != pids[name], 30)
                assert wait_until(lambda: watch.heard_after(topic, killed_at + 0.3) is not None, 60), f"{name} did not talk again"
                again, back_s = watch.heard_after(topic, killed_at + 0.3) - killed_at, watch.clock_s
                time.sleep(max(0.0, BETWEEN_S - (time.monotonic() - killed_at)))
                sp = watch.speeds(robot_s, watch.clock_s)
                slow = [t for t, v in sp if v < 0.05 and t <= back_s + 1.0]
                rows.append({"node": name, "killed_at_robot_s": round(robot_s, 1), "talking_again_after_s": round(again, 2),
                             "stopped_after_s": round(slow[0] - robot_s, 1) if slow else None,
                             "max_speed_while_down_mps": round(max((v for t, v in sp if robot_s + 1.0 <= t <= back_s), default=0.0), 2),
                             "moving_again_after_s": next((round(t - back_s, 1) for t, v in sp if t > back_s and v > 0.2), None)})
            assert wait_until(lambda: robot.poll() is not None, 240), robot_log.read_text()[-2000:]
    finally:
        if robot is not None and robot.poll() is None:
            stop(robot)
        stop(launcher, 30)
    assert robot.returncode == 0, robot_log.read_text()[-3000:]
    rep = json.loads(report.read_text())
    log = nodes_log.read_text()
    final = {v["victim_id"]: v for v in rep["victim_reports"]}
    before = {k: v for k, v in watch.reports.items() if v[0] < victims_killed_at}
    after = {k: v for k, v in watch.reports.items() if v[0] >= victims_killed_at}
    lost = sorted(set(watch.reports) - set(final))  # heard on the bus, not in the robot's final reports
    doubled = sorted((a, b) for a, (_, ae, an) in after.items() for b, (_, be, bn) in before.items()
                     if math.hypot(ae - be, an - bn) < 2.0)  # a new id by a victim known before the restart
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps({"rows": rows, "report": {k: rep.get(k) for k in (
        "sim_time_s", "stopped_reason", "waypoints_reached", "waypoints_total", "victims_found", "victims_total",
        "duplicate_reports", "false_reports", "collisions_obstacle", "collisions_person", "path_length_m", "node_errors")},
        "reports_heard": len(watch.reports), "reports_before_victims_restart": sorted(before), "lost": lost,
        "doubled_by_the_restart": doubled},
        indent=2) + "\n")
    print(OUT.read_text())
    completed = rep["node_errors"] == {} and rep["stopped_reason"] in ("time limit", "all waypoints done")
    for r in rows:
        stop_text = (f"stopped after {r['stopped_after_s']} s" if r["stopped_after_s"] is not None
                     else f"went on (≤ {r['max_speed_while_down_mps']} m/s while it was down)")
        rec = f"talking again after {r['talking_again_after_s']} s (restarted by the launcher)"
        if r["moving_again_after_s"] is not None:
            rec += f", driving {r['moving_again_after_s']} s after"
        record(f"node-kill-{r['node']}", group="processes", fault=f"node {r['node']} SIGKILLed (own process)", injected=1,
               completed=completed, lost=len(lost), doubled=len(doubled) if r["node"] == "victims" else 0,
               safe_stop=stop_text, recover=rec, test="tests/launch/test_node_kills.py")
    for name in NODES:
        assert f"{name} exited with code -9" in log, log[-3000:]
    assert rep["node_errors"] == {} and "failed (" not in log
    assert rep["stopped_reason"] in ("time limit", "all waypoints done"), rep["stopped_reason"]
    assert before and not lost and not doubled, (sorted(watch.reports), lost, doubled)
    assert rep["victims_found"] >= 1, rep
    assert "resumed at waypoint" in log or "resumed with all" in log, log[-3000:]  # navigation went on from its file
    assert "victims state" in log and "resumed" in log.split("victims exited with code -9", 1)[1]
    assert all(r["talking_again_after_s"] < 30 for r in rows), rows
    assert rep["path_length_m"] > 10.0, rep


@pytest.mark.parametrize("argv, says", [
    (["node", "control", "--state", "{tmp}/x.db"], "--state: only the victims and navigation nodes keep a state, not control"),
    (["node", "victims", "--state", "{tmp}/no/such/x.db"], "--state: directory"),
    (["nodes", "victims", "--state-dir", "{tmp}/no/such"], "--state-dir: directory"),
])
def test_node_state_flags_refuse_what_cannot_be_kept_in_one_line(argv, says, tmp_path, capsys):
    from sarbot.cli import main

    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    assert main([*argv, "--connect", "tcp/127.0.0.1:1"]) == 2
    err = capsys.readouterr().err
    assert says in err and len(err.strip().splitlines()) == 1, err
