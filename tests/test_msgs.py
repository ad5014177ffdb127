"""sarbot.msgs: every message round-trips on the bus and in JSON, and bad payloads are MessageErrors."""

from __future__ import annotations

import math

import msgspec
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sarbot import msgs as m

CAM = m.CameraInfo(width=8, height=6, fx=5.0, fy=5.0, cx=3.5, cy=2.5, baseline_m=0.12)


def examples() -> list[m.Message]:
    img = np.arange(48, dtype=np.uint8).reshape(6, 8)
    return [
        m.StereoFrame(stamp_ns=1, left=img, right=img[::-1].copy(), camera=CAM),
        m.Traversability(stamp_ns=2, alpha_rad=np.linspace(0.5, -0.5, 8), f=np.linspace(0, 1, 8),
                         nearest_m=np.r_[np.full(7, 3.0), np.inf], obstacle_image=np.full((6, 8), 128, np.uint8)),
        m.Joystick(stamp_ns=3, v_mps=0.5, alpha_rad=-0.2),
        m.Goal(stamp_ns=4, x_m=1.0, y_m=2.0, yaw_rad=0.3, target_x_m=4.0, target_y_m=5.0, distance_m=6.0),
        m.FusedCommand(stamp_ns=5, v_mps=0.4, alpha_rad=0.1, strategy="combined", lam=0.5,
                       weights={"go_to_goal": 1.0}, shares={"go_to_goal": 1.0}),
        m.MotorCommand(stamp_ns=6, v_mps=0.3, alpha_rad=0.1, cap_mps=0.3, reason="obstacle"),
        m.GnssFix(stamp_ns=7, sentence="GGA", valid=True, lat_deg=50.844, lon_deg=4.396, alt_m=10.0, quality=1,
                  num_satellites=8, hdop=0.9, time_utc_s=3600.5),
        m.GnssFix(stamp_ns=7, sentence="RMC", valid=False),
        m.Odometry(stamp_ns=8, x_m=1.0, y_m=-1.0, yaw_rad=0.2),
        m.Pose(stamp_ns=9, x_m=1.0, y_m=2.0, yaw_rad=3.0, covariance=tuple(float(i) for i in range(9))),
        m.Detections(stamp_ns=10, detections=(m.Detection("head-left", 1, 2, 30, 10, 0.8),)),
        m.VictimReport(stamp_ns=11, victim_id=3, kind="head-right", east_m=1.0, north_m=2.0, lat_deg=50.0, lon_deg=4.0,
                       confidence=0.9, first_seen_ns=5, last_seen_ns=11, sightings=4, snapshot=b"\xff\xd8jpeg"),
        m.WaypointList(stamp_ns=12, waypoints=(m.GeoPoint(50.0, 4.0), m.GeoPoint(50.001, 4.001))),
        m.MissionState(stamp_ns=13, mode="autonomous", waypoint_index=1, waypoints_total=2),
        m.NmeaSentence(stamp_ns=14, text="$GPGGA,120000.00,5050.6400,N,00423.7600,E,1,09,0.9,10.0,M,0.0,M,,*6B"),
        m.Heading(stamp_ns=15, yaw_rad=1.2),
        m.Disparity(stamp_ns=16, disparity=np.full((6, 8), np.nan, np.float32), camera=CAM,
                    ground_line=m.GroundLineFit(slope=0.2, horizon_row=-3.5, v_top=2, v_bottom=5, support=40)),
        m.ObstaclePoints(stamp_ns=17, points_m=np.array([[1.0, 0.5], [2.0, -0.5]])),
        m.Path(stamp_ns=18, points_m=np.array([[0.0, 0.0], [3.0, 4.0]]), waypoint_index=1),
        m.OccupancyGrid(stamp_ns=19, cells=np.zeros((4, 5), np.uint8), resolution_m=0.25, origin_m=(-1.0, -2.0)),
        m.OperatorControl(stamp_ns=20, mode="teleoperation", estop=True, strategy="combined", lam=0.3),
        m.Clock(stamp_ns=21),
    ]


def _equal(a: m.Message, b: m.Message) -> bool:
    for name in a.__struct_fields__:
        x, y = getattr(a, name), getattr(b, name)
        if isinstance(x, np.ndarray):
            if x.dtype != y.dtype or not np.array_equal(x, y, equal_nan=x.dtype.kind == "f"):
                return False
        elif x != y:
            return False
    return True


@pytest.mark.parametrize("msg", examples(), ids=lambda msg: type(msg).__name__)
def test_round_trip_on_the_bus_and_in_json(msg):
    assert _equal(m.decode(m.encode(msg), type(msg)), msg)
    assert _equal(m.decode_json(m.encode_json(msg), type(msg)), msg)


def test_every_topic_has_a_type_with_a_schema_and_a_frame():
    assert set(m.TOPICS.values()) == {type(e) for e in examples()}
    for topic, typ in m.TOPICS.items():
        assert m.topic_type(topic) is typ
        schema = m.json_schema(typ)
        assert typ.__name__ in schema["$defs"]
    with pytest.raises(m.MessageError, match="unknown topic"):
        m.topic_type("victims/nope")
    assert m.Goal(stamp_ns=0, x_m=0, y_m=0, yaw_rad=0, target_x_m=0, target_y_m=0).frame_id == "map"
    assert m.Odometry(stamp_ns=0, x_m=0, y_m=0, yaw_rad=0).frame_id == "odom"


def test_wrong_type_or_version_does_not_decode():
    goal = m.encode(examples()[3])
    with pytest.raises(m.MessageError, match="Joystick"):
        m.decode(goal, m.Joystick)
    other = msgspec.msgpack.encode({**msgspec.msgpack.decode(goal), "type": "sarbot.Goal/2"})
    with pytest.raises(m.MessageError, match="Goal"):
        m.decode(other, m.Goal)


@pytest.mark.parametrize("kwargs, match", [
    (dict(x_m=math.nan), "x_m must be finite"),
    (dict(stamp_ns=-1), "stamp_ns"),
    (dict(distance_m=math.inf), "distance_m must be finite"),
])
def test_construction_checks_values(kwargs, match):
    base = dict(stamp_ns=4, x_m=1.0, y_m=2.0, yaw_rad=0.3, target_x_m=4.0, target_y_m=5.0)
    with pytest.raises(m.MessageError, match=match):
        m.Goal(**{**base, **kwargs})


def test_shapes_and_ranges_are_checked():
    with pytest.raises(m.MessageError, match="length 3"):
        m.Traversability(stamp_ns=0, alpha_rad=np.zeros(3), f=np.zeros(4), nearest_m=np.zeros(3))
    with pytest.raises(m.MessageError, match="camera 8x6"):
        m.StereoFrame(stamp_ns=0, left=np.zeros((5, 8), np.uint8), right=np.zeros((5, 8), np.uint8), camera=CAM)
    with pytest.raises(m.MessageError, match="lat_deg"):
        m.GnssFix(stamp_ns=0, sentence="GGA", valid=True, lat_deg=200.0, lon_deg=0.0)
    with pytest.raises(m.MessageError, match="needs lat_deg"):
        m.GnssFix(stamp_ns=0, sentence="GGA", valid=True)
    with pytest.raises(m.MessageError, match="GeoPoint"):
        m.GeoPoint(91.0, 0.0)


def test_an_array_with_the_wrong_byte_count_is_refused():
    raw = msgspec.msgpack.decode(m.encode(examples()[1]))
    raw["f"]["data"] = raw["f"]["data"][:-8]
    with pytest.raises(m.MessageError, match="needs 64 bytes"):
        m.decode(msgspec.msgpack.encode(raw), m.Traversability)


@settings(max_examples=300, deadline=None)
@given(data=st.binary(max_size=256), index=st.integers(0, len(examples()) - 1))
def test_random_bytes_never_raise_anything_but_message_error(data, index):
    typ = type(examples()[index])
    try:
        m.decode(data, typ)
    except m.MessageError:
        pass


@settings(max_examples=200, deadline=None)
@given(index=st.integers(0, len(examples()) - 1), cut=st.integers(0, 10_000), flip=st.integers(0, 255))
def test_truncated_or_corrupted_messages_never_raise_anything_but_message_error(index, cut, flip):
    msg = examples()[index]
    data = bytearray(m.encode(msg))
    data = data[: cut % max(1, len(data))]
    if data:
        data[cut % len(data)] ^= flip
    try:
        m.decode(bytes(data), type(msg))
    except m.MessageError:
        pass
