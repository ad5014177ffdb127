"""The pose filter's GPS gate under a jump: rejected fixes are ridden out on odometry until
``restart_after_s`` of them, then the filter starts again from the fixes."""

from __future__ import annotations

import math

from sarbot.config import LocalizationConfig
from sarbot.navigation.localization import PoseFilter

NS = 1_000_000_000


def _placed(cfg: LocalizationConfig) -> PoseFilter:
    filt = PoseFilter(cfg)
    filt.predict((0.0, 0.0, 0.0))
    ax, ay = cfg.gps_antenna_m
    assert filt.update_gps(10.0 + ax, 5.0 + ay, 0.0, 0)
    return filt


def _fixes(filt: PoseFilter, cfg: LocalizationConfig, t0: float, t1: float, east_offset_m: float) -> list[bool]:
    """The robot stands at (10, 5), heading 0; GPS fixes at 5 Hz with ``east_offset_m`` added."""
    ax, ay = cfg.gps_antenna_m
    taken = []
    for k in range(int(round((t1 - t0) * 5))):
        t = t0 + k * 0.2
        filt.predict((0.0, 0.0, 0.0))
        filt.update_heading(0.0)
        taken.append(filt.update_gps(10.0 + ax + east_offset_m, 5.0 + ay, 0.0, int(round(t * NS))))
    return taken


def test_a_jump_shorter_than_restart_after_s_is_rejected_throughout_and_the_pose_stays():
    cfg = LocalizationConfig()
    filt = _placed(cfg)
    assert all(_fixes(filt, cfg, 0.2, 5.0, 0.0))
    taken = _fixes(filt, cfg, 5.0, 5.0 + cfg.restart_after_s - 1.0, 50.0)
    assert not any(taken) and filt.misses == len(taken) > cfg.max_rejections
    assert filt.rejected["restarts"] == 0
    x, y, _ = filt.pose
    assert math.hypot(x - 10.0, y - 5.0) < 0.1
    assert all(_fixes(filt, cfg, 30.0, 32.0, 0.0))  # the fixes back: taken at once
    assert filt.misses == 0


def test_rejections_lasting_restart_after_s_restart_the_filter_on_the_new_fixes():
    cfg = LocalizationConfig()
    filt = _placed(cfg)
    _fixes(filt, cfg, 0.2, 2.0, 0.0)
    taken = _fixes(filt, cfg, 2.0, 2.0 + cfg.restart_after_s + 1.0, 50.0)
    first = taken.index(True)
    assert first * 0.2 >= cfg.restart_after_s - 1e-9 and filt.rejected["restarts"] == 1
    x, y, _ = filt.pose
    assert math.hypot(x - 60.0, y - 5.0) < 0.1  # the robot taken as carried: placed at the fixes


def test_without_stamps_the_count_alone_restarts_as_before():
    cfg = LocalizationConfig()
    filt = _placed(cfg)
    ax, ay = cfg.gps_antenna_m
    for _ in range(cfg.max_rejections):
        filt.update_gps(10.0 + ax + 50.0, 5.0 + ay, 0.0)
    assert filt.rejected["restarts"] == 1
