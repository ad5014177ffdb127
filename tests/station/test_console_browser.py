"""The operator console in a real browser (Chromium through Playwright).

Two stations: one in this process over a stand-in robot (:mod:`tests.station.fake_robot`: quick, every
part of the page), and a whole ``sarbot run`` (the simulated site, the robot and its station) at
320×240. Screenshots go to the test's ``tmp_path`` and are copied into ``build/screenshots/``, with
what the page measured of itself over ``sarbot run`` (``console-live-stats.json``).
Needs Debian's Chromium at ``/usr/bin/chromium`` (Playwright's own browser download is not used).
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

from sarbot.config import Config
from sarbot.navigation.geodesy import LocalFrame
from sarbot.station import commands as cmds
from sarbot.station.background import from_image
from sarbot.station.bridge import BEHAVIOURS, StationBridge
from sarbot.station.server import StationServer
from sarbot.station.store import VictimStore
from tests.station.fake_robot import SITE_BOUNDS, FakeBus, FakeRobot, site_picture

CHROMIUM = "/usr/bin/chromium"
if not os.path.exists(CHROMIUM):  # scripts/test.sh installs it: missing, the set-up failed, not the console
    pytest.fail(f"no Chromium at {CHROMIUM}; the console's browser tests need it (scripts/setup.sh --test installs "
                "the Debian package chromium)", pytrace=False)
from playwright import sync_api  # noqa: E402 - in the test extra that scripts/test.sh installs

REPO = Path(__file__).resolve().parents[2]
SHOTS = REPO / "build" / "screenshots"
SARBOT = str(Path(sys.executable).with_name("sarbot"))
TOKEN = "browser-test-token"
VIEWPORT = {"width": 1440, "height": 1000}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _shot(page, tmp_path: Path, name: str) -> Path:
    path = tmp_path / f"{name}.png"
    page.screenshot(path=str(path), full_page=True)
    SHOTS.mkdir(parents=True, exist_ok=True)
    shutil.copy(path, SHOTS / path.name)
    return path


def _wait(cond, timeout_s: float, what: str, why=None, poll_s: float = 0.2):
    """Poll ``cond`` until it gives something true; on time-out fail naming ``what`` (and ``why()``'s account)."""
    end = time.monotonic() + timeout_s
    while True:
        got = cond()
        if got:
            return got
        if time.monotonic() > end:
            raise AssertionError(f"timed out after {timeout_s:.0f} s waiting for {what}" + (f": {why()}" if why else ""))
        time.sleep(poll_s)


def _robot_log(work: Path, chars: int = 1500) -> str:
    """The end of sarbot run's output in ``work`` (for a failure's message: where the mission stood)."""
    try:
        return "\nsarbot run's output ends:\n" + (work / "run.log").read_text(errors="replace")[-chars:]
    except OSError as err:
        return f"\n(no output of sarbot run: {err})"


def _state(page) -> dict | None:
    return page.evaluate("window.sarbotConsole && window.sarbotConsole.state")


def _click_map(page, east: float, north: float) -> None:
    x, y = page.evaluate(f"window.sarbotConsole.point({east}, {north})")
    box = page.locator("#map").bounding_box()
    assert 0 <= x <= box["width"] and 0 <= y <= box["height"], f"({east}, {north}) m is off the map's view"
    page.mouse.click(box["x"] + x, box["y"] + y)


def _check_background_placed(page, bounds) -> None:
    w, s, e, n = bounds
    rect = page.evaluate("(() => { const r = document.querySelector('.leaflet-image-layer.sitebg').getBoundingClientRect(); "
                         "const m = document.getElementById('map').getBoundingClientRect(); "
                         "return [r.left - m.left, r.top - m.top, r.right - m.left, r.bottom - m.top]; })()")
    nw = page.evaluate(f"window.sarbotConsole.point({w}, {n})")
    se = page.evaluate(f"window.sarbotConsole.point({e}, {s})")
    assert max(abs(rect[0] - nw[0]), abs(rect[1] - nw[1]), abs(rect[2] - se[0]), abs(rect[3] - se[1])) < 1.5, (rect, nw, se)


def _show(page, points) -> None:
    """Put these map points (east, north) in the map's view, and stop it following the robot meanwhile."""
    page.evaluate("(pts) => { const c = window.sarbotConsole; c.follow(false); "
                  "c.map.fitBounds(pts.map((p) => [p[1], p[0]]), {padding: [60, 60], animate: false, maxZoom: 4}); }",
                  [list(p) for p in points])


@pytest.fixture(scope="module")
def browser():
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=["--disable-gpu", "--disable-dev-shm-usage"])
        yield b
        b.close()


# --- the page over a stand-in robot ------------------------------------------------------------------

@pytest.fixture
def fake_station(tmp_path):
    frame = LocalFrame(50.0, 4.0)
    bus = FakeBus("r1")
    store = VictimStore(tmp_path / "station.db")
    bridge = StationBridge(bus, store, frame=frame, limits=cmds.Limits.from_config(Config()), control_period_s=1.0)
    robot = FakeRobot(bus, frame, victim_after_s=1.0).start()
    server = StationServer(bridge, TOKEN, port=0,
                           background=from_image(site_picture(), SITE_BOUNDS, "the stand-in's site from above")).start()
    yield server, bus, bridge, robot
    robot.stop()
    server.stop()
    bridge.close()
    store.close()


def test_console_over_a_stand_in_robot(browser, fake_station, tmp_path):
    server, bus, bridge, robot = fake_station
    base = f"http://127.0.0.1:{server.port}/"
    page = browser.new_page(viewport=VIEWPORT)
    # no token, a wrong one: 401 and no page
    for url in (base, base + "?token=wrong"):
        resp = page.goto(url)
        assert resp.status == 401 and "sarbot station" not in page.content()
    t0 = time.monotonic()
    assert page.goto(server.url).status == 200
    page.wait_for_function("document.getElementById('link').textContent.includes('connected')", timeout=10_000)
    page.wait_for_function("document.getElementById('robotlink').textContent.includes('heard')", timeout=10_000)
    # the site's picture under the map, where its bounds say: its corners on the map's west-north and east-south points
    page.wait_for_function("window.sarbotConsole.background() && window.sarbotConsole.background().loaded", timeout=10_000)
    _check_background_placed(page, SITE_BOUNDS)
    assert "the stand-in's site from above, 20×20 m" in page.locator("#bginfo").inner_text()
    # what the robot sees: the image with its boxes, its rate and age
    page.wait_for_function("document.getElementById('cam').naturalWidth === 640", timeout=10_000)
    # the page's own rate and latency are drawn once it has timed a frame or two: wait for them, not for the first
    cam_re = r"320×240 · station gets [0-9.]+ fps, page draws [0-9.]+ fps · [0-9]+ ms station → page · [0-9.]+ s old · 2 detections"
    _wait(lambda: re.search(cam_re, page.locator("#caminfo").inner_text()), 10, "the camera's rate and latency on the page",
          lambda: page.locator("#caminfo").inner_text())
    # a victim appears, with its snapshot; confirmed, it stays on the map
    card = page.locator(".victim[data-id='1']")
    card.wait_for(timeout=10_000)
    assert "head-left" in card.inner_text() and "confidence 0.87" in card.inner_text()
    page.wait_for_function("document.querySelector(\".victim[data-id='1'] img\").naturalWidth > 0", timeout=5_000)
    card.get_by_role("button", name="Confirm").click()
    page.wait_for_function("document.querySelector(\".victim[data-id='1']\").classList.contains('confirmed')", timeout=5_000)
    assert bridge.store.decisions("r1")[1][0] == "confirmed"
    assert page.locator(".vicon.confirmed").count() == 1
    # the behaviour weights over time: one uPlot chart, a series per behaviour, the stand-in's weights
    # (obey_joystick 0, avoid_obstacles 1 - w, go_to_goal w: each point sums to 1)
    _wait(lambda: page.evaluate("(() => { const c = window.sarbotConsole.weightsChart(); return c && c.data[0].length > 5; })()"),
          10, "the weights chart to hold a few points")
    chart = page.evaluate("(() => { const c = window.sarbotConsole.weightsChart(); return {"
                          "inside: !!document.querySelector('#weights .uplot'), series: c.series.length, data: c.data,"
                          "width: c.width, box: document.getElementById('weights').clientWidth,"
                          "none: document.getElementById('wnone').hidden}; })()")
    behaviours = list(BEHAVIOURS)  # the hello's order
    assert chart["inside"] and chart["none"] and chart["series"] == len(behaviours) + 1, chart
    assert chart["width"] == chart["box"]  # as wide as its container
    xs, *ys = chart["data"]
    assert xs == sorted(xs) and len(ys) == len(behaviours)
    points = [dict(zip(behaviours, w)) for w in zip(*ys)]
    assert all(0.0 <= w <= 1.0 for p in points for w in p.values()), points
    assert all(p["obey_joystick"] == 0.0 and abs(sum(p.values()) - 1.0) < 1e-3 and 0.2 - 1e-3 <= p["go_to_goal"] <= 0.8 + 1e-3
               for p in points), points
    assert "obey joystick 0.00" in page.locator("#wlegend").inner_text()
    page.locator("#overlay").check()
    page.wait_for_timeout(800)
    _shot(page, tmp_path, "console-stand-in-robot")
    # the operator's waypoints: click to add, send; an empty list is refused with the reason
    page.get_by_role("button", name="Clear").click()
    page.get_by_role("button", name="Send to robot").click()
    page.wait_for_function("document.getElementById('wpmsg').textContent.startsWith('refused: waypoints: expected a non-empty list')",
                           timeout=5_000)
    pose = _state(page)["pose"]
    targets = [(pose["x_m"] - 2.0, pose["y_m"] - 2.0), (pose["x_m"] - 3.0, pose["y_m"] + 1.0)]
    _show(page, targets + [(pose["x_m"], pose["y_m"])])
    for e, n in targets:
        _click_map(page, e, n)
    assert page.locator("#wplist li[data-i]").count() == 2
    assert "(edited, not sent yet)" in page.locator("#wpstate").inner_text()
    page.get_by_role("button", name="Send to robot").click()
    page.wait_for_function("document.getElementById('wpmsg').textContent === 'sent 2 waypoints'", timeout=5_000)
    sent = bus.on("operator/waypoints")[-1]
    frame = bridge.frame
    for (e, n), p in zip(targets, sent.waypoints):
        pe, pn, _ = frame.to_enu(p.lat_deg, p.lon_deg)
        assert math.hypot(pe - e, pn - n) < 0.5  # where the operator clicked (within a few pixels)
    _wait(lambda: _state(page)["mission"]["waypoints_total"] == 2, 5, "the robot to take the new list")
    start = _state(page)["pose"]
    _wait(lambda: math.hypot(_state(page)["pose"]["x_m"] - start["x_m"], _state(page)["pose"]["y_m"] - start["y_m"]) > 1.0, 10,
          "the robot to drive towards the new waypoints")
    page.wait_for_selector(".wpicon.current", timeout=5_000)
    # the speed shown is what the base does (its wheel odometry: the stand-in drives at 0.8 m/s), then what control asks
    page.wait_for_function("/^base 0\\.(7[5-9]|80|81) m\\/s, 0\\.00 rad\\/s \\(odometry\\) · control asks 0\\.80 m\\/s$/"
                           ".test(document.getElementById('speed').textContent)", timeout=5_000)
    # mode, fusion and the joystick reach the bus as the robot's messages
    page.get_by_role("button", name="Teleoperation").click()
    _wait(lambda: bus.on("operator/control") and bus.on("operator/control")[-1].mode == "teleoperation", 5, "teleoperation")
    page.select_option("#strategy", "combined")
    page.locator("#lam").evaluate("(el) => { el.value = '0.3'; el.dispatchEvent(new Event('input')); }")
    page.get_by_role("button", name="Apply").click()
    _wait(lambda: (bus.on("operator/control")[-1].strategy, bus.on("operator/control")[-1].lam) == ("combined", 0.3), 5,
          "the fusion switch")
    page.locator("#stickinfo").click()  # the focus off the form: the keys drive
    page.keyboard.down("ArrowUp")
    page.wait_for_timeout(600)
    page.keyboard.up("ArrowUp")
    sticks = _wait(lambda: bus.on("operator/joystick"), 5, "a joystick message")
    assert any(abs(j.v_mps - 0.7) < 1e-6 and j.alpha_rad == 0.0 for j in sticks)  # forward at 0.7 of 1 m/s
    _wait(lambda: bus.on("operator/joystick")[-1].v_mps == 0.0, 5, "the stop when the key is released")
    # the e-stop: latched, the robot stops, until released
    page.locator("#estop").click()
    page.wait_for_function("document.getElementById('estop').textContent.startsWith('E-STOP LATCHED')", timeout=5_000)
    _wait(lambda: robot.estop, 5, "the e-stop to reach the robot")
    a = _state(page)["pose"]
    page.wait_for_timeout(1000)
    b = _state(page)["pose"]
    assert math.hypot(b["x_m"] - a["x_m"], b["y_m"] - a["y_m"]) < 0.05
    assert _state(page)["motors"]["reason"] == "e-stop"
    page.wait_for_function("document.getElementById('speed').textContent.startsWith("
                           "'base 0.00 m/s, 0.00 rad/s (odometry) · motors held by the e-stop')", timeout=5_000)
    _shot(page, tmp_path, "console-stand-in-estop")
    page.locator("#estop").click()
    _wait(lambda: not robot.estop, 5, "the release")
    # the link drops: the page says so at once
    server.stop()
    page.wait_for_function("!document.getElementById('banner').hidden && "
                           "document.getElementById('banner').textContent.includes('Link to the station lost')", timeout=3_000)
    assert page.locator("#robotlink").inner_text() == "robot: unknown (no link to the station)"  # not the old news
    _shot(page, tmp_path, "console-stand-in-link-lost")
    page.close()
    assert time.monotonic() - t0 < 90


# --- the page over sarbot run ----------------------------------------------------------------------------

LIVE_COMMAND = ["run", "--scenario", "field", "--seed", "0", "--resolution", "320x240", "--fast", "--linger", "120",
                "--time-limit", "400"]


@pytest.fixture(scope="module")
def live_run(tmp_path_factory):
    work = tmp_path_factory.mktemp("live")
    port = _free_port()
    log = (work / "run.log").open("wb")
    proc = subprocess.Popen([SARBOT, *LIVE_COMMAND, "--port", str(port), "--token", TOKEN], cwd=work, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}/?token={TOKEN}"
    try:
        _wait(lambda: proc.poll() is not None or _up(url), 120, "the station's page of sarbot run")
        assert proc.poll() is None, (work / "run.log").read_text()[-3000:]
        yield url, work
    finally:
        proc.terminate()
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()


def _up(url: str) -> bool:
    try:
        return httpx.get(url, timeout=2).status_code == 200
    except httpx.HTTPError:
        return False


def test_page_update_rate_and_camera_latency_over_sarbot_run(browser, live_run, tmp_path):
    """What the page measures itself over 10 s of sarbot run (window.sarbotStats), kept beside the screenshots."""
    url, _ = live_run
    page = browser.new_page(viewport=VIEWPORT)
    assert page.goto(url).status == 200
    page.wait_for_function("document.getElementById('cam').naturalWidth === 640", timeout=60_000)
    t0 = time.monotonic()
    page.wait_for_timeout(10_000)
    stats = page.evaluate("window.sarbotStats()")
    stats.update({"measured_s": round(time.monotonic() - t0, 1), "command": " ".join(LIVE_COMMAND),
                  "cpus": os.cpu_count(), "load_1min": round(os.getloadavg()[0], 2)})
    SHOTS.mkdir(parents=True, exist_ok=True)
    (SHOTS / "console-live-stats.json").write_text(json.dumps(stats, indent=2) + "\n")
    _shot(page, tmp_path, "console-live-stats")
    page.close()
    assert stats["camera_fps"] > 0 and stats["frames_drawn"] >= 2, stats
    lat = stats["latency_ms"]
    assert lat is not None and lat["n"] >= 2, stats
    assert all(math.isfinite(lat[k]) and 0 <= lat[k] < 2000 for k in ("last", "median", "max")), stats
    assert 0 <= lat["median_at_station"] <= lat["median"] and 0 <= lat["median_delivery"] <= lat["median"], stats
    assert 2 <= stats["state_hz"] <= 6, stats  # the live state: every 0.25 s
    # the page draws what the station gets: not faster, and not much slower (the image is fetched as it comes)
    assert stats["camera_fps"] <= 1.3 * stats["station_camera_fps"] + 0.3, stats
    assert stats["camera_fps"] >= 0.5 * stats["station_camera_fps"], stats


def test_console_over_sarbot_run(browser, live_run, tmp_path):
    url, work = live_run
    base = url.split("?")[0]
    page = browser.new_page(viewport=VIEWPORT)
    assert page.goto(base).status == 401 and "sarbot station" not in page.content()
    assert page.goto(url).status == 200
    page.wait_for_function("document.getElementById('robotlink').textContent.includes('heard')", timeout=60_000)
    page.wait_for_function("document.getElementById('cam').naturalWidth === 640", timeout=60_000)
    # the simulated site's own top-down picture under the map, over the site's 50 m square (field: ±25 m)
    page.wait_for_function("window.sarbotConsole.background() && window.sarbotConsole.background().loaded", timeout=30_000)
    _check_background_placed(page, (-25.0, -25.0, 25.0, 25.0))
    assert "top-down picture of field seed 0" in page.locator("#bginfo").inner_text()
    assert list(work.glob("sarbot-site-field-0-*.png"))  # drawn once, kept for the next run
    _shot(page, tmp_path, "console-live-start")
    # a victim appears (the robot on the scenario's own route) and the operator confirms it
    card = page.locator(".victim").first
    card.wait_for(timeout=400_000)
    vid = int(card.get_attribute("data-id"))
    card.get_by_role("button", name="Confirm").click()
    page.wait_for_function(f"document.querySelector(\".victim[data-id='{vid}']\").classList.contains('confirmed')", timeout=10_000)
    got = {v["victim_id"]: v for v in httpx.get(url.replace("/?", "/api/victims?")).json()}
    assert got[vid]["decision"] == "confirmed"
    _shot(page, tmp_path, "console-live-victim")
    # new waypoints, clicked on the map: the two of the scenario's (places known to be reachable) farthest
    # from the robot, so that it cannot reach the first (and end the mission) before the state shows it took
    # them; 8 m ahead if the page has no list
    s = _state(page)
    assert not s["mission"]["done"], "the mission ended before the waypoints could be changed" + _robot_log(work)
    pose = s["pose"]
    far = sorted(((w["east_m"], w["north_m"]) for w in s["waypoints"]),
                 key=lambda w: -math.hypot(w[0] - pose["x_m"], w[1] - pose["y_m"]))
    targets = [w for w in far[:2] if math.hypot(w[0] - pose["x_m"], w[1] - pose["y_m"]) > 5.0] or [
        (pose["x_m"] + 8 * math.cos(pose["yaw_rad"]), pose["y_m"] + 8 * math.sin(pose["yaw_rad"]))]
    page.get_by_role("button", name="Clear").click()
    _show(page, targets + [(pose["x_m"], pose["y_m"])])
    for e, n in targets:
        _click_map(page, e, n)
    page.get_by_role("button", name="Send to robot").click()
    page.wait_for_function(f"document.getElementById('wpmsg').textContent === 'sent {len(targets)} waypoints'", timeout=10_000)
    _wait(lambda: _state(page)["mission"]["waypoints_total"] == len(targets) and _state(page)["mission"]["waypoint_index"] == 0,
          60, "the robot to take the new waypoints", lambda: f"{_state(page)['mission']}{_robot_log(work)}")
    start = _state(page)["pose"]
    _wait(lambda: math.hypot(_state(page)["pose"]["x_m"] - start["x_m"], _state(page)["pose"]["y_m"] - start["y_m"]) > 1.0, 120,
          "the robot to drive towards the new waypoints")
    _shot(page, tmp_path, "console-live-waypoints")
    # the e-stop stops it
    page.locator("#estop").click()
    _wait(lambda: (_state(page)["mission"] or {}).get("estop"), 30, "the robot to report the e-stop")
    t_a, a = _state(page)["robot_clock_s"], _state(page)["pose"]
    _wait(lambda: _state(page)["robot_clock_s"] - t_a > 1.0, 60, "1 s of the robot's time")  # it brakes
    t_b, b = _state(page)["robot_clock_s"], _state(page)["pose"]
    _wait(lambda: _state(page)["robot_clock_s"] - t_b > 2.0, 60, "2 s more of the robot's time")
    c = _state(page)["pose"]
    assert math.hypot(c["x_m"] - b["x_m"], c["y_m"] - b["y_m"]) < 0.3, (a, b, c)  # standing (the pose filter jitters a little)
    assert "E-STOP LATCHED" in page.locator("#estop").inner_text()
    _shot(page, tmp_path, "console-live-estop")
    page.locator("#estop").click()
    _wait(lambda: not _state(page)["control"]["estop"], 10, "the release")
    page.close()


def test_joystick_over_sarbot_run(browser, live_run, tmp_path):
    """Teleoperation over sarbot run: the robot turns left on the arrow key and right on D (2 s of its clock
    each) and stands once the key is let go; then autonomous again. The page's state over each is kept
    beside the screenshots (``console-live-joystick.json``)."""
    url, work = live_run
    page = browser.new_page(viewport=VIEWPORT)
    assert page.goto(url).status == 200
    _wait(lambda: page.evaluate("document.getElementById('robotlink').textContent.includes('heard')"), 60,
          "the page to hear the robot", lambda: _robot_log(work))
    _wait(lambda: (_state(page) or {}).get("mission") and _state(page)["pose"], 60, "the robot's mission state and pose")
    if _state(page)["control"]["estop"]:  # left latched by a test before that failed
        page.locator("#estop").click()
    _wait(lambda: not _state(page)["control"]["estop"] and not _state(page)["mission"]["estop"], 30, "no e-stop")
    assert not _state(page)["mission"]["done"], "the mission ended before the joystick could be tried" + _robot_log(work)
    page.get_by_role("button", name="Teleoperation").click()
    _wait(lambda: _state(page)["mission"]["mode"] == "teleoperation", 30, "the robot to report teleoperation")
    page.locator("#stickinfo").click()  # the focus off the form fields: the keys drive
    trace, creep = {}, []
    for key, sign, way in (("ArrowLeft", 1, "left"), ("d", -1, "right")):
        page.keyboard.down(key)
        page.wait_for_function("/^keyboard: v 0\\.70 m\\/s · α [+-]1\\.57 rad \\((left|right)\\)$/"
                               ".test(document.getElementById('stickinfo').textContent)", timeout=5_000)
        assert page.locator("#stickinfo").inner_text().endswith(f"({way})")
        held = _follow(page, 2.0, 120)
        if way == "left":
            _shot(page, tmp_path, "console-live-joystick")  # the key still down
        page.keyboard.up(key)
        up_wall = time.monotonic()
        t_up = _state(page)["robot_clock_s"]
        page.wait_for_function("document.getElementById('stickinfo').textContent === 'stick released (sent a stop)'",
                               timeout=5_000)
        after = _follow(page, 5.0, 200)
        trace[way] = {"key": key, "held": held, "released_at_s": t_up, "after": after}
        SHOTS.mkdir(parents=True, exist_ok=True)
        (SHOTS / "console-live-joystick.json").write_text(json.dumps(trace, indent=1) + "\n")
        turned = held[-1]["yaw"] - held[0]["yaw"]
        print(f"joystick {way}: turned {turned:+.2f} rad in {held[-1]['t'] - held[0]['t']:.2f} s of the robot's clock")
        assert sign * turned > 0.5, (way, turned, held)  # ~1 rad/s at full turn: well over 0.5 rad in 2 s
        # the stop gets through: the page shows control asking no speed within 1 s of the key coming up
        # (t_up is the clock the page showed then, itself a link's delay behind the robot, so on a loaded
        # machine the stop lands later after t_up: the standing is timed from its arrival), timed on the
        # slower of the two clocks: `sarbot run --fast` runs the robot's clock faster than the wall's when it
        # can (a full suite run saw 1.28 s of it pass from the key-up the page showed), and slower when the
        # machine is loaded (another saw 1.08 s of the wall's pass and 0.26 s of the robot's)
        stopped = next((p for p in after if p["motors"]["v_mps"] == 0.0), None)
        assert stopped is not None and min(stopped["wall"] - up_wall, stopped["t"] - t_up) <= 1.0, (way, t_up, after)
        t_stop = stopped["t"]
        # from 0.5 s after the stop reached control the robot stands: control still asks nothing, the wheels
        # still, the pose put (the filter jitters a little, as under the e-stop), over 1.5 s of the robot's clock
        # and at least three states: the page's live state can stall for a second or two of that clock on a loaded
        # machine (a full suite run: two states 0.5 s apart between 0.5 and 2 s after the stop), so the 1.5 s
        # may start later
        rest = []
        for p in (p for p in after if p["t"] >= t_stop + 0.5):
            rest.append(p)
            if len(rest) >= 3 and rest[-1]["t"] - rest[0]["t"] >= 1.5:
                break
        assert len(rest) >= 3 and rest[-1]["t"] - rest[0]["t"] >= 1.0, after
        assert all(p["motors"]["v_mps"] == 0.0 for p in rest), (way, rest)
        moved = max(math.hypot(p["x"] - rest[0]["x"], p["y"] - rest[0]["y"]) for p in rest)
        spread = max(p["yaw"] for p in rest) - min(p["yaw"] for p in rest)
        # the base's speeds on the page are wheel odometry over its last 0.5 s: from 1 s after the stop
        # reached control they show only what the base did from 0.5 s on
        still = [p for p in rest if p["t"] >= t_stop + 1.0]
        v_max = max(abs(p["base"]["v_mps"]) for p in still)
        w_max = max(abs(p["base"]["yaw_rate_radps"]) for p in still)
        if moved >= 0.3 or spread >= 0.1 or v_max >= 0.05 or w_max >= 0.05:
            since = None  # from when on the wheels were still (s after the key came up), if they were by the end
            for p in reversed(after):
                if abs(p["base"]["v_mps"]) >= 0.05 or abs(p["base"]["yaw_rate_radps"]) >= 0.05:
                    break
                since = p["t"] - t_stop
            creep.append(f"{way}: from {rest[0]['t'] - t_stop:.1f} to {rest[-1]['t'] - t_stop:.1f} s after the stop reached control ({t_stop - t_up:.2f} s after the page saw the key up) it moved {moved:.2f} m and turned {spread:.2f} rad "
                         f"(wheels up to {v_max:.2f} m/s, {w_max:.2f} rad/s; control asks v 0, α "
                         f"{min(p['motors']['alpha_rad'] for p in rest):+.2f}..{max(p['motors']['alpha_rad'] for p in rest):+.2f} rad); "
                         + (f"the wheels still from {since:.1f} s" if since is not None else "the wheels not still by the end"))
    page.get_by_role("button", name="Autonomous").click()
    _wait(lambda: _state(page)["mission"]["mode"] == "autonomous", 30, "the robot to report autonomous")
    page.wait_for_function("document.getElementById('mode-autonomous').classList.contains('on')", timeout=5_000)
    page.close()
    assert not creep, "the robot does not stand within 0.5 s of its clock after the stop reaches control: " + "; ".join(creep)


def _follow(page, robot_s: float, timeout_s: float) -> list[dict]:
    """The page's state of the robot over ``robot_s`` seconds of its clock: per state its clock ``t`` (s),
    pose ``x``, ``y`` (m), ``yaw`` (rad, unwrapped from the first: a turn past ±π goes on counting) and
    what control asks (``motors``), the fusion's output (``fused``) and the wheel odometry (``base``)."""
    out: list[dict] = []
    raw = None
    end = time.monotonic() + timeout_s
    while not out or out[-1]["t"] - out[0]["t"] < robot_s:
        if time.monotonic() > end:
            raise AssertionError(f"timed out after {timeout_s:.0f} s waiting for {robot_s} s of the robot's clock: {out[-3:]}")
        s = _state(page)
        t, p = s["robot_clock_s"], s["pose"]
        if not out or t > out[-1]["t"]:
            yaw = p["yaw_rad"] if raw is None else out[-1]["yaw"] + math.remainder(p["yaw_rad"] - raw, math.tau)
            raw = p["yaw_rad"]
            out.append({"t": t, "x": p["x_m"], "y": p["y_m"], "yaw": round(yaw, 4), "motors": s["motors"],
                        "fused": s["fused"] and {k: s["fused"][k] for k in ("v_mps", "alpha_rad", "weights")},
                        "base": s["base"], "wall": time.monotonic()})
        time.sleep(0.1)
    return out


def _drag(page, a, b, steps: int = 8) -> None:
    """Press the mouse on map point ``a`` (east, north), move it to ``b``, let go."""
    box = page.locator("#map").bounding_box()
    (xa, ya), (xb, yb) = (page.evaluate(f"window.sarbotConsole.point({e}, {n})") for e, n in (a, b))
    page.mouse.move(box["x"] + xa, box["y"] + ya)
    page.mouse.down()
    page.mouse.move(box["x"] + xb, box["y"] + yb, steps=steps)
    page.mouse.up()


def _listed(page) -> list[tuple[float, float]]:
    """The waypoint list as the page writes it (E, N in m, 0.1 m)."""
    items = page.locator("#wplist li[data-i]").all_inner_texts()
    return [tuple(float(v) for v in re.match(r"E (-?[0-9.]+) N (-?[0-9.]+) m", t).groups()) for t in items]


def _near(got, want, tol: float) -> bool:
    return len(got) == len(want) and all(math.hypot(g[0] - w[0], g[1] - w[1]) <= tol for g, w in zip(got, want))


def test_waypoint_editing_and_the_joystick_pad_over_a_stand_in_robot(browser, fake_station, tmp_path):
    server, bus, bridge, robot = fake_station
    page = browser.new_page(viewport=VIEWPORT)
    t0 = time.monotonic()
    assert page.goto(server.url).status == 200
    page.wait_for_function("document.querySelectorAll('#wplist li[data-i]').length === 3", timeout=10_000)
    assert _listed(page) == [(6.0, 0.0), (6.0, 6.0), (0.0, 6.0)]  # the robot's own list
    _show(page, [(6.0, 0.0), (6.0, 6.0), (0.0, 6.0), (0.0, 0.0), (8.0, 4.0)])
    # drag waypoint 2 from (6, 6) to (8, 4): the marker and the list follow, no waypoint is added
    _drag(page, (6.0, 6.0), (8.0, 4.0))
    page.wait_for_function("document.getElementById('wpstate').textContent === '(edited, not sent yet)'", timeout=5_000)
    assert _near(_listed(page), [(6.0, 0.0), (8.0, 4.0), (0.0, 6.0)], 0.25), _listed(page)
    moved = page.evaluate("window.sarbotConsole.draft()")[1]
    x, y = page.evaluate(f"window.sarbotConsole.point({moved[0]}, {moved[1]})")
    mk = page.locator(".wpicon[title='waypoint 2']").bounding_box()
    mapbox = page.locator("#map").bounding_box()
    assert abs(mk["x"] + mk["width"] / 2 - mapbox["x"] - x) < 2 and abs(mk["y"] + mk["height"] / 2 - mapbox["y"] - y) < 2
    # reorder: the third one earlier; then delete the first
    page.locator("#wplist li[data-i='2'] button[title='earlier']").click()
    assert _near(_listed(page), [(6.0, 0.0), (0.0, 6.0), (8.0, 4.0)], 0.25), _listed(page)
    page.locator("#wplist li[data-i='0'] button[title='delete']").click()
    assert _near(_listed(page), [(0.0, 6.0), (8.0, 4.0)], 0.25), _listed(page)
    assert page.locator(".wpicon").count() == 2
    _shot(page, tmp_path, "console-stand-in-waypoints-edited")
    page.get_by_role("button", name="Send to robot").click()
    page.wait_for_function("document.getElementById('wpmsg').textContent === 'sent 2 waypoints'", timeout=5_000)
    sent = bus.on("operator/waypoints")[-1]
    got = [tuple(bridge.frame.to_enu(p.lat_deg, p.lon_deg)[:2]) for p in sent.waypoints]
    assert _near(got, [(0.0, 6.0), (8.0, 4.0)], 0.25), got  # what the robot was sent is what the list showed
    _wait(lambda: robot.following == sent, 5, "the stand-in to take the list")
    _wait(lambda: _state(page)["mission"]["waypoints_total"] == 2, 5, "the robot's state with the new list")
    # an invalid list: the station refuses it and the page shows its reason; nothing goes to the robot
    n_sent = len(bus.on("operator/waypoints"))
    _show(page, [(0.0, 0.0), (400.0, 0.0)])
    _click_map(page, 400.0, 0.0)
    assert len(_listed(page)) == 3
    page.get_by_role("button", name="Send to robot").click()
    page.wait_for_function("document.getElementById('wpmsg').textContent.startsWith('refused: ')", timeout=5_000)
    msg = page.locator("#wpmsg").inner_text()
    assert re.fullmatch(r"refused: waypoint 3: (39[6-9]|40[0-4]) m from the site's datum, expected within 300 m", msg), msg
    page.wait_for_function("document.getElementById('refusals').textContent.includes('waypoint 3: ')", timeout=5_000)
    assert len(bus.on("operator/waypoints")) == n_sent and robot.following == sent
    assert "(edited, not sent yet)" in page.locator("#wpstate").inner_text()  # the draft stays to be fixed
    _shot(page, tmp_path, "console-stand-in-waypoints-refused")
    page.get_by_role("button", name="Undo edits").click()
    assert _near(_listed(page), [(0.0, 6.0), (8.0, 4.0)], 0.25)
    # the on-screen pad: teleoperation, drag up and to the right, hold, let go
    page.get_by_role("button", name="Teleoperation").click()
    _wait(lambda: robot.mode == "teleoperation", 5, "teleoperation to reach the stand-in")
    before = len(robot.joysticks)
    start = _state(page)["pose"]
    pad = page.locator("#stick").bounding_box()
    cx, cy = pad["x"] + pad["width"] / 2, pad["y"] + pad["height"] / 2
    page.mouse.move(cx, cy)
    page.mouse.down()
    page.mouse.move(cx + 30, cy - 30, steps=5)  # 30 px of a 63 px radius each way: 0.67 of full speed, 45° right
    page.wait_for_timeout(1500)
    info = page.locator("#stickinfo").inner_text()
    _shot(page, tmp_path, "console-stand-in-joystick")
    page.mouse.up()
    sticks = robot.joysticks[before:]
    held = [j for j in sticks if j.v_mps > 0]
    assert len(held) >= 8, sticks  # every 100 ms while held
    assert all(abs(j.alpha_rad + math.pi / 4) < 0.01 for j in held), held  # along the drag: 45° right all the way
    assert all(abs(j.v_mps - 0.673) < 0.01 for j in held[-8:]), held  # held there: 0.67 m/s
    assert info.startswith("pad: v 0.67 m/s · α -0.79 rad (right)"), info
    _wait(lambda: robot.joysticks[-1].v_mps == 0.0, 5, "the stop when the pad is let go")
    page.wait_for_function("document.getElementById('stickinfo').textContent === 'stick released (sent a stop)'", timeout=5_000)
    end = _state(page)["pose"]
    assert math.hypot(end["x_m"] - start["x_m"], end["y_m"] - start["y_m"]) > 0.5  # the stand-in drove on the pad
    assert end["yaw_rad"] < start["yaw_rad"] - 0.5  # and turned right (clockwise)
    page.close()
    assert time.monotonic() - t0 < 60
