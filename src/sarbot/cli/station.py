"""``sarbot station --connect ENDPOINT``: the operator's station as its own process."""

from __future__ import annotations

import argparse
import os
import secrets
import signal
import sys
import threading

from sarbot.config import load_config


def station_token(flag: str | None, configured: str | None) -> str:
    """The page's token: the flag, else the config, else ``$SARBOT_TOKEN``, else a new random one."""
    token = flag or configured or os.environ.get("SARBOT_TOKEN") or secrets.token_urlsafe(16)
    if len(token) < 8:
        raise ValueError(f"--token must be at least 8 characters, got {len(token)}")
    return token


def _station(args: argparse.Namespace) -> int:
    from sarbot.bus import Bus
    from sarbot.navigation.geodesy import LocalFrame
    from sarbot.station.background import aspect_warning, station_background
    from sarbot.station.bridge import StationBridge
    from sarbot.station.commands import Limits
    from sarbot.station.server import StationServer
    from sarbot.station.store import VictimStore

    cfg = load_config(args.config)
    st = cfg.station
    robot = args.robot or cfg.mission.robot_name
    token = station_token(args.token, st.token)
    background = station_background(args.background, args.background_bounds, st)
    warn = None if background is None else aspect_warning(background)
    if warn:
        print(f"sarbot station: warning: {warn}", file=sys.stderr, flush=True)
    store = VictimStore(args.db or st.db_path)
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    with Bus(robot, connect=args.connect, listen=args.listen) as bus:
        bridge = StationBridge(bus, store, resync_s=st.resync_s, frame=LocalFrame.from_config(cfg.navigation),
                               limits=Limits.from_config(cfg))
        server = StationServer(bridge, token, host=args.host or st.host,
                               port=st.port if args.port is None else args.port, background=background).start()
        print(f"sarbot station: {server.url}", flush=True)
        print(f"sarbot station: robot {robot}, victim reports in {store.path}", file=sys.stderr, flush=True)
        if background is not None:
            w, s, e, n = background.bounds
            print(f"sarbot station: the map's background: {background.source}, {background.width_px}x{background.height_px} px "
                  f"over west {w:g}, south {s:g}, east {e:g}, north {n:g} m", file=sys.stderr, flush=True)
        try:
            stop.wait()
        except KeyboardInterrupt:
            pass
        finally:
            server.stop()
            bridge.close()
            store.close()
    return 0


def add_commands(sub) -> None:
    p = sub.add_parser("station", help="the operator's station: victim reports (SQLite), live state, a web page")
    p.add_argument("--connect", action="append", default=[], metavar="ENDPOINT",
                   help="the robot's Zenoh endpoint, e.g. tcp/127.0.0.1:7447 (repeatable)")
    p.add_argument("--listen", action="append", default=[], metavar="ENDPOINT", help="also listen on this endpoint")
    p.add_argument("--robot", default=None, help="robot name on the bus (default: config mission.robot_name)")
    p.add_argument("--host", default=None, help="address the page is served on (default: config station.host, 127.0.0.1)")
    p.add_argument("--port", type=int, default=None, help="port of the page (default: config station.port; 0: any free one)")
    p.add_argument("--token", default=None, help="token the page needs (default: config, $SARBOT_TOKEN, else random)")
    p.add_argument("--background", default=None, metavar="FILE.png",
                   help="a top-down picture of the site (drone or aerial photo, north up; PNG or JPEG) under the map "
                        "(default: config station.background; none: no picture)")
    p.add_argument("--background-bounds", dest="background_bounds", default=None, metavar="W,S,E,N",
                   help="where the picture's edges lie: west, south, east, north in metres of the map frame "
                        "(ENU at the datum), e.g. --background-bounds=-25,-25,25,25 (with '=': the value starts with a minus; "
                        "default: config station.background_bounds)")
    p.add_argument("--db", default=None, metavar="FILE", help="SQLite file of the victim reports (default: config station.db_path)")
    p.set_defaults(func=_station)


def add_bench(bsub) -> None:
    """``sarbot bench ...`` commands of this part (none)."""


def add_eval(esub) -> None:
    """``sarbot eval ...`` commands of this part (none)."""
