"""The traversability pipeline's figures on data with ground truth (``sarbot eval traversability``).

:func:`evaluate_traversability` runs the pipeline over a stereo dataset
(:mod:`sarbot.perception.stereo_dataset`: KITTI road or the simulator's sarbot layout)
and scores it per pixel (:func:`score_frame`); :func:`evaluate_synthetic` scores it on
the rendered plane-and-boxes scene of ``sarbot traversability demo``.
"""

from __future__ import annotations

import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass

import cv2
import numpy as np

from sarbot.config import Config
from sarbot.perception.camera import StereoCamera
from sarbot.perception.disparity import read_kitti_disparity
from sarbot.perception.stereo_dataset import (
    GT_GROUND,
    GT_IGNORE,
    GT_OBSTACLE,
    StereoDataset,
    StereoFrame,
    read_image,
    read_pair,
)
from sarbot.perception.synthetic import DEMO_BOXES, SyntheticPair, render_pair
from sarbot.perception.traversability import OBSTACLE, TRAVERSABLE, TraversabilityEstimator, TraversabilityResult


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
        _check_size(gt, labels, frame.road_gt)
        road = (gt[:, :, 0] > 0) & valid  # BGR: blue channel = road
        c.road = int(road.sum())
        c.road_hit = int((road & (labels == TRAVERSABLE)).sum())
    if frame.obstacle_gt is not None:
        gt = read_image(frame.obstacle_gt, cv2.IMREAD_UNCHANGED)
        if gt.ndim != 2 or gt.dtype != np.uint8:
            raise ValueError(f"obstacle ground truth {frame.obstacle_gt} is {gt.dtype} with shape {gt.shape}; "
                             "expected a single-channel 8-bit image")
        _check_size(gt, labels, frame.obstacle_gt)
        bad = ~np.isin(gt, (GT_GROUND, GT_IGNORE, GT_OBSTACLE))
        if bad.any():
            raise ValueError(f"obstacle ground truth {frame.obstacle_gt} holds {int(gt[bad][0])}; expected only "
                             f"{GT_GROUND}, {GT_IGNORE}, {GT_OBSTACLE} (ground, not evaluated, obstacle)")
        evaluated = gt != GT_IGNORE
        gt_disp = None
        if frame.disparity_gt is not None:
            gt_disp = read_kitti_disparity(frame.disparity_gt)
            _check_size(gt_disp, labels, frame.disparity_gt)
            with np.errstate(invalid="ignore"):
                evaluated &= ~(np.arange(gt.shape[1])[None, :] - gt_disp < 0)
        elif max_range_m is not None:
            raise ValueError(f"frame {frame.name}: --max-range needs ground-truth disparity (disparity/{frame.name}.png)")
        if min_height_m and frame.height_gt is not None:
            height = read_image(frame.height_gt, cv2.IMREAD_UNCHANGED)
            if height.ndim != 2 or height.dtype != np.uint16:
                raise ValueError(f"height ground truth {frame.height_gt} is {height.dtype} with shape {height.shape}; "
                                 "expected a single-channel uint16 image (mm)")
            _check_size(height, labels, frame.height_gt)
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


def _check_size(gt: np.ndarray, labels: np.ndarray, path) -> None:
    if gt.shape[:2] != labels.shape:
        raise ValueError(f"ground truth {path} is {gt.shape[1]}x{gt.shape[0]} px; expected the image's "
                         f"{labels.shape[1]}x{labels.shape[0]}")


MAX_RANGE_M = 1000.0  # --max-range beyond this is no limit a stereo rig sees


def check_options(max_range_m: float | None = None, limit: int | None = None, min_height_m: float | None = None,
                  names: tuple[str, str, str] = ("max_range_m", "limit", "min_height_m")) -> None:
    """``ValueError`` naming the option (``names``: how the caller calls them, e.g. the flags) unless
    ``max_range_m`` is None or in (0, 1000] m, ``limit`` None or >= 1, ``min_height_m`` None or in [0, 10] m."""
    if max_range_m is not None and not 0.0 < max_range_m <= MAX_RANGE_M:
        raise ValueError(f"{names[0]} is {max_range_m!r}; expected a distance in metres, more than 0 and at most {MAX_RANGE_M:g}")
    if limit is not None and (isinstance(limit, bool) or not isinstance(limit, int) or limit < 1):
        raise ValueError(f"{names[1]} is {limit!r}; expected a number of frames >= 1")
    if min_height_m is not None and not 0.0 <= min_height_m <= 10.0:
        raise ValueError(f"{names[2]} is {min_height_m!r}; expected a height in metres from 0 (score all) to 10")


def check_ground_truth(dataset: StereoDataset, max_range_m: float | None = None, min_height_m: float | None = None,
                       names: tuple[str, str] = ("max_range_m", "min_height_m")) -> None:
    """``ValueError`` before any work if the dataset has nothing to score, or lacks what an option needs:
    ``max_range_m`` ground-truth disparity, ``min_height_m`` (> 0) ground-truth height, on every frame."""
    if not any(f.road_gt is not None or f.obstacle_gt is not None for f in dataset.frames):
        what = "obstacle/" if dataset.layout == "sarbot" else "data_road/training/gt_image_2/"
        raise ValueError(f"{dataset.layout} dataset {dataset.root} has no ground truth ({what} is missing or empty): "
                         "nothing to score")
    for f in dataset.frames:
        if f.obstacle_gt is None:
            continue
        if max_range_m is not None and f.disparity_gt is None:
            raise ValueError(f"frame {f.name}: {names[0]} needs ground-truth disparity (disparity/{f.name}.png)")
        if min_height_m and f.height_gt is None:
            raise ValueError(f"frame {f.name}: {names[1]} needs ground-truth height (height/{f.name}.png)")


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
    check_options(max_range_m, limit, min_height_m)
    frames = dataset.frames[:limit] if limit is not None else dataset.frames
    check_ground_truth(StereoDataset(dataset.root, dataset.layout, frames), max_range_m)
    if min_height_m and any(f.height_gt is None for f in frames if f.obstacle_gt is not None):
        min_height_m = None  # no height ground truth: every obstacle pixel is scored (and the report says so)
    estimators: dict[StereoCamera, TraversabilityEstimator] = {}
    total, total_near = _Counts(), _Counts()
    times, rows = [], []
    try:
        for i, frame in enumerate(frames):
            _evaluate_frame(i, frame, frames, estimators, config, max_range_m, min_height_m, total, total_near, times,
                            rows, on_frame, progress)
    except BaseException:
        if progress and rows:
            print(file=sys.stderr)  # the error goes on its own line, not after the progress
        raise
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


def _evaluate_frame(i, frame, frames, estimators, config, max_range_m, min_height_m, total, total_near, times, rows,
                    on_frame, progress) -> None:
    """One frame of :func:`evaluate_traversability`: run, score, add up, report."""
    est = estimators.get(frame.camera)
    if est is None:
        est = estimators[frame.camera] = TraversabilityEstimator(frame.camera, config.traversability, config.stereo)
    left, right = read_pair(frame)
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


def evaluate_synthetic(config: Config, seed: int = 0) -> tuple[SyntheticPair, TraversabilityResult, dict]:
    """The pipeline on the synthetic plane + :data:`~sarbot.perception.synthetic.DEMO_BOXES` at the
    configured rig (texture ``seed``): the pair, the result, and its figures — the result's
    :meth:`~sarbot.perception.traversability.TraversabilityResult.summary`, the true mounting, and
    obstacle precision / recall over the pixels with a disparity."""
    camera = StereoCamera.from_config(config.camera)
    pair = render_pair(camera, DEMO_BOXES, seed=seed)
    result = TraversabilityEstimator(camera, config.traversability, config.stereo).process(pair.left, pair.right)
    matched = np.isfinite(result.disparity)
    pred = result.masks()["obstacle"] & matched
    truth = pair.obstacle & matched
    figures = result.summary(camera) | {
        "true_camera_height_m": camera.height_m,
        "true_pitch_rad": camera.pitch_rad,
        "obstacle_precision": round(float((pred & truth).sum() / max(pred.sum(), 1)), 4),
        "obstacle_recall": round(float((pred & truth).sum() / max(truth.sum(), 1)), 4),
    }
    return pair, result, figures
