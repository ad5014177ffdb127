"""Training and evaluation data: YOLO datasets, positive windows, background sources.

A dataset in YOLO layout is a directory with ``images/`` (PNG/JPEG) and ``labels/``
(one ``.txt`` per image with the same stem; lines ``class cx cy w h``, box centre
and size normalised to [0, 1] by the image size), and optionally ``classes.txt``
(one class name per line; line i names class i). An image without a label file
has no labelled object. Boxes here are (x0, y0, x1, y1) in pixels.

Other layouts (Pascal VOC, COCO: :mod:`sarbot.victims.formats`) and other class names are read
through a :class:`DatasetSource`: a dataset path with its format and a :class:`ClassMap` onto
sarbot's classes (:data:`SARBOT_CLASSES`; ``victim`` is a person lying whose orientation is not
known, ``ignore`` a "don't care" box: neither a person to find nor a false positive).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".pgm")
SIM_CLASSES = ("head-left", "head-right", "other-pose", "standing")  # what 'sarbot sim export-victims' labels
VICTIM = "victim"  # a person lying, head-left / head-right not known (real photos)
IGNORE = "ignore"  # a "don't care" box
SARBOT_CLASSES = (*SIM_CLASSES, VICTIM)
IGNORE_NAMES = ("", "-", IGNORE)  # NAME=, NAME=- and NAME=ignore all mean: ignore NAME's boxes
LYING_KINDS = ("head-left", "head-right", "other-pose")  # detection kinds that find a 'victim'
CLASS_MAP_FORMAT = ("NAME=CLASS,... (e.g. Fall-Action=victim,Sit=ignore,Stand=standing; CLASS one of "
                    f"{', '.join(SARBOT_CLASSES)}, or ignore / - / nothing; *=CLASS for every class not named)")


@dataclass(frozen=True)
class ClassMap:
    """A dataset's class names mapped onto sarbot's: ``pairs`` (name, sarbot class or :data:`IGNORE`).
    The name ``*`` stands for every class not named. A dataset class that is already one of
    :data:`SARBOT_CLASSES` (a sim export) keeps its name unless the map names it."""

    pairs: tuple[tuple[str, str], ...]

    @classmethod
    def parse(cls, text: str, flag: str = "--class-map") -> ClassMap:
        """``NAME=CLASS,...`` (:data:`CLASS_MAP_FORMAT`); ``ValueError`` naming ``flag`` on a bad item."""
        pairs, seen = [], set()
        items = [t for t in str(text).split(",")]
        if not str(text).strip():
            raise ValueError(f"{flag}: empty; expected {CLASS_MAP_FORMAT}")
        for item in items:
            if "=" not in item:
                raise ValueError(f"{flag}: {item.strip()!r} has no '='; expected {CLASS_MAP_FORMAT}")
            name, target = (t.strip() for t in item.split("=", 1))
            if not name:
                raise ValueError(f"{flag}: {item.strip()!r} names no dataset class before '='; expected {CLASS_MAP_FORMAT}")
            if name in seen:
                raise ValueError(f"{flag}: class {name!r} mapped twice; expected each dataset class once in {CLASS_MAP_FORMAT}")
            seen.add(name)
            if target.lower() in IGNORE_NAMES:
                target = IGNORE
            elif target not in SARBOT_CLASSES:
                raise ValueError(f"{flag}: {name}={target}: {target!r} is not a sarbot class; expected {CLASS_MAP_FORMAT}")
            pairs.append((name, target))
        return cls(tuple(pairs))

    def __str__(self) -> str:
        return ",".join(f"{n}={t}" for n, t in self.pairs)

    def targets(self, names: list[str], where: str, flag: str = "--class-map") -> list[str]:
        """The sarbot class (or :data:`IGNORE`) of each dataset class name; ``ValueError`` naming ``flag``
        and ``where`` (the dataset) for a class the map does not cover."""
        m = dict(self.pairs)
        out = []
        for n in names:
            if n in m:
                out.append(m[n])
            elif n in SARBOT_CLASSES or n == IGNORE:
                out.append(n)
            elif "*" in m:
                out.append(m["*"])
            else:
                raise ValueError(f"{flag}: class {n!r} of {where} is not mapped (its classes: {', '.join(names)}); "
                                 f"expected {n}=CLASS for it, {n}=ignore, or *=CLASS for the rest")
        return out

    def unknown(self, names_seen: set[str]) -> list[str]:
        """Names of the map that no dataset had (``*`` aside)."""
        return [n for n, _ in self.pairs if n != "*" and n not in names_seen]


class DatasetSource(str):
    """A dataset path (the ``str`` itself, so it goes wherever a path does, also to worker processes)
    with how to read it: ``format`` (``yolo``, ``voc``, ``coco``; None: found from the layout),
    ``class_map`` (a :class:`ClassMap` or None) and ``profile``: None keeps every class the map gives
    (also ``victim`` and ``ignore``); ``"sim"`` gives the sim's four classes only, for trainers that need
    one of them per box (the network, the box head): ``victim`` boxes become ``other-pose`` (a victim
    whose orientation is not known), ``ignore`` boxes are left out."""

    format: str | None
    class_map: ClassMap | None
    profile: str | None

    def __new__(cls, path, format: str | None = None, class_map: ClassMap | None = None, profile: str | None = None):
        s = super().__new__(cls, str(path))
        s.format, s.class_map, s.profile = format, class_map, profile
        return s

    def __reduce__(self):
        return (DatasetSource, (str(self), self.format, self.class_map, self.profile))

    @property
    def mapped(self) -> bool:
        return self.format not in (None, "yolo") or self.class_map is not None or self.profile is not None

    def key(self) -> str:
        """The path, with the format, map and profile when given (what a samples cache was made of)."""
        extra = [f"{k}={v}" for k, v in (("format", self.format), ("class-map", self.class_map),
                                          ("profile", self.profile)) if v is not None]
        return str(self) + (f" [{'; '.join(extra)}]" if extra else "")


def source_key(root) -> str:
    """What a samples cache records of a dataset: its path, and for a :class:`DatasetSource` its reading."""
    return root.key() if isinstance(root, DatasetSource) else str(root)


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

    def class_ids(self, names: list[str] | None, flag: str = "--classes") -> list[int]:
        """Class indices for names or integer strings (``flag``: where they were given, for errors); ``None`` → all classes."""
        if names is None:
            return list(range(len(self.classes))) if self.classes else sorted({b.cls for im in self.images for b in im.boxes})
        out = []
        have = f"the dataset {self.root} has classes {self.classes or '(unnamed, use numbers)'}"
        for n in names:
            n = n.strip()
            if not n:
                raise ValueError(f"{flag}: an empty class name in {','.join(names)!r}; expected class names or numbers, "
                                 f"comma-separated ({have})")
            if n in self.classes:
                out.append(self.classes.index(n))
            elif n.isdigit() and (not self.classes or int(n) < len(self.classes)):
                out.append(int(n))
            elif n.isdigit():
                raise ValueError(f"{flag}: class {n} not in the dataset; {have} (0..{len(self.classes) - 1})")
            else:
                raise ValueError(f"{flag}: unknown class {n!r}; {have}")
        return out


LABEL_FORMAT = "'class cx cy w h': a whole class number >= 0, then the box's centre and size as shares of the image (0..1)"
EDGE_TOLERANCE = 1e-3  # a box may reach this far past the image's edge (rounded normalisation); it is clipped there


@dataclass(frozen=True)
class CheckedLayout:
    """What :func:`check_yolo_dataset` found: the class names, the image paths and each image's label rows
    (class, x0, y0, x1, y1 as shares of the image, clipped to 0..1)."""

    root: Path
    classes: list[str]
    images: list[Path]
    labels: dict[str, list[tuple[int, float, float, float, float]]]


def check_yolo_dataset(root: str | Path, headers: bool = True) -> CheckedLayout:
    """Check a YOLO-layout dataset without decoding its images: the folders, classes.txt, every label line
    (see :func:`read_yolo_dataset`) and, with ``headers``, that each image file is one OpenCV can read
    (its header); ``ValueError`` naming the folder, file or line."""
    from sarbot.victims.checks import input_dir, input_file, quiet_opencv, read_text

    root = Path(root)
    input_dir(root, "dataset", expected="a YOLO dataset folder (images/, labels/, classes.txt)")
    img_dir, lab_dir = root / "images", root / "labels"
    if not img_dir.is_dir():
        raise ValueError(f"{root} is not a YOLO dataset: no images/ folder; expected images/, labels/ and classes.txt in it")
    if not lab_dir.is_dir():
        raise ValueError(f"{root} is not a YOLO dataset: no labels/ folder; expected labels/ with a .txt file per image "
                         "(an image with nobody in it has an empty one)")
    classes = []
    names_file = root / "classes.txt"
    if names_file.exists():
        classes = [c.strip() for c in read_text(names_file, "class names file").splitlines() if c.strip()]
        twice = sorted({c for c in classes if classes.count(c) > 1})
        if twice:
            raise ValueError(f"{names_file}: class {twice[0]!r} named twice; expected one class name per line, each once")
    paths = sorted(p for p in img_dir.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
    if not paths:
        raise ValueError(f"{img_dir} holds no images; expected image files ({', '.join(IMAGE_SUFFIXES)})")
    stems = {p.stem for p in paths}
    orphans = sorted(p for p in lab_dir.iterdir() if p.suffix == ".txt" and p.stem not in stems)
    if orphans:
        raise ValueError(f"{orphans[0]}: label file with no image {orphans[0].stem}.* in {img_dir} "
                         f"({len(orphans)} such in {lab_dir}); expected one label file per image, with the image's name")
    labels = {}
    for p in paths:
        if headers:
            input_file(p, "image", expected="a PNG or JPEG image")
            with quiet_opencv():
                ok = cv2.haveImageReader(str(p))
            if not ok:
                raise ValueError(f"image {p}: not an image OpenCV can read (corrupt or another format); expected a PNG or JPEG image")
        lab = lab_dir / f"{p.stem}.txt"
        labels[p.stem] = _label_rows(lab, classes) if lab.exists() else []
    return CheckedLayout(root, classes, paths, labels)


def read_yolo_dataset(root: str | Path) -> YoloDataset:
    """Read a YOLO-layout dataset (see the module doc); a :class:`DatasetSource` with a format, class map
    or profile is refused: :func:`sarbot.victims.formats.load_dataset` reads every kind. Raises ``ValueError`` naming the folder, file or
    line on a wrong layout (no images/ or labels/, a label file of no image), an unreadable image, an
    unreadable or malformed classes.txt (a name twice) or label line: not five fields, a class that is
    not a whole number >= 0 (or not in classes.txt), a coordinate that is not a finite number, a box of
    no size or outside the image (more than :data:`EDGE_TOLERANCE` past an edge)."""
    if isinstance(root, DatasetSource) and root.mapped:
        raise ValueError(f"dataset {root}: it has a format, class map or profile; read it with "
                         "sarbot.victims.formats.load_dataset")
    layout = check_yolo_dataset(root, headers=False)
    ds = YoloDataset(layout.root, layout.classes)
    for p in layout.images:
        W, H = _image_size(p)
        boxes = tuple(Box(c, x0 * W, y0 * H, x1 * W, y1 * H) for c, x0, y0, x1, y1 in layout.labels[p.stem])
        ds.images.append(LabelledImage(p, W, H, boxes))
    return ds


def _label_rows(lab: Path, classes: list[str]) -> list[tuple[int, float, float, float, float]]:
    """The boxes of one label file as (class, x0, y0, x1, y1), shares of the image (see :func:`read_yolo_dataset`)."""
    import math

    from sarbot.victims.checks import read_text

    rows = []
    for ln, line in enumerate(read_text(lab, "label file").splitlines(), 1):
        parts = line.split()
        if not parts:
            continue
        where = f"{lab}:{ln}"
        if len(parts) != 5:
            raise ValueError(f"{where}: {len(parts)} fields ({line.strip()[:60]!r}); expected {LABEL_FORMAT}")
        try:
            c = int(parts[0])
        except ValueError:
            raise ValueError(f"{where}: {parts[0]!r} is not an integer class; expected {LABEL_FORMAT}") from None
        try:
            cx, cy, bw, bh = (float(v) for v in parts[1:5])
        except ValueError:
            raise ValueError(f"{where}: {line.strip()[:60]!r} has a coordinate that is not a number; expected {LABEL_FORMAT}") from None
        if c < 0 or (classes and c >= len(classes)):
            have = f"classes.txt names {len(classes)} (0..{len(classes) - 1})" if classes else "classes are numbered from 0"
            raise ValueError(f"{where}: class {c} not known ({have}); expected {LABEL_FORMAT}")
        if not all(math.isfinite(v) for v in (cx, cy, bw, bh)):
            raise ValueError(f"{where}: {line.strip()[:60]!r} has a coordinate that is not a finite number; expected {LABEL_FORMAT}")
        if bw <= 0 or bh <= 0:
            raise ValueError(f"{where}: box size {bw:g} x {bh:g}; expected a size > 0 in {LABEL_FORMAT}")
        x0, y0, x1, y1 = cx - bw / 2, cy - bh / 2, cx + bw / 2, cy + bh / 2
        t = EDGE_TOLERANCE
        if x0 < -t or y0 < -t or x1 > 1 + t or y1 > 1 + t:
            raise ValueError(f"{where}: box ({x0:.4g}, {y0:.4g})..({x1:.4g}, {y1:.4g}) reaches outside the image; "
                             f"expected {LABEL_FORMAT}, the box inside 0..1")
        rows.append((c, max(0.0, x0), max(0.0, y0), min(1.0, x1), min(1.0, y1)))
    return rows


def _image_size(path: Path) -> tuple[int, int]:
    from sarbot.victims.checks import read_image

    img = read_image(path, "image", flags=cv2.IMREAD_UNCHANGED)
    return img.shape[1], img.shape[0]


def read_grey(path: str | Path) -> np.ndarray:
    from sarbot.victims.checks import read_image

    return read_image(path, "image", flags=cv2.IMREAD_GRAYSCALE)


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
    every positive (for classes symmetric under mirroring), ``flip_classes`` of those
    classes' (a real photo's body whose head side is not known goes in both ways). ``jitter`` adds that
    many randomly shifted/scaled copies (±``jitter_frac`` of the size) per box.
    Boxes smaller than ``min_width`` × ``min_height`` px, less than ``min_aspect`` times as wide as
    tall, or touching the image border (``skip_truncated``) are not used.
    """

    classes: tuple[int, ...]
    mirror_classes: tuple[int, ...] = ()
    flip: bool = False
    flip_classes: tuple[int, ...] = ()
    jitter: int = 0
    jitter_frac: float = 0.05
    margin: float = 1.0
    min_width: float = 0.0
    min_height: float = 0.0
    min_aspect: float = 0.0
    skip_truncated: bool = True


def positive_windows(ds: YoloDataset, spec: PositiveSpec, window: tuple[int, int],
                     rng: np.random.Generator) -> tuple[np.ndarray, dict]:
    """Positive windows (N, H, W) uint8 and a count summary."""
    out = []
    stats = {"boxes": 0, "too_small": 0, "too_narrow": 0, "truncated": 0}
    wanted = set(spec.classes) | set(spec.mirror_classes) | set(spec.flip_classes)
    for im in ds.images:
        boxes = [b for b in im.boxes if b.cls in wanted]
        if not boxes:
            continue
        grey = read_grey(im.path)
        for b in boxes:
            if b.w < spec.min_width or b.h < spec.min_height:
                stats["too_small"] += 1
                continue
            if b.w < spec.min_aspect * b.h:
                stats["too_narrow"] += 1
                continue
            if spec.skip_truncated and (b.x0 <= 0.5 or b.y0 <= 0.5 or b.x1 >= im.width - 0.5 or b.y1 >= im.height - 0.5):
                stats["truncated"] += 1
                continue
            stats["boxes"] += 1
            mirror = b.cls in spec.mirror_classes and b.cls not in spec.classes
            both = spec.flip or b.cls in spec.flip_classes
            cx, cy, w, h = window_box(b, window, spec.margin)
            variants = [(cx, cy, w, h)]
            for _ in range(spec.jitter):
                s = 1.0 + rng.uniform(-spec.jitter_frac, spec.jitter_frac)
                variants.append((cx + rng.uniform(-spec.jitter_frac, spec.jitter_frac) * w,
                                 cy + rng.uniform(-spec.jitter_frac, spec.jitter_frac) * h, w * s, h * s))
            for v in variants:
                win = crop_window(grey, *v, window, flip=mirror)
                out.append(win)
                if both:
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
        from sarbot.victims.checks import input_dir, input_file, quiet_opencv

        d = input_dir(negatives_dir, "background images folder", "--negatives",
                      expected="a folder of background images (nobody in them)")
        paths = sorted(p for p in d.rglob("*") if p.suffix.lower() in IMAGE_SUFFIXES)
        if not paths:
            raise ValueError(f"--negatives {d}: holds no images; expected background images ({', '.join(IMAGE_SUFFIXES)})")
        for p in paths:  # each decoded once: a file that is no image is named now, not in the middle of training
            input_file(p, "background image", expected="a PNG or JPEG image")
            with quiet_opencv():
                img = cv2.imread(str(p), cv2.IMREAD_REDUCED_GRAYSCALE_8)
            if img is None:
                raise ValueError(f"background image {p} (under --negatives {d}): not an image OpenCV can read; "
                                 "expected a PNG or JPEG image")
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
