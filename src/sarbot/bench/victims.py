"""``sarbot bench detect`` and ``sarbot bench train-cascade``: the victim detector's and the cascade trainer's times."""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

MAX_JOBS = 64  # worker processes: more only thrash a machine (and a typo of 1000 would start them all)


def bench_training(jobs: int = 2, seed: int = 0) -> list[dict]:
    """Train a fixed small cascade (synthetic data: 200 images 320 x 240 with bodies and body-like
    distractors; 24 x 8 window, BASIC, 5,000 features per stage, 2,000 negatives, 6 stages) and time each stage (s)."""
    from sarbot.config import VictimsTrainConfig
    from sarbot.victims.cascade.train import train_cascade
    from sarbot.victims.checks import whole
    from sarbot.victims.data import (
        PositiveSpec,
        backgrounds,
        positive_windows,
        read_yolo_dataset,
    )
    from sarbot.victims.synthetic import make_yolo_dataset

    whole("--jobs", jobs, 1, MAX_JOBS)
    with tempfile.TemporaryDirectory() as tmp:
        root = make_yolo_dataset(Path(tmp) / "ds", n_images=200, seed=seed, size=(320, 240), distractors=40)
        ds = read_yolo_dataset(root)
        spec = PositiveSpec(tuple(ds.class_ids(["head-left"])), tuple(ds.class_ids(["head-right"])), jitter=5)
        pos, _ = positive_windows(ds, spec, (24, 8), np.random.default_rng(seed))
        params = VictimsTrainConfig(width=24, height=8, mode="BASIC", stages=6, num_neg=2000, features_per_stage=5000,
                                    max_weak_count=50, max_per_image=100, jobs=jobs, seed=seed)
        res = train_cascade(pos, backgrounds(ds), params, log=sys.stderr)
    return [{"stage": r.stage + 1, "positives": r.positives, "negatives": r.negatives, "weak": r.weak,
             "mining_s": r.mining_s, "features_s": r.features_s, "boosting_s": r.boosting_s, "total_s": r.seconds}
            for r in res.reports]


def detector_variants(cfg) -> dict[str, list[str]]:
    """The chains timed (``VictimsConfig`` ``cfg``): the configured one, without the upper body, the
    upper body alone, and with the network, the network (and its second look) alone and the cascades alone."""
    chain = list(cfg.stages)

    def without(*names):
        return [s for s in chain if s not in names]

    out = {"fused": chain, "lying only": without("upper_body"), "upper body only": [s for s in chain if s == "upper_body"]}
    if "network" in chain:
        out.update({"network only": without("lying_cascade", "person_cascade", "upper_body"),
                    "cascades only": without("network", "box_head", "network_verifier")})
    return out


def bench_detection(dataset: Path, full_cfg, frames: int = 30, repeat: int = 3) -> list[dict]:
    """Median and 90th-percentile ms per 640 x 480 frame of the detector (:func:`detector_variants`),
    whole-frame and stereo-guided.

    The ground line and disparity come from the traversability pipeline (which runs anyway) and
    are not timed here; each frame is detected once untimed, then ``repeat`` times timed.
    """
    import cv2

    from sarbot.perception.traversability import TraversabilityEstimator
    from sarbot.victims.checks import input_dir, read_camera, read_image, whole
    from sarbot.victims.data import IMAGE_SUFFIXES
    from sarbot.victims.detect import build_detector

    whole("--frames", frames, 1)
    whole("repeat", repeat, 1)
    cfg = full_cfg.victims
    dataset = input_dir(dataset, "dataset", expected="an export of 'sarbot sim export-victims' (images/, right/, calib.yaml)")
    cam = read_camera(dataset / "calib.yaml").scaled(640, 480)
    est = TraversabilityEstimator(cam, full_cfg.traversability, full_cfg.stereo)
    images = input_dir(dataset / "images", "left images folder", expected="the export's images/")
    input_dir(dataset / "right", "right images folder", expected="the export's right/ (the stereo partner of each image)")
    names = sorted(p for p in images.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)[:frames]
    if not names:
        raise ValueError(f"{images}: holds no images; expected the export's left images ({', '.join(IMAGE_SUFFIXES)})")
    pairs = [(read_image(p, "left image"), read_image(dataset / "right" / p.name, "right image")) for p in names]
    data = []
    for p, (left, right) in zip(names, pairs):
        left = cv2.resize(left, cam.size, interpolation=cv2.INTER_AREA)
        right = cv2.resize(right, cam.size, interpolation=cv2.INTER_AREA)
        res = est.process(left, right)
        data.append((left, res.line, res.disparity))
    rows = []
    for name, stages in detector_variants(cfg).items():
        with build_detector(cfg, stages) as det:
            for guided in (False, True):
                times = []
                for left, line, disp in data:
                    priors = det.priors(line, cam, disp) if guided else None
                    det.detect(left, priors)
                    for _ in range(repeat):
                        t0 = time.perf_counter()
                        det.detect(left, priors)
                        times.append((time.perf_counter() - t0) * 1e3)
                rows.append({"detector": name, "stereo_guided": guided, "ms_median": round(statistics.median(times), 1),
                             "ms_p90": round(float(np.percentile(times, 90)), 1), "frames": len(data)})
    return rows
