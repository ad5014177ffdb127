"""Training and evaluation data: YOLO datasets, positive windows, background sources.

A dataset in YOLO layout is a directory with ``images/`` (PNG/JPEG) and ``labels/``
(one ``.txt`` per image with the same stem; lines ``class cx cy w h``, box centre
and size normalised to [0, 1] by the image size), and optionally ``classes.txt``
(one class name per line; line i names class i). An image without a label file
has no labelled object. Boxes here are (x0, y0, x1, y1) in pixels.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".pgm")


@dataclass(frozen=True)
class Box:
    cls: int
    x0: float
    y0: float
    x1: float
    y1: float

    @property
    def w(self) -> float:
        return self.x1 - self.x0

    @property
    def h(self) -> float:
        return self.y1 - self.y0


@dataclass(frozen=True)
class LabelledImage:
    path: Path
    width: int
    height: int
    boxes: tuple[Box, ...] = ()


@dataclass
class YoloDataset:
    root: Path
    classes: list[str]
    images: list[LabelledImage] = field(default_factory=list)

    def class_ids(self, names: list[str] | None) -> list[int]:
        """Class indices for names or integer strings; ``None`` → all classes."""
        if names is None:
            return list(range(len(self.classes))) if self.classes else sorted({b.cls for im in self.images for b in im.boxes})
        out = []
        for n in names:
            n = n.strip()
            if n in self.classes:
                out.append(self.classes.index(n))
            elif n.isdigit():
                out.append(int(n))
            else:
                raise ValueError(f"unknown class {n!r}; the dataset {self.root} has classes {self.classes or '(unnamed, use numbers)'}")
        return out


def read_yolo_dataset(root: str | Path) -> YoloDataset:
    """Read a YOLO-layout dataset (see the module doc); raises ``ValueError`` on a wrong layout or label line."""
    root = Path(root)
    img_dir, lab_dir = root / "images", root / "labels"
    if not img_dir.is_dir():
        raise ValueError(f"{root} is not a YOLO dataset: no images/ directory")
    classes = []
    if (root / "classes.txt").is_file():
        classes = [c.strip() for c in (root / "classes.txt").read_text(encoding="utf-8").splitlines() if c.strip()]
    ds = YoloDataset(root, classes)
    paths = sorted(p for p in img_dir.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
    if not paths:
        raise ValueError(f"{img_dir} holds no images ({', '.join(IMAGE_SUFFIXES)})")
    for p in paths:
        size = _image_size(p)
        boxes = []
        lab = lab_dir / f"{p.stem}.txt"
        if lab.is_file():
            for ln, line in enumerate(lab.read_text(encoding="utf-8").splitlines(), 1):
                parts = line.split()
                if not parts:
                    continue
                if len(parts) < 5:
                    raise ValueError(f"{lab}:{ln}: expected 'class cx cy w h', got {line!r}")
                try:
                    c = int(parts[0])
                    cx, cy, bw, bh = (float(v) for v in parts[1:5])
                except ValueError:
                    raise ValueError(f"{lab}:{ln}: expected an integer class and four numbers, got {line!r}") from None
                if classes and not 0 <= c < len(classes):
                    raise ValueError(f"{lab}:{ln}: class {c} not in classes.txt ({len(classes)} classes)")
                W, H = size
                boxes.append(Box(c, (cx - bw / 2) * W, (cy - bh / 2) * H, (cx + bw / 2) * W, (cy + bh / 2) * H))
        ds.images.append(LabelledImage(p, size[0], size[1], tuple(boxes)))
    return ds


def _image_size(path: Path) -> tuple[int, int]:
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise ValueError(f"cannot read image {path}")
    return img.shape[1], img.shape[0]


def read_grey(path: str | Path) -> np.ndarray:
    img = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if img is None:
        raise ValueError(f"cannot read image {path}")
    return img


def window_box(box: Box | tuple, window: tuple[int, int], margin: float = 1.0) -> tuple[float, float, float, float]:
    """The box grown (never shrunk) to the window's aspect ratio around its centre, times ``margin``: (cx, cy, w, h)."""
    x0, y0, x1, y1 = (box.x0, box.y0, box.x1, box.y1) if isinstance(box, Box) else box
    aspect = window[0] / window[1]
    w, h = x1 - x0, y1 - y0
    if w <= 0 or h <= 0:
        raise ValueError(f"box must have positive size, got {w} x {h}")
    if w / h < aspect:
        w = h * aspect
    else:
        h = w / aspect
    return (x0 + x1) / 2, (y0 + y1) / 2, w * margin, h * margin


def crop_window(grey: np.ndarray, cx: float, cy: float, w: float, h: float, window: tuple[int, int],
                flip: bool = False) -> np.ndarray:
    """The region (centre, size in px) resampled to the window (area interpolation), edges replicated."""
    x0, y0 = int(round(cx - w / 2)), int(round(cy - h / 2))
    x1, y1 = x0 + max(1, int(round(w))), y0 + max(1, int(round(h)))
    H, W = grey.shape
    pad = max(0, -x0, -y0, x1 - W, y1 - H)
    g = cv2.copyMakeBorder(grey, pad, pad, pad, pad, cv2.BORDER_REPLICATE) if pad else grey
    patch = g[y0 + pad:y1 + pad, x0 + pad:x1 + pad]
    interp = cv2.INTER_AREA if patch.shape[1] >= window[0] else cv2.INTER_LINEAR
    out = cv2.resize(patch, window, interpolation=interp)
    return out[:, ::-1].copy() if flip else out


@dataclass(frozen=True)
class PositiveSpec:
    """Which boxes become positive windows.

    ``classes`` are taken as they are, ``mirror_classes`` horizontally flipped (a
    head-right body flipped is a head-left one); ``flip`` adds a mirrored copy of
    every positive (for classes symmetric under mirroring). ``jitter`` adds that
    many randomly shifted/scaled copies (±``jitter_frac`` of the size) per box.
    Boxes smaller than ``min_width`` × ``min_height`` px or touching the image
    border (``skip_truncated``) are not used.
    """

    classes: tuple[int, ...]
    mirror_classes: tuple[int, ...] = ()
    flip: bool = False
    jitter: int = 0
    jitter_frac: float = 0.05
    margin: float = 1.0
    min_width: float = 0.0
    min_height: float = 0.0
    skip_truncated: bool = True


def positive_windows(ds: YoloDataset, spec: PositiveSpec, window: tuple[int, int],
                     rng: np.random.Generator) -> tuple[np.ndarray, dict]:
    """Positive windows (N, H, W) uint8 and a count summary."""
    out = []
    stats = {"boxes": 0, "too_small": 0, "truncated": 0}
    wanted = set(spec.classes) | set(spec.mirror_classes)
    for im in ds.images:
        boxes = [b for b in im.boxes if b.cls in wanted]
        if not boxes:
            continue
        grey = read_grey(im.path)
        for b in boxes:
            if b.w < spec.min_width or b.h < spec.min_height:
                stats["too_small"] += 1
                continue
            if spec.skip_truncated and (b.x0 <= 0.5 or b.y0 <= 0.5 or b.x1 >= im.width - 0.5 or b.y1 >= im.height - 0.5):
                stats["truncated"] += 1
                continue
            stats["boxes"] += 1
            mirror = b.cls in spec.mirror_classes and b.cls not in spec.classes
            cx, cy, w, h = window_box(b, window, spec.margin)
            variants = [(cx, cy, w, h)]
            for _ in range(spec.jitter):
                s = 1.0 + rng.uniform(-spec.jitter_frac, spec.jitter_frac)
                variants.append((cx + rng.uniform(-spec.jitter_frac, spec.jitter_frac) * w,
                                 cy + rng.uniform(-spec.jitter_frac, spec.jitter_frac) * h, w * s, h * s))
            for v in variants:
                win = crop_window(grey, *v, window, flip=mirror)
                out.append(win)
                if spec.flip:
                    out.append(win[:, ::-1].copy())
    arr = np.array(out, np.uint8).reshape(-1, window[1], window[0])
    stats["windows"] = len(arr)
    return arr, stats


@dataclass(frozen=True)
class Background:
    """A background image and the boxes (x0, y0, x1, y1 px) where windows must not fall (labelled people)."""

    path: Path
    exclude: tuple[tuple[float, float, float, float], ...] = ()


def backgrounds(ds: YoloDataset | None, negatives_dir: str | Path | None = None, exclude_margin: float = 0.25) -> list[Background]:
    """Background sources: every image of the dataset with all its labelled boxes (any class, grown by
    ``exclude_margin`` of their size) excluded, plus every image under ``negatives_dir``."""
    out = []
    if ds is not None:
        for im in ds.images:
            ex = tuple((b.x0 - exclude_margin * b.w, b.y0 - exclude_margin * b.h, b.x1 + exclude_margin * b.w,
                        b.y1 + exclude_margin * b.h) for b in im.boxes)
            out.append(Background(im.path, ex))
    if negatives_dir is not None:
        d = Path(negatives_dir)
        if not d.is_dir():
            raise ValueError(f"--negatives {d} is not a directory")
        paths = sorted(p for p in d.rglob("*") if p.suffix.lower() in IMAGE_SUFFIXES)
        if not paths:
            raise ValueError(f"--negatives {d} holds no images")
        out += [Background(p) for p in paths]
    return out


def _iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU of boxes (..., 4: x, y, w, h) broadcast against each other."""
    x0, y0 = np.maximum(a[..., 0], b[..., 0]), np.maximum(a[..., 1], b[..., 1])
    x1 = np.minimum(a[..., 0] + a[..., 2], b[..., 0] + b[..., 2])
    y1 = np.minimum(a[..., 1] + a[..., 3], b[..., 1] + b[..., 3])
    inter = np.clip(x1 - x0, 0, None) * np.clip(y1 - y0, 0, None)
    union = a[..., 2] * a[..., 3] + b[..., 2] * b[..., 3] - inter
    return np.where(union > 0, inter / np.maximum(union, 1e-12), 0.0)


def iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU matrix (len(a), len(b)) of boxes (x, y, w, h)."""
    a = np.asarray(a, np.float64).reshape(-1, 4)
    b = np.asarray(b, np.float64).reshape(-1, 4)
    return _iou(a[:, None], b[None, :])


def paired_iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU (n,) of each box in ``a`` with the box in the same row of ``b`` (both (n, 4: x, y, w, h))."""
    a = np.asarray(a, np.float64).reshape(-1, 4)
    b = np.asarray(b, np.float64).reshape(-1, 4)
    if len(a) != len(b):
        raise ValueError(f"paired IoU needs as many boxes on each side, got {len(a)} and {len(b)}")
    return _iou(a, b)
