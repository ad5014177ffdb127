"""Robot and station as two processes on a loopback Zenoh link: the station is killed mid-mission and
restarted; the robot finishes its mission and the restarted station holds every victim report, once."""

from __future__ import annotations

import json
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.fault_rows import record
from tests.launch.helpers import free_port, stop


SARBOT = str(Path(sys.executable).with_name("sarbot"))


def _stored(db: Path) -> list[tuple]:
    if not db.exists():
        return []
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=5)
    try:
        return con.execute("SELECT victim_id, east_m, north_m, last_seen_ns FROM victims ORDER BY victim_id").fetchall()
    except sqlite3.OperationalError:  # the station has not made its table yet
        return []
    finally:
        con.close()


def _station(endpoint: str, db: Path, log: Path) -> subprocess.Popen:
    with log.open("ab") as out:  # the child keeps its own copy of the descriptor
        return subprocess.Popen([SARBOT, "station", "--connect", endpoint, "--port", "0", "--db", str(db),
                                 "--token", "test-token-1"], stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)


@pytest.mark.faults
def test_station_killed_and_restarted_gets_every_report(tmp_path):
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    db, report = tmp_path / "station.db", tmp_path / "mission.json"
    with (tmp_path / "robot.log").open("wb") as out:
        robot = subprocess.Popen([SARBOT, "robot", "--listen", endpoint, "--scenario", "field", "--seed", "3",
                                  "--resolution", "320x240", "--time-limit", "30", "--fast", "--linger", "4",
                                  "--report", str(report)], stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                 cwd=tmp_path)  # its victims state (mission.victims_state_path) there, not the repo's
    station = _station(endpoint, db, tmp_path / "station.log")
    try:
        deadline = time.monotonic() + 600
        while not _stored(db) and robot.poll() is None and time.monotonic() < deadline:
            time.sleep(0.5)
        first = _stored(db)
        assert first, "the station got no victim report before the robot finished: " + (tmp_path / "robot.log").read_text()[-2000:]
        station.send_signal(signal.SIGKILL)  # the station crashes mid-mission
        station.wait(10)
        time.sleep(2.0)
        assert robot.poll() is None, "the mission ended before the station could be restarted"
        station = _station(endpoint, db, tmp_path / "station.log")  # ... and comes back
        assert robot.wait(700) == 0, (tmp_path / "robot.log").read_text()[-3000:]
    finally:
        if robot.poll() is None:
            robot.kill()
        stop(station)
    sent = json.loads(report.read_text())["victim_reports"]
    stored = _stored(db)
    ids = [r[0] for r in stored]
    record("station-kill", group="processes", fault="station SIGKILLed mid-mission, started again 2 s later", injected=1,
           completed=True, lost=len({r["victim_id"] for r in sent} - set(ids)), doubled=len(ids) - len(set(ids)),
           safe_stop="- (the robot drove on: autonomous)",
           recover=f"{len(set(ids))} of {len(sent)} reports held at the end ({len(first)} before the kill)",
           test="tests/launch/test_robot_station.py")
    assert [r[0] for r in stored] == [r["victim_id"] for r in sent], (stored, sent)  # every report, none twice
    for (vid, east, north, _), r in zip(stored, sent):
        assert abs(east - r["east_m"]) < 1e-3 and abs(north - r["north_m"]) < 1e-3  # the final, refined positions
    assert len(first) <= len(stored)
