"""The fused victim detector (chapter §4.3): lying-body cascades, head left and head right,
with OpenCV's stock upper-body cascade; same-posture neighbours merged by averaging.

Kinds and colours (BGR) follow the chapter: head-left red, head-right yellow; the
upper body (sitting, crouching, standing people) blue. A lying-body cascade is
trained on head-left bodies; head-right bodies are found by running it on the
mirrored image (or by a cascade of their own). Each detection's ``score`` is the
number of raw windows merged into it (OpenCV's neighbour count).

Beyond the chapter, a centre-point network (:mod:`sarbot.victims.cnn`) looks first and gates
the cascade's search; with a box head (:mod:`sarbot.victims.roi`) a second stage then looks at
every victim candidate, the network's and the cascade's, at full resolution, keeps the victims
and places their boxes (its score: the victim probability).

Stereo-guided search (beyond the chapter, :class:`GroundPrior`): each window size
is searched only on the rows whose disparities fit a body that wide (width =
metres · d / B), and a detection is kept only if its own disparity makes it a
body's width.
"""

from __future__ import annotations

import math
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import cv2
import numpy as np

from sarbot.victims.detection import Detection
from sarbot.victims.track import box_disparity

# the network's kinds too: other-pose (curled, sitting, on the side) magenta, standing blue as the upper body
KIND_COLOURS = {"head-left": (0, 0, 255), "head-right": (0, 255, 255), "upper-body": (255, 128, 0),
                "other-pose": (255, 0, 255), "standing": (255, 128, 0)}
MODEL_DIR = Path(__file__).with_name("models")


def stock_upper_body_path() -> Path:
    """OpenCV's stock upper-body cascade (shipped in the cv2 package's data directory)."""
    p = Path(cv2.data.haarcascades) / "haarcascade_upperbody.xml"
    if not p.is_file():
        raise FileNotFoundError(f"OpenCV's stock cascade {p} is missing")
    return p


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


def one_per_body(dets: list[Detection], min_cover: float = 0.6, window_aspect: float = 0.3, merge: str = "best") -> list[Detection]:
    """Lying-body detections on one body (a head-left and a head-right box, or a fragment beside the
    main box) become one: where two overlap over ≥ ``min_cover`` of the smaller one, both taken
    ``window_aspect`` × their width high about their centre (the search window's shape), the one
    with the higher score stays. ``merge`` says which box it reports: ``best`` its own, ``mean``
    the mean of the boxes it covers (the chapter's merging, across orientations) or ``union``
    their union (fragments of one body: its head end, its legs); kind and score stay its own."""
    if merge not in ("best", "mean", "union"):
        raise ValueError(f"merge must be best, mean or union, got {merge!r}")
    boxes = []
    for d in dets:
        h = d.w * window_aspect
        cy = d.y + d.h / 2.0
        boxes.append((d.x, cy - h / 2.0, d.x + d.w, cy + h / 2.0))
    order = sorted(range(len(dets)), key=lambda k: -dets[k].score)
    kept: list[int] = []
    group: dict[int, list[int]] = {}
    for i in order:
        x0, y0, x1, y1 = boxes[i]
        for j in kept:
            u0, v0, u1, v1 = boxes[j]
            inter = max(0.0, min(x1, u1) - max(x0, u0)) * max(0.0, min(y1, v1) - max(y0, v0))
            if inter >= min_cover * min((x1 - x0) * (y1 - y0), (u1 - u0) * (v1 - v0)):
                group[j].append(i)
                break
        else:
            kept.append(i)
            group[i] = [i]
    out = []
    for k in sorted(kept):
        d = dets[k]
        if merge != "best" and len(group[k]) > 1:
            b = np.array([dets[i].box for i in group[k]], np.float64)
            if merge == "mean":
                x, y, w, h = b.mean(0)
            else:
                x, y = b[:, 0].min(), b[:, 1].min()
                w, h = (b[:, 0] + b[:, 2]).max() - x, (b[:, 1] + b[:, 3]).max() - y
            d = Detection(d.kind, *(int(round(v)) for v in (x, y, w, h)), d.score)
        out.append(d)
    return out


def _not_seen_yet(new: list[Detection], seen: list[Detection], max_iou: float = 0.3) -> list[Detection]:
    """Detections of ``new`` overlapping none of ``seen`` by more than ``max_iou`` (the network's
    detections come first; a cascade adds only the people it did not see)."""
    if not seen or not new:
        return new
    from sarbot.victims.data import iou

    m = iou(np.array([d.box for d in new], np.float64), np.array([d.box for d in seen], np.float64))
    return [d for d, row in zip(new, m) if row.max() <= max_iou]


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


def _clip_boxes(boxes: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Boxes (n, 4: x, y, w, h px) clipped to an image of ``shape`` (rows, cols), at least 1 px."""
    H, W = shape[:2]
    x0, y0 = np.clip(boxes[:, 0], 0, W - 1), np.clip(boxes[:, 1], 0, H - 1)
    x1, y1 = np.clip(boxes[:, 0] + boxes[:, 2], x0 + 1, W), np.clip(boxes[:, 1] + boxes[:, 3], y0 + 1, H)
    return np.stack([x0, y0, x1 - x0, y1 - y0], 1)


def _load_cascade(path: str | Path, stages: int | None = None) -> cv2.CascadeClassifier:
    """An OpenCV cascade from its XML; with ``stages`` only its first that many stages (the
    cascade is read, cut and handed to OpenCV from memory)."""
    if stages is None:
        return cv2.CascadeClassifier(str(path))
    from sarbot.victims.xml import cascade_to_xml, read_cascade

    full = read_cascade(path)
    if not 1 <= stages <= len(full.stages):
        raise ValueError(f"stages must be 1..{len(full.stages)} for {path}, got {stages}")
    fs = cv2.FileStorage(cascade_to_xml(full.truncated(stages).compact()), cv2.FILE_STORAGE_READ | cv2.FILE_STORAGE_MEMORY)
    c = cv2.CascadeClassifier()
    if not c.read(fs.getFirstTopLevelNode()):
        raise ValueError(f"OpenCV cannot read the first {stages} stages of {path}")
    return c


def _scale_windows(window: tuple[int, int], scale_factor: float, limit: tuple[int, int]) -> list[tuple[int, int]]:
    """The window sizes ``detectMultiScale`` tries (its own rounding), up to ``limit`` (w, h)."""
    out, factor = [], 1.0
    while True:
        w, h = round(window[0] * factor), round(window[1] * factor)
        if w > limit[0] or h > limit[1]:
            return out
        out.append((w, h))
        factor *= scale_factor


@dataclass
class VictimDetector:
    """Fused detector. ``lying`` is a head-left lying-body cascade XML (the mirrored image is searched
    for head-right bodies, unless ``head_right`` is a cascade of its own); ``upper_body`` True uses
    OpenCV's stock upper-body cascade."""

    lying: str | Path | None | bool = None  # None: the shipped cascade; False: none
    head_right: str | Path | None = None
    upper_body: bool | str | Path = True
    scale_factor: float = 1.2
    min_neighbors: int | None = None  # None: the verifier's (the setting it was trained on), else 3
    upper_min_neighbors: int = 3
    max_size: tuple[int, int] | None = None
    upper_downscale: float = 2.0  # the upper-body cascade searches the image shrunk by this factor
    lying_box_aspect: float | None = 5.0  # width/height of the reported body box (training boxes' median); None: the window
    one_per_body: bool = True  # lying-body boxes on one body (both orientations, fragments): keep the best
    body_merge: str = "best"  # ... reporting its own box, the mean or the union of those it covers (one_per_body)
    min_width_px: int = 30  # no body narrower than this is searched (full-image px; training used none narrower)
    octave_pyramid: bool = True  # see _levels
    stages: int | None = None  # run only the first N stages of the lying-body cascade(s); None: the verifier's, else all
    verifier: str | Path | None = None  # a second look at each lying-body window (victims.verify); None: none
    verify_threshold: float | None = None  # None: the verifier model's own
    network: str | Path | None = None  # the centre-point network (victims.cnn, ONNX); None: none
    network_threshold: float | None = None  # minimum peak heat; None: the network's own (its .json), else 0.3
    for_tracking: bool = False  # the network's own threshold is then its "track_threshold" (k-of-n confirms)
    network_gate: float | None = None  # the lying-body cascade searches only where the network's victim heat reaches this
    network_verifier: str | Path | None = None  # a second look at the network's victim boxes (victims.verify, target network)
    network_verify_threshold: float | None = None  # None: that verifier's own
    box_head: str | Path | None = None  # the second stage at the network's victim boxes and the cascade's windows (victims.roi; instead of network_verifier)
    box_head_threshold: float | None = None  # victim probability a refined box needs; None: the head's own
    box_head_passes: int | None = None  # looks of the head, each at the box it placed before; None: the head's own
    parallel: bool = True  # the mirrored lying-body search and the upper body run in a second thread (same detections)
    _classifiers: dict = field(default_factory=dict, repr=False)
    _verifier: object = field(default=None, repr=False)
    _network: object = field(default=None, repr=False)
    _network_verifier: object = field(default=None, repr=False)
    _box_head: object = field(default=None, repr=False)
    _pool: object = field(default=None, repr=False)

    def __post_init__(self) -> None:
        if self.verifier:
            from sarbot.victims.verify import Verifier

            self._verifier = Verifier.load(self.verifier)
            if self._verifier.target != "cascade":
                raise ValueError(f"{self.verifier} verifies the network's boxes, not cascade windows; name it as network_verifier")
            if self.stages is None:
                self.stages = self._verifier.cascade_stages
            if self.min_neighbors is None:
                self.min_neighbors = self._verifier.min_neighbors
        if self.min_neighbors is None:
            self.min_neighbors = 3
        if self.lying is None:
            self.lying = default_lying_cascade()
        elif self.lying is False:  # upper body only (the baseline)
            self.lying = None
        for key, path in (("lying", self.lying), ("head_right", self.head_right),
                          ("upper_body", stock_upper_body_path() if self.upper_body is True else self.upper_body)):
            if path:
                c = _load_cascade(path, self.stages if key != "upper_body" else None)
                if c.empty():
                    raise ValueError(f"cannot load cascade {path} ({key})")
                self._classifiers[key] = c
        if self.parallel and "lying" in self._classifiers and "head_right" not in self._classifiers:
            # a CascadeClassifier is not safe to share between threads: the mirrored search has its own
            self._classifiers["lying_mirror"] = _load_cascade(self.lying, self.stages)
        if self.scale_factor <= 1.0:
            raise ValueError(f"scale_factor must be > 1, got {self.scale_factor}")
        if self.network:
            from sarbot.victims.cnn import CnnDetector

            self._network = CnnDetector(self.network)
            thr = self.network_threshold if self.network_threshold is not None else \
                self._network.meta.get("track_threshold" if self.for_tracking else "threshold", 0.3)
            self._network.threshold = float(thr)
            if self.network_verifier:
                from sarbot.victims.verify import Verifier

                self._network_verifier = Verifier.load(self.network_verifier)
                if self._network_verifier.target != "network":
                    raise ValueError(f"{self.network_verifier} verifies {self._network_verifier.target} windows, "
                                     "not the network's boxes; train one with 'sarbot victims train-verifier --network'")
            if self.box_head:
                if self.network_verifier:
                    raise ValueError("a box head and a network verifier both take the second look at the network's boxes; name one")
                from sarbot.victims.roi import RoiHead

                self._box_head = RoiHead(self.box_head, self.box_head_threshold, passes=self.box_head_passes)
        elif self.box_head or self.network_verifier:
            raise ValueError("a box head or network verifier needs the network it looks after")

    @property
    def window(self) -> tuple[int, int]:
        return tuple(self._classifiers["lying"].getOriginalWindowSize()) if "lying" in self._classifiers else (0, 0)

    @property
    def upper_window(self) -> tuple[int, int]:
        return tuple(self._classifiers["upper_body"].getOriginalWindowSize()) if "upper_body" in self._classifiers else (0, 0)

    def _levels(self, base: np.ndarray, win: tuple[int, int], scale: float):
        """The search pyramid: (level image, its scale in full-image px per level px, window sizes on it).

        ``detectMultiScale`` steps 2 px on its scaled image up to a scale factor of 2 but 1 px
        beyond (for large windows, 4 times the windows at the same relative step); with
        ``octave_pyramid`` each octave is searched on the image halved once more, keeping the
        2-px step, so every size is sampled alike (the small windows cost the most anyway).
        """
        H, W = base.shape
        limit = tuple(v / scale for v in self.max_size) if self.max_size else (W, H)
        if not self.octave_pyramid:
            yield base, scale, [wh for wh in _scale_windows(win, self.scale_factor, limit) if wh[0] * scale >= self.min_width_px]
            return
        img, s = base, scale
        while img.shape[0] >= win[1] and img.shape[1] >= win[0]:
            top = (min(2 * win[0] - 1, limit[0] * scale / s), min(2 * win[1] - 1, limit[1] * scale / s))
            sizes = [wh for wh in _scale_windows(win, self.scale_factor, top) if wh[0] * s >= self.min_width_px]
            if sizes:
                yield img, s, sizes
            img, s = cv2.resize(img, (img.shape[1] // 2, img.shape[0] // 2), interpolation=cv2.INTER_AREA), s * 2

    def _raw(self, key: str, grey: np.ndarray, prior: GroundPrior | None, mirror: bool = False,
             gate: SearchGate | None = None) -> np.ndarray:
        """Raw (unmerged) windows (x, y, w, h) of one cascade in full-image pixels.

        The upper-body cascade searches the image shrunk by ``upper_downscale``.
        With a ground ``prior`` a lying-body cascade searches each window size only on
        its strips of rows (one ``detectMultiScale`` call per size and strip); the upper
        body only from the prior's top row down. With a ``gate`` (of the unmirrored image)
        a lying-body cascade searches each size only in the gate's regions (within the
        strips). Windows inconsistent with the prior are dropped.
        """
        c = self._classifiers[key]
        H, W = grey.shape
        img = np.ascontiguousarray(grey[:, ::-1]) if mirror else grey
        scale = self.upper_downscale if key == "upper_body" else 1.0
        win = tuple(c.getOriginalWindowSize())
        parts = []
        if gate is not None and key != "upper_body":
            g = gate.mirrored() if mirror else gate
            by_rows = prior is not None and prior.rise_m == 0
            for level, s, sizes in self._levels(img, win, scale):
                for w, h in sizes:
                    fw, fh = int(round(w * s)), int(round(h * s))
                    for strip in (prior.strips_for_window(fw, fh) if by_rows else [(0, H)]):
                        for x0, y0, x1, y1 in g.regions(fw, fh, strip, W):
                            lx0, ly0 = int(x0 // s), int(y0 // s)
                            crop = level[ly0:int(math.ceil(y1 / s)), lx0:int(math.ceil(x1 / s))]
                            if crop.shape[0] < h or crop.shape[1] < w:
                                continue
                            r = np.asarray(c.detectMultiScale(crop, scaleFactor=self.scale_factor, minNeighbors=0,
                                                              minSize=(w, h), maxSize=(w, h)), np.float64).reshape(-1, 4)
                            parts.append((r + [lx0, ly0, 0, 0]) * s)
        elif prior is not None and key != "upper_body" and prior.rise_m == 0:
            for level, s, sizes in self._levels(img, win, scale):
                for w, h in sizes:
                    fw, fh = int(round(w * s)), int(round(h * s))
                    for y0, y1 in prior.strips_for_window(fw, fh):
                        ly0, ly1 = int(y0 // s), int(math.ceil(y1 / s))
                        crop = level[ly0:ly1]
                        if crop.shape[0] <= h or crop.shape[1] <= w:
                            continue
                        r = np.asarray(c.detectMultiScale(crop, scaleFactor=self.scale_factor, minNeighbors=0,
                                                          minSize=(w, h), maxSize=(w, h)), np.float64).reshape(-1, 4)
                        parts.append((r + [0, ly0, 0, 0]) * s)
        else:
            top = prior.top_row(win[1] / win[0]) if prior is not None else 0
            sub = img[top:]
            if scale != 1.0:
                sub = cv2.resize(sub, (int(round(sub.shape[1] / scale)), int(round(sub.shape[0] / scale))), interpolation=cv2.INTER_AREA)
            for level, s, sizes in self._levels(np.ascontiguousarray(sub), win, scale):
                r = np.asarray(c.detectMultiScale(level, scaleFactor=self.scale_factor, minNeighbors=0, minSize=sizes[0],
                                                  maxSize=sizes[-1]), np.float64).reshape(-1, 4)
                parts.append(r * s + [0, top, 0, 0])
        r = np.round(np.concatenate(parts)).astype(np.int64) if parts else np.zeros((0, 4), np.int64)
        if mirror and len(r):
            r[:, 0] = W - r[:, 0] - r[:, 2]
        return r if prior is None else r[prior.keep(r)]

    def lying_windows(self, grey: np.ndarray, bands: GroundPrior | None = None,
                      gate: SearchGate | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Merged lying-body windows of both orientations on a grey image: boxes (n, 4: x, y, w, h
        px, the cascade window's shape), neighbour counts (n,) and ``mirrored`` (n,) bool (True =
        head-right); with ``bands`` only those whose disparity fits a body; with ``gate`` only
        where the network sees a victim."""
        if "head_right" in self._classifiers:
            right = self._submit(self._raw, "head_right", grey, bands, gate=gate)
        else:
            right = self._submit(self._raw, "lying_mirror" if self.parallel else "lying", grey, bands, mirror=True, gate=gate)
        left = self._raw("lying", grey, bands, gate=gate)
        right = right.result()
        out = []
        for mirrored, raw in ((False, left), (True, right)):
            boxes, score = merge_same_kind(raw, self.min_neighbors)
            if bands is not None:
                ok = bands.disparity_agrees(boxes)
                boxes, score = boxes[ok], score[ok]
            out.append((boxes.reshape(-1, 4), np.asarray(score, np.float64).ravel(), np.full(len(boxes), mirrored)))
        return tuple(np.concatenate(v) for v in zip(*out))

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
        upper = self._submit(self._upper_detections, grey, upper_bands) if "upper_body" in self._classifiers else None
        net, gate = self._network_detections(image, bands) if self._network is not None else ([], None)  # its boxes first
        lying = self._lying_detections(image, grey, bands, gate) if "lying" in self._classifiers else []
        upper = upper.result() if upper is not None else []
        if self._box_head is not None:  # the head looks at the network's and the cascade's boxes alike
            bgr = image if image.ndim == 3 else cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
            standing = [d for d in net if d.kind == "standing"]
            victims = self._box_head.refine(bgr, [d for d in net if d.kind != "standing"] + lying)
            net, lying = sorted(standing + self._disparity_checked(victims, bands), key=lambda d: -d.score), []
        dets = net + _not_seen_yet(lying, net)
        return dets + _not_seen_yet(upper, dets)

    def _submit(self, fn, *args, **kwargs):
        """``fn(*args, **kwargs)`` in the detector's second thread with :attr:`parallel`, else now; a
        future either way (OpenCV releases the GIL, so the two cores search at once)."""
        if not self.parallel:
            done = Future()
            done.set_result(fn(*args, **kwargs))
            return done
        if self._pool is None:
            self._pool = ThreadPoolExecutor(max_workers=2, thread_name_prefix="victims")
        return self._pool.submit(fn, *args, **kwargs)

    def _lying_detections(self, image: np.ndarray, grey: np.ndarray, bands: GroundPrior | None,
                          gate: SearchGate | None) -> list[Detection]:
        """The lying-body cascade's detections (both orientations), verified and one per body."""
        boxes, score, mirrored = self.lying_windows(grey, bands, gate)
        placed, ok = None, None
        if self._verifier is not None and len(boxes):
            bgr = image if image.ndim == 3 else cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
            score, placed = self._verifier.assess(bgr, boxes, mirrored, score)
            ok = score >= (self._verifier.threshold if self.verify_threshold is None else self.verify_threshold)
        if placed is not None:  # the verifier's box regression places the body
            body = _clip_boxes(placed, grey.shape)
        else:
            body = np.array([self._body_box(b) for b in boxes], np.float64).reshape(-1, 4)
        if ok is not None:
            body, score, mirrored = body[ok], score[ok], mirrored[ok]
        lying = [Detection("head-right" if m else "head-left", *(int(round(v)) for v in b), float(sc))
                 for b, sc, m in zip(body, score, mirrored)]
        aspect = self.window[1] / self.window[0]
        return one_per_body(lying, window_aspect=aspect, merge=self.body_merge) if self.one_per_body else lying

    def _upper_detections(self, grey: np.ndarray, upper_bands: GroundPrior | None) -> list[Detection]:
        """OpenCV's upper-body cascade's detections, same-kind neighbours merged."""
        raw = self._raw("upper_body", grey, upper_bands)
        boxes, score = merge_same_kind(raw, self.upper_min_neighbors)
        return [Detection("upper-body", *map(int, b), float(s)) for b, s in zip(boxes, score)]

    def _network_detections(self, image: np.ndarray, bands: GroundPrior | None) -> tuple[list[Detection], SearchGate | None]:
        """The network's detections and, with ``network_gate``, the cascade's search gate from its heat.

        With a box head the victim boxes are its candidates (from its candidate threshold on, unchecked:
        :meth:`detect` checks the boxes the head places).
        Without a network verifier a box is kept from the network's threshold on; with one, victim
        boxes from its candidate threshold on are kept where the verifier scores them a body
        (standing people still need the network's threshold)."""
        bgr = image if image.ndim == 3 else cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
        thr = self._network.threshold
        v = self._network_verifier
        head = self._box_head
        cand = min(thr, v.candidate_threshold) if v is not None else \
            min(thr, head.candidate_threshold) if head is not None else thr
        dets, heat = self._network.detect_with_heat(bgr, cand)
        gate = SearchGate.from_heat(heat, (image.shape[1], image.shape[0]), self.network_gate) if self.network_gate else None
        if head is not None:  # standing people from the network's threshold on; victim candidates for the head (detect)
            return [d for d in dets if d.score >= (thr if d.kind == "standing" else head.candidate_threshold)], gate
        dets = self._disparity_checked(dets, bands)
        if v is None:
            return dets, gate
        victims = [d for d in dets if d.kind != "standing" and d.score >= v.candidate_threshold]
        kept = [d for d in dets if d.kind == "standing" and d.score >= thr]
        if victims:
            score = v.scores(bgr, np.array([d.box for d in victims], np.float64), np.array([d.kind == "head-right" for d in victims]),
                             np.array([d.score for d in victims], np.float64))
            t = v.threshold if self.network_verify_threshold is None else self.network_verify_threshold
            kept += [d for d, sc in zip(victims, score) if sc >= t]
        return sorted(kept, key=lambda d: -d.score), gate

    def network_candidates(self, image: np.ndarray, bands: GroundPrior | None, threshold: float) -> list[Detection]:
        """The network's victim boxes (standing people aside) from heat ``threshold`` on, unverified, lying
        ones disparity-checked with ``bands``: what a network verifier is trained on and looks at."""
        if self._network is None:
            raise ValueError("this detector has no network")
        bgr = image if image.ndim == 3 else cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
        return [d for d in self._disparity_checked(self._network.detect(bgr, threshold), bands) if d.kind != "standing"]

    @staticmethod
    def _disparity_checked(dets: list[Detection], bands: GroundPrior | None) -> list[Detection]:
        """With ``bands`` (a disparity map) lying bodies whose own disparity does not make them a body's
        width are dropped, as the cascade's are."""
        if bands is None or bands.disparity is None or not dets:
            return dets
        lying = [i for i, d in enumerate(dets) if d.kind in ("head-left", "head-right")]
        ok = np.ones(len(dets), bool)
        ok[lying] = bands.disparity_agrees(np.array([dets[i].box for i in lying]).reshape(-1, 4))
        return [d for d, k in zip(dets, ok) if k]


def guided_bands(line, camera, cfg, det, disparity=None):
    """Stereo-guided search priors (lying body, upper body; None where that cascade is not used or
    stereo gives nothing to go by) for detector ``det``. The lying body's comes from ``disparity``
    (with ``cfg.disparity_check``; no ground line needed), else from the ground ``line``; the upper
    body's from the line."""
    disp = disparity if cfg.disparity_check else None
    lying = GroundPrior(line, camera, (cfg.body_min_m, cfg.body_max_m), cfg.max_depth_m, disparity=disp) \
        if (det.window[0] or det.network) and (disp is not None or line is not None) else None
    upper = GroundPrior(line, camera, (0.3, 0.9), cfg.max_depth_m, rise_m=0.9) if det.upper_window[0] and line is not None else None
    return lying, upper


def detector_from_config(cfg, **overrides) -> VictimDetector:
    """The detector a ``VictimsConfig`` describes (``overrides``: VictimDetector fields). A verifier
    belongs to the cascade (network) whose windows (boxes) it was trained on: the shipped one to the
    shipped cascade (network), so one's own is verified only by a verifier named with it."""
    lying = overrides.get("lying", cfg.cascade)
    verifier = None
    if cfg.verify:
        verifier = cfg.verifier or (default_verifier() if lying is None else None)
    kw = dict(lying=cfg.cascade, upper_body=cfg.upper_body, octave_pyramid=cfg.octave_pyramid, scale_factor=cfg.scale_factor,
              min_neighbors=cfg.min_neighbors, upper_min_neighbors=cfg.upper_min_neighbors, upper_downscale=cfg.upper_downscale,
              stages=cfg.cascade_stages, verifier=verifier, verify_threshold=cfg.verify_threshold,
              network=(cfg.network or default_network()) if cfg.use_network else None, network_threshold=cfg.network_threshold,
              network_gate=cfg.network_gate, network_verify_threshold=cfg.network_verify_threshold)
    if not cfg.use_cascade:
        kw.update(lying=False, verifier=None)
    kw.update(overrides)
    if kw["network"] and "verify_threshold" not in overrides and cfg.verify_threshold_with_network is not None:
        kw["verify_threshold"] = cfg.verify_threshold_with_network  # the cascade refines the network's finds: surer windows only
    shipped_net = bool(kw["network"]) and Path(kw["network"]).resolve() == default_network().resolve()
    if "box_head" not in overrides:  # the shipped head belongs to the shipped network, as the verifier
        kw["box_head"] = (cfg.box_head_model or (default_box_head() if shipped_net else None)) \
            if kw["network"] and cfg.box_head else None
    kw.setdefault("box_head_threshold", cfg.box_head_threshold)
    kw.setdefault("box_head_passes", cfg.box_head_passes)
    if kw["box_head"]:  # it takes the second look instead of the verifier
        kw["network_verifier"] = None
    elif "network_verifier" not in overrides:  # the shipped one belongs to the shipped network (looked for only then)
        kw["network_verifier"] = (cfg.network_verifier or (default_network_verifier() if shipped_net else None)) \
            if kw["network"] and cfg.network_verify else None
    return VictimDetector(**kw)


def _shipped(name: str, what: str, remedy: str, beside: str | None = None) -> Path:
    """A model file shipped in ``victims/models`` (with a ``beside`` suffix file next to it), or a
    FileNotFoundError naming it and the ``remedy``."""
    p = MODEL_DIR / name
    if not p.is_file() or (beside and not p.with_suffix(beside).is_file()):
        extra = f" (or its {beside})" if beside else ""
        raise FileNotFoundError(f"the shipped {what} {p}{extra} is missing; {remedy}")
    return p


def default_network() -> Path:
    """The shipped centre-point network (ONNX, with its .json beside it)."""
    return _shipped("victims_cnn.onnx", "network", "train one with 'sarbot victims train-cnn' or set victims.use_network: false",
                    beside=".json")


def default_box_head() -> Path:
    """The shipped second stage at the shipped network's boxes (ONNX, with its .json beside it)."""
    return _shipped("victims_cnn_box_head.onnx", "box head",
                    "train one with 'sarbot victims train-box-head' or set victims.box_head: false", beside=".json")


def default_network_verifier() -> Path:
    """The shipped second look at the shipped network's boxes."""
    return _shipped("victims_cnn_verifier.xml", "network verifier",
                    "train one with 'sarbot victims train-verifier --network' or set victims.network_verify: false")


def default_verifier() -> Path:
    """The shipped verifier (trained on the shipped cascade's windows)."""
    return _shipped("lying_verifier.xml", "verifier", "train one with 'sarbot victims train-verifier' or set victims.verify: false")


def default_lying_cascade() -> Path:
    """The shipped head-left lying-body cascade."""
    return _shipped("lying_head_left.xml", "cascade", "train one with 'sarbot victims train'")


def draw_detections(image: np.ndarray, dets: list[Detection]) -> np.ndarray:
    """A BGR copy of the image with each detection's box in its kind's colour and its score."""
    out = cv2.cvtColor(image, cv2.COLOR_GRAY2BGR) if image.ndim == 2 else image.copy()
    for d in dets:
        col = KIND_COLOURS.get(d.kind, (255, 255, 255))
        cv2.rectangle(out, (d.x, d.y), (d.x + d.w, d.y + d.h), col, 2)
        cv2.putText(out, f"{d.kind} {d.score:.3g}", (d.x, max(10, d.y - 3)), cv2.FONT_HERSHEY_SIMPLEX, 0.35, col, 1, cv2.LINE_AA)
    return out
