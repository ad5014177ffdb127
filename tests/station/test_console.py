"""The operator console's server side: token on page, API and WebSocket; commands checked before they
reach the bus; decisions and mission state kept across a restart; the CSV and GeoJSON exports."""

from __future__ import annotations

import csv
import io
import json
import logging
import math

import time
import warnings

import numpy as np
import pytest

with warnings.catch_warnings():  # this Starlette would rather have httpx2 under its test client; httpx works
    warnings.simplefilter("ignore")
    from starlette.testclient import TestClient, WebSocketDenialResponse

from sarbot import msgs
from sarbot.navigation.geodesy import LocalFrame
from sarbot.station import commands as cmds
from sarbot.station.bridge import StationBridge
from sarbot.station.server import make_app
from sarbot.station.store import VictimStore
from tests.station.fake_robot import FakeBus
from tests.station.test_store import report

TOKEN = "s3cret-token"
FRAME = LocalFrame(50.0, 4.0)
LIMITS = cmds.Limits(v_max_mps=1.0, alpha_max_rad=math.pi, strategies=("combined", "weighted-sum"),
                     lambda_strategies=("combined",), max_waypoints=10, max_range_m=300.0)


@pytest.fixture
def station(tmp_path):
    bus = FakeBus()
    store = VictimStore(tmp_path / "station.db")
    bridge = StationBridge(bus, store, resync_s=60.0, frame=FRAME, limits=LIMITS, control_period_s=60.0)
    client = TestClient(make_app(bridge, TOKEN, push_s=0.05))
    yield bus, bridge, client
    client.close()
    bridge.close()
    store.close()


def _ws(client, token=TOKEN):
    return client.websocket_connect(f"/ws?token={token}" if token is not None else "/ws")


def _command(ws, obj):
    ws.send_text(json.dumps(obj))
    while True:
        m = ws.receive_json()
        if m["type"] in ("ack", "refused", "pong") and m.get("id") == obj.get("id"):
            return m


def test_no_page_api_or_websocket_without_the_token(station):
    _, _, client = station
    for path in ("/", "/static/console.js", "/static/vendor/leaflet/leaflet.js", "/api/state", "/api/victims.csv",
                 "/api/victims.geojson", "/api/camera.jpg"):
        for q in ("", "?token=wrong"):
            r = client.get(path + q)
            assert r.status_code == 401, (path, q)
            assert "<html" not in r.text and "sarbot station" not in r.text
    assert client.post("/api/command", json={"type": "estop", "engaged": True}).status_code == 401
    for token in (None, "wrong"):  # the WebSocket's handshake: HTTP 401, no connection
        with pytest.raises(WebSocketDenialResponse) as err, _ws(client, token):
            pass
        assert err.value.status_code == 401
    page = client.get(f"/?token={TOKEN}")
    assert page.status_code == 200 and "sarbot station" in page.text and "static/console.js" in page.text
    assert "http://" not in page.text and "https://" not in page.text  # every asset local
    # the page set its cookie: the scripts it names load without the token in their URL
    assert client.get("/static/console.js").status_code == 200
    assert client.get("/static/vendor/leaflet/leaflet.js").text.startswith("/* @preserve")
    assert "var uPlot=" in client.get("/static/vendor/uplot/uPlot.iife.min.js").text
    assert client.get("/static/vendor/uplot/uPlot.min.css").status_code == 200
    client.cookies.clear()
    assert client.get("/static/console.js").status_code == 401
    assert client.get("/api/state", headers={"Authorization": f"Bearer {TOKEN}"}).status_code == 200


def test_live_state_over_the_websocket(station):
    bus, bridge, client = station
    bus.deliver("clock", msgs.Clock(stamp_ns=7_000_000_000))
    bus.deliver("localization/pose", msgs.Pose(stamp_ns=5, x_m=3.0, y_m=4.0, yaw_rad=0.5))
    bus.deliver("mission/state", msgs.MissionState(mode="autonomous", waypoint_index=1, waypoints_total=3, status="to waypoint 2/3",
                                                    stamp_ns=5))
    bus.deliver("control/fused", msgs.FusedCommand(v_mps=0.4, alpha_rad=0.1, strategy="combined", lam=0.5, stamp_ns=5,
                                                    weights={"obey_joystick": 0.0, "avoid_obstacles": 0.6, "go_to_goal": 0.4},
                                                    shares={}))
    bus.deliver("victims/reports", report(4, 10))
    with _ws(client) as ws:
        hello = ws.receive_json()
        assert hello["type"] == "hello" and hello["robot"] == "r1" and hello["limits"]["v_max_mps"] == 1.0
        assert hello["datum"] == {"lat_deg": 50.0, "lon_deg": 4.0}
        s = ws.receive_json()
        assert s["type"] == "state"
        assert s["pose"] == {"x_m": 3.0, "y_m": 4.0, "yaw_rad": 0.5}
        assert s["track"] == [[3.0, 4.0]]
        assert s["mission"]["waypoint_index"] == 1 and s["mission"]["waypoints_total"] == 3 and not s["mission"]["restored"]
        assert s["fused"]["weights"] == {"obey_joystick": 0.0, "avoid_obstacles": 0.6, "go_to_goal": 0.4}
        assert s["weights"] == [[0.0, 0.0, 0.6, 0.4]]
        assert [v["victim_id"] for v in s["victims"]] == [4] and s["victims"][0]["decision"] is None
        assert s["victims"][0]["snapshot"].startswith("/api/victims/4/snapshot.jpg")
        assert s["robot_clock_s"] == 7.0 and s["link"]["robot_heard_s_ago"] < 5
        assert _command(ws, {"type": "ping", "t": 12.5, "id": 1})["t"] == 12.5


def test_a_joystick_value_of_7_is_refused_logged_and_not_published(station, caplog):
    bus, bridge, client = station
    bus.deliver("clock", msgs.Clock(stamp_ns=3_000_000_000))
    with caplog.at_level(logging.WARNING, logger="sarbot.station"), _ws(client) as ws:
        ws.receive_json()
        r = _command(ws, {"type": "joystick", "v_mps": 7, "alpha_rad": 0.0, "id": 1})
        assert r["type"] == "refused" and r["command"] == "joystick"
        assert r["reason"] == "joystick: v_mps 7 is out of range, expected 0 to 1 m/s"
        assert _command(ws, {"type": "joystick", "v_mps": 0.5, "alpha_rad": 7, "id": 2})["type"] == "refused"
        assert _command(ws, {"type": "joystick", "v_mps": "fast", "alpha_rad": 0, "id": 3})["reason"] == \
            "joystick: v_mps must be a number, got 'fast'"
        assert bus.on("operator/joystick") == []
        ok = _command(ws, {"type": "joystick", "v_mps": 0.5, "alpha_rad": -0.25, "id": 4})
        assert ok["type"] == "ack"
    assert "v_mps 7 is out of range" in caplog.text
    [j] = bus.on("operator/joystick")
    assert (j.v_mps, j.alpha_rad, j.stamp_ns) == (0.5, -0.25, 3_000_000_000)  # stamped on the robot's clock
    assert "v_mps 7 is out of range" in bridge.snapshot()["refusals"][0][1]


def test_a_waypoint_at_latitude_200_is_refused_and_a_good_list_goes_out(station):
    bus, _, client = station
    with _ws(client) as ws:
        ws.receive_json()
        r = _command(ws, {"type": "waypoints", "id": 1, "waypoints": [{"lat_deg": 50.0001, "lon_deg": 4.0},
                                                                      {"lat_deg": 200.0, "lon_deg": 4.0}]})
        assert r["type"] == "refused"
        assert r["reason"] == "waypoint 2: lat_deg 200 is out of range, expected -90 to 90 degrees"
        far = _command(ws, {"type": "waypoints", "id": 2, "waypoints": [{"east_m": 5000.0, "north_m": 0.0}]})
        assert far["type"] == "refused" and "5000 m from the site's datum, expected within 300 m" in far["reason"]
        assert _command(ws, {"type": "waypoints", "id": 3, "waypoints": []})["type"] == "refused"
        assert _command(ws, {"type": "waypoints", "id": 4, "waypoints": [{"east_m": 1, "north_m": 1}] * 11})["reason"] == \
            "waypoints: 11 points, expected at most 10"
        assert bus.on("operator/waypoints") == []
        ok = _command(ws, {"type": "waypoints", "id": 5, "waypoints": [{"east_m": 10.0, "north_m": 20.0},
                                                                       {"lat_deg": 50.0002, "lon_deg": 4.0003}]})
        assert ok["type"] == "ack" and ok["waypoints"] == 2
        s = ws.receive_json()
        while s["type"] != "state":
            s = ws.receive_json()
    [wl] = bus.on("operator/waypoints")
    e, n, _ = FRAME.to_enu(wl.waypoints[0].lat_deg, wl.waypoints[0].lon_deg)
    assert abs(e - 10.0) < 1e-6 and abs(n - 20.0) < 1e-6
    assert (wl.waypoints[1].lat_deg, wl.waypoints[1].lon_deg) == (50.0002, 4.0003)
    assert s["waypoints"][0]["east_m"] == 10.0 and s["waypoints"][0]["north_m"] == 20.0


def test_mode_estop_and_fusion_go_out_as_one_operator_control(station):
    bus, bridge, client = station
    post = lambda obj: client.post(f"/api/command?token={TOKEN}", json=obj)  # noqa: E731
    assert post({"type": "estop", "engaged": True}).json()["estop"] is True
    r = post({"type": "mode", "mode": "manual"})
    assert r.status_code == 400 and r.json()["reason"] == "mode: 'manual' is not a mode, expected one of autonomous, teleoperation"
    assert post({"type": "mode", "mode": "teleoperation"}).status_code == 200
    assert post({"type": "fusion", "strategy": "nonsense"}).status_code == 400
    assert post({"type": "fusion", "strategy": "combined", "lam": 1.5}).json()["reason"] == "fusion: lam 1.5 is out of range, expected 0 to 1"
    assert post({"type": "fusion", "strategy": "combined", "lam": 0.25}).status_code == 200
    assert post({"type": "fusion", "strategy": "weighted-sum", "lam": 0.25}).json()["lam"] is None  # it takes no λ
    assert post({"type": "launch", "x": 1}).json()["reason"].startswith("unknown command type 'launch'")
    assert client.post(f"/api/command?token={TOKEN}", content=b"{not json").status_code == 400
    ctl = bus.on("operator/control")
    assert [(c.mode, c.estop, c.strategy, c.lam) for c in ctl] == [
        ("autonomous", True, None, None), ("teleoperation", True, None, None), ("teleoperation", True, "combined", 0.25),
        ("teleoperation", True, "weighted-sum", None)]  # the e-stop stays latched through every other switch
    assert post({"type": "estop", "engaged": "yes"}).status_code == 400
    assert post({"type": "estop", "engaged": False}).status_code == 200
    assert bus.on("operator/control")[-1].estop is False


def test_the_latched_estop_goes_out_again_until_released(tmp_path):
    bus = FakeBus()
    store = VictimStore(tmp_path / "s.db")
    bridge = StationBridge(bus, store, resync_s=60.0, frame=FRAME, limits=LIMITS, control_period_s=0.1)
    try:
        assert bus.on("operator/control") == []  # nothing switched yet: nothing sent
        bridge.execute(cmds.EStop(True))
        time.sleep(0.6)
        sent = bus.on("operator/control")
        assert len(sent) >= 3 and all(c.estop for c in sent)
    finally:
        bridge.close()
        store.close()


def test_decisions_and_the_mission_survive_a_restart_of_the_station(tmp_path):
    db = tmp_path / "station.db"
    bus = FakeBus()
    store = VictimStore(db)
    bridge = StationBridge(bus, store, resync_s=60.0, frame=FRAME, limits=LIMITS, control_period_s=60.0)
    client = TestClient(make_app(bridge, TOKEN))
    for vid in (1, 2, 3):
        bus.deliver("victims/reports", report(vid, 10 + vid))
    bus.deliver("mission/state", msgs.MissionState(mode="autonomous", waypoint_index=2, waypoints_total=4, stamp_ns=9))
    with _ws(client) as ws:
        ws.receive_json()
        assert _command(ws, {"type": "decision", "victim_id": 1, "decision": "confirmed", "id": 1})["type"] == "ack"
        assert _command(ws, {"type": "decision", "victim_id": 2, "decision": "dismissed", "id": 2})["type"] == "ack"
        assert _command(ws, {"type": "decision", "victim_id": 9, "decision": "confirmed", "id": 3})["reason"] == \
            "decision: no victim 9 has been reported"
        assert _command(ws, {"type": "decision", "victim_id": 3, "decision": "maybe", "id": 4})["type"] == "refused"
        assert _command(ws, {"type": "estop", "engaged": True, "id": 5})["type"] == "ack"
        assert _command(ws, {"type": "waypoints", "id": 6, "waypoints": [{"east_m": 1.0, "north_m": 2.0}]})["type"] == "ack"
    bus.deliver("victims/reports", report(1, 50, east_m=1.2))  # a refined report does not undo the decision
    r = client.post(f"/api/victims/3/decision?token={TOKEN}", json={"decision": "confirmed"})
    assert r.status_code == 200
    assert client.post(f"/api/victims/3/decision?token={TOKEN}", json={"decision": None}).json()["decision"] is None
    client.close()
    bridge.close()
    store.close()

    store = VictimStore(db)  # the station restarts
    bus2 = FakeBus()
    bus2.answers = [report(1, 50, east_m=1.2), report(2, 12), report(3, 13)]  # and asks the robot for every report
    bridge = StationBridge(bus2, store, resync_s=0.05, frame=FRAME, limits=LIMITS, control_period_s=0.05)
    client = TestClient(make_app(bridge, TOKEN))
    try:
        time.sleep(0.3)
        got = {v["victim_id"]: v for v in client.get(f"/api/victims?token={TOKEN}").json()}
        assert sorted(got) == [1, 2, 3]  # nothing lost, nothing doubled
        assert (got[1]["decision"], got[2]["decision"], got[3]["decision"]) == ("confirmed", "dismissed", None)
        assert got[1]["east_m"] == 1.2 and got[1]["decided_ns"] > 0
        s = client.get(f"/api/state?token={TOKEN}").json()
        assert s["mission"]["waypoint_index"] == 2 and s["mission"]["restored"] is True
        assert s["control"]["estop"] is True
        assert s["waypoints"][0]["east_m"] == 1.0
        assert bus2.on("operator/control") and all(c.estop for c in bus2.on("operator/control"))  # still latched
    finally:
        client.close()
        bridge.close()
        store.close()


def test_csv_and_geojson_exports(station):
    bus, bridge, client = station
    bus.deliver("victims/reports", report(1, 10))
    bus.deliver("victims/reports", msgs.VictimReport(stamp_ns=20, victim_id=2, kind="head-right", east_m=-3.5, north_m=7.25,
                                                     lat_deg=50.0000652, lon_deg=3.9999511, confidence=0.61,
                                                     first_seen_ns=4_000_000_000, last_seen_ns=5_000_000_000, sightings=2,
                                                     position_sigma_m=0.8))
    bridge.execute(cmds.Decision(2, "confirmed"))
    r = client.get(f"/api/victims.csv?token={TOKEN}")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    rows = list(csv.DictReader(io.StringIO(r.text)))
    assert [row["victim_id"] for row in rows] == ["1", "2"]
    assert rows[1]["kind"] == "head-right" and float(rows[1]["lat_deg"]) == 50.0000652 and float(rows[1]["lon_deg"]) == 3.9999511
    assert rows[1]["decision"] == "confirmed" and rows[0]["decision"] == "" and rows[1]["first_seen"] == "t+4.0 s"
    assert rows[1]["position_sigma_m"] == "0.8" and rows[0]["position_sigma_m"] == "" and rows[0]["robot"] == "r1"
    g = client.get(f"/api/victims.geojson?token={TOKEN}")
    assert g.headers["content-type"].startswith("application/geo+json")
    fc = g.json()
    assert fc["type"] == "FeatureCollection" and len(fc["features"]) == 2
    f = fc["features"][1]
    assert f["geometry"] == {"type": "Point", "coordinates": [3.9999511, 50.0000652]}  # lon, lat
    assert f["properties"]["decision"] == "confirmed" and f["properties"]["kind"] == "head-right"


def test_camera_image_with_boxes_overlay_and_the_grid(station):
    bus, _, client = station
    assert client.get(f"/api/camera.jpg?token={TOKEN}").status_code == 404
    cam = msgs.CameraInfo(width=64, height=48, fx=50.0, fy=50.0, cx=31.5, cy=23.5, baseline_m=0.12)
    img = np.full((48, 64, 3), 90, np.uint8)
    bus.deliver("camera/stereo", msgs.StereoFrame(stamp_ns=100, left=img, right=img, camera=cam))
    bus.deliver("victims/detections", msgs.Detections(stamp_ns=100, detections=(msgs.Detection("head-left", 10, 10, 20, 12, 0.9),)))
    ob = np.zeros((48, 64), np.uint8)
    ob[30:, :] = 255
    bus.deliver("perception/traversability", msgs.Traversability(stamp_ns=100, alpha_rad=np.zeros(4), f=np.ones(4),
                                                                  nearest_m=np.ones(4), obstacle_image=ob))
    import cv2

    plain = cv2.imdecode(np.frombuffer(client.get(f"/api/camera.jpg?token={TOKEN}&boxes=0").content, np.uint8), cv2.IMREAD_COLOR)
    boxed = cv2.imdecode(np.frombuffer(client.get(f"/api/camera.jpg?token={TOKEN}").content, np.uint8), cv2.IMREAD_COLOR)
    over = client.get(f"/api/camera.jpg?token={TOKEN}&overlay=1&boxes=0")
    assert over.headers["x-frame-stamp-ns"] == "100"
    over = cv2.imdecode(np.frombuffer(over.content, np.uint8), cv2.IMREAD_COLOR)
    k = 4  # a 64 px wide image is drawn 4 times larger (at most 4, towards 640 px): its labels legible
    assert plain.shape == boxed.shape == over.shape == (48 * k, 64 * k, 3)
    assert abs(int(plain[16 * k, 10 * k, 2]) - 90) < 12  # no box without boxes
    b, g, r = (int(c) for c in boxed[10 * k, 20 * k])
    assert r > g + 50 and r > b + 50  # head-left: a red box edge
    b, g, r = (int(c) for c in over[40 * k, 30 * k])
    assert r > b + 60  # obstacles tinted red
    s = client.get(f"/api/state?token={TOKEN}").json()
    assert s["camera"]["width"] == 64 and s["detections"][0]["kind"] == "head-left"
    cells = np.zeros((4, 8), np.uint8)
    cells[0, 7] = 255  # the south-east corner cell
    bus.deliver("navigation/grid", msgs.OccupancyGrid(stamp_ns=5, cells=cells, resolution_m=0.5, origin_m=(-2.0, -1.0)))
    s = client.get(f"/api/state?token={TOKEN}").json()
    assert s["grid"]["bounds"] == [[-1.0, -2.0], [1.0, 2.0]] and s["grid"]["occupied"] == 1
    png = cv2.imdecode(np.frombuffer(client.get(f"/api/grid.png?token={TOKEN}").content, np.uint8), cv2.IMREAD_UNCHANGED)
    assert png.shape == (4, 8, 4) and png[3, 7, 3] > 0 and png[0, 7, 3] == 0  # north up: the south row at the bottom


def test_bad_text_on_the_websocket_is_refused_and_the_link_stays_up(station):
    bus, _, client = station
    with _ws(client) as ws:
        ws.receive_json()
        ws.send_text("{oops")
        m = ws.receive_json()
        while m["type"] == "state":
            m = ws.receive_json()
        assert m["type"] == "refused" and m["reason"].startswith("a command must be JSON")
        ws.send_text(json.dumps([1, 2]))
        m = ws.receive_json()
        while m["type"] == "state":
            m = ws.receive_json()
        assert m["reason"] == "a command must be a JSON object with a type, got list"
        assert _command(ws, {"type": "ping", "t": 1, "id": 9})["type"] == "pong"


def test_commands_parse_checks():
    p = lambda o: cmds.parse_command(o, LIMITS, FRAME)  # noqa: E731
    assert p({"type": "joystick", "v_mps": 1, "alpha_rad": -math.pi}) == cmds.Joystick(1.0, -math.pi)
    for bad, why in [({"type": "joystick", "v_mps": float("nan"), "alpha_rad": 0}, "must be finite"),
                     ({"type": "joystick", "v_mps": True, "alpha_rad": 0}, "must be a number"),
                     ({"type": "joystick", "alpha_rad": 0}, "v_mps is missing"),
                     ({"type": "joystick", "v_mps": -0.1, "alpha_rad": 0}, "expected 0 to 1 m/s"),
                     ({"type": "waypoints", "waypoints": [{"lat_deg": 50.0, "lon_deg": 400}]}, "lon_deg 400 is out of range"),
                     ({"type": "waypoints", "waypoints": [{"x": 1}]}, "needs lat_deg and lon_deg"),
                     ({"type": "waypoints", "waypoints": [[50, 4]]}, "must be an object"),
                     ({"type": "decision", "victim_id": -1, "decision": "confirmed"}, "integer >= 0"),
                     ({"type": "ping"}, "t is missing")]:
        with pytest.raises(cmds.CommandError, match=why):
            p(bad)


def test_the_site_picture_under_the_map_is_served_with_its_bounds(tmp_path):
    import cv2

    from sarbot.station.background import from_image
    from tests.station.fake_robot import SITE_BOUNDS, site_picture

    bg = from_image(site_picture(), SITE_BOUNDS, "a test picture")
    bus = FakeBus()
    store = VictimStore(tmp_path / "station.db")
    bridge = StationBridge(bus, store, resync_s=60.0, frame=FRAME, limits=LIMITS, control_period_s=60.0)
    client = TestClient(make_app(bridge, TOKEN, background=bg))
    try:
        with _ws(client) as ws:
            hello = ws.receive_json()
        got = hello["background"]
        assert got["bounds"] == [[-10.0, -10.0], [10.0, 10.0]] and (got["width_px"], got["height_px"]) == (400, 400)
        assert got["url"].startswith("api/background?v=") and got["source"] == "a test picture"
        assert client.get("/" + got["url"]).status_code == 401  # token-protected like everything else
        r = client.get(f"/{got['url']}&token={TOKEN}")
        assert r.status_code == 200 and r.headers["content-type"] == "image/png"
        img = cv2.imdecode(np.frombuffer(r.content, np.uint8), cv2.IMREAD_COLOR)
        # the wall (x 0..3 m, y 4..5.5 m): north up, so 4.5..6 m below the top edge, 10..13 m from the west one
        assert tuple(img[int((10 - 4.7) * 20), int((10 + 1.5) * 20)]) == (150, 150, 150)
        assert tuple(img[int((10 - 3.0) * 20), int((10 + 1.5) * 20)]) == (60, 130, 80)
    finally:
        client.close()
        bridge.close()
        store.close()
    bus2 = FakeBus()  # none given: the map has no picture and there is none to fetch
    store = VictimStore(":memory:")
    bridge = StationBridge(bus2, store, resync_s=60.0, frame=FRAME, limits=LIMITS, control_period_s=60.0)
    client = TestClient(make_app(bridge, TOKEN))
    try:
        with _ws(client) as ws:
            assert ws.receive_json()["background"] is None
        assert client.get(f"/api/background?token={TOKEN}").status_code == 404
    finally:
        client.close()
        bridge.close()
        store.close()


def test_a_late_station_shows_the_waypoints_it_did_not_send(tmp_path):
    from tests.station.fake_robot import FakeRobot

    bus = FakeBus("r1")
    robot = FakeRobot(bus, FRAME, waypoints=((5.0, 1.0), (-3.0, 7.0)), announce=False).start()  # said before the station
    db = tmp_path / "station.db"
    store = VictimStore(db)
    store.put_mission("r1", "waypoints", msgs.encode_json(msgs.WaypointList(  # an old mission's list, kept on disk
        waypoints=(msgs.GeoPoint(lat_deg=50.001, lon_deg=4.0),), stamp_ns=10**12)).decode(), 1)
    bridge = StationBridge(bus, store, resync_s=0.2, frame=FRAME, limits=LIMITS, control_period_s=60.0)
    client = TestClient(make_app(bridge, TOKEN))

    def shown():
        return [(round(w["east_m"], 1), round(w["north_m"], 1)) for w in client.get(f"/api/state?token={TOKEN}").json()["waypoints"]]

    try:
        end = time.monotonic() + 5
        while shown() != [(5.0, 1.0), (-3.0, 7.0)] and time.monotonic() < end:
            time.sleep(0.05)
        assert shown() == [(5.0, 1.0), (-3.0, 7.0)]  # the robot's, not the old one kept
        end = time.monotonic() + 5
        while client.get(f"/api/state?token={TOKEN}").json()["mission"] is None and time.monotonic() < end:
            time.sleep(0.05)
        assert client.get(f"/api/state?token={TOKEN}").json()["mission"]["waypoints_total"] == 2
        # the operator's new list goes out: the robot's older answer does not undo it meanwhile
        bus.listeners.remove(robot._from_station)  # this robot misses it
        bridge.execute(cmds.Waypoints(((50.00002, 4.00003),)))
        time.sleep(0.6)
        assert bridge.resync_mission()["operator/waypoints"] is False
        assert shown() == [(2.2, 2.2)]
        # ... but once the grace is over the page shows what the robot really follows
        bridge._sent_waypoints = (time.monotonic() - 10, bridge._sent_waypoints[1])
        assert bridge.resync_mission()["operator/waypoints"] is True
        assert shown() == [(5.0, 1.0), (-3.0, 7.0)]
        assert msgs.decode_json(store.mission("r1")["waypoints"], msgs.WaypointList) == robot.following  # kept too
    finally:
        robot.stop()
        client.close()
        bridge.close()
        store.close()


def test_the_speed_shown_is_what_the_base_does_by_its_odometry(station):
    from sarbot.station.bridge import base_speed

    bus, _, client = station
    assert base_speed([]) is None and base_speed([(5, 0.0, 0.0, 0.0)]) is None
    # heading north-east at 0.5 m/s, turning left at 0.2 rad/s; control asks 1.0 m/s (say, a cap on the base)
    for k in range(26):
        t = k * 0.04
        yaw = math.pi / 4 + 0.2 * t
        bus.deliver("sensors/odometry", msgs.Odometry(stamp_ns=int(t * 1e9), x_m=0.5 * t * math.cos(yaw), y_m=0.5 * t * math.sin(yaw),
                                                      yaw_rad=yaw))
    bus.deliver("control/motors", msgs.MotorCommand(stamp_ns=10**9, v_mps=1.0, alpha_rad=0.0))
    s = client.get(f"/api/state?token={TOKEN}").json()
    assert abs(s["base"]["v_mps"] - 0.5) < 0.01 and abs(s["base"]["yaw_rate_radps"] - 0.2) < 1e-3, s["base"]
    assert s["base"]["source"] == "wheel odometry" and s["motors"]["v_mps"] == 1.0
    for k in range(16):  # then backwards, facing east
        bus.deliver("sensors/odometry", msgs.Odometry(stamp_ns=int((2 + k * 0.04) * 1e9), x_m=-0.012 * k, y_m=0.0, yaw_rad=0.0))
    assert client.get(f"/api/state?token={TOKEN}").json()["base"]["v_mps"] == pytest.approx(-0.3)
    bus.deliver("sensors/odometry", msgs.Odometry(stamp_ns=10, x_m=0.0, y_m=0.0, yaw_rad=0.0))  # a new mission's clock
    assert client.get(f"/api/state?token={TOKEN}").json()["base"] is None


def test_box_labels_stay_in_the_image_and_off_each_other():
    from sarbot.station.server import _overlap, draw_factor, place_labels

    assert (draw_factor(320), draw_factor(640), draw_factor(64), draw_factor(1280)) == (2, 1, 4, 1)
    # at 320x240 drawn at 640x480: two boxes of one person close together, one in a corner, one at the right edge
    boxes = [(120, 60, 50, 20), (140, 44, 60, 28), (0, 0, 40, 100), (600, 300, 40, 40), (500, 200, 140, 120)]
    sizes = [(110, 22)] * len(boxes)
    places = place_labels(boxes, sizes, 640, 480)
    for i, (x, y, w, h) in enumerate(places):
        assert 0 <= x and x + w <= 640 and 0 <= y and y + h <= 480, places[i]
        assert (w, h) == sizes[i]
        assert not any(_overlap(places[i], q) for q in places[i + 1:]), places
    assert places[0] == (120, 80, 110, 22)  # above its box it would cover the other one: just below it
    assert places[1] == (140, 22, 110, 22)  # the other's: above it
    assert places[2][1] == 100  # a box at the top edge: its label below it
    assert places[3][0] == 530  # at the right edge: moved in


def test_the_camera_image_comes_as_soon_as_there_is_a_newer_frame(station):
    import threading

    bus, _, client = station
    cam = msgs.CameraInfo(width=64, height=48, fx=50.0, fy=50.0, cx=31.5, cy=23.5, baseline_m=0.12)
    img = np.full((48, 64, 3), 90, np.uint8)
    bus.deliver("camera/stereo", msgs.StereoFrame(stamp_ns=100, left=img, right=img, camera=cam))
    first = client.get(f"/api/camera.jpg?token={TOKEN}&after=5")  # another than 5: at once
    assert first.headers["x-frame-stamp-ns"] == "100"
    got_at = int(first.headers["x-frame-received-ns"])
    assert 0 <= time.time_ns() - got_at < 5e9 and int(first.headers["x-station-ns"]) >= got_at
    delivered = {}

    def later():
        delivered["ns"] = time.time_ns()
        bus.deliver("camera/stereo", msgs.StereoFrame(stamp_ns=200, left=img, right=img, camera=cam))

    threading.Timer(0.4, later).start()
    t0 = time.monotonic()
    nxt = client.get(f"/api/camera.jpg?token={TOKEN}&after=100")  # waits for the next one
    waited = time.monotonic() - t0
    assert nxt.headers["x-frame-stamp-ns"] == "200" and 0.35 < waited < 1.5, waited
    assert abs(int(nxt.headers["x-frame-received-ns"]) - delivered["ns"]) < 50e6
    t0 = time.monotonic()
    same = client.get(f"/api/camera.jpg?token={TOKEN}&after=200")  # none newer: the same one after 2 s
    assert same.headers["x-frame-stamp-ns"] == "200" and 1.9 < time.monotonic() - t0 < 3.0
