"""The station: a late station gets every report over the bus; the page and its JSON need the token."""

from __future__ import annotations

import socket
import time

import httpx
import numpy as np
import pytest

from sarbot import msgs
from sarbot.bus import Bus
from sarbot.station.bridge import StationBridge
from sarbot.station.server import StationServer
from sarbot.station.store import VictimStore
from tests.station.test_store import report


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def link(tmp_path):
    port = _free_port()
    robot = Bus("r1", listen=[f"tcp/127.0.0.1:{port}"])
    reports = {1: report(1, 10), 2: report(2, 11)}
    robot.serve("victims/reports", lambda: list(reports.values()))
    station_bus = Bus("r1", connect=[f"tcp/127.0.0.1:{port}"])
    time.sleep(0.5)
    bridge = StationBridge(station_bus, VictimStore(tmp_path / "station.db"), resync_s=0.2)
    yield robot, reports, bridge
    bridge.close()
    station_bus.close()
    robot.close()


def _wait(cond, timeout_s=5.0):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end and not cond():
        time.sleep(0.05)
    return cond()


def test_a_late_station_gets_every_report_and_later_ones_live(link):
    robot, reports, bridge = link
    assert _wait(lambda: [r.victim_id for r in bridge.store.reports("r1")] == [1, 2])
    robot.publish("victims/reports", report(3, 12))  # live
    reports[1] = report(1, 30, east_m=4.0)  # refined, seen only through the resync
    assert _wait(lambda: len(bridge.store.reports("r1")) == 3 and bridge.store.reports("r1")[0].east_m == 4.0)


def test_the_page_and_the_api_need_the_token(link):
    robot, _, bridge = link
    server = StationServer(bridge, token="s3cret", port=0).start()
    try:
        base = f"http://127.0.0.1:{server.port}"
        assert httpx.get(base + "/").status_code == 401
        assert httpx.get(base + "/?token=wrong").status_code == 401
        assert httpx.get(base + "/api/state").status_code == 401
        page = httpx.get(base + "/?token=s3cret")
        assert page.status_code == 200 and "sarbot station" in page.text
        assert httpx.get(base + "/api/state", headers={"Authorization": "Bearer s3cret"}).status_code == 200
        cam = msgs.CameraInfo(width=64, height=48, fx=50.0, fy=50.0, cx=31.5, cy=23.5, baseline_m=0.12)
        img = np.full((48, 64, 3), 90, np.uint8)
        robot.publish("camera/stereo", msgs.StereoFrame(stamp_ns=5, left=img, right=img, camera=cam))
        robot.publish("localization/pose", msgs.Pose(stamp_ns=5, x_m=3.0, y_m=4.0, yaw_rad=0.5))
        assert _wait(lambda: httpx.get(base + "/api/state?token=s3cret").json()["pose"] is not None)
        state = httpx.get(base + "/api/state?token=s3cret").json()
        assert state["pose"] == {"x_m": 3.0, "y_m": 4.0, "yaw_rad": 0.5}
        assert [v["victim_id"] for v in state["victims"]] == [1, 2]
        jpg = httpx.get(base + "/api/camera.jpg?token=s3cret")
        assert jpg.status_code == 200 and jpg.content[:2] == b"\xff\xd8"
        snap = httpx.get(base + "/api/victims/1/snapshot.jpg?token=s3cret")
        assert snap.status_code == 200 and snap.content == b"\xff\xd8jpg"
        assert server.url.endswith("?token=s3cret")
    finally:
        server.stop()


def test_the_operators_commands_reach_the_robot_as_its_typed_messages(link):
    from sarbot.station import commands as cmds

    robot, _, bridge = link
    got: dict[str, list] = {"operator/joystick": [], "operator/waypoints": [], "operator/control": []}
    for topic, kept in got.items():
        robot.subscribe(topic, kept.append)
    robot.publish("clock", msgs.Clock(stamp_ns=42_000_000_000))
    assert _wait(lambda: bridge.robot_now_ns() == 42_000_000_000)
    time.sleep(0.3)
    bridge.execute(cmds.Joystick(0.4, 0.2))
    bridge.execute(cmds.Waypoints(((50.0001, 4.0001), (50.0002, 4.0))))
    bridge.execute(cmds.EStop(True))
    assert _wait(lambda: all(got.values()))
    [j], [wl], [ctl] = got["operator/joystick"], got["operator/waypoints"], got["operator/control"][:1]
    assert isinstance(j, msgs.Joystick) and (j.v_mps, j.alpha_rad, j.stamp_ns) == (0.4, 0.2, 42_000_000_000)
    assert [(p.lat_deg, p.lon_deg) for p in wl.waypoints] == [(50.0001, 4.0001), (50.0002, 4.0)]
    assert isinstance(ctl, msgs.OperatorControl) and ctl.estop and ctl.mode == "autonomous"


def test_a_late_station_asks_the_robot_for_its_waypoints_and_mission_state(tmp_path):
    from sarbot.launch.robot import BusTap
    from sarbot.navigation.geodesy import LocalFrame

    port = _free_port()
    robot = Bus("r1", listen=[f"tcp/127.0.0.1:{port}"])
    tap = BusTap(robot)  # what the robot's graph makes goes through it, and it serves the latest of these
    robot.serve("operator/waypoints", lambda: tap.latest("operator/waypoints"))
    robot.serve("mission/state", lambda: tap.latest("mission/state"))
    wl = msgs.WaypointList(waypoints=(msgs.GeoPoint(lat_deg=50.0001, lon_deg=4.0002), msgs.GeoPoint(lat_deg=50.0, lon_deg=4.0001)),
                           stamp_ns=0)
    tap("operator/waypoints", wl)  # the mission's list at time 0, long before the station is up
    tap("mission/state", msgs.MissionState(mode="autonomous", waypoint_index=1, waypoints_total=2, stamp_ns=9_000_000_000))
    station_bus = Bus("r1", connect=[f"tcp/127.0.0.1:{port}"])
    time.sleep(0.5)
    bridge = StationBridge(station_bus, VictimStore(tmp_path / "station.db"), resync_s=0.2, frame=LocalFrame(50.0, 4.0))
    try:
        assert _wait(lambda: "operator/waypoints" in bridge.snapshot()["latest"])
        got = bridge.snapshot()["latest"]
        assert got["operator/waypoints"] == wl
        assert (got["mission/state"].waypoint_index, got["mission/state"].waypoints_total) == (1, 2)
    finally:
        bridge.close()
        station_bus.close()
        robot.close()
