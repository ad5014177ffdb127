"""``sarbot traversability show|demo``, ``sarbot eval traversability``, ``sarbot bench traversability``:
the stereo traversability pipeline from the command line."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import cv2

from sarbot.cli._outputs import staged_files
from sarbot.config import load_config
from sarbot.perception.camera import load_camera
from sarbot.perception.stereo_dataset import open_stereo_dataset, read_image
from sarbot.perception.traversability import TraversabilityEstimator
from sarbot.perception.viz import write_pictures


def _show(args: argparse.Namespace) -> int:
    from sarbot.cli._common import print_json

    config = load_config(args.config)
    left = read_image(Path(args.left))
    right = read_image(Path(args.right))
    if right.shape[:2] != left.shape[:2]:
        raise ValueError(f"right image {args.right} is {right.shape[1]}x{right.shape[0]} px, the left image {args.left} "
                         f"{left.shape[1]}x{left.shape[0]}; expected a rectified pair of one size")
    camera = load_camera(args.calib, (left.shape[1], left.shape[0]))
    with staged_files(args.out, "--out") as stage:
        try:
            result = TraversabilityEstimator(camera, config.traversability, config.stereo).process(left, right)
        except ValueError as err:
            raise ValueError(f"pair {args.left}, {args.right}: {err}") from None
        paths = [Path(args.out) / p.name for p in write_pictures(stage, "", left, result)]
    summary = result.summary(camera) | {"pictures": [str(p) for p in paths]}
    if args.json:
        print_json(summary)
    else:
        if result.line:
            print(
                f"ground line: d = {result.line.slope:.4f}·(v − {result.line.horizon_row:.1f}); camera "
                f"{summary['camera_height_m']:.3f} m above the ground, pitch {math.degrees(summary['pitch_rad']):+.2f}° "
                "(positive = looking down)"
            )
        else:
            print(f"no ground line: {result.status} (view treated as unknown/blocked)")
        print("stage times: " + ", ".join(f"{k} {v:.1f} ms" for k, v in result.timings_ms.items()))
        for p in paths:
            print(f"wrote {p}")
    return 0


def _eval(args: argparse.Namespace) -> int:
    from contextlib import nullcontext

    from sarbot.cli._common import print_json
    from sarbot.evaluation.traversability import check_ground_truth, check_options, evaluate_traversability

    check_options(args.max_range, args.limit, args.min_height, names=("--max-range", "--limit", "--min-height"))
    config = load_config(args.config)
    dataset = open_stereo_dataset(args.dataset)
    check_ground_truth(dataset, args.max_range, args.min_height, names=("--max-range", "--min-height"))
    min_height = args.min_height if args.min_height is not None else config.traversability.roughness_m
    with staged_files(args.out, "--out") if args.out else nullcontext() as stage:
        on_frame = None
        if stage is not None:

            def on_frame(frame, result, left, row):  # noqa: ARG001 - signature fixed by evaluate_traversability
                write_pictures(stage, f"{frame.name}_", left, result)

        report = evaluate_traversability(
            dataset,
            config,
            max_range_m=args.max_range,
            limit=args.limit,
            min_height_m=min_height or None,
            on_frame=on_frame,
            progress=not args.quiet,
        )
    if args.json:
        print_json(report)
        return 0
    print(f"{report['layout']} dataset {report['dataset']}: {report['frames']} frames at {report['image_size']}")
    print(f"  ground line found     {report['ground_line_found']}/{report['frames']}")
    print(f"  ms per frame (median) {report['ms_per_frame']}")
    for key in ("road_recall", "road_recall_min", "obstacle_precision", "obstacle_recall", "obstacle_iou", "unknown_fraction"):
        if report.get(key) is not None:
            print(f"  {key:<21} {report[key]:.4f}")
    near = report["within_10m"]
    if near["obstacle_precision"] is not None or near["obstacle_recall"] is not None:
        print("  within 10 m: " + ", ".join(f"{k.replace('obstacle_', '')} {v:.4f}" for k, v in near.items() if v is not None))
    if report["min_obstacle_height_m"]:
        print(f"  (obstacle pixels lower than {report['min_obstacle_height_m']} m above the terrain not scored)")
    return 0


def _demo(args: argparse.Namespace) -> int:
    """Synthetic scene at the configured rig: the whole pipeline, pictures and a summary."""
    from sarbot.cli._common import print_json
    from sarbot.evaluation.traversability import evaluate_synthetic
    from sarbot.perception.synthetic import DEMO_BOXES

    if args.seed < 0:
        raise ValueError(f"--seed must be >= 0, got {args.seed}")
    config = load_config(args.config)
    out = Path(args.out)
    with staged_files(out, "--out") as stage:
        pair, result, figures = evaluate_synthetic(config, args.seed)
        camera = pair.camera
        paths = [out / p.name for p in write_pictures(stage, "", pair.left, result)]
        for name, image in (("left", pair.left), ("right", pair.right)):
            if not cv2.imwrite(str(stage / f"{name}.png"), image):
                raise ValueError(f"cannot write {out / name}.png")
    summary = figures | {"pictures": [str(p) for p in paths]}
    if args.json:
        print_json(summary)
        return 0
    print(f"synthetic scene: plane + {len(DEMO_BOXES)} boxes, {camera.width}x{camera.height}, camera {camera.height_m} m high, pitch {camera.pitch_rad} rad")
    for key in ("status", "camera_height_m", "pitch_rad", "obstacle_precision", "obstacle_recall"):
        print(f"  {key:<20} {summary[key]}")
    print("  stage times: " + ", ".join(f"{k} {v:.1f} ms" for k, v in result.timings_ms.items()))
    print(f"  pictures in {out}/")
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

    demo = tsub.add_parser("demo", help="run on a rendered synthetic scene with known geometry and write the pictures")
    demo.add_argument("--out", default="out/traversability-demo", help="directory for the pictures")
    demo.add_argument("--seed", type=int, default=0, help="texture seed")
    demo.add_argument("--json", action="store_true", help="print one JSON object")
    demo.set_defaults(func=_demo)


def _print_table(rows: list[dict], columns: list[str]) -> None:
    widths = [max(len(c), *(len(str(r[c])) for r in rows)) for c in columns]
    print("  ".join(c.ljust(w) for c, w in zip(columns, widths)))
    for r in rows:
        print("  ".join(str(r[c]).ljust(w) for c, w in zip(columns, widths)))


DEFAULT_SIZES = [(640, 480), (1242, 375)]  # the robot's rig and KITTI


BENCH_SIZE_PX = (32, 8192)  # the smallest image the matcher and the ground line work on, the largest benchmarked
MAX_REPEAT = 10000


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must be WIDTHxHEIGHT, e.g. 640x480, got {text!r}") from None
    if w <= 0 or h <= 0:
        raise argparse.ArgumentTypeError(f"size must be positive, got {text!r}")
    lo, hi = BENCH_SIZE_PX
    if not (lo <= w <= hi and lo <= h <= hi):
        raise argparse.ArgumentTypeError(f"size {w}x{h}: expected a width and height of {lo} to {hi} px each")
    return w, h


def _traversability_cmd(args: argparse.Namespace) -> int:
    from sarbot.cli._common import print_json

    if not 1 <= args.repeat <= MAX_REPEAT:
        raise ValueError(f"--repeat must be 1 to {MAX_REPEAT} timed runs, got {args.repeat}")
    config = load_config(args.config)
    dataset = open_stereo_dataset(args.dataset) if args.dataset else None  # checked before the work starts
    print(f"OpenCV {cv2.__version__}, {cv2.getNumThreads()} threads; {args.repeat} runs per stage", file=sys.stderr)
    from sarbot.bench.traversability import bench_traversability

    rows = bench_traversability(config, args.size or DEFAULT_SIZES, args.repeat, dataset)
    if args.json:
        print_json({"benchmark": "traversability", "threads": cv2.getNumThreads(), "rows": rows})
    else:
        _print_table(rows, ["size", "disparities", "disparity_ms", "v_disparity_ms", "hough_ms", "masks_ms", "total_ms", "total_p90_ms", "frame"])
    return 0


def add_bench(bsub: argparse._SubParsersAction) -> None:
    """``sarbot bench traversability``."""
    trav = bsub.add_parser("traversability", help="per-stage times of the stereo traversability pipeline")
    trav.add_argument("--size", type=_size, action="append", help="image size WxH (repeatable; default 640x480 and 1242x375)")
    trav.add_argument("--repeat", type=int, default=30, help="timed runs per stage (median reported)")
    trav.add_argument("--dataset", default=None, help="take the first frame of this stereo dataset (default: synthetic scene)")
    trav.add_argument("--json", action="store_true", help="print one JSON object")
    trav.set_defaults(func=_traversability_cmd)


def add_eval(esub: argparse._SubParsersAction) -> None:
    """``sarbot eval traversability``."""
    ev = esub.add_parser("traversability", help="evaluate on a KITTI-road or sarbot stereo dataset")
    ev.add_argument("dataset", help="dataset root (KITTI road layout or sarbot stereo layout)")
    ev.add_argument("--json", action="store_true", help="print one JSON object")
    ev.add_argument("--max-range", type=float, default=None, metavar="M", help="score obstacles only within M metres (needs GT disparity)")
    ev.add_argument(
        "--min-height",
        type=float,
        default=None,
        metavar="M",
        help="do not score obstacle pixels lower than M above the terrain (needs height GT; "
        "default: the config's roughness_m, the robot's step; 0 scores all)",
    )
    ev.add_argument("--limit", type=int, default=None, metavar="N", help="only the first N frames")
    ev.add_argument("--out", default=None, metavar="DIR", help="write the pictures of every frame here")
    ev.add_argument("--quiet", action="store_true", help="no progress on stderr")
    ev.set_defaults(func=_eval)
