"""The ground surface in disparity space: the v-disparity line, tilted and bent (beyond the chapter).

A plane seen by a rectified camera is a plane in (u, v, d) space:
d = (B·fx/H)·(n_x·(u − cx)/fx + n_y·(v − cy)/fy + n_z), n the plane's unit normal
in the optical frame. The v-disparity line is its cut at zero roll (n_x = 0). A
robot on uneven ground rolls, and then one image row sees the ground at
different disparities from left to right: the line alone would call one side of
the image an obstacle. So the line is refined into d = a_u·(u − cx) + b·v + c by a
trimmed least-squares fit on the pixels near it, and then bent per row (the
median residual of the ground pixels of that row) to follow terrain that is not
one plane. Image origin top-left; disparities in px.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sarbot.config import GroundLineConfig
from sarbot.perception.camera import StereoCamera
from sarbot.perception.vdisparity import GroundLine

SAMPLE_STEP = 4  # fit on every 4th row and column: ~19k points at 640×480, plenty for 3 unknowns
TOLERANCES_PX = (6.0, 3.0, 1.5)  # trimming schedule of the plane fit


@dataclass(frozen=True)
class GroundSurface:
    """Ground disparity d_g(u, v) = ``row_disparity[v]`` + ``tilt_px_per_col``·(u − cx).

    ``row_disparity`` (rows,) px is the ground's disparity on the optical centre's
    column; ``tilt_px_per_col`` the change per column (0 without roll; positive
    when the ground is nearer on the right side of the image).
    """

    row_disparity: np.ndarray
    tilt_px_per_col: float
    cx: float
    inliers: int

    def disparity_map(self, cols: int) -> np.ndarray:
        """(rows, cols) float32 ground disparity for every pixel (≤ 0 above the horizon)."""
        u = np.arange(cols, dtype=np.float32) - np.float32(self.cx)
        return self.row_disparity.astype(np.float32)[:, None] + np.float32(self.tilt_px_per_col) * u[None, :]

    def roll_rad(self, camera: StereoCamera, line: GroundLine) -> float:
        """Camera roll (rad) implied by the tilt: n_x = tilt·H / B, positive = rolled so the right side is lower."""
        n_x = self.tilt_px_per_col * line.camera_height_m(camera) / camera.baseline_m
        return math.asin(max(-1.0, min(1.0, n_x)))


def _solve(v: np.ndarray, u: np.ndarray, d: np.ndarray) -> np.ndarray | None:
    """Least squares d = b·v + c + a·u; returns (b, c, a) or None when degenerate."""
    design = np.stack([v, np.ones_like(v), u], axis=1)
    coef, _, rank, _ = np.linalg.lstsq(design, d, rcond=None)
    return coef if rank == 3 else None


def fit_ground_surface(
    disparity: np.ndarray, line: GroundLine, camera: StereoCamera, params: GroundLineConfig | None = None
) -> GroundSurface:
    """Tilt the ground line into a plane and bend it per row; see the module docstring.

    ``disparity`` (rows, cols) px with NaN invalid; ``line`` the v-disparity ground
    line. With ``params.tilt`` off the plane keeps zero tilt; with
    ``profile_max_offset_px = 0`` it is not bent. If too few pixels support a
    tilted plane, the line is kept as it is.
    """
    params = params or GroundLineConfig()
    rows, cols = disparity.shape
    v_all = np.arange(rows, dtype=np.float64)
    line_d = line.disparity_at(v_all)
    fallback = GroundSurface(line_d, 0.0, camera.cx, 0)

    sample = disparity[::SAMPLE_STEP, ::SAMPLE_STEP]
    vs, us = np.nonzero(np.isfinite(sample))
    d = sample[vs, us].astype(np.float64)
    v = vs * float(SAMPLE_STEP)
    u = us * float(SAMPLE_STEP) - camera.cx
    # Start from the line: b = slope, c = −slope·v0, a = 0.
    coef = np.array([line.slope, -line.slope * line.horizon_row, 0.0])
    keep = np.zeros(len(d), bool)
    for tol in TOLERANCES_PX:
        pred = coef[0] * v + coef[1] + coef[2] * u
        keep = (pred > 0.5) & (np.abs(d - pred) <= tol)
        if np.count_nonzero(keep) < params.min_rows * 10:
            return fallback
        if params.tilt:
            new = _solve(v[keep], u[keep], d[keep])
        else:
            a, b = np.polyfit(v[keep], d[keep], 1)
            new = np.array([a, b, 0.0])
        if new is None or new[0] <= 0:
            return fallback
        coef = new
    b, c, a = coef
    row_d = b * v_all + c

    if params.profile_max_offset_px > 0:
        resid = d[keep] - (b * v[keep] + c + a * u[keep])
        srows = vs[keep]
        n_rows = sample.shape[0]
        counts = np.bincount(srows, minlength=n_rows)
        ok = counts >= max(1, params.profile_min_support // SAMPLE_STEP)
        if np.count_nonzero(ok) >= 3:
            # Per sample row: median residual of its ground pixels.
            order = np.argsort(srows, kind="stable")
            split = np.split(resid[order], np.cumsum(counts)[:-1])
            med = np.array([np.median(x) if len(x) else 0.0 for x in split])
            r_ok = np.nonzero(ok)[0]
            offs = med[r_ok]
            half = max(1, params.profile_window_rows // (2 * SAMPLE_STEP))
            padded = np.pad(offs, half, mode="edge")
            smooth = np.median(np.lib.stride_tricks.sliding_window_view(padded, 2 * half + 1), axis=1)
            smooth = np.clip(smooth, -params.profile_max_offset_px, params.profile_max_offset_px)
            below = row_d > 0
            row_d = row_d.copy()
            row_d[below] += np.interp(v_all[below], r_ok * float(SAMPLE_STEP), smooth)
    return GroundSurface(row_d, float(a), camera.cx, int(np.count_nonzero(keep)))
