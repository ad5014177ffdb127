"""The operator's commands from a hostile console (issue 20): random JSON objects, wrong types,
NaN/inf, huge strings and numbers, out-of-range joystick and waypoints. :func:`parse_command` gives a
command within the limits or a :class:`CommandError` of one short line; never another exception.
Over the WebSocket: random and malformed frames, JSON nested thousands deep, replayed frames (a
command id again or lower on a connection) are refused with a reason, logged, and the link stays up."""

from __future__ import annotations

import json
import logging
import math
import warnings

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

with warnings.catch_warnings():  # as in test_console: this Starlette's test client would rather have httpx2
    warnings.simplefilter("ignore")
    from starlette.testclient import TestClient

from sarbot.navigation.geodesy import LocalFrame
from sarbot.station import commands as cmds
from sarbot.station.bridge import StationBridge
from sarbot.station.server import make_app
from sarbot.station.store import VictimStore
from tests.station.fake_robot import FakeBus

FRAME = LocalFrame(50.0, 4.0)
LIMITS = cmds.Limits(v_max_mps=1.0, alpha_max_rad=math.pi, strategies=("combined", "weighted-sum"),
                     lambda_strategies=("combined",), max_waypoints=10, max_range_m=300.0, min_separation_m=0.5)
TOKEN = "fuzz-token-123"
SETTINGS = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])

_NUM = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.floats(-2, 2), st.integers(-5, 5), st.integers(),
                 st.just(10**400), st.sampled_from([math.nan, math.inf, -math.inf, 1e308, -0.0, 0.5, 1.0, math.pi]))
_ANY = st.recursive(st.one_of(st.none(), st.booleans(), _NUM, st.text(max_size=20), st.text(min_size=5000, max_size=6000)),
                    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=4),
                    max_leaves=10)
_POINT = st.one_of(
    st.fixed_dictionaries({"lat_deg": st.floats(49.999, 50.001) | _NUM, "lon_deg": st.floats(3.999, 4.001) | _NUM}),
    st.fixed_dictionaries({"east_m": st.floats(-400, 400) | _NUM, "north_m": st.floats(-400, 400) | _NUM}),
    _ANY)
_COMMANDS = st.one_of(
    st.fixed_dictionaries({"type": st.just("joystick"), "v_mps": _NUM | _ANY, "alpha_rad": _NUM | _ANY}),
    st.fixed_dictionaries({"type": st.just("joystick"), "v_mps": st.floats(-0.5, 1.5), "alpha_rad": st.floats(-4, 4)}),
    st.fixed_dictionaries({"type": st.just("waypoints"), "waypoints": st.lists(_POINT, max_size=12) | _ANY}),
    st.fixed_dictionaries({"type": st.just("mode"), "mode": st.sampled_from(cmds.MODES) | _ANY}),
    st.fixed_dictionaries({"type": st.just("estop"), "engaged": st.booleans() | _ANY}),
    st.fixed_dictionaries({"type": st.just("fusion"), "strategy": st.sampled_from(LIMITS.strategies) | _ANY,
                           "lam": st.floats(-0.5, 1.5) | _ANY}),
    st.fixed_dictionaries({"type": st.just("decision"), "victim_id": st.integers(-2, 2**70) | _ANY,
                           "decision": st.sampled_from(["confirmed", "dismissed", None]) | _ANY}),
    st.fixed_dictionaries({"type": st.just("ping"), "t": _NUM | _ANY}),
    st.dictionaries(st.text(max_size=8), _ANY, max_size=4).map(lambda d: {**d, "type": d.get("type", "joystick")}),
    _ANY,
)


def _within_limits(cmd: cmds.Command) -> None:
    if isinstance(cmd, cmds.Joystick):
        assert 0 <= cmd.v_mps <= LIMITS.v_max_mps and abs(cmd.alpha_rad) <= LIMITS.alpha_max_rad
    elif isinstance(cmd, cmds.Waypoints):
        assert 1 <= len(cmd.points) <= LIMITS.max_waypoints
        enu = []
        for lat, lon in cmd.points:
            assert math.isfinite(lat) and math.isfinite(lon) and abs(lat) <= 90 and abs(lon) <= 180
            e, n, _ = FRAME.to_enu(lat, lon)
            assert math.hypot(e, n) <= LIMITS.max_range_m + 1e-6
            assert all(math.hypot(e - a, n - b) >= LIMITS.min_separation_m - 1e-9 for a, b in enu)
            enu.append((e, n))
    elif isinstance(cmd, cmds.Mode):
        assert cmd.mode in cmds.MODES
    elif isinstance(cmd, cmds.EStop):
        assert isinstance(cmd.engaged, bool)
    elif isinstance(cmd, cmds.Fusion):
        assert cmd.strategy in LIMITS.strategies
        assert cmd.lam is None or (0 <= cmd.lam <= 1 and cmd.strategy in LIMITS.lambda_strategies)
    elif isinstance(cmd, cmds.Decision):
        assert isinstance(cmd.victim_id, int) and not isinstance(cmd.victim_id, bool)
        assert 0 <= cmd.victim_id <= cmds.MAX_VICTIM_ID and cmd.decision in ("confirmed", "dismissed", None)
    else:
        assert isinstance(cmd, cmds.Ping) and math.isfinite(cmd.t)


@SETTINGS
@given(obj=_COMMANDS)
def test_a_random_command_is_within_the_limits_or_refused_in_one_short_line(obj):
    try:
        cmd = cmds.parse_command(obj, LIMITS, FRAME)
    except cmds.CommandError as err:
        text = str(err)
        assert text and "\n" not in text and len(text) <= cmds.MAX_REASON, text[:400]
        return
    _within_limits(cmd)


@pytest.mark.parametrize("obj, why", [
    ({"type": "joystick", "v_mps": 10**400, "alpha_rad": 0}, "must be finite"),  # before: OverflowError
    ({"type": "joystick", "v_mps": 1.5, "alpha_rad": 0}, "expected 0 to 1 m/s"),
    ({"type": "joystick", "v_mps": 0.5, "alpha_rad": 4.0}, "alpha_rad 4 is out of range"),
    ({"type": "joystick", "v_mps": "0.5", "alpha_rad": 0}, "must be a number"),
    ({"type": "joystick", "v_mps": math.inf, "alpha_rad": 0}, "must be finite"),
    ({"type": "waypoints", "waypoints": [{"east_m": 1, "north_m": 1}, {"east_m": 1.2, "north_m": 1}]}, "apart"),
    ({"type": "waypoints", "waypoints": [{"east_m": 301, "north_m": 0}]}, "within 300 m"),
    ({"type": "waypoints", "waypoints": [{"lat_deg": 95, "lon_deg": 4}]}, "lat_deg 95 is out of range"),
    ({"type": "waypoints", "waypoints": [{1: 2, "a": 3}]}, "needs lat_deg"),  # before: TypeError (sorting keys)
    ({"type": "x" * 1_000_000}, "unknown command type"),  # before: the megabyte echoed and logged
    ({"type": "decision", "victim_id": 2**70, "decision": "confirmed"}, "victim_id"),  # before: SQLite OverflowError
    ({"type": "decision", "victim_id": 1, "decision": ["confirmed"]}, "not a decision"),
    ({"type": "mode", "mode": ["autonomous"]}, "not a mode"),
    ({"type": ["joystick"]}, "unknown command type"),
])
def test_bad_commands_are_refused_with_a_short_reason(obj, why):
    with pytest.raises(cmds.CommandError, match=why) as info:
        cmds.parse_command(obj, LIMITS, FRAME)
    assert len(str(info.value)) <= cmds.MAX_REASON


# ------------------------------------------------------------------------ over the WebSocket

@pytest.fixture
def client(tmp_path):
    bus = FakeBus()
    store = VictimStore(tmp_path / "station.db")
    bridge = StationBridge(bus, store, resync_s=60.0, frame=FRAME, limits=LIMITS, control_period_s=60.0)
    client = TestClient(make_app(bridge, TOKEN, push_s=60.0))
    yield client, bridge, bus
    client.close()
    bridge.close()
    store.close()


def _reply(ws) -> dict:
    while True:
        m = ws.receive_json()
        if m["type"] in ("ack", "refused", "pong"):
            return m


_FRAMES = st.one_of(
    st.text(max_size=200), st.binary(max_size=100).map(lambda b: b.decode("latin-1")),
    _COMMANDS.map(lambda o: json.dumps(o, allow_nan=True, default=str)),
    st.integers(1, 20_000).map(lambda n: "[" * n + "]" * n), st.integers(1, 20_000).map(lambda n: '{"a":' * n + "1" + "}" * n),
    st.sampled_from(["NaN", "Infinity", '{"type": "ping", "t": NaN}', '{"type": "joystick", "v_mps": 1e999, "alpha_rad": 0}',
                     "null", "[]", '"x"', "{", '{"type": "ping", "t": 1, "id": true}', "\x00", "9" * 5000]),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                  HealthCheck.function_scoped_fixture])
@given(frames=st.lists(_FRAMES, min_size=1, max_size=6))
def test_random_frames_are_answered_and_the_link_stays_up(client, frames):
    client, bridge, bus = client
    refusals = len(bridge.refusals)
    with client.websocket_connect(f"/ws?token={TOKEN}") as ws:
        assert ws.receive_json()["type"] == "hello"
        for text in frames:
            ws.send_text(text)
            m = _reply(ws)
            if m["type"] == "refused":
                assert m["reason"] and "\n" not in m["reason"] and len(m["reason"]) <= 400
        ws.send_text(json.dumps({"type": "ping", "t": 1.5}))  # no id: whatever ids the frames had
        m = _reply(ws)
        assert m["type"] == "pong" and m["t"] == 1.5
    assert len(bridge.refusals) >= refusals


def test_deep_json_malformed_frames_and_replays_are_refused_logged_and_the_link_stays_up(client, caplog):
    client, bridge, bus = client
    caplog.set_level(logging.WARNING)
    with client.websocket_connect(f"/ws?token={TOKEN}") as ws:
        assert ws.receive_json()["type"] == "hello"
        ws.send_text("[" * 30_000 + "]" * 30_000)  # before: a RecursionError ended the connection
        assert _reply(ws)["reason"].startswith("a command must be JSON")
        ws.send_bytes(b"\x00\x01")
        assert "JSON text message" in _reply(ws)["reason"]
        ws.send_text("x" * 70_000)
        assert "at most 64 KiB" in _reply(ws)["reason"]
        ok = {"type": "joystick", "v_mps": 0.2, "alpha_rad": 0.1, "id": 5}
        ws.send_text(json.dumps(ok))
        assert _reply(ws)["type"] == "ack"
        sent = len(bus.published)
        ws.send_text(json.dumps(ok))  # the same frame again
        r = _reply(ws)
        assert r["type"] == "refused" and "again or out of order" in r["reason"] and r["id"] == 5
        ws.send_text(json.dumps({**ok, "id": 3}))  # an older one
        assert "again or out of order" in _reply(ws)["reason"]
        assert len(bus.published) == sent  # neither went on the bus
        ws.send_text(json.dumps({"type": "ping", "t": 2.0, "id": 6}))
        assert _reply(ws)["type"] == "pong"
        ws.send_text(json.dumps({"type": "joystick", "v_mps": 5, "alpha_rad": 0, "id": 7}))
        assert "expected 0 to 1 m/s" in _reply(ws)["reason"]
    text = caplog.text
    assert "a command must be JSON" in text and "again or out of order" in text and "expected 0 to 1 m/s" in text
    assert len(bridge.refusals) >= 6


def test_a_new_connection_starts_its_own_count_and_a_wrong_token_gets_nothing(client):
    client, bridge, bus = client
    for _ in range(2):
        with client.websocket_connect(f"/ws?token={TOKEN}") as ws:
            ws.receive_json()
            ws.send_text(json.dumps({"type": "ping", "t": 1, "id": 1}))
            assert _reply(ws)["type"] == "pong"
    r = client.post("/api/command?token=wrong", json={"type": "estop", "engaged": True})
    assert r.status_code == 401 and not bus.published


def test_deep_json_posted_is_refused_not_a_server_error(client):
    client, bridge, bus = client
    r = client.post(f"/api/command?token={TOKEN}", content=b"[" * 100_000 + b"]" * 100_000)
    assert r.status_code == 400 and r.json()["type"] == "refused"
