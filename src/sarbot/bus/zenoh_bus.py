"""One Zenoh session carrying sarbot's typed topics (see :mod:`sarbot.bus`)."""

from __future__ import annotations

import json
import re
import threading
from collections import Counter
from typing import Callable, Iterable

import zenoh

from sarbot import msgs

_NAME = re.compile(r"^[A-Za-z0-9_-]+$")
_ENDPOINT = re.compile(r"^(tcp|udp|quic|tls|unixsock-stream)/.+$")


class BusError(ValueError):
    """A bus that cannot be opened or used as asked (bad robot name, endpoint or topic)."""


def key_for(robot: str, topic: str) -> str:
    """The Zenoh key of ``topic`` for ``robot``: ``sarbot/<robot>/<topic>``."""
    if not _NAME.match(robot):
        raise BusError(f"robot name {robot!r} must be letters, digits, '_' or '-'")
    msgs.topic_type(topic)  # raises for an unknown topic
    return f"sarbot/{robot}/{topic}"


def _zenoh_config(listen: Iterable[str], connect: Iterable[str], scouting: bool) -> zenoh.Config:
    listen, connect = list(listen), list(connect)
    for e in listen + connect:
        if not _ENDPOINT.match(e):
            raise BusError(f"endpoint {e!r} is not a Zenoh locator; expected e.g. tcp/127.0.0.1:7447")
    cfg = zenoh.Config()
    cfg.insert_json5("mode", '"peer"')
    cfg.insert_json5("scouting/multicast/enabled", "true" if scouting else "false")
    if listen:
        cfg.insert_json5("listen/endpoints", json.dumps(listen))
    if connect:
        cfg.insert_json5("connect/endpoints", json.dumps(connect))
    return cfg


class Bus:
    """A Zenoh peer for robot ``robot``; use as a context manager or call :meth:`close`.

    ``listen`` / ``connect``: Zenoh endpoints (``tcp/HOST:PORT``). With neither, the peer only
    reaches others in the same process (and through scouting, when ``scouting`` is on).
    """

    def __init__(self, robot: str = "robot", listen: Iterable[str] = (), connect: Iterable[str] = (),
                 scouting: bool = False) -> None:
        key_for(robot, "mission/state")  # checks the name
        self.robot = robot
        self.dropped: Counter[str] = Counter()  # topic -> payloads that did not decode
        self.received: Counter[str] = Counter()
        self.last_error: dict[str, str] = {}
        self._lock = threading.Lock()
        self._publishers: dict[str, zenoh.Publisher] = {}
        self._subscribers: list[zenoh.Subscriber] = []
        try:
            self._session = zenoh.open(_zenoh_config(listen, connect, scouting))
        except zenoh.ZError as err:
            raise BusError(f"cannot open the bus (listen {list(listen)}, connect {list(connect)}): {err}") from None

    def publish(self, topic: str, msg: msgs.Message) -> None:
        """Put ``msg`` on ``topic``; it must be of the topic's type."""
        typ = msgs.topic_type(topic)
        if not isinstance(msg, typ):
            raise BusError(f"topic {topic} carries {typ.__name__}, got {type(msg).__name__}")
        pub = self._publishers.get(topic)
        if pub is None:
            pub = self._publishers[topic] = self._session.declare_publisher(
                key_for(self.robot, topic), encoding=zenoh.Encoding.APPLICATION_OCTET_STREAM)
        pub.put(msgs.encode(msg))

    def publish_raw(self, topic: str, payload: bytes) -> None:
        """Put raw bytes on ``topic`` (for tests and tools that replay recorded payloads)."""
        self._session.put(key_for(self.robot, topic), payload)

    def subscribe(self, topic: str, callback: Callable[[msgs.Message], None]) -> None:
        """Call ``callback(msg)`` (in Zenoh's thread) for each message on ``topic`` that decodes; drop and
        count the others. An exception in ``callback`` is counted as well and does not reach Zenoh."""
        typ = msgs.topic_type(topic)

        def on_sample(sample: zenoh.Sample) -> None:
            try:
                msg = msgs.decode(sample.payload.to_bytes(), typ)
            except Exception as err:  # noqa: BLE001 - a MessageError; anything else must not reach Zenoh either
                self._drop(topic, err)
                return
            with self._lock:
                self.received[topic] += 1
            try:
                callback(msg)
            except Exception as err:  # noqa: BLE001 - a node's bug must not kill the transport thread
                with self._lock:
                    self.dropped[topic] += 1
                    self.last_error[topic] = f"handler failed: {type(err).__name__}: {err}"

        self._subscribers.append(self._session.declare_subscriber(key_for(self.robot, topic), on_sample))

    def serve(self, topic: str, answer: Callable[[], Iterable[msgs.Message]]) -> None:
        """Answer queries on ``topic`` with the messages ``answer()`` gives (e.g. every victim report so
        far, for a station that starts late or restarts). An answer that fails is counted, not raised."""
        typ = msgs.topic_type(topic)

        def on_query(query: zenoh.Query) -> None:
            try:
                for msg in answer():
                    if not isinstance(msg, typ):
                        raise BusError(f"topic {topic} carries {typ.__name__}, got {type(msg).__name__}")
                    query.reply(query.key_expr, msgs.encode(msg))
            except Exception as err:  # noqa: BLE001 - a failing answer must not kill the transport thread
                with self._lock:
                    self.last_error[topic] = f"answer failed: {type(err).__name__}: {err}"

        self._subscribers.append(self._session.declare_queryable(key_for(self.robot, topic), on_query))

    def query(self, topic: str, timeout_s: float = 2.0) -> list[msgs.Message]:
        """Every message the peers serving ``topic`` answer with (none if no one serves it), in their order;
        answers that do not decode are dropped and counted."""
        typ = msgs.topic_type(topic)
        out = []
        for reply in self._session.get(key_for(self.robot, topic), timeout=timeout_s,
                                       consolidation=zenoh.ConsolidationMode.NONE):
            if reply.ok is None:
                continue
            try:
                out.append(msgs.decode(reply.ok.payload.to_bytes(), typ))
            except Exception as err:  # noqa: BLE001 - dropped and counted, as on_sample
                self._drop(topic, err)
        return out

    def _drop(self, topic: str, err: Exception) -> None:
        """Count a payload on ``topic`` that did not decode (and keep why, one line, short)."""
        text = str(err) if isinstance(err, msgs.MessageError) else f"{type(err).__name__}: {err}"
        with self._lock:
            self.dropped[topic] += 1
            self.last_error[topic] = " ".join(text.split())[:300]

    def close(self) -> None:
        for s in self._subscribers:
            s.undeclare()
        self._subscribers.clear()
        self._publishers.clear()
        self._session.close()

    def __enter__(self) -> "Bus":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
