"""Dense disparity from a rectified stereo pair with OpenCV's semi-global matcher.

Disparity maps are float32 arrays of shape (rows, cols) in pixels for the left
image (origin top-left); pixels the matcher could not resolve (occlusions, no
texture, left border) are NaN — marked, never guessed.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from sarbot.config import StereoConfig

_MODES = {
    "sgbm": cv2.STEREO_SGBM_MODE_SGBM,
    "3way": cv2.STEREO_SGBM_MODE_SGBM_3WAY,
    "hh": cv2.STEREO_SGBM_MODE_HH,
    "hh4": cv2.STEREO_SGBM_MODE_HH4,
}


def to_gray(image: np.ndarray, name: str = "image") -> np.ndarray:
    """A uint8 single-channel view of an 8-bit grey or BGR image; raises ``ValueError`` otherwise."""
    if not isinstance(image, np.ndarray):
        raise ValueError(f"{name} must be a NumPy array, got {type(image).__name__}")
    if image.size == 0:
        raise ValueError(f"{name} is empty (shape {image.shape})")
    if image.dtype != np.uint8:
        raise ValueError(f"{name} must be uint8 (8-bit), got {image.dtype}")
    if image.ndim == 2:
        return image
    if image.ndim == 3 and image.shape[2] == 3:
        return cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)
    if image.ndim == 3 and image.shape[2] == 1:
        return image[:, :, 0]
    raise ValueError(f"{name} must be (rows, cols) or (rows, cols, 3), got shape {image.shape}")


def check_pair(left: np.ndarray, right: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Validate a rectified pair and return both as uint8 grey images of the same size."""
    gl, gr = to_gray(left, "left image"), to_gray(right, "right image")
    if gl.shape != gr.shape:
        raise ValueError(
            f"stereo pair not rectified to the same size: left is {gl.shape[1]}x{gl.shape[0]}, "
            f"right is {gr.shape[1]}x{gr.shape[0]}"
        )
    return gl, gr


def num_disparities(params: StereoConfig, fx_baseline: float | None = None) -> int:
    """The matcher's disparity range (px, multiple of 16) for ``params`` and a rig's fx·B (px·m)."""
    if params.num_disparities != "auto":
        return int(params.num_disparities)
    if fx_baseline is None:
        raise ValueError("num_disparities 'auto' needs the camera (fx·baseline)")
    wanted = math.ceil(fx_baseline / params.min_depth_m / 16.0) * 16
    return int(min(max(wanted, 16), params.max_auto_disparities // 16 * 16))


class DisparityMatcher:
    """A configured ``cv2.StereoSGBM`` (building one is cheap, but reuse keeps its buffers).

    ``fx_baseline`` (px·m, the camera's fx·B) sizes the disparity range when the
    config says ``num_disparities: auto``.
    """

    def __init__(self, params: StereoConfig | None = None, fx_baseline: float | None = None) -> None:
        self.params = params or StereoConfig()
        p = self.params
        self.num_disparities = num_disparities(p, fx_baseline)
        self._sgbm = cv2.StereoSGBM_create(
            minDisparity=p.min_disparity,
            numDisparities=self.num_disparities,
            blockSize=p.block_size,
            P1=p.p1_factor * p.block_size**2,
            P2=p.p2_factor * p.block_size**2,
            disp12MaxDiff=p.disp12_max_diff,
            preFilterCap=p.pre_filter_cap,
            uniquenessRatio=p.uniqueness_ratio,
            speckleWindowSize=p.speckle_window_size,
            speckleRange=p.speckle_range,
            mode=_MODES[p.mode],
        )

    @property
    def max_disparity(self) -> int:
        """Largest disparity (px, exclusive) the matcher can report."""
        return self.params.min_disparity + self.num_disparities

    def compute(self, left: np.ndarray, right: np.ndarray) -> np.ndarray:
        """Disparity of the left image, float32 px, NaN where invalid. Shapes must match."""
        disp = self.compute_matched(left, right)  # validates the pair
        step = self.params.row_step
        return np.repeat(disp, step, axis=0)[: left.shape[0]] if step > 1 else disp

    def compute_matched(self, left: np.ndarray, right: np.ndarray) -> np.ndarray:
        """Disparity on the matched rows only: (ceil(rows / row_step), cols) float32 px, NaN invalid.

        Row i holds image rows i·row_step … i·row_step + row_step − 1 (they were
        averaged before matching); :meth:`compute` repeats it back to full size.
        """
        gl, gr = check_pair(left, right)
        if gl.shape[1] <= self.num_disparities + self.params.block_size:
            raise ValueError(
                f"image is {gl.shape[1]} px wide; the matcher needs more than "
                f"num_disparities + block_size = {self.num_disparities + self.params.block_size}"
            )
        step = self.params.row_step
        if step > 1:
            small = (gl.shape[1], -(-gl.shape[0] // step))
            gl = cv2.resize(gl, small, interpolation=cv2.INTER_AREA)
            gr = cv2.resize(gr, small, interpolation=cv2.INTER_AREA)
        pad = self.num_disparities + self.params.min_disparity if self.params.pad_left else 0
        if pad:
            # OpenCV leaves the leftmost numDisparities columns unmatched; with black
            # columns in front, a point there is matched whenever its partner lies
            # inside the right image (u − d ≥ 0).
            gl = cv2.copyMakeBorder(gl, 0, 0, pad, 0, cv2.BORDER_CONSTANT, value=0)
            gr = cv2.copyMakeBorder(gr, 0, 0, pad, 0, cv2.BORDER_CONSTANT, value=0)
        raw = self._sgbm.compute(gl, gr)  # int16, 4 fractional bits
        if pad:
            raw, gl = raw[:, pad:], gl[:, pad:]
        disp = raw.astype(np.float32) * np.float32(1.0 / 16.0)
        # Below min_disparity: no match. Disparity 0 means "at infinity": no depth either.
        invalid = raw <= max(self.params.min_disparity * 16 - 1, 0)
        if pad:
            # A match inside the black padding (u − d < 0) has no partner: not a disparity.
            # (with the block half-width as margin: its window must lie in the image).
            invalid |= disp > np.arange(disp.shape[1], dtype=np.float32)[None, :] - self.params.block_size // 2
        if self.params.texture_threshold > 0:
            invalid |= low_texture(gl, self.params.block_size, self.params.texture_threshold)
        disp[invalid] = np.nan
        return disp


def low_texture(gray: np.ndarray, block_size: int, threshold: float) -> np.ndarray:
    """Boolean mask of pixels whose ``block_size``² neighbourhood has intensity std < ``threshold``."""
    g = gray.astype(np.float32)
    k = (block_size, block_size)
    mean = cv2.boxFilter(g, -1, k)
    var = cv2.boxFilter(g * g, -1, k) - mean * mean
    return var < threshold * threshold


def compute_disparity(
    left: np.ndarray, right: np.ndarray, params: StereoConfig | None = None, fx_baseline: float | None = None
) -> np.ndarray:
    """Disparity (float32 px, NaN invalid) of a rectified pair with SGBM; see :class:`DisparityMatcher`."""
    return DisparityMatcher(params, fx_baseline).compute(left, right)


def check_disparity(disparity: np.ndarray, name: str = "disparity") -> np.ndarray:
    """Validate a disparity map: 2-D, floating point, non-empty. Returns it as float32."""
    if not isinstance(disparity, np.ndarray):
        raise ValueError(f"{name} must be a NumPy array, got {type(disparity).__name__}")
    if disparity.ndim != 2 or disparity.size == 0:
        raise ValueError(f"{name} must be a non-empty 2-D array (rows, cols), got shape {disparity.shape}")
    if not np.issubdtype(disparity.dtype, np.floating):
        raise ValueError(f"{name} must be floating point (px, NaN = invalid), got {disparity.dtype}")
    return disparity.astype(np.float32, copy=False)


def read_kitti_disparity(path) -> np.ndarray:
    """Read a KITTI uint16 disparity PNG (value / 256 px, 0 = no data) as float32 with NaN."""
    level = cv2.utils.logging.getLogLevel()
    cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_SILENT)  # a corrupt file is one line: ours
    try:
        raw = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    finally:
        cv2.utils.logging.setLogLevel(level)
    if raw is None:
        raise ValueError(f"cannot read disparity image {path} (missing, not an image, or corrupt)")
    if raw.dtype != np.uint16 or raw.ndim != 2:
        raise ValueError(f"{path}: KITTI disparity must be a single-channel uint16 PNG, got {raw.dtype} {raw.shape}")
    disp = raw.astype(np.float32) / 256.0
    disp[raw == 0] = np.nan
    return disp


def write_kitti_disparity(path, disparity: np.ndarray) -> None:
    """Write float disparity (NaN invalid) as a KITTI uint16 PNG (value = d·256, 0 = no data)."""
    disp = check_disparity(disparity)
    out = np.zeros(disp.shape, np.uint16)
    ok = np.isfinite(disp) & (disp > 0)
    out[ok] = np.clip(np.round(disp[ok] * 256.0), 1, 65535).astype(np.uint16)
    if not cv2.imwrite(str(path), out):
        raise ValueError(f"cannot write disparity image {path}")
