"""The station's victim reports in SQLite: they survive a crash or restart of the station or the robot.

One row per (robot, victim): a later report of the same victim (refined as the robot nears) replaces
the row only if it is newer (``last_seen_ns``, then ``stamp_ns``), so reports arriving again after a
reconnection neither double nor roll back a victim. Writes are committed at once (WAL, synchronous
FULL): a report the station has acknowledged is on disk.

The operator's decision on each victim (``confirmed`` or ``dismissed``, and when) is a row of its own
(``decisions``), so a refined report never undoes it; the mission's last state, the waypoints the
operator sent last and the operator's switches (mode, e-stop, fusion) are kept per robot
(``mission``), so a restarted station shows them again and keeps an e-stop latched.

A write that fails (a full disk: SQLite's "database or disk is full", or a disk I/O error) loses
nothing and raises nothing: what it was to write is kept in memory (the newest report of each victim,
the latest decision and mission piece), every read shows it as if it were stored, and it is written
in one transaction, each once, when a write goes through again: tried again at the next write and
by a timer, after :attr:`VictimStore.RETRY_S`, doubled at each failure up to
:attr:`VictimStore.RETRY_MAX_S`. The store says so once on stderr (the ``sarbot.station`` log) when
it fails and once when it has caught up, and in :meth:`VictimStore.status`. A SIGKILL at any moment
leaves the file as after its last commit (WAL); what was kept in memory only is lost with the
process, but the station asks the robot for every report again when it starts.
"""

from __future__ import annotations

import logging
import sqlite3
import threading
import time
from pathlib import Path

from sarbot import msgs

log = logging.getLogger("sarbot.station")

_SCHEMA = """
CREATE TABLE IF NOT EXISTS victims (
    robot TEXT NOT NULL,
    victim_id INTEGER NOT NULL,
    stamp_ns INTEGER NOT NULL,
    kind TEXT NOT NULL,
    east_m REAL NOT NULL,
    north_m REAL NOT NULL,
    lat_deg REAL NOT NULL,
    lon_deg REAL NOT NULL,
    confidence REAL NOT NULL,
    first_seen_ns INTEGER NOT NULL,
    last_seen_ns INTEGER NOT NULL,
    sightings INTEGER NOT NULL,
    position_sigma_m REAL,
    snapshot BLOB NOT NULL,
    received_ns INTEGER NOT NULL,
    PRIMARY KEY (robot, victim_id)
);
CREATE TABLE IF NOT EXISTS decisions (
    robot TEXT NOT NULL,
    victim_id INTEGER NOT NULL,
    decision TEXT NOT NULL CHECK (decision IN ('confirmed', 'dismissed')),
    decided_ns INTEGER NOT NULL,
    PRIMARY KEY (robot, victim_id)
);
CREATE TABLE IF NOT EXISTS mission (
    robot TEXT NOT NULL,
    key TEXT NOT NULL,
    value TEXT NOT NULL,
    updated_ns INTEGER NOT NULL,
    PRIMARY KEY (robot, key)
);
"""

DECISIONS = ("confirmed", "dismissed")

_FIELDS = ("stamp_ns", "kind", "east_m", "north_m", "lat_deg", "lon_deg", "confidence", "first_seen_ns", "last_seen_ns",
           "sightings", "position_sigma_m", "snapshot")


class StoreError(ValueError):
    """A store file that cannot be opened as one (not SQLite, or another schema)."""


class VictimStore:
    """Victim reports per robot in the SQLite file at ``path`` (``":memory:"`` for tests); see the module
    for a full disk. ``clock`` (s, monotonic) times the retries; ``retry_timer`` False leaves the
    retries to the next write and :meth:`flush` (tests)."""

    RETRY_S = 0.5
    RETRY_MAX_S = 8.0

    def __init__(self, path: str | Path, *, clock=time.monotonic, retry_timer: bool = True):
        self.path = str(path)
        if self.path != ":memory:":
            Path(self.path).parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.RLock()
        self._clock = clock
        self._retry_timer = retry_timer
        self._timer: threading.Timer | None = None
        self._pending: dict[tuple, tuple] = {}  # ("victim"|"decision"|"mission", robot, id or key) -> what to write
        self._backoff_s = 0.0
        self._next_try = 0.0
        self._closed = False
        self.error = ""  # the last failed write ("" when the file is up to date)
        self.failures = 0  # failed writes since the last one that went through
        self.caught_up = 0  # rows written from memory after a failure
        self.caught_up_s: float | None = None  # from the first failure to the write that took everything (s)
        self._failed_at: float | None = None
        try:
            self._db = sqlite3.connect(self.path, check_same_thread=False, isolation_level=None)
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=FULL")
            self._db.executescript(_SCHEMA)
        except sqlite3.DatabaseError as err:
            raise StoreError(f"{self.path} is not a sarbot station store: {err}") from None

    # -- writing, with what a full disk keeps in memory ----------------------------------------------
    def _write_row(self, key: tuple, value: tuple) -> None:
        kind, robot, ident = key
        if kind == "victim":
            report, received_ns = value
            self._db.execute(
                f"INSERT INTO victims (robot, victim_id, {', '.join(_FIELDS)}, received_ns) "
                f"VALUES (?, ?, {', '.join('?' * len(_FIELDS))}, ?) "
                "ON CONFLICT (robot, victim_id) DO UPDATE SET "
                + ", ".join(f"{f} = excluded.{f}" for f in _FIELDS) + ", received_ns = excluded.received_ns "
                "WHERE (excluded.last_seen_ns, excluded.stamp_ns) > (victims.last_seen_ns, victims.stamp_ns)",
                [robot, ident, *[getattr(report, f) for f in _FIELDS], int(received_ns)])
        elif kind == "decision":
            decision, decided_ns = value
            if decision is None:
                self._db.execute("DELETE FROM decisions WHERE robot = ? AND victim_id = ?", [robot, ident])
            else:
                self._db.execute("INSERT INTO decisions (robot, victim_id, decision, decided_ns) VALUES (?, ?, ?, ?) "
                                 "ON CONFLICT (robot, victim_id) DO UPDATE SET decision = excluded.decision, "
                                 "decided_ns = excluded.decided_ns", [robot, ident, decision, int(decided_ns)])
        else:
            text, updated_ns = value
            self._db.execute("INSERT INTO mission (robot, key, value, updated_ns) VALUES (?, ?, ?, ?) "
                             "ON CONFLICT (robot, key) DO UPDATE SET value = excluded.value, updated_ns = excluded.updated_ns",
                             [robot, ident, text, int(updated_ns)])

    def _put(self, key: tuple, value: tuple) -> None:
        """Keep ``value`` for ``key`` (replacing what was kept) and write everything kept (under the lock)."""
        self._pending[key] = value
        if not self.error or self._clock() >= self._next_try:
            self._flush()

    def _flush(self) -> bool:
        """Write everything kept in memory in one transaction (under the lock); False when it failed."""
        if not self._pending or self._closed:
            return not self._pending
        items = list(self._pending.items())
        db = self._db
        try:
            if db.in_transaction:
                db.execute("ROLLBACK")
            db.execute("BEGIN IMMEDIATE")
            for key, value in items:
                self._write_row(key, value)
            db.execute("COMMIT")
        except sqlite3.Error as err:
            try:
                if db.in_transaction:
                    db.execute("ROLLBACK")
            except sqlite3.Error:
                pass  # tried again before the next transaction
            self._failed(err)
            return False
        for key, value in items:
            if self._pending.get(key) is value:
                del self._pending[key]
        if self.error:
            self.caught_up += len(items)
            self.caught_up_s = self._clock() - self._failed_at
            log.warning("station: store %s written again: %d rows kept in memory since %.1f s went to disk",
                        self.path, len(items), self.caught_up_s)
        self.error, self.failures, self._backoff_s, self._failed_at = "", 0, 0.0, None
        return True

    def _failed(self, err: sqlite3.Error) -> None:
        if not self.error:
            self._failed_at = self._clock()
            log.warning("station: degraded: store %s cannot be written (%s); the victim reports are kept in memory "
                        "and written when it can be again", self.path, err)
        self.error = f"{self.path}: {err}"
        self.failures += 1
        self._backoff_s = min(self.RETRY_MAX_S, self._backoff_s * 2 if self._backoff_s else self.RETRY_S)
        self._next_try = self._clock() + self._backoff_s
        if self._retry_timer and self._timer is None:
            self._timer = threading.Timer(self._backoff_s, self._retry)
            self._timer.daemon = True
            self._timer.start()

    def _retry(self) -> None:
        with self._lock:
            self._timer = None
            if not self._closed and self._pending and self._clock() >= self._next_try - 1e-3:
                self._flush()
            elif not self._closed and self._pending and self._retry_timer:
                self._timer = threading.Timer(max(0.01, self._next_try - self._clock()), self._retry)
                self._timer.daemon = True
                self._timer.start()

    def flush(self) -> bool:
        """Try now to write what is kept in memory; True when nothing is left in memory only."""
        with self._lock:
            return self._flush()

    def status(self) -> dict:
        """``state`` ("kept", or "degraded: why"), rows kept in memory only, failures, rows caught up."""
        with self._lock:
            return {"state": f"degraded: {self.error}" if self.error else "kept", "unsaved": len(self._pending),
                    "failures": self.failures, "caught_up": self.caught_up, "caught_up_s": self.caught_up_s}

    def _pending_of(self, kind: str, robot: str) -> dict:
        return {k[2]: v for k, v in self._pending.items() if k[0] == kind and k[1] == robot}

    # -- the store ---------------------------------------------------------------------------------
    def upsert(self, robot: str, report: msgs.VictimReport, received_ns: int) -> bool:
        """Store ``report`` unless a newer one of the same victim is there; True if it was stored (on
        disk, or in memory while the disk is full)."""
        with self._lock:
            key = ("victim", robot, report.victim_id)
            kept = self._pending.get(key)
            if kept is not None:
                held = (kept[0].last_seen_ns, kept[0].stamp_ns)
            else:
                held = self._db.execute("SELECT last_seen_ns, stamp_ns FROM victims WHERE robot = ? AND victim_id = ?",
                                        [robot, report.victim_id]).fetchone()
            if held is not None and (report.last_seen_ns, report.stamp_ns) <= tuple(held):
                return False
            self._put(key, (report, int(received_ns)))
            return True

    def reports(self, robot: str) -> list[msgs.VictimReport]:
        """Every stored report of ``robot``, by victim id."""
        with self._lock:
            rows = self._db.execute(f"SELECT victim_id, {', '.join(_FIELDS)} FROM victims WHERE robot = ? ORDER BY victim_id",
                                    [robot]).fetchall()
            kept = self._pending_of("victim", robot)
        out = {r[0]: msgs.VictimReport(victim_id=r[0], **dict(zip(_FIELDS, r[1:]))) for r in rows}
        out.update({vid: rep for vid, (rep, _) in kept.items()})
        return [out[v] for v in sorted(out)]

    def snapshot(self, robot: str, victim_id: int) -> bytes | None:
        """The stored JPEG snapshot of one victim (None: no such victim; b"": none sent)."""
        with self._lock:
            kept = self._pending.get(("victim", robot, victim_id))
            if kept is not None:
                return kept[0].snapshot
            row = self._db.execute("SELECT snapshot FROM victims WHERE robot = ? AND victim_id = ?", [robot, victim_id]).fetchone()
        return None if row is None else row[0]

    def decide(self, robot: str, victim_id: int, decision: str | None, decided_ns: int) -> None:
        """The operator's decision on a victim: ``confirmed``, ``dismissed``, or None (undecided again).
        A victim the store has no report of raises KeyError; another decision ValueError."""
        if decision is not None and decision not in DECISIONS:
            raise ValueError(f"a decision must be one of {', '.join(DECISIONS)} (or none), got {decision!r}")
        with self._lock:
            if (("victim", robot, victim_id) not in self._pending and self._db.execute(
                    "SELECT 1 FROM victims WHERE robot = ? AND victim_id = ?", [robot, victim_id]).fetchone() is None):
                raise KeyError(f"no victim {victim_id} of robot {robot}")
            self._put(("decision", robot, victim_id), (decision, int(decided_ns)))

    def decisions(self, robot: str) -> dict[int, tuple[str, int]]:
        """Each decided victim of ``robot``: victim id -> (decision, when in ns)."""
        with self._lock:
            rows = self._db.execute("SELECT victim_id, decision, decided_ns FROM decisions WHERE robot = ?", [robot]).fetchall()
            kept = self._pending_of("decision", robot)
        out = {r[0]: (r[1], r[2]) for r in rows}
        for vid, (decision, ns) in kept.items():
            if decision is None:
                out.pop(vid, None)
            else:
                out[vid] = (decision, ns)
        return out

    def received(self, robot: str) -> dict[int, int]:
        """When the station stored each victim's latest report (ns, its own clock)."""
        with self._lock:
            rows = self._db.execute("SELECT victim_id, received_ns FROM victims WHERE robot = ?", [robot]).fetchall()
            kept = self._pending_of("victim", robot)
        return {**dict(rows), **{vid: ns for vid, (_, ns) in kept.items()}}

    def put_mission(self, robot: str, key: str, value: str, updated_ns: int) -> None:
        """Keep one piece of the mission (``key``: e.g. ``state``, ``waypoints``, ``control``) as text (JSON)."""
        with self._lock:
            self._put(("mission", robot, key), (value, int(updated_ns)))

    def mission(self, robot: str) -> dict[str, str]:
        """Every kept piece of the mission of ``robot``: key -> text."""
        with self._lock:
            rows = self._db.execute("SELECT key, value FROM mission WHERE robot = ?", [robot]).fetchall()
            kept = self._pending_of("mission", robot)
        return {**dict(rows), **{k: text for k, (text, _) in kept.items()}}

    def close(self) -> None:
        """A last try for what is kept in memory (said on stderr if it stays unwritten), then close."""
        with self._lock:
            if self._closed:
                return
            if self._timer is not None:
                self._timer.cancel()
                self._timer = None
            if self._pending and not self._flush():
                log.warning("station: store %s closed with %d rows never written (%s); the robot sends its "
                            "reports again to the next station", self.path, len(self._pending), self.error)
            self._closed = True
            self._db.close()
