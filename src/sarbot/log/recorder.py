"""The recorder: every topic of a run into one MCAP file (see :mod:`sarbot.log.channels` for what it holds)."""

from __future__ import annotations

import errno
import os
import sys
import threading
import time
from pathlib import Path
from typing import Callable, Iterable

from mcap.writer import CompressionType, Writer

from sarbot import __version__, msgs
from sarbot.log.channels import MSGPACK, PROTOBUF, VIEWER_CHANNELS, ViewerConverter, lossless_schema, sarbot_channel

__all__ = ["Recorder", "PART_SUFFIX", "CONFIG_ATTACHMENT", "RUN_METADATA", "THINNED_TOPICS", "free_bytes"]

PART_SUFFIX = ".part"
CONFIG_ATTACHMENT = "config.yaml"  # the run's effective config (Recorder.describe_run)
RUN_METADATA = "sarbot.run"  # how the run was made: tick_ns, scenario, seed, ...
# what a thinned recording leaves out (with every viewer channel): the image-sized topics, most of a log's bytes
THINNED_TOPICS = frozenset({"camera/stereo", "perception/disparity", "perception/traversability", "navigation/grid"})


def free_bytes(path: str | os.PathLike) -> int:
    """The bytes an unprivileged process may still write on the file system holding ``path``."""
    st = os.statvfs(path)
    return st.f_bavail * st.f_frsize


class _File:
    """The ``.part`` file as the MCAP writer's stream: unbuffered (each record the writer hands over
    goes to the disk at once, in an ``os.write`` loop), its position counted here, so the recorder
    knows where the last whole record ends and can cut a failed write off there."""

    def __init__(self, path: Path) -> None:
        self.fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        self.pos = 0

    def write(self, data) -> int:
        view = memoryview(data).cast("B")
        done = 0
        while done < len(view):
            done += os.write(self.fd, view[done:])  # a short write goes on; the next one raises (ENOSPC, EFBIG)
        self.pos += done
        return done

    def tell(self) -> int:
        return self.pos

    def flush(self) -> None:
        pass

    def cut(self, pos: int) -> None:
        """Drop everything after ``pos`` (a shrinking truncate, which a full disk allows)."""
        os.ftruncate(self.fd, pos)
        os.lseek(self.fd, pos, os.SEEK_SET)
        self.pos = pos

    def fsync(self) -> None:
        os.fsync(self.fd)

    def close(self) -> None:
        if self.fd >= 0:
            os.close(self.fd)
            self.fd = -1


class Recorder:
    """Records every message it is given to ``path`` (MCAP): a Graph tap (``recorder(topic, msg)``) and a
    bus subscriber (:meth:`attach`). Use as a context manager or call :meth:`close`.

    While recording, the file is ``<path>.part``; :meth:`close` writes the summary and footer and renames
    it to ``path``, so a run that crashed leaves no file that looks complete. Every ``flush_every_s``
    seconds of wall clock the open chunk is closed and written out, so a run that is killed leaves a
    ``.part`` file whose complete chunks a streaming MCAP reader reads (it has no summary or footer:
    indexed readers refuse it; ``sarbot replay --partial`` and ``mcap recover`` read up to the cut).

    A full disk (docs/faults.md, "Faults: storage"). The recorder never raises for it; it says so once on
    stderr and in :meth:`status` (``state``), and the run goes on:

    - ``thinned``: with ``free_bytes(dir)`` (checked at each flush) under ``thin_below_bytes`` it leaves out
      :data:`THINNED_TOPICS` and the viewer channels and keeps the small messages (poses, commands,
      victim reports, ...);
    - ``closed``: under ``close_below_bytes`` it finishes the file while it still can (summary, footer,
      renamed to ``path``: a complete log up to then) and records nothing more;
    - ``stopped``: a write that fails (``OSError``: ENOSPC, EFBIG past a file-size limit, EDQUOT, EIO alike)
      is cut off: the ``.part`` file is truncated back to the end of the last whole record (the mcap
      writer itself would leave the half-written chunk in the file and keep it to write again) and
      nothing more is written to it; it stays ``<path>.part``, which ``--partial`` reads up to there.

    :attr:`counts` holds what the file holds, per channel; :attr:`dropped` counts the run's messages (one
    per message given, the lossless channel) not in it: thinned out, lost with the chunk whose write
    failed, or given after the stop. :meth:`describe_run` stores the run's config and tick, which :func:`sarbot.log.replay` uses.
    ``viewer`` adds the Foxglove channels beside the lossless ones. A message whose viewer form cannot
    be built (e.g. an image that does not encode) is still recorded losslessly; the failures are
    counted in :attr:`viewer_errors`. Log and publish time are the message's ``stamp_ns``.
    """

    def __init__(self, path: str | os.PathLike, *, viewer: bool = True, flush_every_s: float = 1.0,
                 chunk_size: int = 4 * 1024 * 1024, compression: str = "zstd", overwrite: bool = True,
                 thin_below_bytes: int = 512 * 1024 * 1024, close_below_bytes: int = 64 * 1024 * 1024,
                 free_space: Callable[[Path], int] = free_bytes, log=None) -> None:
        self.path = Path(path)
        if not overwrite and self.path.exists():
            raise FileExistsError(f"{self.path} exists")
        if flush_every_s <= 0:
            raise ValueError(f"flush_every_s must be > 0, got {flush_every_s}")
        if not 0 <= close_below_bytes <= thin_below_bytes:
            raise ValueError(f"need 0 <= close_below_bytes <= thin_below_bytes, got {close_below_bytes}, {thin_below_bytes}")
        comp = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}.get(compression)
        if comp is None:
            raise ValueError(f"compression must be zstd, lz4 or none, got {compression!r}")
        self.part_path = self.path.with_name(self.path.name + PART_SUFFIX)
        self.flush_every_s = flush_every_s
        self.thin_below_bytes, self.close_below_bytes = int(thin_below_bytes), int(close_below_bytes)
        self._free_space = free_space
        self._log = log
        self._lock = threading.Lock()
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._viewer = ViewerConverter() if viewer else None
        self._last_flush = time.monotonic()
        self.counts: dict[str, int] = {}
        self.viewer_errors = 0
        self.dropped = 0
        self.state = "recording"  # thinned, closed, stopped (see the class)
        self.error = ""
        self.free_at_change: int | None = None  # the free bytes measured when the state changed
        self.closed = False
        self._open: dict[str, int] = {}  # messages per channel in the open chunk (lost if its write fails)
        self._file = _File(self.part_path)
        self._good = 0  # where the last whole record ends
        self._writer = Writer(self._file, chunk_size=chunk_size, compression=comp)
        self._writer.start(profile="", library=f"sarbot {__version__}")
        self._writer.add_metadata("sarbot", {"version": __version__, "lossless_prefix": "/sarbot/",
                                             "message_encoding": MSGPACK})
        self._good = self._file.tell()
        self._check_space()

    # --- state ----------------------------------------------------------------------------------------

    def _say(self, text: str) -> None:
        print(f"sarbot: recorder {self.path.name}: {text}", file=self._log or sys.stderr, flush=True)

    def status(self) -> dict:
        """``state`` (recording, thinned, closed, stopped), ``error``, messages recorded and dropped,
        bytes on disk, ``file`` (the file it leaves: ``path`` once finished, else the ``.part``)."""
        with self._lock:
            done = self.state == "closed" or (self.closed and self.state != "stopped")
            return {"state": self.state, "error": self.error, "messages": sum(self.counts.values()),
                    "dropped": self.dropped, "bytes": self._good, "free_bytes_at_change": self.free_at_change,
                    "file": str(self.path if done else self.part_path)}

    def _check_space(self) -> None:
        """Thin or finish the file early when the file system runs low (see the class); under the lock."""
        if self.state not in ("recording", "thinned"):
            return
        try:
            free = int(self._free_space(self.path.parent))
        except OSError:
            return
        if free < self.close_below_bytes:
            self.free_at_change = free
            self.error = f"{free / 2**20:.0f} MiB free on the disk, under {self.close_below_bytes / 2**20:.0f} MiB"
            self._finish()
            if self.state != "stopped":
                self.state = "closed"
                self._say(f"degraded: recording closed ({self.error}); the file is complete up to here: {self.path}")
        elif free < self.thin_below_bytes and self.state == "recording":
            self.state, self.free_at_change = "thinned", free
            self.error = f"{free / 2**20:.0f} MiB free on the disk, under {self.thin_below_bytes / 2**20:.0f} MiB"
            self._say(f"degraded: recording thinned ({self.error}): no images, the small messages kept")

    def _failed(self, err: OSError) -> None:
        """A write failed: cut the file back to the last whole record and write no more (under the lock)."""
        for channel, n in self._open.items():  # the open chunk is lost: what the file holds is counted
            self.counts[channel] -= n
            if channel.startswith("/sarbot/"):
                self.dropped += n
        self._open.clear()
        self.state = "stopped"
        self.error = f"{err.strerror or err} ({errno.errorcode.get(err.errno, err.errno)})"
        try:
            self._file.cut(self._good)
            self._file.close()
        except OSError:
            pass
        try:
            self.free_at_change = int(self._free_space(self.path.parent))
        except OSError:
            pass
        self._say(f"degraded: recording stopped, a write failed: {self.error}; {self.part_path} holds "
                  f"{sum(self.counts.values())} messages up to there (sarbot replay --partial reads it); "
                  f"the run goes on")

    def _guarded(self, work) -> bool:
        """Run one writer call; on a failed write, stop (see the class). True if it went through."""
        try:
            work()
        except OSError as err:
            self._failed(err)
            return False
        self._good = self._file.tell()
        return True

    # --- channels -----------------------------------------------------------------------------------

    def _schema_id(self, name: str, encoding: str, data: bytes) -> int:
        sid = self._schemas.get(name)
        if sid is None:
            sid = self._schemas[name] = self._writer.register_schema(name=name, encoding=encoding, data=data)
        return sid

    def _channel_id(self, channel: str, encoding: str, schema: tuple[str, str, bytes], metadata: dict) -> int:
        cid = self._channels.get(channel)
        if cid is None:
            cid = self._channels[channel] = self._writer.register_channel(
                topic=channel, message_encoding=encoding, schema_id=self._schema_id(*schema), metadata=metadata)
        return cid

    def _write(self, channel: str, encoding: str, schema: tuple[str, str, bytes], metadata: dict, stamp_ns: int,
               data: bytes) -> bool:
        """One message into the open chunk (the writer writes the chunk out when it is full); False when
        a write failed (the recording has stopped)."""
        pos = self._file.tell()
        try:
            cid = self._channel_id(channel, encoding, schema, metadata)
            if self._file.tell() != pos:  # the chunk before went out
                self._open.clear()
                pos = self._file.tell()
            self._open[channel] = self._open.get(channel, 0) + 1
            self.counts[channel] = self.counts.get(channel, 0) + 1
            self._writer.add_message(channel_id=cid, log_time=stamp_ns, publish_time=stamp_ns, data=data)
        except OSError as err:
            self._failed(err)
            return False
        self._good = self._file.tell()
        if self._good != pos:  # this message's chunk went out
            self._open.clear()
        return True

    # --- recording ----------------------------------------------------------------------------------

    def __call__(self, topic: str, msg: msgs.Message) -> None:
        """Record ``msg`` published on ``topic`` (the Graph tap signature)."""
        typ = msgs.topic_type(topic)
        if not isinstance(msg, typ):
            raise TypeError(f"topic {topic} carries {typ.__name__}, got {type(msg).__name__}")
        with self._lock:
            if self._dropping(topic):
                return
        data = msgs.encode(msg)
        with self._lock:
            if self._dropping(topic):
                return
            channel = sarbot_channel(topic)
            if not self._write(channel, MSGPACK, lossless_schema(typ), {"sarbot_topic": topic}, msg.stamp_ns, data):
                return
            if self._viewer is not None and self.state == "recording":
                try:
                    views = self._viewer.convert(topic, msg)
                except Exception:  # noqa: BLE001 - a picture that cannot be drawn must not lose the record
                    self.viewer_errors += 1
                    views = []
                for vchannel, vmsg in views:
                    s = VIEWER_CHANNELS[vchannel].get_schema()
                    if not self._write(vchannel, PROTOBUF, (s.name, s.encoding, bytes(s.data)), {}, msg.stamp_ns,
                                       vmsg.encode()):
                        return
            now = time.monotonic()
            if now - self._last_flush >= self.flush_every_s:
                self._flush_chunk()
                self._last_flush = now

    def _dropping(self, topic: str) -> bool:
        """Whether ``topic``'s message is left out (counted in :attr:`dropped` while degraded; after a
        normal :meth:`close` it is not counted: the run is over). Under the lock."""
        if self.state in ("closed", "stopped") or (self.state == "thinned" and topic in THINNED_TOPICS):
            self.dropped += 1
            return True
        return self.closed

    def _flush_chunk(self) -> None:
        if self._guarded(self._writer.flush):
            self._open.clear()
            self._check_space()

    def describe_run(self, config=None, **info) -> None:
        """Say how the run was made, for replay: ``config`` (a :class:`sarbot.config.Config`) goes in as
        the attachment ``config.yaml``, ``info`` (e.g. ``tick_ns``, ``scenario``, ``seed``) as the
        metadata record ``sarbot.run`` (values as strings). Nothing when the recording has stopped."""
        from sarbot.config import dump_config

        with self._lock:
            if self.closed:
                raise ValueError(f"{self.path}: the recorder is closed")
            if self.state in ("closed", "stopped"):
                return
            if config is not None:
                now = time.time_ns()
                text = dump_config(config).encode()
                if not self._guarded(lambda: self._writer.add_attachment(
                        create_time=now, log_time=now, name=CONFIG_ATTACHMENT, media_type="application/yaml", data=text)):
                    return
            if info:
                self._guarded(lambda: self._writer.add_metadata(RUN_METADATA, {k: str(v) for k, v in info.items()}))

    def attach(self, bus, topics: Iterable[str] | None = None) -> None:
        """Subscribe to ``topics`` (default: every topic) on a :class:`sarbot.bus.Bus` and record them."""
        for topic in (msgs.TOPICS if topics is None else topics):
            bus.subscribe(topic, lambda m, t=topic: self(t, m))

    def flush(self) -> None:
        """Close the open chunk and write everything so far to the ``.part`` file."""
        with self._lock:
            if not self.closed and self.state in ("recording", "thinned"):
                self._flush_chunk()
                self._last_flush = time.monotonic()

    def _finish(self) -> None:
        """Summary, footer, fsync, rename to ``path`` (under the lock); a failed write stops instead."""
        if not self._guarded(self._writer.finish):
            return
        try:
            self._file.fsync()
            self._file.close()
            os.replace(self.part_path, self.path)
        except OSError as err:
            self._failed(err)

    def close(self) -> Path:
        """Finish the file (summary, footer), fsync it and rename ``.part`` to the final name; returns the
        file left (the ``.part`` one when the recording stopped on a failed write)."""
        with self._lock:
            if not self.closed:
                self.closed = True
                if self.state in ("recording", "thinned"):
                    self._finish()
            return self.part_path if self.state == "stopped" else self.path

    def abandon(self) -> None:
        """Stop writing without finishing: the ``.part`` file stays as it is (what a crash leaves)."""
        with self._lock:
            if not self.closed:
                self.closed = True
                if self.state in ("recording", "thinned"):
                    self._guarded(self._writer.flush)
                    self._file.close()

    def __enter__(self) -> "Recorder":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None or exc_type is KeyboardInterrupt:
            self.close()
        else:
            self.abandon()
