"""The victims tracker kept on disk (sarbot.victims.state): a round trip that a resumed tracker cannot
tell from the one that never stopped, files that are not a state or another mission's, a SIGKILL at
any moment of a write, a disk that fills up while the robot runs."""

from __future__ import annotations

import os
import random
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from sarbot.navigation.geodesy import LocalFrame
from sarbot.victims.state import StateError, VictimsState, mission_identity, read_state
from sarbot.victims.track import VictimTracker

DATUM = (50.844, 4.396, 0.0)
MISSION = mission_identity("robot", DATUM, "field", 3)
NS = 100_000_000  # 0.1 s a frame


def observations(k: int) -> list[tuple]:
    """Frame k's observations (east m, north m, kind, sigma m): victim A near (5, 2) in every frame, B near
    (12, -3) from frame 4 on, in frames 10–12 a second look at A 2.2 m off (confirmed, then merged
    into A's report), every 7th frame a one-off false detection far away (a track never confirmed)."""
    rng = np.random.default_rng(k)
    obs = [(5 + rng.normal(0, 0.2), 2 + rng.normal(0, 0.2), "head-left", 0.3)]
    if k >= 4:
        obs.append((12 + rng.normal(0, 0.3), -3 + rng.normal(0, 0.3), "upper-body" if k % 3 else "other-pose", 0.5))
    if 10 <= k <= 12:
        obs.append((7.2, 2.0, "head-left", 0.3))
    if k % 7 == 3:
        obs.append((30 + k, 30, "other-pose", 1.0))
    return obs


def snapshots(tracker: VictimTracker, fn: int) -> dict[int, bytes]:
    """A stand-in JPEG per track at frame ``fn`` (a new one each frame, as when the victim is in view)."""
    return {t.id: bytes([t.id % 256]) * (200 + fn) for t in tracker.tracks}


def run(tracker: VictimTracker, frames, state: VictimsState | None = None):
    """Feed frames ``frames`` (frame numbers, as of :func:`observations`) with stamps 0.1 s apart, saving
    each one when ``state``; the reports made, frame by frame."""
    out = []
    for fn in frames:
        new = tracker.update(fn, observations(fn), fn * NS)
        out.append((new, tracker.refined))
        if state is not None:
            assert state.save(tracker, fn + 1, fn * NS, snapshots(tracker, fn))
    return out


def tracker() -> VictimTracker:
    return VictimTracker(LocalFrame(*DATUM), k=3, n=5, gate_m=1.5)


def test_a_resumed_tracker_goes_on_as_the_one_that_never_stopped(tmp_path):
    path = tmp_path / "victims.db"
    a = tracker()
    state = VictimsState(path, MISSION)
    assert state.saved.tracks == [] and state.saved.runs == 1 and state.saved.offset_ns == 0
    run(a, range(20), state)
    state.close()

    again = VictimsState(path, MISSION)
    s = again.saved
    assert s.runs == 2 and s.frame_no == 20 and s.clock_ns == 19 * NS and s.offset_ns == 19 * NS + 1
    assert [t.id for t in s.tracks] == [t.id for t in a.tracks if t.reported] == [0, 2]  # A and B (1: the false one, not kept)
    assert s.next_id == a.next_id > 2
    for kept, live in zip(s.tracks, [t for t in a.tracks if t.reported]):
        assert (kept.east, kept.north, kept.sigma, kept.kinds, kept.hits, kept.stamps) == \
               (live.east, live.north, live.sigma, live.kinds, live.hits, live.stamps)  # float64 both ways
    assert len(s.tracks[0].east) == 23  # 20 own sightings and the 3 of the second look merged in at frame 12
    assert s.snapshots == {0: bytes([0]) * 219, 2: bytes([2]) * 219}
    b = tracker()
    b.resume(s.tracks, s.next_id)
    assert b.reports == a.reports
    # both go on with the same frames: the same reports, refinements and new ids, frame by frame
    assert s.frame_no == 20
    assert run(b, range(20, 40), again) == run(a, range(20, 40))
    again.close()
    assert read_state(path)[1].frame_no == 40


def test_another_missions_file_is_refused_and_fresh_sets_it_aside(tmp_path):
    path = tmp_path / "victims.db"
    a = tracker()
    state = VictimsState(path, MISSION)
    run(a, range(8), state)
    state.close()
    with pytest.raises(StateError) as err:
        VictimsState(path, mission_identity("robot", DATUM, "field", 4))
    text = str(err.value)
    assert "\n" not in text and str(path) in text and "field seed 3" in text and "field seed 4" in text and "--fresh" in text

    fresh = VictimsState(path, mission_identity("robot", DATUM, "field", 4), fresh=True)
    assert fresh.kept_aside == tmp_path / "victims.db.old" and fresh.saved.tracks == []
    assert fresh.saved.next_id == a.next_id  # ids go on above the old mission's: no station takes a new victim for an old one
    fresh.close()
    _, old = read_state(tmp_path / "victims.db.old")
    assert [t.id for t in old.tracks] == [0, 2]
    mission, new = read_state(path)
    assert mission["seed"] == 4 and new.tracks == [] and new.next_id == a.next_id


@pytest.mark.parametrize("make, expect", [
    (lambda p: p.write_bytes(b"victims: 0, 1\n" * 100), "not a readable sarbot victims state (file is not a database)"),
    (lambda p: _station_store(p), "another SQLite database, not a sarbot victims state"),
    (lambda p: _other_version(p), "schema version 7"),
    (lambda p: _truncated(p), "victims state"),
])
def test_a_file_that_is_no_state_gives_one_line_naming_it(tmp_path, make, expect):
    path = tmp_path / "victims.db"
    make(path)
    with pytest.raises(StateError) as err:
        VictimsState(path, MISSION)
    assert expect in str(err.value) and str(path) in str(err.value) and "\n" not in str(err.value)


def _station_store(path: Path) -> None:
    from sarbot.station.store import VictimStore

    VictimStore(path).close()


def _other_version(path: Path) -> None:
    VictimsState(path, MISSION).close()
    con = sqlite3.connect(path)
    con.execute("PRAGMA user_version = 7")
    con.close()


def _truncated(path: Path) -> None:
    state = VictimsState(path, MISSION)
    run(tracker(), range(60), state)
    state.close()
    data = path.read_bytes()
    assert len(data) > 4 * 4096
    path.write_bytes(data[: len(data) // 2])


def test_a_second_robot_process_on_the_file_is_refused(tmp_path):
    path = tmp_path / "victims.db"
    held = VictimsState(path, MISSION)
    try:
        with pytest.raises(StateError, match="in use by another robot process"):
            VictimsState(path, MISSION)
        with pytest.raises(StateError, match="in use by another robot process"):
            VictimsState(path, MISSION, fresh=True)  # nor set aside under it
        assert not (tmp_path / "victims.db.old").exists()
    finally:
        held.close()
    VictimsState(path, MISSION).close()  # free again


_WRITER = textwrap.dedent("""
    import sys
    sys.path.insert(0, {repo!r})
    from tests.victims.test_state import MISSION, run, tracker
    from sarbot.victims.state import VictimsState
    state = VictimsState(sys.argv[1], MISSION)
    t = tracker()
    run(t, range(3), state)
    print("ready", flush=True)
    run(t, range(3, 10 ** 6), state)
""")


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_sigkill_at_any_moment_leaves_the_last_committed_update(tmp_path, seed):
    """A process writes the state frame after frame (each update a transaction of a few pages) and is
    killed at a random moment: the file opens, holds whole updates only and is exactly what the first
    ``frame_no`` frames give."""
    path = tmp_path / "victims.db"
    repo = str(Path(__file__).resolve().parents[2])
    with subprocess.Popen([sys.executable, "-c", _WRITER.format(repo=repo), str(path)], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True) as child:
        try:
            assert child.stdout.readline().strip() == "ready", child.stderr.read()
            time.sleep(random.Random(seed).uniform(0.2, 1.5))
        finally:
            os.kill(child.pid, signal.SIGKILL)
            child.wait(10)
    assert Path(f"{path}-wal").exists()  # killed with its log not folded in: the next open recovers it
    _, s = read_state(path)
    assert s.frame_no > 3
    ref = tracker()
    run(ref, range(s.frame_no))
    kept = [t for t in ref.tracks if t.reported]
    assert [(t.id, t.east, t.hits, t.stamps) for t in s.tracks] == [(t.id, t.east, t.hits, t.stamps) for t in kept]
    assert s.clock_ns == (s.frame_no - 1) * NS
    assert s.snapshots == {t.id: snapshots(ref, s.frame_no - 1)[t.id] for t in kept}


def test_a_full_disk_degrades_the_writes_and_they_catch_up_once_there_is_room(tmp_path):
    path = tmp_path / "victims.db"
    a = tracker()
    now = [0.0]  # the state's clock (s), for its backoff
    state = VictimsState(path, MISSION, clock=lambda: now[0])
    run(a, range(10), state)
    pages = state._db.execute("PRAGMA page_count").fetchone()[0]
    state._db.execute(f"PRAGMA max_page_count = {pages}")  # SQLite's own "disk full" from here on
    for fn in range(10, 40):
        a.update(fn, observations(fn), fn * NS)
        ok = state.save(a, fn + 1, fn * NS, {t.id: bytes(3000) for t in a.tracks})
        if not ok:
            break
    assert not ok and "full" in state.error and str(path) in state.error
    state._db.execute("PRAGMA max_page_count = 1073741823")  # room again
    fn += 1
    a.update(fn, observations(fn), fn * NS)
    assert not state.save(a, fn + 1, fn * NS, {}) and state.failures == 1  # not tried before the backoff's end
    now[0] += state.RETRY_S
    for fn in range(fn + 1, fn + 3):
        a.update(fn, observations(fn), fn * NS)
        assert state.save(a, fn + 1, fn * NS, {})
    assert state.error == ""
    state.close()
    _, s = read_state(path)
    assert [(t.id, t.east, t.hits) for t in s.tracks] == [(t.id, t.east, t.hits) for t in a.tracks if t.reported]
    assert s.frame_no == fn + 1
