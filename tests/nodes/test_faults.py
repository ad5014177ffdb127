"""The fault injector and plan (sarbot.nodes.faults), and how the traversability and localization
nodes take late, future, out-of-order and missing sensor data."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sarbot import msgs
from sarbot.config import Config, NavigationConfig
from sarbot.navigation.geodesy import LocalFrame
from sarbot.navigation.nmea import parse_nmea
from sarbot.nodes.base import Inbox
from sarbot.nodes.faults import Fault, FaultInjector, FaultPlan, rewrite_nmea
from sarbot.nodes.localization import LocalizationNode
from sarbot.nodes.traversability import TraversabilityNode
from sarbot.perception.camera import StereoCamera
from sarbot.sim.gps import GpsFix, format_gga, format_rmc

NS = msgs.NS_PER_S
CFG = Config()
INFO = StereoCamera.from_config(CFG.camera).scaled(64, 48).to_info()


def _frame(t_s: float, value: int = 0) -> msgs.StereoFrame:
    img = np.full((48, 64, 3), value, np.uint8)
    return msgs.StereoFrame(left=img, right=img + 1, camera=INFO, stamp_ns=int(round(t_s * NS)))


def _sentences(t_s: float) -> list[msgs.NmeaSentence]:
    frame = LocalFrame.from_config(NavigationConfig())
    lat, lon, alt = frame.to_geodetic(10.0, 5.0)
    fix = GpsFix(int(t_s * NS), float(lat), float(lon), float(alt), 10.0, 5.0, 0.9, 0.0, 0.0)
    return [msgs.NmeaSentence(text=format_gga(fix), stamp_ns=int(t_s * NS)),
            msgs.NmeaSentence(text=format_rmc(fix), stamp_ns=int(t_s * NS))]


def _run(injector: FaultInjector, t0: float, t1: float, dt: float = 0.1):
    """Feed a frame, GGA + RMC each ``dt`` from t0 to t1 (s); what came out, with the time it came out."""
    got = []
    for k in range(int(round((t1 - t0) / dt))):
        t = t0 + k * dt
        out = [("camera/stereo", _frame(t, k % 200)), *(("sensors/nmea", s) for s in _sentences(t))]
        got += [(t, topic, m) for topic, m in injector(int(round(t * NS)), out)]
    return got


# ---------------------------------------------------------------- the plan
@pytest.mark.parametrize("kwargs, says", [
    (dict(kind="camera_explodes", start_s=1), "unknown fault kind"),
    (dict(kind="camera_stop", start_s=-1), "start_s"),
    (dict(kind="camera_stop", start_s=math.nan), "start_s"),
    (dict(kind="camera_stop", start_s=1, duration_s=0), "duration_s"),
    (dict(kind="camera_stop", start_s=1, duration_s=math.nan), "duration_s"),
    (dict(kind="camera_stop", start_s="1"), "must be a number"),
    (dict(kind="camera_stop", start_s=True), "must be a number"),
    (dict(kind="gps_jump", start_s=1, params={"offset": 5}), "unknown parameter 'offset'"),
    (dict(kind="gps_jump", start_s=1, params={"offset_m": math.inf}), "finite"),
    (dict(kind="gps_jump", start_s=1, params={"offset_m": -5}), "offset_m"),
    (dict(kind="gps_drift", start_s=1, params={"rate_mps": 0}), "rate_mps"),
    (dict(kind="camera_corrupt", start_s=1, params={"mode": "melted"}), "mode must be one of"),
    (dict(kind="camera_late", start_s=1, params={"delay_s": 0}), "delay_s"),
    (dict(kind="clock_step", start_s=1, params={"step_s": 0}), "step_s"),
])
def test_a_bad_fault_is_one_line_naming_what_is_wrong(kwargs, says):
    with pytest.raises(ValueError, match=says) as err:
        Fault(**kwargs)
    assert "\n" not in str(err.value)


def test_a_fault_takes_its_defaults_and_holds_from_start_to_end():
    f = Fault("gps_jump", 20, 10, {"bearing_deg": 0.0})
    assert f.params == {"offset_m": 50.0, "bearing_deg": 0.0}
    assert not f.active(19.99) and f.active(20.0) and f.active(29.99) and not f.active(30.0)
    assert Fault("camera_stop", 5).active(1e9)  # for good
    with pytest.raises(ValueError, match="Fault items"):
        FaultPlan(("camera_stop",))


# ---------------------------------------------------------------- the injector, kind by kind
def test_camera_stop_drops_frames_only_while_it_lasts_and_counts_them():
    inj = FaultInjector(FaultPlan((Fault("camera_stop", 1.0, 0.5),)))
    got = _run(inj, 0.0, 2.0)
    frames = [t for t, topic, _ in got if topic == "camera/stereo"]
    assert len(frames) == 15 and not any(1.0 <= t < 1.5 for t in frames)
    assert sum(topic == "sensors/nmea" for _, topic, _ in got) == 40  # the GPS untouched
    assert sum(inj.counts.values()) == 5 and inj.first_s[next(iter(inj.counts))] == pytest.approx(1.0)


def test_late_frames_come_delay_s_after_their_stamp_in_order():
    inj = FaultInjector(FaultPlan((Fault("camera_late", 1.0, 1.0, {"delay_s": 1.0}),)))
    got = [(t, m.stamp_ns / NS) for t, topic, m in _run(inj, 0.0, 4.0) if topic == "camera/stereo"]
    late = [(t, s) for t, s in got if 1.0 <= s < 2.0]
    assert len(late) == 10 and all(t - s == pytest.approx(1.0) for t, s in late)
    assert all(t == pytest.approx(s) for t, s in got if not 1.0 <= s < 2.0)  # the others on time
    assert len(got) == 40  # none lost


def test_reordered_frames_come_newer_first_none_lost():
    inj = FaultInjector(FaultPlan((Fault("camera_reorder", 1.0, 1.0),)))
    stamps = [m.stamp_ns for _, topic, m in _run(inj, 0.0, 3.0) if topic == "camera/stereo"]
    backwards = sum(b < a for a, b in zip(stamps, stamps[1:]))
    assert backwards == 5 and sorted(stamps) == sorted(set(stamps)) and len(stamps) == 30


def test_corrupt_frames_are_random_bytes_or_another_size():
    noise = FaultInjector(FaultPlan((Fault("camera_corrupt", 0.0, 1.0, {"mode": "noise"}),)), seed=1)
    f = [m for _, topic, m in _run(noise, 0.0, 0.2) if topic == "camera/stereo"][0]
    assert f.left.shape == (48, 64, 3) and f.left.std() > 60 and not np.array_equal(f.left, f.right)
    size = FaultInjector(FaultPlan((Fault("camera_corrupt", 0.0, 1.0, {"mode": "size"}),)))
    f = [m for _, topic, m in _run(size, 0.0, 0.2) if topic == "camera/stereo"][0]
    assert f.left.shape == (24, 32, 3) and (f.camera.width, f.camera.height) == (32, 24)


@pytest.mark.parametrize("mode", ["black", "constant", "frozen"])
def test_a_dead_right_camera_leaves_the_left_image_alone(mode):
    inj = FaultInjector(FaultPlan((Fault("camera_right_dead", 1.0, 1.0, {"mode": mode}),)))
    frames = [m for _, topic, m in _run(inj, 0.0, 2.0) if topic == "camera/stereo"]
    before, during = frames[9], frames[10:20]
    for k, f in enumerate(during):
        assert f.left[0, 0, 0] == (10 + k) % 200  # the left image goes on
        want = {"black": 0, "constant": 128, "frozen": before.right[0, 0, 0]}[mode]
        assert np.all(f.right == want)


def test_gps_jump_moves_the_fix_by_its_offset_and_no_fix_marks_both_sentences():
    frame = LocalFrame.from_config(NavigationConfig())
    inj = FaultInjector(FaultPlan((Fault("gps_jump", 0.0, 1.0, {"offset_m": 50.0, "bearing_deg": 90.0}),)))
    for _, topic, m in _run(inj, 0.0, 0.3):
        if topic == "sensors/nmea":
            fix = parse_nmea(m.text)
            e, n, _ = frame.to_enu(fix.lat_deg, fix.lon_deg)
            assert (e, n) == (pytest.approx(60.0, abs=0.05), pytest.approx(5.0, abs=0.05))
    q0 = FaultInjector(FaultPlan((Fault("gps_no_fix", 0.0, 1.0, {"mode": "quality0"}),)))
    fixes = [parse_nmea(m.text) for _, topic, m in _run(q0, 0.0, 0.3) if topic == "sensors/nmea"]
    assert len(fixes) == 6 and not any(f.valid for f in fixes)
    silent = FaultInjector(FaultPlan((Fault("gps_no_fix", 0.0, 1.0, {"mode": "silent"}),)))
    assert not [m for _, topic, m in _run(silent, 0.0, 0.3) if topic == "sensors/nmea"]


def test_gps_drift_grows_at_its_rate():
    frame = LocalFrame.from_config(NavigationConfig())
    inj = FaultInjector(FaultPlan((Fault("gps_drift", 1.0, 10.0, {"rate_mps": 0.2, "bearing_deg": 0.0}),)))
    for t, topic, m in _run(inj, 0.0, 6.0, dt=1.0):
        if topic == "sensors/nmea":
            e, n, _ = frame.to_enu(*(lambda f: (f.lat_deg, f.lon_deg))(parse_nmea(m.text)))
            assert n - 5.0 == pytest.approx(max(0.0, 0.2 * (t - 1.0)), abs=0.02) and e == pytest.approx(10.0, abs=0.02)


def test_rewrite_nmea_keeps_a_valid_checksum_and_leaves_other_text_alone():
    gga, rmc = (s.text for s in _sentences(1.0))
    for text in (gga, rmc):
        moved = rewrite_nmea(text, east_m=-3.0, north_m=1234.0)
        assert parse_nmea(moved).valid and moved != text
    assert rewrite_nmea("$GPGSV,1,1,00*79") == "$GPGSV,1,1,00*79" and rewrite_nmea("garbage") == "garbage"


def test_a_clock_step_moves_every_sensor_stamp_while_it_lasts():
    inj = FaultInjector(FaultPlan((Fault("clock_step", 1.0, 1.0, {"step_s": -5.0}),)))
    for t, _, m in _run(inj, 0.0, 3.0):
        shift = -5.0 if 1.0 <= t < 2.0 else 0.0
        assert m.stamp_ns == max(0, int(round(t * NS)) + int(shift * NS))


def test_the_same_seed_gives_the_same_corruption():
    a, b = (FaultInjector(FaultPlan((Fault("camera_corrupt", 0.0),)), seed=7) for _ in range(2))
    fa, fb = ([m for _, topic, m in _run(i, 0.0, 0.3) if topic == "camera/stereo"] for i in (a, b))
    assert all(np.array_equal(x.left, y.left) for x, y in zip(fa, fb))


# ---------------------------------------------------------------- the traversability node
def _trav_step(node: TraversabilityNode, now_s: float, *frames: msgs.StereoFrame) -> dict:
    box = Inbox(node.subscribes)
    for f in frames:
        box.put("camera/stereo", f)
    now = int(round(now_s * NS))
    if not node.due(now, None, box):
        return {}
    return dict(node.step(now, box))


def test_traversability_drops_late_future_and_out_of_order_frames_and_says_so():
    node = TraversabilityNode(CFG, 0.48)
    assert "perception/traversability" in _trav_step(node, 1.0, _frame(1.0, 50))
    assert _trav_step(node, 1.6, _frame(1.05)) == {}  # 0.55 s old
    assert node.status()["late"] == 1 and "late" in node.status()["degraded"]
    assert _trav_step(node, 1.7, _frame(8.0)) == {}  # from the future
    assert node.status()["from_the_future"] == 1 and "ahead of the clock" in node.status()["degraded"]
    assert "perception/traversability" in _trav_step(node, 1.8, _frame(1.8))
    assert _trav_step(node, 1.9, _frame(1.75)) == {}  # older than the last one taken
    assert node.status()["out_of_order"] == 1 and "out of order" in node.status()["degraded"]
    _trav_step(node, 2.5, _frame(2.5, 50))
    _trav_step(node, 3.0, _frame(3.0, 50))  # (blank images: blocked, so "blank" is what it says now)
    assert "blank" in node.status()["degraded"] and node.status()["blind"] == 0


def test_without_frames_traversability_says_blind_each_camera_period_with_unknown_obstacles():
    node = TraversabilityNode(CFG, 0.48)
    _trav_step(node, 1.0, _frame(1.0, 50))
    assert not node.due(int(1.9 * NS), None, Inbox(node.subscribes))  # not yet: sensor_timeout_s is 1 s
    blind = [(t, _trav_step(node, t)) for t in np.arange(2.0, 3.01, 0.02)]
    sent = [(t, out["perception/traversability"]) for t, out in blind if out]
    assert len(sent) == 11  # 10 Hz
    for t, tr in sent:
        assert tr.stamp_ns == int(round(t * NS)) and np.all(np.isnan(tr.nearest_m)) and np.all(tr.f == 0)
        assert tr.status.startswith("blind") and not tr.ground_line_found
    assert node.status()["degraded"].startswith("blind") and node.status()["blind"] == 11


def test_a_frame_with_little_disparity_is_not_trusted():
    node = TraversabilityNode(CFG, 0.48)
    rng = np.random.default_rng(0)
    noise = msgs.StereoFrame(left=rng.integers(0, 256, (48, 64, 3), dtype=np.uint8),
                             right=rng.integers(0, 256, (48, 64, 3), dtype=np.uint8), camera=INFO, stamp_ns=NS)
    out = _trav_step(node, 1.0, noise)
    assert list(out) == ["perception/traversability"]  # no disparity, no obstacles
    tr = out["perception/traversability"]
    assert "not trusted" in tr.status and np.all(np.isnan(tr.nearest_m))
    assert "not trusted" in node.status()["degraded"]


# ---------------------------------------------------------------- the localization node
def _loc_feed(node: LocalizationNode, t0: float, t1: float, stamp_shift_s: float = 0.0, gps: bool = True,
              east_offset_m: float = 0.0) -> list[msgs.Pose]:
    """A robot standing at (10, 5), heading 0, for t0..t1 (s): odometry and compass at 25 Hz, GGA at 5 Hz."""
    frame = LocalFrame.from_config(NavigationConfig())
    ax, _ = NavigationConfig().localization.gps_antenna_m
    out = []
    for k in range(int(round((t1 - t0) * 25))):
        t = t0 + k * 0.04
        st = int(round((t + stamp_shift_s) * NS))
        box = Inbox(node.subscribes)
        box.put("sensors/odometry", msgs.Odometry(x_m=0.0, y_m=0.0, yaw_rad=0.0, stamp_ns=max(0, st)))
        box.put("sensors/compass", msgs.Heading(yaw_rad=0.0, stamp_ns=max(0, st)))
        if gps and k % 5 == 0:
            lat, lon, alt = frame.to_geodetic(10.0 + ax + east_offset_m, 5.0)
            fix = GpsFix(st, float(lat), float(lon), float(alt), 0.0, 0.0, 0.9, 0.0, 0.0)
            box.put("sensors/nmea", msgs.NmeaSentence(text=format_gga(fix), stamp_ns=max(0, st)))
        out += [m for _, m in node.step(int(round(t * NS)), box)]
    return out


def test_localization_drops_stamps_off_its_clock_and_says_so():
    node = LocalizationNode(NavigationConfig())
    _loc_feed(node, 0.0, 2.0)
    assert node.status()["degraded"] == ""
    _loc_feed(node, 2.0, 4.0, stamp_shift_s=5.0)
    st = node.status()
    assert st["sentences"]["stamps from the future"] == 50 * 2 + 10
    assert "+5.0 s off the clock" in st["degraded"] and "GPS" in st["degraded"]  # no fix taken either
    _loc_feed(node, 4.0, 6.0, stamp_shift_s=-5.0)
    assert node.status()["sentences"]["stamps too old"] == 110
    _loc_feed(node, 6.0, 8.0)
    assert node.status()["degraded"] == ""


def test_localization_says_it_dead_reckons_without_gps_and_rides_out_a_jump():
    node = LocalizationNode(NavigationConfig())
    _loc_feed(node, 0.0, 2.0)
    poses = _loc_feed(node, 2.0, 4.0, gps=False)
    assert node.status()["degraded"].startswith("GPS silent") and "dead reckoning" in node.status()["degraded"]
    assert math.hypot(poses[-1].x_m - 10.0, poses[-1].y_m - 5.0) < 0.1
    _loc_feed(node, 4.0, 5.0)
    assert node.status()["degraded"] == ""
    poses = _loc_feed(node, 5.0, 15.0, east_offset_m=50.0)  # 10 s of a 50 m jump
    assert "GPS fixes rejected" in node.status()["degraded"]
    assert max(math.hypot(p.x_m - 10.0, p.y_m - 5.0) for p in poses) < 0.5
    assert node.filter.rejected["restarts"] == 0
