"""The victims node: the tracker's detector on each left image with its disparity, victims placed with
the robot's pose, confirmed over frames and reported (chapter §4.3; :mod:`sarbot.victims`).

Reads ``perception/disparity`` (the trigger: a frame's disparity and ground line, published after its
traversability), ``camera/stereo`` (the frame of the same stamp) and ``localization/pose``; writes
``victims/detections`` each frame and ``victims/reports`` once per victim when confirmed (k of n)
and again each time a sighting refines it (same ``victim_id``). It runs what ``sarbot eval
tracking`` runs offline on an exported drive (:mod:`sarbot.evaluation.tracking`), so the same
frames and poses give the same reports.

With a :class:`~sarbot.victims.state.VictimsState` (the live robot's; never a headless mission, which
stays reproducible) the node goes on from the tracker kept on disk: the same ids, new ones above them,
frame numbers and its reports' stamps after the earlier runs' (the mission clock); at its first step
it publishes every victim it holds again (so navigation and control keep off them and a station learns
them). After each frame that changed a reported victim it writes the state, before publishing.
"""

from __future__ import annotations

import math
import sys
import time
from collections import OrderedDict

import cv2
import msgspec
import numpy as np

from sarbot import msgs
from sarbot.config import Config
from sarbot.navigation.geodesy import LocalFrame
from sarbot.nodes.base import Inbox, Node, Outbox
from sarbot.perception.camera import StereoCamera
from sarbot.perception.vdisparity import GroundLine
from sarbot.victims.detect import build_detector
from sarbot.victims.state import VictimsState
from sarbot.victims.track import VictimTracker, robot_frame_observations, robot_to_map


def snapshot_jpeg(image: np.ndarray, box: tuple[int, int, int, int], max_width_px: int, margin: float = 0.25,
                  quality: int = 80) -> bytes:
    """A JPEG of the box (x, y, w, h; image px) with ``margin`` of its size around it, clipped to the
    image, shrunk to at most ``max_width_px`` wide (never enlarged); b"" if nothing is left."""
    x, y, w, h = box
    mx, my = int(round(w * margin)), int(round(h * margin))
    x0, y0 = max(0, x - mx), max(0, y - my)
    x1, y1 = min(image.shape[1], x + w + mx), min(image.shape[0], y + h + my)
    if x1 <= x0 or y1 <= y0:
        return b""
    crop = image[y0:y1, x0:x1]
    if crop.shape[1] > max_width_px:
        scale = max_width_px / crop.shape[1]
        crop = cv2.resize(crop, (max_width_px, max(1, int(round(crop.shape[0] * scale)))), interpolation=cv2.INTER_AREA)
    ok, buf = cv2.imencode(".jpg", np.ascontiguousarray(crop), [cv2.IMWRITE_JPEG_QUALITY, quality])
    return buf.tobytes() if ok else b""


class VictimsNode(Node):
    """Detects, places and tracks victims on each frame (see the module).

    The detector is the tracker's (``build_detector(config.victims, tracking=True)``), stereo-guided
    when ``victims.stereo.guided``; the tracker is ``victims.track``'s, in ENU at the navigation
    datum (``navigation``). A detection is placed from the disparity of the nearest surface filling
    its box, the camera ``camera_x_m`` ahead of base_link and pitched as the frame's ground line says,
    and the robot's pose at the frame: of the ``localization/pose`` messages received, the one whose
    stamp is nearest the frame's, if within ``max_pose_age_s`` of it; without one the frame's
    detections go out but are not placed (the frame still counts for k of n). Each report carries
    a JPEG crop of the victim's latest sighting (:func:`snapshot_jpeg`, ``snapshot_width_px`` wide
    at most; defaults ``mission.victim_pose_age_s`` and ``mission.snapshot_width_px``). ``detector``
    replaces the built one (tests). ``state``: the tracker's state on disk to go on from and keep
    (see the module; the node closes it). :meth:`close` stops the detector's threads.
    """

    name = "victims"
    subscribes = ("perception/disparity", "camera/stereo", "localization/pose")
    publishes = ("victims/detections", "victims/reports")
    trigger = "perception/disparity"

    KEEP_FRAMES = 8  # stereo frames kept waiting for their disparity
    KEEP_POSES = 64

    def __init__(self, config: Config, camera_x_m: float, *, max_pose_age_s: float | None = None,
                 snapshot_width_px: int | None = None, detector=None, state: VictimsState | None = None):
        m = config.mission
        max_pose_age_s = m.victim_pose_age_s if max_pose_age_s is None else max_pose_age_s
        snapshot_width_px = m.snapshot_width_px if snapshot_width_px is None else snapshot_width_px
        if not (math.isfinite(camera_x_m) and max_pose_age_s >= 0 and snapshot_width_px >= 1):
            raise ValueError(f"need a finite camera_x_m, max_pose_age_s >= 0 and snapshot_width_px >= 1, got "
                             f"{camera_x_m}, {max_pose_age_s}, {snapshot_width_px}")
        self.config = config
        self.camera_x_m = float(camera_x_m)
        self.max_pose_age_ns = int(round(max_pose_age_s * msgs.NS_PER_S))
        self.snapshot_width_px = int(snapshot_width_px)
        self.detector = build_detector(config.victims, tracking=True) if detector is None else detector
        self.tracker = VictimTracker.from_config(LocalFrame.from_config(config.navigation), config.victims.track)
        self.frame_no = 0
        self._frames: OrderedDict[int, msgs.StereoFrame] = OrderedDict()
        self._poses: list[msgs.Pose] = []
        self._camera: StereoCamera | None = None
        self._info: msgs.CameraInfo | None = None
        self._snapshots: dict[int, bytes] = {}
        self.counts = {"frames": 0, "unplaced": 0, "no_image": 0, "failed": 0, "skipped": 0, "reports": 0}
        self.last_error = ""
        self.last_ms = 0.0
        self.state = state
        self.offset_ns = 0  # added to the frames' stamps in the reports: the mission time of earlier runs
        self._pending: Outbox = []  # the victims held at start, published at the first step
        if state is not None:
            saved = state.saved
            self.tracker.resume(saved.tracks, saved.next_id)
            self.frame_no, self.offset_ns = saved.frame_no, saved.offset_ns
            self._snapshots = dict(saved.snapshots)
            self._pending = [("victims/reports", msgspec.structs.replace(r, snapshot=self._snapshots.get(r.victim_id, b"")))
                             for r in self.tracker.reports]
        self._degraded = False
        self._clock_ns = 0  # the mission time of the last write tried

    # -- inputs ------------------------------------------------------------------------------
    def _remember(self, inbox: Inbox) -> None:
        for f in inbox.new("camera/stereo"):
            self._frames[f.stamp_ns] = f
            self._frames.move_to_end(f.stamp_ns)
        while len(self._frames) > self.KEEP_FRAMES:
            self._frames.popitem(last=False)
        self._poses = (self._poses + inbox.new("localization/pose"))[-self.KEEP_POSES:]

    def pose_at(self, stamp_ns: int) -> tuple[float, float, float] | None:
        """The robot's (east, north, yaw) at ``stamp_ns`` (see the class), or None."""
        if not self._poses:
            return None
        p = min(reversed(self._poses), key=lambda p: abs(p.stamp_ns - stamp_ns))  # a tie: the latest
        if abs(p.stamp_ns - stamp_ns) > self.max_pose_age_ns:
            return None
        return (p.x_m, p.y_m, p.yaw_rad)

    def _camera_of(self, info: msgs.CameraInfo) -> StereoCamera:
        """The camera of ``info`` with the configured mounting (kept while the camera stays the same)."""
        if self._camera is None or info != self._info:
            cam = self.config.camera
            self._camera, self._info = StereoCamera.from_info(info, cam.height_m, cam.pitch_rad), info
        return self._camera

    # -- one frame -----------------------------------------------------------------------------
    def step(self, now_ns: int, inbox: Inbox) -> Outbox:
        out, self._pending = self._pending, []
        self.counts["reports"] += len(out)
        self._remember(inbox)
        disparities = inbox.new("perception/disparity")
        if not disparities:
            return out
        self.counts["skipped"] += len(disparities) - 1
        disp = disparities[-1]
        frame = self._frames.get(disp.stamp_ns)
        if frame is None or frame.camera != disp.camera:
            self.counts["no_image"] += 1
            return out
        t0 = time.perf_counter()
        try:
            return out + self._process(frame, disp)
        except Exception as err:  # noqa: BLE001 - a frame that fails is counted; the next one is tried
            self.counts["failed"] += 1
            self.last_error = f"{type(err).__name__}: {err}"
            return out
        finally:
            self.last_ms = (time.perf_counter() - t0) * 1e3

    def _process(self, frame: msgs.StereoFrame, disp: msgs.Disparity) -> Outbox:
        cam, disparity = self._camera_of(disp.camera), disp.disparity
        g = disp.ground_line  # traversability's own line of this frame
        line = None if g is None else GroundLine(g.slope, g.horizon_row, g.v_top, g.v_bottom, g.support)
        det = self.detector
        dets = det.detect(frame.left, det.priors(line, cam, disparity) if self.config.victims.stereo.guided else None)
        stamp = frame.stamp_ns
        out: Outbox = [("victims/detections", msgs.Detections(stamp_ns=stamp, detections=tuple(dets)))]
        placed = robot_frame_observations(dets, disparity, line, cam, self.camera_x_m, self.config.victims.track)
        pose = self.pose_at(stamp)
        if pose is None:
            self.counts["unplaced"] += 1
            placed = []
        clock = stamp + self.offset_ns
        new = self.tracker.update(self.frame_no, [(*robot_to_map(f, l, pose), d.kind, s) for d, f, l, s in placed], clock)
        self.frame_no += 1
        self.counts["frames"] += 1
        boxes = {}  # victim id -> its box in this frame
        for (d, *_), vid in zip(placed, self.tracker.assigned):
            boxes[vid] = d.box
        for rep in new + self.tracker.refined:
            if rep.victim_id in boxes:
                self._snapshots[rep.victim_id] = snapshot_jpeg(frame.left, boxes[rep.victim_id], self.snapshot_width_px)
            out.append(("victims/reports", msgspec.structs.replace(rep, snapshot=self._snapshots.get(rep.victim_id, b""))))
            self.counts["reports"] += 1
        self._keep(clock)
        return out

    def _keep(self, clock_ns: int) -> None:
        """Write the state (before the frame's reports go out); a failed write is reported once (stderr,
        :meth:`status`) and the node goes on: what was not written stays in memory and goes with the
        next write that goes through (tried again at later frames, with the state's backoff)."""
        if self.state is None:
            return
        self._clock_ns = clock_ns
        ok = self.state.save(self.tracker, self.frame_no, clock_ns, self._snapshots)
        self._said(ok)

    def _said(self, ok: bool) -> None:
        if ok == self._degraded:  # a change: say it once
            self._degraded = not ok
            text = (f"degraded, the victims are kept in memory only: {self.state.error}" if not ok
                    else f"victims state {self.state.path} written again, nothing kept in memory only")
            print(f"sarbot: victims node: {text}", file=sys.stderr, flush=True)

    def status(self) -> dict:
        st = "off" if self.state is None else (f"degraded: {self.state.error}" if self._degraded else "kept")
        out = {**self.counts, "victims": len(self.tracker.reports), "last_error": self.last_error,
               "last_ms": round(self.last_ms, 1), "state": st}
        if self.state is not None:
            out["unsaved"] = len(self.state.unsaved(self.tracker, self._snapshots))
        return out

    def close(self) -> None:
        self.detector.close()
        if self.state is not None:
            if self._degraded:  # a last try for what is kept in memory only
                self._said(self.state.save(self.tracker, self.frame_no, self._clock_ns, self._snapshots, force=True))
            self.state.close()
