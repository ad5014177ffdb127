"""Detection evaluation (``sarbot eval victims``): recall, precision and false positives per image.

A ground-truth box is *found* when a detection overlaps it with IoU ≥ the
threshold (any kind; per-class recall also says whether the kind was right).
A ``victim`` box (a person lying whose orientation is not known, from a class map)
is found only by a detection of a lying kind (head-left, head-right, other pose),
either orientation.
A detection is a false positive when it overlaps no ground-truth box that well.
Ground-truth boxes too small for the detector's smallest window (narrower than
``min_width`` or lower than ``min_height`` px), cut by the image border, or of the
class ``ignore`` (a class map's "don't care" boxes, VOC's difficult, COCO's crowd) are
*ignored*: they count neither as missed nor, when matched, as false positives.
Images are resized to 640 × 480 first (boxes scaled alike), as the figures are quoted.
Per class, ``across`` gives the recall of the boxes at least :data:`ACROSS_RATIO` times
wider than tall in the dataset's own pixels (bodies lying across the view).

The curve (:func:`curve`) applies the same rules at every score the detections have:
each detection keeps its stage's own score (the box head's victim probability, the
network's heat, the verifier's score), so the curve mixes their scales; its lowest
point is the detector as configured.
"""

from __future__ import annotations

import statistics
import time
from dataclasses import dataclass

import cv2
import numpy as np

from sarbot.victims.data import IGNORE, LYING_KINDS, VICTIM, YoloDataset, iou
from sarbot.victims.detect import VictimDetector

KIND_FOR_CLASS = {"head-left": ("head-left",), "head-right": ("head-right",), "standing": ("upper-body", "standing"),
                  "other-pose": None, VICTIM: LYING_KINDS}
FINDS = {VICTIM: LYING_KINDS}  # classes found only by these kinds (else by any)
ACROSS_RATIO = 1.3  # a box this many times wider than tall: a body lying across the view
FP_PER_IMAGE_POINTS = (0.1, 0.3, 0.5)


@dataclass
class _Counts:
    gt: int = 0
    found: int = 0
    kind_right: int = 0
    across: int = 0
    across_found: int = 0


def evaluate(detector: VictimDetector, ds: YoloDataset, size: tuple[int, int] = (640, 480), min_width: float = 30.0,
             min_height: float = 8.0, priors_fn=None, limit: int | None = None, log=None, every: int = 100,
             only_across: bool = False) -> dict:
    """Figures at IoU ≥ 0.5 (top level) and ≥ 0.3 (``iou30``), per class, and ``ms_per_frame`` (median).
    ``only_across``: only the boxes lying across the view count; the others are "don't care" (as ignored boxes).
    ``priors_fn(image_record, img)`` → search priors (stereo-guided; e.g. :func:`sarbot.victims.detect.priors.dataset_priors`).
    With ``log`` (a text stream) a progress line every ``every`` images: images done, recall so far, time."""
    from sarbot.victims.checks import read_image

    if limit is not None and (isinstance(limit, bool) or not isinstance(limit, int) or limit < 1):
        raise ValueError(f"--limit must be a whole number >= 1 (the first N images), got {limit}")
    if len(size) != 2 or min(size) < 1:
        raise ValueError(f"evaluation size must be (width, height) px >= 1, got {size}")
    names = ds.classes or [str(i) for i in sorted({b.cls for im in ds.images for b in im.boxes})]
    res = {t: {"tp": 0, "fp": 0, "classes": {n: _Counts() for n in names if n != IGNORE}} for t in (0.5, 0.3)}
    times = []
    scores_gt, scores_tp, scores_fp = [], [], []  # at IoU 0.5: best finding score per counted box; scores of TP / FP detections
    n_ignored = 0
    images = ds.images[:limit] if limit else ds.images
    start = time.perf_counter()
    for no, im in enumerate(images, 1):
        img = read_image(im.path, "image")
        sx, sy = size[0] / img.shape[1], size[1] / img.shape[0]
        if (img.shape[1], img.shape[0]) != size:
            img = cv2.resize(img, size, interpolation=cv2.INTER_AREA)
        gt, ignore, cls, across = [], [], [], []
        for b in im.boxes:
            box = (b.x0 * sx, b.y0 * sy, b.w * sx, b.h * sy)
            small = box[2] < min_width or box[3] < min_height
            cut = b.x0 <= 0.5 or b.y0 <= 0.5 or b.x1 >= im.width - 0.5 or b.y1 >= im.height - 0.5
            name = ds.classes[b.cls] if ds.classes else str(b.cls)  # unnamed: by number (ids need not be 0..n-1)
            lies_across = b.w >= ACROSS_RATIO * b.h
            gt.append(box)
            ignore.append(small or cut or name == IGNORE or (only_across and not lies_across))
            n_ignored += int(name == IGNORE)
            cls.append(name)
            across.append(lies_across)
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
                c.across += int(across[j])
                hits = np.flatnonzero(m[:, j] >= t) if len(dets) else []
                finds = FINDS.get(cls[j])
                if finds is not None:
                    hits = [i for i in hits if dets[i].kind in finds]
                if t == 0.5:
                    scores_gt.append(max((dets[i].score for i in hits), default=-np.inf))
                if len(hits):
                    c.found += 1
                    c.across_found += int(across[j])
                    want = KIND_FOR_CLASS.get(cls[j])
                    c.kind_right += int(want is None or any(dets[i].kind in want for i in hits))
            for i in range(len(dets)):
                if len(gt) and np.any(m[i] >= t):
                    tp = not all(ignore[j] for j in np.flatnonzero(m[i] >= t))
                    r["tp"] += int(tp)
                    if t == 0.5 and tp:
                        scores_tp.append(dets[i].score)
                else:
                    r["fp"] += 1
                    if t == 0.5:
                        scores_fp.append(dets[i].score)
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
                                  "kind_right": round(c.kind_right / c.gt, 4) if c.gt else None,
                                  "across": {"ground_truth": c.across,
                                             "recall": round(c.across_found / c.across, 4) if c.across else None}}
                              for n, c in r["classes"].items() if c.gt or not mapped}}

    mapped = IGNORE in names  # a class map's fixed class list: classes without boxes left out
    pr = curve(np.array(scores_gt), np.array(scores_tp), np.array(scores_fp), len(images))
    out = {"images": len(images), **summary(res[0.5]), "iou30": summary(res[0.3]),
           "recall_at_fp_per_image": {f"{x:g}": recall_at(pr, x) for x in FP_PER_IMAGE_POINTS},
           "ignored_boxes": n_ignored,
           "ms_per_frame": round(statistics.median(times), 2) if times else None,
           "size": f"{size[0]}x{size[1]}", "ignored_smaller_than_px": [min_width, min_height], "_curve": pr}
    return out


def curve(gt_best: np.ndarray, tp: np.ndarray, fp: np.ndarray, images: int) -> dict:
    """Recall, precision and FP per image (IoU ≥ 0.5) with only the detections scoring ≥ each threshold
    kept: ``gt_best`` each counted box's best score among the detections finding it (−inf: none),
    ``tp`` / ``fp`` the scores of the true / false positive detections. Thresholds from high to low."""
    th = np.unique(np.concatenate([gt_best[np.isfinite(gt_best)], tp, fp]))[::-1]
    n = max(1, len(gt_best))
    rec = np.array([(gt_best >= s).sum() / n for s in th])
    ntp = np.array([(tp >= s).sum() for s in th])
    nfp = np.array([(fp >= s).sum() for s in th])
    prec = np.where(ntp + nfp > 0, ntp / np.maximum(1, ntp + nfp), 1.0)
    return {"threshold": th, "recall": rec, "precision": prec, "fp_per_image": nfp / max(1, images),
            "ground_truth": len(gt_best)}


def recall_at(pr: dict, fp_per_image: float) -> float | None:
    """The highest recall on the curve at no more than ``fp_per_image`` false positives per image."""
    ok = pr["fp_per_image"] <= fp_per_image + 1e-12
    if not pr["ground_truth"]:
        return None
    return round(float(pr["recall"][ok].max()), 4) if ok.any() else 0.0


def draw_curve(pr: dict, out, title: str, point: dict | None = None) -> None:
    """The curve as a PNG (written to a temporary name, then renamed): precision against recall, and
    recall against false positives per image; ``point`` (recall, fp_per_image, precision) marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from sarbot.victims.checks import atomic_path

    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4.2), dpi=100)
    a.plot(pr["recall"], pr["precision"], "-", c="tab:blue", lw=1.5, drawstyle="steps-post")
    b.plot(pr["fp_per_image"], pr["recall"], "-", c="tab:blue", lw=1.5, drawstyle="steps-post")
    if point is not None and point.get("recall") is not None:
        a.scatter([point["recall"]], [point["precision"] or 0.0], c="tab:red", zorder=5, label="as configured")
        b.scatter([point["fp_per_image"]], [point["recall"]], c="tab:red", zorder=5, label="as configured")
        a.legend(fontsize=8)
    b.axvline(0.3, c="0.6", ls=":", lw=1)
    a.set(xlabel="recall", ylabel="precision", xlim=(0, 1), ylim=(0, 1.02), title="precision-recall")
    b.set(xlabel="false positives per image", ylabel="recall", ylim=(0, 1.02), title="recall against FP per image")
    b.set_xlim(0, max(0.6, float(pr["fp_per_image"].max()) * 1.05 if len(pr["fp_per_image"]) else 0.6))
    for ax in (a, b):
        ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    try:
        with atomic_path(out) as tmp:
            fig.savefig(tmp, format="png")
    finally:
        plt.close(fig)
