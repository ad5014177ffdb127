"""Pictures of the traversability pipeline (chapter Figs. 4.8–4.11), as BGR uint8 images.

Image coordinates have their origin top-left. Colours follow the chapter: the
ground line red, the band lines pink, obstacles in false colour by disparity.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from sarbot.perception.traversability import OBSTACLE, TRAVERSABLE, TraversabilityResult

RED = (0, 0, 255)
PINK = (203, 102, 255)
GREEN = (60, 200, 60)


def colorize_disparity(disparity: np.ndarray, max_disparity: float | None = None) -> np.ndarray:
    """False-colour disparity (near = warm, far = cool), invalid pixels black. (rows, cols, 3) uint8."""
    disp = np.asarray(disparity, dtype=np.float32)
    top = float(max_disparity if max_disparity else np.nanmax(disp, initial=1.0)) or 1.0
    scaled = np.clip(np.nan_to_num(disp, nan=0.0) / top * 255.0, 0, 255).astype(np.uint8)
    out = cv2.applyColorMap(scaled, cv2.COLORMAP_TURBO)
    out[~np.isfinite(disp)] = 0
    return out


def _to_bgr(image: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(image, cv2.COLOR_GRAY2BGR) if image.ndim == 2 else image.copy()


def vdisparity_picture(result: TraversabilityResult, scale: int = 3) -> np.ndarray:
    """The v-disparity image (log-scaled counts) with the ground line and the band lines (Fig. 4.10).

    Red: the Hough ground line; pink: the edges of the ground band around the
    (tilted, bent) ground surface on the optical centre's column. Horizontally
    stretched by ``scale`` (disparity bins are few); rows stay image rows.
    """
    vd = result.vdisparity.astype(np.float32)
    grey = (np.log1p(vd) / max(np.log1p(vd.max()), 1e-6) * 255).astype(np.uint8)
    pic = cv2.cvtColor(cv2.resize(grey, (grey.shape[1] * scale, grey.shape[0]), interpolation=cv2.INTER_NEAREST), cv2.COLOR_GRAY2BGR)
    rows = np.arange(result.vdisparity.shape[0])
    curves = []
    if result.band is not None:
        d_ground, below, above = result.band
        curves += [(d_ground - below, PINK), (d_ground + above, PINK)]
    if result.line is not None:
        curves.append((result.line.disparity_at(rows), RED))  # the Hough ground line itself
    for d, colour in curves:
        ok = d >= 0
        pts = np.stack([d[ok] * scale, rows[ok]], axis=1).round().astype(np.int32)
        if len(pts) > 1:
            cv2.polylines(pic, [pts], False, colour, 1, cv2.LINE_AA)
    if result.line is None:
        cv2.putText(pic, "no ground line", (4, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.45, RED, 1, cv2.LINE_AA)
    return pic


def obstacle_overlay(image: np.ndarray, result: TraversabilityResult, alpha: float = 0.6) -> np.ndarray:
    """The left image with obstacle pixels in false colour by disparity (Fig. 4.11).

    Traversable pixels get a light green tint; unknown pixels are left as they are.
    Below the image: the per-column obstacle function f(α) as a strip (white = free).
    """
    base = _to_bgr(image)
    labels = result.labels
    colour = colorize_disparity(result.disparity)
    obst = labels == OBSTACLE
    base[obst] = (alpha * colour[obst] + (1 - alpha) * base[obst]).astype(np.uint8)
    trav = labels == TRAVERSABLE
    tint = np.array(GREEN, np.float32)
    base[trav] = (0.25 * tint + 0.75 * base[trav]).astype(np.uint8)
    strip_h = max(12, base.shape[0] // 20)
    f = np.clip(result.obstacles.f, 0.0, 1.0)
    strip = np.repeat((f * 255).astype(np.uint8)[None, :], strip_h, axis=0)
    strip = cv2.applyColorMap(strip, cv2.COLORMAP_INFERNO)
    out = np.vstack([base, strip])
    if not result.ground_line_found:
        cv2.putText(out, f"no ground line: {result.status}", (8, 22), cv2.FONT_HERSHEY_SIMPLEX, 0.6, RED, 2, cv2.LINE_AA)
    return out


def write_pictures(out: Path, prefix: str, left: np.ndarray, result: TraversabilityResult) -> list[Path]:
    """Write ``<prefix>disparity.png``, ``<prefix>vdisparity.png`` and ``<prefix>overlay.png`` into
    ``out`` (created if missing); returns their paths. ``ValueError`` naming ``out`` if it is a file or
    cannot be made."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ValueError(f"picture folder {out} is a file, expected a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise ValueError(f"cannot make picture folder {out}: {err.strerror}") from None
    pictures = {
        "disparity": colorize_disparity(result.disparity),
        "vdisparity": vdisparity_picture(result),
        "overlay": obstacle_overlay(left, result),
    }
    paths = []
    for name, image in pictures.items():
        path = out / f"{prefix}{name}.png"
        if not cv2.imwrite(str(path), image):
            raise ValueError(f"cannot write {path}")
        paths.append(path)
    return paths
