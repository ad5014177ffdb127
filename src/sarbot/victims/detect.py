"""The fused victim detector (chapter §4.3): lying-body cascades, head left and head right,
with OpenCV's stock upper-body cascade; same-posture neighbours merged by averaging.

Kinds and colours (BGR) follow the chapter: head-left red, head-right yellow; the
upper body (sitting, crouching, standing people) blue. A lying-body cascade is
trained on head-left bodies; head-right bodies are found by running it on the
mirrored image (or by a cascade of their own). Each detection's ``score`` is the
number of raw windows merged into it (OpenCV's neighbour count).

Stereo-guided search (beyond the chapter): with a disparity map's ground line the
image is cut into bands of rows below the horizon; in each band only window
sizes a body lying there can have are searched (from the ground disparity:
size = metres · fx / depth), and nothing above the horizon.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

KIND_COLOURS = {"head-left": (0, 0, 255), "head-right": (0, 255, 255), "upper-body": (255, 128, 0)}
MODEL_DIR = Path(__file__).with_name("models")


def stock_upper_body_path() -> Path:
    """OpenCV's stock upper-body cascade (shipped in the cv2 package's data directory)."""
    p = Path(cv2.data.haarcascades) / "haarcascade_upperbody.xml"
    if not p.is_file():
        raise FileNotFoundError(f"OpenCV's stock cascade {p} is missing")
    return p


@dataclass(frozen=True)
class Detection:
    """One merged detection: ``kind``, box (x, y, w, h) in pixels, ``score`` (windows merged)."""

    kind: str
    x: int
    y: int
    w: int
    h: int
    score: float

    @property
    def box(self) -> tuple[int, int, int, int]:
        return (self.x, self.y, self.w, self.h)


@dataclass(frozen=True)
class SearchBand:
    """Rows y0..y1 (px) searched with windows between min_size and max_size (w, h)."""

    y0: int
    y1: int
    min_size: tuple[int, int]
    max_size: tuple[int, int]


def search_bands(line, camera, window: tuple[int, int], n_bands: int = 6, body_m: tuple[float, float] = (0.6, 2.2),
                 max_depth_m: float = 30.0, rise_m: float = 0.0) -> list[SearchBand]:
    """Bands of rows and the window widths a lying body can have there (stereo-guided search).

    ``line`` is the ground line (``disparity_at(rows)``); a body whose lowest point
    is on row v lies at depth fx·B/d_g(v) and spans ``body_m`` metres (its
    extent across the image, from end-on to side-on), so its box is between
    body_m·fx/Z px wide. Each band also covers the rows of the tallest box above it,
    and ``rise_m`` metres more (for upright people whose upper body is above the ground).
    """
    if line is None:
        return []
    rows = np.arange(camera.height)
    d = line.disparity_at(rows)
    d_min = camera.fx * camera.baseline_m / max_depth_m
    ground = np.flatnonzero(d > d_min)
    if ground.size == 0:
        return []
    top = int(ground[0])
    edges = np.linspace(top, camera.height, n_bands + 1).round().astype(int)
    aspect = window[1] / window[0]
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        if b <= a:
            continue
        z_far = camera.fx * camera.baseline_m / max(float(d[a]), 1e-6)
        z_near = camera.fx * camera.baseline_m / max(float(d[min(b, camera.height) - 1]), 1e-6)
        wmin = max(window[0], int(body_m[0] * camera.fx / z_far))
        wmax = max(wmin, int(math.ceil(body_m[1] * camera.fx / z_near)))
        hmax = int(math.ceil(wmax * aspect))
        rise = int(math.ceil(rise_m * camera.fy / z_near))
        out.append(SearchBand(max(0, a - hmax - rise), int(b), (wmin, int(round(wmin * aspect))), (wmax, hmax)))
    return out


@dataclass(frozen=True)
class GroundPrior:
    """Stereo-guided search from the ground line: only rows below ``top_row`` are searched (one
    region), and a raw window is kept only if its width fits a body of ``body_m`` metres standing
    (``rise_m`` > 0: the window's bottom lies that far above the ground) or lying on the ground at
    the depth of the ground under its bottom edge."""

    line: object
    camera: object
    body_m: tuple[float, float] = (0.6, 2.2)
    max_depth_m: float = 30.0
    rise_m: float = 0.0

    def top_row(self, aspect: float) -> int:
        """The highest row a window (height/width = ``aspect``) of a body on the ground can reach."""
        cam = self.camera
        v = np.arange(cam.height, dtype=np.float64)
        d = self.line.disparity_at(v)
        ground = d > cam.fx * cam.baseline_m / self.max_depth_m
        if not ground.any():
            return cam.height
        z = cam.fx * cam.baseline_m / d[ground]
        top = v[ground] - self.body_m[1] * cam.fx / z * aspect * 1.25 - self.rise_m * cam.fy / z
        return int(max(0, np.floor(top.min())))

    def keep(self, rects: np.ndarray) -> np.ndarray:
        """Boolean per raw window (x, y, w, h): consistent with the ground and the body size."""
        rects = np.asarray(rects, np.float64).reshape(-1, 4)
        if len(rects) == 0:
            return np.zeros(0, bool)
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


def resolve_orientation(dets: list[Detection], min_iou: float = 0.3) -> list[Detection]:
    """Where a head-left and a head-right detection overlap (IoU ≥ ``min_iou``) they are one body
    seen both ways: keep the one with more merged windows."""
    def iou(a: Detection, b: Detection) -> float:
        ix = max(0, min(a.x + a.w, b.x + b.w) - max(a.x, b.x))
        iy = max(0, min(a.y + a.h, b.y + b.h) - max(a.y, b.y))
        inter = ix * iy
        return inter / float(a.w * a.h + b.w * b.h - inter)

    drop = set()
    for i, a in enumerate(dets):
        for j, b in enumerate(dets):
            if j <= i or a.kind == b.kind or i in drop or j in drop:
                continue
            if iou(a, b) >= min_iou:
                drop.add(j if a.score >= b.score else i)
    return [d for k, d in enumerate(dets) if k not in drop]


def merge_same_kind(rects: np.ndarray, min_neighbors: int, eps: float = 0.2) -> tuple[np.ndarray, np.ndarray]:
    """Group overlapping boxes and replace each group by its mean box (``cv2.groupRectangles``).

    Returns (boxes (M, 4), neighbour counts (M,)); groups with fewer than
    ``min_neighbors`` boxes... are dropped (``min_neighbors`` = 0 keeps every raw box).
    """
    rects = np.asarray(rects, np.int32).reshape(-1, 4)
    if len(rects) == 0:
        return rects, np.zeros(0)
    if min_neighbors <= 0:
        return rects, np.ones(len(rects))
    boxes, weights = cv2.groupRectangles(rects.tolist(), min_neighbors, eps)
    boxes = np.asarray(boxes, np.int64).reshape(-1, 4)
    return boxes, np.asarray(weights, np.float64).reshape(-1)


@dataclass
class VictimDetector:
    """Fused detector. ``lying`` is a head-left lying-body cascade XML; ``head_right`` an optional
    cascade of its own (else the mirrored image is searched); ``upper_body`` True uses OpenCV's stock one."""

    lying: str | Path | None | bool = None  # None: the shipped cascade; False: none
    head_right: str | Path | None = None
    upper_body: bool | str | Path = True
    scale_factor: float = 1.2
    min_neighbors: int = 6
    upper_min_neighbors: int = 3
    max_size: tuple[int, int] | None = None
    upper_downscale: float = 2.0
    lying_box_aspect: float | None = 5.0  # width/height of the reported body box (training boxes' median); None: the window
    resolve_orientation: bool = True  # a head-left and a head-right box on one body: keep the better one  # the upper-body cascade searches the image shrunk by this factor
    _classifiers: dict = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        if self.lying is None:
            self.lying = default_lying_cascade()
        elif self.lying is False:  # upper body only (the baseline)
            self.lying = None
        for key, path in (("lying", self.lying), ("head_right", self.head_right),
                          ("upper_body", stock_upper_body_path() if self.upper_body is True else self.upper_body)):
            if path:
                c = cv2.CascadeClassifier(str(path))
                if c.empty():
                    raise ValueError(f"cannot load cascade {path} ({key})")
                self._classifiers[key] = c
        if self.scale_factor <= 1.0:
            raise ValueError(f"scale_factor must be > 1, got {self.scale_factor}")

    @property
    def window(self) -> tuple[int, int]:
        return tuple(self._classifiers["lying"].getOriginalWindowSize()) if "lying" in self._classifiers else (0, 0)

    @property
    def upper_window(self) -> tuple[int, int]:
        return tuple(self._classifiers["upper_body"].getOriginalWindowSize()) if "upper_body" in self._classifiers else (0, 0)

    def _raw(self, key: str, grey: np.ndarray, prior: GroundPrior | None, mirror: bool = False) -> np.ndarray:
        """Raw (unmerged) windows (x, y, w, h) of one cascade in full-image pixels.

        The upper-body cascade searches the image shrunk by ``upper_downscale``;
        with a ground ``prior`` only the rows from its top row down are searched and
        windows inconsistent with the ground are dropped.
        """
        c = self._classifiers[key]
        W = grey.shape[1]
        img = grey[:, ::-1] if mirror else grey
        scale = self.upper_downscale if key == "upper_body" else 1.0
        win = c.getOriginalWindowSize()
        top = prior.top_row(win[1] / win[0]) if prior is not None else 0
        sub = img[top:]
        if scale != 1.0:
            sub = cv2.resize(sub, (int(round(sub.shape[1] / scale)), int(round(sub.shape[0] / scale))), interpolation=cv2.INTER_AREA)
        if sub.shape[0] < win[1] or sub.shape[1] < win[0]:
            return np.zeros((0, 4), np.int64)
        kw = {} if self.max_size is None else {"maxSize": self.max_size}
        r = np.asarray(c.detectMultiScale(np.ascontiguousarray(sub), scaleFactor=self.scale_factor, minNeighbors=0, **kw),
                       np.float64).reshape(-1, 4)
        r = np.round(r * scale).astype(np.int64)
        r[:, 1] += top
        if mirror and len(r):
            r[:, 0] = W - r[:, 0] - r[:, 2]
        return r if prior is None else r[prior.keep(r)]

    def _body_box(self, b) -> tuple[int, int, int, int]:
        """The body's box from a merged window: training grew each body box to the window's aspect
        around its centre, so the body is the window's width and ``width / lying_box_aspect`` high."""
        x, y, w, h = (int(v) for v in b)
        if not self.lying_box_aspect:
            return x, y, w, h
        bh = min(h, max(1, int(round(w / self.lying_box_aspect))))
        return x, y + (h - bh) // 2, w, bh

    def detect(self, image: np.ndarray, bands: GroundPrior | None = None,
               upper_bands: GroundPrior | None = None) -> list[Detection]:
        """Detections on a BGR or grey uint8 image; ``bands`` (a :class:`GroundPrior`) restricts the
        lying-body search and ``upper_bands`` the upper-body search (stereo-guided)."""
        if not isinstance(image, np.ndarray) or image.dtype != np.uint8 or image.ndim not in (2, 3):
            raise ValueError(f"image must be a uint8 grey or BGR array, got {getattr(image, 'dtype', type(image))}")
        grey = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image
        dets: list[Detection] = []
        if "lying" in self._classifiers:
            left = self._raw("lying", grey, bands)
            right = self._raw("head_right", grey, bands) if "head_right" in self._classifiers else self._raw("lying", grey, bands, mirror=True)
            lying = []
            for kind, raw in (("head-left", left), ("head-right", right)):
                boxes, score = merge_same_kind(raw, self.min_neighbors)
                lying += [Detection(kind, *map(int, self._body_box(b)), float(s)) for b, s in zip(boxes, score)]
            dets += resolve_orientation(lying) if self.resolve_orientation else lying
        if "upper_body" in self._classifiers:
            raw = self._raw("upper_body", grey, upper_bands)
            boxes, score = merge_same_kind(raw, self.upper_min_neighbors)
            dets += [Detection("upper-body", *map(int, b), float(s)) for b, s in zip(boxes, score)]
        return dets


def default_lying_cascade() -> Path:
    """The shipped head-left lying-body cascade."""
    p = MODEL_DIR / "lying_head_left.xml"
    if not p.is_file():
        raise FileNotFoundError(f"the shipped cascade {p} is missing; train one with 'sarbot victims train'")
    return p


def draw_detections(image: np.ndarray, dets: list[Detection]) -> np.ndarray:
    """A BGR copy of the image with each detection's box in its kind's colour and its score."""
    out = cv2.cvtColor(image, cv2.COLOR_GRAY2BGR) if image.ndim == 2 else image.copy()
    for d in dets:
        col = KIND_COLOURS.get(d.kind, (255, 255, 255))
        cv2.rectangle(out, (d.x, d.y), (d.x + d.w, d.y + d.h), col, 2)
        cv2.putText(out, f"{d.kind} {d.score:.0f}", (d.x, max(10, d.y - 3)), cv2.FONT_HERSHEY_SIMPLEX, 0.35, col, 1, cv2.LINE_AA)
    return out
