"""The station's store on a full disk and killed mid-write: the reports kept in memory, shown, written
later each once, nothing lost; the file consistent after a SIGKILL.

Two full disks: SQLite's own (``PRAGMA max_page_count``, in this process, with the store's clock
stepped by hand) and the operating system's (``RLIMIT_FSIZE`` in a child process with SIGXFSZ ignored:
writes past the limit fail with EFBIG, which SQLite reports as a disk I/O error; the child raises its
limit again and the store's retry timer writes everything)."""

from __future__ import annotations

import json
import logging
import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from sarbot import msgs
from sarbot.station.store import VictimStore
from tests.fault_rows import record

REPO = Path(__file__).resolve().parents[2]


def report(vid: int, t: int, snapshot: bytes = b"jpg") -> msgs.VictimReport:
    return msgs.VictimReport(stamp_ns=t, victim_id=vid, kind="head-left", east_m=float(vid), north_m=t / 1e9,
                             lat_deg=50.8, lon_deg=4.4, confidence=0.5, first_seen_ns=0, last_seen_ns=t, sightings=t,
                             snapshot=snapshot)


def _fill(store: VictimStore) -> None:
    pages = store._db.execute("PRAGMA page_count").fetchone()[0]
    store._db.execute(f"PRAGMA max_page_count = {pages}")  # SQLite's own "disk full" from here on


def test_a_full_disk_keeps_the_reports_in_memory_and_writes_them_later_once_each(tmp_path, caplog):
    path = tmp_path / "station.db"
    now = [0.0]
    store = VictimStore(path, clock=lambda: now[0], retry_timer=False)
    for vid in range(3):
        assert store.upsert("robot", report(vid, 1), 10)
    store.decide("robot", 0, "confirmed", 11)
    _fill(store)
    big = bytes(20_000)  # a snapshot needs pages the file may not take
    with caplog.at_level(logging.WARNING, logger="sarbot.station"):
        assert store.upsert("robot", report(3, 2, big), 20)  # taken: in memory
        assert store.status()["state"].startswith("degraded: ") and "full" in store.status()["state"]
        for vid in (1, 4, 5):
            assert store.upsert("robot", report(vid, 3, big), 30)
        assert not store.upsert("robot", report(4, 2, big), 31)  # older than the one kept in memory: not taken
        assert store.upsert("robot", report(4, 5, big), 32)  # newer: replaces it in memory
        store.decide("robot", 5, "dismissed", 33)  # a decision on a victim held in memory only
        store.put_mission("robot", "state", '{"mode": "autonomous"}', 34)
        # every read shows what is held in memory as if it were stored
        assert [(r.victim_id, r.last_seen_ns) for r in store.reports("robot")] == [(0, 1), (1, 3), (2, 1), (3, 2), (4, 5), (5, 3)]
        assert store.snapshot("robot", 4) == big and store.received("robot")[4] == 32
        assert store.decisions("robot") == {0: ("confirmed", 11), 5: ("dismissed", 33)}
        assert store.mission("robot") == {"state": '{"mode": "autonomous"}'}
        st = store.status()
        assert st["unsaved"] == 6 and st["failures"] == 1  # victims 1, 3, 4, 5, a decision, the mission state
        store._db.execute("PRAGMA max_page_count = 1073741823")  # room again
        assert store.upsert("robot", report(6, 4), 40) and store.status()["unsaved"] == 7  # not tried before the backoff's end
        now[0] += store.RETRY_S
        assert store.flush() and store.status() == {"state": "kept", "unsaved": 0, "failures": 0, "caught_up": 7,
                                                     "caught_up_s": store.RETRY_S}
    said = [r.getMessage() for r in caplog.records]
    assert len(said) == 2 and "degraded" in said[0] and "written again: 7 rows" in said[1]
    store.close()
    again = VictimStore(path)  # what the file holds
    assert [(r.victim_id, r.last_seen_ns) for r in again.reports("robot")] == [(0, 1), (1, 3), (2, 1), (3, 2), (4, 5), (5, 3), (6, 4)]
    assert again.snapshot("robot", 3) == big and again.decisions("robot") == {0: ("confirmed", 11), 5: ("dismissed", 33)}
    n = again._db.execute("SELECT COUNT(*) FROM victims").fetchone()[0]
    assert n == 7  # none doubled
    again.close()


def test_the_retry_timer_writes_them_without_another_report(tmp_path):
    store = VictimStore(tmp_path / "station.db")
    assert store.upsert("robot", report(0, 1), 1)
    _fill(store)
    assert store.upsert("robot", report(1, 1, bytes(20_000)), 2) and store.status()["unsaved"] == 1
    store._db.execute("PRAGMA max_page_count = 1073741823")
    t0 = time.monotonic()
    while store.status()["unsaved"] and time.monotonic() - t0 < 5:
        time.sleep(0.02)
    assert store.status()["state"] == "kept" and 0.4 < time.monotonic() - t0 < 2.0  # the first retry, after 0.5 s
    store.close()
    assert [r.victim_id for r in VictimStore(tmp_path / "station.db").reports("robot")] == [0, 1]


_FULL = textwrap.dedent("""
    import json, os, resource, signal, sys, time
    sys.path.insert(0, {repo!r})
    from tests.station.test_store_storage import report
    from sarbot.station.store import VictimStore
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    path = {path!r}
    store = VictimStore(path)
    for vid in range(5):
        store.upsert("robot", report(vid, 1), 1)
    limit = max(os.path.getsize(path), os.path.getsize(path + "-wal")) + 8192
    resource.setrlimit(resource.RLIMIT_FSIZE, (limit, resource.RLIM_INFINITY))  # the disk is full
    for vid in range(5, 25):
        store.upsert("robot", report(vid, 2, os.urandom(20_000)), 2)
    full = store.status()
    shown = len(store.reports("robot"))
    resource.setrlimit(resource.RLIMIT_FSIZE, (resource.RLIM_INFINITY, resource.RLIM_INFINITY))  # room again
    t0 = time.monotonic()
    while store.status()["unsaved"] and time.monotonic() - t0 < 10:
        time.sleep(0.01)
    print(json.dumps({{"full": full, "shown": shown, "after": store.status(), "flush_s": time.monotonic() - t0}}))
    store.close()
""")


@pytest.mark.faults
def test_a_file_size_limit_fails_the_writes_and_the_timer_flushes_them_when_it_is_lifted(tmp_path):
    path = tmp_path / "station.db"
    proc = subprocess.run([sys.executable, "-c", _FULL.format(repo=str(REPO), path=str(path))], capture_output=True,
                          text=True, timeout=60, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out["full"]["state"].startswith("degraded: ") and "disk I/O error" in out["full"]["state"]
    assert out["full"]["unsaved"] >= 19 and out["shown"] == 25  # kept in memory, and shown
    assert out["after"]["state"] == "kept" and out["after"]["caught_up"] == out["full"]["unsaved"]
    assert proc.stderr.count("degraded") == 1 and proc.stderr.count("written again") == 1
    store = VictimStore(path)
    got = store.reports("robot")
    store.close()
    ids = [r.victim_id for r in got]
    record("disk-full-station", group="storage", fault="station's disk full while it keeps 25 reports (file limit)",
           injected=1, completed=None, lost=len(set(range(25)) - set(ids)), doubled=len(ids) - len(set(ids)),
           safe_stop=f"- ({out['full']['unsaved']} reports kept in memory and shown, said once)",
           recover=f"written by the retry timer {out['flush_s']:.2f} s after the limit was lifted",
           test="tests/station/test_store_storage.py")
    assert ids == list(range(25)) and all(len(r.snapshot) == 20_000 for r in got[5:])
    print(f"station store: {out['full']['unsaved']} reports kept in memory, written {out['flush_s']:.2f} s after "
          f"the limit was lifted")


def test_a_station_killed_while_writing_leaves_a_consistent_file(tmp_path):
    path = tmp_path / "station.db"
    script = textwrap.dedent("""
        import os, sys
        sys.path.insert(0, {repo!r})
        from tests.station.test_store_storage import report
        from sarbot.station.store import VictimStore
        store = VictimStore({path!r})
        vid = 0
        while True:
            store.upsert("robot", report(vid, 1, os.urandom(5000)), 1)
            if vid == 20:
                print("writing", flush=True)
            vid += 1
    """).format(repo=str(REPO), path=str(path))
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, cwd=REPO)
    try:
        assert proc.stdout.readline().strip() == "writing"
        time.sleep(0.3)
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(10)
        proc.stdout.close()
    db = sqlite3.connect(path)
    assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    ids = [r[0] for r in db.execute("SELECT victim_id FROM victims ORDER BY victim_id")]
    assert len(ids) > 20 and ids == list(range(len(ids)))  # every commit whole, none after a gap
    assert all(n == 5000 for (n,) in db.execute("SELECT length(snapshot) FROM victims"))
    db.close()
