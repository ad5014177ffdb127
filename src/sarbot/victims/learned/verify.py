"""A second look at each lying-body detection (beyond the chapter): HOG and colour, boosted trees.

The cascade is run with fewer stages than it was trained to (more bodies found, more
false alarms); each merged window it returns is then scored by a boosted-tree
classifier (OpenCV's ``cv2.ml.Boost``, Gentle AdaBoost) on features of the window
and its surround, and kept if the score reaches the model's threshold.

Features of a merged window (x, y, w, h) in image px, head-right windows mirrored
so every body is seen head-left: HOG (9 orientations, 8 × 8 cells, 16 × 16 blocks)
of the window grown by ``context`` around its centre and resized to ``patch``
(width, height) px; CIE Lab mean and standard deviation inside the window and in
the ring around it; log2 of the window width; the cascade's neighbour count; the
patch's colour distance from the ring's mean colour averaged per row and per 4
columns (where the body ends, for the box regression).

A ridge regression on the same features (:class:`BoxRegressor`) places the body's
box from the window, as R-CNN's box regression does.

The same second look serves the centre-point network (``target`` "network"): its
victim boxes from heat ``candidate_threshold`` on are the windows (head-right boxes
mirrored, the heat in the neighbour count's place), so boxes the network is unsure
of are kept when they look like a body.

The model file is OpenCV FileStorage XML: ``patch``, ``context``, ``threshold``, the
cascade settings it was trained on (``cascade_stages``, ``min_neighbors``) or, for the
network, ``target`` and ``candidate_threshold``, the box
regression (``box_mean``, ``box_scale``, ``box_weights``) and the boosted trees under
``boost`` (``cv2.ml.Boost_load(path, "boost")``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

FORMAT_VERSION = 1


def _grown(box, context: float, W: int, H: int) -> tuple[int, int, int, int]:
    """The box grown ``context`` times around its centre, clipped to the image (x0, y0, x1, y1)."""
    x, y, w, h = (float(v) for v in box)
    cx, cy, gw, gh = x + w / 2, y + h / 2, w * context, h * context
    x0, y0 = int(max(0, round(cx - gw / 2))), int(max(0, round(cy - gh / 2)))
    x1, y1 = int(min(W, round(cx + gw / 2))), int(min(H, round(cy + gh / 2)))
    return x0, y0, max(x1, x0 + 1), max(y1, y0 + 1)


@dataclass
class VerifierSpec:
    """Feature layout: ``patch`` (width, height) px the grown window is resized to (cell-aligned:
    multiples of 8, at least 16), ``context`` the growth factor (≥ 1)."""

    patch: tuple[int, int] = (80, 32)
    context: float = 1.4

    def __post_init__(self) -> None:
        pw, ph = (int(v) for v in self.patch)
        if pw < 16 or ph < 16 or pw % 8 or ph % 8:
            raise ValueError(f"verifier patch must be multiples of 8 px and at least 16 x 16, got {self.patch}")
        if not self.context >= 1.0:
            raise ValueError(f"verifier context must be >= 1, got {self.context}")
        self.patch = (pw, ph)

    @property
    def hog(self) -> cv2.HOGDescriptor:
        return cv2.HOGDescriptor(self.patch, (16, 16), (8, 8), (8, 8), 9)

    @property
    def size(self) -> int:
        return int(self.hog.getDescriptorSize()) + 12 + 2 + self.patch[1] + self.patch[0] // 4

    def features(self, image: np.ndarray, boxes: np.ndarray, mirrored: np.ndarray, scores: np.ndarray) -> np.ndarray:
        """Feature rows (n, ``size``) float32 for windows ``boxes`` (n, 4: x, y, w, h px) on a BGR uint8
        ``image``; ``mirrored`` (n,) bool marks head-right windows; ``scores`` (n,) neighbour counts."""
        if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
            raise ValueError(f"verifier needs a BGR uint8 image, got shape {image.shape} {image.dtype}")
        boxes = np.asarray(boxes, np.float64).reshape(-1, 4)
        n = len(boxes)
        out = np.zeros((n, self.size), np.float32)
        if n == 0:
            return out
        H, W = image.shape[:2]
        hog = self.hog
        for i, (b, m) in enumerate(zip(boxes, np.asarray(mirrored, bool))):
            x0, y0, x1, y1 = _grown(b, self.context, W, H)
            crop = image[y0:y1, x0:x1]  # colour conversions are per pixel: only the grown box is converted
            patch = cv2.resize(cv2.cvtColor(crop, cv2.COLOR_BGR2GRAY), self.patch, interpolation=cv2.INTER_AREA)
            if m:
                patch = np.ascontiguousarray(patch[:, ::-1])
            h = hog.compute(patch).ravel()
            outer = cv2.cvtColor(crop, cv2.COLOR_BGR2LAB).astype(np.float32)
            ix0, iy0 = int(max(x0, b[0])), int(max(y0, b[1]))
            ix1, iy1 = int(min(x1, b[0] + b[2])), int(min(y1, b[1] + b[3]))
            inner = outer[iy0 - y0:max(iy1, iy0 + 1) - y0, ix0 - x0:max(ix1, ix0 + 1) - x0]
            ring = np.ones(outer.shape[:2], np.uint8)
            ring[iy0 - y0:iy1 - y0, ix0 - x0:ix1 - x0] = 0
            m_in, s_in = cv2.meanStdDev(np.ascontiguousarray(inner))
            m_ring, s_ring = cv2.meanStdDev(outer, mask=ring) if ring.any() else (m_in, s_in)
            col = np.concatenate([m_in.ravel(), s_in.ravel(), m_ring.ravel(), s_ring.ravel()])
            # where the body's colour departs from the surround's, row by row and column by column
            dist = np.linalg.norm(cv2.resize(outer, self.patch, interpolation=cv2.INTER_AREA) - m_ring.ravel().astype(np.float32), axis=2)
            if m:
                dist = dist[:, ::-1]
            rows, cols = dist.mean(1), dist.reshape(self.patch[1], self.patch[0] // 4, 4).mean((0, 2))
            out[i] = np.concatenate([h, col, [np.log2(max(b[2], 1.0)), float(scores[i])], rows, cols])
        return out


@dataclass
class Verifier:
    """A trained verifier: ``spec``, the boosted trees ``model`` and the score ``threshold`` to keep a window."""

    spec: VerifierSpec
    model: object
    threshold: float = 0.0
    cascade_stages: int | None = None  # the cascade windows it was trained on: its first N stages (None: all) ...
    min_neighbors: int | None = None  # ... and the neighbours a window needed
    boxes: BoxRegressor | None = None  # body boxes from windows; None: the detector's fixed aspect
    target: str = "cascade"  # whose windows it looks at: "cascade" (merged windows) or "network" (its boxes)
    candidate_threshold: float | None = None  # network: the heat its candidate boxes start at
    source: str = field(default="", repr=False)

    @classmethod
    def load(cls, path: str | Path) -> Verifier:
        """A verifier model written by :meth:`save`; FileNotFoundError when missing, ValueError naming the file
        when it is a folder, empty, not FileStorage XML or not a verifier of this format."""
        from sarbot.victims.checks import first_line, input_file, quiet_opencv

        p = input_file(path, "verifier model", expected="a verifier model (OpenCV FileStorage XML from 'sarbot victims train-verifier')")
        with quiet_opencv():
            try:
                fs = cv2.FileStorage(str(p), cv2.FILE_STORAGE_READ)
            except (cv2.error, SystemError) as e:
                cause = e.__cause__ or e.__context__ or e
                raise ValueError(f"{p} is not readable OpenCV FileStorage XML ({first_line(cause)}); "
                                 "expected a verifier model from 'sarbot victims train-verifier'") from None
            try:
                v = cls._read(fs, p)
            except (AttributeError, TypeError, IndexError, cv2.error, SystemError) as e:
                raise ValueError(f"{p}: a malformed sarbot verifier model ({first_line(e)}); "
                                 "expected one written by 'sarbot victims train-verifier'") from None
            finally:
                fs.release()
            try:
                model = cv2.ml.Boost_load(str(p), "boost")
            except (cv2.error, SystemError) as e:
                raise ValueError(f"{p}: its boosted trees cannot be read ({first_line(e.__cause__ or e)}); "
                                 "expected a verifier model from 'sarbot victims train-verifier'") from None
        spec, threshold, stages, mn, boxes, target, cand = v
        if model is None or model.empty() or model.getVarCount() != spec.size:
            raise ValueError(f"{p}: boosted trees missing or for {0 if model is None else model.getVarCount()} features, "
                             f"expected {spec.size}")
        return cls(spec, model, threshold, stages if stages > 0 else None, mn if mn >= 0 else None, boxes, target, cand, str(p))

    @staticmethod
    def _read(fs, p: Path):
        if not fs.isOpened() or fs.getNode("sarbot_verifier_version").empty():
            raise ValueError(f"{p} is not a sarbot verifier model (no sarbot_verifier_version node); "
                             "expected one written by 'sarbot victims train-verifier'")
        version = int(fs.getNode("sarbot_verifier_version").real())
        if version != FORMAT_VERSION:
            raise ValueError(f"{p}: verifier format {version}, this sarbot reads {FORMAT_VERSION}")
        patch = fs.getNode("patch").mat()
        spec = VerifierSpec((int(patch.ravel()[0]), int(patch.ravel()[1])), float(fs.getNode("context").real()))
        threshold = float(fs.getNode("threshold").real())
        if not np.isfinite(threshold):
            raise ValueError(f"{p}: threshold {threshold}; expected a finite number")
        stages, mn = (int(fs.getNode(k).real()) if not fs.getNode(k).empty() else -1 for k in ("cascade_stages", "min_neighbors"))
        boxes = None
        if not fs.getNode("box_weights").empty():
            boxes = BoxRegressor(*(fs.getNode(k).mat().astype(np.float64) for k in ("box_mean", "box_scale", "box_weights")))
            boxes.mean, boxes.scale = boxes.mean.ravel(), boxes.scale.ravel()
            if boxes.weights.shape != (spec.size + 1, 4) or boxes.mean.shape != (spec.size,):
                raise ValueError(f"{p}: box regression weights {boxes.weights.shape}, expected {(spec.size + 1, 4)}")
        target = fs.getNode("target").string() if not fs.getNode("target").empty() else "cascade"
        cand = float(fs.getNode("candidate_threshold").real()) if not fs.getNode("candidate_threshold").empty() else None
        if target not in ("cascade", "network") or (target == "network" and not (cand is not None and 0 < cand < 1)):
            raise ValueError(f"{p}: target {target!r} (candidate threshold {cand}); expected 'cascade', or 'network' "
                             "with a candidate threshold in (0, 1)")
        return spec, threshold, stages, mn, boxes, target, cand

    def save(self, path: str | Path) -> None:
        """Write the model (FileStorage XML) atomically (a temporary .xml beside it, then a rename)."""
        from sarbot.victims.checks import atomic_path

        with atomic_path(path) as tmp:
            fs = cv2.FileStorage(str(tmp), cv2.FILE_STORAGE_WRITE)
            fs.write("sarbot_verifier_version", FORMAT_VERSION)
            fs.write("patch", np.array(self.spec.patch, np.int32))
            fs.write("context", float(self.spec.context))
            fs.write("threshold", float(self.threshold))
            fs.write("cascade_stages", int(self.cascade_stages or 0))
            fs.write("min_neighbors", -1 if self.min_neighbors is None else int(self.min_neighbors))
            fs.write("target", self.target)
            if self.candidate_threshold is not None:
                fs.write("candidate_threshold", float(self.candidate_threshold))
            if self.boxes is not None:
                for k in ("mean", "scale", "weights"):
                    fs.write(f"box_{k}", np.asarray(getattr(self.boxes, k), np.float64))
            self.model.write(fs, "boost")
            fs.release()

    def scores(self, image: np.ndarray, boxes, mirrored, neighbours) -> np.ndarray:
        """Boosted score (n,) per window; higher is more body-like. Keep where ≥ ``threshold``."""
        return self.scores_of(self.spec.features(image, boxes, mirrored, neighbours))

    def assess(self, image: np.ndarray, boxes, mirrored, neighbours) -> tuple[np.ndarray, np.ndarray | None]:
        """Scores (n,) and, with a box regression, the body boxes (n, 4: x, y, w, h px) of windows ``boxes``."""
        x = self.spec.features(image, boxes, mirrored, neighbours)
        if self.boxes is None or not len(x):
            return self.scores_of(x), None
        return self.scores_of(x), apply_box_targets(boxes, self.boxes.predict(x), mirrored)

    def scores_of(self, x: np.ndarray) -> np.ndarray:
        """Boosted score (n,) of feature rows ``x`` (n, ``spec.size``)."""
        x = np.asarray(x, np.float32).reshape(-1, self.spec.size)
        if len(x) == 0:
            return np.zeros(0, np.float32)
        _, s = self.model.predict(x, None, cv2.ml.DTREES_PREDICT_SUM)
        return s.ravel().astype(np.float32)


def train_verifier(x: np.ndarray, y: np.ndarray, spec: VerifierSpec, weak_count: int = 200, max_depth: int = 2,
                   threshold: float = 0.0) -> Verifier:
    """Gentle-AdaBoost trees on feature rows ``x`` (n, spec.size) with labels ``y`` (n,) 1 = body, 0 = not."""
    x = np.asarray(x, np.float32)
    y = np.asarray(y).astype(np.int32).ravel()
    if x.ndim != 2 or x.shape[1] != spec.size or len(x) != len(y):
        raise ValueError(f"verifier training needs (n, {spec.size}) features and n labels, got {x.shape} and {y.shape}")
    for label in (0, 1):
        if not np.any(y == label):
            raise ValueError(f"verifier training needs both classes; no samples labelled {label}")
    m = cv2.ml.Boost_create()
    m.setBoostType(cv2.ml.BOOST_GENTLE)
    m.setWeakCount(int(weak_count))
    m.setMaxDepth(int(max_depth))
    m.setUseSurrogates(False)
    m.setWeightTrimRate(0.95)
    m.train(cv2.ml.TrainData_create(x, cv2.ml.ROW_SAMPLE, y))
    return Verifier(spec, m, float(threshold))


def box_targets(windows: np.ndarray, bodies: np.ndarray, mirrored: np.ndarray) -> np.ndarray:
    """Regression targets (n, 4) from windows to body boxes (both (n, 4: x, y, w, h) px), in the
    head-left frame the features see: (Δcx/w, Δcy/h, log(bw/w), log(bh/h)), Δcx negated when mirrored."""
    w, b = np.asarray(windows, np.float64).reshape(-1, 4), np.asarray(bodies, np.float64).reshape(-1, 4)
    dx = (b[:, 0] + b[:, 2] / 2 - w[:, 0] - w[:, 2] / 2) / w[:, 2]
    dy = (b[:, 1] + b[:, 3] / 2 - w[:, 1] - w[:, 3] / 2) / w[:, 3]
    dx = np.where(np.asarray(mirrored, bool), -dx, dx)
    return np.stack([dx, dy, np.log(b[:, 2] / w[:, 2]), np.log(b[:, 3] / w[:, 3])], 1)


def apply_box_targets(windows: np.ndarray, t: np.ndarray, mirrored: np.ndarray) -> np.ndarray:
    """Body boxes (n, 4: x, y, w, h px, float) from windows and targets (the inverse of :func:`box_targets`)."""
    w, t = np.asarray(windows, np.float64).reshape(-1, 4), np.asarray(t, np.float64).reshape(-1, 4)
    dx = np.where(np.asarray(mirrored, bool), -t[:, 0], t[:, 0])
    bw, bh = w[:, 2] * np.exp(t[:, 2]), w[:, 3] * np.exp(t[:, 3])
    cx, cy = w[:, 0] + w[:, 2] / 2 + dx * w[:, 2], w[:, 1] + w[:, 3] / 2 + t[:, 1] * w[:, 3]
    return np.stack([cx - bw / 2, cy - bh / 2, bw, bh], 1)


@dataclass
class BoxRegressor:
    """Ridge regression from verifier features to :func:`box_targets` (R-CNN's box regression):
    features standardised by ``mean``/``scale`` (D,), ``weights`` (D + 1, 4) with the bias last."""

    mean: np.ndarray
    scale: np.ndarray
    weights: np.ndarray

    @classmethod
    def fit(cls, x: np.ndarray, t: np.ndarray, ridge: float = 10.0) -> BoxRegressor:
        x, t = np.asarray(x, np.float64), np.asarray(t, np.float64)
        if len(x) < 2 or len(x) != len(t):
            raise ValueError(f"box regression needs >= 2 rows of features and targets, got {x.shape} and {t.shape}")
        mean, scale = x.mean(0), x.std(0) + 1e-6
        z = np.hstack([(x - mean) / scale, np.ones((len(x), 1))])
        reg = ridge * np.eye(z.shape[1])
        reg[-1, -1] = 0.0  # the bias is not shrunk
        return cls(mean, scale, np.linalg.solve(z.T @ z + reg, z.T @ t))

    def predict(self, x: np.ndarray) -> np.ndarray:
        z = (np.asarray(x, np.float64) - self.mean) / self.scale
        return z @ self.weights[:-1] + self.weights[-1]


def network_windows(network, img: np.ndarray, prior, threshold: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The ``network`` stage's victim boxes (n, 4: x, y, w, h px) from heat ``threshold`` on, their heat (n,) and
    ``mirrored`` (n,) bool (head-right), on a BGR image; with a lying ``prior`` (a disparity map) lying boxes
    whose disparity does not make them body-wide are dropped, as in detection."""
    dets = network.candidates(img, prior, threshold)
    boxes = np.array([d.box for d in dets], np.float64).reshape(-1, 4)
    return boxes, np.array([d.score for d in dets], np.float64), np.array([d.kind == "head-right" for d in dets], bool)


def candidate_samples(source, ds, spec: VerifierSpec, size: tuple[int, int] = (640, 480), pos_iou: float = 0.5,
                      neg_iou: float = 0.3, priors_fn=None, classes: tuple[int, ...] | None = None,
                      network_threshold: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict]:
    """Features, labels and box targets of the merged windows a ``LyingCascade`` stage ``source`` (its
    verifier not applied) finds on YOLO dataset ``ds``, images resized to ``size`` as in evaluation;
    with ``network_threshold`` (``source`` a ``Network`` stage) the windows are instead the network's
    victim boxes from that heat on (:func:`network_windows`).

    A window's body box (``source.body_box``; the network's box itself) overlapping a labelled person with IoU ≥ ``pos_iou`` is a
    body (label 1); one overlapping every person with IoU < ``neg_iou`` is not (0); in between -1
    (not a sample for the classifier). Box targets (n, 4; :func:`box_targets`) are to the best-overlapping
    person where that IoU is ≥ ``neg_iou``, NaN elsewhere. With ``classes`` (class ids) only people of
    those classes make bodies and box targets; a window best matching another person is -1, no target.
    ``priors_fn(im, img)`` → search priors gives stereo-guided windows, as in evaluation.
    """
    from sarbot.victims.data import iou

    xs, ys, ts = [], [], []
    counts = {"images": 0, "bodies": 0, "not_bodies": 0, "unused": 0}
    for im in ds.images:
        img = cv2.imread(str(im.path), cv2.IMREAD_COLOR)
        if img is None:
            raise ValueError(f"cannot read image {im.path}")
        sx, sy = size[0] / img.shape[1], size[1] / img.shape[0]
        if (img.shape[1], img.shape[0]) != size:
            img = cv2.resize(img, size, interpolation=cv2.INTER_AREA)
        prior = priors_fn(im, img).lying if priors_fn else None
        if network_threshold is None:
            boxes, score, mirrored = source.windows(cv2.cvtColor(img, cv2.COLOR_BGR2GRAY), prior)
        else:
            boxes, score, mirrored = network_windows(source, img, prior, network_threshold)
        counts["images"] += 1
        if not len(boxes):
            continue
        gt = np.array([(b.x0 * sx, b.y0 * sy, b.w * sx, b.h * sy) for b in im.boxes]).reshape(-1, 4)
        body = np.array([source.body_box(b) for b in boxes]) if network_threshold is None else boxes
        m = iou(body, gt) if len(gt) else np.zeros((len(body), 1))
        best = m.max(1)
        wanted = np.ones(len(gt), bool) if classes is None else np.isin([b.cls for b in im.boxes], classes)
        wanted = wanted[m.argmax(1)] if len(gt) else np.zeros(len(body), bool)
        label = np.where((best >= pos_iou) & wanted, 1, np.where(best < neg_iou, 0, -1))
        t = np.full((len(boxes), 4), np.nan)
        near = (best >= neg_iou) & wanted  # the box regression learns the named classes' boxes only
        if near.any():
            t[near] = box_targets(boxes[near], gt[m[near].argmax(1)], mirrored[near])
        counts["bodies"] += int(np.sum(label == 1))
        counts["not_bodies"] += int(np.sum(label == 0))
        counts["unused"] += int(np.sum(label < 0))
        xs.append(spec.features(img, boxes, mirrored, score))
        ys.append(label)
        ts.append(t)
    x = np.concatenate(xs) if xs else np.zeros((0, spec.size), np.float32)
    y = np.concatenate(ys) if ys else np.zeros(0, np.int32)
    t = np.concatenate(ts) if ts else np.zeros((0, 4))
    return x, y, t, counts


def kept_at(scores: np.ndarray, labels: np.ndarray, threshold: float) -> dict:
    """Shares of bodies (label 1) and non-bodies (0) whose score reaches ``threshold``."""
    scores, labels = np.asarray(scores), np.asarray(labels)
    pos, neg = scores[labels == 1], scores[labels == 0]
    return {"bodies_kept": round(float(np.mean(pos >= threshold)), 4) if len(pos) else None,
            "not_bodies_kept": round(float(np.mean(neg >= threshold)), 4) if len(neg) else None,
            "bodies": len(pos), "not_bodies": len(neg)}


def threshold_keeping(scores: np.ndarray, labels: np.ndarray, keep: float) -> tuple[float, dict]:
    """The highest threshold that keeps a fraction ≥ ``keep`` of the bodies (label 1) among ``scores``,
    with what it keeps (:func:`kept_at`)."""
    if not 0.0 < keep <= 1.0:
        raise ValueError(f"keep must be in (0, 1], got {keep}")
    pos = np.sort(np.asarray(scores)[np.asarray(labels) == 1])
    if not len(pos):
        raise ValueError("no body windows to choose a threshold on")
    t = float(pos[int(np.floor((1.0 - keep) * len(pos) + 1e-9))])  # 1e-9: (1 - 0.8) * 10 is 1.999…
    return t, kept_at(scores, labels, t)
