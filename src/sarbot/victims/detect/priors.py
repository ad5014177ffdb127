"""Where the cascades search: stereo-guided ground priors and the network's search gate (image px,
origin top-left; disparity in px of the left image, NaN/≤ 0 = none).

:class:`GroundPrior` (beyond the chapter): each window size is searched only on the rows whose
disparities fit a body that wide (width = metres · d / B), and a detection is kept only if its
own disparity makes it a body's width. :class:`SearchGate`: where the network's victim heat
reaches the gate. :func:`search_priors` makes a frame's priors from stereo, :func:`dataset_priors`
for each image of an export with a right image and calibration.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import NamedTuple

import cv2
import numpy as np

from sarbot.victims.track import box_disparity


@dataclass(frozen=True)
class GroundPrior:
    """Stereo-guided search: which rows each window size is searched on, and which windows fit a body.

    A body ``body_m[0]``..``body_m[1]`` metres across (×0.8..×1.25 slack) at depth
    Z = fx·B/d is w = metres·d/B px wide. With ``disparity`` (float px, the left
    image's, NaN/≤0 = none) a window size w is searched only on strips of rows
    where at least a quarter of w pixels on a row have a disparity such a body
    can have (:meth:`strips_for_window`, from the per-row disparity histogram, so
    hills and slopes are followed), and a merged detection is kept only if its own
    central disparity gives it a body's width (:meth:`disparity_agrees`). Without
    it the ground ``line`` stands in: a lying body (``rise_m`` = 0) has its bottom
    edge on ground at depth fx·B/d_g(v); an upper body (``rise_m`` > 0) has its
    window's bottom that many metres above the ground.
    """

    line: object
    camera: object
    body_m: tuple[float, float] = (0.6, 2.2)
    max_depth_m: float = 30.0
    rise_m: float = 0.0
    disparity: np.ndarray | None = None

    def _ground(self) -> tuple[np.ndarray, np.ndarray]:
        """(rows, depth in m) of the image rows whose ground lies nearer than ``max_depth_m``."""
        cam = self.camera
        v = np.arange(cam.height, dtype=np.float64)
        d = self.line.disparity_at(v)
        ok = d > cam.fx * cam.baseline_m / self.max_depth_m
        return v[ok], cam.fx * cam.baseline_m / d[ok]

    def top_row(self, aspect: float) -> int:
        """The highest row a window (height/width = ``aspect``) of a body on the ground can reach."""
        cam = self.camera
        v, z = self._ground()
        if v.size == 0:
            return cam.height
        top = v - self.body_m[1] * cam.fx / z * aspect * 1.25 - self.rise_m * cam.fy / z
        return int(max(0, np.floor(top.min())))

    def rows_for_width(self, width_px: float, height_px: float) -> tuple[int, int] | None:
        """Rows (y0, y1), y1 exclusive, that a window ``width_px`` × ``height_px`` of a lying body can
        cover: its bottom edge on ground where that width fits ``body_m`` (with slack); None if nowhere."""
        cam = self.camera
        v, z = self._ground()
        if v.size == 0:
            return None
        w_lo, w_hi = self.body_m[0] * cam.fx / z * 0.8, self.body_m[1] * cam.fx / z * 1.25
        ok = (width_px >= w_lo) & (width_px <= w_hi)
        if not ok.any():
            return None
        rows = v[ok]
        y0 = int(max(0, np.floor(rows.min() - height_px - 2)))
        return y0, int(min(cam.height, np.ceil(rows.max()) + 2))

    def _d_range(self, w: float) -> tuple[float, float]:
        """Disparities (px) at which a body of this prior is ``w`` px wide, nearer than ``max_depth_m``."""
        B = self.camera.baseline_m
        lo = max(w * B / (1.25 * self.body_m[1]), self.camera.fx * B / self.max_depth_m)
        return lo, w * B / (0.8 * self.body_m[0])

    @cached_property
    def _strips(self) -> dict:
        return {}

    @cached_property
    def _row_cdf(self) -> np.ndarray:
        """(rows, bins + 1) cumulative count of each row's valid disparities in 0.5 px bins."""
        d = self.disparity
        H, W = d.shape
        ok = np.isfinite(d) & (d > 0)
        bins = np.minimum((d[ok] * 2).astype(np.int64), 4095)
        nb = int(bins.max()) + 2 if bins.size else 2
        rows = np.nonzero(ok)[0]
        hist = np.bincount(rows * nb + bins, minlength=H * nb).reshape(H, nb)
        return np.concatenate([np.zeros((H, 1), np.int64), np.cumsum(hist, axis=1)], axis=1)

    def strips_for_window(self, w: int, h: int) -> list[tuple[int, int]]:
        """Strips of rows (y0, y1), y1 exclusive, to search a ``w`` × ``h`` px window on."""
        if self.disparity is None:
            r = self.rows_for_width(w, h)
            return [] if r is None else [r]
        cam = self.camera
        if self.disparity.shape != (cam.height, cam.width):
            raise ValueError(f"disparity is {self.disparity.shape[1]}x{self.disparity.shape[0]}, the camera {cam.width}x{cam.height}")
        cdf = self._row_cdf
        lo, hi = self._d_range(w)
        nb = cdf.shape[1] - 1
        a, b = min(nb, int(np.ceil(lo * 2))), min(nb, int(np.floor(hi * 2)) + 1)
        key = (w, h)
        if key not in self._strips:
            hot = (cdf[:, b] - cdf[:, a] >= max(3, w // 4)).astype(np.int32)
            # rows of every window holding a hot row: each hot row v covers v-h+1 .. v+h-1
            covered = np.convolve(hot, np.ones(2 * h - 1, np.int32), mode="same") > 0 if 2 * h - 1 <= len(hot) else \
                np.full(len(hot), hot.any())
            edges = np.flatnonzero(np.diff(np.r_[0, covered.astype(np.int8), 0]))
            self._strips[key] = [(int(y0), int(y1)) for y0, y1 in zip(edges[::2], edges[1::2]) if y1 - y0 >= h]
        return self._strips[key]

    def keep(self, rects: np.ndarray) -> np.ndarray:
        """Boolean per raw window (x, y, w, h): consistent with the ground and the body size."""
        rects = np.asarray(rects, np.float64).reshape(-1, 4)
        if len(rects) == 0:
            return np.zeros(0, bool)
        if self.disparity is not None and self.rise_m == 0:  # strips chose the rows; detections are checked merged
            return np.ones(len(rects), bool)
        cam = self.camera
        bottom = rects[:, 1] + rects[:, 3]
        if self.rise_m > 0:  # an upper body: the feet are about rise_m·fy/Z below the window; search by depth
            z = np.linspace(1.0, self.max_depth_m, 60)
            feet = bottom[:, None] + self.rise_m * cam.fy / z[None, :]
            dg = self.line.disparity_at(feet)
            zg = np.where(dg > 0, cam.fx * cam.baseline_m / np.maximum(dg, 1e-9), np.inf)
            ok_depth = np.abs(zg - z[None, :]) < 0.15 * z[None, :]
            w_lo = self.body_m[0] * cam.fx / z[None, :]
            w_hi = self.body_m[1] * cam.fx / z[None, :]
            return np.any(ok_depth & (rects[:, 2:3] >= w_lo) & (rects[:, 2:3] <= w_hi), axis=1)
        dg = self.line.disparity_at(bottom)
        z = np.where(dg > 0, cam.fx * cam.baseline_m / np.maximum(dg, 1e-9), np.inf)
        ok = (dg > 0) & (z <= self.max_depth_m)
        w = rects[:, 2]
        return ok & (w >= self.body_m[0] * cam.fx / z * 0.8) & (w <= self.body_m[1] * cam.fx / z * 1.25)

    def disparity_agrees(self, rects: np.ndarray) -> np.ndarray:
        """Per (merged) window (x, y, w, h): the median disparity d of its central half makes it
        w·B/d metres wide, within the prior's body widths; kept without a disparity map or where
        it has fewer than 5 valid values. Applied after merging, so that raw windows on bad
        stereo do not thin a body's neighbours."""
        rects = np.asarray(rects, np.int64).reshape(-1, 4)
        out = np.ones(len(rects), bool)
        if self.disparity is None:
            return out
        for i, box in enumerate(rects):
            d = box_disparity(self.disparity, tuple(box))
            if d is not None:
                lo, hi = self._d_range(box[2])
                out[i] = lo <= d <= hi
        return out


@dataclass(frozen=True)
class SearchGate:
    """Where the network sees a victim: the lying-body cascade searches only there (beyond the chapter).

    ``cells`` (gh, gw) bool: output cells of the network whose victim heat reached the gate
    (already grown by the margin); each cell is ``cell_px`` (width, height) image px, image
    origin top-left. A window is searched when its centre falls in such a cell;
    :meth:`regions` gives, per window size, the image crops that hold those windows, one per
    connected patch of cells, so a search costs about the gated area, not the frame.
    """

    cells: np.ndarray
    cell_px: tuple[float, float]

    @classmethod
    def from_heat(cls, heat: np.ndarray, image_size: tuple[int, int], threshold: float, margin_cells: int = 2) -> "SearchGate":
        """The gate of a heat map (gh, gw) in [0, 1] over an image ``image_size`` (width, height) px."""
        if heat.ndim != 2 or not 0 < threshold < 1:
            raise ValueError(f"need a 2-D heat map and a threshold in (0, 1), got shape {heat.shape}, {threshold}")
        hot = (heat >= threshold).astype(np.uint8)
        if margin_cells > 0:
            hot = cv2.dilate(hot, np.ones((2 * margin_cells + 1, 2 * margin_cells + 1), np.uint8))
        return cls(hot.astype(bool), (image_size[0] / heat.shape[1], image_size[1] / heat.shape[0]))

    def mirrored(self) -> "SearchGate":
        """The gate of the left-right mirrored image."""
        return SearchGate(np.ascontiguousarray(self.cells[:, ::-1]), self.cell_px)

    @cached_property
    def _patches(self) -> list[tuple[int, int, int, int]]:
        """Bounding boxes (c0, r0, c1, r1), exclusive ends, of the connected patches of gated cells."""
        n, _, stats, _ = cv2.connectedComponentsWithStats(self.cells.astype(np.uint8), connectivity=8)
        return [(int(x), int(y), int(x + w), int(y + h)) for x, y, w, h, _ in stats[1:n]]

    @property
    def share(self) -> float:
        """The share of the image that is gated (0–1)."""
        return float(self.cells.mean())

    def regions(self, w: int, h: int, rows: tuple[int, int], width: int) -> list[tuple[int, int, int, int]]:
        """Crops (x0, y0, x1, y1), image px, exclusive ends, inside ``rows`` (y0, y1) and an image
        ``width`` px wide, holding every ``w`` × ``h`` window whose centre is in a gated cell."""
        cw, ch = self.cell_px
        out = []
        for c0, r0, c1, r1 in self._patches:
            x0, x1 = max(0, int(math.floor(c0 * cw - w / 2))), min(width, int(math.ceil(c1 * cw + w / 2)))
            y0, y1 = max(rows[0], int(math.floor(r0 * ch - h / 2))), min(rows[1], int(math.ceil(r1 * ch + h / 2)))
            if x1 - x0 >= w and y1 - y0 >= h:
                out.append((x0, y0, x1, y1))
        return out


class Priors(NamedTuple):
    """A frame's search priors: the lying body's (also checks the network's boxes) and the upper body's; None = none."""

    lying: GroundPrior | None = None
    upper: GroundPrior | None = None


def search_priors(line, camera, stereo, disparity: np.ndarray | None = None, lying: bool = True, upper: bool = True) -> Priors:
    """Stereo-guided priors of one frame (``stereo``: a ``VictimsStereoConfig``): the lying body's from
    ``disparity`` (with ``stereo.disparity_check``; no ground line needed), else from the ground
    ``line``; the upper body's (0.3–0.9 m wide, 0.9 m above the ground) from the line. ``lying`` /
    ``upper``: whether the detector has a stage that uses that prior."""
    disp = disparity if stereo.disparity_check else None
    lp = GroundPrior(line, camera, (stereo.body_min_m, stereo.body_max_m), stereo.max_depth_m, disparity=disp) \
        if lying and (disp is not None or line is not None) else None
    up = GroundPrior(line, camera, (0.3, 0.9), stereo.max_depth_m, rise_m=0.9) if upper and line is not None else None
    return Priors(lp, up)


def dataset_priors(root: str | Path, full_cfg, detector, images=None):
    """``fn(image_record, img) -> Priors`` for the images of an export (``right/`` and ``calib.yaml``
    beside ``images/``, as ``sarbot sim export-victims`` writes): each image's ground line and
    disparity from its stereo pair (the traversability pipeline), at ``img``'s size. With ``images``
    (image records) each one's right image is checked to be there first."""
    from sarbot.perception.traversability import TraversabilityEstimator
    from sarbot.victims.checks import input_file, read_camera, read_image

    root = Path(root)
    calib = root / "calib.yaml"
    if not calib.exists() or not (root / "right").is_dir():
        raise ValueError(f"stereo-guided search needs {root}/calib.yaml and {root}/right/ (as 'sarbot sim export-victims' writes)")
    cam = read_camera(calib)
    est = {}
    for im in images or ():  # each stereo partner there before the run, not missed at the last image
        input_file(root / "right" / im.path.name, "right image (stereo partner)")

    def fn(im, img):
        right = read_image(root / "right" / im.path.name, "right image (stereo partner)")
        left = read_image(im.path, "image")
        c = cam.scaled(img.shape[1], img.shape[0])
        if (left.shape[1], left.shape[0]) != c.size:
            left = cv2.resize(left, c.size, interpolation=cv2.INTER_AREA)
            right = cv2.resize(right, c.size, interpolation=cv2.INTER_AREA)
        e = est.setdefault(c.size, TraversabilityEstimator(c, full_cfg.traversability, full_cfg.stereo))
        res = e.process(left, right)
        return detector.priors(res.line, c, res.disparity)

    return fn
