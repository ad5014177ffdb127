"""Robot and station as two processes on a loopback Zenoh link: the robot is SIGKILLed mid-mission and
started again on the same mission; the station's store afterwards holds every victim reported before the
kill with its data, under its own id, the victims the restarted robot saw again refined rather than new,
and new victims under ids never used before.

The restarted simulator replays the site from the start, so a robot that forgot everything would find
the first victims again in the same order under the same ids: what tells the two apart is what the
restarted robot sends (heard on the bus here), whose every report of a kept victim goes on from its
kept sightings instead of starting again from k."""

from __future__ import annotations

import json
import math
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from sarbot.bus import Bus
from sarbot.config import Config
from sarbot.sim.scenarios import generate
from sarbot.victims.state import read_state
from tests.launch.helpers import free_port, stop, wait_until

SARBOT = str(Path(sys.executable).with_name("sarbot"))
FIELDS = ("victim_id", "kind", "east_m", "north_m", "first_seen_ns", "last_seen_ns", "sightings")


def _stored(db: Path) -> dict[int, dict]:
    """The station's victims: id -> the row's FIELDS."""
    if not db.exists():
        return {}
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=5)
    try:
        rows = con.execute(f"SELECT {', '.join(FIELDS)} FROM victims ORDER BY victim_id").fetchall()
    except sqlite3.OperationalError:  # the station has not made its table yet
        return {}
    finally:
        con.close()
    return {r[0]: dict(zip(FIELDS, r)) for r in rows}


def _start(argv: list[str], log: Path, cwd: Path) -> subprocess.Popen:
    with log.open("ab") as out:  # the child keeps its own copy of the descriptor
        return subprocess.Popen(argv, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, cwd=cwd)


def test_robot_killed_and_restarted_goes_on_with_the_same_victims(tmp_path):
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    db, state, report = tmp_path / "station.db", tmp_path / "robot-victims.db", tmp_path / "mission.json"
    robot_log = tmp_path / "robot.log"
    robot = [SARBOT, "robot", "--listen", endpoint, "--scenario", "field", "--seed", "3", "--resolution", "320x240",
             "--fast", "--victims-state", str(state)]
    station = _start([SARBOT, "station", "--connect", endpoint, "--port", "0", "--db", str(db), "--token", "test-token-1"],
                     tmp_path / "station.log", tmp_path)
    first = _start([*robot, "--time-limit", "120"], robot_log, tmp_path)
    second = None
    t0 = time.monotonic()
    try:
        assert wait_until(lambda: len(_stored(db)) >= 2 or first.poll() is not None, 500), robot_log.read_text()[-2000:]
        assert first.poll() is None, "the first run ended before it was killed: " + robot_log.read_text()[-2000:]
        first.send_signal(signal.SIGKILL)  # the robot dies mid-mission, mid-write perhaps
        first.wait(10)
        time.sleep(1.0)  # what was on the way reaches the station
        before = _stored(db)
        mission, kept = read_state(state)  # the file a SIGKILL left opens
        t_kill = time.monotonic() - t0

        heard = []  # every report the restarted robot sends
        with Bus("robot", connect=[endpoint]) as bus:
            bus.subscribe("victims/reports", heard.append)
            second = _start([*robot, "--time-limit", f"{kept.clock_ns / 1e9 + 10:.1f}", "--linger", "4",
                             "--report", str(report)], robot_log, tmp_path)
            assert second.wait(600) == 0, robot_log.read_text()[-3000:]
    finally:
        for p in (first, second):
            if p is not None and p.poll() is None:
                p.kill()
        stop(station)
    after = _stored(db)
    sent = {r["victim_id"]: r for r in json.loads(report.read_text())["victim_reports"]}
    log = robot_log.read_text()
    ids_kept = [t.id for t in kept.tracks]
    print(f"killed after {t_kill:.0f} s at mission time {kept.clock_ns / 1e9:.1f} s; station before the kill: "
          f"{sorted(before)}, kept on the robot: {ids_kept} (next id {kept.next_id}); after the restart: {sorted(after)}; "
          f"{time.monotonic() - t0:.0f} s in all")

    # the robot wrote before it published: every victim the station had is on its disk, as sent or later
    assert mission["scenario"] == "field" and mission["seed"] == 3
    assert len(before) >= 2 and set(before) <= set(ids_kept)
    by_id = {t.id: t for t in kept.tracks}
    for vid, row in before.items():
        assert len(by_id[vid].hits) >= row["sightings"] and by_id[vid].stamps[0] == row["first_seen_ns"]
    assert f"resumed {len(ids_kept)} victims (ids {', '.join(map(str, ids_kept))}; new ones from {kept.next_id})" in log

    # what the restarted robot sent: every kept victim goes on (its first sighting, at least its kept
    # sightings; a robot that forgot them would start again at k); others only under new ids
    again = [r for r in heard if r.victim_id in by_id]
    seen_again = [v for v in ids_kept if after[v]["last_seen_ns"] > kept.clock_ns]  # refined after the restart
    print(f"heard from the restarted robot: {len(heard)} reports, of kept victims {sorted({r.victim_id for r in again})}; "
          f"their sightings (kept -> sent): " + ", ".join(f"{r.victim_id}: {len(by_id[r.victim_id].hits)} -> {r.sightings}"
                                                        for r in again[:12]))
    assert set(seen_again) <= {r.victim_id for r in again} and again
    for r in again:
        t = by_id[r.victim_id]
        assert r.first_seen_ns == t.stamps[0] and r.sightings >= len(t.hits), (r.victim_id, r.sightings, len(t.hits))
    assert all(r.victim_id >= kept.next_id for r in heard if r.victim_id not in by_id)

    # every victim reported before the kill is still there under its id: the same track, the same person
    cfg = Config()
    people = [(p.index, p.x, p.y) for p in generate("field", 3, cfg.sim).people]

    def person(row):  # the person a report lies within the score's match radius of (None: a false report)
        d, i = min((math.hypot(row["east_m"] - x, row["north_m"] - y), i) for i, x, y in people)
        return i if d <= cfg.mission.match_radius_m else None

    for vid, row in before.items():
        now = after[vid]
        assert now["first_seen_ns"] == row["first_seen_ns"] and now["sightings"] >= row["sightings"]
        # the kind is the one seen most: new sightings may change it (the restarted robot drives on the map
        # it kept, so it does not see the first frames again as they were)
        assert now["kind"] == row["kind"] or now["sightings"] > row["sightings"], (row, now)
        assert person(row) is None or person(now) == person(row), (row, now)
    found = {v: person(after[v]) for v in after}
    print(f"the person of each victim after the restart: {found}")

    # the victims seen again after the restart refined their report: sightings on top of the ones kept,
    # stamps after the mission time the first run reached (the restarted simulator's clock began at 0)
    print(f"seen again after the restart: {seen_again}; sightings kept -> after: "
          + ", ".join(f"{v}: {len(by_id[v].hits)} -> {after[v]['sightings']}" for v in ids_kept))
    assert len(seen_again) >= len(ids_kept) / 2
    for v in seen_again:
        assert after[v]["sightings"] > len(by_id[v].hits)

    # new victims only under new ids, and none of them a kept victim seen again (near it, or its person)
    new = sorted(set(after) - set(ids_kept))
    assert all(v >= kept.next_id for v in new), (new, kept.next_id)
    for v in new:
        d = min(math.hypot(after[v]["east_m"] - after[k]["east_m"], after[v]["north_m"] - after[k]["north_m"]) for k in ids_kept)
        assert d > cfg.victims.track.gate_m, (v, d)
        assert found[v] is None or found[v] not in {found[k] for k in ids_kept}, (v, found)

    # the restarted robot holds them all (its report: the kept ones too) and the station has each once
    assert sorted(sent) == sorted(after)
    for vid, r in sent.items():
        assert abs(r["east_m"] - after[vid]["east_m"]) < 1e-3 and abs(r["north_m"] - after[vid]["north_m"]) < 1e-3


def _other_mission(path: Path) -> None:
    from sarbot.victims.state import VictimsState, mission_identity

    VictimsState(path, mission_identity("robot", (50.844, 4.396, 0.0), "rubble", 1)).close()


@pytest.mark.parametrize("argv, make, says", [
    (["robot", "--listen", "tcp/127.0.0.1:1"], lambda p: p.write_text("not a database\n" * 300),
     "is not a readable sarbot victims state (file is not a database)"),
    (["robot", "--listen", "tcp/127.0.0.1:1"], _other_mission,
     "holds the victims of rubble seed 1, robot robot, datum 50.844, 4.396, not of this mission (field seed 0"),
    (["run", "--port", "0"], _other_mission, "pass --fresh to start a new mission"),
    (["run", "--headless", "--fresh"], None, "a headless mission keeps no victims state"),
    (["robot", "--listen", "tcp/127.0.0.1:1", "--external", "victims", "--fresh"], None,
     "with --external victims the victims node runs in another process"),
])
def test_a_state_file_that_does_not_fit_stops_the_robot_with_one_line(tmp_path, capsys, argv, make, says):
    from sarbot.cli import main

    path = tmp_path / "victims.db"
    if make is not None:
        make(path)
    assert main([*argv, "--victims-state", str(path)]) == 2
    err = capsys.readouterr().err
    assert says in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    if make is not None:
        assert str(path) in err
