import math

import numpy as np
import pytest

from sarbot.config import CameraConfig, TraversabilityConfig
from sarbot.msgs import Traversability, decode, encode
from sarbot.perception.camera import StereoCamera
from sarbot.perception.synthetic import Box, render_pair
from sarbot.perception.traversability import (
    OBSTACLE,
    TRAVERSABLE,
    UNKNOWN,
    TraversabilityEstimator,
    classify,
    ground_band,
)
from sarbot.perception.vdisparity import GroundLine

# A smaller copy of the default rig keeps the tests quick.
CAM = StereoCamera.from_config(CameraConfig()).scaled(320, 240)
BOX = Box(x=0.0, s=3.0, width=0.8, depth=0.5, height=0.7)  # 3 m ahead, 0.7 m tall


@pytest.fixture(scope="module")
def scene():
    pair = render_pair(CAM, (BOX,), seed=3)
    result = TraversabilityEstimator(CAM).process(pair.left, pair.right)
    return pair, result


def height_above_ground(cam: StereoCamera, disparity: np.ndarray) -> np.ndarray:
    """True height (m) of each pixel's point above the plane, from exact disparity."""
    v = np.arange(cam.height, dtype=np.float64)[:, None]
    d_g = cam.baseline_m * cam.fx / cam.height_m * ((v - cam.cy) * math.cos(cam.pitch_rad) / cam.fy + math.sin(cam.pitch_rad))
    return cam.height_m * (1.0 - d_g / disparity)


def test_tilted_plane_gives_its_line(scene):
    _, result = scene
    assert result.ground_line_found and result.status == "ok"
    assert result.line.camera_height_m(CAM) == pytest.approx(1.0, rel=0.03)
    assert result.line.horizon_row == pytest.approx(CAM.cy - CAM.fy * math.tan(0.26), abs=1.5)


def test_box_on_the_plane_is_an_obstacle(scene):
    pair, result = scene
    h = height_above_ground(CAM, pair.disparity)
    matched = np.isfinite(result.disparity)
    tall = pair.obstacle & (h > 0.3) & matched  # well above the roughness band
    assert tall.sum() > 500
    assert (result.labels[tall] == OBSTACLE).mean() > 0.95


def test_open_ground_is_traversable(scene):
    pair, result = scene
    depth = CAM.fx * CAM.baseline_m / pair.disparity
    ground = ~pair.obstacle & np.isfinite(result.disparity) & (depth < 8.0)
    assert (result.labels[ground] == TRAVERSABLE).mean() > 0.97


def test_unmatched_pixels_are_unknown_not_free(scene):
    _, result = scene
    assert (result.labels[np.isnan(result.disparity)] == UNKNOWN).all()


def test_obstacle_function_blocks_the_box_direction(scene):
    pair, result = scene
    obs = result.obstacles
    box_cols = np.nonzero(pair.obstacle.any(axis=0))[0]
    centre = box_cols[len(box_cols) // 2]
    assert obs.f[centre] < 0.5
    assert obs.nearest_m[centre] == pytest.approx(3.0 - BOX.depth / 2, rel=0.15)
    # 0.5 rad to either side is open, matched ground: free.
    for side in (-0.5, 0.5):
        assert obs.f[int(np.argmin(np.abs(obs.alpha - side)))] == 1.0
    assert obs.alpha[centre] == pytest.approx(0.0, abs=0.05)
    assert np.all((obs.f >= 0) & (obs.f <= 1))


def test_columns_without_disparity_are_not_known_free(scene):
    _, result = scene
    disp = result.disparity.copy()
    disp[:, :40] = np.nan  # e.g. a blank wall the matcher cannot see
    obs = TraversabilityEstimator(CAM).process_disparity(disp).obstacles
    assert (obs.f[:40] == 0.5).all() and (obs.valid_fraction[:40] == 0).all()


def test_inflation_widens_the_blocked_directions(scene):
    pair, result = scene
    wide = TraversabilityEstimator(CAM, TraversabilityConfig(inflate_m=0.5)).process_disparity(result.disparity)
    narrow = TraversabilityEstimator(CAM, TraversabilityConfig(inflate_m=0.0)).process_disparity(result.disparity)
    assert (wide.obstacles.f < 1).sum() > (narrow.obstacles.f < 1).sum()
    assert np.all(wide.obstacles.f <= narrow.obstacles.f)


def test_black_frame_reports_no_ground_and_blocks():
    black = np.zeros(CAM.shape, np.uint8)
    result = TraversabilityEstimator(CAM).process(black, black)
    assert not result.ground_line_found
    assert result.status != "ok"
    assert (result.labels == UNKNOWN).all()
    assert (result.obstacles.f == 0).all()


def test_wall_filling_the_view_reports_no_ground():
    wall = np.full(CAM.shape, 15.0, np.float32)  # 2 m away
    result = TraversabilityEstimator(CAM).process_disparity(wall)
    assert not result.ground_line_found
    assert (result.obstacles.f == 0).all()
    # The rig's nominal mounting still says what the wall is: above the horizon and
    # well above the ground in front, it is an obstacle.
    assert "nominal mounting" in result.status
    assert (result.labels[:150] == OBSTACLE).all()
    off = TraversabilityEstimator(CAM, TraversabilityConfig(nominal_fallback=False)).process_disparity(wall)
    assert (off.labels == UNKNOWN).all() and "nominal" not in off.status


def test_metric_roughness_is_the_step_height():
    line = GroundLine(slope=0.0581, horizon_row=54.0, v_top=60, v_bottom=239, support=1)
    H = line.camera_height_m(CAM)
    d_g, below, above = ground_band(line, CAM, TraversabilityConfig(roughness_m=0.2, min_band_px=0.0))
    row = 200
    # A point 0.2 m above the ground on this row is exactly at the upper band edge.
    d_top = d_g[row] + above[row]
    assert H * (1 - d_g[row] / d_top) == pytest.approx(0.2)
    d_bottom = d_g[row] - below[row]
    assert H * (1 - d_g[row] / d_bottom) == pytest.approx(-0.2)
    fixed = ground_band(line, CAM, TraversabilityConfig(roughness_m=None, roughness_px=3.0))
    assert (fixed[1] == 3.0).all() and (fixed[2] == 3.0).all()


def test_classify_validates_band_shapes():
    with pytest.raises(ValueError, match=r"d_ground must be per row \(4,\) or per pixel \(4, 5\)"):
        classify(np.zeros((4, 5), np.float32), np.zeros(3), np.zeros(4), np.zeros(4))
    with pytest.raises(ValueError, match=r"below must have one value per image row \(4,\)"):
        classify(np.zeros((4, 5), np.float32), np.zeros(4), np.zeros(5), np.zeros(4))


def test_wrong_image_size_is_rejected():
    est = TraversabilityEstimator(CAM)
    img = np.zeros((100, 100), np.uint8)
    with pytest.raises(ValueError, match="the camera model expects 320x240"):
        est.process(img, img)


def test_rising_ground_is_released_but_an_upright_face_is_not():
    from sarbot.perception.traversability import release_slopes

    line = GroundLine(slope=0.1159, horizon_row=54.0, v_top=60, v_bottom=239, support=1)
    H = line.camera_height_m(CAM)
    assert H == pytest.approx(1.0, rel=0.01)
    rows = np.arange(CAM.height, dtype=np.float64)
    d_ground = line.disparity_at(rows)
    disp = np.repeat(d_ground[:, None], CAM.width, axis=1).astype(np.float32)
    # Columns 40-80: the ground rises 0.28 m above the plane but keeps growing
    # downwards like ground. Columns 200-240: an upright face (constant disparity).
    lifted = (d_ground * H / (H - 0.28)).astype(np.float32)
    disp[140:220, 40:80] = lifted[140:220, None]
    disp[140:220, 200:240] = lifted[160]
    params = TraversabilityConfig(roughness_m=0.2, slope_release_m=0.3, slope_release_max_rad=0.35)
    d_g, below, above = ground_band(line, CAM, params)
    labels = classify(disp, d_g, below, above)
    ramp = (slice(150, 200), slice(40, 80))
    face = labels[140:220, 200:240] == OBSTACLE
    assert (labels[ramp] == OBSTACLE).all() and face.sum() > 400
    release_slopes(labels, disp, d_g, line, CAM, params)
    assert (labels[ramp] == TRAVERSABLE).all()
    assert (labels[140:220, 200:240][face] == OBSTACLE).all()


def test_untilted_surface_keeps_the_plane(scene):
    from sarbot.perception.ground import fit_ground_surface
    from sarbot.config import GroundLineConfig

    pair, result = scene
    flat = fit_ground_surface(pair.disparity, result.line, CAM, GroundLineConfig(tilt=False, profile_max_offset_m=0.0))
    tilted = fit_ground_surface(pair.disparity, result.line, CAM, GroundLineConfig(profile_max_offset_m=0.0))
    assert flat.inliers > 0 and flat.tilt_px_per_col == 0.0
    assert abs(tilted.tilt_px_per_col) < 1e-3  # the synthetic camera does not roll
    rows = np.arange(150, 230)
    np.testing.assert_allclose(flat.row_disparity[rows], result.line.disparity_at(rows), atol=0.3)


def test_to_msg_carries_f_of_alpha_and_the_obstacle_image(scene):
    _, result = scene
    msg = result.to_msg(stamp_ns=123, obstacle_image=True)
    back = decode(encode(msg), Traversability)
    assert back.stamp_ns == 123 and back.frame_id == "base_link" and back.status == "ok" and back.ground_line_found
    np.testing.assert_array_equal(back.alpha_rad, CAM.column_angles())
    np.testing.assert_array_equal(back.f, result.obstacles.f)
    np.testing.assert_array_equal(back.nearest_m, result.obstacles.nearest_m)
    img = back.obstacle_image
    assert set(np.unique(img)) <= {0, 128, 255}
    np.testing.assert_array_equal(img == 255, result.labels == OBSTACLE)
    np.testing.assert_array_equal(img == 0, result.labels == TRAVERSABLE)
    np.testing.assert_array_equal(img == 128, result.labels == UNKNOWN)
    assert result.to_msg(0).obstacle_image is None


@pytest.mark.parametrize("rise_rad, foot_row, released", [(0.25, 200, True), (0.25, 130, True), (0.5, 200, False), (0.5, 130, False)])
def test_a_ramp_is_released_by_its_slope_whatever_its_distance(rise_rad, foot_row, released):
    """A plane rising ``rise_rad`` above the ground from its foot on ``foot_row`` (near: row 200,
    1.75 m ahead; far: row 130, 3.4 m): released below ``slope_release_max_rad`` (0.35), kept
    above it. The ratio of its disparity's growth to the ground's falls with distance (0.67 near
    and 0.51 far for 0.25 rad), so the old threshold on that ratio (0.7) kept both."""
    from sarbot.perception.traversability import release_slopes

    line = GroundLine(slope=0.1159, horizon_row=54.0, v_top=60, v_bottom=239, support=1)
    H, theta = line.camera_height_m(CAM), line.pitch_rad(CAM)
    rows = np.arange(CAM.height, dtype=np.float64)
    d_ground = line.disparity_at(rows)
    # a plane pitched phi below the optical axis: d = (B·fx/h')·(cos phi·(v − cy)/fy + sin phi),
    # with h' (its distance from the camera) so that it meets the ground on foot_row
    phi = theta + rise_rad
    shape = np.cos(phi) * (rows - CAM.cy) / CAM.fy + np.sin(phi)
    ramp = (d_ground[foot_row] / shape[foot_row] * shape).astype(np.float32)
    disp = np.repeat(d_ground[:, None], CAM.width, axis=1).astype(np.float32)
    disp[:foot_row, 100:200] = np.maximum(ramp[:foot_row], d_ground[:foot_row].astype(np.float32))[:, None]
    params = TraversabilityConfig(roughness_m=0.2, slope_release_m=0.3, slope_release_max_rad=0.35)
    d_g, below, above = ground_band(line, CAM, params)
    labels = classify(disp, d_g, below, above)
    # the rows of the ramp between 0.22 and 0.28 m above the ground plane: obstacles by the band
    h = H * (1.0 - d_ground / ramp)
    band = np.flatnonzero((h > 0.22) & (h < 0.28) & (rows < foot_row - 16))
    assert band.size >= 2
    assert (labels[band, 100:200] == OBSTACLE).all()
    release_slopes(labels, disp, d_g, line, CAM, params)
    assert (labels[band, 100:200] == TRAVERSABLE).all() == released
    assert (labels[band, 100:200] == OBSTACLE).all() == (not released)
