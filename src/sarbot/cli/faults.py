"""``sarbot bench faults``: one headless mission per sensor fault and a baseline (:mod:`sarbot.mission.faults`)."""

from __future__ import annotations

import math

from sarbot.cli._common import print_json

COLUMNS = ("fault", "injected", "waypoints", "victims found (lost, gained)", "doubled", "safe stop", "recover",
           "pose err max", "end", "degraded")


def add_commands(subparsers) -> None:
    """No top-level command: the faults are a benchmark."""


def add_eval(subparsers) -> None:
    """No evaluation: the faults' figures are the benchmark's."""


def add_bench(bsub) -> None:
    """``sarbot bench faults``."""
    from sarbot.mission.faults import CATALOGUE

    b = bsub.add_parser("faults", help="headless missions with a sensor fault each, and a baseline without")
    b.add_argument("--scenario", default="field", metavar="S", help="scenario kind (default field)")
    b.add_argument("--seed", type=int, default=3, metavar="N", help="scenario seed (default 3)")
    b.add_argument("--resolution", default="320x240", metavar="WxH",
                   help="camera image size (default 320x240)")
    b.add_argument("--time-limit", dest="time_limit", type=float, default=90.0, metavar="S",
                   help="simulated-time limit per mission in s (default 90)")
    b.add_argument("--at", type=float, default=20.0, metavar="S", help="when each fault starts, s (default 20)")
    b.add_argument("--faults", nargs="+", default=None, metavar="NAME", choices=list(CATALOGUE),
                   help=f"faults to run (default all: {', '.join(CATALOGUE)})")
    b.add_argument("--out", default=None, metavar="FILE.json",
                   help="write the rows here after each mission; rows already there from the same arguments are kept")
    b.add_argument("--json", action="store_true", help="print one JSON object")
    b.set_defaults(func=_bench)


def _s(v) -> str:
    return "-" if v is None else f"{v:g} s"


def table_rows(rows: list[dict]) -> list[tuple[str, ...]]:
    """The printed table's cells, one tuple per row (:data:`COLUMNS`)."""
    out = []
    for r in rows:
        base = r.get("baseline_waypoints")
        wp = f"{r['waypoints_reached']}/{r['waypoints_total']}" + ("" if base is None else f" ({base})")
        vic = str(r["victims_found"]) + ("" if "victims_lost" not in r else f" ({r['victims_lost']}, {r['victims_gained']})")
        if r["kind"] == "none":
            stop = rec = "-"
        else:
            stop = (f"stopped after {r['stop_s']:g} s" if r["stop_s"] is not None
                    else f"went on (≤ {r['max_speed_mps']:g} m/s)" if r["max_speed_mps"] is not None else "-")
            rec = _s(r["recover_s"]) if "for good" not in r["fault"] else "-"
        deg = "; ".join(f"{n}: {' / '.join(t)}" for n, t in r.get("degraded", {}).items()) or "-"
        err = "-" if r.get("pose_error_max_m") is None else f"{r['pose_error_max_m']:g} m"
        out.append((r["name"], str(r["injected"]), wp, vic, str(r["duplicate_reports"]), stop, rec, err,
                    f"{r['stopped_reason']} at {r['sim_time_s']:g} s", deg))
    return out


def _bench(args) -> int:
    from sarbot.cli.run import _resolution
    from sarbot.config import load_config
    from sarbot.mission.faults import run_fault_bench
    from sarbot.sim.scenarios import check_scenario_name

    check_scenario_name(args.scenario)
    if args.seed < 0:
        raise ValueError(f"--seed must be >= 0, got {args.seed}")
    res = _resolution(args.resolution)
    if not (math.isfinite(args.time_limit) and args.time_limit > 0):
        raise ValueError(f"--time-limit must be > 0 s, got {args.time_limit}")
    if not (math.isfinite(args.at) and 0 <= args.at < args.time_limit):
        raise ValueError(f"--at must lie in [0, --time-limit), got {args.at}")
    cfg = load_config(args.config)
    rows = run_fault_bench(args.scenario, args.seed, res, args.time_limit, args.at, args.faults, cfg,
                           out_path=args.out)
    if args.json:
        print_json({"benchmark": "faults", "scenario": args.scenario, "seed": args.seed, "resolution": f"{res[0]}x{res[1]}",
                    "time_limit_s": args.time_limit, "at_s": args.at, "rows": rows})
        return 0
    print(f"{args.scenario} seed {args.seed}, {res[0]}x{res[1]}, {args.time_limit:g} s, "
          f"faults from {args.at:g} s; waypoints and victims in brackets: the baseline's, (lost, gained)")
    print("| " + " | ".join(COLUMNS) + " |")
    print("|" + "---|" * len(COLUMNS))
    for cells in table_rows(rows):
        print("| " + " | ".join(cells) + " |")
    return 0
