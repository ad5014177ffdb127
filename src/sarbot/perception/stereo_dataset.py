"""Stereo datasets with ground truth, and the traversability evaluation on them.

Two layouts are read (:func:`open_stereo_dataset` tells them apart):

**KITTI road** (as in ``../shared/data/stereo/kitti_road``)::

    data_road/training/image_2/<cat>_<id>.png         left, rectified
    data_road_right/training/image_3/<cat>_<id>.png   right, rectified
    data_road/training/calib/<cat>_<id>.txt           P2/P3 (+ Tr_cam_to_road)
    data_road/training/gt_image_2/<cat>_road_<id>.png road GT: blue > 0 = road

**sarbot stereo** (what ``sarbot sim export-stereo`` writes)::

    sarbot-stereo.yaml     {format: sarbot-stereo, version: 1, frames: N, ...}
    calib.yaml             sarbot camera YAML
    left/NNNNNN.png        right/NNNNNN.png
    obstacle/NNNNNN.png    uint8 GT per left pixel: 0 ground, 255 obstacle, 128 not evaluated
    disparity/NNNNNN.png   optional GT disparity, KITTI uint16 (d·256, 0 = none)
    height/NNNNNN.png      optional GT height of each pixel's point above the terrain
                           under it, uint16 mm (65535 = nothing rendered)
"""

from __future__ import annotations

import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import yaml

from sarbot.config import Config
from sarbot.perception.camera import StereoCamera, load_camera
from sarbot.perception.disparity import read_kitti_disparity
from sarbot.perception.traversability import OBSTACLE, TRAVERSABLE, TraversabilityEstimator, TraversabilityResult

SARBOT_STEREO_MARKER = "sarbot-stereo.yaml"
SARBOT_STEREO_VERSION = 1
GT_GROUND, GT_IGNORE, GT_OBSTACLE = 0, 128, 255


@dataclass(frozen=True)
class StereoFrame:
    """One frame of a stereo dataset: file paths and its camera model (ground truth optional)."""

    name: str
    left: Path
    right: Path
    camera: StereoCamera
    road_gt: Path | None = None
    obstacle_gt: Path | None = None
    disparity_gt: Path | None = None
    height_gt: Path | None = None


@dataclass(frozen=True)
class StereoDataset:
    """A stereo dataset: its layout (``"kitti-road"`` or ``"sarbot"``) and its frames, sorted by name."""

    root: Path
    layout: str
    frames: tuple[StereoFrame, ...]


def read_image(path: Path, flags: int = cv2.IMREAD_COLOR) -> np.ndarray:
    """Read an image or raise ``ValueError`` naming the file (cv2.imread only returns None)."""
    image = cv2.imread(str(path), flags)
    if image is None:
        raise ValueError(f"cannot read image {path} (missing, not an image, or corrupt)")
    return image


def _image_size(path: Path) -> tuple[int, int]:
    image = read_image(path, cv2.IMREAD_UNCHANGED)
    return image.shape[1], image.shape[0]


def open_stereo_dataset(root: str | Path) -> StereoDataset:
    """Open a KITTI-road or sarbot stereo dataset at ``root``; ``ValueError`` if it is neither."""
    root = Path(root)
    if not root.is_dir():
        raise ValueError(f"stereo dataset {root} is not a directory")
    if (root / SARBOT_STEREO_MARKER).is_file():
        return _open_sarbot(root)
    if (root / "data_road" / "training" / "image_2").is_dir():
        return _open_kitti_road(root)
    raise ValueError(
        f"{root} is not a stereo dataset: expected {SARBOT_STEREO_MARKER} (sarbot layout) "
        "or data_road/training/image_2 (KITTI road layout)"
    )


def _open_kitti_road(root: Path) -> StereoDataset:
    train = root / "data_road" / "training"
    right_dir = root / "data_road_right" / "training" / "image_3"
    frames = []
    for left in sorted((train / "image_2").glob("*.png")):
        stem = left.stem  # <cat>_<id>
        cat, _, ident = stem.rpartition("_")
        right = right_dir / left.name
        calib = train / "calib" / f"{stem}.txt"
        for needed in (right, calib):
            if not needed.is_file():
                raise ValueError(f"KITTI road frame {stem}: missing {needed}")
        gt = train / "gt_image_2" / f"{cat}_road_{ident}.png"
        camera = load_camera(calib, _image_size(left))
        frames.append(StereoFrame(stem, left, right, camera, road_gt=gt if gt.is_file() else None))
    if not frames:
        raise ValueError(f"KITTI road dataset {root} has no images in {train / 'image_2'}")
    return StereoDataset(root, "kitti-road", tuple(frames))


def _open_sarbot(root: Path) -> StereoDataset:
    try:
        meta = yaml.safe_load((root / SARBOT_STEREO_MARKER).read_text(encoding="utf-8")) or {}
    except yaml.YAMLError as err:
        raise ValueError(f"{root / SARBOT_STEREO_MARKER} is not valid YAML: {err}") from None
    if meta.get("format") != "sarbot-stereo" or meta.get("version") != SARBOT_STEREO_VERSION:
        raise ValueError(
            f"{root / SARBOT_STEREO_MARKER}: expected format sarbot-stereo version {SARBOT_STEREO_VERSION}, "
            f"got format {meta.get('format')!r} version {meta.get('version')!r}"
        )
    camera = StereoCamera.from_yaml(root / "calib.yaml")
    frames = []
    for left in sorted((root / "left").glob("*.png")):
        right = root / "right" / left.name
        if not right.is_file():
            raise ValueError(f"sarbot stereo frame {left.stem}: missing {right}")
        optional = {sub: root / sub / left.name for sub in ("obstacle", "disparity", "height")}
        optional = {sub: (p if p.is_file() else None) for sub, p in optional.items()}
        frames.append(
            StereoFrame(
                left.stem,
                left,
                right,
                camera,
                obstacle_gt=optional["obstacle"],
                disparity_gt=optional["disparity"],
                height_gt=optional["height"],
            )
        )
    if not frames:
        raise ValueError(f"sarbot stereo dataset {root} has no images in {root / 'left'}")
    return StereoDataset(root, "sarbot", tuple(frames))


class SarbotStereoWriter:
    """Writes a dataset in the sarbot stereo layout (the simulator's export uses this).

    ``obstacle`` ground truth per frame is uint8 with :data:`GT_GROUND`,
    :data:`GT_OBSTACLE` and :data:`GT_IGNORE`; ``disparity`` (optional) float px
    with NaN where there is none. ``info`` goes into the marker file (scenario,
    seed, ...). The marker is rewritten after every frame, so an interrupted
    export is a valid, shorter dataset.
    """

    def __init__(self, root: str | Path, camera: StereoCamera, **info) -> None:
        self.root = Path(root)
        self.camera = camera
        self.info = info
        self.frames = 0
        for sub in ("left", "right", "obstacle", "disparity"):
            (self.root / sub).mkdir(parents=True, exist_ok=True)
        camera.to_yaml(self.root / "calib.yaml")

    def add(self, left: np.ndarray, right: np.ndarray, obstacle: np.ndarray, disparity: np.ndarray | None = None) -> str:
        """Write one frame; returns its name. Images must match the camera size."""
        from sarbot.perception.disparity import write_kitti_disparity

        for name, image in (("left", left), ("right", right), ("obstacle", obstacle)):
            self.camera.check_image(image, f"{name} image")
        if obstacle.dtype != np.uint8 or obstacle.ndim != 2:
            raise ValueError(f"obstacle ground truth must be a (rows, cols) uint8 image, got {obstacle.dtype} {obstacle.shape}")
        bad = ~np.isin(obstacle, (GT_GROUND, GT_IGNORE, GT_OBSTACLE))
        if bad.any():
            raise ValueError(f"obstacle ground truth holds values other than 0, 128, 255 (e.g. {obstacle[bad][0]})")
        name = f"{self.frames:06d}"
        for sub, image in (("left", left), ("right", right), ("obstacle", obstacle)):
            if not cv2.imwrite(str(self.root / sub / f"{name}.png"), image):
                raise ValueError(f"cannot write {self.root / sub / name}.png")
        if disparity is not None:
            self.camera.check_image(disparity, "disparity")
            write_kitti_disparity(self.root / "disparity" / f"{name}.png", disparity)
        self.frames += 1
        meta = {"format": "sarbot-stereo", "version": SARBOT_STEREO_VERSION, "frames": self.frames, **self.info}
        tmp = self.root / (SARBOT_STEREO_MARKER + ".tmp")
        tmp.write_text(yaml.safe_dump(meta, sort_keys=False), encoding="utf-8")
        tmp.replace(self.root / SARBOT_STEREO_MARKER)
        return name


# --------------------------------------------------------------------------- evaluation
@dataclass
class _Counts:
    tp: int = 0
    fp: int = 0
    fn: int = 0
    road: int = 0
    road_hit: int = 0
    evaluated: int = 0
    unknown: int = 0

    def add(self, other: "_Counts") -> None:
        for k in vars(self):
            setattr(self, k, getattr(self, k) + getattr(other, k))

    def metrics(self) -> dict[str, float | None]:
        def ratio(a: int, b: int) -> float | None:
            return round(a / b, 4) if b else None

        return {
            "road_recall": ratio(self.road_hit, self.road),
            "obstacle_precision": ratio(self.tp, self.tp + self.fp),
            "obstacle_recall": ratio(self.tp, self.tp + self.fn),
            "obstacle_iou": ratio(self.tp, self.tp + self.fp + self.fn),
            "unknown_fraction": ratio(self.unknown, self.evaluated),
        }


RANGE_BREAKDOWN_M = 10.0  # the obstacle figures are also reported for GT depth ≤ 10 m


def score_frame(
    frame: StereoFrame,
    result: TraversabilityResult,
    max_range_m: float | None = None,
    min_height_m: float | None = None,
) -> dict[str, _Counts]:
    """Pixel counts of one frame against its ground truth: ``{"all": ..., "within_10m": ...}``.

    Road recall: share of GT road pixels *with a valid disparity* labelled traversable.
    Obstacles: per pixel over the GT-evaluated pixels; a pixel predicted unknown is
    not an obstacle prediction, so unknown GT obstacles count as misses. Not
    evaluated, besides GT 128: pixels no stereo pair can match (GT partner outside
    the right image, u − d < 0); with ``max_range_m``, pixels whose GT depth is
    farther; with ``min_height_m`` and height GT, obstacle pixels lower than that
    above the terrain (the robot's step: the chapter's roughness band calls them
    ground by design). ``within_10m`` also drops GT depths beyond 10 m.
    """
    c = _Counts()
    near = _Counts()
    labels = result.labels
    valid = np.isfinite(result.disparity)
    if frame.road_gt is not None:
        gt = read_image(frame.road_gt, cv2.IMREAD_COLOR)
        if gt.shape[:2] != labels.shape:
            raise ValueError(f"{frame.road_gt}: size {gt.shape[1]}x{gt.shape[0]} differs from the image")
        road = (gt[:, :, 0] > 0) & valid  # BGR: blue channel = road
        c.road = int(road.sum())
        c.road_hit = int((road & (labels == TRAVERSABLE)).sum())
    if frame.obstacle_gt is not None:
        gt = read_image(frame.obstacle_gt, cv2.IMREAD_GRAYSCALE)
        if gt.shape != labels.shape:
            raise ValueError(f"{frame.obstacle_gt}: size {gt.shape[1]}x{gt.shape[0]} differs from the image")
        evaluated = gt != GT_IGNORE
        gt_disp = None
        if frame.disparity_gt is not None:
            gt_disp = read_kitti_disparity(frame.disparity_gt)
            with np.errstate(invalid="ignore"):
                evaluated &= ~(np.arange(gt.shape[1])[None, :] - gt_disp < 0)
        elif max_range_m is not None:
            raise ValueError(f"frame {frame.name}: --max-range needs ground-truth disparity (disparity/{frame.name}.png)")
        if min_height_m and frame.height_gt is not None:
            height = read_image(frame.height_gt, cv2.IMREAD_UNCHANGED)
            evaluated &= ~((gt == GT_OBSTACLE) & (height < min_height_m * 1000.0))
        fxb = frame.camera.fx * frame.camera.baseline_m
        for counts, limit in ((c, max_range_m), (near, RANGE_BREAKDOWN_M)):
            mask = evaluated
            if limit is not None and gt_disp is not None:
                with np.errstate(invalid="ignore"):
                    mask = evaluated & (gt_disp >= fxb / limit)
            elif limit is not None:
                continue
            gt_obst = (gt == GT_OBSTACLE) & mask
            pred = (labels == OBSTACLE) & mask
            counts.tp = int((gt_obst & pred).sum())
            counts.fp = int((pred & ~gt_obst).sum())
            counts.fn = int((gt_obst & ~pred).sum())
            counts.evaluated = int(mask.sum())
            counts.unknown = int(((labels == 0) & mask).sum())
    return {"all": c, "within_10m": near}


def evaluate_traversability(
    dataset: StereoDataset,
    config: Config,
    max_range_m: float | None = None,
    limit: int | None = None,
    min_height_m: float | None = None,
    on_frame: Callable[[StereoFrame, TraversabilityResult, np.ndarray, dict], None] | None = None,
    progress: bool = True,
) -> dict:
    """Run the pipeline on every frame and score it; returns the ``eval --json`` object.

    Frames run in order through one estimator (so ground-line smoothing, when
    enabled, sees a sequence). ``ms_per_frame`` is the median wall time of the whole
    pipeline, disparity included, at the dataset's image size (image decoding
    excluded). ``on_frame(frame, result, left, per_frame_row)`` sees each result
    (e.g. to write pictures). ``min_height_m``: see :func:`score_frame`.
    """
    frames = dataset.frames[:limit] if limit else dataset.frames
    estimators: dict[StereoCamera, TraversabilityEstimator] = {}
    total, total_near = _Counts(), _Counts()
    times, rows = [], []
    for i, frame in enumerate(frames):
        est = estimators.get(frame.camera)
        if est is None:
            est = estimators[frame.camera] = TraversabilityEstimator(frame.camera, config.traversability, config.stereo)
        left, right = read_image(frame.left), read_image(frame.right)
        t = time.perf_counter()
        result = est.process(left, right)
        ms = (time.perf_counter() - t) * 1e3
        times.append(ms)
        scores = score_frame(frame, result, max_range_m, min_height_m)
        counts = scores["all"]
        total.add(counts)
        total_near.add(scores["within_10m"])
        line = result.line
        row = {
            "name": frame.name,
            "ground_line_found": result.ground_line_found,
            "status": result.status,
            "camera_height_m": round(line.camera_height_m(frame.camera), 4) if line else None,
            "horizon_row": round(line.horizon_row, 2) if line else None,
            "ms": round(ms, 2),
            **counts.metrics(),
        }
        rows.append(row)
        if on_frame is not None:
            on_frame(frame, result, left, row)
        if progress:
            print(f"\r[{i + 1}/{len(frames)}] {frame.name}: {ms:.1f} ms, {result.status}", end="", file=sys.stderr, flush=True)
    if progress and frames:
        print(file=sys.stderr)
    out = {
        "dataset": str(dataset.root),
        "layout": dataset.layout,
        "frames": len(frames),
        "image_size": list(frames[0].camera.size) if frames else None,
        "ms_per_frame": round(statistics.median(times), 2) if times else None,
        "ground_line_found": sum(r["ground_line_found"] for r in rows),
        "max_range_m": max_range_m,
        "min_obstacle_height_m": min_height_m,
        **total.metrics(),
    }
    near = total_near.metrics()
    out["within_10m"] = {k: near[k] for k in ("obstacle_precision", "obstacle_recall", "obstacle_iou", "unknown_fraction")}
    road = [r["road_recall"] for r in rows if r["road_recall"] is not None]
    out["road_recall_min"] = min(road) if road else None
    out["per_frame"] = rows
    return out
