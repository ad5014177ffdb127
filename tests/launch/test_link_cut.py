"""The station ↔ robot link cut for 1 s, 10 s and 60 s and flapping (a loopback TCP link the test
cuts, :class:`tests.launch.link.CuttableLink`): in autonomous mode the robot carries on with its
mission, and once the link is back the station holds every victim report the robot had, once each,
with the robot's final positions. What it measured per cut (how far the robot went during it, how
long the station took to catch up after it) is written to ``build/faults/link_cuts.json``."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from sarbot import msgs
from sarbot.bus import Bus
from tests.fault_rows import record
from tests.launch.helpers import free_port, stop, wait_until
from tests.launch.link import CuttableLink
from tests.launch.test_robot_station import _station, _stored

SARBOT = str(Path(sys.executable).with_name("sarbot"))
OUT = Path(__file__).resolve().parents[2] / "build" / "faults"
# (what, seconds down; None: flapping) in order; after each the station has CATCH_UP_S to catch up
CUTS = [("cut 1 s", 1.0), ("cut 10 s", 10.0), ("flapping: 6 × 1.5 s down, 1.5 s up", None), ("cut 60 s", 60.0)]
FLAPS = 6
CATCH_UP_S = 15.0
IN_FLIGHT_NS = 2_000_000_000  # robot time: the watcher's clock may lag the robot's by this much


@pytest.mark.faults
def test_link_cuts_lose_no_victim_report_and_the_mission_carries_on(tmp_path):
    port = free_port()
    endpoint = f"tcp/127.0.0.1:{port}"
    db = tmp_path / "station.db"
    with (tmp_path / "robot.log").open("wb") as out:  # real time: the cuts are in the robot's time too
        robot = subprocess.Popen([SARBOT, "robot", "--listen", endpoint, "--scenario", "field", "--seed", "3",
                                  "--resolution", "160x120", "--time-limit", "120", "--linger", "300"],
                                 stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, cwd=tmp_path)
    link = CuttableLink(("127.0.0.1", port))
    station = _station(link.endpoint, db, tmp_path / "station.log")
    watcher = None
    latest: dict[int, msgs.VictimReport] = {}  # the robot's side of the link: each victim's latest report
    odom: list[tuple[float, float]] = []
    clock = {"ns": None, "at": time.monotonic()}
    state = {"done": False}
    lock = threading.Lock()
    results = []

    def log_tail() -> str:
        return (tmp_path / "robot.log").read_text()[-2000:] + "\n--- station\n" + (tmp_path / "station.log").read_text()[-1500:]

    def caught_up() -> bool:
        with lock:
            want = {v: r.last_seen_ns for v, r in latest.items()}
        have = {r[0]: r[3] for r in _stored(db)}
        return all(v in have and have[v] >= t for v, t in want.items())

    def on_clock(m: msgs.Clock) -> None:
        if m.stamp_ns != clock["ns"]:
            clock["ns"], clock["at"] = m.stamp_ns, time.monotonic()

    def mission_over() -> bool:  # its navigator is done, or its clock stopped (the time limit): it lingers
        return state["done"] or robot.poll() is not None or (clock["ns"] is not None and time.monotonic() - clock["at"] > 3.0)

    try:
        watcher = Bus(connect=[endpoint])

        def on_report(m: msgs.VictimReport) -> None:
            with lock:
                old = latest.get(m.victim_id)
                if old is None or m.last_seen_ns >= old.last_seen_ns:
                    latest[m.victim_id] = m

        def on_odom(m: msgs.Odometry) -> None:
            with lock:
                odom.append((m.x_m, m.y_m))

        watcher.subscribe("victims/reports", on_report)
        watcher.subscribe("sensors/odometry", on_odom)
        watcher.subscribe("clock", on_clock)
        watcher.subscribe("mission/state", lambda m: state.__setitem__("done", state["done"] or m.done))
        assert wait_until(lambda: bool(_stored(db)) or robot.poll() is not None, 300), log_tail()
        assert robot.poll() is None and _stored(db), "no victim report reached the station before the cuts: " + log_tail()
        for what, down in CUTS:
            t_robot0, n_odom0, driving = clock["ns"], len(odom), not mission_over()
            if down is None:
                for _ in range(FLAPS):
                    link.cut()
                    time.sleep(1.5)
                    link.restore()
                    time.sleep(1.5)
            else:
                t_cut_ns = clock["ns"]
                link.cut()
                time.sleep(down)
                # by stamp, not by what was stored when: a report in flight at the cut may be stored late on a
                # loaded machine, but none seen by the robot well after the cut may reach the station
                heard = [r for r in _stored(db) if t_cut_ns is not None and r[3] > t_cut_ns + IN_FLIGHT_NS]
                assert not heard, f"{what}: the station heard the robot through a cut link: {heard} (cut at {t_cut_ns} ns)"
                link.restore()
            t_back = time.monotonic()
            robot_s = (clock["ns"] - t_robot0) / 1e9
            with lock:
                moved = math.hypot(odom[-1][0] - odom[n_odom0][0], odom[-1][1] - odom[n_odom0][1]) if len(odom) > n_odom0 else 0.0
            ok = wait_until(caught_up, CATCH_UP_S)
            results.append({"fault": what, "robot_driving": driving, "robot_time_s": round(robot_s, 1),
                            "moved_m": round(moved, 1), "victims_known": len(latest),
                            "caught_up_s": round(time.monotonic() - t_back, 1) if ok else None})
            assert ok, f"{what}: the station did not catch up within {CATCH_UP_S} s: {sorted(latest)} vs {_stored(db)}"
            assert robot.poll() is None, log_tail()
            if driving and down is not None and down >= 10:  # the robot went on without the link
                assert robot_s > 0.2 * down and moved > 1.0, (what, robot_s, moved)
        assert wait_until(mission_over, 900), "the mission did not end: " + log_tail()
        assert robot.poll() is None, "the robot stopped lingering early: " + log_tail()
        assert wait_until(caught_up, CATCH_UP_S)
        stored = _stored(db)
        with lock:
            final = [latest[k] for k in sorted(latest)]
    finally:
        if robot.poll() is None:
            stop(robot, 20)
        stop(station)
        if watcher is not None:
            watcher.close()
        link.close()
        OUT.mkdir(parents=True, exist_ok=True)
        (OUT / "link_cuts.json").write_text(json.dumps({"cuts": results, "link_connections": link.connections}, indent=1) + "\n")
    ids = [r[0] for r in stored]
    for r in results:
        record(f"link-{r['fault'].split(':')[0].replace(' ', '-')}", group="link", fault=f"station ↔ robot link: {r['fault']} (autonomous)",
               injected=FLAPS if r["fault"].startswith("flapping") else 1, completed=True,  # past mission_over()
               lost=len({x.victim_id for x in final} - set(ids)), doubled=len(ids) - len(set(ids)),
               safe_stop=f"drove on: {r['moved_m']} m in {r['robot_time_s']} s of its time" if r["robot_driving"] else "(not driving)",
               recover="-" if r["caught_up_s"] is None else f"station caught up {r['caught_up_s']} s after",
               test="tests/launch/test_link_cut.py")
    assert final, "the robot reported no victim"
    assert [r[0] for r in stored] == [r.victim_id for r in final], (stored, final)  # every report, none twice
    for (vid, east, north, _), r in zip(stored, final):
        assert abs(east - r.east_m) < 1e-3 and abs(north - r.north_m) < 1e-3  # the final, refined positions
    # the station came back over the link after each single cut (flapping at 1.5 s, Zenoh's reconnection
    # does not always make it within the 1.5 s up)
    assert link.connections >= 1 + 3
