"""``sarbot control`` (the 2-D demo, the strategies), ``sarbot eval missions``, ``sarbot bench fusion``."""

from __future__ import annotations

import argparse
from pathlib import Path

from sarbot.cli._outputs import check_out_dir, staged_files
from sarbot.config import load_config


def _check_seed(seed: int) -> None:
    if seed < 0:
        raise ValueError(f"--seed must be >= 0, got {seed}")


def _cfg_with_lambda(args):
    """The config, with ``--lambda`` (if given) overriding ``control.fusion.lambda``."""
    cfg = load_config(args.config)
    lam = getattr(args, "lam", None)
    if lam is not None:
        if not 0.0 <= lam <= 1.0:
            raise ValueError(f"--lambda must lie in [0, 1], got {lam}")
        fusion = cfg.control.fusion.model_copy(update={"lam": lam})
        cfg = cfg.model_copy(update={"control": cfg.control.model_copy(update={"fusion": fusion})})
    return cfg


def _demo(args) -> int:
    from sarbot.cli._common import print_json
    from sarbot.control.demo import run_demo
    from sarbot.control.fusion import STRATEGIES
    from sarbot.control.scenes import SCENES, get_scene

    if args.list:
        if args.json:
            print_json({"scenes": {n: SCENES[n]().description for n in SCENES}, "strategies": sorted(STRATEGIES)})
        else:
            for n in SCENES:
                print(f"{n:<10} {SCENES[n]().description}")
        return 0
    from sarbot.control.demo import MAX_GPS_NOISE_M

    cfg = _cfg_with_lambda(args)
    strategy = args.strategy or cfg.control.fusion.strategy
    if args.lam is not None and strategy in STRATEGIES and not STRATEGIES[strategy].uses_lambda:
        users = ", ".join(n for n, c in STRATEGIES.items() if c.uses_lambda)
        raise ValueError(f"--lambda changes nothing with --strategy {strategy}; expected a strategy that uses it ({users})")
    scene = get_scene(args.scene)
    if not 0.0 <= args.gps_noise <= MAX_GPS_NOISE_M:
        raise ValueError(f"--gps-noise must be 0 to {MAX_GPS_NOISE_M:g} m (a standard deviation), got {args.gps_noise:g}")
    _check_seed(args.seed)
    if args.out:
        check_out_dir(args.out, "--out")
    res = run_demo(scene, cfg, strategy=args.strategy, seed=args.seed, gps_noise_m=args.gps_noise,
                   use_map=not args.no_map)
    out = res.as_dict()
    if args.out:
        from sarbot.control.grid import ActionGrid
        from sarbot.control.plots import plot_heatmaps, plot_path

        d = Path(args.out)
        stem = f"{scene.name}_{res.strategy}"
        with staged_files(d, "--out") as stage:
            pics = [d / plot_path(res, scene, stage / f"{stem}_path.png").name]
            heat = plot_heatmaps(res, ActionGrid.from_config(cfg.control.grid), stage / f"{stem}_heatmaps.png")
            if heat is not None:
                pics.append(d / heat.name)
        out["pictures"] = [str(p) for p in pics]
    if args.json:
        print_json(out)
    else:
        lam = "" if res.lam is None else f" (lambda {res.lam:g})"
        print(f"{scene.name}, {res.strategy}{lam}: waypoints {res.waypoints_reached}/{res.waypoints_total}, "
              f"collisions {res.collisions}, path {res.path_length_m:.1f} m, {res.time_s:.1f} s")
        for p in out.get("pictures", []):
            print(f"wrote {p}")
    return 0


def _strategies(args) -> int:
    from sarbot.control.fusion import STRATEGIES

    for name, cls in STRATEGIES.items():
        print(f"{name:<18} {(cls.__doc__ or '').strip().splitlines()[0]}")
    return 0


def add_commands(subparsers) -> None:
    from sarbot.control.demo import GPS_NOISE_M
    from sarbot.control.fusion import STRATEGIES
    from sarbot.control.scenes import SCENES

    ctl = subparsers.add_parser("control", help="behaviour-based control: the 2-D demo, the fusion strategies")
    sub = ctl.add_subparsers(dest="control_action", required=True, metavar="ACTION")

    demo = sub.add_parser("demo", help="closed-loop 2-D demo of a scripted scene with the real behaviours and fusion")
    demo.add_argument("--out", metavar="DIR", help="write the path plot and the heat maps here")
    demo.add_argument("--scene", default="u-trap", choices=sorted(SCENES), help="scripted scene (default u-trap)")
    demo.add_argument("--strategy", default=None, choices=sorted(STRATEGIES),
                      help="fusion strategy (default: control.fusion.strategy of the config)")
    demo.add_argument("--lambda", dest="lam", type=float, default=None, metavar="X",
                      help="λ ∈ [0, 1] of the combined strategy (1 = human-centred, 0 = robot-centred; "
                           "overrides control.fusion.lambda)")
    demo.add_argument("--seed", type=int, default=0, help="seed of the GPS noise and the phantom obstacles")
    demo.add_argument("--gps-noise", type=float, default=GPS_NOISE_M, metavar="M",
                      help=f"standard deviation of the simulated GPS position noise (m, default {GPS_NOISE_M:g})")
    demo.add_argument("--no-map", action="store_true",
                      help="reactive ablation: no obstacle map for the planner (straight line to each waypoint)")
    demo.add_argument("--list", action="store_true", help="list the scenes and exit")
    demo.add_argument("--json", action="store_true", help="print one JSON object")
    demo.set_defaults(func=_demo)

    sub.add_parser("strategies", help="list the fusion strategies").set_defaults(func=_strategies)


def _fusion_cmd(args: argparse.Namespace) -> int:
    from sarbot.bench.fusion import format_table, run_fusion_bench
    from sarbot.cli._common import print_json

    config = load_config(args.config)
    rows = run_fusion_bench(repeats=args.repeat, cfg=config.control)
    if args.json:
        print_json({"benchmark": "fusion", "rows": rows})
    else:
        print(format_table(rows))
    return 0


def add_bench(bsub) -> None:
    """``sarbot bench fusion``."""
    fusion = bsub.add_parser("fusion", help="ms per fusion tick per strategy (three behaviours, 41 x 61 grid)")
    fusion.add_argument("--repeat", type=int, default=300, help="timed ticks per strategy")
    fusion.add_argument("--json", action="store_true", help="print one JSON object")
    fusion.set_defaults(func=_fusion_cmd)


def _missions_cmd(args: argparse.Namespace) -> int:
    from sarbot.cli._common import print_json
    from sarbot.evaluation.missions import format_table, run_missions

    _check_seed(args.seed)
    rows = run_missions(_cfg_with_lambda(args), seed=args.seed, use_map=not args.no_map)
    if args.json:
        print_json({"missions": rows})
    else:
        print(format_table(rows))
    return 0


def add_eval(esub) -> None:
    """``sarbot eval missions``."""
    mis = esub.add_parser("missions", help="every fusion strategy on every scripted 2-D scene: waypoints, collisions")
    mis.add_argument("--lambda", dest="lam", type=float, default=None, metavar="X",
                     help="λ ∈ [0, 1] of the combined strategy (overrides control.fusion.lambda)")
    mis.add_argument("--seed", type=int, default=0, help="seed of the GPS noise and the phantom obstacles")
    mis.add_argument("--no-map", action="store_true", help="reactive ablation: no obstacle map for the planner")
    mis.add_argument("--json", action="store_true", help="print one JSON object")
    mis.set_defaults(func=_missions_cmd)
