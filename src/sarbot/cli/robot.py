"""``sarbot robot --listen ENDPOINT`` (the robot on the bus; ``--external NAME ...`` leaves those nodes
to other processes) and ``sarbot node NAME --connect ENDPOINT`` (one of its nodes in a process of its
own; ``--sim-time`` runs it on the robot's clock, as a node the robot takes as external must). The robot
keeps its victims in ``--victims-state`` (default ``mission.victims_state_path``) and its mission progress
beside that file, and goes on from them when restarted; ``--fresh`` starts a new mission."""

from __future__ import annotations

import argparse
import json
import signal
import sys
import threading

from sarbot.cli.run import _check_lambda, _check_strategy, _resolution, _writable, add_state_flags, print_recording
from sarbot.config import load_config
from sarbot.nodes.build import NODE_NAMES


def _interrupt(signum, frame) -> None:
    raise KeyboardInterrupt


def _robot(args: argparse.Namespace) -> int:
    from sarbot.launch.robot import check_external, open_navigation_state, open_victims_state, run_robot
    from sarbot.mission import MissionSpec
    from sarbot.sim.scenarios import check_scenario_name

    if not args.listen and not args.connect:
        raise ValueError("--listen or --connect: the robot needs a Zenoh endpoint, e.g. --listen tcp/127.0.0.1:7447")
    check_scenario_name(args.scenario)
    if args.seed < 0:
        raise ValueError(f"--seed must be >= 0, got {args.seed}")
    _check_strategy(args.strategy)
    _check_lambda(args.lam)
    external = check_external(args.external)
    if external and args.fast:
        raise ValueError("--external needs real time, not --fast: the robot does not wait for the nodes in other "
                         "processes, so as fast as it can it would run ahead of their messages")
    report = _writable(args.report, "--report")
    spec = MissionSpec(args.scenario, args.seed, args.strategy, args.lam, _resolution(args.resolution), args.time_limit)
    cfg = load_config(args.config)
    if "victims" in external and (args.fresh or args.victims_state):
        raise ValueError("--fresh/--victims-state: with --external victims the victims node runs in another process")
    state = None if "victims" in external else open_victims_state(spec, cfg, args.victims_state, args.fresh)
    try:  # the navigation node's progress, beside the victims state
        nav_state = None if "navigation" in external else open_navigation_state(spec, cfg, args.victims_state, args.fresh)
    except BaseException:
        if state is not None:
            state.close()
        raise
    signal.signal(signal.SIGTERM, _interrupt)  # a stop from the launcher ends the mission as Ctrl-C does
    res = run_robot(spec, cfg, listen=args.listen, connect=args.connect,
                    realtime=not args.fast, map_path=_writable(args.map, "--map"), record=_writable(args.record, "--record"),
                    linger_s=args.linger, external=external, victims_state=state, navigation_state=nav_state)
    rep = res.report()
    text = json.dumps(rep, indent=2, allow_nan=False)
    if report is not None:
        report.write_text(text + "\n", encoding="utf-8")
        print(f"wrote {report}", file=sys.stderr)
    else:
        print(text)
    print_recording(rep)
    return 0


def _node(args: argparse.Namespace) -> int:
    from sarbot.bus import Bus
    from sarbot.nodes.build import build_node
    from sarbot.nodes.runner import run_node

    cfg = load_config(args.config)
    if args.robot:
        cfg = cfg.model_copy(update={"mission": cfg.mission.model_copy(update={"robot_name": args.robot})})
    state = _node_state(args, cfg)
    node = build_node(args.name, cfg, state=state)
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    with Bus(cfg.mission.robot_name, connect=args.connect, listen=args.listen) as bus:
        clock = "the robot's clock (topic clock)" if args.sim_time else "the wall clock"
        print(f"sarbot node {args.name}: on the bus as robot {bus.robot}, on {clock}", file=sys.stderr, flush=True)
        try:  # a node started again mid-mission asks for the waypoint list it missed
            counts = run_node(node, bus, stop, sim_time=args.sim_time, catch_up=("operator/waypoints",))
        except KeyboardInterrupt:
            counts = {}
    print(f"sarbot node {args.name}: stopped {counts}", file=sys.stderr)
    return 0


def _node_state(args: argparse.Namespace, cfg):
    """The state file of a victims or navigation node (``--state``), opened for the mission known by
    the robot's name and datum; None without ``--state``."""
    from sarbot.launch.robot import open_navigation_state, open_victims_state

    if not args.state:
        return None
    if args.name not in ("victims", "navigation"):
        raise ValueError(f"--state: only the victims and navigation nodes keep a state, not {args.name}")
    path = _writable(args.state, "--state")
    who = f"sarbot node {args.name}"
    if args.name == "victims":
        return open_victims_state(None, cfg, str(path), args.fresh, who=who)
    return open_navigation_state(None, cfg, fresh=args.fresh, path=str(path), who=who)


def _nodes(args: argparse.Namespace) -> int:
    from sarbot.launch.processes import Launcher

    if not args.connect:
        raise ValueError("--connect: the node processes need the robot's Zenoh endpoint, e.g. tcp/127.0.0.1:7447")
    extra = (["--config", args.config] if args.config else [])
    flags = [*sum((["--connect", e] for e in args.connect), []), *(["--sim-time"] if args.sim_time else [])]
    if args.state_dir:
        _writable(f"{args.state_dir}/victims.db", "--state-dir")  # a folder that can be made and written
    commands = {name: [sys.executable, "-m", "sarbot", *extra, "node", name, *flags,
                       *(["--state", f"{args.state_dir}/{name}.db"] if args.state_dir and name in ("victims", "navigation") else [])]
                for name in args.names}
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    with Launcher(commands):
        print(f"sarbot nodes: {', '.join(args.names)} running; a node that dies is restarted; Ctrl-C stops them",
              file=sys.stderr, flush=True)
        try:
            stop.wait()
        except KeyboardInterrupt:
            pass
    return 0


def add_commands(sub) -> None:
    from sarbot.sim.scenarios import SCENARIOS

    p = sub.add_parser("robot", help="the robot (simulated world and its nodes) on the bus, for a station to connect to")
    p.add_argument("--listen", action="append", default=[], metavar="ENDPOINT", help="Zenoh endpoint to listen on, e.g. tcp/127.0.0.1:7447")
    p.add_argument("--connect", action="append", default=[], metavar="ENDPOINT", help="Zenoh endpoint to connect to")
    p.add_argument("--scenario", default="field", metavar="S", help=f"scenario kind: {', '.join(SCENARIOS)} (default field)")
    p.add_argument("--seed", type=int, default=0, metavar="N")
    p.add_argument("--strategy", default=None, metavar="NAME", help="fusion strategy (default: control.fusion.strategy)")
    p.add_argument("--lambda", dest="lam", type=float, default=None, metavar="X", help="λ ∈ [0, 1] of the combined strategy")
    p.add_argument("--resolution", default=None, metavar="WxH", help="camera image size (default: the camera section's)")
    p.add_argument("--time-limit", dest="time_limit", type=float, default=None, metavar="S", help="simulated-time limit (s)")
    p.add_argument("--report", metavar="FILE.json", help="write the mission's JSON report here (default: stdout)")
    p.add_argument("--map", metavar="FILE.png", help="write the mission map")
    p.add_argument("--record", metavar="LOG.mcap", help="record every topic to an MCAP file")
    p.add_argument("--fast", action="store_true", help="as fast as the machine allows (default: real time)")
    p.add_argument("--linger", type=float, default=0.0, metavar="S", help="keep serving the victim reports this long after the end")
    add_state_flags(p)
    p.add_argument("--external", nargs="+", default=[], metavar="NAME",
                   help=f"leave these nodes ({', '.join(NODE_NAMES)}) out of the graph and take their messages from "
                        "the bus, from `sarbot node NAME --sim-time` in other processes (real time only)")
    p.set_defaults(func=_robot)

    n = sub.add_parser("node", help="one of the robot's nodes in a process of its own, on the bus")
    n.add_argument("name", choices=NODE_NAMES)
    n.add_argument("--connect", action="append", default=[], metavar="ENDPOINT", help="Zenoh endpoint of the robot")
    n.add_argument("--listen", action="append", default=[], metavar="ENDPOINT")
    n.add_argument("--robot", default=None, help="robot name on the bus (default: config mission.robot_name)")
    n.add_argument("--sim-time", dest="sim_time", action="store_true",
                   help="run on the robot's clock (its simulated time, topic clock) instead of the wall clock: "
                        "what a robot started with --external NAME needs")
    n.add_argument("--state", default=None, metavar="FILE",
                   help="victims and navigation: keep the node's state (victims known; waypoints done, the map) "
                        "in this SQLite file and go on from it when started again")
    n.add_argument("--fresh", action="store_true", help="with --state: a new mission (the old file kept aside)")
    n.set_defaults(func=_node)

    ns = sub.add_parser("nodes", help="several of the robot's nodes, each in its own process, restarted when one dies")
    ns.add_argument("names", nargs="+", choices=NODE_NAMES)
    ns.add_argument("--connect", action="append", default=[], metavar="ENDPOINT", help="Zenoh endpoint of the robot")
    ns.add_argument("--sim-time", dest="sim_time", action="store_true", help="each node on the robot's clock (see sarbot node)")
    ns.add_argument("--state-dir", dest="state_dir", default=None, metavar="DIR",
                    help="the victims and navigation nodes keep their state here (victims.db, navigation.db; "
                         "see sarbot node --state), so a node the launcher starts again goes on from it")
    ns.set_defaults(func=_nodes)


def add_bench(bsub) -> None:
    """``sarbot bench ...`` commands of this part (none)."""


def add_eval(esub) -> None:
    """``sarbot eval ...`` commands of this part (none)."""
