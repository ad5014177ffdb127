"""The operator console in Chromium over robot and station as two processes (``sarbot robot`` and
``sarbot station`` on a loopback Zenoh link): the station is SIGKILLed mid-mission and started again on
the same SQLite file; the page, reloaded, lists the same victims (ids, positions, the operator's
confirmation), none twice. Screenshots before and after go to ``build/screenshots/``.
"""

from __future__ import annotations

import math
import signal
import subprocess
from pathlib import Path

import httpx

from tests.launch.helpers import free_port
from tests.station.test_console_browser import (
    SARBOT,
    TOKEN,
    VIEWPORT,
    _shot,
    _state,
    _up,
    _wait,
    browser,  # noqa: F401 - the module's Chromium, a fixture
)

ROBOT = ["robot", "--scenario", "field", "--seed", "3", "--resolution", "320x240", "--fast", "--time-limit", "150"]


def _start(argv: list[str], log: Path, cwd: Path) -> subprocess.Popen:
    with log.open("ab") as out:  # the child keeps its own copy of the descriptor
        return subprocess.Popen([SARBOT, *argv], stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, cwd=cwd)


def _stop(proc: subprocess.Popen | None) -> None:
    if proc is None or proc.poll() is not None:
        return
    proc.send_signal(signal.SIGTERM)
    try:
        proc.wait(20)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(10)


def _listed(page) -> tuple[list[int], dict[int, dict]]:
    """The victim cards' ids in the page's order, and the page's state of each victim by id."""
    cards = [int(i) for i in page.locator(".victim").evaluate_all("(els) => els.map((e) => e.dataset.id)")]
    return cards, {v["victim_id"]: v for v in _state(page)["victims"]}


def test_station_restarted_mid_mission_shows_the_same_victims(browser, tmp_path):  # noqa: F811
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    port, db = free_port(), tmp_path / "station.db"
    url = f"http://127.0.0.1:{port}/?token={TOKEN}"
    station_argv = ["station", "--connect", endpoint, "--port", str(port), "--token", TOKEN, "--db", str(db)]
    robot_log, station_log = tmp_path / "robot.log", tmp_path / "station.log"
    robot = _start([*ROBOT, "--listen", endpoint, "--victims-state", str(tmp_path / "robot-victims.db")], robot_log, tmp_path)
    station = _start(station_argv, station_log, tmp_path)
    page = None
    try:
        _wait(lambda: station.poll() is not None or _up(url), 60, "the station's page")
        assert station.poll() is None, station_log.read_text()[-2000:]
        page = browser.new_page(viewport=VIEWPORT)
        assert page.goto(url).status == 200
        page.wait_for_function("document.getElementById('robotlink').textContent.includes('heard')", timeout=120_000)
        # a victim appears; the operator confirms the first one listed
        card = page.locator(".victim").first
        card.wait_for(timeout=500_000)
        assert robot.poll() is None, "the mission ended before the station could be restarted: " + robot_log.read_text()[-2000:]
        vid = int(card.get_attribute("data-id"))
        card.get_by_role("button", name="Confirm").click()
        page.wait_for_function(f"document.querySelector(\".victim[data-id='{vid}']\").classList.contains('confirmed')",
                               timeout=10_000)
        page.wait_for_timeout(500)  # the card's snapshot drawn for the screenshot
        cards, before = _listed(page)
        assert sorted(cards) == sorted(before) and len(set(cards)) == len(cards), (cards, before)
        assert before[vid]["decision"] == "confirmed"
        assert not _state(page)["mission"]["done"]
        _shot(page, tmp_path, "console-restart-before")

        station.send_signal(signal.SIGKILL)  # the station crashes mid-mission
        station.wait(10)
        page.wait_for_function("document.getElementById('banner').textContent.includes('Link to the station lost')",
                               timeout=10_000)
        assert robot.poll() is None, "the mission ended while the station was down"
        station = _start(station_argv, station_log, tmp_path)  # ... and comes back on the same file
        _wait(lambda: station.poll() is not None or _up(url), 60, "the restarted station's page")
        assert station.poll() is None, station_log.read_text()[-2000:]
        page.reload()
        page.wait_for_function("document.getElementById('robotlink').textContent.includes('heard')", timeout=60_000)
        page.wait_for_function(f"document.querySelectorAll('.victim').length >= {len(before)}", timeout=30_000)
        page.wait_for_timeout(500)
        # the robot drives on and may report a new victim between two reads: read the station's answer
        # and the page until they are of one moment (the page a state behind at most)
        def _one_moment():
            api = [v["victim_id"] for v in httpx.get(url.replace("/?", "/api/victims?"), timeout=10).json()]
            cards, after = _listed(page)
            return (cards, after, api) if sorted(api) == sorted(after) else None
        cards, after, api = _wait(_one_moment, 10, "the page and the station's answer to list the same victims",
                                  lambda: _listed(page))
        _shot(page, tmp_path, "console-restart-after")
        # every victim once: on the page as cards, in its state, and in the station's answer
        assert len(set(cards)) == len(cards) and sorted(cards) == sorted(after), (cards, after)
        assert sorted(api) == sorted(after), (api, after)
        assert set(before) <= set(after), (before, after)
        for i, b in before.items():
            a = after[i]
            # the same track (its first sighting), where it was: the same report, or a later one the robot
            # sent meanwhile (refined: more sightings, the same person, its kind perhaps another by now:
            # a track's kind is its sightings' majority)
            assert a["first_seen_ns"] == b["first_seen_ns"], (b, a)
            off = math.hypot(a["east_m"] - b["east_m"], a["north_m"] - b["north_m"])
            if a["sightings"] == b["sightings"]:
                assert off < 0.03 and a["last_seen_ns"] == b["last_seen_ns"] and a["kind"] == b["kind"], (b, a)
            else:
                # refined by the sightings since (reports err by 0.6-1.2 m on average): still the same person,
                # within the match radius of the report it was
                assert a["sightings"] > b["sightings"] and a["last_seen_ns"] > b["last_seen_ns"] and off < 2.0, (b, a)
            assert a["decision"] == b["decision"], (b, a)
            text = page.locator(f".victim[data-id='{i}']").inner_text()
            assert f"#{i} {a['kind']}" in text and ("confirmed" in text) == (i == vid), text
        page.wait_for_function(f"document.querySelector(\".victim[data-id='{vid}']\").classList.contains('confirmed')",
                               timeout=5_000)
        assert page.locator(f".victim[data-id='{vid}'] button", has_text="Undo confirm").count() == 1
        print(f"before the kill: {[(i, b['sightings'], round(b['east_m'], 2), round(b['north_m'], 2)) for i, b in before.items()]}; "
              f"after the restart: {[(i, a['sightings'], round(a['east_m'], 2), round(a['north_m'], 2)) for i, a in after.items()]}")
    finally:
        if page is not None:
            page.close()
        _stop(station)
        _stop(robot)
