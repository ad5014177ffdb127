"""Headless missions with sensor faults (``sarbot bench faults``): what the robot reported, how it
drove while a fault lasted and how it came back, against the same mission without the fault.

:func:`fault_builder` wraps a mission builder: a :class:`~sarbot.nodes.faults.FaultInjector` goes
on the world node's outputs (:attr:`~sarbot.nodes.world.WorldNode.output_filters`) and a
:class:`FaultProbe` after the robot's nodes samples, every ``probe_period_s`` of simulated time, the
true speed (the world's truth), the motors' command, the pose error and each node's ``degraded``
status. :func:`run_fault_mission` runs one mission so; :func:`summarize_fault_run` reads from the
samples the time to a safe stop, the speed while the fault lasted and the time to recover;
:func:`run_fault_bench` runs the baseline and one mission per fault of :data:`CATALOGUE`.
"""

from __future__ import annotations

import math
import re
import sys
from dataclasses import dataclass, field

from sarbot import msgs
from sarbot.config import Config
from sarbot.mission.runner import Builder, MissionResult, MissionSpec, default_nodes, robot_nodes, run_mission
from sarbot.mission.score import match_victims
from sarbot.nodes.base import Inbox, Node, Outbox
from sarbot.nodes.faults import Fault, FaultInjector, FaultPlan
from sarbot.nodes.world import WorldNode

STOPPED_MPS = 0.05  # the robot counts as stopped below this true speed (m/s) ...
STOP_HOLD_S = 1.0  # ... held this long
MOVING_MPS = 0.2  # and as driving again above this one
SPEED_WINDOW_S = 0.5  # true speed: the distance driven over this window of the true path

# the bench's faults: name -> (kind, duration s, parameters); each starts at the bench's --at
CATALOGUE: dict[str, tuple[str, float, dict]] = {
    "camera-stop-10s": ("camera_stop", 10.0, {}),
    "camera-stop-for-good": ("camera_stop", math.inf, {}),
    "camera-noise-10s": ("camera_corrupt", 10.0, {"mode": "noise"}),
    "camera-wrong-size-10s": ("camera_corrupt", 10.0, {"mode": "size"}),
    "camera-late-1s-10s": ("camera_late", 10.0, {"delay_s": 1.0}),
    "camera-out-of-order-10s": ("camera_reorder", 10.0, {}),
    "right-camera-black-10s": ("camera_right_dead", 10.0, {"mode": "black"}),
    "right-camera-frozen-10s": ("camera_right_dead", 10.0, {"mode": "frozen"}),
    "gps-silent-10s": ("gps_no_fix", 10.0, {"mode": "silent"}),
    "gps-quality0-10s": ("gps_no_fix", 10.0, {"mode": "quality0"}),
    "gps-jump-50m-10s": ("gps_jump", 10.0, {"offset_m": 50.0}),
    "gps-drift-0.2mps-30s": ("gps_drift", 30.0, {"rate_mps": 0.2}),
    "clock-step+5s-10s": ("clock_step", 10.0, {"step_s": 5.0}),
    "clock-step-5s-10s": ("clock_step", 10.0, {"step_s": -5.0}),
}


def catalogue_plan(name: str, at_s: float) -> FaultPlan:
    """The plan of one :data:`CATALOGUE` fault starting at ``at_s`` (s)."""
    if name not in CATALOGUE:
        raise ValueError(f"unknown fault {name!r}; expected one of {', '.join(CATALOGUE)}")
    kind, duration, params = CATALOGUE[name]
    return FaultPlan((Fault(kind, at_s, duration, dict(params)),))


@dataclass
class Sample:
    """One probe sample at ``t_s`` (s): the true position (map frame, m), the true speed and turn rate
    over the last ``SPEED_WINDOW_S`` (m/s, rad/s), the motors' command (m/s, rad) and its reason, the pose error (m; None
    before the robot is placed) and each node's ``degraded`` status (name -> text, "" when well)."""

    t_s: float
    x_m: float
    y_m: float
    speed_mps: float
    yaw_rate_radps: float
    command_mps: float
    command_alpha_rad: float
    reason: str
    pose_error_m: float | None
    degraded: dict[str, str]


class FaultProbe(Node):
    """Samples the mission for the fault's figures (see the module); publishes nothing. ``nodes`` the
    robot's nodes whose ``status()`` may hold a ``degraded`` entry."""

    name = "fault_probe"
    subscribes = ("control/motors", "localization/pose")
    publishes = ()

    def __init__(self, world: WorldNode, nodes: list[Node], period_s: float = 0.1):
        if not period_s > 0:
            raise ValueError(f"period_s must be > 0, got {period_s}")
        self.period_s = float(period_s)
        self.world = world
        self.nodes = [n for n in nodes if n is not world]
        self.samples: list[Sample] = []

    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        traj = self.world.trajectory
        t, x, y, yaw = traj[-1]
        k = len(traj) - 1
        while k > 0 and t - traj[k][0] < SPEED_WINDOW_S:
            k -= 1
        dt = t - traj[k][0]
        speed = math.hypot(x - traj[k][1], y - traj[k][2]) / dt if dt > 0 else 0.0
        turn = abs(math.remainder(yaw - traj[k][3], math.tau)) / dt if dt > 0 else 0.0
        cmd = inbox.latest("control/motors")
        pose = inbox.latest("localization/pose")
        deg = {}
        for n in self.nodes:
            st = n.status()
            if isinstance(st, dict) and "degraded" in st:
                deg[n.name] = str(st["degraded"])
        self.samples.append(Sample(
            t_s=now_ns / msgs.NS_PER_S, x_m=float(x), y_m=float(y), speed_mps=speed, yaw_rate_radps=turn,
            command_mps=0.0 if cmd is None else float(cmd.v_mps),
            command_alpha_rad=0.0 if cmd is None else float(cmd.alpha_rad), reason="" if cmd is None else cmd.reason,
            pose_error_m=None if pose is None else math.hypot(pose.x_m - x, pose.y_m - y), degraded=deg))
        return []


def fault_builder(plan: FaultPlan, seed: int = 0, base: Builder = default_nodes, probe_period_s: float = 0.1,
                  keep: dict | None = None) -> Builder:
    """A mission builder: ``base``'s nodes with ``plan`` injected on the world's sensors (randomness
    from ``seed``) and a :class:`FaultProbe` last; the injector and the probe go into ``keep``
    (``injector``, ``probe``) when given."""

    def build(world: WorldNode, cfg: Config, spec: MissionSpec) -> list[Node]:
        nodes = base(world, cfg, spec)
        injector = FaultInjector(plan, seed)
        world.output_filters.append(injector)
        probe = FaultProbe(world, nodes, probe_period_s)
        if keep is not None:
            keep.update(injector=injector, probe=probe)
        return [*nodes, probe]

    return build


def blind_nodes(world: WorldNode, cfg: Config, spec: MissionSpec) -> list[Node]:
    """The robot without its camera and perception (the world renders nothing): localization,
    navigation, control (stale traversability: ``control.safety.v_unknown_mps``), motors. For
    GPS and clock faults in quick tests."""
    world.render = False
    return robot_nodes(world, cfg, spec, [])


@dataclass
class FaultRun:
    """One mission with faults: the plan, the mission's result, the injector's counts and the samples."""

    plan: FaultPlan
    result: MissionResult
    injected: dict[str, int]
    samples: list[Sample] = field(repr=False)
    statuses: dict[str, dict] = field(default_factory=dict)  # each node's status() at the end

    def window(self, t0: float, t1: float) -> list[Sample]:
        return [s for s in self.samples if t0 <= s.t_s < t1]


def run_fault_mission(spec: MissionSpec, plan: FaultPlan, cfg: Config | None = None, base: Builder = default_nodes,
                      seed: int = 0, log=False) -> FaultRun:
    """Run one mission (:func:`~sarbot.mission.runner.run_mission`) with ``plan`` injected."""
    keep: dict = {}
    res = run_mission(spec, cfg, builder=fault_builder(plan, seed, base, keep=keep), log=log)
    probe = keep["probe"]
    return FaultRun(plan=plan, result=res, injected=dict(keep["injector"].counts), samples=probe.samples,
                    statuses={n.name: n.status() for n in probe.nodes})


def _matched_victims(report: dict, people: list[dict], match_m: float) -> set[int]:
    """Ids of the victims the reports found (the greedy nearest matching of :func:`score_victims`)."""
    return {p["id"] for p, _ in match_victims(report["victim_reports"], people, match_m).values()}


def _common(run: FaultRun) -> dict:
    """What a baseline and a run with a fault both report."""
    rep = run.result.report()
    trav, loc = run.statuses.get("traversability", {}), run.statuses.get("localization", {})
    return {
        "injected": sum(run.injected.values()),
        "waypoints_reached": rep["waypoints_reached"], "waypoints_total": rep["waypoints_total"],
        "victims_found": rep["victims_found"], "duplicate_reports": rep["duplicate_reports"],
        "false_reports": rep["false_reports"], "collisions": rep["collisions_obstacle"] + rep["collisions_person"],
        "frames_blocked": trav.get("blocked"), "blind": trav.get("blind"),
        "frames_dropped": sum(trav.get(k, 0) for k in ("late", "from_the_future", "out_of_order")) if trav else None,
        "gps_rejected": loc.get("rejected", {}).get("GPS fix beyond the gate", 0) if loc else None,
        "filter_restarts": loc.get("rejected", {}).get("restarts", 0) if loc else None,
        "stopped_reason": rep["stopped_reason"], "sim_time_s": rep["sim_time_s"], "wall_time_s": rep["wall_time_s"],
        "node_errors": rep["node_errors"],
    }


def _kind_of(text: str) -> str:
    """A degraded status's kind: its text before the first number or bracket."""
    return re.split(r"[-+(]?\d|\(", text, maxsplit=1)[0]


def summarize_fault_run(run: FaultRun, baseline: MissionResult | None = None) -> dict:
    """The figures of one run with one fault (:func:`_common` and): ``stop_s`` from the fault's start
    to the first moment the true speed stays below ``STOPPED_MPS`` for ``STOP_HOLD_S`` while the fault
    lasts (None: it did not stop), ``max_speed_mps`` the largest true speed from 2 s after the start to
    the end of the fault (what it drove at once the fault was known), ``recover_s`` from the fault's
    end until every node's degraded status is empty and the robot drives again (above
    ``MOVING_MPS``; None: not within the mission), ``degraded`` each node's degraded statuses after
    the start (the first of each kind), the pose error (largest while the fault lasted and in the 10 s
    after), victims lost (found in ``baseline``, not here) and gained."""
    f = run.plan.faults[0]
    end_t = run.result.sim_time_s
    during = run.window(f.start_s, min(f.end_s, end_t + 1))
    stop_s = None
    for k, s in enumerate(during):
        hold = [q for q in during[k:] if q.t_s < s.t_s + STOP_HOLD_S]
        if hold and hold[-1].t_s >= s.t_s + STOP_HOLD_S - 0.11 and all(q.speed_mps < STOPPED_MPS for q in hold):
            stop_s = round(s.t_s - f.start_s, 1)
            break
    later = [s for s in during if s.t_s >= f.start_s + 2.0]
    max_speed = max((s.speed_mps for s in later), default=None)
    recover_s = None
    if math.isfinite(f.end_s):
        for s in run.window(f.end_s, math.inf):
            if not any(s.degraded.values()) and s.speed_mps > MOVING_MPS:
                recover_s = round(s.t_s - f.end_s, 1)
                break
    degraded: dict[str, list[str]] = {}
    for s in run.window(f.start_s, math.inf):
        for name, text in s.degraded.items():
            seen = degraded.setdefault(name, [])
            if text and _kind_of(text) not in {_kind_of(t) for t in seen}:
                seen.append(text)
    errs = [s.pose_error_m for s in run.window(f.start_s, f.end_s + 10.0) if s.pose_error_m is not None]
    row = {"fault": f.describe(), "kind": f.kind, **_common(run), "stop_s": stop_s,
           "max_speed_mps": None if max_speed is None else round(max_speed, 2), "recover_s": recover_s,
           "degraded": {k: v for k, v in degraded.items() if v},
           "pose_error_max_m": round(max(errs), 2) if errs else None}
    if baseline is not None:
        rep, base = run.result.report(), baseline.report()
        people, match = run.result.truth["people"], run.result.cfg.mission.match_radius_m
        got, had = _matched_victims(rep, people, match), _matched_victims(base, people, match)
        row.update(baseline_waypoints=base["waypoints_reached"], baseline_victims=base["victims_found"],
                   baseline_duplicates=base["duplicate_reports"], victims_lost=len(had - got),
                   victims_gained=len(got - had))
    return row


def baseline_row(run: FaultRun) -> dict:
    """The row of the mission without a fault."""
    errs = [s.pose_error_m for s in run.samples if s.pose_error_m is not None]
    return {"fault": "none (baseline)", "kind": "none", **_common(run),
            "pose_error_max_m": round(max(errs), 2) if errs else None}


def run_fault_bench(scenario: str = "field", seed: int = 3, resolution: tuple[int, int] | None = (320, 240),
                    time_limit_s: float = 90.0, at_s: float = 20.0, names=None, cfg: Config | None = None,
                    log=None, out_path=None) -> list[dict]:
    """The baseline mission, then one mission per fault ``names`` (default all of :data:`CATALOGUE`),
    each starting at ``at_s``; rows of :func:`baseline_row` and :func:`summarize_fault_run`. With
    ``out_path`` the rows so far are written there (JSON) after each mission, and rows already there
    from a run with the same arguments and config are taken instead of run again (the baseline is
    run again when a fault's row is missing: the fault rows are scored against it)."""
    import json
    from pathlib import Path

    names = list(CATALOGUE) if names is None else list(names)
    plans = [catalogue_plan(n, at_s) for n in names]  # every name checked before the first mission
    if not (math.isfinite(time_limit_s) and at_s < time_limit_s):
        raise ValueError(f"the faults start at {at_s:g} s, after the time limit {time_limit_s:g} s")
    stream = sys.stderr if log is None else log
    spec = MissionSpec(scenario, int(seed), resolution=resolution, time_limit_s=time_limit_s)
    if stream:
        print(f"faults: baseline, {scenario} seed {seed}", file=stream, flush=True)
    stamp = {"config": (cfg or Config()).model_dump(mode="json", by_alias=True), "scenario": scenario, "seed": int(seed),
             "resolution": None if resolution is None else list(resolution), "time_limit_s": time_limit_s, "at_s": at_s}
    out = None if out_path is None else Path(out_path)
    done: dict[str, dict] = {}
    if out is not None and out.exists():
        try:
            old = json.loads(out.read_text())
            if old.get("run") == stamp:
                done = {r["name"]: r for r in old["rows"]}
        except (ValueError, KeyError, TypeError):
            done = {}

    def keep(rows: list[dict]) -> None:
        if out is not None:
            tmp = out.with_name(out.name + ".part")
            tmp.write_text(json.dumps({"run": stamp, "rows": rows}, indent=1))
            tmp.replace(out)  # never a half-written file

    if "baseline" in done and all(n in done for n in names):
        return [done["baseline"]] + [done[n] for n in names]
    base_run = run_fault_mission(spec, FaultPlan(()), cfg, log=False)
    base = base_run.result
    rows = [{"name": "baseline", **baseline_row(base_run)}]
    keep(rows)
    for k, (name, plan) in enumerate(zip(names, plans), 1):
        if stream:
            print(f"faults: {k}/{len(names)} {name}", file=stream, flush=True)
        if name in done and done[name].get("baseline_waypoints") == rows[0]["waypoints_reached"]:
            rows.append(done[name])
            keep(rows)
            continue
        run = run_fault_mission(spec, plan, cfg, log=False)
        rows.append({"name": name, **summarize_fault_run(run, base)})
        keep(rows)
        if stream:
            r = rows[-1]
            print(f"faults: {name}: waypoints {r['waypoints_reached']}/{r['baseline_waypoints']}, victims lost "
                  f"{r['victims_lost']}, stop {r['stop_s']}, recover {r['recover_s']}, {r['stopped_reason']} "
                  f"({r['wall_time_s']:.0f} s wall)", file=stream, flush=True)
    return rows
