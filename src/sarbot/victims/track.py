"""Victim positions from disparity and the robot pose, and k-of-n tracking over frames.

Frames: the camera's optical frame (x right, y down, z forward), the robot's
base_link (x forward, y left, z up; REP 103) and the map, ENU at the datum
(x east, y north; REP 105); the robot pose is (east, north, yaw), yaw from east
counter-clockwise. The camera sits ``camera_x_m`` ahead of base_link, pitched
down by ``pitch_rad``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sarbot.geometry import compose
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


def robot_to_map(forward: float, left: float, pose: tuple[float, float, float]) -> tuple[float, float]:
    """(east, north) of a base_link point for robot pose (east, north, yaw)."""
    e, n, _ = compose(pose, (forward, left, 0.0))
    return e, n


@dataclass
class Track:
    """Observations of one victim: ENU positions (m), their range sigma (m), kinds, frame numbers."""

    id: int
    east: list[float] = field(default_factory=list)
    north: list[float] = field(default_factory=list)
    sigma: list[float] = field(default_factory=list)
    kinds: list[str] = field(default_factory=list)
    hits: list[int] = field(default_factory=list)  # frame numbers with a detection
    reported: bool = False

    MIN_SIGMA_M = 0.1  # a near fix is not trusted below this

    @property
    def position(self) -> tuple[float, float]:
        """Inverse-variance weighted mean (near fixes count most; equal weights without sigmas)."""
        w = 1.0 / np.maximum(np.asarray(self.sigma), self.MIN_SIGMA_M) ** 2
        return float(np.dot(w, self.east) / w.sum()), float(np.dot(w, self.north) / w.sum())

    def absorb(self, other: "Track") -> None:
        """Take over another track's observations (the same victim confirmed twice)."""
        self.east += other.east
        self.north += other.north
        self.sigma += other.sigma
        self.kinds += other.kinds
        self.hits = sorted(set(self.hits) | set(other.hits))


@dataclass(frozen=True)
class VictimReport:
    """One report per victim: ENU position (m), lat/lon (deg), the kind seen most, frames seen, first frame.
    The position is the track's current estimate: it is refined as the robot sees the victim again."""

    track_id: int
    east_m: float
    north_m: float
    lat_deg: float
    lon_deg: float
    kind: str
    frames_seen: int
    first_frame: int


class VictimTracker:
    """Associates per-frame victim positions (ENU) with tracks; reports a track seen in k of the last n frames, once.

    Observations (east, north, kind[, sigma_m]) join the nearest track within
    max(``gate_m``, 3·sigma_m): sigma_m is the observation's range uncertainty (stereo:
    Z²·σ_d / (fx·B), growing with the square of the distance). A newly confirmed
    track within ``merge_m`` of a reported one is that victim seen again: its
    observations join the report's track instead of a second report. Reported
    tracks keep taking observations, so :attr:`reports` positions improve as the
    robot comes nearer (inverse-variance weighting).
    """

    def __init__(self, frame: LocalFrame, k: int = 3, n: int = 5, gate_m: float = 1.5, merge_m: float | None = None):
        if not 1 <= k <= n:
            raise ValueError(f"need 1 <= k <= n, got k={k}, n={n}")
        if gate_m <= 0:
            raise ValueError(f"gate_m must be > 0, got {gate_m}")
        self.frame, self.k, self.n, self.gate_m = frame, k, n, gate_m
        self.merge_m = 2.0 * gate_m if merge_m is None else merge_m  # a confirmed track this near a report is that victim
        self.tracks: list[Track] = []
        self._next = 0

    def _report(self, t: Track) -> VictimReport:
        e, n = t.position
        lat, lon, _ = self.frame.to_geodetic(e, n, 0.0)
        kind = max(set(t.kinds), key=t.kinds.count)
        return VictimReport(t.id, round(e, 3), round(n, 3), lat, lon, kind, len(t.hits), t.hits[0])

    @property
    def reports(self) -> list[VictimReport]:
        """Every victim reported so far, with its current position estimate."""
        return [self._report(t) for t in self.tracks if t.reported]

    def update(self, frame_no: int, observations: list[tuple]) -> list[VictimReport]:
        """Add one frame's observations (east, north, kind[, sigma_m]); returns reports newly confirmed in this frame."""
        used: set[int] = set()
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
            if not best.hits or best.hits[-1] != frame_no:
                best.hits.append(frame_no)
        new = []
        for t in list(self.tracks):
            recent = [h for h in t.hits if h > frame_no - self.n]
            if t.reported or len(recent) < self.k:
                continue
            e, n = t.position
            same = [r for r in self.tracks if r.reported and math.hypot(e - r.position[0], n - r.position[1]) <= self.merge_m]
            if same:  # the same victim seen again from elsewhere: one report per victim
                min(same, key=lambda r: math.hypot(e - r.position[0], n - r.position[1])).absorb(t)
                self.tracks.remove(t)
                continue
            t.reported = True
            new.append(self._report(t))
        # forget unconfirmed tracks not seen within the window
        self.tracks = [t for t in self.tracks if t.reported or t.hits[-1] > frame_no - self.n]
        return new
