"""What the robot's SQLite state files share (its victims, its mission progress): one robot process holds
a file under an exclusive lock, WAL, every write a whole transaction, a file set aside with its WAL."""

from __future__ import annotations

import os
import sqlite3
from pathlib import Path


def connect(path: Path) -> sqlite3.Connection:
    """Open ``path`` exclusively (WAL, synchronous FULL), the lock taken now: ``sqlite3.OperationalError``
    "locked"/"busy" (:func:`in_use`) when another process holds it."""
    db = sqlite3.connect(str(path), isolation_level=None, timeout=0.0, check_same_thread=False)
    try:
        db.execute("PRAGMA locking_mode=EXCLUSIVE")  # one robot process on the file; the lock is the OS's
        db.execute("PRAGMA journal_mode=WAL")
        db.execute("PRAGMA synchronous=FULL")
        db.execute("BEGIN IMMEDIATE")  # takes the lock now, not at the first write
        db.execute("COMMIT")
    except BaseException:
        db.close()
        raise
    return db


def in_use(err: Exception) -> bool:
    """Whether ``err`` says another process holds the file."""
    text = str(err)
    return isinstance(err, sqlite3.OperationalError) and ("locked" in text or "busy" in text)


def exists(path: Path) -> bool:
    """The file, or its WAL alone (a crash before the first checkpoint), is there."""
    return path.exists() or Path(f"{path}-wal").exists()


def set_aside(path: Path, suffix: str) -> Path:
    """Rename the file (and its WAL, which goes with it) to ``FILE<suffix>``, replacing an earlier one."""
    aside = path.with_name(path.name + suffix)
    for ext in ("", "-wal", "-shm"):
        src, dst = Path(f"{path}{ext}"), Path(f"{aside}{ext}")
        if dst.exists():
            dst.unlink()
        if src.exists():
            os.replace(src, dst)
    return aside


def transaction(db: sqlite3.Connection, work) -> None:
    """``work(db)`` in one immediate transaction, rolled back if it raises (a rollback that fails, on a
    full disk, is tried again before the next transaction)."""
    if db.in_transaction:
        db.execute("ROLLBACK")
    db.execute("BEGIN IMMEDIATE")
    try:
        work(db)
        db.execute("COMMIT")
    except BaseException:
        if db.in_transaction:
            try:
                db.execute("ROLLBACK")
            except sqlite3.Error:
                pass  # tried again before the next transaction
        raise
