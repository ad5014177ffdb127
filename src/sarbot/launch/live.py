"""``sarbot run``: the world, the robot and the station in one go, the station's page for the operator.

The robot (:func:`sarbot.launch.robot.run_robot`) listens on a loopback port; the station (bridge,
SQLite store, web server) connects to it, as it would across a network. The page's URL, with its
token, is printed first. The robot runs in real time (or as fast as the machine allows, which it
says) until the mission ends or Ctrl-C; the station stays up ``linger_s`` after (the reports on
the page, the store on disk).
"""

from __future__ import annotations

import socket
import sys

from sarbot.bus import Bus
from sarbot.config import Config
from sarbot.launch.robot import run_robot
from sarbot.mission.runner import MissionResult, MissionSpec
from sarbot.navigation.geodesy import LocalFrame
from sarbot.station.bridge import StationBridge
from sarbot.station.commands import Limits
from sarbot.station.server import StationServer
from sarbot.station.store import VictimStore


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port free on ``host`` now (for the robot's bus endpoint)."""
    with socket.socket() as s:
        s.bind((host, 0))
        return s.getsockname()[1]


def run_live(spec: MissionSpec, cfg: Config, token: str, port: int | None = None, host: str | None = None,
             db_path: str | None = None, realtime: bool = True, map_path=None, record=None,
             linger_s: float = 0.0, log=None) -> MissionResult:
    """Run the mission with the station's page up; returns the mission's result."""
    st = cfg.station
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    store = VictimStore(db_path or st.db_path)
    with Bus(cfg.mission.robot_name, listen=[endpoint]) as station_bus:  # the station waits for the robot
        bridge = StationBridge(station_bus, store, resync_s=st.resync_s, frame=LocalFrame.from_config(cfg.navigation),
                               limits=Limits.from_config(cfg))
        server = StationServer(bridge, token, host=host or st.host, port=st.port if port is None else port).start()
        try:
            print(f"sarbot: the station's page: {server.url}", flush=True)
            print(f"sarbot: the robot runs {'in real time' if realtime else 'as fast as this machine allows'}; "
                  f"Ctrl-C stops it", file=sys.stderr, flush=True)
            return run_robot(spec, cfg, connect=[endpoint], realtime=realtime, map_path=map_path, record=record,
                             log=log, linger_s=linger_s)
        finally:
            server.stop()
            bridge.close()
            store.close()
