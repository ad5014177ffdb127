"""Uneven ground for the simulated site: a heightfield with mild slopes and ditches, and its texture.

The terrain is a regular grid of heights (m) over the square [-half, half]² of the map
frame (ENU: x east, y north, z up). Row ``r`` is at y = -half + r·spacing and column ``c``
at x = -half + c·spacing, which is how MuJoCo lays out a heightfield's data.
All randomness comes from the ``rng`` argument.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def smooth_noise(rng: np.random.Generator, n: int, scale_px: float) -> np.ndarray:
    """Gaussian-filtered white noise on an n×n grid, unit standard deviation, periodic.

    ``scale_px`` is the correlation length in grid cells (filtering in the Fourier domain).
    """
    if n <= 0 or scale_px <= 0:
        raise ValueError(f"smooth_noise needs n > 0 and scale_px > 0, got n={n}, scale_px={scale_px}")
    white = rng.standard_normal((n, n))
    k = np.fft.fftfreq(n)
    k2 = k[:, None] ** 2 + k[None, :] ** 2
    filt = np.exp(-2.0 * (np.pi * scale_px) ** 2 * k2)
    out = np.real(np.fft.ifft2(np.fft.fft2(white) * filt))
    std = out.std()
    return out / std if std > 0 else out


@dataclass
class Terrain:
    """Heights (m) on a square grid; see the module docstring for the layout."""

    heights: np.ndarray  # (n, n) float64, metres
    half_size_m: float

    @property
    def n(self) -> int:
        return int(self.heights.shape[0])

    @property
    def spacing_m(self) -> float:
        return 2.0 * self.half_size_m / (self.n - 1)

    def _index(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        c = (np.asarray(x, dtype=np.float64) + self.half_size_m) / self.spacing_m
        r = (np.asarray(y, dtype=np.float64) + self.half_size_m) / self.spacing_m
        return np.clip(c, 0, self.n - 1.000001), np.clip(r, 0, self.n - 1.000001)

    def height(self, x, y) -> np.ndarray | float:
        """Ground height (m) at map position(s) (x, y), bilinear between grid points."""
        c, r = self._index(x, y)
        c0, r0 = np.floor(c).astype(int), np.floor(r).astype(int)
        fc, fr = c - c0, r - r0
        h = self.heights
        z = (
            h[r0, c0] * (1 - fc) * (1 - fr)
            + h[r0, c0 + 1] * fc * (1 - fr)
            + h[r0 + 1, c0] * (1 - fc) * fr
            + h[r0 + 1, c0 + 1] * fc * fr
        )
        return float(z) if np.ndim(z) == 0 else z

    def slope_map(self) -> np.ndarray:
        """Slope angle (rad) of the ground at every grid point, shape (n, n)."""
        gy, gx = np.gradient(self.heights, self.spacing_m)
        return np.arctan(np.hypot(gx, gy))

    def slope(self, x, y) -> np.ndarray | float:
        """Slope angle (rad) at map position(s), bilinear between grid points."""
        c, r = self._index(x, y)
        c0, r0 = np.floor(c).astype(int), np.floor(r).astype(int)
        fc, fr = c - c0, r - r0
        m = self._slopes()
        s = (m[r0, c0] * (1 - fc) * (1 - fr) + m[r0, c0 + 1] * fc * (1 - fr)
             + m[r0 + 1, c0] * (1 - fc) * fr + m[r0 + 1, c0 + 1] * fc * fr)
        return float(s) if np.ndim(s) == 0 else s

    def _slopes(self) -> np.ndarray:
        if getattr(self, "_slope_cache", None) is None:
            self._slope_cache = self.slope_map()
        return self._slope_cache

    def flatten(self, x: float, y: float, radius_m: float, blend_m: float = 1.0) -> None:
        """Level the ground to its mean height within ``radius_m`` of (x, y), blending over ``blend_m``."""
        n, s = self.n, self.spacing_m
        coords = -self.half_size_m + np.arange(n) * s
        dist = np.hypot(coords[None, :] - x, coords[:, None] - y)
        inner = dist <= radius_m
        if not inner.any():
            return
        level = float(self.heights[inner].mean())
        w = np.clip(1.0 - (dist - radius_m) / max(blend_m, 1e-6), 0.0, 1.0)
        self.heights = self.heights * (1 - w) + level * w
        self._slope_cache = None


def apron_heights(terrain: Terrain, margin_m: float, spacing_m: float = 2.5, sink_m: float = 2.0) -> tuple[np.ndarray, float]:
    """Heights (m) of the ground around the site, and that grid's half size (m).

    The site ends at ±half; a camera looking past the edge would see the sky where a real site has
    more ground. The apron is a coarser heightfield over [-(half + margin), half + margin]², each
    point outside the site at the height of the nearest point on the site's edge (so the ground runs
    on without a step) and every point inside it ``sink_m`` below the site's lowest point, under the
    site's own heightfield. Its grid has a line exactly on each edge (spacing rounded to fit).
    """
    if margin_m <= 0 or spacing_m <= 0 or sink_m <= 0:
        raise ValueError(f"apron margin_m, spacing_m and sink_m must be positive, got {margin_m}, {spacing_m}, {sink_m}")
    half = terrain.half_size_m
    per_half = max(1, int(round(half / spacing_m)))
    s = half / per_half
    k = max(1, int(math.ceil(margin_m / s)))
    outer = half + k * s
    coords = -outer + np.arange(2 * (per_half + k) + 1) * s
    X, Y = np.meshgrid(coords, coords)
    h = np.asarray(terrain.height(np.clip(X, -half, half), np.clip(Y, -half, half)), dtype=np.float64)
    inside = (np.abs(X) < half - 1e-9) & (np.abs(Y) < half - 1e-9)
    h[inside] = float(terrain.heights.min()) - sink_m
    return h, outer


def make_terrain(
    rng: np.random.Generator,
    size_m: float,
    spacing_m: float,
    hill_amplitude_m: float = 0.6,
    bump_amplitude_m: float = 0.06,
    ditches: int = 2,
    ditch_depth_m: float = 0.45,
    ditch_width_m: float = 3.2,
) -> Terrain:
    """Mild rolling ground with a few ditches, as a :class:`Terrain`.

    ``hill_amplitude_m`` is the standard deviation of the long-wave relief (correlation
    ~12 m); ``bump_amplitude_m`` that of the short-wave bumps (~1 m). Each ditch is a
    straight trench with a cosine profile of the given depth and width, so its side
    slope is at most π·depth/width (depth 0.6–1.0 × ``ditch_depth_m``, width 1.0–1.3 ×
    ``ditch_width_m``: up to 0.44 rad for the defaults, so the steepest sides of the deepest
    ditches are not drivable in the ground truth).
    """
    if size_m <= 0 or spacing_m <= 0 or spacing_m >= size_m:
        raise ValueError(f"terrain size_m and spacing_m must be positive with spacing < size, got {size_m}, {spacing_m}")
    n = int(round(size_m / spacing_m)) + 1
    half = size_m / 2.0
    hills = smooth_noise(rng, n, 12.0 / spacing_m) * hill_amplitude_m
    bumps = smooth_noise(rng, n, 1.0 / spacing_m) * bump_amplitude_m
    heights = hills + bumps
    coords = -half + np.arange(n) * (size_m / (n - 1))
    X, Y = np.meshgrid(coords, coords)
    for _ in range(ditches):
        angle = rng.uniform(0, np.pi)
        offset = rng.uniform(-0.6, 0.6) * half
        depth = ditch_depth_m * rng.uniform(0.6, 1.0)
        width = ditch_width_m * rng.uniform(1.0, 1.3)
        # signed distance from the line through the origin at `angle`, shifted by offset
        d = -np.sin(angle) * X + np.cos(angle) * Y - offset
        profile = np.where(np.abs(d) < width / 2, 0.5 * (1 + np.cos(2 * np.pi * d / width)), 0.0)
        # ditches fade out towards their ends so they can be driven around
        along = np.cos(angle) * X + np.sin(angle) * Y
        start = rng.uniform(-half, 0.0)
        length = rng.uniform(0.4, 0.8) * size_m
        fade = np.clip(np.minimum(along - start, start + length - along) / 2.0, 0.0, 1.0)
        heights -= depth * profile * fade
    return Terrain(heights=heights, half_size_m=half)


def ground_texture(rng: np.random.Generator, size_px: int = 1024) -> np.ndarray:
    """An RGB uint8 texture of soil, gravel and grass patches, rich in detail for stereo matching.

    Periodic (the noise is filtered on a torus), so it tiles without seams.
    """
    n = size_px
    grass = smooth_noise(rng, n, n / 12.0)
    wet = smooth_noise(rng, n, n / 10.0)
    detail = (
        0.55 * smooth_noise(rng, n, 1.0)
        + 0.30 * smooth_noise(rng, n, 3.0)
        + 0.15 * smooth_noise(rng, n, 9.0)
    )
    soil = np.array([120.0, 98.0, 72.0])
    grass_c = np.array([86.0, 104.0, 52.0])
    dark = np.array([70.0, 60.0, 48.0])
    wgrass = np.clip(0.5 + 0.3 * grass, 0, 1)[..., None]
    wdark = np.clip(0.3 * wet, 0, 0.5)[..., None]
    img = soil * (1 - wgrass) + grass_c * wgrass
    img = img * (1 - wdark) + dark * wdark
    img = img * (1.0 + 0.28 * detail[..., None])
    # scattered pebbles: small bright and dark dots
    k = n * n // 180
    ys, xs = rng.integers(0, n, k), rng.integers(0, n, k)
    shade = rng.uniform(0.55, 1.6, k)
    for dy in (0, 1):
        for dx in (0, 1):
            img[(ys + dy) % n, (xs + dx) % n] *= shade[:, None]
    return np.clip(img, 0, 255).astype(np.uint8)


def noise_texture(rng: np.random.Generator, base_rgb, size_px: int = 256, contrast: float = 0.35, scale_px: float = 2.0) -> np.ndarray:
    """A speckled RGB uint8 texture around ``base_rgb`` (0–255) for obstacle surfaces."""
    n = size_px
    detail = 0.6 * smooth_noise(rng, n, scale_px) + 0.4 * smooth_noise(rng, n, scale_px * 4)
    img = np.asarray(base_rgb, dtype=np.float64)[None, None, :] * (1.0 + contrast * detail[..., None])
    return np.clip(img, 0, 255).astype(np.uint8)
