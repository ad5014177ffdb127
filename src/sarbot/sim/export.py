"""Dataset export: stereo pairs with ground truth, and victim images with YOLO labels.

The robot drives plausible routes: an A* path (8-connected, 0.25 m cells) on the
ground-truth map with obstacles, people and too-steep ground blocked and inflated by the
robot's half-width plus a margin, through a sequence of goals (the scenario's waypoints,
points a few metres from victims, and random free points, all from the seed). Along the
path the robot is placed kinematically, wheels on the terrain, every ``spacing_m`` metres at
``max_speed_mps`` (so consecutive frames are a drive, as the tracker sees it).
"""

from __future__ import annotations

import json
import math
import shutil
import sys
import time
from pathlib import Path

import cv2
import numpy as np

from sarbot.navigation.planner import astar
from sarbot.perception.stereo_dataset import SarbotStereoWriter
from sarbot.sim.geoms import GeomSpec
from sarbot.sim.truth import CLASSES, frame_truth, person_record
from sarbot.sim.world import Simulator

CELL_M = 0.25


class Progress:
    """A single progress line on stderr: ``label 12/50 (3.1 s)``."""

    def __init__(self, label: str, total: int, stream=None, enabled: bool = True):
        self.label, self.total, self.stream, self.enabled = label, total, stream or sys.stderr, enabled
        self.t0 = time.perf_counter()

    def update(self, done: int) -> None:
        if self.enabled:
            self.stream.write(f"\r{self.label} {done}/{self.total} ({time.perf_counter() - self.t0:.1f} s)")
            self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()


def _footprint(g: GeomSpec, X: np.ndarray, Y: np.ndarray, pad: float = 0.75 * CELL_M) -> np.ndarray:
    """Cells (centres X, Y) touched by a geom's footprint on the ground (grown by ``pad`` so
    that thin walls between cell centres still block their cells)."""
    if g.fromto is not None:
        a, b = np.asarray(g.fromto[:2]), np.asarray(g.fromto[3:5])
        ab = b - a
        t = np.clip(((X - a[0]) * ab[0] + (Y - a[1]) * ab[1]) / max(float(ab @ ab), 1e-9), 0, 1)
        return np.hypot(X - a[0] - t * ab[0], Y - a[1] - t * ab[1]) <= g.size[0] + pad
    R = np.eye(3) if g.R is None else g.R
    px, py = X - g.pos[0], Y - g.pos[1]
    if g.type == "box":
        # a point is inside if, at the box centre's height, its box-frame coordinates are within the half sizes
        lx = R[0, 0] * px + R[1, 0] * py
        ly = R[0, 1] * px + R[1, 1] * py
        lz = R[0, 2] * px + R[1, 2] * py
        ext = np.abs(R[2, :]) * 0  # (flat boxes) ignore the vertical extent
        s = np.asarray(g.size)
        return (np.abs(lx) <= s[0] + ext[0] + pad) & (np.abs(ly) <= s[1] + ext[1] + pad) & (np.abs(lz) <= s[2] + 0.5)
    r = max(g.size) if g.type == "ellipsoid" else g.size[0]
    if g.type in ("cylinder", "capsule"):
        axis = R[:, 2]
        r = max(r, abs(axis[0]) * g.size[1] + r, abs(axis[1]) * g.size[1] + r) if abs(axis[2]) < 0.7 else r
    return np.hypot(px, py) <= r + pad


def cost_map(sim: Simulator, inflate_m: float = 0.55) -> tuple[np.ndarray, float]:
    """A* cost grid (rows = y, cols = x, inf = blocked) of the site and its origin (m)."""
    scn = sim.scenario
    half = scn.terrain.half_size_m
    n = int(round(2 * half / CELL_M))
    c = -half + (np.arange(n) + 0.5) * CELL_M
    X, Y = np.meshgrid(c, c)
    blocked = np.zeros((n, n), bool)
    for g in scn.geoms:
        if g.kind in ("obstacle", "person"):
            cx, cy = (g.pos[0], g.pos[1]) if g.fromto is None else (g.fromto[0], g.fromto[1])
            i0, j0 = int((cy + half) / CELL_M), int((cx + half) / CELL_M)
            k = 24  # geoms are smaller than 6 m: look at a window only
            sl = (slice(max(0, i0 - k), i0 + k), slice(max(0, j0 - k), j0 + k))
            blocked[sl] |= _footprint(g, X[sl], Y[sl])
    blocked |= scn.terrain.slope(X, Y) > sim.sim_cfg.max_slope_rad
    blocked[:4, :] = blocked[-4:, :] = blocked[:, :4] = blocked[:, -4:] = True
    free = (~blocked).astype(np.uint8)
    dist = cv2.distanceTransform(free, cv2.DIST_L2, 5) * CELL_M
    cost = np.where(dist > inflate_m, 1.0 + 2.0 * np.clip(1.5 - dist, 0, None), np.inf)
    return cost, -half


def plan(cost: np.ndarray, origin: float, a: tuple[float, float], b: tuple[float, float]) -> np.ndarray | None:
    """Path (M, 2) in map metres from a to b on the cost grid, or None."""
    n = cost.shape[0]
    cell = lambda p: (min(n - 1, max(0, int((p[1] - origin) / CELL_M))), min(n - 1, max(0, int((p[0] - origin) / CELL_M))))  # noqa: E731
    path = astar(cost, cell(a), cell(b))
    if path is None:
        return None
    pts = np.array([[origin + (c + 0.5) * CELL_M, origin + (r + 0.5) * CELL_M] for r, c in path])
    # smooth (moving average) so the heading does not jitter on the grid
    if len(pts) > 5:
        k = np.ones(5) / 5
        sm = np.column_stack([np.convolve(np.pad(pts[:, i], 2, mode="edge"), k, mode="valid") for i in range(2)])
        pts = sm
    return pts


def _nearest_free(cost, origin, p, rng, radius=4.0):
    n = cost.shape[0]
    for _ in range(200):
        q = (p[0] + rng.uniform(-radius, radius), p[1] + rng.uniform(-radius, radius))
        r, c = int((q[1] - origin) / CELL_M), int((q[0] - origin) / CELL_M)
        if 0 <= r < n and 0 <= c < n and np.isfinite(cost[r, c]):
            return q
    return None


def drive_poses(sim: Simulator, frames: int, rng: np.random.Generator, spacing_m: float, goals_mode: str = "stereo",
                progress: bool = False) -> list[tuple[float, float, float]]:
    """``frames`` robot poses (x, y, yaw) along a drive through the site."""
    cost, origin = cost_map(sim)
    scn = sim.scenario
    x, y, _ = scn.start
    cur = _nearest_free(cost, origin, (x, y), rng, 1.0) or (x, y)
    victims = [p for p in scn.people]
    wps = list(scn.waypoints)
    h = scn.terrain.half_size_m - 3

    target = [None]  # the person the current leg approaches, if any

    def next_goal(k: int) -> tuple[float, float]:
        r = rng.random()
        target[0] = None
        if goals_mode == "victims" and r < 0.6 and victims:
            # approach a person and pass it at 1-3 m, as a robot does that has spotted someone
            p = victims[int(rng.integers(len(victims)))]
            target[0] = p
            d = np.array([p.x - cur[0], p.y - cur[1]])
            dist = float(np.hypot(*d))
            if dist < 1e-6:
                return (p.x + 3.0, p.y)
            u = d / dist
            side = np.array([-u[1], u[0]]) * rng.choice([-1.0, 1.0]) * rng.uniform(1.2, 3.0)
            q = np.array([p.x, p.y]) + side + u * rng.uniform(-1.0, 2.0)
            return (float(q[0]), float(q[1]))
        if r < 0.8 and wps:
            return wps[k % len(wps)]
        return (float(rng.uniform(-h, h)), float(rng.uniform(-h, h)))

    poses: list[tuple[float, float, float]] = []
    gi = 0
    carry = 0.0
    while len(poses) < frames and gi < 400:
        g = _nearest_free(cost, origin, next_goal(gi), rng, 1.0)
        gi += 1
        if g is None:
            continue
        path = plan(cost, origin, cur, g)
        if path is None or len(path) < 3:
            continue
        seg = np.diff(path, axis=0)
        seglen = np.hypot(seg[:, 0], seg[:, 1])
        cum = np.r_[0.0, np.cumsum(seglen)]
        s = spacing_m - carry if poses else 0.0
        while s <= cum[-1] and len(poses) < frames:
            k = min(int(np.searchsorted(cum, s, side="right")) - 1, len(seg) - 1)
            t = (s - cum[k]) / max(seglen[k], 1e-9)
            px, py = path[k] + t * seg[k]
            # heading: towards a point 1 m ahead on the path
            ahead = path[min(len(path) - 1, int(np.searchsorted(cum, s + 1.0)))]
            yaw = math.atan2(ahead[1] - py, ahead[0] - px) if np.hypot(ahead[0] - px, ahead[1] - py) > 0.05 else (poses[-1][2] if poses else 0.0)
            p = target[0]
            if p is not None and math.hypot(p.x - px, p.y - py) < 10.0:
                # within 10 m of the person it approaches, the robot looks towards it (up to 0.6 rad off its path)
                off = math.atan2(p.y - py, p.x - px) - yaw
                yaw += float(np.clip(math.atan2(math.sin(off), math.cos(off)), -0.6, 0.6))
            poses.append((float(px), float(py), float(yaw)))
            s += spacing_m
        carry = cum[-1] - (s - spacing_m)
        cur = (float(path[-1][0]), float(path[-1][1]))
    if len(poses) < frames:
        raise ValueError(f"could only plan {len(poses)} of {frames} frames in this scenario; ask for fewer frames")
    return poses


def height_mm(sim: Simulator, ft) -> np.ndarray:
    """Height of every left pixel's 3-D point above the terrain under it, uint16 mm (0 at or
    below the ground, 65535 = nothing rendered): lets an evaluation ignore obstacle pixels
    lower than the robot's step."""
    from sarbot.sim.truth import back_project

    hit = np.isfinite(ft.depth)
    out = np.full(ft.depth.shape, 65535, np.uint16)
    if hit.any():
        pts = back_project(sim, np.where(hit, ft.depth, 0.0))
        h = pts[..., 2][hit] - sim.scenario.terrain.height(pts[..., 0][hit], pts[..., 1][hit])
        out[hit] = np.clip(np.round(h * 1000.0), 0, 65534).astype(np.uint16)
    return out


def person_in_view(sim: Simulator, margin_px: float = 20.0, max_range_m: float = 40.0) -> bool:
    """Whether any part of any person may appear in the left image at the robot's current pose."""
    pts = []
    for p in sim.scenario.people:
        for k in ("head", "pelvis", "feet"):
            pts.append(p.keypoints[k])
    if not pts:
        return False
    uv, z = sim.project(np.array(pts))
    ok = (z > 0.1) & (z < max_range_m)
    ok &= (uv[:, 0] > -margin_px) & (uv[:, 0] < sim.rig.width + margin_px)
    ok &= (uv[:, 1] > -margin_px) & (uv[:, 1] < sim.rig.height + margin_px)
    return bool(ok.any())


def background_poses(sim: Simulator, n: int, rng: np.random.Generator) -> list[tuple[float, float, float]]:
    """``n`` free poses from which no person is in view (frames without a person)."""
    if n <= 0:
        return []
    cost, origin = cost_map(sim)
    free = np.argwhere(np.isfinite(cost))
    out: list[tuple[float, float, float]] = []
    for _ in range(50 * n):
        if len(out) == n:
            break
        r, c = free[int(rng.integers(len(free)))]
        x, y, yaw = origin + (c + 0.5) * CELL_M, origin + (r + 0.5) * CELL_M, float(rng.uniform(-np.pi, np.pi))
        sim.place_robot(float(x), float(y), yaw)
        if not person_in_view(sim):
            out.append((float(x), float(y), yaw))
    if len(out) < n:
        raise ValueError(f"found only {len(out)} of {n} views without a person; lower sim.no_person_share")
    return out


def _write_png(path: Path, img: np.ndarray) -> None:
    if not cv2.imwrite(str(path), img):
        raise ValueError(f"cannot write {path}")


MAX_FRAMES = 10000
"""The most frames one export writes (a drive plans a few thousand at most)."""


def _prepare(out: Path, subdirs: list[str], files: list[str], overwrite: bool) -> None:
    """Make ``out`` ready for an export writing ``subdirs`` and ``files``: a file there, or a non-empty
    folder without ``overwrite``, is an error; with ``overwrite`` what the export writes is removed first,
    so no frame of the old export is left beside the new ones (other files are kept)."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ValueError(f"output folder {out} is a file, expected a folder")
    if out.exists() and any(out.iterdir()):
        if not overwrite:
            raise ValueError(f"output folder {out} is not empty (use --overwrite)")
        for name in subdirs + files:
            p = out / name
            if p.is_dir() and not p.is_symlink():
                shutil.rmtree(p)
            elif p.exists() or p.is_symlink():
                p.unlink()
    for d in subdirs:
        (out / d).mkdir(parents=True, exist_ok=True)


def _check_frames(frames: int) -> None:
    if isinstance(frames, bool) or not isinstance(frames, (int, np.integer)) or not 1 <= frames <= MAX_FRAMES:
        raise ValueError(f"frames must be 1 to {MAX_FRAMES}, got {frames!r}")


def export_stereo(sim: Simulator, out: str | Path, frames: int, progress: bool = True, overwrite: bool = False) -> dict:
    """Write a sarbot stereo dataset (:class:`~sarbot.perception.stereo_dataset.SarbotStereoWriter`, plus
    ``poses.jsonl``) of ``frames`` frames along a drive; returns a summary."""
    _check_frames(frames)
    out = Path(out)
    _prepare(out, ["left", "right", "obstacle", "disparity", "height"],
             ["sarbot-stereo.yaml", "sarbot-stereo.yaml.tmp", "calib.yaml", "poses.jsonl"], overwrite)
    rng = np.random.default_rng([sim.seed, 21])
    poses = drive_poses(sim, frames, rng, sim.sim_cfg.export_spacing_m * 1.5, "stereo")
    writer = SarbotStereoWriter(out, sim.rig, scenario=sim.scenario_name, seed=sim.seed, width=sim.rig.width,
                                height=sim.rig.height, max_slope_rad=sim.sim_cfg.max_slope_rad,
                                low_obstacle_m=sim.sim_cfg.low_obstacle_m)
    bar = Progress(f"export-stereo {sim.scenario_name} seed {sim.seed}", frames, enabled=progress)
    t_render = []
    shares = []
    with open(out / "poses.jsonl", "w", encoding="utf-8") as fp:
        for i, (x, y, yaw) in enumerate(poses):
            sim.place_robot(x, y, yaw)
            t0 = time.perf_counter()
            left, right = sim.render_stereo()
            t_render.append(time.perf_counter() - t0)
            ft = frame_truth(sim, want_victims=False)
            writer.add(left, right, ft.obstacle, ft.disparity, height_mm(sim, ft))
            shares.append(float(np.mean(ft.obstacle == 255)))
            fp.write(json.dumps({"frame": i, "x": round(x, 4), "y": round(y, 4), "yaw": round(yaw, 5)}) + "\n")
            bar.update(i + 1)
    bar.close()
    return {"frames": frames, "out": str(out), "render_ms_per_pair": round(1000 * float(np.median(t_render)), 1),
            "obstacle_pixel_share": round(float(np.mean(shares)), 4)}


def odom_fields(sim: Simulator, segment: str, x: float, y: float, yaw: float) -> dict:
    """Wheel odometry of an exported frame (odom frame, REP 105: from the drive's first frame on):
    only along the drive; a background frame is a place the robot was carried to, without odometry."""
    if segment != "drive":
        sim.odometry.reset()
        return {}
    ox, oy, oyaw = sim.odometry.update(x, y, yaw)
    return {"odom_x": round(ox, 4), "odom_y": round(oy, 4), "odom_yaw": round(oyaw, 5)}


def export_victims(sim: Simulator, out: str | Path, frames: int, progress: bool = True, overwrite: bool = False) -> dict:
    """Write a victims dataset (YOLO layout plus right images, calibration, poses, truth); returns a summary."""
    _check_frames(frames)
    out = Path(out)
    _prepare(out, ["images", "labels", "right"], ["calib.yaml", "classes.txt", "poses.jsonl", "victims.json"], overwrite)
    rng = np.random.default_rng([sim.seed, 31])
    n_background = int(round(frames * sim.sim_cfg.no_person_share))
    poses = drive_poses(sim, frames - n_background, rng, sim.sim_cfg.export_spacing_m, "victims") if frames > n_background else []
    segments = ["drive"] * len(poses) + ["background"] * n_background
    poses += background_poses(sim, n_background, rng)
    sim.rig.to_yaml(out / "calib.yaml")
    (out / "classes.txt").write_text("\n".join(CLASSES) + "\n", encoding="utf-8")
    bar = Progress(f"export-victims {sim.scenario_name} seed {sim.seed}", frames, enabled=progress)
    counts = {c: 0 for c in CLASSES}
    empty = 0
    dt_s = sim.sim_cfg.export_spacing_m / sim.sim_cfg.max_speed_mps
    with open(out / "poses.jsonl", "w", encoding="utf-8") as fp:
        for i, (x, y, yaw) in enumerate(poses):
            sim.place_robot(x, y, yaw)
            sim.data.time = i * dt_s
            left, right = sim.render_stereo()
            ft = frame_truth(sim, want_victims=True)
            name = f"{i:06d}"
            _write_png(out / "images" / f"{name}.png", left)
            _write_png(out / "right" / f"{name}.png", right)
            lines = [b.yolo(sim.rig.width, sim.rig.height) for b in ft.victims]
            (out / "labels" / f"{name}.txt").write_text("".join(s + "\n" for s in lines), encoding="utf-8")
            for b in ft.victims:
                counts[b.class_name] += 1
            empty += not ft.victims
            fix = sim.gps_fix()
            rec = {"frame": i, "image": f"images/{name}.png", "segment": segments[i], "stamp_ns": sim.stamp_ns, "frame_id": "map",
                   "x": round(x, 4), "y": round(y, 4), "yaw": round(yaw, 5),
                   "lat_deg": fix.lat_deg, "lon_deg": fix.lon_deg, "gps_east_m": round(fix.east_m, 3), "gps_north_m": round(fix.north_m, 3),
                   "heading_rad": round(sim.heading(), 5),
                   **odom_fields(sim, segments[i], x, y, yaw),
                   "boxes": [{"person": b.person, "class": b.class_name, "box": list(b.box), "pixels": b.pixels,
                              "distance_m": round(b.distance_m, 2), "truncated": b.truncated} for b in ft.victims]}
            fp.write(json.dumps(rec) + "\n")
            bar.update(i + 1)
    bar.close()
    victims = {"scenario": sim.scenario_name, "seed": sim.seed, "frame_id": "map (ENU at the datum)",
               "datum": {"lat_deg": sim.frame.lat0_deg, "lon_deg": sim.frame.lon0_deg, "alt_m": sim.frame.alt0_m},
               "people": [person_record(sim, p) for p in sim.scenario.people]}
    (out / "victims.json").write_text(json.dumps(victims, indent=1), encoding="utf-8")
    return {"frames": frames, "out": str(out), "boxes": counts, "frames_without_person": empty,
            "share_without_person": round(empty / frames, 3)}
