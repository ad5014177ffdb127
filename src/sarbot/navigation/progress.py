"""The navigation node's mission progress kept on the robot's disk (SQLite), so a robot that restarts on
the same mission goes on from the waypoint it was driving to, with the map it had seen.

What is kept (:class:`Progress`): the waypoint list (lat, lon in degrees), the index of the current
waypoint (every one before it is done: reached, or given up when its index is in ``skipped``), and the
map's evidence (:class:`sarbot.nodes.navigation.NavigationNode`'s hits per cell of ``cell_m``: the
cell's integer (column, row) of ``floor(east / cell_m)``, ``floor(north / cell_m)`` and its weight;
a cell is on the map from ``mission.map_min_hits``), as two zlib-compressed little-endian arrays.
The file names its mission (the robot, the datum and, in simulation, the scenario and seed: what
the map's cells mean).

Every write is the whole state in one transaction (WAL, ``synchronous=FULL``): a SIGKILL or a power
cut at any moment leaves the state of the last write whole. The file is held with an exclusive lock
while the robot runs (a second robot process on it is refused, :class:`StateError`).

Opening: a file that cannot be read (not SQLite, damaged, another schema, inconsistent) is kept aside
as ``FILE.broken`` and a new one made; :attr:`NavigationState.notice` says so in one line.
``fresh`` keeps an existing file aside as ``FILE.old``. The first waypoint list given
(:meth:`NavigationState.begin`) decides: the same mission and the same list resume; another list
(or another mission) keeps the old file aside as ``FILE.old`` and starts anew.
"""

from __future__ import annotations

import json
import math
import sqlite3
import time
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from sarbot import statefile

APPLICATION_ID = 0x534E5653  # "SNVS" in the SQLite header: a sarbot navigation state
SCHEMA_VERSION = 1

_SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE map (
    id INTEGER PRIMARY KEY CHECK (id = 0),
    cell_m REAL NOT NULL,
    cells INTEGER NOT NULL,
    keys BLOB NOT NULL,
    evidence BLOB NOT NULL
);
"""
_TABLES = {"meta", "map"}


class StateError(ValueError):
    """A navigation state file the robot cannot use (in use by another process, no such directory); one line."""


@dataclass
class Progress:
    """The mission's progress: ``waypoints`` (lat, lon degrees), ``index`` the current waypoint (``len``
    when all are done), ``skipped`` the indices given up (all below ``index``), ``cells`` the map's
    evidence per cell of ``cell_m`` metres (see the module), ``runs`` how many robot starts it spans."""

    waypoints: list[tuple[float, float]]
    index: int = 0
    skipped: list[int] = field(default_factory=list)
    cells: dict[tuple[int, int], float] = field(default_factory=dict)
    cell_m: float = 0.0
    runs: int = 1

    @property
    def reached(self) -> int:
        """Waypoints reached (given-up ones not counted)."""
        return self.index - len(self.skipped)


def _as_list(waypoints) -> list[tuple[float, float]]:
    return [(float(la), float(lo)) for la, lo in waypoints]


def encode_cells(cells: dict[tuple[int, int], float]) -> tuple[int, bytes, bytes]:
    """The evidence per cell as (count, zlib keys int32 (K, 2), zlib weights float64 (K,)); cells of weight 0 left out."""
    items = sorted((k, v) for k, v in cells.items() if v > 0)
    keys = np.array([k for k, _ in items], dtype="<i4").reshape(-1, 2)
    vals = np.array([v for _, v in items], dtype="<f8")
    return len(items), zlib.compress(keys.tobytes(), 6), zlib.compress(vals.tobytes(), 6)


def decode_cells(count: int, keys: bytes, vals: bytes) -> dict[tuple[int, int], float]:
    """The inverse of :func:`encode_cells`; ValueError when the arrays do not fit together or hold
    weights that are not finite and > 0."""
    k = np.frombuffer(zlib.decompress(keys), dtype="<i4")
    v = np.frombuffer(zlib.decompress(vals), dtype="<f8")
    if k.size != 2 * count or v.size != count:
        raise ValueError(f"the map holds {k.size // 2} cells and {v.size} weights, not {count}")
    if count and not (np.all(np.isfinite(v)) and np.all(v > 0)):
        raise ValueError("the map holds weights that are not finite and > 0")
    k = k.reshape(-1, 2)
    return {(int(a), int(b)): float(w) for (a, b), w in zip(k, v)}


def _read(db: sqlite3.Connection) -> tuple[dict, Progress] | None:
    """The mission and progress a file holds; None for a new file (empty, or no list begun on it);
    ValueError (why) for anything else."""
    app = db.execute("PRAGMA application_id").fetchone()[0]
    tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
    if app == 0 and not tables:
        return None
    if app != APPLICATION_ID or not _TABLES <= tables:
        raise ValueError("another SQLite database, not a sarbot navigation state")
    version = db.execute("PRAGMA user_version").fetchone()[0]
    if version != SCHEMA_VERSION:
        raise ValueError(f"schema version {version}, this sarbot reads {SCHEMA_VERSION}")
    check = db.execute("PRAGMA quick_check").fetchone()[0]
    if check != "ok":
        raise ValueError(f"damaged ({check})")
    meta = dict(db.execute("SELECT key, value FROM meta"))
    try:
        mission = json.loads(meta["mission"])
        wps = _as_list(json.loads(meta["waypoints"]))
        index = int(meta["index"])
        skipped = [int(i) for i in json.loads(meta["skipped"])]
        runs = int(meta["runs"])
    except (KeyError, ValueError, TypeError) as err:
        raise ValueError(f"inconsistent meta ({type(err).__name__}: {err})") from None
    if not isinstance(mission, dict) or not all(math.isfinite(v) for p in wps for v in p):
        raise ValueError("inconsistent: no mission or waypoints that are not finite")
    if not wps:
        return None  # made, but no mission begun on it yet
    if not 0 <= index <= len(wps) or skipped != sorted(set(skipped)) or any(not 0 <= i < index for i in skipped):
        raise ValueError(f"inconsistent: waypoint {index} of {len(wps)}, given up {skipped}")
    prog = Progress(wps, index, skipped, runs=runs)
    row = db.execute("SELECT cell_m, cells, keys, evidence FROM map WHERE id = 0").fetchone()
    if row is not None:
        cell_m, count, keys, vals = row
        try:
            if not (isinstance(cell_m, float) and cell_m > 0 and math.isfinite(cell_m)):
                raise ValueError(f"a cell of {cell_m!r} m")
            prog.cells, prog.cell_m = decode_cells(int(count), bytes(keys), bytes(vals)), float(cell_m)
        except (ValueError, TypeError, zlib.error) as err:
            raise ValueError(f"inconsistent map ({err})") from None
    return mission, prog


class NavigationState:
    """The navigation state file at ``path`` for ``mission`` (a JSON-able dict; see the module).

    After opening, :attr:`held` is what the file held (None when new, ``fresh`` or broken),
    :attr:`notice` a line, naming the file, on what was done at opening ("" when nothing needs saying), :attr:`kept_aside`
    the old file's new name. :meth:`begin` with the mission's waypoint list returns the progress to
    resume from (or None); :attr:`resumed` keeps it. :attr:`error` is the last write's failure ("" when
    the file is up to date)."""

    def __init__(self, path: str | Path, mission: dict, *, fresh: bool = False):
        self.path = Path(path)
        self.mission = json.loads(json.dumps(mission))  # as the file gives it back (lists, not tuples)
        self.held: Progress | None = None
        self.resumed: Progress | None = None
        self.notice = ""
        self.kept_aside: Path | None = None
        self.error = ""
        self._held_mission: dict | None = None
        self._begun = False
        self._db: sqlite3.Connection | None = None
        if not self.path.parent.is_dir():
            raise StateError(f"navigation state {self.path}: directory {self.path.parent} does not exist")
        if fresh and statefile.exists(self.path):
            self._refuse_if_in_use()
            self.kept_aside = statefile.set_aside(self.path, ".old")
            self.notice = f"navigation state {self.path}: a new mission (--fresh: the old state kept as {self.kept_aside})"
        try:
            self._db = statefile.connect(self.path)
            found = _read(self._db)
        except (sqlite3.Error, ValueError) as err:
            self.close()
            if statefile.in_use(err):
                raise StateError(f"navigation state {self.path} is in use by another robot process ({err})") from None
            why = str(err) if isinstance(err, ValueError) else f"not readable: {err}"
            try:
                broken = statefile.set_aside(self.path, ".broken")
            except OSError as err2:
                raise StateError(f"navigation state {self.path} is not usable ({why}) and cannot be kept aside "
                                 f"({err2})") from None
            self.notice = (f"navigation state {self.path} is not a usable sarbot navigation state ({why}): kept as "
                           f"{broken}, starting afresh")
            found = None
            self._open_new()
        if found is not None:
            self._held_mission, self.held = found
        elif self._db is not None and not self._tables():
            self._create()

    # -- files -----------------------------------------------------------------------------------
    def _refuse_if_in_use(self) -> None:
        try:
            statefile.connect(self.path).close()
        except sqlite3.Error as err:
            if statefile.in_use(err):
                raise StateError(f"navigation state {self.path} is in use by another robot process ({err})") from None

    def _tables(self) -> set[str]:
        return {r[0] for r in self._db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}

    def _open_new(self) -> None:
        try:
            self._db = statefile.connect(self.path)
            if not self._tables():
                self._create()
        except sqlite3.Error as err:
            self.close()
            raise StateError(f"navigation state {self.path}: a new file cannot be made ({err})") from None

    def _create(self) -> None:
        now = str(time.time_ns())

        def init(db):
            for stmt in _SCHEMA.strip().split(";\n"):
                db.execute(stmt)
            db.execute(f"PRAGMA application_id = {APPLICATION_ID}")
            db.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
            db.executemany("INSERT INTO meta (key, value) VALUES (?, ?)",
                           [("mission", json.dumps(self.mission, sort_keys=True)), ("waypoints", "[]"), ("index", "0"),
                            ("skipped", "[]"), ("runs", "1"), ("created_ns", now), ("updated_ns", now)])

        statefile.transaction(self._db, init)

    # -- the mission -----------------------------------------------------------------------------
    def begin(self, waypoints) -> Progress | None:
        """A mission on ``waypoints`` (lat, lon degrees) starts: the progress to resume from when the
        file holds this mission and this list and the robot has not begun another since it started
        (:attr:`resumed`); else None, and a file of another list or mission is kept aside as ``FILE.old``
        (the next :meth:`save` writes the new mission's progress). Never raises on a disk error: the
        next save says it."""
        wps = _as_list(waypoints)
        first, self._begun = not self._begun, True
        held = self.held
        if first and held is not None and self._held_mission == self.mission and held.waypoints == wps:
            held.runs += 1
            self.resumed = held
            return held
        if held is not None and (self._held_mission != self.mission or held.waypoints != wps):
            try:
                self.close()
                self.kept_aside = statefile.set_aside(self.path, ".old")
                self._open_new()
            except (OSError, StateError) as err:
                self.error = f"navigation state {self.path}: {err}"
                self._db = None
        self.held, self._held_mission = Progress(wps), self.mission
        return None

    def save(self, progress: Progress) -> bool:
        """Write ``progress`` whole, in one transaction; False (and :attr:`error` says why) when the write
        failed: the next save writes everything again. A file found broken is kept aside
        (``FILE.broken``) and a new one gets the next save."""
        if self._db is None:
            try:
                self._open_new()
            except StateError as err:
                self.error = str(err)
                return False
        n, keys, vals = encode_cells(progress.cells)
        meta = [(json.dumps(self.mission, sort_keys=True), "mission"),
                (json.dumps([list(p) for p in _as_list(progress.waypoints)]), "waypoints"),
                (str(int(progress.index)), "index"), (json.dumps([int(i) for i in progress.skipped]), "skipped"),
                (str(int(progress.runs)), "runs"), (str(time.time_ns()), "updated_ns")]

        def write(db):
            db.executemany("INSERT OR REPLACE INTO meta (value, key) VALUES (?, ?)", meta)
            db.execute("INSERT OR REPLACE INTO map (id, cell_m, cells, keys, evidence) VALUES (0, ?, ?, ?, ?)",
                       [float(progress.cell_m), n, keys, vals])

        try:
            statefile.transaction(self._db, write)
        except (sqlite3.Error, OSError) as err:
            self.error = f"navigation state {self.path}: {err}"
            if isinstance(err, sqlite3.DatabaseError) and not isinstance(err, sqlite3.OperationalError):
                try:  # the file itself is broken: keep it aside, the next save makes a new one
                    self.close()
                    statefile.set_aside(self.path, ".broken")
                except OSError as err2:
                    self.error += f"; it cannot be kept aside either ({err2})"
            return False
        self.error = ""
        return True

    def close(self) -> None:
        if self._db is not None:
            try:
                self._db.close()
            finally:
                self._db = None


def read_progress(path: str | Path) -> tuple[dict, Progress]:
    """The mission and progress of the file at ``path``, opened and closed again (for tests and tools:
    a running robot holds the file locked); ValueError when it does not exist or cannot be read."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"navigation state {path} does not exist")
    try:
        db = statefile.connect(path)
    except sqlite3.Error as err:
        raise ValueError(f"navigation state {path} cannot be opened ({err})") from None
    try:
        found = _read(db)
    except (sqlite3.Error, ValueError) as err:
        raise ValueError(f"navigation state {path} is not readable ({err})") from None
    finally:
        db.close()
    if found is None:
        raise ValueError(f"navigation state {path} is empty")
    return found


def beside(victims_state_path: str | Path) -> Path:
    """Where the navigation state of a robot with this victims state lives: the same folder, the name
    with ``-navigation`` before its suffix (``robot-victims.db`` → ``robot-victims-navigation.db``)."""
    p = Path(victims_state_path)
    return p.with_name(f"{p.stem}-navigation{p.suffix or '.db'}")
