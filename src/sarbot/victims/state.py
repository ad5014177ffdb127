"""The victims node's tracker kept on the robot's disk (SQLite), so a robot that restarts goes on with
the same victims: the same ids for the same people, new ids above the old ones, a re-sighting of a
known victim refining it rather than making a new one.

What is kept is what the tracker needs to go on (:class:`~sarbot.victims.track.VictimTracker`):
every *reported* track (its observations, ENU m at the navigation datum, range sigma m and kind;
its sightings, frame number and stamp ns; its latest JPEG snapshot), the next track id, the next
frame number and the mission clock (below). Tracks not yet confirmed are not kept: k of n frames
in a row cannot span a restart, and the robot sees them again.

One transaction per tracker update that changed a reported track (observations and sightings are
appended, never rewritten), in WAL mode with ``synchronous=FULL``: a SIGKILL or a power cut at any
moment leaves the file as it was after the last committed update. The node writes before it
publishes, so every report a station holds is on the robot's disk. The file is held with an
exclusive lock while the robot runs (a second robot process on it is refused).

The mission clock: the simulated robot's clock starts at 0 each time the process starts (a real
robot's wall clock does not go back). Its reports' stamps are its clock plus the mission time the
state had reached (``clock_ns``, the stamp of the last update kept, plus 1 ns), so a refinement after a
restart is newer than what a station holds (:class:`sarbot.station.store.VictimStore` keeps the newest).

The file belongs to one mission, ``mission`` (:func:`mission_identity`: the robot's name, the
navigation datum and, in simulation, the scenario and seed); opening it for another refuses
(:class:`StateError`, one line naming the file). ``fresh`` starts a new mission: the old file is
kept aside as ``FILE.old`` and the new one takes victim ids on above the old ones (when it was
readable), so a station that kept the old mission's reports takes the new victims for new ones.
"""

from __future__ import annotations

import json
import math
import sqlite3
import time
from dataclasses import dataclass, field
from pathlib import Path

from sarbot import statefile
from sarbot.victims.track import Track, VictimTracker

APPLICATION_ID = 0x53565354  # "SVST" in the SQLite header: a sarbot victims state
SCHEMA_VERSION = 1

_SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE tracks (id INTEGER PRIMARY KEY, snapshot BLOB NOT NULL DEFAULT x'');
CREATE TABLE observations (
    track_id INTEGER NOT NULL REFERENCES tracks (id),
    seq INTEGER NOT NULL,
    east_m REAL NOT NULL,
    north_m REAL NOT NULL,
    sigma_m REAL NOT NULL,
    kind TEXT NOT NULL,
    PRIMARY KEY (track_id, seq)
);
CREATE TABLE sightings (
    track_id INTEGER NOT NULL REFERENCES tracks (id),
    frame_no INTEGER NOT NULL,
    stamp_ns INTEGER NOT NULL,
    PRIMARY KEY (track_id, frame_no)
);
"""
_TABLES = {"meta", "tracks", "observations", "sightings"}


class StateError(ValueError):
    """A victims state file that cannot be used (not one, broken, another mission's, in use); one line naming it."""


def mission_identity(robot: str, datum: tuple[float, float, float], scenario: str | None = None,
                     seed: int | None = None) -> dict:
    """What a state file belongs to: the robot's name, the navigation datum (lat, lon in degrees, alt m:
    the ENU frame its positions are in) and, in simulation, the scenario and seed (the world its victims are in)."""
    return {"robot": robot, "datum": [float(v) for v in datum], "scenario": scenario, "seed": seed}


def describe(mission: dict) -> str:
    """A mission identity as text: ``field seed 3, robot robot, datum 50.844, 4.396``."""
    world = f"{mission.get('scenario')} seed {mission.get('seed')}, " if mission.get("scenario") is not None else ""
    datum = mission.get("datum") or []
    return f"{world}robot {mission.get('robot')}, datum " + ", ".join(f"{v:g}" for v in datum[:2])


@dataclass
class Saved:
    """A tracker's state as kept: its reported tracks (by id), the next track id, the next frame number,
    the mission time reached (ns, see the module), the JPEG snapshot of each victim and how many
    times a robot started on it (1: this is the first)."""

    tracks: list[Track] = field(default_factory=list)
    next_id: int = 0
    frame_no: int = 0
    clock_ns: int = 0
    snapshots: dict[int, bytes] = field(default_factory=dict)
    runs: int = 1

    @property
    def offset_ns(self) -> int:
        """What a resumed run adds to its own stamps: just after the mission time reached (0 when new)."""
        return self.clock_ns + 1 if self.tracks else 0


@dataclass
class _Written:
    """What the file holds of one track: its observations' count, its sightings' frames, the snapshot object."""

    n_obs: int = 0
    hits: set[int] = field(default_factory=set)
    snapshot: bytes | None = None


def _explain(path: Path, err: sqlite3.Error) -> str:
    text = str(err)
    if statefile.in_use(err):
        return f"victims state {path} is in use by another robot process ({text})"
    return f"victims state {path} is not a readable sarbot victims state ({text})"


def _read(db: sqlite3.Connection, path: Path) -> tuple[dict, Saved] | None:
    """The mission and state a file holds; None for a new (empty) file; StateError for anything else."""
    app = db.execute("PRAGMA application_id").fetchone()[0]
    tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
    if app == 0 and not tables:
        return None
    if app != APPLICATION_ID or not _TABLES <= tables:
        raise StateError(f"victims state {path} is another SQLite database, not a sarbot victims state")
    version = db.execute("PRAGMA user_version").fetchone()[0]
    if version != SCHEMA_VERSION:
        raise StateError(f"victims state {path} has schema version {version}, this sarbot reads {SCHEMA_VERSION}")
    check = db.execute("PRAGMA quick_check").fetchone()[0]
    if check != "ok":
        raise StateError(f"victims state {path} is damaged ({check})")
    meta = dict(db.execute("SELECT key, value FROM meta"))

    def bad(why: str) -> StateError:
        return StateError(f"victims state {path} is inconsistent: {why}")

    try:
        mission = json.loads(meta["mission"])
        saved = Saved(next_id=int(meta["next_id"]), frame_no=int(meta["frame_no"]), clock_ns=int(meta["clock_ns"]),
                      runs=int(meta["runs"]))
    except (KeyError, ValueError, TypeError) as err:
        raise bad(f"meta {err}") from None
    if not isinstance(mission, dict):
        raise bad("no mission")
    tracks: dict[int, Track] = {}
    for tid, snap in db.execute("SELECT id, snapshot FROM tracks ORDER BY id"):
        tracks[tid] = Track(tid, reported=True)
        if snap:
            saved.snapshots[tid] = bytes(snap)
    for tid, seq, e, n, s, kind in db.execute("SELECT track_id, seq, east_m, north_m, sigma_m, kind FROM observations "
                                              "ORDER BY track_id, seq"):
        t = tracks.get(tid)
        if t is None or seq != len(t.east):
            raise bad(f"observation {seq} of track {tid}")
        if not (all(isinstance(v, float) and math.isfinite(v) for v in (e, n, s)) and s >= 0 and isinstance(kind, str)):
            raise bad(f"observation {seq} of track {tid}: {(e, n, s, kind)!r}")
        t.east.append(e)
        t.north.append(n)
        t.sigma.append(s)
        t.kinds.append(kind)
    for tid, frame_no, stamp in db.execute("SELECT track_id, frame_no, stamp_ns FROM sightings ORDER BY track_id, frame_no"):
        t = tracks.get(tid)
        if t is None or not isinstance(stamp, int) or (t.stamps and stamp < t.stamps[-1]):
            raise bad(f"sighting {frame_no} of track {tid}")
        t.hits.append(frame_no)
        t.stamps.append(stamp)
    for t in tracks.values():
        if not t.east or not t.hits:
            raise bad(f"track {t.id} has no observation or no sighting")
        if t.id >= saved.next_id or t.hits[-1] >= saved.frame_no or t.stamps[-1] > saved.clock_ns:
            raise bad(f"track {t.id} lies beyond the next id, frame or the clock")
    saved.tracks = list(tracks.values())
    return mission, saved


class VictimsState:
    """The victims state file at ``path`` for ``mission`` (see the module); :attr:`saved` is what it held
    at start (empty when new or ``fresh``), :attr:`kept_aside` the old file's new name after ``fresh``
    (and :attr:`warning` when its ids could not be carried over), :attr:`error` the last write's
    failure ("" when the file is up to date)."""

    RETRY_S = 0.5  # after a failed write the next try waits this long, doubled at each failure up to RETRY_MAX_S
    RETRY_MAX_S = 8.0

    def __init__(self, path: str | Path, mission: dict, *, fresh: bool = False, clock=time.monotonic):
        self.path = Path(path)
        self._clock = clock
        self._backoff_s = 0.0
        self._next_try = 0.0
        self.failures = 0  # failed writes since the last one that went through
        self.retried = 0  # writes that went through after a failure (each took everything that was due)
        self.mission = json.loads(json.dumps(mission))  # as the file will give it back (lists, not tuples)
        self.kept_aside: Path | None = None
        self.warning = ""  # what ``fresh`` could not carry over
        self.error = ""
        self._written: dict[int, _Written] = {}
        self._db: sqlite3.Connection | None = None
        if not self.path.parent.is_dir():
            raise StateError(f"victims state {self.path}: directory {self.path.parent} does not exist")
        carried = 0
        if fresh and statefile.exists(self.path):
            carried = self._next_id_of_old()
            self.kept_aside = statefile.set_aside(self.path, ".old")
        try:
            self._db = statefile.connect(self.path)
            found = _read(self._db, self.path)
        except sqlite3.Error as err:
            self.close()
            raise StateError(_explain(self.path, err)) from None
        except StateError:
            self.close()
            raise
        if found is None:
            self.saved = Saved(next_id=carried, runs=1)
            self._create()
            return
        held, saved = found
        if held != self.mission:
            self.close()
            raise StateError(f"victims state {self.path} holds the victims of {describe(held)}, not of this mission "
                             f"({describe(self.mission)}): pass --fresh to start a new mission (the old file is kept "
                             f"as {self.path.name}.old)")
        saved.runs += 1
        self.saved = saved
        self._written = {t.id: _Written(len(t.east), set(t.hits), saved.snapshots.get(t.id)) for t in saved.tracks}
        try:
            statefile.transaction(self._db, lambda db: db.execute("UPDATE meta SET value = ? WHERE key = 'runs'", [str(saved.runs)]))
        except sqlite3.Error as err:
            self.close()
            raise StateError(_explain(self.path, err)) from None

    # -- files -----------------------------------------------------------------------------------
    def _next_id_of_old(self) -> int:
        """The old file's next id (0 when it cannot be read: then say so); StateError when another robot
        process holds it (its file is not to be set aside under it)."""
        try:
            db = statefile.connect(self.path)
            try:
                found = _read(db, self.path)
            finally:
                db.close()
            return 0 if found is None else found[1].next_id
        except (sqlite3.Error, StateError) as err:
            if "in use" in _explain(self.path, err):
                raise StateError(_explain(self.path, err)) from None
            self.warning = f"the old state could not be read, so victim ids start at 0 again ({err})"
            return 0

    def _create(self) -> None:
        now = str(time.time_ns())
        s = self.saved

        def init(db):
            for stmt in _SCHEMA.strip().split(";\n"):
                db.execute(stmt)
            db.execute(f"PRAGMA application_id = {APPLICATION_ID}")
            db.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
            db.executemany("INSERT INTO meta (key, value) VALUES (?, ?)",
                           [("mission", json.dumps(self.mission, sort_keys=True)), ("next_id", str(s.next_id)),
                            ("frame_no", str(s.frame_no)), ("clock_ns", str(s.clock_ns)), ("runs", str(s.runs)),
                            ("created_ns", now), ("updated_ns", now)])

        try:
            statefile.transaction(self._db, init)
        except sqlite3.Error as err:
            self.close()
            raise StateError(_explain(self.path, err)) from None

    # -- writing ---------------------------------------------------------------------------------
    def _due(self, tracker: VictimTracker, snapshots: dict[int, bytes]) -> list:
        due = []
        for t in tracker.tracks:
            if not t.reported:
                continue
            w = self._written.get(t.id)
            snap = snapshots.get(t.id)
            if w is not None and w.n_obs == len(t.east) and len(w.hits) == len(t.hits) and w.snapshot is snap:
                continue
            due.append((t, w, snap))
        return due

    def unsaved(self, tracker: VictimTracker, snapshots: dict[int, bytes]) -> list[int]:
        """The ids of the reported tracks whose latest state is not on disk yet (kept in memory, due)."""
        return [t.id for t, _, _ in self._due(tracker, snapshots)]

    def save(self, tracker: VictimTracker, frame_no: int, clock_ns: int, snapshots: dict[int, bytes], *,
             force: bool = False) -> bool:
        """Keep what changed in the tracker's reported tracks since the last save, with the next frame
        number ``frame_no`` and the mission time ``clock_ns`` (ns), in one transaction; nothing when no
        reported track changed. False (and :attr:`error` says why) when the write failed: what was not
        written stays due (in memory) and goes with the next save that goes through. After a failure
        the next try waits :attr:`RETRY_S`, doubled at each failure up to :attr:`RETRY_MAX_S` (a save
        called before then returns False at once; ``force`` tries anyway). A file found broken is kept
        aside (``FILE.broken``) and a new one gets the whole state."""
        if self._db is None:
            self.error = self.error or "closed"
            return False
        due = self._due(tracker, snapshots)
        if not due:
            return True
        if self.error and not force and self._clock() < self._next_try:
            return False

        def write(db):
            for t, w, snap in due:
                if w is None:
                    db.execute("INSERT INTO tracks (id, snapshot) VALUES (?, ?)", [t.id, snap or b""])
                elif w.snapshot is not snap:
                    db.execute("UPDATE tracks SET snapshot = ? WHERE id = ?", [snap or b"", t.id])
                start = 0 if w is None else w.n_obs
                db.executemany("INSERT INTO observations (track_id, seq, east_m, north_m, sigma_m, kind) VALUES (?, ?, ?, ?, ?, ?)",
                               [(t.id, i, t.east[i], t.north[i], t.sigma[i], t.kinds[i]) for i in range(start, len(t.east))])
                old = set() if w is None else w.hits
                db.executemany("INSERT INTO sightings (track_id, frame_no, stamp_ns) VALUES (?, ?, ?)",
                               [(t.id, h, s) for h, s in zip(t.hits, t.stamps) if h not in old])
            db.executemany("UPDATE meta SET value = ? WHERE key = ?",
                           [(str(tracker.next_id), "next_id"), (str(int(frame_no)), "frame_no"),
                            (str(int(clock_ns)), "clock_ns"), (str(time.time_ns()), "updated_ns")])

        try:
            statefile.transaction(self._db, write)
        except (sqlite3.Error, OSError) as err:
            self.error = f"victims state {self.path}: {err}"
            self.failures += 1
            self._backoff_s = min(self.RETRY_MAX_S, self._backoff_s * 2 if self._backoff_s else self.RETRY_S)
            self._next_try = self._clock() + self._backoff_s
            if isinstance(err, sqlite3.DatabaseError) and not isinstance(err, sqlite3.OperationalError):
                self._start_over()  # the file itself is broken: keep it aside, write everything anew next time
            return False
        for t, w, snap in due:
            self._written[t.id] = _Written(len(t.east), set(t.hits), snap)
        if self.error:
            self.retried += 1
        self.error, self.failures, self._backoff_s = "", 0, 0.0
        return True

    def _start_over(self) -> None:
        try:
            self._db.close()
            statefile.set_aside(self.path, ".broken")
            self._db = statefile.connect(self.path)
            self._written = {}
            self._create()
        except (sqlite3.Error, OSError, StateError) as err:
            self.error += f"; a new file could not be made either ({err})"
            self._db = None

    def close(self) -> None:
        if self._db is not None:
            self._db.close()
            self._db = None


def read_state(path: str | Path) -> tuple[dict, Saved]:
    """The mission and state of the file at ``path`` (which must exist), opened and closed again:
    for tests and tools (a running robot holds the file locked)."""
    path = Path(path)
    if not path.is_file():
        raise StateError(f"victims state {path} does not exist")
    try:
        db = statefile.connect(path)
    except sqlite3.Error as err:
        raise StateError(_explain(path, err)) from None
    try:
        found = _read(db, path)
    except sqlite3.Error as err:
        raise StateError(_explain(path, err)) from None
    finally:
        db.close()
    if found is None:
        raise StateError(f"victims state {path} is empty")
    return found
