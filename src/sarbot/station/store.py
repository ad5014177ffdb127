"""The station's victim reports in SQLite: they survive a crash or restart of the station or the robot.

One row per (robot, victim): a later report of the same victim (refined as the robot nears) replaces
the row only if it is newer (``last_seen_ns``, then ``stamp_ns``), so reports arriving again after a
reconnection neither double nor roll back a victim. Writes are committed at once (WAL, synchronous
FULL): a report the station has acknowledged is on disk.

The operator's decision on each victim (``confirmed`` or ``dismissed``, and when) is a row of its own
(``decisions``), so a refined report never undoes it; the mission's last state, the waypoints the
operator sent last and the operator's switches (mode, e-stop, fusion) are kept per robot
(``mission``), so a restarted station shows them again and keeps an e-stop latched.
"""

from __future__ import annotations

import sqlite3
import threading
from pathlib import Path

from sarbot import msgs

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
    """Victim reports per robot in the SQLite file at ``path`` (``":memory:"`` for tests)."""

    def __init__(self, path: str | Path):
        self.path = str(path)
        if self.path != ":memory:":
            Path(self.path).parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        try:
            self._db = sqlite3.connect(self.path, check_same_thread=False, isolation_level=None)
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=FULL")
            self._db.executescript(_SCHEMA)
        except sqlite3.DatabaseError as err:
            raise StoreError(f"{self.path} is not a sarbot station store: {err}") from None

    def upsert(self, robot: str, report: msgs.VictimReport, received_ns: int) -> bool:
        """Store ``report`` unless a newer one of the same victim is there; True if it was stored."""
        values = [getattr(report, f) for f in _FIELDS]
        with self._lock:
            cur = self._db.execute(
                f"INSERT INTO victims (robot, victim_id, {', '.join(_FIELDS)}, received_ns) "
                f"VALUES (?, ?, {', '.join('?' * len(_FIELDS))}, ?) "
                "ON CONFLICT (robot, victim_id) DO UPDATE SET "
                + ", ".join(f"{f} = excluded.{f}" for f in _FIELDS) + ", received_ns = excluded.received_ns "
                "WHERE (excluded.last_seen_ns, excluded.stamp_ns) > (victims.last_seen_ns, victims.stamp_ns)",
                [robot, report.victim_id, *values, int(received_ns)])
            return cur.rowcount > 0

    def reports(self, robot: str) -> list[msgs.VictimReport]:
        """Every stored report of ``robot``, by victim id."""
        with self._lock:
            rows = self._db.execute(f"SELECT victim_id, {', '.join(_FIELDS)} FROM victims WHERE robot = ? ORDER BY victim_id",
                                    [robot]).fetchall()
        return [msgs.VictimReport(victim_id=r[0], **dict(zip(_FIELDS, r[1:]))) for r in rows]

    def snapshot(self, robot: str, victim_id: int) -> bytes | None:
        """The stored JPEG snapshot of one victim (None: no such victim; b"": none sent)."""
        with self._lock:
            row = self._db.execute("SELECT snapshot FROM victims WHERE robot = ? AND victim_id = ?", [robot, victim_id]).fetchone()
        return None if row is None else row[0]

    def decide(self, robot: str, victim_id: int, decision: str | None, decided_ns: int) -> None:
        """The operator's decision on a victim: ``confirmed``, ``dismissed``, or None (undecided again).
        A victim the store has no report of raises KeyError; another decision ValueError."""
        if decision is not None and decision not in DECISIONS:
            raise ValueError(f"a decision must be one of {', '.join(DECISIONS)} (or none), got {decision!r}")
        with self._lock:
            if self._db.execute("SELECT 1 FROM victims WHERE robot = ? AND victim_id = ?", [robot, victim_id]).fetchone() is None:
                raise KeyError(f"no victim {victim_id} of robot {robot}")
            if decision is None:
                self._db.execute("DELETE FROM decisions WHERE robot = ? AND victim_id = ?", [robot, victim_id])
            else:
                self._db.execute("INSERT INTO decisions (robot, victim_id, decision, decided_ns) VALUES (?, ?, ?, ?) "
                                 "ON CONFLICT (robot, victim_id) DO UPDATE SET decision = excluded.decision, "
                                 "decided_ns = excluded.decided_ns", [robot, victim_id, decision, int(decided_ns)])

    def decisions(self, robot: str) -> dict[int, tuple[str, int]]:
        """Each decided victim of ``robot``: victim id -> (decision, when in ns)."""
        with self._lock:
            rows = self._db.execute("SELECT victim_id, decision, decided_ns FROM decisions WHERE robot = ?", [robot]).fetchall()
        return {r[0]: (r[1], r[2]) for r in rows}

    def received(self, robot: str) -> dict[int, int]:
        """When the station stored each victim's latest report (ns, its own clock)."""
        with self._lock:
            rows = self._db.execute("SELECT victim_id, received_ns FROM victims WHERE robot = ?", [robot]).fetchall()
        return dict(rows)

    def put_mission(self, robot: str, key: str, value: str, updated_ns: int) -> None:
        """Keep one piece of the mission (``key``: e.g. ``state``, ``waypoints``, ``control``) as text (JSON)."""
        with self._lock:
            self._db.execute("INSERT INTO mission (robot, key, value, updated_ns) VALUES (?, ?, ?, ?) "
                             "ON CONFLICT (robot, key) DO UPDATE SET value = excluded.value, updated_ns = excluded.updated_ns",
                             [robot, key, value, int(updated_ns)])

    def mission(self, robot: str) -> dict[str, str]:
        """Every kept piece of the mission of ``robot``: key -> text."""
        with self._lock:
            rows = self._db.execute("SELECT key, value FROM mission WHERE robot = ?", [robot]).fetchall()
        return dict(rows)

    def close(self) -> None:
        with self._lock:
            self._db.close()
