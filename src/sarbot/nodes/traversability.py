"""The traversability node: each stereo frame → the obstacle image and f(α), the disparity, and the
obstacles seen as ground points for the map (chapter §4.4; :mod:`sarbot.perception.traversability`).

Reads ``camera/stereo``; writes, stamped with the frame's stamp, ``perception/traversability``
(f(α) per column with the obstacle image), ``perception/disparity`` (float32 px, NaN = none; the
victims node runs on it) and ``perception/obstacles`` (:func:`obstacle_ground_points`). A frame
that cannot be processed gives a Traversability with f = 0 (blocked) and a status saying why.
"""

from __future__ import annotations

import math
import time

import numpy as np

from sarbot import msgs
from sarbot.config import Config
from sarbot.nodes.base import Inbox, Node, Outbox
from sarbot.perception.camera import StereoCamera
from sarbot.perception.traversability import OBSTACLE, TraversabilityEstimator


def obstacle_ground_points(labels: np.ndarray, disparity: np.ndarray, camera: StereoCamera, pitch_rad: float,
                           camera_x_m: float, cell_m: float, max_range_m: float, max_points: int,
                           row_step: int = 1) -> np.ndarray:
    """Where the obstacle pixels of a frame stand on the ground, in base_link (x forward, y left; m).

    Each ``OBSTACLE`` pixel (u, v) of ``labels`` (rows, cols) with a disparity d > 0 px is the point
    z = fx·B/d along its ray, seen by the camera ``camera_x_m`` ahead of base_link and pitched down by
    ``pitch_rad``; its (forward, left) is kept if it lies within ``max_range_m`` of the camera. The
    points are gathered per ``cell_m`` square (their mean), and of those cells the ``max_points``
    nearest the robot are returned, nearest first: (K, 2) float64. Only every ``row_step``-th row
    is read (rows repeated by a matcher that matched every n-th row hold nothing more)."""
    if labels.shape != disparity.shape or labels.ndim != 2:
        raise ValueError(f"labels {labels.shape} and disparity {disparity.shape} must be one (rows, cols) shape")
    if not (cell_m > 0 and max_range_m > 0 and max_points >= 0 and row_step >= 1):
        raise ValueError(f"need cell_m > 0, max_range_m > 0, max_points >= 0, row_step >= 1; got {cell_m}, "
                         f"{max_range_m}, {max_points}, {row_step}")
    lab, disp = labels[::row_step], disparity[::row_step]
    with np.errstate(invalid="ignore"):
        vv, uu = np.nonzero((lab == OBSTACLE) & (disp > camera.fx * camera.baseline_m / max_range_m))
    if vv.size == 0 or max_points == 0:
        return np.zeros((0, 2))
    d = disp[vv, uu].astype(np.float64)
    z = camera.fx * camera.baseline_m / d
    xc = (uu - camera.cx) * z / camera.fx
    yc = (vv * row_step - camera.cy) * z / camera.fy
    forward = camera_x_m + z * math.cos(pitch_rad) - yc * math.sin(pitch_rad)
    left = -xc
    fi, li = np.floor(forward / cell_m).astype(np.int64), np.floor(left / cell_m).astype(np.int64)
    li -= li.min()
    _, inverse, counts = np.unique(fi * (int(li.max()) + 1) + li, return_inverse=True, return_counts=True)  # one key per cell
    pts = np.stack([np.bincount(inverse, forward), np.bincount(inverse, left)], axis=1) / counts[:, None]
    order = np.argsort(np.hypot(pts[:, 0], pts[:, 1]), kind="stable")
    return pts[order[:max_points]]


def blank_image(image: np.ndarray) -> bool:
    """Whether an image holds nothing to match: one grey level throughout (all black, all white)."""
    view = image[::4, ::4]
    return int(view.max()) - int(view.min()) < 2


def ground_line_fit(line) -> msgs.GroundLineFit | None:
    """A :class:`~sarbot.perception.vdisparity.GroundLine` as it travels (None stays None)."""
    if line is None:
        return None
    return msgs.GroundLineFit(slope=float(line.slope), horizon_row=float(line.horizon_row), v_top=int(line.v_top),
                              v_bottom=int(line.v_bottom), support=int(line.support))


class TraversabilityNode(Node):
    """Runs a :class:`~sarbot.perception.traversability.TraversabilityEstimator` on each stereo frame.

    The estimator is built from the config (``stereo``, ``traversability``) and the first frame's
    CameraInfo, with the nominal mounting of ``config.camera`` (``height_m``, ``pitch_rad``); a
    later frame of another camera, a blank image or a failure inside the pipeline give a blocked
    Traversability (f = 0) whose status says why, and no disparity or obstacles. A frame without a
    ground line is blocked too (the estimator's own status), but its disparity and the obstacles
    labelled against the nominal ground still go out.

    ``camera_x_m``: the camera's offset ahead of base_link (m); obstacles are gathered per
    ``cell_m`` (default: the planner's grid resolution), within ``max_range_m`` of the camera, at most
    ``max_points`` of them (:func:`obstacle_ground_points`; defaults ``mission.obstacle_points_range_m``
    and ``mission.obstacle_points_max``). When several frames wait, the newest
    is processed and the others are counted as skipped.
    """

    name = "traversability"
    subscribes = ("camera/stereo",)
    publishes = ("perception/traversability", "perception/disparity", "perception/obstacles")
    trigger = "camera/stereo"

    def __init__(self, config: Config, camera_x_m: float, *, cell_m: float | None = None, max_range_m: float | None = None,
                 max_points: int | None = None):
        m = config.mission
        max_range_m = m.obstacle_points_range_m if max_range_m is None else max_range_m
        max_points = m.obstacle_points_max if max_points is None else max_points
        if not (math.isfinite(camera_x_m) and max_range_m > 0 and max_points >= 0):
            raise ValueError(f"need a finite camera_x_m, max_range_m > 0 and max_points >= 0, got {camera_x_m}, "
                             f"{max_range_m}, {max_points}")
        self.config = config
        self.camera_x_m = float(camera_x_m)
        self.cell_m = float(config.navigation.planner.resolution_m if cell_m is None else cell_m)
        self.max_range_m = float(max_range_m)
        self.max_points = int(max_points)
        self.camera: StereoCamera | None = None
        self.info: msgs.CameraInfo | None = None
        self.estimator: TraversabilityEstimator | None = None
        self.counts = {"frames": 0, "blocked": 0, "no_ground_line": 0, "skipped": 0}
        self.last_status = ""
        self.last_ms = 0.0

    def _estimator(self, info: msgs.CameraInfo) -> TraversabilityEstimator:
        if self.estimator is None:
            cam = self.config.camera
            self.camera = StereoCamera.from_info(info, cam.height_m, cam.pitch_rad)
            self.info = info
            self.estimator = TraversabilityEstimator(self.camera, self.config.traversability, self.config.stereo)
        return self.estimator

    def _blocked(self, frame: msgs.StereoFrame, status: str) -> Outbox:
        self.counts["blocked"] += 1
        self.last_status = status
        alpha = StereoCamera.from_info(frame.camera).column_angles()
        n = alpha.shape[0]
        return [("perception/traversability", msgs.Traversability(
            stamp_ns=frame.stamp_ns, alpha_rad=alpha, f=np.zeros(n), nearest_m=np.full(n, np.inf),
            ground_line_found=False, status=status))]

    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        frames = inbox.new("camera/stereo")
        if not frames:
            return []
        self.counts["skipped"] += len(frames) - 1
        frame = frames[-1]
        t0 = time.perf_counter()
        try:
            return self._process(frame)
        except Exception as err:  # noqa: BLE001 - a bad frame blocks the robot, it does not stop the node
            return self._blocked(frame, f"not processed: {type(err).__name__}: {err}")
        finally:
            self.counts["frames"] += 1
            self.last_ms = (time.perf_counter() - t0) * 1e3

    def _process(self, frame: msgs.StereoFrame) -> Outbox:
        est = self._estimator(frame.camera)
        if frame.camera != self.info:
            c, e = frame.camera, self.info
            return self._blocked(frame, f"not processed: the frame is {c.width}x{c.height} (fx {c.fx:g}), the camera "
                                        f"{e.width}x{e.height} (fx {e.fx:g})")
        for side, img in (("left", frame.left), ("right", frame.right)):
            if blank_image(img):
                return self._blocked(frame, f"not processed: the {side} image is blank (all {int(img.flat[0])})")
        res = est.process(frame.left, frame.right)
        cam = self.camera
        if res.line is not None:
            pitch = res.line.pitch_rad(cam)
        else:
            self.counts["no_ground_line"] += 1
            pitch = cam.pitch_rad or 0.0
        self.last_status = res.status
        points = obstacle_ground_points(res.labels, res.disparity, cam, pitch, self.camera_x_m, self.cell_m,
                                        self.max_range_m, self.max_points, est.step)
        stamp = frame.stamp_ns
        return [
            ("perception/traversability", res.to_msg(stamp, obstacle_image=True)),
            ("perception/disparity", msgs.Disparity(stamp_ns=stamp, disparity=np.ascontiguousarray(res.disparity, np.float32),
                                                    camera=frame.camera, ground_line=ground_line_fit(res.line))),
            ("perception/obstacles", msgs.ObstaclePoints(stamp_ns=stamp, points_m=points)),
        ]

    def status(self) -> dict:
        return {**self.counts, "last_status": self.last_status, "last_ms": round(self.last_ms, 1)}
