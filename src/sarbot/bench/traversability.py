"""``sarbot bench traversability``: per-stage timing of the stereo traversability pipeline."""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import numpy as np

from sarbot.config import Config
from sarbot.perception.camera import StereoCamera


def _bench_pair(config: Config, source: str | None, width: int, height: int):
    """A stereo pair and camera at ``width`` × ``height``: from a dataset's first frame, or synthetic."""
    import cv2

    if source:
        from sarbot.perception.stereo_dataset import StereoDataset, open_stereo_dataset, read_pair

        dataset = source if isinstance(source, StereoDataset) else open_stereo_dataset(source)
        frame = dataset.frames[0]
        left, right = read_pair(frame)
        camera = frame.camera
        if camera.size != (width, height):
            left = cv2.resize(left, (width, height), interpolation=cv2.INTER_AREA)
            right = cv2.resize(right, (width, height), interpolation=cv2.INTER_AREA)
            camera = camera.scaled(width, height)
        return left, right, camera, f"{Path(dataset.root).name}:{frame.name}"
    from sarbot.perception.synthetic import DEMO_BOXES, render_pair

    camera = StereoCamera.from_config(config.camera).scaled(width, height)
    pair = render_pair(camera, DEMO_BOXES, seed=0)
    return pair.left, pair.right, camera, "synthetic plane + boxes"


def bench_traversability(config: Config, sizes: list[tuple[int, int]], repeat: int, source=None) -> list[dict]:
    """Median per-stage and whole-pipeline times (ms) of the traversability pipeline at each size.

    Stage times are the pipeline's own (``TraversabilityResult.timings_ms``):
    disparity (SGBM, incl. grey conversion and invalid marking), v_disparity
    (binning + histogram), hough (line search + refinement), masks (ground profile,
    band, labels, obstacle function). ``total_ms`` is the wall time of
    ``TraversabilityEstimator.process``, validation included. ``source``: a stereo dataset (its path or
    the opened :class:`~sarbot.perception.stereo_dataset.StereoDataset`) whose first frame is timed, else
    the synthetic scene.
    """
    if isinstance(repeat, bool) or not isinstance(repeat, int) or repeat < 1:
        raise ValueError(f"repeat must be a whole number >= 1, got {repeat!r}")
    from sarbot.perception.traversability import TraversabilityEstimator

    rows = []
    for width, height in sizes:
        left, right, camera, label = _bench_pair(config, source, width, height)
        est = TraversabilityEstimator(camera, config.traversability, config.stereo)
        result = est.process(left, right)  # warm-up
        if not result.ground_line_found:
            raise ValueError(f"benchmark frame {label} at {width}x{height} has no ground line: {result.status}")
        stages: dict[str, list[float]] = {k: [] for k in result.timings_ms}
        totals = []
        for _ in range(repeat):
            t = time.perf_counter()
            result = est.process(left, right)
            totals.append((time.perf_counter() - t) * 1e3)
            for k, v in result.timings_ms.items():
                stages[k].append(v)
        row = {"size": f"{width}x{height}", "frame": label, "disparities": est.matcher.num_disparities}
        row |= {f"{k}_ms": round(statistics.median(v), 2) for k, v in stages.items()}
        row |= {"total_ms": round(statistics.median(totals), 2), "total_p90_ms": round(float(np.percentile(totals, 90)), 2), "repeat": repeat}
        rows.append(row)
        print(f"  {width}x{height}: total {row['total_ms']:.1f} ms (median of {repeat})", file=sys.stderr)
    return rows
