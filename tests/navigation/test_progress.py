"""The navigation node's mission progress on disk: written whole, read back the same; a broken file is
kept aside and the robot starts afresh; another list or --fresh starts anew; a failed write is said and
the next one takes it all; the node goes on from what was kept."""

from __future__ import annotations

import math
import sqlite3

import numpy as np
import pytest

from sarbot import msgs
from sarbot.config import MissionConfig, NavigationConfig
from sarbot.navigation.progress import NavigationState, Progress, StateError, beside, read_progress
from sarbot.nodes.base import Inbox
from sarbot.nodes.navigation import NavigationNode, waypoint_list

MISSION = {"robot": "robot", "datum": [50.844, 4.396, 0.0], "scenario": "field", "seed": 3}
WPS = [(50.8438802, 4.3958897), (50.8439174, 4.3960592), (50.8440444, 4.396222)]
CELLS = {(3, -4): 3.0, (-120, 7): 1.5, (40000, -40000): 0.25}


def _progress(**kw) -> Progress:
    return Progress(**{"waypoints": WPS, "index": 2, "skipped": [0], "cells": CELLS, "cell_m": 0.25, **kw})


def _run(path, wps=WPS, progress=None, fresh=False):
    """A robot's start on ``path``: opens, begins the mission on ``wps``, writes ``progress``; what it resumed."""
    st = NavigationState(path, MISSION, fresh=fresh)
    try:
        got = st.begin(wps)
        if progress is not None:
            assert st.save(progress), st.error
        return got, st
    finally:
        st.close()


def test_what_is_written_is_read_back_and_resumed_on_the_same_list(tmp_path):
    path = tmp_path / "nav.db"
    got, _ = _run(path, progress=_progress())
    assert got is None
    mission, prog = read_progress(path)
    assert mission == MISSION
    assert (prog.waypoints, prog.index, prog.skipped, prog.cells, prog.cell_m) == (WPS, 2, [0], CELLS, 0.25)
    assert prog.reached == 1
    got, st = _run(path)
    assert got is not None and (got.index, got.skipped, got.cells, got.runs) == (2, [0], CELLS, 2) and st.resumed is got
    assert st.notice == "" and st.kept_aside is None


def test_a_file_made_but_without_a_mission_begun_is_new(tmp_path):
    path = tmp_path / "nav.db"
    NavigationState(path, MISSION).close()  # the robot died before its first waypoint list
    got, st = _run(path)
    assert got is None and st.notice == "" and not (tmp_path / "nav.db.broken").exists()


@pytest.mark.parametrize("make, why", [
    (lambda p: p.write_text("not a database\n" * 300), "not readable: file is not a database"),
    (lambda p: p.write_bytes(b""), None),  # an empty file is a new one
    (lambda p: sqlite3.connect(p).execute("CREATE TABLE t (x)").connection.commit(), "another SQLite database"),
])
def test_a_file_that_cannot_be_read_is_kept_aside_and_the_robot_starts_afresh(tmp_path, make, why):
    path = tmp_path / "nav.db"
    make(path)
    got, st = _run(path, progress=_progress(index=1, skipped=[]))
    assert got is None
    if why is None:
        assert st.notice == ""
    else:
        assert why in st.notice and "kept as" in st.notice and str(path) in st.notice
        assert len(st.notice.splitlines()) == 1 and (tmp_path / "nav.db.broken").is_file()
    assert read_progress(path)[1].index == 1


def test_damaged_contents_are_kept_aside(tmp_path):
    path = tmp_path / "nav.db"
    _run(path, progress=_progress())
    con = sqlite3.connect(path)
    con.execute("UPDATE meta SET value = '7' WHERE key = 'index'")  # beyond the list
    con.commit()
    con.close()
    got, st = _run(path)
    assert got is None and "inconsistent: waypoint 7 of 3" in st.notice
    path.unlink()
    _run(path, progress=_progress())
    con = sqlite3.connect(path)
    con.execute("UPDATE map SET keys = x'00ff'")
    con.commit()
    con.close()
    got, st = _run(path)
    assert got is None and "inconsistent map" in st.notice


def test_another_list_or_mission_or_fresh_starts_anew_and_keeps_the_old_file_aside(tmp_path):
    path = tmp_path / "nav.db"
    _run(path, progress=_progress())
    got, st = _run(path, wps=WPS[:2], progress=_progress(waypoints=WPS[:2], index=0, skipped=[]))
    assert got is None and st.kept_aside == tmp_path / "nav.db.old"
    assert read_progress(tmp_path / "nav.db.old")[1].index == 2 and read_progress(path)[1].waypoints == WPS[:2]

    other = NavigationState(path, {**MISSION, "seed": 4})
    assert other.begin(WPS[:2]) is None and other.kept_aside == tmp_path / "nav.db.old"
    other.close()

    _run(path, progress=_progress())
    got, st = _run(path, fresh=True)
    assert got is None and st.kept_aside == tmp_path / "nav.db.old" and "--fresh" in st.notice
    assert read_progress(tmp_path / "nav.db.old")[1].index == 2


def test_the_list_sent_again_in_the_same_run_starts_it_again(tmp_path):
    st = NavigationState(tmp_path / "nav.db", MISSION)
    try:
        assert st.begin(WPS) is None and st.save(_progress())
        assert st.begin(WPS) is None and st.kept_aside is None  # the same list again: the operator restarts it
    finally:
        st.close()


def test_a_second_robot_on_the_file_is_refused(tmp_path):
    path = tmp_path / "nav.db"
    first = NavigationState(path, MISSION)
    try:
        with pytest.raises(StateError, match="in use by another robot process"):
            NavigationState(path, MISSION)
        with pytest.raises(StateError, match="in use by another robot process"):
            NavigationState(path, MISSION, fresh=True)
    finally:
        first.close()
    with pytest.raises(StateError, match="does not exist"):
        NavigationState(tmp_path / "no" / "nav.db", MISSION)


def test_a_write_that_fails_is_said_and_the_next_one_takes_it_all(tmp_path):
    path = tmp_path / "nav.db"
    st = NavigationState(path, MISSION)
    try:
        st.begin(WPS)
        assert st.save(_progress(cells={}))
        pages = st._db.execute("PRAGMA page_count").fetchone()[0]
        st._db.execute(f"PRAGMA max_page_count = {pages}")  # the disk is full
        big = {(i, -i): 1.0 + (i * 7919) % 13 for i in range(200000)}
        assert not st.save(_progress(cells=big)) and "full" in st.error
        st._db.execute("PRAGMA max_page_count = 1000000")
        assert st.save(_progress(cells=big, index=3)) and st.error == ""
    finally:
        st.close()
    prog = read_progress(path)[1]
    assert prog.index == 3 and prog.cells == big


def test_beside_names_the_file_next_to_the_victims_state(tmp_path):
    assert beside(tmp_path / "robot-victims.db") == tmp_path / "robot-victims-navigation.db"
    assert beside("state") == beside("state").with_name("state-navigation.db")


# -- the node ------------------------------------------------------------------------------------
NS = msgs.NS_PER_S


def _step(node, t_s, x, y, points=None):
    box = Inbox(node.subscribes)
    box.put("localization/pose", msgs.Pose(x_m=x, y_m=y, yaw_rad=0.0, stamp_ns=int(t_s * NS)))
    if points is not None:
        box.put("perception/obstacles", msgs.ObstaclePoints(points_m=np.asarray(points, float), stamp_ns=int(t_s * NS)))
    return node.step(int(t_s * NS), box)


def test_a_restarted_node_goes_on_from_the_waypoint_it_was_driving_to_with_its_map(tmp_path, capsys):
    cfg, m = NavigationConfig(), MissionConfig(map_min_hits=1)
    wl = waypoint_list([(3.0, 0.0), (10.0, 0.0), (10.0, 8.0)], cfg)
    path = tmp_path / "nav.db"
    node = NavigationNode(wl, cfg, m, state=NavigationState(path, MISSION))
    _step(node, 0.0, 0.0, 0.0, points=[[2.0, 3.0]])  # an obstacle at (2, 3)
    _step(node, 1.0, 3.0, 0.0)  # waypoint 1 reached
    assert node.navigator.tracker.index == 1
    node.close()  # (a SIGKILL leaves the same: every write is whole)
    prog = read_progress(path)[1]
    assert prog.index == 1 and prog.cells == {(8, 12): 1.0}

    again = NavigationNode(wl, cfg, m, state=NavigationState(path, MISSION))
    try:
        assert "resumed at waypoint 2/3 (1 reached, 0 given up before; 1 map cells kept; start 2)" in capsys.readouterr().err
        g = again.navigator.planner.grid
        assert g.occupied[g.cell(2.0, 3.0)] and int(g.occupied.sum()) == 1
        state = [msg for t, msg in _step(again, 0.0, 0.0, 0.0) if t == "mission/state"][-1]
        assert state.waypoint_index == 1 and state.status == "resumed at waypoint 2/3"
        assert again.status()["resumed_at"] == 1 and again.status()["state"] == "kept"
        state = [msg for t, msg in _step(again, 1.0, 10.0, 0.0) if t == "mission/state"][-1]
        assert state.waypoint_index == 2 and state.status.startswith("to waypoint 3/3")
    finally:
        again.close()
    assert read_progress(path)[1].index == 2


def test_a_node_whose_writes_fail_says_degraded_once_and_goes_on(tmp_path, capsys):
    cfg, m = NavigationConfig(), MissionConfig(map_min_hits=1)
    st = NavigationState(tmp_path / "nav.db", MISSION)
    node = NavigationNode(waypoint_list([(3.0, 0.0), (10.0, 0.0)], cfg), cfg, m, state=st)
    try:
        _step(node, 0.0, 0.0, 0.0)
        st._db.close()
        st._db = _Failing()  # every write fails from now
        _step(node, 1.0, 3.0, 0.0)
        _step(node, 2.0, 4.0, 0.0)
        err = capsys.readouterr().err
        assert err.count("degraded, the mission progress is no longer kept on disk") == 1
        assert node.status()["state"].startswith("degraded") and node.navigator.tracker.index == 1
        st._db = None  # the disk is back: the next write makes the file again
        _step(node, 3.0, 4.5, 0.0)
        assert "written again" in capsys.readouterr().err and node.status()["state"] == "kept"
    finally:
        node.close()
    assert read_progress(tmp_path / "nav.db")[1].index == 1


class _Failing:
    """A connection whose every statement fails as a full disk does."""

    in_transaction = False

    def execute(self, *a, **k):
        raise sqlite3.OperationalError("database or disk is full")

    def close(self):
        pass


def test_headless_nodes_keep_nothing():
    node = NavigationNode(waypoint_list([(3.0, 0.0)], NavigationConfig()), NavigationConfig())
    assert node.status()["state"] == "off" and node.status()["resumed_at"] is None
    assert math.isfinite(node.period_s)
