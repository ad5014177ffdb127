"""Closed-loop 2-D demo: a scripted scene, the real behaviours, fusion, safety layer and navigation.

Each tick (``dt_s``): the simulated receiver reports the pose as an NMEA GGA
sentence (with noise), parsed into a :class:`sarbot.msgs.GnssFix` and converted to
the map frame (ENU at the datum); the waypoint tracker and the A* planner (on the
occupancy grid of obstacle points seen so far) give the go-to-goal target (a
:class:`sarbot.msgs.Goal`); the simulated camera gives the obstacle function f(α)
(a :class:`sarbot.msgs.Traversability`); the robot's control loop,
:meth:`sarbot.control.core.ControlCore.step`, fuses, remembers the obstacle points
and caps the speed; the unicycle base drives its :class:`sarbot.msgs.MotorCommand`. :func:`run_demo` returns the mission figures and, for one tick, the
behaviours' objectives for the heat maps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sarbot.config import Config
from sarbot.control.core import ControlCore, ControlInputs
from sarbot.control.fusion import FusionResult
from sarbot.control.scenes import Scene
from sarbot.control.sim2d import ScanCamera, UnicycleBase
from sarbot.msgs import NS_PER_S, Joystick, Pose, Traversability
from sarbot.navigation.geodesy import LocalFrame
from sarbot.navigation.navigator import Navigator
from sarbot.navigation.nmea import format_gga, parse_nmea

GPS_NOISE_M = 0.03  # standard deviation of the simulated receiver's position noise (m)
MAX_GPS_NOISE_M = 10.0  # more is no receiver to navigate by: the scenes' gaps are 1-2 m, their waypoints 10-20 m apart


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
    reach_radius_m: float
    seen_cells: np.ndarray = field(repr=False, default=None)  # (K, 2) centres of occupied grid cells
    planned: np.ndarray | None = field(repr=False, default=None)  # last planned path (M, 2)
    waypoints_xy: np.ndarray = field(repr=False, default=None)
    snapshot: Snapshot | None = field(repr=False, default=None)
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


def run_demo(scene: Scene, cfg: Config | None = None, strategy: str | None = None, seed: int = 0, dt_s: float = 0.1,
             gps_noise_m: float = GPS_NOISE_M, use_map: bool = True) -> DemoResult:
    """Drive ``scene`` closed-loop; deterministic for a given ``seed`` (GPS noise, phantoms).

    ``strategy`` (a name) instead of ``control.fusion.strategy``; λ is ``control.fusion.lam``
    of ``cfg``. ``use_map=False`` is the purely reactive ablation: nothing is put on the
    planner's map, so the target is always on the straight line to the waypoint.
    """
    cfg = cfg or Config()
    if not (math.isfinite(dt_s) and 0 < dt_s <= 1.0):
        raise ValueError(f"dt_s must be more than 0 and at most 1 s, got {dt_s}")
    if not 0.0 <= gps_noise_m <= MAX_GPS_NOISE_M:
        raise ValueError(f"gps_noise_m must be 0 to {MAX_GPS_NOISE_M:g} m, got {gps_noise_m:g}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a whole number >= 0, got {seed!r}")
    rng = np.random.default_rng(seed)
    nav_cfg = cfg.navigation
    frame = LocalFrame.from_config(nav_cfg)
    geo = [frame.to_geodetic(x, y)[:2] for x, y in scene.waypoints_enu]
    x0, x1, y0, y1 = scene.bounds
    nav = Navigator.from_config(geo, nav_cfg, ((x0 + x1) / 2, (y0 + y1) / 2), size_m=max(x1 - x0, y1 - y0) + 20.0)
    core = ControlCore(cfg.control, strategy)
    camera = ScanCamera.from_config(cfg)
    base = UnicycleBase.from_config(scene.start, cfg.control)
    obstacles = scene.obstacles
    snapshot = None
    traj = [base.pose]
    wsum = {n: 0.0 for n in core.fusion.names}
    ticks = 0
    steps = int(math.ceil(scene.time_limit_s / dt_s))
    t = 0.0
    for k in range(steps + 1):
        t = k * dt_s
        now = int(round(t * NS_PER_S))
        # the receiver reports the (noisy) position as NMEA; heading comes from the pose source
        lat, lon, alt = frame.to_geodetic(base.x + rng.normal(0, gps_noise_m), base.y + rng.normal(0, gps_noise_m), 0.0)
        fix = parse_nmea(format_gga(lat, lon, alt, t), stamp_ns=now)
        seen = camera.visible_points(obstacles, base.pose)
        out = nav.step(fix, base.yaw, seen if use_map else None, now)
        if out.done:
            break
        alpha, f, nearest = camera.sense(obstacles, base.pose, rng, scene.phantom_rate)
        stick = scene.joystick(t) if scene.joystick is not None else None
        want_snap = snapshot is None and np.nanmin(nearest) < 3.0
        step = core.step(ControlInputs(
            now_ns=now,
            joystick=None if stick is None else Joystick(v_mps=stick[0], alpha_rad=stick[1], stamp_ns=now),
            traversability=Traversability(alpha_rad=alpha, f=f, nearest_m=nearest, stamp_ns=now),
            goal=out.goal,
            pose=Pose(x_m=base.x, y_m=base.y, yaw_rad=base.yaw, stamp_ns=now),
            odometer_m=base.path_length_m,
            obstacle_points=seen,
            keep_maps=want_snap,
        ))
        res = step.fusion
        if want_snap:
            target = (out.goal.target_x_m, out.goal.target_y_m) if out.goal else (np.nan, np.nan)
            snapshot = Snapshot(t, base.pose, res, target)
        for n in wsum:
            wsum[n] += res.weights[n]
        ticks += 1
        base.step(step.motor.v_mps, step.motor.alpha_rad, dt_s, obstacles)
        traj.append(base.pose)
    planner, tracker, path = nav.planner, nav.tracker, nav.path
    seen = np.argwhere(planner.grid.occupied)
    seen_xy = np.array([planner.grid.center(r, c) for r, c in seen]) if seen.size else np.zeros((0, 2))
    strat = core.fusion.strategy
    return DemoResult(
        scene=scene.name, strategy=strat.name, lam=strat.lam,
        waypoints_total=len(nav.waypoints), waypoints_reached=tracker.reached, collisions=base.collisions,
        path_length_m=base.path_length_m, time_s=t, completed=tracker.done, replans=nav.replans,
        trajectory=np.array(traj), reach_radius_m=nav_cfg.reach_radius_m, seen_cells=seen_xy,
        planned=None if path is None else path.points,
        waypoints_xy=np.array([(w.east_m, w.north_m) for w in nav.waypoints]), snapshot=snapshot,
        used_map=use_map, mean_weights={n: v / max(ticks, 1) for n, v in wsum.items()},
    )
