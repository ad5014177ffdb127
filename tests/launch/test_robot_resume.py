"""The robot process SIGKILLed once it has reached a waypoint and started again on the same mission: it goes on
from the waypoint it was driving to (it does not go back to waypoint 1), its report counts the waypoints
reached before, and the victims keep their ids, none doubled (the station has each once).

The run is short on purpose (160x120, ``--fast``): the robot is killed as soon as its mission state says
one waypoint is done and the station holds two victims, and the restarted run has 25 s of simulated time."""

from __future__ import annotations

import json
import math
import signal
import threading
import time
from pathlib import Path

import pytest

from sarbot import msgs
from sarbot.bus import Bus
from sarbot.config import Config
from sarbot.navigation.progress import beside, read_progress
from sarbot.victims.state import read_state
from tests.fault_rows import record
from tests.launch.helpers import free_port, stop, wait_until
from tests.launch.test_robot_restart import SARBOT, _start, _stored


@pytest.mark.faults
def test_robot_killed_after_a_waypoint_resumes_there_with_the_same_victims(tmp_path):
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    db, state, report = tmp_path / "station.db", tmp_path / "robot-victims.db", tmp_path / "mission.json"
    robot_log = tmp_path / "robot.log"
    robot = [SARBOT, "robot", "--listen", endpoint, "--scenario", "field", "--seed", "3", "--resolution", "160x120",
             "--fast", "--victims-state", str(state)]
    station = _start([SARBOT, "station", "--connect", endpoint, "--port", "0", "--db", str(db), "--token", "test-token-1"],
                     tmp_path / "station.log", tmp_path)
    lock = threading.Lock()
    states: list[tuple[float, msgs.MissionState]] = []  # (wall s, mission state) heard, both runs
    first = _start([*robot, "--time-limit", "120"], robot_log, tmp_path)
    second = watcher = None
    t0 = time.monotonic()

    def heard(m: msgs.MissionState) -> None:
        with lock:
            states.append((time.monotonic(), m))

    def index_heard() -> int:
        with lock:
            return max((m.waypoint_index for _, m in states), default=0)

    try:
        watcher = Bus("robot", connect=[endpoint])
        watcher.subscribe("mission/state", heard)
        assert wait_until(lambda: (index_heard() >= 1 and len(_stored(db)) >= 2) or first.poll() is not None, 500), \
            robot_log.read_text()[-2000:]
        assert first.poll() is None, "the first run ended before it was killed: " + robot_log.read_text()[-2000:]
        first.send_signal(signal.SIGKILL)  # mid-mission, mid-write perhaps
        first.wait(10)
        time.sleep(1.0)  # what was on the way reaches the station
        watcher.close()
        watcher = None
        before_kill = index_heard()
        _, kept = read_progress(beside(state))  # the files a SIGKILL left open
        _, victims = read_state(state)
        before = _stored(db)
        with lock:
            states.clear()

        watcher = Bus("robot", connect=[endpoint])
        watcher.subscribe("mission/state", heard)
        t_restart = time.monotonic()
        second = _start([*robot, "--time-limit", "25", "--linger", "3", "--report", str(report)], robot_log, tmp_path)
        assert second.wait(600) == 0, robot_log.read_text()[-3000:]
    finally:
        if watcher is not None:
            watcher.close()
        for p in (first, second):
            if p is not None and p.poll() is None:
                p.kill()
        stop(station)
    after = _stored(db)
    rep = json.loads(report.read_text())
    log = robot_log.read_text()
    with lock:
        heard_after = list(states)
    resumed = [(t, m) for t, m in heard_after if m.status.startswith("resumed at waypoint")]
    print(f"killed {t_restart - t0:.0f} s after the start at waypoint index {before_kill} heard ({kept.index} kept, "
          f"{kept.reached} reached, given up {kept.skipped}, {len(kept.cells)} map cells); victims kept "
          f"{[t.id for t in victims.tracks]} (next id {victims.next_id}); after the restart the first mission state "
          f"{heard_after[0][0] - t_restart:.1f} s after the start, 'resumed' "
          f"{(resumed[0][0] - t_restart) if resumed else float('nan'):.1f} s after; indices "
          f"{sorted({m.waypoint_index for _, m in heard_after})}; report navigation_state {rep.get('navigation_state')}, "
          f"waypoints_reached_robot {rep['waypoints_reached_robot']}; station {sorted(before)} -> {sorted(after)}; "
          f"{time.monotonic() - t0:.0f} s in all")

    ids_after = sorted(after)
    new_near_kept = [v for v in set(after) - {t.id for t in victims.tracks}
                     if any(math.hypot(after[v]["east_m"] - after[k]["east_m"], after[v]["north_m"] - after[k]["north_m"])
                            <= Config().victims.track.gate_m for k in {t.id for t in victims.tracks} if k in after)]
    record("robot-kill", group="processes", fault="robot process SIGKILLed after a waypoint, started again", injected=1,
           completed=rep["stopped_reason"] in ("time limit", "all waypoints done"),
           lost=len(set(before) - set(ids_after)), doubled=len(new_near_kept),
           safe_stop="- (the process is gone: the simulated base stops with it)",
           recover=(f"resumed at waypoint {kept.index + 1}/{len(kept.waypoints)} {resumed[0][0] - t_restart:.1f} s after "
                    f"its start" if resumed else "did not say it resumed"),
           test="tests/launch/test_robot_resume.py")
    # the file a SIGKILL left holds what the robot had said, or later (it writes before it publishes)
    assert kept.index >= before_kill >= 1 and kept.waypoints and len(kept.cells) > 0

    # restarted: it does not go back; it says where it resumed, and its report counts the earlier waypoints
    assert heard_after and all(m.waypoint_index >= kept.index for _, m in heard_after), \
        [(m.waypoint_index, m.status) for _, m in heard_after[:10]]
    assert resumed and resumed[0][1].status == f"resumed at waypoint {kept.index + 1}/{len(kept.waypoints)}"
    assert f"navigation node: resumed at waypoint {kept.index + 1}/{len(kept.waypoints)}" in log
    nav = rep["navigation_state"]
    assert (nav["resumed_at_waypoint"], nav["reached_before"], nav["start"], nav["error"]) == (kept.index, kept.reached, 2, "")
    assert rep["waypoints_reached_robot"] >= kept.reached and rep["waypoints_total"] == len(kept.waypoints)

    # the victims keep their ids, none doubled: the station holds every victim once, the kept ones with
    # their first sighting, new ones above the kept ids and away from every kept victim
    ids = {t.id for t in victims.tracks}
    assert set(before) <= ids
    for v in ids:
        assert v in after and after[v]["first_seen_ns"] == next(t for t in victims.tracks if t.id == v).stamps[0]
    gate = Config().victims.track.gate_m
    for v in set(after) - ids:
        assert v >= victims.next_id
        assert min(math.hypot(after[v]["east_m"] - after[k]["east_m"], after[v]["north_m"] - after[k]["north_m"])
                   for k in ids) > gate, v
    assert sorted(r["victim_id"] for r in rep["victim_reports"]) == sorted(after)


def test_a_broken_navigation_state_is_said_in_one_line_and_kept_aside(tmp_path):
    import io

    from sarbot.launch.robot import open_navigation_state
    from sarbot.mission import MissionSpec

    victims = tmp_path / "robot-victims.db"
    beside(victims).write_text("not a database\n" * 300)
    log = io.StringIO()
    st = open_navigation_state(MissionSpec("field", 3), Config(), str(victims), log=log)
    try:
        line = log.getvalue()
        assert len(line.strip().splitlines()) == 1 and "Traceback" not in line
        assert f"{beside(victims)} is not a usable sarbot navigation state (not readable: file is not a database)" in line
        assert "starting afresh" in line and st.held is None and Path(f"{beside(victims)}.broken").is_file()
    finally:
        st.close()
    assert open_navigation_state(MissionSpec("field", 3), Config(), "", log=log) is None


def test_a_navigation_state_another_robot_holds_stops_the_robot_with_one_line(tmp_path, capsys):
    from sarbot.cli import main
    from sarbot.navigation.progress import NavigationState

    victims = tmp_path / "robot-victims.db"
    held = NavigationState(beside(victims), {})
    try:
        assert main(["robot", "--listen", "tcp/127.0.0.1:1", "--victims-state", str(victims)]) == 2
    finally:
        held.close()
    err = capsys.readouterr().err.strip().splitlines()
    assert "Traceback" not in "\n".join(err) and len([e for e in err if "error" in e.lower() or "in use" in e]) == 1
    assert f"navigation state {beside(victims)} is in use by another robot process" in err[-1]
