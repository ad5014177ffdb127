"""The recorder: every message back equal after a round trip, Foxglove channels that decode, a .part
file while recording and after a kill."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import cv2
import numpy as np
import pytest
from mcap.reader import make_reader

from sarbot import msgs
from sarbot.log import LogError, LogReader, Recorder
from sarbot.log.channels import VIEWER_CHANNELS
from tests.log.scripted import CAMERA, H, W, frame

REPO = Path(__file__).resolve().parents[2]


def _gga() -> str:
    body = "GPGGA,120000.00,5048.0000,N,00424.0000,E,1,08,0.9,10.0,M,,,,"
    check = 0
    for ch in body:
        check ^= ord(ch)
    return f"${body}*{check:02X}"


def sample_messages(t: int) -> list[tuple[str, msgs.Message]]:
    """One message of every topic at stamp ``t`` (ns)."""
    f = frame(7, t)
    obstacles = np.zeros((H, W), np.uint8)
    obstacles[20:, 30:40] = 255
    obstacles[:5] = 128
    ok, jpg = cv2.imencode(".jpg", f.left[10:26, 17:29])
    out = {
        "camera/stereo": f,
        "clock": msgs.Clock(stamp_ns=t),
        "perception/traversability": msgs.Traversability(stamp_ns=t, alpha_rad=np.linspace(0.5, -0.5, 8), f=np.ones(8),
                                                         nearest_m=np.full(8, np.inf), obstacle_image=obstacles),
        "operator/joystick": msgs.Joystick(stamp_ns=t, v_mps=0.4, alpha_rad=-0.1),
        "operator/waypoints": msgs.WaypointList(stamp_ns=t, waypoints=(msgs.GeoPoint(lat_deg=50.8, lon_deg=4.4),)),
        "navigation/goal": msgs.Goal(stamp_ns=t, x_m=1.0, y_m=2.0, yaw_rad=0.3, target_x_m=5.0, target_y_m=6.0),
        "control/fused": msgs.FusedCommand(stamp_ns=t, v_mps=0.5, alpha_rad=0.1, strategy="weighted-sum", lam=0.5,
                                           weights={"avoid": 0.7}, shares={"avoid": 1.0}),
        "control/motors": msgs.MotorCommand(stamp_ns=t, v_mps=0.4, alpha_rad=0.1, cap_mps=0.4, reason="near"),
        "sensors/gnss": msgs.GnssFix(stamp_ns=t, sentence="GGA", valid=True, lat_deg=50.80001, lon_deg=4.40002, alt_m=12.0),
        "sensors/odometry": msgs.Odometry(stamp_ns=t, x_m=1.5, y_m=-0.5, yaw_rad=0.2),
        "localization/pose": msgs.Pose(stamp_ns=t, x_m=1.25, y_m=-0.75, yaw_rad=0.5, covariance=(0.1,) * 9),
        "victims/detections": msgs.Detections(stamp_ns=t, detections=(msgs.Detection("head-left", 1, 2, 30, 10, 3.5),)),
        "victims/reports": msgs.VictimReport(stamp_ns=t, victim_id=3, kind="head-left", east_m=4.0, north_m=5.0,
                                             lat_deg=50.8, lon_deg=4.4, confidence=0.8, first_seen_ns=0,
                                             last_seen_ns=t, sightings=2, snapshot=jpg.tobytes()),
        "mission/state": msgs.MissionState(stamp_ns=t, mode="autonomous", waypoint_index=1, waypoints_total=3),
        "sensors/nmea": msgs.NmeaSentence(stamp_ns=t, text=_gga()),
        "sensors/compass": msgs.Heading(stamp_ns=t, yaw_rad=0.25),
        "perception/disparity": msgs.Disparity(stamp_ns=t, disparity=np.full((H, W), 3.0, np.float32), camera=CAMERA),
        "perception/obstacles": msgs.ObstaclePoints(stamp_ns=t, points_m=np.array([[2.0, 0.5], [3.0, -1.0]])),
        "navigation/path": msgs.Path(stamp_ns=t, points_m=np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 1.5]])),
        "navigation/grid": msgs.OccupancyGrid(stamp_ns=t, cells=np.eye(6, 8, dtype=np.uint8) * 255, resolution_m=0.5,
                                              origin_m=(-1.0, -2.0)),
        "operator/control": msgs.OperatorControl(stamp_ns=t, estop=True, strategy="combined", lam=0.3),
    }
    assert set(out) == set(msgs.TOPICS)
    return list(out.items())


def _record(path: Path, n: int = 3, **kw) -> list[tuple[str, msgs.Message]]:
    sent = []
    with Recorder(path, **kw) as rec:
        for k in range(n):
            for topic, m in sample_messages(k * 100_000_000):
                rec(topic, m)
                sent.append((topic, m))
    return sent


def _key(item):
    topic, m = item
    return m.stamp_ns, topic, msgs.encode(m)


def test_every_topic_comes_back_equal(tmp_path):
    path = tmp_path / "run.mcap"
    sent = _record(path)
    assert path.exists() and not (tmp_path / "run.mcap.part").exists()
    got = list(LogReader(path).messages())
    assert len(got) == len(sent)
    # log-time order; within one stamp the order written
    assert [(t, msgs.encode(m)) for t, m in got] == [(t, msgs.encode(m)) for t, m in sent]
    assert all(type(m) is msgs.TOPICS[t] for t, m in got)
    assert got[0][1].left.shape == (H, W, 3)


def test_lossless_channels_name_their_type_and_encoding(tmp_path):
    path = tmp_path / "run.mcap"
    _record(path, n=1)
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    lossless = {c.topic: c for c in summary.channels.values() if c.topic.startswith("/sarbot/")}
    assert set(lossless) == {f"/sarbot/{t}" for t in msgs.TOPICS}
    goal = lossless["/sarbot/navigation/goal"]
    schema = summary.schemas[goal.schema_id]
    assert (goal.message_encoding, schema.name, schema.encoding) == ("msgpack", "sarbot.Goal/1", "jsonschema")
    assert b'"target_x_m"' in schema.data
    assert summary.statistics.message_start_time == 0 and summary.statistics.message_end_time == 0


def _protobuf_class(schema):
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory  # protobuf comes with onnxruntime

    fds = descriptor_pb2.FileDescriptorSet.FromString(schema.data)
    pool = descriptor_pool.DescriptorPool()
    todo = list(fds.file)
    while todo:  # add each file after the files it imports
        f = todo.pop(0)
        try:
            pool.Add(f)
        except TypeError:
            todo.append(f)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(schema.name))


def test_viewer_channels_carry_foxglove_schemas_and_decode(tmp_path):
    path = tmp_path / "run.mcap"
    _record(path, n=2)
    seen, fixes = {}, []
    with open(path, "rb") as f:
        for schema, channel, m in make_reader(f).iter_messages():
            if channel.topic.startswith("/sarbot/"):
                continue
            if channel.topic == "/sensors/gnss":
                fixes.append(_protobuf_class(schema).FromString(m.data).latitude)
            assert channel.message_encoding == "protobuf" and schema.encoding == "protobuf"
            assert schema.name == VIEWER_CHANNELS[channel.topic].get_schema().name
            seen[channel.topic] = (m.log_time, _protobuf_class(schema).FromString(m.data))
    assert set(seen) == set(VIEWER_CHANNELS)  # every viewer channel written (waypoints, snapshot included)

    t, img = seen["/camera/left"]
    assert t == 100_000_000 and img.format == "jpeg" and img.timestamp.nanos == 100_000_000
    left = cv2.imdecode(np.frombuffer(img.data, np.uint8), cv2.IMREAD_COLOR)
    assert left.shape == (H, W, 3)
    grey = left.mean(axis=2)  # JPEG, not bit-exact: the bright square (the scripted victim) on dark noise
    assert grey[12:24, 19:27].mean() > 200 and grey[30:, :].mean() < 60
    overlay = cv2.imdecode(np.frombuffer(seen["/perception/obstacles"][1].data, np.uint8), cv2.IMREAD_COLOR)
    assert overlay.shape == (H, W, 3) and overlay[40, 35, 2] > overlay[40, 35, 1] + 60  # obstacles drawn red
    snap = cv2.imdecode(np.frombuffer(seen["/victims/snapshot"][1].data, np.uint8), cv2.IMREAD_COLOR)
    assert snap.shape == (16, 12, 3)

    pose = seen["/localization/pose"][1]
    assert (pose.frame_id, pose.pose.position.x, pose.pose.position.y) == ("map", 1.25, -0.75)
    assert pose.pose.orientation.z == pytest.approx(np.sin(0.25)) and pose.pose.orientation.w == pytest.approx(np.cos(0.25))
    tf = seen["/tf"][1]
    assert (tf.parent_frame_id, tf.child_frame_id, tf.translation.x) == ("map", "base_link", 1.25)
    assert fixes == [50.80001, 50.8] * 2  # per stamp: the GnssFix, then the NMEA GGA sentence (5048.0000 N)
    grid = seen["/navigation/grid"][1]
    assert (grid.column_count, grid.row_stride, grid.cell_stride, grid.cell_size.x) == (8, 8, 1, 0.5)
    assert len(grid.data) == 48 and grid.data[0] == 255 and grid.data[9] == 255 and grid.pose.position.y == -2.0
    path_msg = seen["/navigation/path"][1]
    assert [(p.position.x, p.position.y) for p in path_msg.poses] == [(0.0, 0.0), (1.0, 1.0), (2.0, 1.5)]
    fix = seen["/victims/fix"][1]
    assert (fix.latitude, fix.longitude, fix.frame_id) == (50.8, 4.4, "victim-3")
    marker = seen["/victims/markers"][1].entities[0]
    assert marker.id == "victim-3" and marker.frame_id == "map" and marker.spheres[0].pose.position.x == 4.0
    assert len(seen["/operator/waypoints"][1].fixes) == 1


def test_without_viewer_only_the_lossless_channels(tmp_path):
    path = tmp_path / "run.mcap"
    _record(path, n=1, viewer=False)
    assert {c["channel"] for c in LogReader(path).info()["channels"]} == {f"/sarbot/{t}" for t in msgs.TOPICS}


def test_a_cut_part_file_reads_up_to_the_cut(tmp_path):
    path = tmp_path / "run.mcap"
    rec = Recorder(path, flush_every_s=1e-9)  # a chunk per message: as many cut points as messages
    sent = []
    for k in range(4):
        for topic, m in sample_messages(k * 100_000_000)[:5]:
            rec(topic, m)
            sent.append((topic, m))
    assert rec.part_path.exists() and not path.exists()
    rec.abandon()  # what a killed run leaves: chunks flushed, no summary, no footer
    part = rec.part_path
    with pytest.raises(LogError, match="truncated"):
        LogReader(part)
    whole = list(LogReader(part, partial=True).messages())
    assert [_key(x) for x in whole] == [_key(x) for x in sent]
    data = part.read_bytes()
    part.write_bytes(data[: int(len(data) * 0.6)])  # cut inside a chunk
    log = LogReader(part, partial=True)
    got = list(log.messages())
    assert 0 < len(got) < len(sent) and not log.complete
    assert [_key(x) for x in got] == [_key(x) for x in sent[: len(got)]]  # every chunk before the cut
    assert "EndOfFile" in log.info()["cut"] or log.info()["cut"]


def test_a_killed_process_leaves_a_readable_part_file(tmp_path):
    path = tmp_path / "killed.mcap"
    script = textwrap.dedent(f"""
        import sys, time
        from sarbot import msgs
        from sarbot.log import Recorder
        rec = Recorder({str(path)!r}, flush_every_s=0.01)
        for k in range(50):
            rec("sensors/compass", msgs.Heading(stamp_ns=k * 1000, yaw_rad=k / 100))
            time.sleep(0.002)
        rec.flush()
        print("recorded", flush=True)
        time.sleep(60)
    """)
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, cwd=REPO)
    try:
        assert proc.stdout.readline().strip() == "recorded"
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(10)
        proc.stdout.close()
    assert not path.exists()
    got = list(LogReader(tmp_path / "killed.mcap.part", partial=True).messages())
    assert [m.yaw_rad for _, m in got] == [k / 100 for k in range(50)]


def test_the_run_description_comes_back(tmp_path):
    from sarbot.config import Config, dump_config

    cfg = Config()
    path = tmp_path / "run.mcap"
    with Recorder(path) as rec:
        rec.describe_run(cfg, tick_ns=20_000_000, scenario="rubble", seed=4)
        rec("sensors/compass", msgs.Heading(stamp_ns=0, yaw_rad=0.0))
    log = LogReader(path)
    assert log.run_info() == {"tick_ns": "20000000", "scenario": "rubble", "seed": "4"}
    assert dump_config(log.config()) == dump_config(cfg)
    info = log.info()
    assert info["config"] and info["run"]["scenario"] == "rubble"
