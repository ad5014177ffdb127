"""``sarbot run`` (one mission of the robot in the simulated site) and ``sarbot bench missions``."""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

from sarbot.config import load_config

_RES = re.compile(r"^(\d{1,4})x(\d{1,4})$")


def add_state_flags(p) -> None:
    """``--victims-state FILE`` and ``--fresh``, for the live robot (``sarbot robot``, ``sarbot run``)."""
    p.add_argument("--victims-state", dest="victims_state", default=None, metavar="FILE",
                   help="SQLite file the robot keeps its victims in and goes on from when restarted on the same "
                        "mission (default: config mission.victims_state_path; '': none)")
    p.add_argument("--fresh", action="store_true",
                   help="start a new mission: the victims kept from an earlier one are set aside (FILE.old)")


def _resolution(text: str | None) -> tuple[int, int] | None:
    if text is None:
        return None
    m = _RES.match(text.strip())
    if not m:
        raise ValueError(f"--resolution must be WxH in pixels (e.g. 320x240), got {text!r}")
    return int(m.group(1)), int(m.group(2))


def _check_strategy(name: str | None) -> None:
    from sarbot.control.fusion import STRATEGIES

    if name is not None and name not in STRATEGIES:
        raise ValueError(f"--strategy must be one of {', '.join(sorted(STRATEGIES))}, got {name!r}")


def _check_lambda(lam: float | None) -> None:
    if lam is not None and not 0.0 <= lam <= 1.0:
        raise ValueError(f"--lambda must lie in [0, 1], got {lam}")


def _writable(path: str | None, flag: str) -> Path | None:
    if path is None:
        return None
    p = Path(path)
    if not p.parent.is_dir():
        raise ValueError(f"{flag}: directory {p.parent} does not exist")
    return p


def _live(args: argparse.Namespace, spec, cfg) -> int:
    """``sarbot run`` without ``--headless``: the world, the robot and the station's page
    (:func:`sarbot.launch.live.run_live`), in real time unless ``--fast``."""
    from sarbot.cli.station import station_token
    from sarbot.launch.live import run_live
    from sarbot.launch.robot import open_navigation_state, open_victims_state

    if args.port is not None and not 0 <= args.port <= 65535:
        raise ValueError(f"--port must lie in 0..65535, got {args.port}")
    token = station_token(args.token, cfg.station.token)
    map_path, record = _writable(args.map, "--map"), _writable(args.record, "--record")
    state = open_victims_state(spec, cfg, args.victims_state, args.fresh)
    try:  # the navigation node's progress, beside the victims state (as sarbot robot keeps it)
        nav_state = open_navigation_state(spec, cfg, args.victims_state, args.fresh)
    except BaseException:
        if state is not None:
            state.close()
        raise
    res = run_live(spec, cfg, token, port=args.port, realtime=not args.fast, map_path=map_path, record=record,
                   linger_s=args.linger, victims_state=state, navigation_state=nav_state)
    report = _writable(args.report, "--report")
    rep = res.report()
    if report is not None:
        report.write_text(json.dumps(rep, indent=2, allow_nan=False) + "\n", encoding="utf-8")
        print(f"wrote {report}", file=sys.stderr)
    print_recording(rep)
    return 0


def _run(args: argparse.Namespace) -> int:
    from sarbot.mission import MissionSpec, run_mission
    from sarbot.sim.scenarios import check_scenario_name

    check_scenario_name(args.scenario)
    if args.seed < 0:
        raise ValueError(f"--seed must be >= 0, got {args.seed}")
    _check_strategy(args.strategy)
    _check_lambda(args.lam)
    if args.time_limit is not None and not args.time_limit > 0:
        raise ValueError(f"--time-limit must be > 0 s, got {args.time_limit}")
    report = _writable(args.report, "--report")
    map_path = _writable(args.map, "--map")
    if map_path is not None and map_path.suffix.lower() != ".png":
        raise ValueError(f"--map must name a .png file, got {args.map}")
    spec = MissionSpec(args.scenario, args.seed, args.strategy, args.lam, _resolution(args.resolution), args.time_limit)
    if not args.headless:
        return _live(args, spec, load_config(args.config))
    if args.fresh or args.victims_state is not None:
        raise ValueError("--fresh/--victims-state: a headless mission keeps no victims state (it stays reproducible)")
    record = _writable(args.record, "--record")
    res = run_mission(spec, load_config(args.config), map_path=map_path, record=record)
    rep = res.report()
    text = json.dumps(rep, indent=2, allow_nan=False)
    if report is not None:
        report.write_text(text + "\n", encoding="utf-8")
        print(f"wrote {report}", file=sys.stderr)
    else:
        print(text)
    if map_path is not None:
        print(f"wrote {map_path}", file=sys.stderr)
    print_recording(rep)
    return 0


def print_recording(rep: dict) -> None:
    """Say which log file a run left (the ``.part`` when the recording stopped early) and why."""
    st = rep.get("recording")
    if st is None:
        return
    if st["state"] == "stopped":
        print(f"recording stopped early ({st['error']}): {st['file']} holds {st['messages']} messages "
              f"(read it with sarbot replay {st['file']} --partial)", file=sys.stderr)
    else:
        early = {"thinned": "; thinned: the disk ran low", "closed": "; finished early: the disk ran low"}.get(st["state"], "")
        print(f"wrote {st['file']} ({st['messages']} messages{early})", file=sys.stderr)


def add_commands(subparsers) -> None:
    from sarbot.sim.scenarios import SCENARIOS

    run = subparsers.add_parser("run", help="run the robot's mission in the simulated site (--headless: one scored mission)")
    run.add_argument("--headless", action="store_true",
                     help="no station: step the world and the nodes in lockstep in simulated time and write the report")
    run.add_argument("--scenario", default="field", metavar="S", help=f"scenario kind: {', '.join(SCENARIOS)} (default field)")
    run.add_argument("--seed", type=int, default=0, metavar="N", help="scenario seed (default 0)")
    run.add_argument("--report", metavar="FILE.json", help="write the mission's JSON report here (default: stdout)")
    run.add_argument("--map", metavar="FILE.png", help="write the mission map (true obstacles, path, victims, reports)")
    run.add_argument("--strategy", default=None, metavar="NAME", help="fusion strategy (default: control.fusion.strategy)")
    run.add_argument("--lambda", dest="lam", type=float, default=None, metavar="X",
                     help="λ ∈ [0, 1] of the combined strategy (overrides control.fusion.lambda)")
    run.add_argument("--resolution", default=None, metavar="WxH", help="camera image size (default: the camera section's)")
    run.add_argument("--record", default=None, metavar="LOG.mcap", help="record every topic to an MCAP file")
    run.add_argument("--port", type=int, default=None, metavar="N", help="port of the station's page (default: config station.port)")
    run.add_argument("--token", default=None, metavar="T", help="token the page needs (default: config, $SARBOT_TOKEN, else random)")
    run.add_argument("--fast", action="store_true", help="as fast as the machine allows (default: real time)")
    run.add_argument("--linger", type=float, default=30.0, metavar="S",
                     help="keep the station's page up this long after the mission ends (default 30)")
    run.add_argument("--time-limit", dest="time_limit", type=float, default=None, metavar="S",
                     help="simulated-time limit in s (default mission.time_limit_s)")

    add_state_flags(run)
    run.set_defaults(func=_run)


def _bench(args: argparse.Namespace) -> int:
    from sarbot.cli._common import print_json
    from sarbot.mission.bench import SUMMARY_COLUMNS, format_table, run_missions_table, summarize
    from sarbot.sim.scenarios import check_scenario_name

    for s in args.scenarios:
        check_scenario_name(s)
    if any(s < 0 for s in args.seeds):
        raise ValueError(f"--seeds must be >= 0, got {args.seeds}")
    strategies = args.strategies or [None]
    for s in strategies:
        _check_strategy(s)
    lambdas = args.lambdas or [None]
    for lam in lambdas:
        _check_lambda(lam)
    if args.time_limit is not None and not args.time_limit > 0:
        raise ValueError(f"--time-limit must be > 0 s, got {args.time_limit}")
    rows = run_missions_table(args.scenarios, args.seeds, strategies, lambdas, _resolution(args.resolution),
                              args.time_limit, load_config(args.config), out_dir=args.out)
    totals = summarize(rows)
    if args.json:
        print_json({"benchmark": "missions", "rows": rows, "totals": totals})
    else:
        print(format_table(rows))
        print()
        print(format_table(totals, SUMMARY_COLUMNS))
    return 0


def add_bench(bsub) -> None:
    """``sarbot bench missions``."""
    b = bsub.add_parser("missions", help="headless missions in the simulated site: one row per scenario, seed, strategy, λ")
    b.add_argument("--scenarios", nargs="+", default=["field"], metavar="S", help="scenario kinds (default field)")
    b.add_argument("--seeds", nargs="+", type=int, default=[0], metavar="N", help="scenario seeds (default 0)")
    b.add_argument("--strategies", nargs="+", default=None, metavar="NAME", help="fusion strategies (default: the config's)")
    b.add_argument("--lambdas", nargs="+", type=float, default=None, metavar="X", help="λ values (default: the config's)")
    b.add_argument("--resolution", default=None, metavar="WxH", help="camera image size (default: the camera section's)")
    b.add_argument("--time-limit", dest="time_limit", type=float, default=None, metavar="S",
                   help="simulated-time limit per mission in s (default mission.time_limit_s)")
    b.add_argument("--out", default=None, metavar="DIR",
                   help="write each mission's report (JSON) and map (PNG) here as it ends; missions already "
                        "there with the same config are read, not run again")
    b.add_argument("--json", action="store_true", help="print one JSON object")
    b.set_defaults(func=_bench)


def add_eval(esub) -> None:
    """No ``sarbot eval`` here: a mission's scoring is its report (``sarbot run --headless``)."""
