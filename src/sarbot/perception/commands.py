"""``sarbot traversability show|eval``: the stereo traversability pipeline from the command line."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import cv2
import numpy as np

from sarbot.config import load_config
from sarbot.perception.camera import load_camera
from sarbot.perception.stereo_dataset import evaluate_traversability, open_stereo_dataset, read_image
from sarbot.perception.traversability import TraversabilityEstimator, TraversabilityResult
from sarbot.perception.viz import colorize_disparity, obstacle_overlay, vdisparity_picture


def write_pictures(out: Path, prefix: str, left: np.ndarray, result: TraversabilityResult) -> list[Path]:
    """Write the disparity, v-disparity-with-lines and obstacle-overlay PNGs; returns their paths."""
    out.mkdir(parents=True, exist_ok=True)
    pictures = {
        "disparity": colorize_disparity(result.disparity),
        "vdisparity": vdisparity_picture(result),
        "overlay": obstacle_overlay(left, result),
    }
    paths = []
    for name, image in pictures.items():
        path = out / f"{prefix}{name}.png"
        if not cv2.imwrite(str(path), image):
            raise ValueError(f"cannot write {path}")
        paths.append(path)
    return paths


def _summary(result: TraversabilityResult, camera) -> dict:
    line = result.line
    return {
        "ground_line_found": result.ground_line_found,
        "status": result.status,
        "slope_px_per_row": round(line.slope, 5) if line else None,
        "horizon_row": round(line.horizon_row, 2) if line else None,
        "camera_height_m": round(line.camera_height_m(camera), 4) if line else None,
        "pitch_rad": round(line.pitch_rad(camera), 5) if line else None,
        "valid_disparity_fraction": round(float(np.isfinite(result.disparity).mean()), 4),
        "obstacle_fraction": round(float(result.masks()["obstacle"].mean()), 4),
        "traversable_fraction": round(float(result.masks()["traversable"].mean()), 4),
        "timings_ms": {k: round(v, 2) for k, v in result.timings_ms.items()},
    }


def _show(args: argparse.Namespace) -> int:
    from sarbot.cli import print_json

    config = load_config(args.config)
    left = read_image(Path(args.left))
    right = read_image(Path(args.right))
    camera = load_camera(args.calib, (left.shape[1], left.shape[0]))
    result = TraversabilityEstimator(camera, config.traversability, config.stereo).process(left, right)
    paths = write_pictures(Path(args.out), "", left, result)
    summary = _summary(result, camera) | {"pictures": [str(p) for p in paths]}
    if args.json:
        print_json(summary)
    else:
        if result.line:
            print(
                f"ground line: d = {result.line.slope:.4f}·(v − {result.line.horizon_row:.1f}); camera "
                f"{summary['camera_height_m']:.3f} m high, pitched {math.degrees(summary['pitch_rad']):.2f}° down"
            )
        else:
            print(f"no ground line: {result.status} (view treated as unknown/blocked)")
        print("stage times: " + ", ".join(f"{k} {v:.1f} ms" for k, v in result.timings_ms.items()))
        for p in paths:
            print(f"wrote {p}")
    return 0


def _eval(args: argparse.Namespace) -> int:
    from sarbot.cli import print_json

    config = load_config(args.config)
    dataset = open_stereo_dataset(args.dataset)
    on_frame = None
    if args.out:
        out = Path(args.out)

        def on_frame(frame, result, left, row):  # noqa: ARG001 - signature fixed by evaluate_traversability
            write_pictures(out, f"{frame.name}_", left, result)

    report = evaluate_traversability(dataset, config, args.max_range, args.limit, on_frame, progress=not args.quiet)
    if args.json:
        print_json(report)
        return 0
    print(f"{report['layout']} dataset {report['dataset']}: {report['frames']} frames at {report['image_size']}")
    print(f"  ground line found     {report['ground_line_found']}/{report['frames']}")
    print(f"  ms per frame (median) {report['ms_per_frame']}")
    for key in ("road_recall", "road_recall_min", "obstacle_precision", "obstacle_recall", "obstacle_iou", "unknown_fraction"):
        if report.get(key) is not None:
            print(f"  {key:<21} {report[key]:.4f}")
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    trav = sub.add_parser("traversability", help="stereo terrain traversability (v-disparity)")
    tsub = trav.add_subparsers(dest="trav_command", required=True)

    show = tsub.add_parser("show", help="run on one rectified pair and write the pictures")
    show.add_argument("left", help="left rectified image")
    show.add_argument("right", help="right rectified image")
    show.add_argument("--calib", required=True, help="camera model: sarbot YAML or KITTI calibration .txt")
    show.add_argument("--out", required=True, help="directory for disparity.png, vdisparity.png, overlay.png")
    show.add_argument("--json", action="store_true", help="print one JSON object")
    show.set_defaults(func=_show)

    ev = tsub.add_parser("eval", help="evaluate on a KITTI-road or sarbot stereo dataset")
    ev.add_argument("dataset", help="dataset root (KITTI road layout or sarbot stereo layout)")
    ev.add_argument("--json", action="store_true", help="print one JSON object")
    ev.add_argument("--max-range", type=float, default=None, metavar="M", help="score obstacles only within M metres (needs GT disparity)")
    ev.add_argument("--limit", type=int, default=None, metavar="N", help="only the first N frames")
    ev.add_argument("--out", default=None, metavar="DIR", help="write the pictures of every frame here")
    ev.add_argument("--quiet", action="store_true", help="no progress on stderr")
    ev.set_defaults(func=_eval)
