"""``sarbot sim``: list the scenarios, look at a world, export datasets; ``sarbot bench sim`` measures the simulator."""

from __future__ import annotations

import argparse
import math

from sarbot.cli._outputs import check_out_dir, replaced_dir, staged_files
from sarbot.config import load_config

MAX_VIEW_FRAMES = 100
MAX_BENCH_REPEATS = 1000
MAX_BENCH_SECONDS = 3600.0


def _common(p: argparse.ArgumentParser, frames: int | None = None) -> None:
    p.add_argument("--scenario", help="scenario kind (default: config sim.scenario); see `sarbot sim list`")
    p.add_argument("--seed", type=int, help="world seed (default: config sim.seed)")
    p.add_argument("--width", type=int, help="image width in px (default: the camera config's; intrinsics scale)")
    p.add_argument("--height", type=int, help="image height in px")
    if frames is not None:
        p.add_argument("--frames", type=int, default=frames, help=f"number of frames (default {frames})")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def add_commands(subparsers) -> None:
    sim = subparsers.add_parser("sim", help="the simulated crisis site (MuJoCo)")
    sub = sim.add_subparsers(dest="sim_command", required=True, metavar="SUBCOMMAND")

    p = sub.add_parser("list", help="list the scenario kinds")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_list)

    p = sub.add_parser("waypoints", help="the scenario's default waypoint list (ENU and lat/lon)")
    p.add_argument("--scenario", help="scenario kind (default: config sim.scenario)")
    p.add_argument("--seed", type=int, help="world seed (default: config sim.seed)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_waypoints)

    p = sub.add_parser("view", help="write a top-down map and a few camera frames of a world")
    _common(p, frames=4)
    p.add_argument("--out", required=True, help="output directory")
    p.set_defaults(func=_view)

    p = sub.add_parser("export-stereo", help="stereo pairs with calibration, obstacle masks and disparity (the layout sarbot eval traversability scores)")
    p.add_argument("out", help="output directory")
    _common(p, frames=50)
    p.add_argument("--overwrite", action="store_true", help="replace a previous stereo export there (all of it)")
    p.set_defaults(func=_export_stereo)

    p = sub.add_parser("export-victims", help="images with YOLO victim labels, right images, calibration, poses, GPS, truth")
    p.add_argument("out", help="output directory")
    _common(p, frames=100)
    p.add_argument("--overwrite", action="store_true", help="replace a previous victims export there (all of it)")
    p.set_defaults(func=_export_victims)


def _check_seed(seed: int | None) -> None:
    if seed is not None and seed < 0:
        raise ValueError(f"--seed must be >= 0, got {seed}")


def _check(args, frames: tuple[int, int] | None = None) -> None:
    """The flags every simulator command shares, checked before the world is built: --seed, --width,
    --height, --frames (within ``frames``, inclusive)."""
    from sarbot.sim.world import check_image_size

    _check_seed(args.seed)
    check_image_size(getattr(args, "width", None), getattr(args, "height", None), ("--width", "--height"))
    if frames is not None and not frames[0] <= args.frames <= frames[1]:
        raise ValueError(f"--frames must be {frames[0]} to {frames[1]}, got {args.frames}")


def _sim(args):
    from sarbot.sim.scenarios import check_scenario_name
    from sarbot.sim.world import Simulator

    cfg = load_config(args.config)
    scenario = check_scenario_name(args.scenario or cfg.sim.scenario)
    seed = cfg.sim.seed if args.seed is None else args.seed
    _check_seed(seed)
    return Simulator(scenario, cfg, getattr(args, "width", None), getattr(args, "height", None)).reset(seed=seed)


def _list(args) -> int:
    from sarbot.cli._common import print_json
    from sarbot.sim.scenarios import SCENARIOS

    if args.json:
        print_json({"scenarios": [{"name": k, "description": v} for k, v in SCENARIOS.items()]})
    else:
        for k, v in SCENARIOS.items():
            print(f"{k:10s} {v}")
    return 0


def _waypoints(args) -> int:
    from sarbot.cli._common import print_json
    from sarbot.navigation.geodesy import LocalFrame
    from sarbot.sim.scenarios import check_scenario_name, generate

    cfg = load_config(args.config)
    scenario = check_scenario_name(args.scenario or cfg.sim.scenario)
    seed = cfg.sim.seed if args.seed is None else args.seed
    _check_seed(seed)
    scn = generate(scenario, seed, cfg.sim)
    frame = LocalFrame.from_config(cfg.navigation)
    pts = []
    for x, y in scn.waypoints:
        lat, lon, _ = frame.to_geodetic(x, y, 0.0)
        pts.append({"east_m": round(float(x), 3), "north_m": round(float(y), 3), "lat_deg": float(lat), "lon_deg": float(lon)})
    if args.json:
        print_json({"scenario": scenario, "seed": seed, "start": {"east_m": scn.start[0], "north_m": scn.start[1], "yaw_rad": scn.start[2]},
                    "waypoints": pts})
    else:
        for k, p in enumerate(pts):
            print(f"{k + 1:2d}  lat {p['lat_deg']:.7f}  lon {p['lon_deg']:.7f}   (E {p['east_m']:7.2f} m, N {p['north_m']:7.2f} m)")
    return 0


def _view(args) -> int:
    from pathlib import Path

    from sarbot.cli._common import print_json
    from sarbot.sim.viz import write_views

    _check(args, (0, MAX_VIEW_FRAMES))
    out = check_out_dir(args.out, "--out")
    with staged_files(out, "--out") as stage, _sim(args) as sim:
        written = [str(out / Path(p).name) for p in write_views(sim, stage, args.frames)]
    if args.json:
        print_json({"written": written})
    else:
        print("\n".join(written))
    return 0


def _export_stereo(args) -> int:
    from sarbot.cli._common import print_json
    from sarbot.perception.stereo_dataset import SARBOT_STEREO_MARKER
    from sarbot.sim.export import MAX_FRAMES, export_stereo

    _check(args, (1, MAX_FRAMES))
    with replaced_dir(args.out, "output folder", args.overwrite, lambda d: (d / SARBOT_STEREO_MARKER).is_file(),
                      f"a sarbot stereo dataset (no {SARBOT_STEREO_MARKER})") as stage, _sim(args) as sim:
        summary = export_stereo(sim, stage, args.frames, progress=True) | {"out": str(args.out)}
    print_json(summary) if args.json else print(f"wrote {summary['frames']} stereo frames to {summary['out']}")
    return 0


def _export_victims(args) -> int:
    from sarbot.cli._common import print_json
    from sarbot.sim.export import MAX_FRAMES, export_victims

    _check(args, (1, MAX_FRAMES))
    with replaced_dir(args.out, "output folder", args.overwrite,
                      lambda d: (d / "poses.jsonl").is_file() and (d / "classes.txt").is_file(),
                      "a victims export (no poses.jsonl and classes.txt)") as stage, _sim(args) as sim:
        summary = export_victims(sim, stage, args.frames, progress=True) | {"out": str(args.out)}
    if args.json:
        print_json(summary)
    else:
        print(f"wrote {summary['frames']} frames to {summary['out']}: boxes {summary['boxes']}, "
              f"{summary['frames_without_person']} frames without a person")
    return 0


def _bench(args) -> int:
    from sarbot.bench.sim import bench_sim
    from sarbot.cli._common import print_json
    from sarbot.sim.scenarios import check_scenario_name

    if not 1 <= args.repeats <= MAX_BENCH_REPEATS:
        raise ValueError(f"--repeats is {args.repeats}: repeats and seconds must be positive "
                         f"(at most {MAX_BENCH_REPEATS} stereo pairs per size)")
    if not (math.isfinite(args.seconds) and 0 < args.seconds <= MAX_BENCH_SECONDS):
        raise ValueError(f"--seconds is {args.seconds:g}: repeats and seconds must be positive "
                         f"(finite, at most {MAX_BENCH_SECONDS:g} simulated seconds)")
    cfg = load_config(args.config)
    scenario = check_scenario_name(args.scenario or cfg.sim.scenario)
    seed = cfg.sim.seed if args.seed is None else args.seed
    _check_seed(seed)
    res = bench_sim(scenario, seed, cfg, args.repeats, args.seconds)
    if args.json:
        print_json(res)
    else:
        print(f"scenario {scenario} seed {seed}, {res['geoms']} geoms")
        print(f"{'size':>10} {'stereo pair ms':>15} {'ground truth ms':>16}")
        for s in ("320x240", "640x480"):
            print(f"{s:>10} {res['stereo_ms_' + s]:>15} {res['truth_ms_' + s]:>16}")
        print(f"physics real-time factor (no rendering): {res['physics_real_time_factor']}")
    return 0


def add_bench(bsub) -> None:
    """``sarbot bench sim``."""
    p = bsub.add_parser("sim", help="render time per stereo pair (320x240, 640x480) and physics real-time factor")
    p.add_argument("--scenario", help="scenario kind (default: config sim.scenario)")
    p.add_argument("--seed", type=int)
    p.add_argument("--repeats", type=int, default=10, help="stereo pairs rendered per size (default 10)")
    p.add_argument("--seconds", type=float, default=10.0, help="simulated seconds of driving for the real-time factor")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_bench)


def add_eval(esub) -> None:
    """``sarbot eval ...`` commands of this part (none yet)."""
