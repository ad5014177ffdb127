"""The traversability node on synthetic stereo pairs with a known scene (320 x 240): a level ground
plane seen from the default mounting (1 m up, pitched 0.26 rad down) and an upright wall ahead."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from sarbot import msgs
from sarbot.config import Config
from sarbot.nodes.base import Inbox
from sarbot.nodes.traversability import TraversabilityNode, obstacle_ground_points
from sarbot.perception.camera import StereoCamera
from sarbot.perception.traversability import OBSTACLE, TRAVERSABLE

CFG = Config()
CAM = StereoCamera.from_config(CFG.camera).scaled(320, 240)
INFO = CAM.to_info()
CAMERA_X_M = 0.48
WALL_X_M, WALL_LEFT_M, WALL_RIGHT_M, WALL_TOP_M = 3.0, 0.6, -0.4, 0.8  # ahead of the camera; sides (left +); height


def scene_disparity(cam: StereoCamera = CAM, wall: bool = True) -> np.ndarray:
    """Disparity (px) of the ground plane and, with ``wall``, of an upright wall ``WALL_X_M`` ahead of the
    camera from ``WALL_RIGHT_M`` to ``WALL_LEFT_M`` (left +), ``WALL_TOP_M`` high; NaN above the horizon."""
    th, h = cam.pitch_rad, cam.height_m
    yn = (np.arange(cam.height)[:, None] - cam.cy) / cam.fy
    xn = (np.arange(cam.width)[None, :] - cam.cx) / cam.fx
    # a ray (xn, yn, 1)·z reaches forward X = z (cos θ − yn sin θ) and height Z = −z (sin θ + yn cos θ)
    ground_z = h / (np.sin(th) + yn * np.cos(th))
    disp = np.where(ground_z > 0, cam.fx * cam.baseline_m / np.where(ground_z > 0, ground_z, 1.0), np.nan) * np.ones_like(xn)
    if wall:
        z = WALL_X_M / (np.cos(th) - yn * np.sin(th))
        height = h - z * (np.sin(th) + yn * np.cos(th))  # above the ground
        left = -xn * z
        on = (height >= 0) & (height <= WALL_TOP_M) & (left >= WALL_RIGHT_M) & (left <= WALL_LEFT_M)
        disp = np.where(on, cam.fx * cam.baseline_m / z, disp)
    return disp.astype(np.float32)


def stereo_pair(disp: np.ndarray, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """A random-dot left image and the right image it implies: right(v, u) = left(v, u + d)."""
    rng = np.random.default_rng(seed)
    rows, cols = disp.shape
    left = cv2.GaussianBlur(rng.integers(0, 256, (rows, cols), dtype=np.uint8), (3, 3), 0.8)
    d = np.nan_to_num(disp, nan=0.0)
    map_x = (np.arange(cols, dtype=np.float32)[None, :] + d).astype(np.float32)
    map_y = np.repeat(np.arange(rows, dtype=np.float32)[:, None], cols, axis=1)
    right = cv2.remap(left, map_x, map_y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
    return cv2.cvtColor(left, cv2.COLOR_GRAY2BGR), cv2.cvtColor(right, cv2.COLOR_GRAY2BGR)


def frame(stamp_ns: int, left: np.ndarray, right: np.ndarray, info: msgs.CameraInfo = INFO) -> msgs.StereoFrame:
    return msgs.StereoFrame(stamp_ns=stamp_ns, left=left, right=right, camera=info)


def step(node: TraversabilityNode, *frames: msgs.StereoFrame) -> dict[str, msgs.Message]:
    inbox = Inbox(node.subscribes)
    for f in frames:
        inbox.put("camera/stereo", f)
    out = node.step(0, inbox)
    topics = [t for t, _ in out]
    assert len(set(topics)) == len(topics) and set(topics) <= set(node.publishes)
    return dict(out)


@pytest.fixture(scope="module")
def wall_pair():
    return stereo_pair(scene_disparity())


def test_a_wall_ahead_is_an_obstacle_at_its_distance_and_the_ground_beside_it_is_free(wall_pair):
    node = TraversabilityNode(CFG, CAMERA_X_M)
    out = step(node, frame(7, *wall_pair))
    trav, disp, obst = out["perception/traversability"], out["perception/disparity"], out["perception/obstacles"]
    assert trav.stamp_ns == disp.stamp_ns == obst.stamp_ns == 7  # the frame's stamp: the victims node pairs them
    assert trav.ground_line_found and trav.status == "ok"
    assert set(np.unique(trav.obstacle_image)) <= {0, 128, 255} and trav.obstacle_image.shape == (240, 320)
    assert disp.disparity.dtype == np.float32 and disp.camera == INFO
    # the wall's columns are blocked at its depth; far to the right (nothing there) it is free
    alpha = trav.alpha_rad
    at_wall = (alpha > math.atan2(WALL_RIGHT_M, WALL_X_M)) & (alpha < math.atan2(WALL_LEFT_M, WALL_X_M))
    inner = (alpha > math.atan2(WALL_RIGHT_M + 0.15, WALL_X_M)) & (alpha < math.atan2(WALL_LEFT_M - 0.15, WALL_X_M))
    assert trav.f[at_wall].max() < 0.6  # its edges too, by the robot's half-width
    assert np.all((trav.nearest_m[inner] > 2.8) & (trav.nearest_m[inner] < 3.6))  # depth: 2.96-3.29 m up the wall
    assert np.all(trav.f[alpha < math.atan2(WALL_RIGHT_M - 1.5, WALL_X_M)] == 1.0)
    # the obstacle points stand at the wall's foot (one per 0.25 m cell), but where the wall's left edge
    # hides the ground behind it from the right camera (the matcher smears there)
    pts = obst.points_m
    assert 8 <= len(pts) <= 300
    off = np.abs(pts[:, 0] - (CAMERA_X_M + WALL_X_M))
    assert np.mean(off < 0.1) >= 0.75 and off.max() < 0.6
    assert pts[:, 1].min() > WALL_RIGHT_M - 0.3 and pts[:, 1].max() < WALL_LEFT_M + 0.3
    assert pts[:, 1].max() - pts[:, 1].min() > 0.7  # the wall's whole width
    assert node.status()["frames"] == 1 and node.status()["blocked"] == 0


def test_obstacle_points_are_gathered_per_cell_nearest_first_and_capped():
    cam = StereoCamera(64, 48, 50.0, 50.0, 31.0, 23.5, 0.1, 1.0, 0.0)  # level camera: forward = z
    labels = np.full((48, 64), TRAVERSABLE, np.uint8)
    disp = np.full((48, 64), 2.0, np.float32)
    labels[20:30, 31] = OBSTACLE  # on the axis, z = fx·B/d
    disp[20:25, 31] = 1.0  # 5 m
    disp[25:30, 31] = 2.5  # 2 m
    pts = obstacle_ground_points(labels, disp, cam, 0.0, camera_x_m=0.5, cell_m=0.25, max_range_m=10.0, max_points=10)
    assert pts.shape == (2, 2)
    assert pts[0] == pytest.approx([2.5, 0.0], abs=0.02) and pts[1] == pytest.approx([5.5, 0.0], abs=0.06)
    near = obstacle_ground_points(labels, disp, cam, 0.0, 0.5, 0.25, 10.0, max_points=1)
    assert near == pytest.approx(pts[:1])
    assert obstacle_ground_points(labels, disp, cam, 0.0, 0.5, 0.25, max_range_m=3.0, max_points=10).shape == (1, 2)
    with pytest.raises(ValueError, match="one"):
        obstacle_ground_points(labels[:10], disp, cam, 0.0, 0.5, 0.25, 10.0, 10)


def test_a_blank_frame_is_blocked_with_its_reason_and_nothing_else_goes_out(wall_pair):
    node = TraversabilityNode(CFG, CAMERA_X_M)
    black = np.zeros_like(wall_pair[0])
    out = step(node, frame(1, black, black))
    assert list(out) == ["perception/traversability"]
    trav = out["perception/traversability"]
    assert "blank" in trav.status and not trav.ground_line_found
    assert trav.f.shape == (320,) and np.all(trav.f == 0.0)
    assert node.status()["blocked"] == 1


def test_a_frame_of_another_camera_is_blocked(wall_pair):
    node = TraversabilityNode(CFG, CAMERA_X_M)
    step(node, frame(1, *wall_pair))
    small = StereoCamera.from_config(CFG.camera).scaled(160, 120)
    out = step(node, frame(2, *(cv2.resize(im, (160, 120)) for im in wall_pair), small.to_info()))
    trav = out["perception/traversability"]
    assert list(out) == ["perception/traversability"] and np.all(trav.f == 0.0) and trav.f.shape == (160,)
    assert "160x120" in trav.status and "320x240" in trav.status


def test_no_ground_line_blocks_but_the_disparity_still_goes_out():
    node = TraversabilityNode(CFG, CAMERA_X_M)
    wall = np.full((240, 320), 10.0, np.float32)  # a wall filling the view, 3 m off
    out = step(node, frame(3, *stereo_pair(wall)))
    trav = out["perception/traversability"]
    assert not trav.ground_line_found and trav.status != "ok" and np.all(trav.f == 0.0)
    assert "perception/disparity" in out and "perception/obstacles" in out


def test_a_failing_pipeline_is_a_status_not_an_exception(wall_pair, monkeypatch):
    node = TraversabilityNode(CFG, CAMERA_X_M)
    step(node, frame(1, *wall_pair))

    def broken(left, right):
        raise RuntimeError("matcher gone")

    monkeypatch.setattr(node.estimator, "process", broken)
    trav = step(node, frame(2, *wall_pair))["perception/traversability"]
    assert "RuntimeError: matcher gone" in trav.status and np.all(trav.f == 0.0)


def test_of_several_waiting_frames_the_newest_is_processed(wall_pair):
    node = TraversabilityNode(CFG, CAMERA_X_M)
    out = step(node, frame(1, *wall_pair), frame(2, *wall_pair))
    assert out["perception/traversability"].stamp_ns == 2 and node.status()["skipped"] == 1
    assert step(node) == {}


def test_sky_in_the_lower_half_is_not_taken_for_a_dead_camera():
    # A robot pitched up on a bank (field seed 217) sees sky in much of the image's lower half: sky
    # matches in no stereo, so only the textured pixels count. Random bytes still fail, and so does a
    # frame that is nearly all sky.
    from sarbot.nodes.traversability import untrusted

    tcfg = CFG.traversability
    disp = scene_disparity(wall=False)
    left, right = stereo_pair(disp)
    h = CAM.height
    sky_rows = slice(h // 2, h // 2 + int(0.45 * (h - h // 2)))  # 45 % of the lower half
    for img in (left, right):
        img[sky_rows] = (200, 170, 120)
    node = TraversabilityNode(CFG, CAMERA_X_M)
    tr = step(node, frame(1, left, right))["perception/traversability"]
    assert tr.status == "ok" and not np.isnan(tr.nearest_m).any()
    # the same frame without the texture test is taken for a broken camera
    matched = node.estimator.process(left, right).disparity
    legacy = tcfg.model_copy(update={"trust_texture_std": 0.0})
    assert untrusted(left, matched, legacy).startswith("disparity in")
    rng = np.random.default_rng(3)
    noise = rng.integers(0, 256, left.shape, dtype=np.uint8)
    assert untrusted(noise, np.full(disp.shape, np.nan, np.float32), tcfg).startswith("disparity in 0%")
    sky = left.copy()
    sky[h // 2: h - 10] = (200, 170, 120)
    assert untrusted(sky, disp, tcfg).startswith("texture in")


def test_the_texture_window_of_the_trust_check_is_the_configured_one():
    # Uniform sky with a dark line every 12 rows: a 7-px window sees texture within 3 rows of a line (7 of
    # 12 rows, more than min_textured_fraction 0.3), a 3-px one within 1 row (3 of 12: less).
    from sarbot.config import TraversabilityConfig
    from sarbot.nodes.traversability import untrusted

    h, w = CAM.height, CAM.width
    img = np.full((h, w, 3), 200, np.uint8)
    img[::12] = 40
    none = np.full((h, w), np.nan, np.float32)
    tcfg = CFG.traversability
    assert tcfg.trust_texture_window_px == 7
    assert untrusted(img, none, tcfg).startswith("disparity in 0%")
    assert untrusted(img, none, tcfg.model_copy(update={"trust_texture_window_px": 3})).startswith("texture in")
    with pytest.raises(ValueError, match="trust_texture_window_px must be odd"):
        TraversabilityConfig(trust_texture_window_px=8)
