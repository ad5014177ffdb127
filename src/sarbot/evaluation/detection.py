"""Detection evaluation on YOLO datasets (``sarbot eval victims``): recall, precision and false positives per image.

A ground-truth box is *found* when a detection overlaps it with IoU ≥ the
threshold (any kind; per-class recall also says whether the kind was right).
A detection is a false positive when it overlaps no ground-truth box that well.
Ground-truth boxes too small for the detector's smallest window (narrower than
``min_width`` or lower than ``min_height`` px) or cut by the image border are
*ignored*: they count neither as missed nor, when matched, as false positives.
Images are resized to 640 × 480 first (boxes scaled alike), as the figures are quoted.
"""

from __future__ import annotations

import statistics
import time
from dataclasses import dataclass

import cv2
import numpy as np

from sarbot.victims.data import YoloDataset, iou
from sarbot.victims.detect import VictimDetector

KIND_FOR_CLASS = {"head-left": ("head-left",), "head-right": ("head-right",), "standing": ("upper-body", "standing"), "other-pose": None}


@dataclass
class _Counts:
    gt: int = 0
    found: int = 0
    kind_right: int = 0


def evaluate(detector: VictimDetector, ds: YoloDataset, size: tuple[int, int] = (640, 480), min_width: float = 30.0,
             min_height: float = 8.0, priors_fn=None, limit: int | None = None, log=None, every: int = 100) -> dict:
    """Figures at IoU ≥ 0.5 (top level) and ≥ 0.3 (``iou30``), per class, and ``ms_per_frame`` (median).
    ``priors_fn(image_record, img)`` → search priors (stereo-guided; e.g. :func:`sarbot.victims.detect.priors.dataset_priors`).
    With ``log`` (a text stream) a progress line every ``every`` images: images done, recall so far, time."""
    from sarbot.victims.checks import read_image

    if limit is not None and (isinstance(limit, bool) or not isinstance(limit, int) or limit < 1):
        raise ValueError(f"--limit must be a whole number >= 1 (the first N images), got {limit}")
    if len(size) != 2 or min(size) < 1:
        raise ValueError(f"evaluation size must be (width, height) px >= 1, got {size}")
    names = ds.classes or [str(i) for i in sorted({b.cls for im in ds.images for b in im.boxes})]
    res = {t: {"tp": 0, "fp": 0, "classes": {n: _Counts() for n in names}} for t in (0.5, 0.3)}
    times = []
    images = ds.images[:limit] if limit else ds.images
    start = time.perf_counter()
    for no, im in enumerate(images, 1):
        img = read_image(im.path, "image")
        sx, sy = size[0] / img.shape[1], size[1] / img.shape[0]
        if (img.shape[1], img.shape[0]) != size:
            img = cv2.resize(img, size, interpolation=cv2.INTER_AREA)
        gt, ignore, cls = [], [], []
        for b in im.boxes:
            box = (b.x0 * sx, b.y0 * sy, b.w * sx, b.h * sy)
            small = box[2] < min_width or box[3] < min_height
            cut = b.x0 <= 0.5 or b.y0 <= 0.5 or b.x1 >= im.width - 0.5 or b.y1 >= im.height - 0.5
            gt.append(box)
            ignore.append(small or cut)
            cls.append(ds.classes[b.cls] if ds.classes else str(b.cls))  # unnamed: by number (ids need not be 0..n-1)
        priors = priors_fn(im, img) if priors_fn else None  # stereo (disparity) is the traversability pipeline's
        t0 = time.perf_counter()
        dets = detector.detect(img, priors)
        times.append((time.perf_counter() - t0) * 1e3)
        m = iou(np.array([d.box for d in dets]), np.array(gt)) if dets and gt else np.zeros((len(dets), len(gt)))
        for t, r in res.items():
            for j in range(len(gt)):
                if ignore[j]:
                    continue
                c = r["classes"][cls[j]]
                c.gt += 1
                hits = np.flatnonzero(m[:, j] >= t) if len(dets) else []
                if len(hits):
                    c.found += 1
                    want = KIND_FOR_CLASS.get(cls[j])
                    c.kind_right += int(want is None or any(dets[i].kind in want for i in hits))
            for i in range(len(dets)):
                if len(gt) and np.any(m[i] >= t):
                    r["tp"] += int(not all(ignore[j] for j in np.flatnonzero(m[i] >= t)))
                else:
                    r["fp"] += 1
        if log is not None and (no % every == 0 or no == len(images)):
            at50 = res[0.5]
            gt_n = sum(c.gt for c in at50["classes"].values())
            found = sum(c.found for c in at50["classes"].values())
            print(f"eval {no}/{len(images)} images: recall {found / gt_n if gt_n else float('nan'):.3f}, "
                  f"{at50['fp'] / no:.3f} FP/image, {time.perf_counter() - start:.0f} s", file=log, flush=True)

    def summary(r):
        gt = sum(c.gt for c in r["classes"].values())
        found = sum(c.found for c in r["classes"].values())
        ndet = r["tp"] + r["fp"]
        return {"recall": round(found / gt, 4) if gt else None, "precision": round(r["tp"] / ndet, 4) if ndet else None,
                "fp_per_image": round(r["fp"] / max(1, len(images)), 4), "ground_truth": gt,
                "per_class": {n: {"ground_truth": c.gt, "recall": round(c.found / c.gt, 4) if c.gt else None,
                                  "kind_right": round(c.kind_right / c.gt, 4) if c.gt else None}
                              for n, c in r["classes"].items()}}

    out = {"images": len(images), **summary(res[0.5]), "iou30": summary(res[0.3]),
           "ms_per_frame": round(statistics.median(times), 2) if times else None,
           "size": f"{size[0]}x{size[1]}", "ignored_smaller_than_px": [min_width, min_height]}
    return out
