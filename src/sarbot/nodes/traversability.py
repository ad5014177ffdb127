"""The traversability node: each stereo frame → the obstacle image and f(α), the disparity, and the
obstacles seen as ground points for the map (chapter §4.4; :mod:`sarbot.perception.traversability`).

Reads ``camera/stereo``; writes, stamped with the frame's stamp, ``perception/traversability``
(f(α) per column with the obstacle image), ``perception/disparity`` (float32 px, NaN = none; the
victims node runs on it) and ``perception/obstacles`` (:func:`obstacle_ground_points`). A frame
that cannot be processed, or whose disparity covers less than ``traversability.min_valid_fraction``
of the textured pixels of the image's lower half (the ground ahead; random bytes, a dead or frozen
camera; sky and blank surfaces match in no stereo, see :func:`untrusted`), gives a Traversability with f = 0 and
nearest obstacles unknown (NaN, which the safety layer reads as blocked: the robot stops) and a
status saying why, and no disparity or obstacles.

Frames stamped more than ``mission.stamp_tolerance_s`` behind the node's clock (late) or ahead of it
(a clock step), and frames no newer than the last one taken (out of order), are dropped and counted.
When no frame was taken for ``mission.sensor_timeout_s`` (the camera stopped, or every frame was
dropped) the node publishes, every camera period (``mission.camera_rate_hz``), a "blind"
Traversability stamped with its own clock (f = 0, nearest NaN: the robot stops and does not turn
blind) until a frame is taken again. ``status()["degraded"]`` says why while it lasts (empty when
nothing was dropped, blocked or blind in the last ``sensor_timeout_s``).
"""

from __future__ import annotations

import math
import time

import cv2
import numpy as np

from sarbot import msgs
from sarbot.config import Config
from sarbot.nodes.base import Inbox, Node, Outbox
from sarbot.perception.camera import StereoCamera
from sarbot.perception.disparity import low_texture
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


def untrusted(left: np.ndarray, disparity: np.ndarray, cfg) -> str:
    """Why a frame's disparity cannot be trusted ('' if it can): less than ``cfg.min_valid_fraction`` of
    the textured pixels of the image's lower half (the ground ahead; std over ``cfg.trust_texture_window_px``
    squared of at least ``cfg.trust_texture_std``) matched, or less than
    ``cfg.min_textured_fraction`` of it textured. ``left``: (H, W[, 3]) uint8; ``disparity``: (H, W)
    px, NaN = none; ``cfg``: a ``TraversabilityConfig``."""
    h = disparity.shape[0] // 2
    lower = disparity[h:]
    if not lower.size:
        return "the image has no lower half"
    grey = left if left.ndim == 2 else cv2.cvtColor(left, cv2.COLOR_RGB2GRAY)
    textured = ~low_texture(grey[h:], cfg.trust_texture_window_px, cfg.trust_texture_std) if cfg.trust_texture_std > 0 \
        else np.ones(lower.shape, bool)
    share = float(textured.mean())
    if share < cfg.min_textured_fraction:
        return f"texture in {share:.0%} of the image's lower half (a covered lens, fog or a blank wall)"
    with np.errstate(invalid="ignore"):
        valid = float(np.mean(lower[textured] > 0))  # NaN (no match) is not > 0
    if valid < cfg.min_valid_fraction:
        return f"disparity in {valid:.0%} of the textured lower half of the image (a corrupt frame or a dead camera)"
    return ""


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
        self._now_ns = 0
        self.camera_x_m = float(camera_x_m)
        self.cell_m = float(config.navigation.planner.resolution_m if cell_m is None else cell_m)
        self.max_range_m = float(max_range_m)
        self.max_points = int(max_points)
        self.camera: StereoCamera | None = None
        self.info: msgs.CameraInfo | None = None
        self.estimator: TraversabilityEstimator | None = None
        self.counts = {"frames": 0, "blocked": 0, "no_ground_line": 0, "skipped": 0, "late": 0, "from_the_future": 0,
                       "out_of_order": 0, "blind": 0}
        self.last_status = ""
        self.last_ms = 0.0
        self.tolerance_ns = int(round(m.stamp_tolerance_s * msgs.NS_PER_S))
        self.timeout_ns = int(round(m.sensor_timeout_s * msgs.NS_PER_S))
        self.blind_period_ns = int(round(msgs.NS_PER_S / m.camera_rate_hz))
        self.degraded = ""
        self._last_stamp: int | None = None  # stamp of the last frame taken
        self._taken_ns: int | None = None  # the node's clock when it last took a frame, said blind, went wrong
        self._blind_ns: int | None = None
        self._bad_ns: int | None = None
        self._bad_why = ""

    def _estimator(self, info: msgs.CameraInfo) -> TraversabilityEstimator:
        if self.estimator is None:
            cam = self.config.camera
            self.camera = StereoCamera.from_info(info, cam.height_m, cam.pitch_rad)
            self.info = info
            self.estimator = TraversabilityEstimator(self.camera, self.config.traversability, self.config.stereo)
        return self.estimator

    @staticmethod
    def _unknown(info: msgs.CameraInfo, stamp_ns: int, status: str) -> msgs.Traversability:
        """A Traversability that knows nothing: f = 0, nearest obstacle NaN in every column."""
        alpha = StereoCamera.from_info(info).column_angles()
        n = alpha.shape[0]
        return msgs.Traversability(stamp_ns=stamp_ns, alpha_rad=alpha, f=np.zeros(n), nearest_m=np.full(n, np.nan),
                                   ground_line_found=False, status=status)

    def _blocked(self, frame: msgs.StereoFrame, status: str) -> Outbox:
        self.counts["blocked"] += 1
        self.last_status = status
        self._bad(status)
        return [("perception/traversability", self._unknown(frame.camera, frame.stamp_ns, status))]

    def _bad(self, why: str) -> None:
        self._bad_ns, self._bad_why = self._now_ns, why

    def due(self, now_ns: int, last_ns: int | None, inbox: Inbox) -> bool:
        """On each frame, and every camera period once no frame was taken for ``sensor_timeout_s``."""
        if inbox.has_new("camera/stereo"):
            return True
        return self._blind_due(int(now_ns))

    def _blind_due(self, now: int) -> bool:
        if self.info is None or self._taken_ns is None or now - self._taken_ns < self.timeout_ns:
            return False
        return self._blind_ns is None or now - self._blind_ns >= self.blind_period_ns

    def _take(self, frames: list[msgs.StereoFrame], now: int) -> msgs.StereoFrame | None:
        """The newest frame stamped within the tolerance and newer than the last one taken; the
        others counted (late, from the future, out of order, skipped)."""
        ok = []
        for f in frames:
            off = f.stamp_ns - now
            if off < -self.tolerance_ns:
                self.counts["late"] += 1
                self._bad(f"camera frames late ({-off / msgs.NS_PER_S:.1f} s old): dropped")
            elif off > self.tolerance_ns:
                self.counts["from_the_future"] += 1
                self._bad(f"camera frames stamped {off / msgs.NS_PER_S:.1f} s ahead of the clock: dropped")
            elif self._last_stamp is not None and f.stamp_ns <= self._last_stamp:
                self.counts["out_of_order"] += 1
                self._bad(f"camera frames out of order ({(self._last_stamp - f.stamp_ns) / 1e6:.0f} ms back): dropped")
            else:
                ok.append(f)
        if not ok:
            return None
        frame = max(ok, key=lambda f: f.stamp_ns)
        self.counts["skipped"] += len(ok) - 1
        self._last_stamp = frame.stamp_ns
        return frame

    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        now = self._now_ns = int(now_ns)
        frame = self._take(inbox.new("camera/stereo"), now)
        if frame is None:
            out: Outbox = []
            if self._blind_due(now):
                self._blind_ns = now
                self.counts["blind"] += 1
                since = (now - self._taken_ns) / msgs.NS_PER_S
                why = f"blind: no camera frame taken for {since:.1f} s" + (f" ({self._bad_why})" if self._bad_why and
                                                                          now - self._bad_ns <= self.timeout_ns else "")
                self.last_status = why
                out = [("perception/traversability", self._unknown(self.info, now, why))]
                self._bad_ns = now
                self._bad_why = self._bad_why if self._bad_why.startswith("camera") else "camera stopped"
            self._update_degraded(now)
            return out
        self._taken_ns = now
        t0 = time.perf_counter()
        try:
            return self._process(frame)
        except Exception as err:  # noqa: BLE001 - a bad frame blocks the robot, it does not stop the node
            return self._blocked(frame, f"not processed: {type(err).__name__}: {err}")
        finally:
            self.counts["frames"] += 1
            self.last_ms = (time.perf_counter() - t0) * 1e3
            self._update_degraded(now)

    def _update_degraded(self, now: int) -> None:
        recent = self._bad_ns is not None and now - self._bad_ns <= self.timeout_ns
        if not recent:
            self.degraded = ""
        elif self._taken_ns is not None and now - self._taken_ns >= self.timeout_ns:
            self.degraded = self.last_status  # blind
        else:
            self.degraded = self._bad_why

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
        why = untrusted(frame.left, res.disparity, self.config.traversability)
        if why:
            return self._blocked(frame, f"not trusted: {why}")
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
        return {**self.counts, "last_status": self.last_status, "last_ms": round(self.last_ms, 1),
                "degraded": self.degraded}
