"""A small centre-point CNN for people on the ground (beyond the chapter): training, ONNX, detection.

The Haar cascade sees grey levels in a 40 × 12 window; bodies in green clothes on
grass, behind a tree or with the arms stretched ahead give it no window at all.
This network looks at colour and context over the whole frame at once: a
CenterNet-style head (Zhou et al. 2019, "Objects as Points") predicts, on a grid
of stride :data:`STRIDE` over the network input, a heat map per class (the
chance that a box of that class is centred in the cell), the box's log width and
height and the centre's offset inside the cell.

Classes (the sim's export classes, :data:`CLASSES`): head-left and head-right
lying bodies, other poses (curled, sitting, on the side) and standing people;
their detection kinds are head-left, head-right, other-pose and standing (a person on
their feet: a responder or a walking survivor, not reported as a victim by the tracker).

Training uses PyTorch (the ``train`` extra) and writes ONNX; detection reads the
ONNX file with ONNX Runtime, so a robot needs no PyTorch. Beside
``MODEL.onnx`` lies ``MODEL.json`` with the classes, input size and stride.

Images: BGR, origin top-left; the network input is the frame resized to
:data:`INPUT_SIZE` (width, height) px, RGB, scaled to [0, 1]; boxes (x, y, w, h)
are in the caller's image pixels.
"""

from __future__ import annotations

import math
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from sarbot.msgs import Detection
from sarbot.victims.learned.settings import TrainSettings as _Settings

CLASSES = ("head-left", "head-right", "other-pose", "standing")
KINDS = {"head-left": "head-left", "head-right": "head-right", "other-pose": "other-pose", "standing": "standing"}
FLIP_CLASS = {0: 1, 1: 0, 2: 2, 3: 3}  # a mirrored head-left body lies head-right
INPUT_SIZE = (320, 240)  # network input (width, height) px: the 640 × 480 frame halved
STRIDE = 4  # output cell size in input px
FORMAT = 1


# ---------------------------------------------------------------- data and targets


def load_frames(roots: list[Path], every: int = 1, min_box_px: float = 6.0, log=None):
    """Frames of YOLO datasets with the sim's classes, resized to :data:`INPUT_SIZE`.

    Returns (images uint8 (N, H, W, 3) RGB, boxes: list of (M, 5) float32 arrays
    [class, x0, y0, x1, y1] in input px). Boxes narrower or lower than ``min_box_px``
    input px are dropped (too small to learn). Classes are mapped by name, so a
    dataset whose classes.txt orders them differently is read right; a dataset
    without one of :data:`CLASSES` in its classes.txt is an error."""
    from sarbot.victims.formats import load_dataset

    W, H = INPUT_SIZE
    imgs, boxes = [], []
    for k, root in enumerate(roots):
        ds = load_dataset(root)
        names = ds.classes or list(CLASSES)
        unknown = [n for n in names if n not in CLASSES]
        if unknown:
            raise ValueError(f"{root}: classes {unknown} are not the sim's classes {list(CLASSES)}")
        remap = [CLASSES.index(n) for n in names]
        for im in ds.images[::every]:
            img = cv2.imread(str(im.path), cv2.IMREAD_COLOR)
            if img is None:
                raise ValueError(f"cannot read image {im.path}")
            sx, sy = W / img.shape[1], H / img.shape[0]
            imgs.append(cv2.cvtColor(cv2.resize(img, (W, H), interpolation=cv2.INTER_AREA), cv2.COLOR_BGR2RGB))
            b = np.array([[remap[x.cls], x.x0 * sx, x.y0 * sy, x.x1 * sx, x.y1 * sy] for x in im.boxes
                          if (x.x1 - x.x0) * sx >= min_box_px and (x.y1 - x.y0) * sy >= min_box_px * 0.5],
                         np.float32).reshape(-1, 5)
            boxes.append(b)
        if log:
            print(f"read {root} ({k + 1}/{len(roots)}): {len(imgs)} frames so far", file=log, flush=True)
    return np.stack(imgs), boxes


def make_targets(boxes: np.ndarray, grid: tuple[int, int], n_classes: int = len(CLASSES)):
    """CenterNet targets for one image's boxes [(class, x0, y0, x1, y1)] in input px.

    Returns heat (C, gh, gw) float32 (an elliptic Gaussian per box, σ = size/6 per axis,
    TTFNet-style so wide bodies get wide blobs), and for the box centres: index
    (K,) int64 into gh·gw, size (K, 2) log(w, h / STRIDE), offset (K, 2) in cells."""
    gw, gh = grid
    heat = np.zeros((n_classes, gh, gw), np.float32)
    idx, size, off = [], [], []
    ys, xs = np.mgrid[0:gh, 0:gw].astype(np.float32)
    for c, x0, y0, x1, y1 in boxes:
        w, h = (x1 - x0) / STRIDE, (y1 - y0) / STRIDE
        cx, cy = (x0 + x1) / 2 / STRIDE, (y0 + y1) / 2 / STRIDE
        ix, iy = int(min(gw - 1, max(0, cx))), int(min(gh - 1, max(0, cy)))
        sx, sy = max(w / 6, 0.5), max(h / 6, 0.5)
        g = np.exp(-((xs - ix) ** 2 / (2 * sx * sx) + (ys - iy) ** 2 / (2 * sy * sy)))
        heat[int(c)] = np.maximum(heat[int(c)], g)
        idx.append(iy * gw + ix)
        size.append((math.log(max(w, 0.25)), math.log(max(h, 0.25))))
        off.append((cx - ix, cy - iy))
    return (heat, np.asarray(idx, np.int64), np.asarray(size, np.float32).reshape(-1, 2),
            np.asarray(off, np.float32).reshape(-1, 2))


def _augment(img: np.ndarray, boxes: np.ndarray, rng: np.random.Generator, zoom: tuple[float, float] = (1.0, 1.0)):
    """Horizontal flip (head-left ↔ head-right), a zoom by a factor drawn from ``zoom`` about a random
    point (a nearer or farther look; the border outside the frame is grey, boxes are clipped and
    those with less than half their area left dropped), brightness/contrast/saturation jitter."""
    H, W = img.shape[:2]
    boxes = boxes.copy()
    if rng.random() < 0.5:
        img = img[:, ::-1]
        x0 = W - boxes[:, 3]
        boxes[:, 3] = W - boxes[:, 1]
        boxes[:, 1] = x0
        boxes[:, 0] = [FLIP_CLASS[int(c)] for c in boxes[:, 0]]
    z = rng.uniform(*zoom)
    if z != 1.0:
        tx, ty = rng.uniform(min(0, W * (1 - z)), max(0, W * (1 - z))), rng.uniform(min(0, H * (1 - z)), max(0, H * (1 - z)))
        img = cv2.warpAffine(np.ascontiguousarray(img), np.float32([[z, 0, tx], [0, z, ty]]), (W, H),
                             flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=(110, 110, 110))
        b = boxes[:, 1:] * z + [tx, ty, tx, ty]
        area = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
        c = np.clip(b, 0, [W, H, W, H])
        left = (c[:, 2] - c[:, 0]) * (c[:, 3] - c[:, 1])
        ok = left >= 0.5 * np.maximum(area, 1e-6)
        boxes = np.concatenate([boxes[:, :1], c], axis=1)[ok].astype(np.float32)
    f = img.astype(np.float32)
    grey = f.mean(axis=2, keepdims=True)
    f = grey + (f - grey) * rng.uniform(0.7, 1.3)  # saturation
    f = (f - 128.0) * rng.uniform(0.75, 1.25) + 128.0 + rng.uniform(-25, 25)  # contrast, brightness
    return np.clip(f, 0, 255).astype(np.uint8), boxes


# ---------------------------------------------------------------- the network (PyTorch, training only)


def build_network(width: int = 32):
    """The network: stride-16 backbone, two upsampling steps with skips back to stride 4.

    Input (N, 3, H, W) RGB in [0, 1]; outputs heat (N, C, H/4, W/4) after a sigmoid,
    size (N, 2, H/4, W/4) log px/STRIDE, offset (N, 2, H/4, W/4) cells."""
    import torch
    from torch import nn

    def block(cin, cout, stride=1, dil=1):
        return nn.Sequential(nn.Conv2d(cin, cout, 3, stride, padding=dil, dilation=dil, bias=False),
                             nn.BatchNorm2d(cout), nn.ReLU(inplace=True))

    w = width

    class Net(nn.Module):
        def __init__(self):
            super().__init__()
            self.s2 = block(3, w // 2, 2)
            self.s4 = nn.Sequential(block(w // 2, w, 2), block(w, w))
            self.s8 = nn.Sequential(block(w, 2 * w, 2), block(2 * w, 2 * w))
            self.s16 = nn.Sequential(block(2 * w, 3 * w, 2), block(3 * w, 3 * w, dil=2), block(3 * w, 3 * w, dil=4))
            self.lat8 = nn.Conv2d(2 * w, 3 * w, 1)
            self.up8 = block(3 * w, 2 * w)
            self.lat4 = nn.Conv2d(w, 2 * w, 1)
            self.up4 = block(2 * w, w)
            self.heat = nn.Sequential(block(w, w), nn.Conv2d(w, len(CLASSES), 1))
            self.box = nn.Sequential(block(w, w), nn.Conv2d(w, 4, 1))
            self.heat[-1].bias.data.fill_(-2.19)  # start at p = 0.1 (CenterNet)

        def forward(self, x):
            f4 = self.s4(self.s2(x))
            f8 = self.s8(f4)
            f16 = self.s16(f8)
            u8 = self.up8(nn.functional.interpolate(f16, scale_factor=2.0, mode="nearest") + self.lat8(f8))
            u4 = self.up4(nn.functional.interpolate(u8, scale_factor=2.0, mode="nearest") + self.lat4(f4))
            b = self.box(u4)
            return torch.sigmoid(self.heat(u4)), b[:, :2], b[:, 2:]

    return Net()


def _focal(pred, gt):
    """CenterNet's penalty-reduced focal loss, normalised by the number of centres."""
    import torch

    p = pred.clamp(1e-4, 1 - 1e-4)
    pos = gt.eq(1).float()
    neg = 1 - pos
    pos_loss = torch.log(p) * (1 - p) ** 2 * pos
    neg_loss = torch.log(1 - p) * p ** 2 * (1 - gt) ** 4 * neg
    n = pos.sum().clamp(min=1)
    return -(pos_loss.sum() + neg_loss.sum()) / n


@dataclass
class TrainSettings(_Settings):
    """The network trainer's settings (:class:`sarbot.victims.learned.settings.TrainSettings`); ``width``: channels at stride 4."""

    epochs: int = 8
    batch: int = 32
    lr: float = 2e-3
    width: int = 32
    zoom: tuple[float, float] = (1.0, 1.0)  # training images zoomed by a factor drawn from this range


def train(images: np.ndarray, boxes: list[np.ndarray], out: Path, settings: TrainSettings,
          val: tuple[np.ndarray, list[np.ndarray]] | None = None, log=sys.stderr, restart: bool = False,
          info: dict | None = None) -> dict:
    """Train the network and write ``out`` (ONNX) and its ``.json`` (with ``info`` added: the datasets,
    say); an epoch-end checkpoint (``out.ckpt.pt``, written atomically) lets an interrupted run
    resume. Progress per epoch (loss, validation loss, time) goes to ``log``."""
    import torch

    if len(images) != len(boxes) or len(images) == 0:
        raise ValueError(f"need as many box lists as images (> 0), got {len(images)} images and {len(boxes)} box lists")
    torch.manual_seed(settings.seed)
    torch.set_num_threads(settings.threads)
    rng = np.random.default_rng(settings.seed)
    H, W = images.shape[1:3]
    grid = (W // STRIDE, H // STRIDE)
    net = build_network(settings.width)
    opt = torch.optim.AdamW(net.parameters(), lr=settings.lr, weight_decay=1e-4)
    steps_per_epoch = math.ceil(len(images) / settings.batch)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, settings.lr, total_steps=settings.epochs * steps_per_epoch, pct_start=0.15)
    out.parent.mkdir(parents=True, exist_ok=True)
    ckpt = out.with_suffix(out.suffix + ".ckpt.pt")
    history, start = [], 0
    if ckpt.exists() and not restart:
        state = read_checkpoint(ckpt)
        if state["settings"] != settings.__dict__ or state["images"] != len(images):
            raise ValueError(f"checkpoint {ckpt} is of other settings or data ({state['settings']}, {state['images']} images); "
                             "pass --restart to start over")
        net.load_state_dict(state["net"]); opt.load_state_dict(state["opt"]); sched.load_state_dict(state["sched"])
        history, start = state["history"], state["epoch"]
        rng = np.random.default_rng(settings.seed + start)
        if log:
            print(f"resuming after epoch {start}", file=log, flush=True)

    def batch_tensors(imgs, bxs, ids, augment):
        xs, heats, inds, sizes, offs, masks = [], [], [], [], [], []
        kmax = max(1, max(len(bxs[i]) for i in ids))
        for i in ids:
            img, b = (_augment(imgs[i], bxs[i], rng, settings.zoom) if augment else (imgs[i], bxs[i]))
            heat, idx, size, off = make_targets(b, grid)
            k = len(idx)
            xs.append(np.ascontiguousarray(img.transpose(2, 0, 1)))
            heats.append(heat)
            pad = lambda a, shape: np.concatenate([a, np.zeros((kmax - k, *shape), a.dtype)])  # noqa: E731
            inds.append(pad(idx, ())); sizes.append(pad(size, (2,))); offs.append(pad(off, (2,)))
            masks.append(np.r_[np.ones(k, np.float32), np.zeros(kmax - k, np.float32)])
        t = torch.from_numpy
        return (t(np.stack(xs)).float() / 255.0, t(np.stack(heats)), t(np.stack(inds)), t(np.stack(sizes)),
                t(np.stack(offs)), t(np.stack(masks)))

    def losses(batch):
        x, heat, ind, size, off, mask = batch
        ph, ps, po = net(x)
        n, _, gh, gw = ph.shape
        gather = lambda m: m.reshape(n, 2, gh * gw).gather(2, ind[:, None, :].expand(n, 2, ind.shape[1])).transpose(1, 2)  # noqa: E731
        m = mask[..., None]
        msum = mask.sum().clamp(min=1)
        l_heat = _focal(ph, heat)
        l_size = (torch.abs(gather(ps) - size) * m).sum() / msum
        l_off = (torch.abs(gather(po) - off) * m).sum() / msum
        return l_heat, l_size, l_off

    for epoch in range(start, settings.epochs):
        t0 = time.perf_counter()
        net.train()
        order = rng.permutation(len(images))
        tot = np.zeros(3)
        for s in range(steps_per_epoch):
            ids = order[s * settings.batch:(s + 1) * settings.batch]
            lh, ls, lo = losses(batch_tensors(images, boxes, ids, True))
            loss = lh + 0.5 * ls + lo
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            tot += [lh.item(), ls.item(), lo.item()]
            if log and (s + 1) % 20 == 0:
                el = time.perf_counter() - t0
                print(f"  epoch {epoch + 1} step {s + 1}/{steps_per_epoch}: heat {tot[0] / (s + 1):.3f} "
                      f"size {tot[1] / (s + 1):.3f} offset {tot[2] / (s + 1):.3f}, "
                      f"{el / (s + 1) * (steps_per_epoch - s - 1):.0f} s left in the epoch", file=log, flush=True)
        rec = {"epoch": epoch + 1, "heat": round(tot[0] / steps_per_epoch, 4), "size": round(tot[1] / steps_per_epoch, 4),
               "offset": round(tot[2] / steps_per_epoch, 4)}
        if val is not None:
            net.eval()
            vt, nb = np.zeros(3), 0
            with torch.no_grad():
                for s in range(0, len(val[0]), settings.batch):
                    ids = list(range(s, min(len(val[0]), s + settings.batch)))
                    vt += [v.item() for v in losses(batch_tensors(val[0], val[1], ids, False))]
                    nb += 1
            rec.update({"val_heat": round(vt[0] / nb, 4), "val_size": round(vt[1] / nb, 4), "val_offset": round(vt[2] / nb, 4)})
        rec["seconds"] = round(time.perf_counter() - t0, 1)
        history.append(rec)
        if log:
            print(f"epoch {epoch + 1}/{settings.epochs}: " + ", ".join(f"{k} {v}" for k, v in rec.items() if k != "epoch"),
                  file=log, flush=True)
        tmp = ckpt.with_suffix(".tmp")
        torch.save({"net": net.state_dict(), "opt": opt.state_dict(), "sched": sched.state_dict(), "epoch": epoch + 1,
                    "history": history, "settings": settings.__dict__, "images": len(images)}, tmp)
        os.replace(tmp, ckpt)
    export_onnx(net, out, {"history": history, "settings": settings.__dict__, "train_images": len(images), **(info or {})})
    return {"out": str(out), "epochs": settings.epochs, "history": history,
            "seconds": round(sum(h["seconds"] for h in history), 1)}


def read_checkpoint(ckpt: Path) -> dict:
    """The training state :func:`train` left in ``ckpt`` (``MODEL.onnx.ckpt.pt``); ValueError naming it when it
    cannot be resumed (a folder, truncated, foreign or random file)."""
    import zipfile

    from sarbot.victims.checks import first_line, input_file

    input_file(ckpt, "checkpoint", expected="the MODEL.onnx.ckpt.pt a stopped 'sarbot victims train-cnn' left")
    if not zipfile.is_zipfile(ckpt):  # torch.save writes a zip archive: anything else is named without importing torch
        raise ValueError(f"checkpoint {ckpt}: cannot be resumed (not the archive torch.save writes: truncated or another "
                         "file); delete it or pass --restart")
    import torch

    try:
        state = torch.load(ckpt, weights_only=False)
        keys = {"net", "opt", "sched", "epoch", "history", "settings", "images"}
        if not isinstance(state, dict) or not keys <= set(state):
            raise ValueError("not the state 'sarbot victims train-cnn' writes")
    except Exception as e:  # noqa: BLE001 - torch's unpickler raises many kinds on a truncated, foreign or random file
        raise ValueError(f"checkpoint {ckpt}: cannot be resumed ({first_line(e)}); delete it or pass --restart") from None
    return state


def export_onnx(net, out: Path, info: dict) -> None:
    """Write the network as ONNX (input ``image`` 1 × 3 × H × W) and ``out.json`` beside it, atomically."""
    import torch

    from sarbot.victims.learned.onnx_model import write_model

    W, H = INPUT_SIZE
    meta = {"format": FORMAT, "classes": list(CLASSES), "input_size": list(INPUT_SIZE), "stride": STRIDE, **info}
    write_model(net, torch.zeros(1, 3, H, W), out, ["image"], ["heat", "size", "offset"], meta)


# ---------------------------------------------------------------- detection (ONNX Runtime, no PyTorch)


@dataclass
class CnnDetector:
    """Runs an exported network with ONNX Runtime and decodes its peaks into boxes.

    ``threshold``: minimum heat (0–1) of a peak; ``nms_iou``: boxes of any class
    overlapping more than this keep the highest-scoring one."""

    path: str | Path
    threshold: float = 0.3
    nms_iou: float = 0.5
    _net: object = field(default=None, repr=False)
    meta: dict = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        from sarbot.victims.learned.onnx_model import read_model

        self.meta, self._net = read_model(self.path, "victim network", {"format": FORMAT, "input_size": list(INPUT_SIZE)},
                                          inputs=["image"], outputs=["heat", "size", "offset"])
        if not 0 < self.threshold < 1:
            raise ValueError(f"threshold must be in (0, 1), got {self.threshold}")

    def raw(self, img: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Network outputs for a BGR image of any size: heat (C, gh, gw), size (2, gh, gw), offset (2, gh, gw)."""
        if img.ndim != 3 or img.shape[2] != 3:
            raise ValueError(f"need a BGR image (H, W, 3), got shape {img.shape}")
        blob = cv2.dnn.blobFromImage(img, 1 / 255.0, INPUT_SIZE, swapRB=True, crop=False)
        heat, size, off = self._net.run(["heat", "size", "offset"], blob)
        return heat[0], size[0], off[0]

    def detect(self, img: np.ndarray, threshold: float | None = None):
        """Detections (kinds per :data:`KINDS`, score = peak heat) in the image's own pixels."""
        return self.detect_with_heat(img, threshold)[0]

    def detect_with_heat(self, img: np.ndarray, threshold: float | None = None):
        """Detections as :meth:`detect`, and the victim heat map (gh, gw) float32: per output cell
        (``img`` width / gw px wide) the chance that a victim of any kind is centred there (:func:`victim_heat`)."""
        heat, size, off = self.raw(img)
        scale = (img.shape[1] / INPUT_SIZE[0], img.shape[0] / INPUT_SIZE[1])
        dets = decode(heat, size, off, scale, self.threshold if threshold is None else threshold, self.nms_iou,
                      (img.shape[1], img.shape[0]))
        return dets, victim_heat(heat)


def victim_heat(heat: np.ndarray) -> np.ndarray:
    """The chance (gh, gw) float32 that a victim of any kind (head-left, head-right, other pose) is
    centred in a cell, 1 − Π(1 − h_c), from the network's heat (C, gh, gw)."""
    return (1.0 - np.prod(1.0 - np.asarray(heat[:3], np.float32), axis=0)).astype(np.float32)


def decode(heat: np.ndarray, size: np.ndarray, off: np.ndarray, scale: tuple[float, float] = (1.0, 1.0),
           threshold: float = 0.3, nms_iou: float = 0.5, image_size: tuple[int, int] | None = None) -> list:
    """Boxes from network outputs: heat (C, gh, gw) in [0, 1], size (2, gh, gw) log(w, h / STRIDE),
    offset (2, gh, gw) in cells.

    A person on the ground is often seen with its heat shared between head-left, head-right
    and other pose (the network is surer that someone lies there than how), so those three
    are combined as the chance of any of them, 1 − Π(1 − h_c), and the box takes the kind
    of the largest; standing people keep their own map. Peaks are cells at least
    ``threshold`` that are their 3 × 3 neighbourhood's maximum; boxes overlapping over
    ``nms_iou`` keep the best. ``scale`` (sx, sy) maps input px to image px; boxes are
    clipped to ``image_size`` (w, h). Returns :class:`~sarbot.msgs.Detection` s,
    best first."""
    if heat.ndim != 3 or heat.shape[0] != len(CLASSES) or size.shape != (2, *heat.shape[1:]) or off.shape != size.shape:
        raise ValueError(f"need heat ({len(CLASSES)}, gh, gw) and size, offset (2, gh, gw); got {heat.shape}, {size.shape}, {off.shape}")
    heat = np.asarray(heat, np.float32)
    maps = np.ascontiguousarray(np.stack([victim_heat(heat), heat[3]]))
    peaks = (maps >= threshold) & (maps == np.stack([cv2.dilate(m, np.ones((3, 3), np.uint8)) for m in maps]))
    m, iy, ix = np.nonzero(peaks)
    if len(m) == 0:
        return []
    cls = np.where(m == 0, np.argmax(heat[:3, iy, ix], axis=0), 3)
    sx, sy = scale[0] * STRIDE, scale[1] * STRIDE
    score = maps[m, iy, ix]
    cx, cy = (ix + off[0, iy, ix]) * sx, (iy + off[1, iy, ix]) * sy
    w, h = np.exp(size[0, iy, ix]) * sx, np.exp(size[1, iy, ix]) * sy
    rects = np.stack([cx - w / 2, cy - h / 2, w, h], axis=1)
    keep = np.asarray(cv2.dnn.NMSBoxes(rects.tolist(), score.tolist(), float(threshold), float(nms_iou)), int).reshape(-1)
    W, H = image_size if image_size else (np.inf, np.inf)
    out = []
    for i in sorted(keep, key=lambda i: -score[i]):
        x, y, bw, bh = rects[i]
        x0, y0 = max(0, int(round(x))), max(0, int(round(y)))
        x1, y1 = int(round(min(W, x + bw))), int(round(min(H, y + bh)))
        if x1 - x0 >= 2 and y1 - y0 >= 2:
            out.append(Detection(KINDS[CLASSES[cls[i]]], x0, y0, x1 - x0, y1 - y0, float(score[i])))
    return out
