"""The robot as one process on the bus: the mission's nodes in lockstep, every message out on Zenoh,
the operator's messages in, every victim report served to a station that starts late or restarts;
or, split across processes, with some of its nodes running elsewhere on the bus.

The world and the robot's nodes run as in a headless mission (:func:`sarbot.mission.runner.run_mission`);
an :class:`OperatorLink` node right after the world, in real time, holds each tick until the wall
clock reaches it, puts the robot's time on ``clock`` (a :class:`~sarbot.msgs.Clock` every tick, for
nodes in other processes run on it) and hands the graph what the operator sent since the last tick.
A :class:`BusTap` puts every message the graph makes on the bus; the latest report of each victim,
the waypoint list the robot follows and the mission's state are kept for ``bus.serve`` (a station
that starts late or restarts asks for them).

Split (``external``): the named nodes (of :data:`~sarbot.nodes.build.NODE_NAMES`) are left out of
the graph and run in other processes (``sarbot node NAME --connect ENDPOINT --sim-time``); an
:class:`ExternalLink` right after the operator's hands the graph, at each tick, what they published
since the last one, as it came from the bus. What came in from the bus never goes back out on it.

The victims node keeps its tracker on disk (:func:`open_victims_state`, ``mission.victims_state_path``),
so a robot restarted on the same mission goes on with the same victims and ids; the navigation node
keeps its mission progress beside it (:func:`open_navigation_state`), so the restarted robot goes on
from the waypoint it was driving to, on the map it had seen.
"""

from __future__ import annotations

import importlib
import queue
import sys
import threading
import time
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, field, fields

from sarbot import msgs
from sarbot.bus import Bus
from sarbot.config import Config
from sarbot.mission.runner import (
    MissionResult,
    MissionSpec,
    default_nodes,
    robot_nodes,
    run_mission,
)
from sarbot.nodes.base import Inbox, Node, Outbox
from sarbot.nodes.build import NODE_NAMES, build_node
from sarbot.navigation.progress import NavigationState, beside
from sarbot.victims.state import VictimsState, describe, mission_identity

OPERATOR_TOPICS = ("operator/joystick", "operator/control", "operator/waypoints")
SERVED_LATEST = ("operator/waypoints", "mission/state")  # the robot answers a query for the latest of each

# the class of each node that can run in another process (its topics, without building it)
_NODE_CLASSES = {
    "traversability": ("sarbot.nodes.traversability", "TraversabilityNode"),
    "victims": ("sarbot.nodes.victims", "VictimsNode"),
    "localization": ("sarbot.nodes.localization", "LocalizationNode"),
    "navigation": ("sarbot.nodes.navigation", "NavigationNode"),
    "control": ("sarbot.nodes.control", "ControlNode"),
}


def check_external(names: Iterable[str]) -> tuple[str, ...]:
    """The node names for ``external``, each once, in the graph's order; a name that cannot run in
    another process (``world`` and ``motors`` hold the simulator) or is no node raises ValueError."""
    names = list(names)
    for n in names:
        if n in ("world", "motors"):
            raise ValueError(f"--external: {n} cannot run in another process (world and motors hold the simulator); "
                             f"expected some of {', '.join(NODE_NAMES)}")
        if n not in NODE_NAMES:
            raise ValueError(f"--external: no node {n!r}; expected some of {', '.join(NODE_NAMES)}")
    return tuple(n for n in NODE_NAMES if n in names)


def external_topics(names: Iterable[str]) -> dict[str, tuple[str, ...]]:
    """What each named node publishes (the topics that come from the bus when it runs elsewhere)."""
    out = {}
    for n in check_external(names):
        module, cls = _NODE_CLASSES[n]
        out[n] = tuple(getattr(importlib.import_module(module), cls).publishes)
    return out


class _FromBus(Node):
    """Messages on ``topics`` from the bus into the graph at each tick, in the order they arrived.
    ``handed`` holds what the last step handed in (the tap does not send those back out); what the
    robot itself put on one of the topics (:meth:`sending`) is not taken back in."""

    def __init__(self, bus: Bus, topics: Iterable[str]):
        self.topics = tuple(topics)
        self.counts: Counter[str] = Counter()
        self.handed: dict[int, msgs.Message] = {}  # id -> message (kept alive, so no id is reused meanwhile)
        self._queue: queue.SimpleQueue[tuple[str, msgs.Message]] = queue.SimpleQueue()
        self._own: Counter[tuple[str, bytes]] = Counter()  # sent by this robot, to drop when it comes back
        self._own_lock = threading.Lock()
        for t in self.topics:
            bus.subscribe(t, lambda m, t=t: self._arrived(t, m))

    def sending(self, topic: str, msg: msgs.Message) -> None:
        """The robot puts ``msg`` on ``topic``: its copy that the bus brings back here is dropped."""
        with self._own_lock:
            self._own[topic, msgs.encode(msg)] += 1

    def _arrived(self, topic: str, msg: msgs.Message) -> None:
        if self._own:
            key = (topic, msgs.encode(msg))
            with self._own_lock:
                n = self._own.get(key, 0)
                if n:
                    if n == 1:
                        del self._own[key]
                    else:
                        self._own[key] = n - 1
                    return
        self._queue.put((topic, msg))

    def _drain(self) -> Outbox:
        out: Outbox = []
        while True:
            try:
                out.append(self._queue.get_nowait())
            except queue.Empty:
                break
        self.handed = {id(m): m for _, m in out}
        for t, _ in out:
            self.counts[t] += 1
        return out

    def came_from_bus(self, msg: msgs.Message) -> bool:
        return self.handed.get(id(msg)) is msg


class OperatorLink(_FromBus):
    """Messages from the operator (over ``bus``) into the robot's graph, at each tick; with ``realtime``
    each tick waits until its time has come on the wall clock (else the robot runs as fast as it can).
    Then the tick's time goes on ``clock`` (the robot's clock for the nodes in other processes)."""

    name = "operator_link"
    publishes = OPERATOR_TOPICS

    def __init__(self, bus: Bus, realtime: bool):
        super().__init__(bus, OPERATOR_TOPICS)
        self.bus = bus
        self.realtime = realtime
        self._t0: float | None = None
        self.late_s = 0.0  # how far behind the wall clock the robot ran at most

    @property
    def received(self) -> int:
        return sum(self.counts.values())

    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        if self.realtime:
            if self._t0 is None:
                self._t0 = time.monotonic() - now_ns / 1e9
            ahead = self._t0 + now_ns / 1e9 - time.monotonic()
            if ahead > 0:
                time.sleep(ahead)
            else:
                if self.late_s < 1.0 <= -ahead:  # say it once: this machine cannot keep real time
                    wall = time.monotonic() - self._t0
                    print(f"sarbot: this machine cannot keep real time: {now_ns / 1e9:.1f} s simulated in {wall:.1f} s; "
                          "the robot runs as fast as it can", file=sys.stderr, flush=True)
                self.late_s = max(self.late_s, -ahead)
        self.bus.publish("clock", msgs.Clock(stamp_ns=int(now_ns)))
        return self._drain()

    def status(self) -> dict:
        return {"realtime": self.realtime, "late_s": round(self.late_s, 3)}


class ExternalLink(_FromBus):
    """What the nodes running in other processes publish (``topics``: node name -> its topics), from
    the bus into the robot's graph at each tick, as it arrived since the last one."""

    name = "external_link"

    def __init__(self, bus: Bus, topics: dict[str, tuple[str, ...]]):
        self.nodes = tuple(topics)
        self.publishes = tuple(dict.fromkeys(t for ts in topics.values() for t in ts))
        super().__init__(bus, self.publishes)

    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        return self._drain()

    def status(self) -> dict:
        return {"nodes": list(self.nodes), "received": dict(sorted(self.counts.items()))}


class BusTap:
    """Every message the graph makes goes on the bus, except what came in from it (what ``links``
    handed in, and the topics in ``skip``: those the external nodes publish themselves), so nothing
    echoes back; the latest report of each victim is kept for :meth:`reports`, the latest waypoint list
    (the mission's or the operator's) and mission state for :meth:`latest` (what the robot serves)."""

    def __init__(self, bus: Bus, links: Iterable[_FromBus] = (), skip: Iterable[str] = ()):
        self.bus = bus
        self.links = list(links)
        self.skip = frozenset(skip) | {"operator/joystick", "operator/control"}  # the operator's come from the bus
        self._reports: dict[int, msgs.VictimReport] = {}
        self._latest: dict[str, msgs.Message] = {}
        self._lock = threading.Lock()

    def __call__(self, topic: str, msg: msgs.Message) -> None:
        if topic == "victims/reports":
            with self._lock:
                self._reports[msg.victim_id] = msg
        elif topic in SERVED_LATEST:
            with self._lock:
                self._latest[topic] = msg
        if topic in self.skip or any(link.came_from_bus(msg) for link in self.links):
            return
        for link in self.links:
            if topic in link.topics:  # the robot's own message (the mission's waypoints) on a topic it takes in
                link.sending(topic, msg)
        self.bus.publish(topic, msg)

    def reports(self) -> list[msgs.VictimReport]:
        with self._lock:
            return [self._reports[k] for k in sorted(self._reports)]

    def latest(self, topic: str) -> list[msgs.Message]:
        """The latest message on ``topic`` (one of :data:`SERVED_LATEST`) the graph saw, if any."""
        with self._lock:
            return [self._latest[topic]] if topic in self._latest else []


@dataclass
class RobotResult(MissionResult):
    """A finished mission of the robot on the bus; split, its report says which nodes ran in the graph
    and what came from the external ones (``external``: nodes, graph_nodes, received per topic)."""

    external: dict = field(default_factory=dict)
    navigation_state: dict = field(default_factory=dict)

    def report(self) -> dict:
        rep = super().report()
        if self.external:
            rep["external"] = self.external
        if self.navigation_state:
            rep["navigation_state"] = self.navigation_state
        return rep


def open_navigation_state(spec: MissionSpec | None, cfg: Config, victims_path: str | None = None, fresh: bool = False,
                          log=sys.stderr, path: str | None = None, who: str = "sarbot robot") -> NavigationState | None:
    """The navigation node's progress file for the mission of ``spec``: beside the victims state
    (``victims_path``, else ``mission.victims_state_path``; "" or None: none), named by
    :func:`sarbot.navigation.progress.beside`. A file that cannot be read is kept aside and a new one
    made (said in a line on ``log``); one another robot process holds raises
    :class:`~sarbot.navigation.progress.StateError`. ``fresh`` starts a new mission. ``path`` names
    the file itself instead (a navigation node in its own process); ``spec`` None: a mission known by
    the robot's name and datum alone (no scenario); ``who`` begins the lines said."""
    if path is None:
        vpath = cfg.mission.victims_state_path if victims_path is None else victims_path
        if not vpath:
            return None
        path = beside(vpath)
    nav = cfg.navigation
    state = NavigationState(path, mission_identity(cfg.mission.robot_name,
                                                   (nav.datum_lat_deg, nav.datum_lon_deg, nav.datum_alt_m),
                                                   *((spec.scenario, spec.seed) if spec else ())), fresh=fresh)
    h = state.held
    if state.notice:
        if log:
            print(f"{who}: {state.notice}", file=log, flush=True)
        return state
    if h is not None:
        what = (f"holds waypoint {min(h.index + 1, len(h.waypoints))}/{len(h.waypoints)} ({h.reached} reached, "
                f"{len(h.skipped)} given up) and {len(h.cells)} map cells; resumed if the mission's list is the same")
    else:
        what = "no mission progress kept yet"
    if log:
        print(f"{who}: navigation state {state.path}: {what}", file=log, flush=True)
    return state


def _navigation_report(state: NavigationState) -> dict:
    r = state.resumed
    return {"file": str(state.path), "resumed_at_waypoint": None if r is None else r.index,
            "reached_before": 0 if r is None else r.reached, "given_up_before": 0 if r is None else len(r.skipped),
            "map_cells_with_evidence": 0 if r is None else len(r.cells), "start": 1 if r is None else r.runs,
            "kept_aside": None if state.kept_aside is None else str(state.kept_aside), "error": state.error}


def open_victims_state(spec: MissionSpec | None, cfg: Config, path: str | None = None, fresh: bool = False,
                       log=sys.stderr, who: str = "sarbot robot") -> VictimsState | None:
    """The victims node's state file for the mission of ``spec`` (``path``, else ``mission.victims_state_path``;
    "" or None: none), opened and checked (:class:`sarbot.victims.state.VictimsState`: another mission's
    file raises :class:`~sarbot.victims.state.StateError`); ``fresh`` starts a new mission. What it
    holds goes to ``log`` in a line, begun by ``who``; ``spec`` None: a mission known by the robot's
    name and datum alone (a victims node in its own process)."""
    path = cfg.mission.victims_state_path if path is None else path
    if not path:
        return None
    nav = cfg.navigation
    state = VictimsState(path, mission_identity(cfg.mission.robot_name, (nav.datum_lat_deg, nav.datum_lon_deg, nav.datum_alt_m),
                                                *((spec.scenario, spec.seed) if spec else ())), fresh=fresh)
    s = state.saved
    if s.tracks:
        ids = [t.id for t in s.tracks]
        what = (f"resumed {len(ids)} victims (ids {', '.join(map(str, ids))}; new ones from {s.next_id}) at mission time "
                f"{s.clock_ns / 1e9:.1f} s, start {s.runs}")
    elif state.kept_aside is not None:
        what = (f"a new mission (--fresh: the old state kept as {state.kept_aside}; victim ids from {s.next_id}"
                + (f"; {state.warning}" if state.warning else "") + ")")
    else:
        what = f"no victims kept yet (start {s.runs})"
    if log:
        print(f"{who}: victims state {state.path} ({describe(state.mission)}): {what}", file=log, flush=True)
    return state


def run_robot(spec: MissionSpec, cfg: Config, listen=(), connect=(), realtime: bool = True,
              map_path=None, record=None, log=None, linger_s: float = 0.0, external: Iterable[str] = (),
              victims_state: VictimsState | None = None, navigation_state: NavigationState | None = None) -> RobotResult:
    """Run the mission of ``spec`` as the robot on the bus (robot name ``mission.robot_name``) until it
    ends; then keep serving the victim reports for ``linger_s`` (so a station can collect them).
    ``external``: names of nodes left out of the graph, their messages taken from the bus (see the module);
    they need ``realtime`` (a robot as fast as it can would not wait for them). The robot does not wait
    for them either: start them first (they connect once it listens); what goes out once, as the
    mission's waypoints at time 0 for an external navigation, reaches only the nodes already up.
    ``victims_state`` (:func:`open_victims_state`) goes to the victims node, ``navigation_state``
    (:func:`open_navigation_state`) to the navigation node; each closes its own."""
    topics = external_topics(external)
    if topics and not realtime:
        raise ValueError("external nodes need the robot in real time: as fast as it can, it would not wait for them")
    if victims_state is not None and "victims" in topics:
        raise ValueError("the victims state goes with the victims node, which runs in another process here")
    if navigation_state is not None and "navigation" in topics:
        raise ValueError("the navigation state goes with the navigation node, which runs in another process here")
    try:
        return _run_robot(spec, cfg, listen, connect, realtime, map_path, record, log, linger_s, topics, victims_state,
                          navigation_state)
    finally:
        for st in (victims_state, navigation_state):
            if st is not None:
                st.close()  # if the node was never built


def _run_robot(spec, cfg, listen, connect, realtime, map_path, record, log, linger_s, topics, victims_state,
               navigation_state) -> RobotResult:
    with Bus(cfg.mission.robot_name, listen=listen, connect=connect) as bus:
        link = OperatorLink(bus, realtime)
        ext = ExternalLink(bus, topics) if topics else None
        tap = BusTap(bus, [link, *([ext] if ext else [])], skip=ext.publishes if ext else ())
        bus.serve("victims/reports", tap.reports)
        for topic in SERVED_LATEST:
            bus.serve(topic, lambda topic=topic: tap.latest(topic))
        graph_nodes: list[str] = []

        def perception_node(name, c):
            if name == "victims" and victims_state is not None:
                from sarbot.nodes.victims import VictimsNode

                return VictimsNode(c, c.sim.camera_x_m, state=victims_state)
            return build_node(name, c)

        def builder(world, c, s):
            if ext is None and victims_state is None and navigation_state is None:
                nodes = default_nodes(world, c, s)
            else:
                perception = [perception_node(n, c) for n in ("traversability", "victims") if n not in topics]
                nodes = []
                for n in robot_nodes(world, c, s, perception):
                    if n.name in topics:
                        n.close()  # runs in another process
                    elif n.name == "navigation" and navigation_state is not None:
                        from sarbot.nodes.navigation import NavigationNode

                        n.close()
                        nodes.append(NavigationNode(None, c.navigation, c.mission, camera_x_m=c.sim.camera_x_m,
                                                    state=navigation_state))
                    else:
                        nodes.append(n)
            nodes = [nodes[0], link, *([ext] if ext else []), *nodes[1:]]
            graph_nodes[:] = [n.name for n in nodes]
            if ext is not None:
                print(f"sarbot robot: the graph runs {', '.join(graph_nodes)}; from the bus: "
                      + "; ".join(f"{n} ({', '.join(ts)})" for n, ts in topics.items()), file=sys.stderr, flush=True)
            return nodes

        res = run_mission(spec, cfg, builder=builder, taps=[tap], map_path=map_path, record=record, log=log)
        info = ({"nodes": list(topics), "graph_nodes": graph_nodes, "received": dict(sorted(ext.counts.items()))}
                if ext else {})
        result = RobotResult(**{f.name: getattr(res, f.name) for f in fields(MissionResult)}, external=info,
                             navigation_state=_navigation_report(navigation_state) if navigation_state is not None else {})
        if linger_s > 0:
            time.sleep(linger_s)
        return result
