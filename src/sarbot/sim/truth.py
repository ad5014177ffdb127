"""Per-frame ground truth from the renderer: obstacle masks, disparity, victim boxes.

Obstacle mask (uint8, per left-camera pixel): 0 = traversable ground, 255 = obstacle,
128 = not evaluated (sky, nothing rendered, the robot itself). Every pixel of a non-ground
body (rubble, barrels, walls, cars, trees, people, covers) is 255; terrain pixels are 0
unless the local slope exceeds ``max_slope_rad`` (then 255); debris lower than
``low_obstacle_m`` (config ``sim``, default 0.10 m) counts as ground (0).

Disparity (float32 px, NaN = none): d = fx·B / z from the depth buffer, z along the
optical axis.

Victim boxes: the visible pixels of each person in the left image (from the segmentation
render), with a class: ``head-left`` / ``head-right`` for a face-down or on-the-back body
lying across the view (the head on the left / right of the box), ``other-pose`` for curled,
sitting, covered or end-on lying bodies, and ``standing`` for responders.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sarbot.sim.world import GROUND, LOW, OBSTACLE, PERSON, Simulator

CLASSES = ("head-left", "head-right", "other-pose", "standing")
NOT_EVALUATED = 128


@dataclass(frozen=True)
class VictimBox:
    person: int
    cls: int  # index into CLASSES
    box: tuple[float, float, float, float]  # x0, y0, x1, y1 in pixels (inclusive-exclusive)
    pixels: int  # visible pixels
    truncated: bool  # touches the image border
    distance_m: float

    @property
    def class_name(self) -> str:
        return CLASSES[self.cls]

    def yolo(self, width: int, height: int) -> str:
        x0, y0, x1, y1 = self.box
        return f"{self.cls} {(x0 + x1) / 2 / width:.6f} {(y0 + y1) / 2 / height:.6f} {(x1 - x0) / width:.6f} {(y1 - y0) / height:.6f}"


@dataclass
class FrameTruth:
    obstacle: np.ndarray  # (H, W) uint8
    disparity: np.ndarray  # (H, W) float32, NaN = none
    depth: np.ndarray  # (H, W) float32 m, inf = nothing
    segmentation: np.ndarray  # (H, W) int32 geom id, -1 = nothing
    victims: list[VictimBox]


def back_project(sim: Simulator, depth: np.ndarray) -> np.ndarray:
    """Map coordinates (H, W, 3) of every left-camera pixel at its depth."""
    rig = sim.rig
    h, w = depth.shape
    u = np.arange(w, dtype=np.float64)[None, :]
    v = np.arange(h, dtype=np.float64)[:, None]
    z = depth.astype(np.float64)
    pc = np.stack([(u - rig.cx) / rig.fx * z, (v - rig.cy) / rig.fy * z, z], axis=-1)
    pos, R = sim.camera_pose("left")
    return pc @ R.T + pos


def frame_truth(sim: Simulator, want_victims: bool = True) -> FrameTruth:
    """Render depth and segmentation of the left camera and derive the ground truth."""
    depth = sim.render("left", "depth").astype(np.float32)
    seg = sim.render("left", "segmentation")
    kind = np.where(seg >= 0, sim.geom_kind[np.clip(seg, 0, None)], -1)
    hit = seg >= 0
    zfar = 0.99 * float(sim.model.vis.map.zfar * sim.model.stat.extent)
    hit &= depth < zfar
    depth = np.where(hit, depth, np.inf).astype(np.float32)
    obstacle = np.full(seg.shape, NOT_EVALUATED, np.uint8)
    obstacle[hit & ((kind == OBSTACLE) | (kind == PERSON))] = 255
    ground = hit & ((kind == GROUND) | (kind == LOW))
    obstacle[ground] = 0
    if ground.any():
        pts = back_project(sim, np.where(ground, depth, 0.0))
        slope = sim.scenario.terrain.slope(pts[..., 0][ground], pts[..., 1][ground])
        steep = np.zeros_like(ground)
        steep[ground] = slope > sim.sim_cfg.max_slope_rad
        obstacle[steep & (kind == GROUND)] = 255
    disparity = np.full(seg.shape, np.nan, np.float32)
    disparity[hit] = (sim.rig.fx * sim.rig.baseline_m / depth[hit]).astype(np.float32)
    victims = victim_boxes(sim, seg, depth) if want_victims else []
    return FrameTruth(obstacle, disparity, depth, seg, victims)


def victim_boxes(sim: Simulator, seg: np.ndarray, depth: np.ndarray) -> list[VictimBox]:
    """Boxes of the people visible in the left image (at least ``min_victim_pixels`` pixels)."""
    h, w = seg.shape
    owner = np.where(seg >= 0, sim.geom_owner[np.clip(seg, 0, None)], -1)
    is_person = (seg >= 0) & (sim.geom_kind[np.clip(seg, 0, None)] == PERSON)
    owner = np.where(is_person, owner, -1)
    ids = np.unique(owner[owner >= 0])
    min_px = max(1, int(round(sim.sim_cfg.min_victim_pixels * (w * h) / (640 * 480))))
    min_side = max(2, int(round(6 * w / 640)))  # 6 px at 640 x 480
    out = []
    for pid in ids:
        ys, xs = np.nonzero(owner == pid)
        if ys.size < min_px:
            continue
        x0, x1, y0, y1 = int(xs.min()), int(xs.max()) + 1, int(ys.min()), int(ys.max()) + 1
        if min(x1 - x0, y1 - y0) < min_side:
            continue
        p = sim.scenario.people[int(pid)]
        cls = classify(sim, p, (x0, y0, x1, y1))
        dist = float(np.median(depth[ys, xs]))
        trunc = x0 == 0 or y0 == 0 or x1 == w or y1 == h
        out.append(VictimBox(int(pid), cls, (x0, y0, x1, y1), int(ys.size), trunc, dist))
    return out


def classify(sim: Simulator, person, box) -> int:
    """The class of a person's box (see the module docstring)."""
    if person.kind == "standing":
        return CLASSES.index("standing")
    if person.kind not in ("prone", "supine") or person.covered:
        return CLASSES.index("other-pose")
    uv, z = sim.project(np.array([person.keypoints["head"], person.keypoints["feet"]]))
    if np.any(z <= 0):
        return CLASSES.index("other-pose")
    du, dv = uv[0] - uv[1]
    x0, y0, x1, y1 = box
    # lying across the view: the body's image axis is mostly horizontal and the box is wide
    if abs(du) > 1.5 * abs(dv) and (x1 - x0) > 1.3 * (y1 - y0):
        return CLASSES.index("head-left") if du < 0 else CLASSES.index("head-right")
    return CLASSES.index("other-pose")


def person_record(sim: Simulator, person) -> dict:
    """A victim's or responder's true position for ``victims.json`` (ENU and lat/lon)."""
    c = np.mean([person.keypoints["head"], person.keypoints["pelvis"], person.keypoints["feet"]], axis=0) \
        if person.kind != "standing" else person.keypoints["pelvis"]
    lat, lon, alt = sim.frame.to_geodetic(float(c[0]), float(c[1]), float(c[2]))
    return {
        "id": person.index,
        "kind": person.kind,
        "victim": person.is_victim,
        "covered": person.covered,
        "east_m": round(float(c[0]), 3),
        "north_m": round(float(c[1]), 3),
        "up_m": round(float(c[2]), 3),
        "lat_deg": float(lat),
        "lon_deg": float(lon),
        "orientation_rad": round(float(math.atan2(math.sin(person.yaw), math.cos(person.yaw))), 4),
        "head_east_m": round(float(person.keypoints["head"][0]), 3),
        "head_north_m": round(float(person.keypoints["head"][1]), 3),
        "height_m": round(1.75 * person.appearance.scale, 3),
    }
