"""One node on the bus (its own process, or a thread beside others): Zenoh in, Zenoh out, on the wall
clock or, with ``sim_time``, on the robot's clock (the ``clock`` topic)."""

from __future__ import annotations

import sys
import threading
import time

from sarbot import msgs
from sarbot.bus import Bus
from sarbot.nodes.base import Inbox, Node


def run_node(node: Node, bus: Bus, stop: threading.Event, poll_s: float = 0.005, sim_time: bool = False,
             catch_up: tuple[str, ...] = ()) -> dict:
    """Run ``node`` on ``bus`` until ``stop`` is set: each subscribed topic feeds its inbox (a message
    that does not decode is dropped and counted by the bus); when the node is due (its period on the
    clock, or a new ``trigger`` message) it steps and its messages go on the bus, stamped by itself
    with the ``now`` it was given. A step that raises is reported on stderr and counted; the node goes
    on. Returns counts.

    The clock is the wall clock (``time.time_ns()``, epoch ns) unless ``sim_time``: then ``now`` is
    the robot's time, the stamp of the latest :class:`~sarbot.msgs.Clock` heard on ``clock``
    (``sarbot robot`` sends one every tick of its simulated time), so what the node stamps compares
    with the stamps of the robot's own nodes (navigation places obstacle points with the pose of the
    same stamp; the motors drop commands older than ``control.safety.command_timeout_s``). On that
    clock the node does not step before the first clock is heard (its inputs wait in the inbox), a
    periodic node runs at most once per clock message, and a clock that goes back (the robot started
    again) starts its schedule anew. Hearing a clock does not switch a node to it: which clock a node
    runs on is chosen at its start (``sarbot node NAME --sim-time``), so its stamps never mix two clocks.

    ``catch_up``: topics the node subscribes whose latest message it asks the bus for, every second
    until one has come (a node started again mid-mission, or before the robot's session reached it,
    gets the waypoint list sent before it heard it); none answering is no error."""
    inbox = Inbox(node.subscribes)
    lock = threading.Lock()
    wake = threading.Event()
    clock: list[int] = []  # the latest clock heard (sim_time)

    def deliver(topic: str):
        def put(msg: msgs.Message) -> None:
            with lock:
                inbox.put(topic, msg)
            if topic == node.trigger:
                wake.set()
        return put

    def tick(msg: msgs.Clock) -> None:
        with lock:
            clock[:] = [msg.stamp_ns]
        wake.set()

    if sim_time:
        bus.subscribe("clock", tick)
    for t in node.subscribes:
        bus.subscribe(t, deliver(t))
    wanted = [t for t in catch_up if t in node.subscribes]

    def ask() -> None:  # until a message of each topic came (asked for or published), every second
        while wanted and not stop.is_set():
            for t in list(wanted):
                with lock:
                    has = inbox.latest(t) is not None
                if not has:
                    for msg in bus.query(t, timeout_s=1.0)[-1:]:
                        deliver(t)(msg)
                        has = True
                if has:
                    wanted.remove(t)
            stop.wait(1.0)

    if wanted:
        threading.Thread(target=ask, name=f"{node.name}-catch-up", daemon=True).start()
    last: int | None = None
    steps = errors = restarts = 0
    while not stop.is_set():
        wake.wait(poll_s if node.trigger else min(poll_s, node.period_s or poll_s))
        wake.clear()
        with lock:
            if sim_time:
                if not clock:
                    continue
                now = clock[0]
                if last is not None and now < last:  # the robot's clock went back: a new run
                    last = None
                    restarts += 1
            else:
                now = time.time_ns()
            if not node.due(now, last, inbox):
                continue
            snapshot = inbox.take()
        last = now
        try:
            out = node.step(now, snapshot)
        except Exception as err:  # noqa: BLE001 - report and go on; the launcher restarts a dead process
            errors += 1
            print(f"sarbot: node {node.name} failed ({errors}x): {type(err).__name__}: {err}", file=sys.stderr)
            continue
        steps += 1
        for topic, msg in out:
            bus.publish(topic, msg)
    node.close()
    counts = {"steps": steps, "errors": errors, "dropped": dict(bus.dropped), "received": dict(bus.received)}
    if sim_time:
        counts.update(clock_ns=clock[0] if clock else None, clock_restarts=restarts)
    return counts
