"""Victim positions from disparity and the robot pose, and k-of-n tracking over frames.

Frames: the camera's optical frame (x right, y down, z forward), the robot's
base_link (x forward, y left, z up; REP 103) and the map, ENU at the datum
(x east, y north; REP 105); the robot pose is (east, north, yaw), yaw from east
counter-clockwise. The camera sits ``camera_x_m`` ahead of base_link, pitched
down by ``pitch_rad``.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from sarbot.geometry import compose
from sarbot.msgs import VictimReport
from sarbot.navigation.geodesy import LocalFrame


def box_disparity(disparity: np.ndarray, box: tuple[int, int, int, int], min_valid: int = 5) -> float | None:
    """Robust disparity (px) of a box: the median of the valid (finite, > 0) values in its central half,
    or ``None`` with fewer than ``min_valid`` of them."""
    vals = _central_valid(disparity, box)
    return float(np.median(vals)) if vals.size >= min_valid else None


def _central_valid(disparity: np.ndarray, box: tuple[int, int, int, int]) -> np.ndarray:
    """The valid (finite, > 0) disparities (px) of a box's central half (x, y, w, h; image px)."""
    if disparity.ndim != 2:
        raise ValueError(f"disparity must be 2-D, got shape {disparity.shape}")
    x, y, w, h = box
    x0, x1 = max(0, x + w // 4), min(disparity.shape[1], x + w - w // 4)
    y0, y1 = max(0, y + h // 4), min(disparity.shape[0], y + h - h // 4)
    patch = disparity[y0:y1, x0:x1]
    return patch[np.isfinite(patch) & (patch > 0)]


def nearest_surface_disparity(disparity: np.ndarray, box: tuple[int, int, int, int], min_valid: int = 5,
                              spread: float = 0.2, min_share: float = 0.25) -> float | None:
    """Disparity (px) of the nearest surface filling much of a box: what a person in the box is at.

    A sitting or curled person fills only part of their box, so the median of the box mixes in
    what lies behind them (a wall, far ground: placed metres too far). Of the valid (finite,
    > 0) values in the box's central half, histogrammed by log disparity (bins ``spread`` / 2
    wide, smoothed), the peak nearest the camera holding at least ``min_share`` of the largest
    peak is taken; the result is the median of the values within ``spread`` (relative) of it.
    ``None`` with fewer than ``min_valid`` values."""
    if not (spread > 0 and 0 < min_share <= 1):
        raise ValueError(f"need spread > 0 and 0 < min_share <= 1, got {spread}, {min_share}")
    vals = _central_valid(disparity, box)
    if vals.size < min_valid:
        return None
    lv = np.log(vals.astype(np.float64))
    nbins = max(1, int(np.ceil((lv.max() - lv.min()) / (spread / 2))))
    hist, edges = np.histogram(lv, bins=nbins, range=(lv.min(), lv.min() + nbins * spread / 2))
    smooth = np.convolve(np.pad(hist, 1), [1, 2, 1], mode="valid")
    padded = np.pad(smooth, 1, constant_values=-1)
    peaks = np.flatnonzero((smooth >= padded[:-2]) & (smooth >= padded[2:]) & (smooth >= min_share * smooth.max()))
    centre = (edges[peaks[-1]] + edges[peaks[-1] + 1]) / 2  # the nearest: largest disparity
    return float(np.median(vals[np.abs(lv - centre) <= spread]))


def detection_in_robot_frame(box, disparity_px: float, camera, pitch_rad: float, camera_x_m: float = 0.0) -> tuple[float, float]:
    """(forward, left) in metres, in base_link, of the box centre at ``disparity_px``."""
    if not disparity_px > 0:
        raise ValueError(f"disparity must be > 0 px, got {disparity_px}")
    x, y, w, h = box
    u, v = x + w / 2.0, y + h / 2.0
    z = camera.fx * camera.baseline_m / disparity_px
    xc = (u - camera.cx) * z / camera.fx
    yc = (v - camera.cy) * z / camera.fy
    forward = camera_x_m + z * math.cos(pitch_rad) - yc * math.sin(pitch_rad)
    return forward, -xc


def robot_frame_observations(detections, disparity: np.ndarray, line, camera, camera_x_m: float,
                             cfg) -> list[tuple[object, float, float, float]]:
    """The detections a tracker takes, placed in base_link: ``(detection, forward m, left m, sigma m)`` each.

    Only detections of ``cfg.kinds`` (a ``VictimsTrackConfig``) are placed, at the disparity of the
    nearest surface filling their box (:func:`nearest_surface_disparity`), with the camera's pitch
    from the frame's ground ``line`` (else the camera's nominal pitch, else 0), ``camera_x_m``
    ahead of base_link; those beyond ``cfg.max_depth_m`` ahead are left out. sigma is the range's
    standard deviation Z²·σ_d/(fx·B), σ_d = ``cfg.disparity_sigma_px``."""
    pitch = line.pitch_rad(camera) if line is not None else (camera.pitch_rad or 0.0)
    out = []
    for d in detections:
        if d.kind not in cfg.kinds:
            continue
        disp = nearest_surface_disparity(disparity, d.box)
        if disp is None:
            continue
        f, l = detection_in_robot_frame(d.box, disp, camera, pitch, camera_x_m)
        if f > cfg.max_depth_m:
            continue
        out.append((d, f, l, camera.fx * camera.baseline_m * cfg.disparity_sigma_px / disp ** 2))
    return out


def robot_to_map(forward: float, left: float, pose: tuple[float, float, float]) -> tuple[float, float]:
    """(east, north) of a base_link point for robot pose (east, north, yaw)."""
    e, n, _ = compose(pose, (forward, left, 0.0))
    return e, n


@dataclass
class Track:
    """Observations of one victim: ENU positions (m), their range sigma (m), kinds; the frame numbers it
    was seen in (``hits``) and those frames' stamps (``stamps``, ns; one per hit)."""

    id: int
    east: list[float] = field(default_factory=list)
    north: list[float] = field(default_factory=list)
    sigma: list[float] = field(default_factory=list)
    kinds: list[str] = field(default_factory=list)
    hits: list[int] = field(default_factory=list)  # frame numbers with a detection
    stamps: list[int] = field(default_factory=list)  # their stamps (ns)
    reported: bool = False

    MIN_SIGMA_M = 0.1  # a near fix is not trusted below this

    def _weights(self) -> np.ndarray:
        return 1.0 / np.maximum(np.asarray(self.sigma), self.MIN_SIGMA_M) ** 2

    @property
    def position(self) -> tuple[float, float]:
        """Inverse-variance weighted mean (near fixes count most; equal weights without sigmas)."""
        w = self._weights()
        return float(np.dot(w, self.east) / w.sum()), float(np.dot(w, self.north) / w.sum())

    @property
    def position_sigma(self) -> float | None:
        """Standard deviation (m) of :attr:`position` from the observations' sigmas, 1/√Σw; None without sigmas."""
        if not any(s > 0 for s in self.sigma):
            return None
        return float(1.0 / math.sqrt(self._weights().sum()))

    @property
    def kind(self) -> str:
        """The kind seen most (a tie: the one seen first)."""
        return Counter(self.kinds).most_common(1)[0][0]

    @property
    def confidence(self) -> float:
        """The share of frames from the first sighting to the last in which the victim was seen (0–1]."""
        return len(self.hits) / (self.hits[-1] - self.hits[0] + 1)

    def seen(self, frame_no: int, stamp_ns: int) -> None:
        if not self.hits or self.hits[-1] != frame_no:
            self.hits.append(frame_no)
            self.stamps.append(stamp_ns)

    def absorb(self, other: "Track") -> None:
        """Take over another track's observations (the same victim confirmed twice)."""
        self.east += other.east
        self.north += other.north
        self.sigma += other.sigma
        self.kinds += other.kinds
        seen = dict(zip(self.hits, self.stamps)) | dict(zip(other.hits, other.stamps))
        self.hits = sorted(seen)
        self.stamps = [seen[h] for h in self.hits]


class VictimTracker:
    """Associates per-frame victim positions (ENU) with tracks; reports a track seen in k of the last n frames.

    Observations (east, north, kind[, sigma_m]) join the nearest track within
    max(``gate_m``, 3·sigma_m): sigma_m is the observation's range uncertainty (stereo:
    Z²·σ_d / (fx·B), growing with the square of the distance). A newly confirmed
    track within ``merge_m`` of a reported one is that victim seen again: its
    observations join the report's track instead of a second report. Reported
    tracks keep taking observations, so :attr:`reports` positions improve as the
    robot comes nearer (inverse-variance weighting).

    Reports are :class:`sarbot.msgs.VictimReport` s: ``victim_id`` is the track's id, the
    position is rounded to the millimetre, ``first_seen_ns``/``last_seen_ns`` are the stamps
    of the first and last frames it was seen in, ``sightings`` those frames, ``confidence``
    the share of frames it was seen in between (:attr:`Track.confidence`), the snapshot empty.
    """

    def __init__(self, frame: LocalFrame, k: int = 3, n: int = 5, gate_m: float = 1.5, merge_m: float | None = None):
        if not 1 <= k <= n:
            raise ValueError(f"need 1 <= k <= n, got k={k}, n={n}")
        if gate_m <= 0:
            raise ValueError(f"gate_m must be > 0, got {gate_m}")
        self.frame, self.k, self.n, self.gate_m = frame, k, n, gate_m
        self.merge_m = 2.0 * gate_m if merge_m is None else merge_m  # a confirmed track this near a report is that victim
        self.tracks: list[Track] = []
        self.refined: list[VictimReport] = []  # of the last update: victims reported before that it refined
        self.assigned: list[int] = []  # of the last update: the track id each observation joined
        self._next = 0

    @classmethod
    def from_config(cls, frame: LocalFrame, cfg) -> "VictimTracker":
        """From a :class:`sarbot.config.VictimsTrackConfig` (``victims.track``)."""
        return cls(frame, cfg.k, cfg.n, cfg.gate_m)

    def _report(self, t: Track) -> VictimReport:
        e, n = t.position
        lat, lon, _ = self.frame.to_geodetic(e, n, 0.0)
        return VictimReport(stamp_ns=t.stamps[-1], victim_id=t.id, kind=t.kind, east_m=round(e, 3), north_m=round(n, 3),
                            lat_deg=lat, lon_deg=lon, confidence=t.confidence, first_seen_ns=t.stamps[0],
                            last_seen_ns=t.stamps[-1], sightings=len(t.hits), position_sigma_m=t.position_sigma)

    @property
    def next_id(self) -> int:
        """The id the next new track gets (ids are never reused)."""
        return self._next

    def resume(self, tracks: list[Track], next_id: int) -> None:
        """Go on from reported tracks kept from an earlier run (:mod:`sarbot.victims.state`): they replace
        the tracks held, in id order (the order they were made in), and new tracks get ids from
        ``next_id`` on (above every kept one). Their frame numbers must lie below the next frame's."""
        if any(not t.reported or not t.hits for t in tracks):
            raise ValueError("only reported tracks with sightings can be resumed")
        top = max((t.id for t in tracks), default=-1)
        if next_id <= top:
            raise ValueError(f"next_id {next_id} must lie above every kept track id (up to {top})")
        self.tracks = sorted(tracks, key=lambda t: t.id)
        self._next = int(next_id)
        self.refined, self.assigned = [], []

    def track(self, victim_id: int) -> Track | None:
        """The track of a victim id (a report's ``victim_id``), or None once it is forgotten."""
        return next((t for t in self.tracks if t.id == victim_id), None)

    @property
    def reports(self) -> list[VictimReport]:
        """Every victim reported so far, with its current position estimate."""
        return [self._report(t) for t in self.tracks if t.reported]

    def update(self, frame_no: int, observations: list[tuple], stamp_ns: int | None = None) -> list[VictimReport]:
        """Add one frame's observations (east, north, kind[, sigma_m]); returns reports newly confirmed in this frame.

        ``frame_no`` counts frames (k of the last n); ``stamp_ns`` is the frame's stamp (default: the
        frame number). Afterwards :attr:`refined` holds the reports of victims reported before that this
        frame's observations refined, and :attr:`assigned` the id of the track each observation joined
        (a victim's id once its confirmation merged it into an earlier report)."""
        stamp = frame_no if stamp_ns is None else int(stamp_ns)
        used: set[int] = set()
        assigned: list[Track] = []
        for obs in observations:
            if len(obs) not in (3, 4):
                raise ValueError(f"an observation is (east, north, kind[, sigma_m]), got {obs!r}")
            e, n, kind = obs[:3]
            sigma = float(obs[3]) if len(obs) == 4 else 0.0
            if not (math.isfinite(e) and math.isfinite(n) and math.isfinite(sigma) and sigma >= 0):
                raise ValueError(f"observation position and sigma must be finite (sigma >= 0), got {obs!r}")
            best, dist = None, max(self.gate_m, 3.0 * sigma)
            for t in self.tracks:
                if t.id in used:
                    continue
                pe, pn = t.position
                d = math.hypot(e - pe, n - pn)
                if d <= dist:
                    best, dist = t, d
            if best is None:
                best = Track(self._next)
                self._next += 1
                self.tracks.append(best)
            used.add(best.id)
            best.east.append(float(e))
            best.north.append(float(n))
            best.sigma.append(sigma)
            best.kinds.append(kind)
            best.seen(frame_no, stamp)
            assigned.append(best)
        refined = {t.id for t in self.tracks if t.reported and t.id in used}
        into: dict[int, Track] = {}
        new: list[Track] = []
        for t in list(self.tracks):
            recent = [h for h in t.hits if h > frame_no - self.n]
            if t.reported or len(recent) < self.k:
                continue
            e, n = t.position
            same = [r for r in self.tracks if r.reported and math.hypot(e - r.position[0], n - r.position[1]) <= self.merge_m]
            if same:  # the same victim seen again from elsewhere: one report per victim
                r = min(same, key=lambda r: math.hypot(e - r.position[0], n - r.position[1]))
                r.absorb(t)
                self.tracks.remove(t)
                into[t.id] = r
                refined.add(r.id)
                continue
            t.reported = True
            new.append(t)
        # forget unconfirmed tracks not seen within the window
        self.tracks = [t for t in self.tracks if t.reported or t.hits[-1] > frame_no - self.n]
        self.assigned = [into.get(t.id, t).id for t in assigned]
        self.refined = [self._report(t) for t in self.tracks if t.id in refined and t not in new]
        return [self._report(t) for t in new]
