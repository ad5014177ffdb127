"""A loopback TCP link between the station and the robot that a test can cut: the wifi link's drop.

The station connects to :attr:`CuttableLink.endpoint`; each connection is relayed to the robot's
Zenoh endpoint. :meth:`cut` closes every relayed connection at once and refuses new ones (accepted
and closed at once, as a link with no route does) until :meth:`restore`. Zenoh sees its transport
die and reconnects by itself once the link is back. Nothing leaves this machine.
"""

from __future__ import annotations

import select
import socket
import threading


class CuttableLink:
    def __init__(self, upstream: tuple[str, int]):
        self.upstream = upstream
        self._srv = socket.create_server(("127.0.0.1", 0))
        self.port = self._srv.getsockname()[1]
        self.endpoint = f"tcp/127.0.0.1:{self.port}"
        self._srv.settimeout(0.1)
        self._up = True
        self._pairs: list[tuple[socket.socket, socket.socket]] = []
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self.connections = 0  # relayed connections made (the station's reconnections among them)
        self._thread = threading.Thread(target=self._accept, name="link-accept", daemon=True)
        self._thread.start()

    def _accept(self) -> None:
        while not self._stop.is_set():
            try:
                client, _ = self._srv.accept()
            except (TimeoutError, socket.timeout):
                continue
            except OSError:
                return
            if not self._up:
                client.close()
                continue
            try:
                server = socket.create_connection(self.upstream, timeout=2.0)
            except OSError:
                client.close()
                continue
            with self._lock:  # cut() may have come while connecting upstream: then this pair is cut too
                up = self._up
                if up:
                    self._pairs.append((client, server))
                    self.connections += 1
            if not up:
                for s in (client, server):
                    s.close()
                continue
            threading.Thread(target=self._relay, args=(client, server), name="link-relay", daemon=True).start()

    def _relay(self, a: socket.socket, b: socket.socket) -> None:
        peer = {a: b, b: a}
        try:
            while not self._stop.is_set():
                ready, _, _ = select.select([a, b], [], [], 0.1)
                for s in ready:
                    data = s.recv(65536)
                    if not data:
                        return
                    peer[s].sendall(data)
        except (OSError, ValueError):  # closed by cut() under our feet
            return
        finally:
            self._close_pair(a, b)

    def _close_pair(self, a: socket.socket, b: socket.socket) -> None:
        with self._lock:
            if (a, b) in self._pairs:
                self._pairs.remove((a, b))
        for s in (a, b):
            try:
                s.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
            s.close()

    def cut(self) -> None:
        """Drop the link: every relayed connection closed, new ones refused."""
        with self._lock:  # under the lock: no connection accepted before it is appended after it
            self._up = False
            pairs = list(self._pairs)
        for a, b in pairs:
            self._close_pair(a, b)

    def restore(self) -> None:
        self._up = True

    def close(self) -> None:
        self._stop.set()
        self.cut()
        self._srv.close()
        self._thread.join(2.0)
