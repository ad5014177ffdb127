"""The network's second stage (beyond the chapter): a small CNN that looks again at each candidate box
at full resolution, says what is in it and where the body's box lies.

The centre-point network (:mod:`sarbot.victims.learned.cnn`) sees the frame halved: a body 30 m away is
4 px high to it, so it finds the body but places the box loosely (a quarter of its boxes on
lying bodies overlap the body by less than IoU 0.5 on the choice drives). This head, in the
manner of a two-stage detector's box head (Girshick 2015, "Fast R-CNN"), takes a crop of the
640 × 480 frame around each candidate (:func:`crop_rects`: centred on the box,
:data:`CONTEXT` × its width, at least twice its height, resized to :data:`CROP`) and
predicts the class of what it sees (:data:`CLASSES`, background first) and the body's box
as the crop-normalised corners (x0, y0, x1, y1) ∈ [0, 1].

Training (:func:`collect` samples, :func:`train`) needs PyTorch (the ``train`` extra) and
writes ONNX with a ``.json`` beside it (classes, crop, threshold, passes); :class:`RoiHead` runs it
with ONNX Runtime, looking ``passes`` times, each time at the box it placed before. Images BGR, origin top-left; boxes (x, y, w, h) in image px.
"""

from __future__ import annotations

import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from sarbot.victims.learned.settings import TrainSettings as _Settings

CLASSES = ("background", "head-left", "head-right", "other-pose", "standing")
VICTIM = (1, 2, 3)  # the classes that are victims (a person on the ground)
FLIP = np.array([0, 2, 1, 3, 4])  # a mirrored head-left body lies head-right
CROP = (64, 32)  # the head's input (width, height) px
CONTEXT = 1.8  # crop width = CONTEXT · max(box width, 2 · box height / ASPECT)
MIN_CROP_W = 40.0  # px: no crop narrower (a tiny candidate still shows its surroundings)
FORMAT = 1
GREY = 110  # the border outside the frame


def crop_rects(boxes: np.ndarray) -> np.ndarray:
    """Crops (x0, y0, w, h) float64 (N, 4) in image px for candidate boxes (N, 4) (x, y, w, h):
    centred on each box, :data:`CROP`'s aspect, wide enough for the box's width and height with
    :data:`CONTEXT` around (a loosely placed box may be half the body's size)."""
    b = np.asarray(boxes, np.float64).reshape(-1, 4)
    aspect = CROP[0] / CROP[1]
    cw = np.maximum(CONTEXT * np.maximum(b[:, 2], aspect * b[:, 3]), MIN_CROP_W)
    ch = cw / aspect
    cx, cy = b[:, 0] + b[:, 2] / 2, b[:, 1] + b[:, 3] / 2
    return np.stack([cx - cw / 2, cy - ch / 2, cw, ch], axis=1)


def crops(image: np.ndarray, rects: np.ndarray) -> np.ndarray:
    """The crops (N, CROP h, CROP w, 3) uint8 of a BGR image (same channel order), each ``rects`` row
    (x0, y0, w, h) resized to :data:`CROP` (area-averaged when shrinking; grey outside the frame)."""
    if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
        raise ValueError(f"need a uint8 BGR image (H, W, 3), got {image.dtype} {image.shape}")
    out = np.empty((len(rects), CROP[1], CROP[0], 3), np.uint8)
    for i, (x0, y0, w, h) in enumerate(np.asarray(rects, np.float64).reshape(-1, 4)):
        s = CROP[0] / w
        if s < 0.7:  # shrinking a lot: blur first, as INTER_AREA would (warpAffine has no area mode)
            k = int(2 * round(0.5 / s) + 1)
            x, y = int(max(0, math.floor(x0))), int(max(0, math.floor(y0)))
            X, Y = int(min(image.shape[1], math.ceil(x0 + w))), int(min(image.shape[0], math.ceil(y0 + h)))
            src = cv2.blur(image[y:Y, x:X], (k, k)) if X > x and Y > y else image[:1, :1] * 0 + GREY
            ox, oy = x0 - x, y0 - y
        else:
            src, ox, oy = image, x0, y0
        M = np.float32([[s, 0, -ox * s], [0, CROP[1] / h, -oy * CROP[1] / h]])
        out[i] = cv2.warpAffine(src, M, CROP, flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT,
                                borderValue=(GREY, GREY, GREY))
    return out


def encode(boxes: np.ndarray, rects: np.ndarray) -> np.ndarray:
    """Boxes (N, 4) (x, y, w, h) as corners (x0, y0, x1, y1) normalised to their crops (N, 4)."""
    b, r = np.asarray(boxes, np.float64).reshape(-1, 4), np.asarray(rects, np.float64).reshape(-1, 4)
    return np.stack([(b[:, 0] - r[:, 0]) / r[:, 2], (b[:, 1] - r[:, 1]) / r[:, 3],
                     (b[:, 0] + b[:, 2] - r[:, 0]) / r[:, 2], (b[:, 1] + b[:, 3] - r[:, 1]) / r[:, 3]], axis=1)


def decode(corners: np.ndarray, rects: np.ndarray) -> np.ndarray:
    """Crop-normalised corners (N, 4) back to boxes (N, 4) (x, y, w, h) in image px (inverse of :func:`encode`)."""
    c, r = np.asarray(corners, np.float64).reshape(-1, 4), np.asarray(rects, np.float64).reshape(-1, 4)
    x0, y0 = r[:, 0] + c[:, 0] * r[:, 2], r[:, 1] + c[:, 1] * r[:, 3]
    x1, y1 = r[:, 0] + np.maximum(c[:, 2], c[:, 0]) * r[:, 2], r[:, 1] + np.maximum(c[:, 3], c[:, 1]) * r[:, 3]
    return np.stack([x0, y0, x1 - x0, y1 - y0], axis=1)


# ---------------------------------------------------------------- training samples


@dataclass
class Samples:
    """Training crops: ``x`` (N, CROP h, CROP w, 3) uint8 BGR, ``cls`` (N,) int64 (index into
    :data:`CLASSES`, −1 = no class loss: overlapping a person too little to say), ``target``
    (N, 4) float32 crop-normalised corners and ``has_box`` (N,) bool (a person's box to regress)."""

    x: np.ndarray
    cls: np.ndarray
    target: np.ndarray
    has_box: np.ndarray

    def __len__(self) -> int:
        return len(self.cls)

    def save(self, path: Path, info: dict | None = None) -> None:
        """Write an NPZ atomically, with ``info`` (what the crops were made from) inside."""
        from sarbot.victims.checks import atomic_path

        with atomic_path(path) as tmp, open(tmp, "wb") as fp:  # a file object: NumPy adds no .npz to the name
            np.savez(fp, x=self.x, cls=self.cls, target=self.target, has_box=self.has_box,
                     info=json.dumps(info or {}, sort_keys=True))

    @classmethod
    def load(cls, path: Path, info: dict | None = None) -> "Samples":
        """Read :meth:`save`'s NPZ; with ``info``, one made from anything else is an error that says so
        (as is a file that is no such NPZ)."""
        from sarbot.victims.checks import load_npz

        z = load_npz(path, ("x", "cls", "target", "has_box", "info"))
        try:
            made_of = json.loads(str(z["info"]))
        except json.JSONDecodeError:
            raise ValueError(f"--samples {path}: not a samples file of this command (its info is not JSON); "
                             "expected an NPZ this command wrote, or a new file name") from None
        if info is not None and made_of != json.loads(json.dumps(info, sort_keys=True)):
            raise ValueError(f"{path} holds crops of {str(z['info'])}, not of {json.dumps(info, sort_keys=True)}; "
                             "delete it or name another cache")
        return cls(z["x"], z["cls"], z["target"], z["has_box"])

    @classmethod
    def concat(cls, parts: list["Samples"]) -> "Samples":
        return cls(*(np.concatenate([getattr(p, k) for p in parts]) for k in ("x", "cls", "target", "has_box")))


def label(cands: np.ndarray, gt: np.ndarray, gt_cls: np.ndarray, positive_iou: float = 0.3,
          background_iou: float = 0.15) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Labels of candidate boxes (N, 4) against a frame's people ``gt`` (M, 4) (x, y, w, h) of classes
    ``gt_cls`` (M,) (indices into :data:`CLASSES`): (class (N,), index of the matched person (N,), −1
    none). IoU ≥ ``positive_iou`` takes the person's class; below ``background_iou`` with everyone is
    background; in between −1 (no class loss, the box still regressed)."""
    from sarbot.victims.data import iou

    n = len(cands)
    if n == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    if len(gt) == 0:
        return np.zeros(n, np.int64), np.full(n, -1, np.int64)
    m = iou(np.asarray(cands, np.float64), np.asarray(gt, np.float64))
    j = m.argmax(axis=1)
    best = m[np.arange(n), j]
    cls = np.where(best >= positive_iou, np.asarray(gt_cls)[j], np.where(best < background_iou, 0, -1))
    return cls.astype(np.int64), np.where(best >= background_iou, j, -1).astype(np.int64)


def with_hard_negatives(s: Samples, victim_p: np.ndarray, threshold: float, copies: int) -> tuple[Samples, int]:
    """Bootstrapping, as each stage of a Viola–Jones cascade trains on the false positives of the ones
    before: the background crops an earlier head takes for a victim (``victim_p`` (N,), its victim
    probability of each crop, ≥ ``threshold``) listed ``copies`` more times, after the others.
    Returns (samples, the number of such crops)."""
    victim_p = np.asarray(victim_p, np.float64).reshape(-1)
    if len(victim_p) != len(s):
        raise ValueError(f"need one victim probability per crop ({len(s)}), got {len(victim_p)}")
    if copies < 0:
        raise ValueError(f"copies must be >= 0, got {copies}")
    hard = np.flatnonzero((s.cls == 0) & (victim_p >= threshold))
    idx = np.concatenate([np.arange(len(s)), np.repeat(hard, copies)])
    return Samples(s.x[idx], s.cls[idx], s.target[idx], s.has_box[idx]), len(hard)


def jittered(gt: np.ndarray, rng: np.random.Generator, n: int, shift: float = 0.15, log_scale: float = 0.3) -> np.ndarray:
    """``n`` loosely placed copies (n·M, 4) of each box (M, 4) (x, y, w, h): the centre moved by
    ``shift`` × the box's size and each side scaled by exp(N(0, ``log_scale``)) — as the network places them."""
    g = np.repeat(np.asarray(gt, np.float64).reshape(-1, 4), n, axis=0)
    cx = g[:, 0] + g[:, 2] / 2 + rng.normal(0, shift, len(g)) * g[:, 2]
    cy = g[:, 1] + g[:, 3] / 2 + rng.normal(0, shift, len(g)) * g[:, 3]
    w, h = g[:, 2] * np.exp(rng.normal(0, log_scale, len(g))), g[:, 3] * np.exp(rng.normal(0, log_scale, len(g)))
    return np.stack([cx - w / 2, cy - h / 2, w, h], axis=1)


def random_boxes(rng: np.random.Generator, n: int, size: tuple[int, int] = (640, 480)) -> np.ndarray:
    """``n`` boxes (n, 4) (x, y, w, h) of a body's shapes (20–200 px wide, 1–6 times as wide as high)
    anywhere below the top fifth of a ``size`` (w, h) image: background to learn from."""
    w = np.exp(rng.uniform(np.log(20), np.log(200), n))
    h = w / rng.uniform(1, 6, n)
    x = rng.uniform(-0.1, 1, n) * size[0] - w / 2
    y = rng.uniform(0.2, 1, n) * size[1] - h / 2
    return np.stack([x, y, w, h], axis=1)


def collect(roots: list[Path], network, threshold: float = 0.1, jitter: int = 3, background: int = 3, seed: int = 0,
            every: int = 1, log=sys.stderr) -> Samples:
    """Training crops from YOLO datasets with the sim's classes: the network's victim candidates from heat
    ``threshold`` on (what the head will look at; its misplaced boxes and false finds), ``jitter``
    loosely placed copies of each labelled person's box and ``background`` random boxes per frame
    (:func:`random_boxes`; labelled by overlap like the rest). ``network``: a
    :class:`~sarbot.victims.learned.cnn.CnnDetector`. Frames are used at 640 × 480."""
    from sarbot.victims.formats import load_dataset

    rng = np.random.default_rng(seed)
    parts = []
    t0 = time.perf_counter()
    for k, root in enumerate(roots):
        ds = load_dataset(root)
        names = ds.classes or list(CLASSES[1:])
        unknown = [n for n in names if n not in CLASSES[1:]]
        if unknown:
            raise ValueError(f"{root}: classes {unknown} are not the sim's classes {list(CLASSES[1:])}")
        remap = np.array([CLASSES.index(n) for n in names])
        xs, cl, tg, hb = [], [], [], []
        for im in ds.images[::every]:
            img = cv2.imread(str(im.path), cv2.IMREAD_COLOR)
            if img is None:
                raise ValueError(f"cannot read image {im.path}")
            sx, sy = 640 / img.shape[1], 480 / img.shape[0]
            if img.shape[:2] != (480, 640):
                img = cv2.resize(img, (640, 480), interpolation=cv2.INTER_AREA)
            gt = np.array([(b.x0 * sx, b.y0 * sy, b.w * sx, b.h * sy) for b in im.boxes], np.float64).reshape(-1, 4)
            gcls = remap[[b.cls for b in im.boxes]] if im.boxes else np.zeros(0, np.int64)
            cands = [d.box for d in network.detect(img, threshold) if d.kind != "standing"]
            boxes = np.concatenate([np.asarray(cands, np.float64).reshape(-1, 4), jittered(gt, rng, jitter), random_boxes(rng, background)])
            boxes = boxes[(boxes[:, 2] >= 4) & (boxes[:, 3] >= 2)]
            c, j = label(boxes, gt, gcls)
            rects = crop_rects(boxes)
            xs.append(crops(img, rects))
            cl.append(c)
            t = np.zeros((len(boxes), 4), np.float32)
            if (j >= 0).any():
                t[j >= 0] = encode(gt[j[j >= 0]], rects[j >= 0])
            tg.append(t)
            hb.append(j >= 0)
        parts.append(Samples(np.concatenate(xs), np.concatenate(cl), np.concatenate(tg), np.concatenate(hb)))
        if log:
            n = sum(len(p) for p in parts)
            print(f"collected {root} ({k + 1}/{len(roots)}): {n} crops so far, {time.perf_counter() - t0:.0f} s",
                  file=log, flush=True)
    return Samples.concat(parts)


# ---------------------------------------------------------------- the head (PyTorch, training only)


def build_head(width: int = 16):
    """Input (N, 3, CROP h, CROP w) RGB in [0, 1]; outputs class logits (N, len(CLASSES)) and corners (N, 4)."""
    import torch
    from torch import nn

    def block(cin, cout):
        return [nn.Conv2d(cin, cout, 3, 1, 1, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True)]

    w = width
    feats = nn.Sequential(*block(3, w), nn.MaxPool2d(2), *block(w, 2 * w), *block(2 * w, 2 * w), nn.MaxPool2d(2),
                          *block(2 * w, 4 * w), *block(4 * w, 4 * w), nn.MaxPool2d(2), *block(4 * w, 4 * w), nn.Flatten())
    n_flat = 4 * w * (CROP[0] // 8) * (CROP[1] // 8)

    class Head(nn.Module):
        def __init__(self):
            super().__init__()
            self.feats = feats
            self.fc = nn.Sequential(nn.Linear(n_flat, 128), nn.ReLU(inplace=True))
            self.cls = nn.Linear(128, len(CLASSES))
            self.box = nn.Linear(128, 4)
            # corners start at the candidate's own box (the crop's centre, 1 / CONTEXT of its width)
            m = (1 - 1 / CONTEXT) / 2
            self.register_buffer("prior", torch.tensor([m, m, 1 - m, 1 - m]))

        def forward(self, x):
            f = self.fc(self.feats(x))
            return self.cls(f), self.box(f) + self.prior

    return Head()


@dataclass
class TrainSettings(_Settings):
    """The head trainer's settings (:class:`sarbot.victims.learned.settings.TrainSettings`)."""

    epochs: int = 12
    batch: int = 256
    lr: float = 3e-3
    width: int = 16
    box_weight: float = 5.0  # the box loss (L1 of corners) against the class loss


def _batch(s: Samples, ids: np.ndarray, rng: np.random.Generator | None):
    """Tensors of samples ``ids``: with ``rng`` half mirrored (classes and corners too), brightness/contrast jittered."""
    import torch

    x = s.x[ids][..., ::-1].astype(np.float32)  # BGR → RGB, as blobFromImages(swapRB=True)
    cls, tg = s.cls[ids].copy(), s.target[ids].copy()
    if rng is not None:
        flip = rng.random(len(ids)) < 0.5
        x[flip] = x[flip, :, ::-1]
        cls[flip & (cls >= 0)] = FLIP[cls[flip & (cls >= 0)]]
        tg[flip] = np.stack([1 - tg[flip, 2], tg[flip, 1], 1 - tg[flip, 0], tg[flip, 3]], axis=1)
        x = (x - 128) * rng.uniform(0.75, 1.25, (len(ids), 1, 1, 1)) + 128 + rng.uniform(-25, 25, (len(ids), 1, 1, 1))
        x = np.clip(x, 0, 255)
    t = torch.from_numpy
    return (t(np.ascontiguousarray(x.transpose(0, 3, 1, 2)) / 255.0).float(), t(cls), t(tg), t(s.has_box[ids]))


def train(samples: Samples, out: Path, settings: TrainSettings, val: Samples | None = None, log=sys.stderr,
          info: dict | None = None) -> dict:
    """Train the head on ``samples`` and write ``out`` (ONNX) and its ``.json`` (``info`` added). Progress
    per epoch (class and box loss, validation loss and accuracy, time) goes to ``log``."""
    import torch
    from torch import nn

    if len(samples) == 0:
        raise ValueError("no training samples")
    torch.manual_seed(settings.seed)
    torch.set_num_threads(settings.threads)
    rng = np.random.default_rng(settings.seed)
    net = build_head(settings.width)
    opt = torch.optim.AdamW(net.parameters(), lr=settings.lr, weight_decay=1e-4)
    steps = math.ceil(len(samples) / settings.batch)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, settings.lr, total_steps=settings.epochs * steps, pct_start=0.15)
    ce = nn.CrossEntropyLoss(ignore_index=-1)

    def losses(batch):
        x, cls, tg, hb = batch
        logits, corners = net(x)
        l_cls = ce(logits, cls) if (cls >= 0).any() else logits.sum() * 0
        l_box = (torch.abs(corners - tg).sum(1) * hb).sum() / hb.sum().clamp(min=1)
        return l_cls, l_box, logits

    history = []
    for epoch in range(settings.epochs):
        t0 = time.perf_counter()
        net.train()
        order = rng.permutation(len(samples))
        tot = np.zeros(2)
        for s in range(steps):
            lc, lb, _ = losses(_batch(samples, order[s * settings.batch:(s + 1) * settings.batch], rng))
            loss = lc + settings.box_weight * lb
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            tot += [lc.item(), lb.item()]
            if log and (s + 1) % 100 == 0:
                el = time.perf_counter() - t0
                print(f"  epoch {epoch + 1} step {s + 1}/{steps}: class {tot[0] / (s + 1):.3f} box {tot[1] / (s + 1):.3f}, "
                      f"{el / (s + 1) * (steps - s - 1):.0f} s left in the epoch", file=log, flush=True)
        rec = {"epoch": epoch + 1, "cls": round(tot[0] / steps, 4), "box": round(tot[1] / steps, 4)}
        if val is not None and len(val):
            net.eval()
            vt, right, n, nb = np.zeros(2), 0, 0, 0
            with torch.no_grad():
                for s in range(0, len(val), 1024):
                    b = _batch(val, np.arange(s, min(len(val), s + 1024)), None)
                    lc, lb, logits = losses(b)
                    vt += [lc.item(), lb.item()]
                    nb += 1
                    ok = b[1] >= 0
                    right += int((logits.argmax(1)[ok] == b[1][ok]).sum())
                    n += int(ok.sum())
            rec.update({"val_cls": round(vt[0] / nb, 4), "val_box": round(vt[1] / nb, 4), "val_accuracy": round(right / max(1, n), 4)})
        rec["seconds"] = round(time.perf_counter() - t0, 1)
        history.append(rec)
        if log:
            print(f"epoch {epoch + 1}/{settings.epochs}: " + ", ".join(f"{k} {v}" for k, v in rec.items() if k != "epoch"),
                  file=log, flush=True)
    export_onnx(net, out, {"history": history, "settings": settings.__dict__, "train_samples": len(samples), **(info or {})})
    return {"out": str(out), "epochs": settings.epochs, "history": history,
            "seconds": round(sum(h["seconds"] for h in history), 1)}


def export_onnx(net, out: Path, info: dict) -> None:
    """Write the head as ONNX (input ``crops`` N × 3 × CROP h × CROP w, any N) and ``out.json`` beside it, atomically."""
    import torch

    from sarbot.victims.learned.onnx_model import write_model

    meta = {"format": FORMAT, "classes": list(CLASSES), "crop": list(CROP), "context": CONTEXT, "min_crop_w": MIN_CROP_W,
            "threshold": 0.5, **info}
    write_model(net, torch.zeros(2, 3, CROP[1], CROP[0]), out, ["crops"], ["logits", "corners"], meta,
                {"crops": {0: "n"}, "logits": {0: "n"}, "corners": {0: "n"}})


# ---------------------------------------------------------------- running it (ONNX Runtime, no PyTorch)


@dataclass
class RoiHead:
    """The exported head, run with ONNX Runtime. ``threshold``: the victim probability a refined
    box needs; ``candidate_threshold``: the network heat the boxes it looks at start at; ``passes``:
    how often the head looks, each time at the box it placed the time before (iterative refinement,
    as a cascaded box head; the score is the mean over the looks). None: the model's own, from its
    ``.json`` (1 pass if it names none)."""

    path: str | Path
    threshold: float | None = None
    candidate_threshold: float | None = None
    nms_iou: float = 0.5
    passes: int | None = None
    meta: dict = field(default_factory=dict, repr=False)
    _net: object = field(default=None, repr=False)

    def __post_init__(self) -> None:
        from sarbot.victims.learned.onnx_model import read_model

        self.meta, self._net = read_model(self.path, "box head", {"format": FORMAT, "classes": list(CLASSES), "crop": list(CROP),
                                                                  "context": CONTEXT, "min_crop_w": MIN_CROP_W},
                                      inputs=["crops"], outputs=["logits", "corners"])
        side = Path(self.path).with_suffix(".json")
        try:
            if self.threshold is None:
                self.threshold = float(self.meta.get("threshold", 0.5))
            if self.candidate_threshold is None:
                self.candidate_threshold = float(self.meta.get("candidate_threshold", 0.3))
            if self.passes is None:
                p = self.meta.get("passes", 1)
                self.passes = int(p) if isinstance(p, (int, float)) and float(p).is_integer() else p
        except (TypeError, ValueError):
            raise ValueError(f"{side}: threshold {self.meta.get('threshold')!r}, candidate_threshold "
                             f"{self.meta.get('candidate_threshold')!r}; expected numbers in (0, 1)") from None
        for name in ("threshold", "candidate_threshold"):
            if not 0 < getattr(self, name) < 1:
                raise ValueError(f"box head {name} must be in (0, 1), got {getattr(self, name)} ({side})")
        if not (isinstance(self.passes, int) and 1 <= self.passes <= 4):
            raise ValueError(f"box head passes must be an integer in 1..4, got {self.passes!r}")

    def assess(self, image: np.ndarray, boxes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Class probabilities (N, len(CLASSES)) and refined boxes (N, 4) (x, y, w, h, image px, not
        clipped) for candidate boxes (N, 4) in a BGR image."""
        b = np.asarray(boxes, np.float64).reshape(-1, 4)
        if len(b) == 0:
            return np.zeros((0, len(CLASSES))), np.zeros((0, 4))
        rects = crop_rects(b)
        p, corners = self._run(crops(image, rects))
        return p, decode(corners, rects)

    def _run(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Class probabilities (N, len(CLASSES)) and crop-normalised corners (N, 4) of cut crops (N, CROP h, CROP w, 3)."""
        blob = cv2.dnn.blobFromImages(list(x), 1 / 255.0, CROP, swapRB=True, crop=False)
        logits, corners = self._net.run(["logits", "corners"], blob)
        z = np.exp(logits - logits.max(axis=1, keepdims=True))
        return z / z.sum(axis=1, keepdims=True), corners

    def classify_crops(self, x: np.ndarray, batch: int = 4096) -> np.ndarray:
        """Class probabilities (N, len(CLASSES)) of crops already cut (N, CROP h, CROP w, 3) uint8 BGR
        (:attr:`Samples.x`), one look each, ``batch`` at a time."""
        out = [np.zeros((0, len(CLASSES)))] + [self._run(x[i:i + batch])[0] for i in range(0, len(x), batch)]
        return np.concatenate(out)

    def looks(self, image: np.ndarray, boxes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`assess` :attr:`passes` times, each at the boxes the look before placed: class
        probabilities (N, len(CLASSES)) averaged over the looks and the last look's boxes (N, 4).
        A box that cannot reach :attr:`threshold` any more (even if every later look were sure) is
        not looked at again; its probabilities stay the mean so far, below the threshold."""
        p, b = self.assess(image, boxes)
        total, n = p.copy(), np.ones(len(p))
        for k in range(1, self.passes):
            best_possible = (total[:, list(VICTIM)].sum(axis=1) + (self.passes - k)) / self.passes
            again = np.flatnonzero(best_possible >= self.threshold)
            if len(again) == 0:
                break
            q, b[again] = self.assess(image, b[again])
            total[again] += q
            n[again] += 1
        return total / n[:, None], b

    def refine(self, image: np.ndarray, candidates: list) -> list:
        """The victims among ``candidates`` (:class:`~sarbot.msgs.Detection` s: the network's
        from :attr:`candidate_threshold` on, the cascade's), each seen :attr:`passes` times (:meth:`looks`):
        its kind (the likeliest victim class), its refined box clipped to the image and its score, the
        victim probability; kept from
        :attr:`threshold` on; refined boxes overlapping more than :attr:`nms_iou` keep the likeliest
        (two candidates on one body end on one box). Best first."""
        from sarbot.msgs import Detection

        cands = list(candidates)
        if not cands:
            return []
        p, boxes = self.looks(image, np.array([d.box for d in cands], np.float64))
        victim = p[:, list(VICTIM)].sum(axis=1)
        kind = np.asarray(VICTIM)[p[:, list(VICTIM)].argmax(axis=1)]
        H, W = image.shape[:2]
        x0, y0 = np.clip(boxes[:, 0], 0, W), np.clip(boxes[:, 1], 0, H)
        x1, y1 = np.clip(boxes[:, 0] + boxes[:, 2], 0, W), np.clip(boxes[:, 1] + boxes[:, 3], 0, H)
        ok = (victim >= self.threshold) & (x1 - x0 >= 2) & (y1 - y0 >= 2)
        idx = np.flatnonzero(ok)
        if len(idx) == 0:
            return []
        rects = np.stack([x0, y0, x1 - x0, y1 - y0], axis=1)[idx]
        keep = np.asarray(cv2.dnn.NMSBoxes(rects.tolist(), victim[idx].tolist(), float(self.threshold), float(self.nms_iou)), int).reshape(-1)
        out = []
        for i in sorted(keep, key=lambda i: -victim[idx[i]]):
            x, y, w, h = (int(round(v)) for v in rects[i])
            out.append(Detection(CLASSES[kind[idx[i]]], x, y, w, h, float(victim[idx[i]])))
        return out
