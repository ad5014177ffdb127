"""Closed-loop 2-D demo: a scripted scene, the real behaviours, fusion, safety layer and navigation.

Each tick (``dt_s``): the simulated receiver reports the pose as an NMEA GGA
sentence (with noise), parsed and converted to the map frame (ENU at the datum);
the waypoint tracker and the A* planner (on the occupancy grid of obstacle points
seen so far) give the go-to-goal target; the simulated camera gives the obstacle
function f(α); the fusion picks (v, α); the safety layer caps it; the unicycle
base moves. :func:`run_demo` returns the mission figures and, for one tick, the
behaviours' objectives for the heat maps.
"""

from __future__ import annotations

import datetime as dt
import math
from dataclasses import dataclass, field

import numpy as np

from sarbot.config import Config
from sarbot.control.behaviours import NS, JoystickInput, ObstacleInput
from sarbot.control.fusion import FusionResult, fusion_from_config
from sarbot.control.safety import ObstacleMemory, SafetyLayer
from sarbot.control.scenes import Scene
from sarbot.control.sim2d import ScanCamera, UnicycleBase
from sarbot.navigation.geodesy import LocalFrame
from sarbot.navigation.nmea import format_gga, parse_nmea
from sarbot.navigation.navigator import Navigator


@dataclass
class Snapshot:
    """The tick kept for the heat maps."""

    t_s: float
    pose: tuple[float, float, float]
    result: FusionResult
    target: tuple[float, float]


@dataclass
class DemoResult:
    scene: str
    strategy: str
    lam: float | None
    waypoints_total: int
    waypoints_reached: int
    collisions: int
    path_length_m: float
    time_s: float
    completed: bool
    replans: int
    trajectory: np.ndarray  # (T, 3) x, y, yaw in the map frame
    seen_cells: np.ndarray = field(repr=False, default=None)  # (K, 2) centres of occupied grid cells
    planned: np.ndarray | None = field(repr=False, default=None)  # last planned path (M, 2)
    waypoints_xy: np.ndarray = field(repr=False, default=None)
    snapshot: Snapshot | None = field(repr=False, default=None)
    reach_radius_m: float = 1.5
    mean_weights: dict[str, float] = field(default_factory=dict)
    used_map: bool = True

    def as_dict(self) -> dict:
        return {
            "scene": self.scene,
            "strategy": self.strategy,
            "lambda": self.lam,
            "waypoints_total": self.waypoints_total,
            "waypoints_reached": self.waypoints_reached,
            "collisions": self.collisions,
            "path_length_m": round(self.path_length_m, 3),
            "time_s": round(self.time_s, 2),
            "completed": self.completed,
            "replans": self.replans,
            "mean_weights": {k: round(v, 3) for k, v in self.mean_weights.items()},
            "map": self.used_map,
        }


def camera_from_config(cfg: Config) -> ScanCamera:
    """The simulated obstacle function with the camera's FOV and the traversability mapping of f."""
    fov = 2.0 * math.atan(cfg.camera.width / (2.0 * cfg.camera.fx))
    t = cfg.traversability
    return ScanCamera(fov_rad=fov, inflate_m=t.inflate_m, stop_distance_m=t.stop_distance_m,
                      free_distance_m=t.free_distance_m)


def run_demo(scene: Scene, cfg: Config | None = None, strategy: str | None = None, lam: float | None = None,
             seed: int = 0, dt_s: float = 0.1, gps_noise_m: float = 0.03, use_map: bool = True) -> DemoResult:
    """Drive ``scene`` closed-loop; deterministic for a given ``seed`` (GPS noise, phantoms).

    ``use_map=False`` is the purely reactive ablation: nothing is put on the
    planner's map, so the target is always on the straight line to the waypoint.
    """
    cfg = cfg or Config()
    if not dt_s > 0:
        raise ValueError(f"dt_s must be > 0, got {dt_s}")
    rng = np.random.default_rng(seed)
    nav_cfg = cfg.navigation
    frame = LocalFrame.from_config(nav_cfg)
    geo = [frame.to_geodetic(x, y)[:2] for x, y in scene.waypoints_enu]
    x0, x1, y0, y1 = scene.bounds
    nav = Navigator.from_config(geo, nav_cfg, ((x0 + x1) / 2, (y0 + y1) / 2), size_m=max(x1 - x0, y1 - y0) + 20.0)
    fusion = fusion_from_config(cfg.control, strategy, lam)
    scfg = cfg.control.safety
    safety = SafetyLayer.from_config(scfg)
    memory = ObstacleMemory(scfg.memory_distance_m, scfg.memory_radius_m)
    camera = camera_from_config(cfg)
    base = UnicycleBase(*scene.start, turn_time_constant_s=cfg.control.turn_time_constant_s,
                        max_turn_rate_radps=cfg.control.max_turn_rate_radps)
    obstacles = scene.obstacles
    snapshot = None
    traj = [base.pose]
    wsum = {n: 0.0 for n in fusion.names}
    ticks = 0
    steps = int(math.ceil(scene.time_limit_s / dt_s))
    t = 0.0
    for k in range(steps + 1):
        t = k * dt_s
        now = int(round(t * NS))
        # the receiver reports the (noisy) position as NMEA; heading comes from the pose source
        lat, lon, alt = frame.to_geodetic(base.x + rng.normal(0, gps_noise_m), base.y + rng.normal(0, gps_noise_m), 0.0)
        stamp = (dt.datetime(2026, 1, 1) + dt.timedelta(seconds=t)).time()
        fix = parse_nmea(format_gga(lat, lon, alt, stamp))
        seen = camera.visible_points(obstacles, base.pose)
        memory.add(seen, base.path_length_m)
        out = nav.step(fix, base.yaw, seen if use_map else None, now)
        if out.done:
            break
        alpha, f, nearest = camera.sense(obstacles, base.pose, rng, scene.phantom_rate)
        obs_in = ObstacleInput(alpha, f, nearest, now)
        inputs = {"avoid_obstacles": obs_in, "go_to_goal": out.goal}
        if scene.joystick is not None:
            stick = scene.joystick(t)
            if stick is not None:
                inputs["obey_joystick"] = JoystickInput(stick[0], stick[1], now)
        want_snap = snapshot is None and np.nanmin(nearest) < 3.0
        known = memory.local(base.pose, base.path_length_m)
        res = fusion.tick(inputs, now, keep_maps=want_snap,
                          speed_limit=lambda a: safety.speed_limits(a, obs_in, now, known))
        if want_snap:
            target = (out.goal.target_x_m, out.goal.target_y_m) if out.goal else (np.nan, np.nan)
            snapshot = Snapshot(t, base.pose, res, target)
        for n in wsum:
            wsum[n] += res.weights[n]
        ticks += 1
        cmd = safety.apply(res.v_mps, res.alpha_rad, now, obs_in, now, known)
        base.step(cmd.v_mps, cmd.alpha_rad, dt_s, obstacles)
        traj.append(base.pose)
    planner, tracker, path = nav.planner, nav.tracker, nav.path
    seen = np.argwhere(planner.grid.occupied)
    seen_xy = np.array([planner.grid.center(r, c) for r, c in seen]) if seen.size else np.zeros((0, 2))
    return DemoResult(
        scene=scene.name, strategy=fusion.strategy.name, lam=fusion.strategy.lam,
        waypoints_total=len(nav.waypoints), waypoints_reached=tracker.reached, collisions=base.collisions,
        path_length_m=base.path_length_m, time_s=t, completed=tracker.done, replans=nav.replans,
        trajectory=np.array(traj), seen_cells=seen_xy, planned=None if path is None else path.points,
        waypoints_xy=np.array([(w.east_m, w.north_m) for w in nav.waypoints]), snapshot=snapshot,
        reach_radius_m=nav_cfg.reach_radius_m, used_map=use_map, mean_weights={n: v / max(ticks, 1) for n, v in wsum.items()},
    )
