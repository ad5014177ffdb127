"""``sarbot bench``: benchmarks that print figures (speed is measured here, not in tests)."""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from sarbot.config import Config, load_config
from sarbot.perception.camera import StereoCamera


def _time(fn, repeat: int) -> tuple[float, object]:
    """Median wall time (ms) of ``fn()`` over ``repeat`` runs after one warm-up, and its last result."""
    out = fn()
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append((time.perf_counter() - t) * 1e3)
    return statistics.median(times), out


def _bench_pair(config: Config, source: str | None, width: int, height: int):
    """A stereo pair and camera at ``width`` × ``height``: from a dataset's first frame, or synthetic."""
    import cv2

    if source:
        from sarbot.perception.stereo_dataset import open_stereo_dataset, read_image

        frame = open_stereo_dataset(source).frames[0]
        left, right = read_image(frame.left), read_image(frame.right)
        camera = frame.camera
        if camera.size != (width, height):
            left = cv2.resize(left, (width, height), interpolation=cv2.INTER_AREA)
            right = cv2.resize(right, (width, height), interpolation=cv2.INTER_AREA)
            camera = camera.scaled(width, height)
        return left, right, camera, f"{Path(source).name}:{frame.name}"
    from sarbot.perception.synthetic import Box, render_pair

    camera = StereoCamera.from_config(config.camera).scaled(width, height)
    boxes = (Box(0.3, 4.0, 1.0, 0.6, 0.8), Box(-1.5, 2.5, 0.5, 0.5, 0.4), Box(2.0, 7.0, 2.0, 1.0, 1.5))
    pair = render_pair(camera, boxes, seed=0)
    return pair.left, pair.right, camera, "synthetic plane + boxes"


def bench_traversability(config: Config, sizes: list[tuple[int, int]], repeat: int, source: str | None) -> list[dict]:
    """Per-stage median times (ms) of the traversability pipeline at each image size."""
    from sarbot.perception.traversability import (
        TraversabilityEstimator,
        classify,
        ground_band,
        obstacle_function,
    )
    from sarbot.perception.vdisparity import disparity_bins, fit_ground_line, v_disparity

    rows = []
    for width, height in sizes:
        left, right, camera, label = _bench_pair(config, source, width, height)
        est = TraversabilityEstimator(camera, config.traversability, config.stereo)
        tp = config.traversability
        t_disp, disp = _time(lambda: est.matcher.compute(left, right), repeat)
        nbins = est.matcher.max_disparity + 2
        t_bins, bins = _time(lambda: disparity_bins(disp, nbins), repeat)
        t_vd, vdisp = _time(lambda: v_disparity(disp, nbins, bins), repeat)
        t_hough, fit = _time(lambda: fit_ground_line(vdisp, camera, tp.ground), repeat)
        if fit.line is None:
            raise ValueError(f"benchmark frame {label} at {width}x{height} has no ground line: {fit.reason}")

        def masks():
            band = ground_band(fit.line, camera, tp)
            labels = classify(disp, *band)
            return obstacle_function(disp, labels, camera, tp, fit.line.horizon_row, bins)

        t_masks, _ = _time(masks, repeat)
        t_total, _ = _time(lambda: est.process(left, right), repeat)
        rows.append(
            {
                "size": f"{width}x{height}",
                "frame": label,
                "disparity_ms": round(t_disp, 2),
                "v_disparity_ms": round(t_bins + t_vd, 2),
                "hough_ms": round(t_hough, 2),
                "masks_ms": round(t_masks, 2),
                "total_ms": round(t_total, 2),
                "repeat": repeat,
            }
        )
        print(f"  {width}x{height}: total {t_total:.1f} ms", file=sys.stderr)
    return rows


def _print_table(rows: list[dict], columns: list[str]) -> None:
    widths = [max(len(c), *(len(str(r[c])) for r in rows)) for c in columns]
    print("  ".join(c.ljust(w) for c, w in zip(columns, widths)))
    for r in rows:
        print("  ".join(str(r[c]).ljust(w) for c, w in zip(columns, widths)))


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must be WIDTHxHEIGHT, e.g. 640x480, got {text!r}") from None
    if w <= 0 or h <= 0:
        raise argparse.ArgumentTypeError(f"size must be positive, got {text!r}")
    return w, h


def _traversability_cmd(args: argparse.Namespace) -> int:
    from sarbot.cli import print_json

    config = load_config(args.config)
    import cv2

    print(f"OpenCV {cv2.__version__}, {cv2.getNumThreads()} threads; {args.repeat} runs per stage", file=sys.stderr)
    rows = bench_traversability(config, args.size, args.repeat, args.dataset)
    if args.json:
        print_json({"benchmark": "traversability", "threads": cv2.getNumThreads(), "rows": rows})
    else:
        _print_table(rows, ["size", "disparity_ms", "v_disparity_ms", "hough_ms", "masks_ms", "total_ms", "frame"])
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    bench = sub.add_parser("bench", help="benchmarks (print timing tables)")
    bsub = bench.add_subparsers(dest="bench_command", required=True)
    trav = bsub.add_parser("traversability", help="per-stage times of the stereo traversability pipeline")
    trav.add_argument("--size", type=_size, action="append", help="image size WxH (repeatable; default 640x480 and 1242x375)")
    trav.add_argument("--repeat", type=int, default=30, help="timed runs per stage (median reported)")
    trav.add_argument("--dataset", default=None, help="take the first frame of this stereo dataset (default: synthetic scene)")
    trav.add_argument("--json", action="store_true", help="print one JSON object")
    trav.set_defaults(func=_traversability_cmd, size=None)

    def fix_sizes(args):
        args.size = args.size or [(640, 480), (1242, 375)]
        return _traversability_cmd(args)

    trav.set_defaults(func=fix_sizes)
