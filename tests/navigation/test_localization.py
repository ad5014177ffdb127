import math

import numpy as np
import pytest

from sarbot.config import LocalizationConfig
from sarbot.geometry import compose
from sarbot.navigation.localization import GpsOdometryCheck, PoseFilter
from sarbot.navigation.geodesy import LocalFrame
from sarbot.sim.gps import GpsReceiver
from sarbot.sim.odometry import WheelOdometry

ANTENNA = (-0.3, 0.0)


def _antenna(pose):
    return compose(pose, (*ANTENNA, 0.0))[:2]


def _drive(n=300, step=1.0):
    """A lawn-mower drive at 1 m/s (poses in the map frame): legs of 40 m, turns of π."""
    poses, x, y, yaw = [], -20.0, -20.0, 0.0
    for i in range(n):
        poses.append((x, y, yaw))
        if i % 40 == 39:
            y += 4.0
            yaw = math.pi - yaw
        else:
            x += step * math.cos(yaw)
    return poses


def _run(seed, poses, cfg=LocalizationConfig()):
    rng = np.random.default_rng(seed)
    gps = GpsReceiver(LocalFrame(50.8, 4.4, 0.0), rng)  # 0.5 m white, 0.8 m bias: the simulator's
    odo = WheelOdometry(rng)
    filt = PoseFilter(cfg)
    fused, raw = [], []
    for i, p in enumerate(poses):
        ae, an = _antenna(p)
        fix = gps.fix(i * 1_000_000_000, ae, an, 0.0)
        heading = p[2] + rng.normal(0, 0.02)
        fused.append(filt.step(odo.update(*p), (fix.east_m, fix.north_m), heading))
        raw.append((fix.east_m, fix.north_m))
    return np.array(fused), np.array(raw), filt


def test_fused_pose_is_steadier_and_nearer_than_the_fixes():
    poses = _drive()
    truth = np.array(poses)
    jitter_f, jitter_g, err_f, err_g = [], [], [], []
    for seed in range(5):
        fused, raw, _ = _run(seed, poses)
        # frame-to-frame error change: what splits one victim's sightings into several tracks
        jitter_f.append(np.median(np.hypot(*np.diff(fused[:, :2] - truth[:, :2], axis=0).T)))
        jitter_g.append(np.median(np.hypot(*np.diff(raw - truth[:, :2], axis=0).T)))
        err_f.append(np.sqrt(np.mean(np.sum((fused[20:, :2] - truth[20:, :2]) ** 2, 1))))
        err_g.append(np.sqrt(np.mean(np.sum((raw[20:] - truth[20:, :2]) ** 2, 1))))
    assert np.mean(jitter_f) < 0.4 * np.mean(jitter_g)
    assert np.mean(err_f) < np.mean(err_g)


def test_exact_sensors_give_the_true_pose_with_the_antenna_offset_taken_off():
    filt = PoseFilter(LocalizationConfig())
    for p in _drive(60):
        out = filt.step(p, _antenna(p), p[2])  # odometry frame = map frame here
    assert out == pytest.approx(p, abs=1e-6)
    assert filt.map_to_odom == pytest.approx((0, 0, 0), abs=1e-6)


def test_map_to_odom_maps_the_odometry_pose_onto_the_filtered_pose():
    poses = _drive(80)
    _, _, filt = _run(3, poses)
    odom = filt._odom
    assert compose(filt.map_to_odom, odom) == pytest.approx(filt.pose, abs=1e-9)


def test_bad_fixes_are_rejected_and_counted_not_raised():
    filt = PoseFilter(LocalizationConfig())
    assert filt.step((0, 0, 0), (float("nan"), 0.0), 0.0) is None  # not placed by a NaN fix
    filt.step((0, 0, 0), _antenna((0, 0, 0)), 0.0)
    before = filt.pose
    assert not filt.update_gps(60.0, 40.0)  # a 70 m jump: beyond the gate
    assert not filt.update_heading(float("inf"))
    assert filt.pose == before
    assert filt.rejected["GPS fix beyond the gate"] == 1 and filt.rejected["heading not finite"] == 1
    assert filt.rejected["GPS fix not finite"] == 1


def test_a_carried_robot_is_found_again_after_repeated_rejections():
    cfg = LocalizationConfig()
    filt = PoseFilter(cfg)
    filt.step((0, 0, 0), _antenna((0, 0, 0)), 0.0)
    far = (100.0, 50.0, 0.0)
    for _ in range(cfg.max_rejections):
        filt.step((0, 0, 0), _antenna(far), 0.0)
    assert filt.pose == pytest.approx(far, abs=1e-6)
    assert filt.rejected["restarts"] == 1


def test_odometry_message_in_pose_message_out():
    from sarbot.msgs import Odometry, Pose

    cfg = LocalizationConfig()
    filt = PoseFilter(cfg)
    assert filt.to_msg(0) is None  # not placed yet
    filt.predict_odometry(Odometry(x_m=5.0, y_m=0.0, yaw_rad=0.0, stamp_ns=0))
    filt.update_gps(*_antenna((10.0, 20.0, 0.0)), heading=0.0)
    filt.predict_odometry(Odometry(x_m=7.0, y_m=0.0, yaw_rad=0.0, stamp_ns=10))  # 2 m forward
    msg = filt.to_msg(10)
    assert isinstance(msg, Pose) and msg.frame_id == "map" and msg.stamp_ns == 10
    assert (msg.x_m, msg.y_m, msg.yaw_rad) == pytest.approx((12.0, 20.0, 0.0))
    cov = np.array(msg.covariance).reshape(3, 3)
    assert cov[0, 0] > cfg.gps_sigma_m ** 2 and np.allclose(cov, cov.T)  # odometry added uncertainty


# ---------------------------------------------------------------- the GPS drift check


def _feed(check, seconds: float, drift_mps: float = 0.0, hz: float = 5.0):
    """Drive east at 1 m/s; fixes where the robot is, plus ``drift_mps`` × t north."""
    out = []
    for i in range(int(seconds * hz)):
        t = i / hz
        check.move(1.0 / hz, 0.0)
        out.append(check.fix(int(t * 1e9), (i + 1) / hz, drift_mps * t))
    return out


def test_the_drift_check_says_nothing_until_its_window_is_full_then_finds_agreeing_sensors_agree():
    verdicts = _feed(GpsOdometryCheck(window_s=10.0, threshold_m=3.0, per_m=0.05), 15.0)
    assert all(v is None for v in verdicts[:50])  # 10 s of fixes and the k before: not yet
    gaps = [v for v in verdicts if v is not None]
    assert gaps and all(g < 1e-9 for g, _ in gaps)
    assert all(abs(allowed - (3.0 + 0.05 * 10.0)) < 1e-6 for _, allowed in gaps)  # 10 m driven in the window


def test_the_drift_check_measures_the_gps_moving_away_from_odometry():
    verdicts = _feed(GpsOdometryCheck(window_s=10.0, threshold_m=3.0, per_m=0.05), 20.0, drift_mps=0.4)
    gap, allowed = verdicts[-1]
    assert gap == pytest.approx(0.4 * 10.0, abs=1e-6) and gap > allowed


def test_the_drift_check_refuses_bad_settings_and_skips_bad_fixes():
    with pytest.raises(ValueError, match="window_s > 0"):
        GpsOdometryCheck(window_s=0.0, threshold_m=3.0, per_m=0.05)
    check = GpsOdometryCheck(window_s=1.0, threshold_m=3.0, per_m=0.0)
    assert check.fix(0, math.nan, 0.0) is None
    check.fix(1_000_000_000, 0.0, 0.0)
    assert check.fix(1_000_000_000, 5.0, 0.0) is None  # not newer than the last: not taken
