"""``sarbot run``: the world, the robot and the station in one go, the station's page for the operator.

The robot (:func:`sarbot.launch.robot.run_robot`) listens on a loopback port; the station (bridge,
SQLite store, web server) connects to it, as it would across a network. The page's URL, with its
token, is printed first. The map on the page has the simulated site's own top-down picture under it
(:func:`site_background`: what a drone photo of the site would give a real operator), unless the
config gives the station a background of its own. The robot runs in real time (or as fast as the machine allows, which it
says) until the mission ends or Ctrl-C; the station stays up ``linger_s`` after (the reports on
the page, the store on disk).
"""

from __future__ import annotations

import hashlib
import json
import socket
import sys
from pathlib import Path

from sarbot.bus import Bus
from sarbot.config import Config
from sarbot.launch.robot import run_robot
from sarbot.mission.runner import MissionResult, MissionSpec
from sarbot.navigation.geodesy import LocalFrame
from sarbot.station.background import SiteBackground, from_bytes, from_image, station_background
from sarbot.station.bridge import StationBridge
from sarbot.station.commands import Limits
from sarbot.station.server import StationServer
from sarbot.station.store import VictimStore


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port free on ``host`` now (for the robot's bus endpoint)."""
    with socket.socket() as s:
        s.bind((host, 0))
        return s.getsockname()[1]


def site_background(spec: MissionSpec, cfg: Config, cache_dir=".") -> SiteBackground:
    """The top-down picture of the simulated site of ``spec`` (the simulator's render, north up, the
    people and the robot where they are at the start) over the site's square in the map frame;
    drawn once per scenario, seed, picture size and sim config and kept in ``cache_dir`` (a PNG and
    its bounds beside it), since building the site to draw it takes a few seconds."""
    import mujoco

    from sarbot.sim.world import Simulator

    px = cfg.station.site_picture_px
    key = hashlib.sha256(json.dumps([spec.scenario, spec.seed, px, cfg.sim.model_dump(mode="json"), mujoco.__version__],
                                    sort_keys=True).encode()).hexdigest()[:12]
    png = Path(cache_dir) / f"sarbot-site-{spec.scenario}-{spec.seed}-{key}.png"
    meta = png.with_suffix(".json")
    source = f"the simulator's top-down picture of {spec.scenario} seed {spec.seed} at the start (as a drone photo)"
    try:
        return from_bytes(png.read_bytes(), json.loads(meta.read_text())["bounds"], source)
    except (OSError, ValueError, KeyError, TypeError):
        pass  # not drawn yet (or a broken copy): draw it
    with Simulator(spec.scenario, cfg) as sim:
        sim.reset(spec.seed)
        half = sim.scenario.terrain.half_size_m  # render_map spans the terrain's square, centred on the map origin
        bg = from_image(sim.render_map(px)[..., ::-1], (-half, -half, half, half), source)
    try:
        png.write_bytes(bg.data)
        meta.write_text(json.dumps({"bounds": list(bg.bounds), "source": source}) + "\n")
    except OSError as err:
        print(f"sarbot: could not keep the site's picture in {png}: {err}", file=sys.stderr)
    return bg


def run_live(spec: MissionSpec, cfg: Config, token: str, port: int | None = None, host: str | None = None,
             db_path: str | None = None, realtime: bool = True, map_path=None, record=None,
             linger_s: float = 0.0, log=None, victims_state=None, navigation_state=None) -> MissionResult:
    """Run the mission with the station's page up; returns the mission's result. ``victims_state``: the
    victims node's (:func:`sarbot.launch.robot.open_victims_state`), ``navigation_state`` the navigation
    node's (:func:`sarbot.launch.robot.open_navigation_state`)."""
    st = cfg.station
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    background = station_background(None, None, st) or site_background(spec, cfg, Path(db_path or st.db_path).parent)
    store = VictimStore(db_path or st.db_path)
    with Bus(cfg.mission.robot_name, listen=[endpoint]) as station_bus:  # the station waits for the robot
        bridge = StationBridge(station_bus, store, resync_s=st.resync_s, frame=LocalFrame.from_config(cfg.navigation),
                               limits=Limits.from_config(cfg))
        server = StationServer(bridge, token, host=host or st.host, port=st.port if port is None else port,
                               background=background).start()
        try:
            print(f"sarbot: the station's page: {server.url}", flush=True)
            print(f"sarbot: the robot runs {'in real time' if realtime else 'as fast as this machine allows'}; "
                  f"Ctrl-C stops it", file=sys.stderr, flush=True)
            return run_robot(spec, cfg, connect=[endpoint], realtime=realtime, map_path=map_path, record=record,
                             log=log, linger_s=linger_s, victims_state=victims_state,
                             navigation_state=navigation_state)
        finally:
            server.stop()
            bridge.close()
            store.close()
