"""The victims node: scripted detections on a known disparity (where a report lands, when it goes out,
what it carries), and the same reports as ``sarbot eval tracking`` on a simulated drive."""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np
import pytest

from sarbot import msgs
from sarbot.config import Config
from sarbot.navigation.geodesy import LocalFrame
from sarbot.nodes.base import Inbox
from sarbot.nodes.graph import Graph
from sarbot.nodes.traversability import TraversabilityNode
from sarbot.nodes.victims import VictimsNode, snapshot_jpeg
from sarbot.perception.camera import StereoCamera

CFG = Config()
CAM = StereoCamera.from_config(CFG.camera).scaled(320, 240)
INFO = CAM.to_info()
CAMERA_X_M = 0.48
NS = msgs.NS_PER_S


class Scripted:
    """Stands in for the detector: one head-left box near the image centre each frame."""

    def __init__(self):
        self.closed = False

    def priors(self, line, camera, disparity=None):
        return None

    def detect(self, image, priors=None):
        return [msgs.Detection("head-left", 140, 115, 40, 10, 1.0)]  # centre (160, 120)

    def close(self):
        self.closed = True


def feed(node: VictimsNode, k: int, pose: msgs.Pose | None = None, disparity_px: float = 10.0, with_image: bool = True):
    """One frame at k·0.1 s: its stereo frame (grey noise), a uniform disparity and optionally a pose."""
    stamp = k * NS // 10
    inbox = Inbox(node.subscribes)
    img = np.random.default_rng(k).integers(0, 256, (240, 320, 3), dtype=np.uint8)
    if with_image:
        inbox.put("camera/stereo", msgs.StereoFrame(stamp_ns=stamp, left=img, right=img, camera=INFO))
    if pose is not None:
        inbox.put("localization/pose", pose)
    inbox.put("perception/disparity", msgs.Disparity(stamp_ns=stamp, disparity=np.full((240, 320), disparity_px, np.float32),
                                                     camera=INFO))
    return node.step(stamp, inbox)


def pose_at(k: int, x: float = 10.0, y: float = 5.0, yaw: float = 0.0) -> msgs.Pose:
    return msgs.Pose(stamp_ns=k * NS // 10, x_m=x, y_m=y, yaw_rad=yaw)


def test_a_victim_is_reported_after_k_of_n_frames_where_stereo_and_the_pose_put_it():
    det = Scripted()
    node = VictimsNode(CFG, CAMERA_X_M, detector=det)
    reports = []
    for k in range(5):
        out = feed(node, k, pose_at(k))
        assert [t for t, _ in out][0] == "victims/detections" and len(out[0][1].detections) == 1
        reports.append([m for t, m in out if t == "victims/reports"])
    assert [len(r) for r in reports] == [0, 0, 1, 1, 1]  # confirmed at the third sighting (k = 3), then refined
    first, *later = [r[0] for r in reports[2:]]
    assert all(r.victim_id == first.victim_id for r in later)
    # a uniform disparity gives no ground line: the nominal pitch; the box centre (160, 120) is half a
    # pixel right of and below the optical centre; the robot faces east
    z, th = CAM.fx * CAM.baseline_m / 10.0, CFG.camera.pitch_rad
    xc, yc = (160 - CAM.cx) * z / CAM.fx, (120 - CAM.cy) * z / CAM.fy
    assert first.east_m == pytest.approx(10.0 + CAMERA_X_M + z * math.cos(th) - yc * math.sin(th), abs=1e-3)
    assert first.north_m == pytest.approx(5.0 - xc, abs=1e-3)
    lat, lon, _ = LocalFrame.from_config(CFG.navigation).to_geodetic(first.east_m, first.north_m)
    assert (first.lat_deg, first.lon_deg) == pytest.approx((lat, lon), abs=1e-7)
    last = later[-1]
    assert (first.first_seen_ns, first.last_seen_ns, last.last_seen_ns) == (0, 2 * NS // 10, 4 * NS // 10)
    assert last.sightings == 5 and last.confidence == 1.0 and last.kind == "head-left"
    assert last.position_sigma_m < first.position_sigma_m  # five fixes are surer than three
    snap = cv2.imdecode(np.frombuffer(last.snapshot, np.uint8), cv2.IMREAD_COLOR)
    assert snap is not None and snap.shape[1] <= 160 and snap.shape[1] == 60  # 40 px box and 25 % either side
    node.close()
    assert det.closed


def test_without_a_pose_the_frame_is_detected_but_not_placed():
    node = VictimsNode(CFG, CAMERA_X_M, detector=Scripted(), max_pose_age_s=0.5)
    for k in range(10, 13):
        out = feed(node, k)
        assert [t for t, _ in out] == ["victims/detections"]
    # a pose 1 s older than the frames is no pose for them either
    for k in range(13, 16):
        assert [t for t, _ in feed(node, k, pose_at(k - 10))] == ["victims/detections"]
    assert node.status()["unplaced"] == 6 and node.status()["victims"] == 0


def test_a_far_victim_is_not_placed_and_bad_frames_are_counted_not_raised():
    node = VictimsNode(CFG, CAMERA_X_M, detector=Scripted())
    for k in range(4):  # 1 px: 29.6 m away, beyond victims.track.max_depth_m
        assert [t for t, _ in feed(node, k, pose_at(k), disparity_px=1.0)] == ["victims/detections"]
    assert feed(node, 9, pose_at(9), with_image=False) == []  # a disparity without its frame
    assert node.status()["no_image"] == 1

    class Broken(Scripted):
        def detect(self, image, priors=None):
            raise RuntimeError("network gone")

    broken = VictimsNode(CFG, CAMERA_X_M, detector=Broken())
    assert feed(broken, 0, pose_at(0)) == []
    assert broken.status()["failed"] == 1 and "network gone" in broken.status()["last_error"]


def test_snapshot_is_clipped_to_the_image_and_shrunk_to_its_width():
    img = np.zeros((480, 640, 3), np.uint8)
    big = cv2.imdecode(np.frombuffer(snapshot_jpeg(img, (0, 0, 400, 100), 160), np.uint8), cv2.IMREAD_COLOR)
    assert big.shape[1] == 160 and big.shape[0] == round(125 * 160 / 500)  # 100 px right and 25 px below of margin
    assert snapshot_jpeg(img, (700, 10, 20, 10), 160) == b""


# --- the same reports as sarbot eval tracking ---------------------------------------------------

@pytest.fixture(scope="module")
def drive(sim_frames):
    """The short simulated drive past victims of the shared fixture (field, seed 3, 12 frames, 320 x 240)."""
    return sim_frames


def test_the_nodes_give_the_reports_of_the_offline_tracking_evaluation(drive):
    from sarbot.evaluation.tracking import observe_drive, robot_poses, score_drive
    from sarbot.victims.detect import build_detector

    with build_detector(CFG.victims, tracking=True) as det:
        obs = observe_drive(det, drive, CFG)
    offline = score_drive(obs, CFG, "fused")
    poses = robot_poses(obs.records, "fused", CFG.navigation.localization)

    info = StereoCamera.from_yaml(drive / "calib.yaml").to_info()
    published = []
    g = Graph([TraversabilityNode(CFG, CFG.sim.camera_x_m), VictimsNode(CFG, CFG.sim.camera_x_m)],
              taps=[lambda t, m: published.append((t, m))])
    try:
        for rec, pose in zip(obs.records, poses):
            left, right = (cv2.imread(str(drive / d / Path(rec["image"]).name), cv2.IMREAD_COLOR) for d in ("images", "right"))
            if pose is not None:
                g.publish("localization/pose", msgs.Pose(stamp_ns=rec["stamp_ns"], x_m=pose[0], y_m=pose[1], yaw_rad=pose[2]))
            g.publish("camera/stereo", msgs.StereoFrame(stamp_ns=rec["stamp_ns"], left=left, right=right, camera=info))
            g.tick(rec["stamp_ns"])
    finally:
        g.close()
    assert not g.errors
    latest = {}
    for t, m in published:
        if t == "victims/reports":
            latest[m.victim_id] = m
    assert offline["reports"] >= 1 and len(latest) == offline["reports"]
    live = sorted((r.east_m, r.north_m, r.kind, r.sightings) for r in latest.values())
    assert live == sorted((r["east_m"], r["north_m"], r["kind"], r["frames_seen"]) for r in offline["victim_reports"])
    assert g.published["victims/detections"] == len(obs.records)


# --- the state kept on disk (the live robot's) -------------------------------------------------

def _state(path, **kw):
    from sarbot.victims.state import VictimsState, mission_identity

    nav = CFG.navigation
    return VictimsState(path, mission_identity("robot", (nav.datum_lat_deg, nav.datum_lon_deg, nav.datum_alt_m), "field", 3), **kw)


def _reports(out):
    return [m for t, m in out if t == "victims/reports"]


def test_a_restarted_node_goes_on_with_the_same_victims_ids_and_a_later_clock(tmp_path):
    path = tmp_path / "victims.db"
    first = VictimsNode(CFG, CAMERA_X_M, detector=Scripted(), state=_state(path))
    before = []
    for k in range(8):  # victim 0 at (13.4, 5) from frame 0; at frame 5 the robot looks from 40 m east: a track never confirmed
        before += _reports(feed(first, k, pose_at(k, x=50.0 if k == 5 else 10.0)))
    first.close()
    assert {r.victim_id for r in before} == {0} and first.tracker.next_id == 2
    last = before[-1]

    again = VictimsNode(CFG, CAMERA_X_M, detector=Scripted(), state=_state(path))
    assert again.status()["state"] == "kept" and again.frame_no == 8
    out = _reports(feed(again, 0, pose_at(0)))  # its clock starts at 0 again, as the simulator's does
    assert out[0] == last  # what it holds goes out first, as it was (snapshot included)
    assert out[1].victim_id == 0 and out[1].sightings == 8 and out[1].first_seen_ns == 0  # a re-sighting refines it
    assert out[1].last_seen_ns == out[1].stamp_ns == last.last_seen_ns + 1  # newer than anything a station holds
    later = []
    for k in range(1, 5):  # someone else, 30 m east
        later += _reports(feed(again, k, pose_at(k, x=40.0)))
    assert [r.victim_id for r in later] == [2, 2]  # a new id above every one used before (1 went to the unconfirmed track)
    assert abs(later[0].east_m - last.east_m - 30.0) < 1e-6
    again.close()


def test_a_node_whose_state_cannot_be_written_says_so_and_goes_on(tmp_path, capsys):
    path = tmp_path / "victims.db"
    now = [0.0]  # the state's clock (s), for its backoff
    node = VictimsNode(CFG, CAMERA_X_M, detector=Scripted(), state=_state(path, clock=lambda: now[0]))
    for k in range(3):
        feed(node, k, pose_at(k))
    pages = node.state._db.execute("PRAGMA page_count").fetchone()[0]
    node.state._db.execute(f"PRAGMA max_page_count = {pages}")  # SQLite's own "disk full"
    got, k = [], 3
    while node.status()["state"] == "kept" and k < 200:  # until the file needs a page more
        got += _reports(feed(node, k, pose_at(k)))
        k += 1
    assert node.status()["state"].startswith("degraded: ") and "full" in node.status()["state"]
    for k in range(k, k + 3):
        got += _reports(feed(node, k, pose_at(k)))
    assert [r.sightings for r in got] == list(range(4, k + 2))  # the reports still go out, one a frame
    err = capsys.readouterr().err
    assert err.count("degraded") == 1 and str(path) in err
    assert node.state.failures == 1 and node.status()["unsaved"] == 1  # the next tries wait for the backoff
    node.state._db.execute("PRAGMA max_page_count = 1073741823")
    feed(node, k + 1, pose_at(k + 1))
    assert node.status()["state"].startswith("degraded: ")  # 0.5 s not gone by yet
    now[0] += node.state.RETRY_S
    feed(node, k + 2, pose_at(k + 2))
    assert node.status()["state"] == "kept" and "written again" in capsys.readouterr().err
    assert node.status()["unsaved"] == 0 and node.state.retried == 1
    node.close()
    from sarbot.victims.state import read_state

    assert read_state(path)[1].tracks[0].hits == list(range(k + 3))  # what failed went with the next write
