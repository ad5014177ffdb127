"""Terrain traversability from stereo (chapter §4.4): ground band, masks, obstacle function.

Labels per pixel of the left image (origin top-left): ``UNKNOWN`` (no disparity,
or no ground line in the frame), ``TRAVERSABLE`` (within the roughness band around
the ground line) and ``OBSTACLE`` (outside it: standing up from the ground, or a
hole below it).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import cv2
import numpy as np

from sarbot.config import StereoConfig, TraversabilityConfig
from sarbot.msgs import Traversability
from sarbot.perception.camera import StereoCamera
from sarbot.perception.disparity import DisparityMatcher, check_disparity
from sarbot.perception.ground import GroundSurface, fit_ground_surface
from sarbot.perception.vdisparity import (
    GroundLine,
    GroundLineSmoother,
    disparity_bins,
    fit_ground_line,
    v_disparity,
)

UNKNOWN, TRAVERSABLE, OBSTACLE = 0, 1, 2
_OBSTACLE_IMAGE_VALUES = np.array([128, 0, 255], np.uint8)  # by label: unknown, traversable, obstacle


def ground_band(
    line: GroundLine, camera: StereoCamera, params: TraversabilityConfig, d_ground: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ground disparity and band half-widths per image row.

    Returns ``(d_ground, below, above)``, each (rows,) float64 px: a pixel of row v is
    ground when d_ground[v] − below[v] ≤ d ≤ d_ground[v] + above[v]. ``d_ground`` is
    the line's unless another (e.g. a :class:`GroundSurface`'s rows) is passed.

    With ``roughness_px`` the band is that many disparity px on both sides. With
    ``roughness_m`` = h it is exact for the plane: a point h above the ground has
    d = d_g·H/(H − h) and one h below has d = d_g·H/(H + h), H the camera height
    implied by the line; ``min_band_px`` bounds the band from below (matcher noise).
    """
    if d_ground is None:
        d_ground = line.disparity_at(np.arange(camera.height, dtype=np.float64))
    elif np.shape(d_ground) != (camera.height,):
        raise ValueError(f"d_ground must have one value per image row ({camera.height},), got shape {np.shape(d_ground)}")
    if params.roughness_m is None:
        half = np.full(camera.height, params.roughness_px)
        return d_ground, half, half.copy()
    height = line.camera_height_m(camera)
    h = min(params.roughness_m, 0.95 * height)
    dg = np.maximum(d_ground, 0.0)
    above = np.maximum(dg * h / (height - h), params.min_band_px)
    below = np.maximum(dg * h / (height + h), params.min_band_px)
    return d_ground, below, above


def nominal_ground_line(camera: StereoCamera) -> GroundLine | None:
    """The ground line of a level ground plane for the camera's nominal mounting, or None if unknown.

    d_g(v) = (B·fx/H)·((v − cy)·cos θ / fy + sin θ): slope B·fx·cos θ / (fy·H),
    horizon cy − fy·tan θ (θ = ``pitch_rad``, positive down; H = ``height_m``).
    """
    if camera.height_m is None or camera.pitch_rad is None:
        return None
    slope = camera.baseline_m * camera.fx * math.cos(camera.pitch_rad) / (camera.fy * camera.height_m)
    horizon = camera.cy - camera.fy * math.tan(camera.pitch_rad)
    return GroundLine(slope, horizon, 0, camera.height - 1, 0)


def classify(disparity: np.ndarray, d_ground: np.ndarray, below: np.ndarray, above: np.ndarray) -> np.ndarray:
    """Label each pixel UNKNOWN / TRAVERSABLE / OBSTACLE from its disparity and the ground band.

    ``disparity`` (rows, cols) px with NaN invalid; ``d_ground`` the ground's
    disparity, (rows,) per row or (rows, cols) per pixel (a tilted surface);
    ``below``/``above`` (rows,) band half-widths as returned by :func:`ground_band`.
    Returns (rows, cols) uint8 labels.
    """
    disp = check_disparity(disparity)
    rows = disp.shape[0]
    for name, arr in (("below", below), ("above", above)):
        if np.shape(arr) != (rows,):
            raise ValueError(f"{name} must have one value per image row ({rows},), got shape {np.shape(arr)}")
    ground = np.asarray(d_ground, dtype=np.float32)
    if ground.shape == (rows,):
        ground = ground[:, None]
    elif ground.shape != disp.shape:
        raise ValueError(f"d_ground must be per row ({rows},) or per pixel {disp.shape}, got shape {ground.shape}")
    lo = np.broadcast_to(ground - np.asarray(below, np.float32)[:, None], disp.shape)
    hi = np.broadcast_to(ground + np.asarray(above, np.float32)[:, None], disp.shape)
    # cv2.inRange is one SIMD pass; NaN compares false, so it falls outside the band.
    inside = cv2.inRange(disp, np.ascontiguousarray(lo), np.ascontiguousarray(hi))
    labels = np.where(inside > 0, np.uint8(TRAVERSABLE), np.uint8(OBSTACLE))
    labels[np.isnan(disp)] = UNKNOWN
    return labels


SLOPE_ROWS = 16  # rows over which a pixel's disparity growth is measured


def release_slopes(
    labels: np.ndarray,
    disparity: np.ndarray,
    d_ground: np.ndarray,
    line: GroundLine,
    camera: StereoCamera,
    params: TraversabilityConfig,
    row_scale: int = 1,
) -> None:
    """Relabel in place as traversable the obstacle pixels that are only sloping ground.

    Terrain rising ahead leaves the ground surface by more than the roughness, yet
    it is no obstacle when the robot can drive up it. A plane's disparity is linear in
    the image: on a surface pitched φ below the optical axis (the ground plane: the
    camera's pitch θ from the ground line), a pixel on row v with disparity d whose
    disparity grows by δ per row down the image satisfies d/δ = (v − cy) + fy·tan φ,
    whatever its distance. So the local surface rises β = φ − θ above the ground plane,
    and the pixel is released when β ≤ ``slope_release_max_rad``; an upright face
    (δ ≈ 0) never is. δ is measured over 16 rows. Only pixels less than
    ``slope_release_m`` above the surface are released, so the tops of boxes and cars
    (level, like ground) stay obstacles. ``row_scale``: image rows per row of the
    maps (``camera`` is in map rows).
    """
    height = line.camera_height_m(camera)
    h = min(params.slope_release_m, 0.95 * height)
    rows, cols = disparity.shape
    k = max(1, SLOPE_ROWS // row_scale)
    # fy·tan φ of the steepest surface released (φ at or past π/2: every rising surface is)
    phi = line.pitch_rad(camera) + params.slope_release_max_rad
    limit = np.float32(camera.fy * math.tan(phi)) if phi < math.pi / 2 - 1e-3 else np.float32(np.inf)
    # Only obstacle pixels can be released: work on their flat indices.
    idx = np.flatnonzero(labels.ravel() == OBSTACLE)
    idx = idx[idx < (rows - k) * cols]
    d = disparity.ravel()[idx]
    growth = (disparity.ravel()[idx + k * cols] - d) / np.float32(k)
    row = idx // cols
    ground = np.asarray(d_ground, np.float32)
    g = ground[row] if ground.ndim == 1 else ground.ravel()[idx]
    with np.errstate(invalid="ignore", divide="ignore"):
        release = (g > 0) & (d <= g * np.float32(height / (height - h))) & (growth > 0)
        release &= d / growth - (row.astype(np.float32) - np.float32(camera.cy)) <= limit
    labels.ravel()[idx[release]] = TRAVERSABLE


@dataclass(frozen=True)
class ColumnObstacles:
    """The per-column obstacle function used by the avoidance behaviour (SPEC §3, eq. 4.6).

    All arrays have shape (cols,): ``alpha`` the column's steering angle (rad,
    positive = left), ``f`` ∈ [0, 1] (1 = free, 0 = blocked within the stop
    distance), ``nearest_m`` the depth of the nearest obstacle seen in that column
    (inf if none), ``valid_fraction`` the share of the column's below-horizon pixels
    that have a disparity.
    """

    alpha: np.ndarray
    f: np.ndarray
    nearest_m: np.ndarray
    valid_fraction: np.ndarray


def obstacle_function(
    disparity: np.ndarray,
    labels: np.ndarray,
    camera: StereoCamera,
    params: TraversabilityConfig,
    horizon_row: float | None = None,
    bins: np.ndarray | None = None,
) -> ColumnObstacles:
    """f(α) per image column from the obstacle pixels' disparities.

    In each column the nearest obstacle is the ``min_obstacle_pixels``-th largest
    obstacle disparity (isolated speckles do not count), at depth z = fx·B/d. Its
    nearness is inverted and normalised: f = clip((z − stop) / (free − stop), 0, 1).
    Each obstacle then blocks the columns whose rays pass within ``inflate_m`` of it
    laterally (the robot's half-width), |u − u'| ≤ inflate·fx/z. A column where less
    than 20 % of the ground region has a disparity is not known to be free and gets
    at most 0.5. ``horizon_row=None`` (no ground line) means the view is unknown:
    f = 0 everywhere. ``bins`` optionally passes the map's :func:`disparity_bins`.
    """
    disp = check_disparity(disparity)
    if labels.shape != disp.shape:
        raise ValueError(f"labels shape {labels.shape} differs from disparity shape {disp.shape}")
    camera.check_image(disp, "disparity")
    rows, cols = disp.shape
    alpha = camera.column_angles()
    if horizon_row is None:
        zeros = np.zeros(cols)
        return ColumnObstacles(alpha, zeros, np.full(cols, np.inf), zeros.copy())

    # u-disparity of the obstacle pixels: counts per (column, disparity bin).
    k = disparity_bins(disp, int(np.ceil(np.nanmax(disp, initial=1.0))) + 2) if bins is None else bins
    nbins = int(k.max()) + 1
    k = np.where(labels == OBSTACLE, k, 0)
    offsets = (np.arange(cols, dtype=np.int32) * nbins)[None, :]
    udisp = np.bincount((k + offsets).ravel(), minlength=cols * nbins).reshape(cols, nbins)
    udisp[:, 0] = 0
    # From the largest disparity down: the first bin where k obstacle pixels are reached.
    reached = np.cumsum(udisp[:, ::-1], axis=1) >= params.min_obstacle_pixels
    has = reached.any(axis=1)
    nearest_bin = np.where(has, nbins - 1 - np.argmax(reached, axis=1), 0)
    with np.errstate(divide="ignore"):
        nearest_m = np.where(has, camera.fx * camera.baseline_m / np.maximum(nearest_bin, 1), np.inf)
    span = params.free_distance_m - params.stop_distance_m
    f0 = np.clip((nearest_m - params.stop_distance_m) / span, 0.0, 1.0)

    # Inflate by the robot's half-width: an obstacle at disparity d blocks ±inflate·d/B
    # columns (= inflate·fx/z). One 1-D min filter per distinct disparity bin.
    f = f0.copy()
    if params.inflate_m > 0:
        for b in np.unique(nearest_bin[f0 < 1.0]):
            half = int(round(params.inflate_m * b / camera.baseline_m))
            if half < 1:
                continue
            row = np.where(nearest_bin == b, f0, 1.0).astype(np.float32)[None, :]
            kernel = np.ones((1, 2 * half + 1), np.uint8)
            eroded = cv2.erode(row, kernel, borderType=cv2.BORDER_CONSTANT, borderValue=1.0)
            f = np.minimum(f, eroded[0])

    top = int(np.clip(np.ceil(horizon_row), 0, rows - 1))
    valid_fraction = np.isfinite(disp[top:]).mean(axis=0)
    f = np.where(valid_fraction < 0.2, np.minimum(f, 0.5), f)
    return ColumnObstacles(alpha, f, nearest_m, valid_fraction)


@dataclass
class TraversabilityResult:
    """Everything one frame of the traversability pipeline produced.

    ``labels`` (rows, cols) uint8; ``vdisparity`` (rows, bins) int32; ``band`` the
    (d_ground, below, above) per-row arrays (on the optical centre's column) or
    ``None`` without a ground line; ``surface`` the tilted, bent ground;
    ``status`` is ``"ok"`` or the reason no ground line was found; ``timings_ms``
    per stage.
    """

    disparity: np.ndarray
    vdisparity: np.ndarray
    line: GroundLine | None
    status: str
    labels: np.ndarray
    band: tuple[np.ndarray, np.ndarray, np.ndarray] | None
    surface: GroundSurface | None
    obstacles: ColumnObstacles
    segments: np.ndarray
    timings_ms: dict[str, float] = field(default_factory=dict)

    @property
    def ground_line_found(self) -> bool:
        return self.line is not None

    def masks(self) -> dict[str, np.ndarray]:
        """Boolean (rows, cols) masks ``obstacle``, ``traversable``, ``unknown``."""
        return {
            "obstacle": self.labels == OBSTACLE,
            "traversable": self.labels == TRAVERSABLE,
            "unknown": self.labels == UNKNOWN,
        }

    def obstacle_image(self) -> np.ndarray:
        """(rows, cols) uint8 obstacle image as messages carry it: 0 traversable, 255 obstacle, 128 unknown."""
        return _OBSTACLE_IMAGE_VALUES[self.labels]

    def to_msg(self, stamp_ns: int, obstacle_image: bool = False) -> Traversability:
        """The frame as a :class:`sarbot.msgs.Traversability` message (f(α) per column, base_link);
        with ``obstacle_image`` it carries :meth:`obstacle_image` too."""
        ob = self.obstacles
        return Traversability(
            stamp_ns=stamp_ns,
            alpha_rad=ob.alpha,
            f=ob.f,
            nearest_m=ob.nearest_m,
            ground_line_found=self.ground_line_found,
            status=self.status,
            obstacle_image=self.obstacle_image() if obstacle_image else None,
        )

    def summary(self, camera: StereoCamera) -> dict:
        """The frame's figures, JSON-ready (rounded): ground line and the mounting it implies,
        shares of valid disparity, obstacle and traversable pixels, stage times (ms)."""
        line = self.line
        masks = self.masks()
        return {
            "ground_line_found": self.ground_line_found,
            "status": self.status,
            "slope_px_per_row": round(line.slope, 5) if line else None,
            "horizon_row": round(line.horizon_row, 2) if line else None,
            "camera_height_m": round(line.camera_height_m(camera), 4) if line else None,
            "pitch_rad": round(line.pitch_rad(camera), 5) if line else None,
            "valid_disparity_fraction": round(float(np.isfinite(self.disparity).mean()), 4),
            "obstacle_fraction": round(float(masks["obstacle"].mean()), 4),
            "traversable_fraction": round(float(masks["traversable"].mean()), 4),
            "timings_ms": {k: round(v, 2) for k, v in self.timings_ms.items()},
        }


class TraversabilityEstimator:
    """The stereo → obstacle-image pipeline for one camera, with its per-frame state.

    State is the SGBM matcher (reused buffers) and the optional ground-line smoother.
    :meth:`process` takes a rectified pair; :meth:`process_disparity` a disparity
    map (e.g. ground truth, or another matcher's) at full size. With
    ``stereo.row_step`` n > 1, :meth:`process` runs everything on the matched rows
    through an inner estimator for the (width × rows/n) geometry (``row_scale`` n)
    and expands its result to full size.
    """

    def __init__(
        self,
        camera: StereoCamera,
        params: TraversabilityConfig | None = None,
        stereo: StereoConfig | None = None,
        *,
        row_scale: int = 1,
    ) -> None:
        self.camera = camera
        self.params = params or TraversabilityConfig()
        self.row_scale = row_scale  # image rows per row of the maps this estimator sees
        self.matcher = DisparityMatcher(stereo, camera.fx * camera.baseline_m)
        self.smoother = GroundLineSmoother(camera.height, self.params.ground.smoothing, self.params.ground.max_jump_px)
        # With row_step n the matcher sees every n-th row, and so does everything
        # after it (n times less work); the result is expanded back to full size.
        self.step = self.matcher.params.row_step
        if self.step > 1:
            n = self.step
            matched = camera.scaled(camera.width, -(-camera.height // n))
            g = self.params.ground
            ground = g.model_copy(
                update={
                    name: max(1, -(-getattr(g, name) // n))
                    for name in ("min_rows", "min_length_px", "max_gap_px", "hough_threshold")
                }
            )
            inner = self.params.model_copy(update={"min_obstacle_pixels": -(-self.params.min_obstacle_pixels // n), "ground": ground})
            inner_stereo = self.matcher.params.model_copy(update={"row_step": 1})
            self._matched = TraversabilityEstimator(matched, inner, inner_stereo, row_scale=n)

    def process(self, left: np.ndarray, right: np.ndarray) -> TraversabilityResult:
        """Run the whole pipeline on a rectified pair (uint8 grey or BGR, camera size)."""
        self.camera.check_image(left, "left image")
        self.camera.check_image(right, "right image")
        t = time.perf_counter()
        if self.step == 1:
            disp = self.matcher.compute(left, right)
            _, disparity_ms = _lap(t)
            result = self.process_disparity(disp)
        else:
            disp = self.matcher.compute_matched(left, right)
            _, disparity_ms = _lap(t)
            result = _expand(self._matched.process_disparity(disp), self.step, self.camera.height)
        result.timings_ms = {"disparity": disparity_ms, **result.timings_ms}
        return result

    def process_disparity(self, disparity: np.ndarray) -> TraversabilityResult:
        """Run everything after the matcher on a disparity map (float px, NaN invalid)."""
        disp = check_disparity(disparity)
        self.camera.check_image(disp, "disparity")
        timings: dict[str, float] = {}
        t = time.perf_counter()
        nbins = max(self.matcher.max_disparity, int(np.ceil(np.nanmax(disp, initial=0.0)))) + 2
        bins = disparity_bins(disp, nbins)
        vdisp = v_disparity(disp, nbins, bins)
        t, timings["v_disparity"] = _lap(t)
        fit = fit_ground_line(vdisp, self.camera, self.params.ground)
        line = self.smoother.update(fit.line)
        status = "ok" if line is not None else fit.reason
        t, timings["hough"] = _lap(t)
        if line is None:
            # No ground seen: the view is blocked/unknown for driving (f = 0). With a
            # known mounting, pixels are still labelled against the nominal ground
            # plane, so a wall filling the view shows as an obstacle, not as nothing.
            nominal = nominal_ground_line(self.camera) if self.params.nominal_fallback else None
            band = surface = None
            labels = np.zeros(disp.shape, np.uint8)
            if nominal is not None:
                band = ground_band(nominal, self.camera, self.params)
                labels = classify(disp, *band)
                status += "; labels from the nominal mounting"
            obstacles = obstacle_function(disp, labels, self.camera, self.params, None)
        else:
            surface = fit_ground_surface(disp, line, self.camera, self.params.ground, self.row_scale)
            band = ground_band(line, self.camera, self.params, surface.row_disparity)
            d_ground = surface.disparity_map(disp.shape[1]) if surface.tilt_px_per_col or surface.offset is not None else band[0]
            labels = classify(disp, d_ground, band[1], band[2])
            if self.params.slope_release_m > 0:
                release_slopes(labels, disp, d_ground, line, self.camera, self.params, self.row_scale)
            obstacles = obstacle_function(disp, labels, self.camera, self.params, line.horizon_row, bins)
        t, timings["masks"] = _lap(t)
        return TraversabilityResult(disp, vdisp, line, status, labels, band, surface, obstacles, fit.segments, timings)


def _expand(result: TraversabilityResult, step: int, rows: int) -> TraversabilityResult:
    """A result computed on every ``step``-th row, in full-size image coordinates."""

    def grow(a: np.ndarray) -> np.ndarray:
        return np.repeat(a, step, axis=0)[:rows]

    line = result.line
    if line is not None:
        # Matched row i covers image rows i·step … i·step + step − 1: centre i·step + (step − 1)/2.
        line = GroundLine(
            line.slope / step,
            line.horizon_row * step + (step - 1) / 2.0,
            line.v_top * step,
            min(line.v_bottom * step + step - 1, rows - 1),
            line.support * step,
        )
    surface = result.surface
    if surface is not None:
        surface = GroundSurface(
            grow(surface.row_disparity), surface.tilt_px_per_col, surface.cx, surface.inliers, None if surface.offset is None else grow(surface.offset)
        )
    segments = result.segments.copy()
    segments[:, 1::2] *= step
    return TraversabilityResult(
        disparity=grow(result.disparity),
        vdisparity=grow(result.vdisparity),
        line=line,
        status=result.status,
        labels=grow(result.labels),
        band=None if result.band is None else tuple(grow(b) for b in result.band),
        surface=surface,
        obstacles=result.obstacles,
        segments=segments,
        timings_ms=result.timings_ms,
    )


def _lap(t: float) -> tuple[float, float]:
    now = time.perf_counter()
    return now, (now - t) * 1e3
