"""A headless mission: the robot's nodes and the simulated world stepped in lockstep, scored on the truth.

:func:`run_mission` builds the simulator for a scenario and seed, the world node on it and the
robot's nodes from one builder (:func:`default_nodes`: world, traversability, victims,
localization, navigation, control, motors, in that order), and ticks the
:class:`~sarbot.nodes.graph.Graph` every physics period (``sim.control_period_s``) of simulated
time until the navigator says every waypoint is reached or given up, the robot is stuck (it stayed within
``mission.stuck_distance_m`` of one place for ``mission.stuck_time_s``), it leaves the site (its true position
within 0.5 m of the height field's edge), or ``mission.time_limit_s``. Nothing
else advances the clock, so the same scenario, seed and config give the same report bit for bit
(except ``wall_time_s`` and ``real_time_factor``).

The report (:meth:`MissionResult.report`) scores against the simulator's truth, which only the
world node holds: waypoints the true path reached, collisions with obstacles and people, victims
found by the reports (:mod:`sarbot.mission.score`), the localization's error, path length,
simulated and wall time, why it stopped. ``taps`` see every message (a recorder).
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field
from typing import Callable, Iterable

import numpy as np

from sarbot import msgs
from sarbot.config import Config
from sarbot.mission.score import collision_episodes, score_victims, waypoint_closest_m, waypoints_reached
from sarbot.nodes.base import Node
from sarbot.nodes.build import build_node
from sarbot.nodes.control import ControlNode
from sarbot.nodes.graph import Graph, Tap
from sarbot.nodes.motors import MotorsNode
from sarbot.nodes.navigation import NavigationNode, waypoint_list
from sarbot.nodes.world import WorldNode


@dataclass(frozen=True)
class MissionSpec:
    """What to run: ``scenario`` and ``seed`` (the world), the fusion ``strategy`` (None: the
    config's) and ``lam`` (None: the config's), the camera ``resolution`` (width, height; None: the
    config's) and ``time_limit_s`` (None: ``mission.time_limit_s``)."""

    scenario: str = "field"
    seed: int = 0
    strategy: str | None = None
    lam: float | None = None
    resolution: tuple[int, int] | None = None
    time_limit_s: float | None = None


Builder = Callable[[WorldNode, Config, MissionSpec], list[Node]]


def mission_config(cfg: Config, spec: MissionSpec) -> Config:
    """``cfg`` with the spec's overrides: ``control.fusion.lambda``, the camera rig scaled to the
    resolution (every node then sees the rig the simulator renders), ``mission.time_limit_s``."""
    from sarbot.control.fusion import STRATEGIES
    from sarbot.sim.scenarios import check_scenario_name
    from sarbot.sim.world import stereo_camera

    check_scenario_name(spec.scenario)
    if spec.strategy is not None and spec.strategy not in STRATEGIES:
        raise ValueError(f"unknown fusion strategy {spec.strategy!r}; expected one of {', '.join(sorted(STRATEGIES))}")
    if not (isinstance(spec.seed, int) and spec.seed >= 0):
        raise ValueError(f"seed must be an integer >= 0, got {spec.seed!r}")
    upd = {}
    if spec.lam is not None:
        if not (math.isfinite(spec.lam) and 0.0 <= spec.lam <= 1.0):
            raise ValueError(f"lambda must lie in [0, 1], got {spec.lam}")
        fusion = cfg.control.fusion.model_copy(update={"lam": float(spec.lam)})
        upd["control"] = cfg.control.model_copy(update={"fusion": fusion})
    if spec.resolution is not None:
        w, h = spec.resolution
        if not (isinstance(w, int) and isinstance(h, int) and 16 <= w <= 4096 and 16 <= h <= 4096):
            raise ValueError(f"resolution must be WxH with 16 <= W, H <= 4096 pixels, got {w}x{h}")
        rig = stereo_camera(cfg.camera, w, h)
        upd["camera"] = cfg.camera.model_copy(update={"width": rig.width, "height": rig.height, "fx": rig.fx,
                                                      "fy": rig.fy, "cx": rig.cx, "cy": rig.cy})
    if spec.time_limit_s is not None:
        if not (math.isfinite(spec.time_limit_s) and spec.time_limit_s > 0):
            raise ValueError(f"time limit must be > 0 s, got {spec.time_limit_s}")
        upd["mission"] = cfg.mission.model_copy(update={"time_limit_s": float(spec.time_limit_s)})
    return cfg.model_copy(update=upd) if upd else cfg


def robot_nodes(world: WorldNode, cfg: Config, spec: MissionSpec, perception: Iterable[Node]) -> list[Node]:
    """The mission's node list around the given perception nodes: world, perception…, localization,
    navigation, control (the spec's strategy), motors (driving the world)."""
    m = cfg.mission
    return [world, *perception, build_node("localization", cfg), build_node("navigation", cfg),
            ControlNode(cfg.control, spec.strategy, m, cfg.sim.camera_x_m),
            MotorsNode(world, cfg.control.safety.command_timeout_s, cfg.sim.control_period_s)]


def default_nodes(world: WorldNode, cfg: Config, spec: MissionSpec) -> list[Node]:
    """The robot's nodes: world, traversability, victims, localization, navigation, control, motors."""
    try:
        perception = [build_node("traversability", cfg), build_node("victims", cfg)]
    except ImportError as err:
        raise ValueError(f"the perception nodes are not available ({err}); a mission needs "
                         "sarbot.nodes.traversability and sarbot.nodes.victims") from None
    return robot_nodes(world, cfg, spec, perception)


class _Watch:
    """A tap that keeps what the report needs from the messages: the mission state, the latest report
    of each victim, the estimated path and (the truth being the world's) the localization error."""

    def __init__(self, world: WorldNode):
        self.world = world
        self.state: msgs.MissionState | None = None
        self.reports: dict[int, msgs.VictimReport] = {}
        self.pose_errors: list[float] = []
        self.estimated: list[tuple[float, float]] = []

    def __call__(self, topic: str, msg: msgs.Message) -> None:
        if topic == "mission/state":
            self.state = msg
        elif topic == "victims/reports":
            self.reports[msg.victim_id] = msg
        elif topic == "localization/pose":
            x, y, _ = self.world.sim.pose()  # the world has stepped to this tick: the same time as the pose
            self.pose_errors.append(math.hypot(msg.x_m - x, msg.y_m - y))
            self.estimated.append((msg.x_m, msg.y_m))


def _stayed(traj: list[tuple[float, float, float, float]], k: int, radius_m: float) -> bool:
    """Whether the last ``k`` ticks of the true ``traj`` (t, x, y, yaw) all lie within ``radius_m`` of where
    they began: the robot stood (or rocked) there. Not the net move alone: a robot that drove 15 m out
    and came back in the window moved, and was taken as stuck while driving at 1 m/s (passages 46)."""
    w = np.asarray(traj[-1 - k:], dtype=float)[:, 1:3]
    return bool(np.hypot(*(w - w[0]).T).max() < radius_m)


@dataclass
class MissionResult:
    """A finished mission: the spec and config it ran with, why it stopped, times, the truth and what
    the robot reported. :meth:`report` is the JSON report."""

    spec: MissionSpec
    cfg: Config
    strategy: str
    lam: float | None
    stopped_reason: str
    sim_time_s: float
    wall_time_s: float
    truth: dict
    reports: list[msgs.VictimReport]
    estimated_path: np.ndarray
    pose_errors: list[float]
    waypoints_reached_robot: int
    waypoints_given_up: int = 0
    held_replans: int = 0  # times the robot, held in place, took the way ahead as blocked and replanned
    node_errors: dict[str, int] = field(default_factory=dict)
    messages: dict[str, int] = field(default_factory=dict)
    camera_frames: int = 0
    recording: dict | None = None  # Recorder.status() at its close (``--record``: the file left, its state), else None

    def report(self) -> dict:
        cfg, t = self.cfg, self.truth
        rep = [{"victim_id": r.victim_id, "kind": r.kind, "east_m": r.east_m, "north_m": r.north_m,
                "lat_deg": r.lat_deg, "lon_deg": r.lon_deg, "confidence": r.confidence, "sightings": r.sightings}
               for r in self.reports]
        vic = score_victims(rep, t["people"], cfg.mission.match_radius_m)
        for r, v in zip(rep, vic.pop("verdicts")):
            r["verdict"] = v
        traj = t["trajectory"]
        col = collision_episodes(t["collisions"])
        r3 = lambda x: None if x is None else round(float(x), 3)  # noqa: E731
        return {
            "scenario": self.spec.scenario, "seed": self.spec.seed, "strategy": self.strategy, "lambda": self.lam,
            "resolution": f"{cfg.camera.width}x{cfg.camera.height}",
            "waypoints_total": len(t["waypoints"]),
            "waypoints_reached": waypoints_reached(traj[:, 1:3], t["waypoints"], cfg.mission.waypoint_radius_m),
            "waypoints_reached_robot": self.waypoints_reached_robot,
            "waypoints_given_up": self.waypoints_given_up,
            "held_replans": self.held_replans,
            "waypoint_closest_m": waypoint_closest_m(traj[:, 1:3], t["waypoints"]),
            "collisions_obstacle": sum(c["with"] == "obstacle" for c in col),
            "collisions_person": sum(c["with"] == "person" for c in col),
            "contacts": len(t["collisions"]),
            "victims_total": vic["victims_total"], "victims_found": vic["victims_found"],
            "false_reports": vic["false_reports"], "duplicate_reports": vic["duplicate_reports"],
            "responder_reports": vic["responder_reports"],
            "victim_position_error_m": r3(vic["victim_position_error_m"]),
            "pose_error_m": r3(np.mean(self.pose_errors)) if self.pose_errors else None,
            "pose_error_max_m": r3(np.max(self.pose_errors)) if self.pose_errors else None,
            "sim_time_s": round(self.sim_time_s, 3), "wall_time_s": round(self.wall_time_s, 2),
            "real_time_factor": round(self.sim_time_s / self.wall_time_s, 3) if self.wall_time_s > 0 else None,
            "path_length_m": r3(t["path_length_m"]), "stopped_reason": self.stopped_reason,
            "camera_frames": self.camera_frames, "node_errors": dict(self.node_errors), "messages": dict(self.messages),
            "collisions": [{k: (round(v, 3) if isinstance(v, float) else v) for k, v in c.items()} for c in col],
            "victim_reports": [{k: (round(v, 8 if k.endswith("deg") else 3) if isinstance(v, float) else v)
                                for k, v in r.items()} for r in rep],
            "mujoco_warnings": t["warnings"],
            **({} if self.recording is None else {"recording": self.recording}),
        }


def run_mission(spec: MissionSpec, cfg: Config | None = None, builder: Builder = default_nodes,
                taps: Iterable[Tap] = (), map_path=None, record=None, log=None) -> MissionResult:
    """Run one mission to its end (see the module's docstring); progress lines go to ``log``
    (default stderr; False: none). The operator's waypoints (the scenario's) go out on
    ``operator/waypoints`` at time 0. With ``map_path`` the mission map is written there (PNG,
    :func:`sarbot.mission.maps.draw_mission_map`); with ``record`` every topic goes to that MCAP file
    (:class:`sarbot.log.Recorder`, with the effective config and the tick for ``sarbot replay``).
    Ctrl-C ends it with ``stopped_reason`` "interrupted"."""
    from sarbot.sim.world import Simulator

    cfg = mission_config(cfg or Config(), spec)
    m = cfg.mission
    stream = sys.stderr if log is None else log
    sim = Simulator(spec.scenario, cfg).reset(spec.seed)
    world = WorldNode(sim, m)
    graph = recorder = None
    try:
        nodes = builder(world, cfg, spec)
        if not nodes or nodes[0] is not world:
            raise ValueError("a mission builder must return the node list with the given world node first")
        watch = _Watch(world)
        taps = list(taps)
        tick = world.tick_ns
        if record is not None:
            from sarbot.log import Recorder

            mib = 1024 * 1024
            recorder = Recorder(record, thin_below_bytes=int(m.record_thin_below_mib * mib),
                                close_below_bytes=int(m.record_close_below_mib * mib))
            recorder.describe_run(cfg, tick_ns=tick, scenario=spec.scenario, seed=spec.seed,
                                  strategy=spec.strategy or cfg.control.fusion.strategy)
            taps.append(recorder)
        graph = Graph(nodes, taps=[watch, *taps])
        graph.publish("operator/waypoints", waypoint_list(sim.scenario.waypoints, cfg.navigation, stamp_ns=0))
        limit_k = int(math.ceil(m.time_limit_s * msgs.NS_PER_S / tick))
        stuck_k = max(1, int(round(m.stuck_time_s * msgs.NS_PER_S / tick)))
        check_k = max(1, int(round(msgs.NS_PER_S / tick)))
        progress_k = max(1, int(round(m.progress_period_s * msgs.NS_PER_S / tick)))
        site_half = sim.scenario.terrain.half_size_m - 0.5
        t0 = time.perf_counter()
        reason, k = "time limit", 0
        try:
            while True:
                graph.tick(k * tick)
                if watch.state is not None and watch.state.done:
                    reason = "all waypoints done"
                    break
                if k >= limit_k:
                    break
                traj = world.trajectory
                if abs(traj[-1][1]) > site_half or abs(traj[-1][2]) > site_half:
                    reason = "left the site"  # beyond the height field there is no ground: the run is over
                    break
                if k >= stuck_k and k % check_k == 0 and len(traj) > stuck_k and _stayed(traj, stuck_k, m.stuck_distance_m):
                    reason = "stuck"
                    break
                if stream and k and k % progress_k == 0:
                    st = watch.state
                    wp = f"waypoint {st.waypoint_index + 1}/{st.waypoints_total}" if st else "no mission state"
                    print(f"{spec.scenario} seed {spec.seed}: t={sim.time_s:.0f} s, {wp}, {len(watch.reports)} victim "
                          f"reports, {len(sim.collisions)} contacts ({time.perf_counter() - t0:.0f} s wall)",
                          file=stream, flush=True)
                k += 1
        except KeyboardInterrupt:
            reason = "interrupted"
        wall = time.perf_counter() - t0
        ctl = next((n for n in nodes if isinstance(n, ControlNode)), None)
        navn = next((n for n in nodes if isinstance(n, NavigationNode)), None)
        name, lam = ctl.strategy if ctl is not None else (spec.strategy or cfg.control.fusion.strategy, None)
        res = MissionResult(
            spec=spec, cfg=cfg, strategy=name, lam=lam, stopped_reason=reason, sim_time_s=sim.time_s, wall_time_s=wall,
            truth=world.truth(), reports=[watch.reports[i] for i in sorted(watch.reports)],
            estimated_path=np.array(watch.estimated).reshape(-1, 2), pose_errors=watch.pose_errors,
            waypoints_reached_robot=navn.navigator.tracker.reached if navn is not None and navn.navigator else 0,
            waypoints_given_up=len(navn.navigator.tracker.skipped) if navn is not None and navn.navigator else 0,
            held_replans=navn.navigator.held_count if navn is not None and navn.navigator else 0,
            node_errors=dict(graph.errors), messages=dict(sorted(graph.published.items())), camera_frames=world.frames)
        if recorder is not None:  # closed here so that the report says what the log holds
            recorder.close()
            res.recording, recorder = recorder.status(), None
        if stream:
            r = res.report()
            print(f"{spec.scenario} seed {spec.seed}: {reason} at t={res.sim_time_s:.1f} s; waypoints "
                  f"{r['waypoints_reached']}/{r['waypoints_total']}, collisions {r['collisions_obstacle']} obstacle "
                  f"{r['collisions_person']} person, victims {r['victims_found']}/{r['victims_total']}, "
                  f"{r['false_reports']} false reports ({wall:.1f} s wall, x{r['real_time_factor']} real time)",
                  file=stream, flush=True)
        if map_path is not None:
            from sarbot.mission.maps import write_mission_map

            write_mission_map(sim, res, map_path)
        return res
    finally:
        if recorder is not None:
            recorder.close()
        if graph is not None:
            graph.close()
        else:
            world.close()
