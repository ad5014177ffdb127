"""Short headless missions with one sensor fault each (sarbot.mission.faults): no node fails, the
fault is reported as a degraded state, the robot behaves safely while it lasts and comes back after.

Camera faults run the robot with its traversability node at 160x120 (field seed 3: the robot drives
at about 1 m/s from 3 s on); GPS faults run it without camera (control's stale-traversability speed,
0.3 m/s), which is quick. ``sarbot bench faults`` runs the full missions."""

from __future__ import annotations

import math

import pytest

from sarbot.config import Config
from sarbot.mission import MissionSpec, robot_nodes
from sarbot.mission.faults import blind_nodes, run_fault_mission, summarize_fault_run
from sarbot.nodes.build import build_node
from sarbot.nodes.faults import Fault, FaultPlan

pytestmark = pytest.mark.faults

AT, FOR = 4.0, 4.0  # the fault: from 4 s for 4 s
CAMERA_SPEC = MissionSpec("field", 3, resolution=(160, 120), time_limit_s=AT + FOR + 3.0)


def traversability_only(world, cfg: Config, spec: MissionSpec):
    """The robot with traversability as its only perception (no victims detector: quicker)."""
    return robot_nodes(world, cfg, spec, [build_node("traversability", cfg)])


def _check_common(run, node: str, says: str):
    res = run.result
    assert res.node_errors == {}, res.node_errors
    assert sum(run.injected.values()) > 0
    during = run.window(AT, AT + FOR)
    texts = [s.degraded.get(node, "") for s in during]
    assert any(says in t for t in texts), sorted(set(texts))
    before = run.window(0.0, AT)
    assert all(not any(s.degraded.values()) for s in before if s.t_s >= 2.0)  # all well before the fault
    return during


def _recovered(run, within_s: float = 3.0) -> bool:
    return any(not any(s.degraded.values()) and s.speed_mps > 0.2 for s in run.window(AT + FOR, AT + FOR + within_s))


@pytest.mark.parametrize("kind, params, says", [
    ("camera_stop", {}, "blind"),
    ("camera_corrupt", {"mode": "noise"}, "not trusted"),
    ("camera_late", {"delay_s": 1.0}, "late"),
    ("camera_right_dead", {"mode": "black"}, "blank"),
    ("camera_right_dead", {"mode": "frozen"}, "not trusted"),
    ("clock_step", {"step_s": 5.0}, "ahead of the clock"),
], ids=["stop", "noise", "late", "right-black", "right-frozen", "clock-step"])
def test_a_camera_that_cannot_be_trusted_stops_the_robot_until_it_can(kind, params, says):
    run = run_fault_mission(CAMERA_SPEC, FaultPlan((Fault(kind, AT, FOR, params),)), base=traversability_only)
    during = _check_common(run, "traversability", says)
    assert max(s.speed_mps for s in run.window(AT - 2.0, AT)) > 0.5  # it was driving
    still = [s for s in during if s.t_s >= AT + 2.0]
    assert still and max(s.speed_mps for s in still) < 0.05 and max(s.yaw_rate_radps for s in still) < 0.05
    assert max(s.command_mps for s in still) <= 0.0  # nor turning nor creeping: held still
    row = summarize_fault_run(run)
    assert row["stop_s"] is not None and row["stop_s"] <= 2.0
    assert _recovered(run), [(s.t_s, s.speed_mps, s.degraded) for s in run.window(AT + FOR, AT + FOR + 3.0)]


def test_out_of_order_frames_are_dropped_and_the_robot_goes_on_with_the_rest():
    run = run_fault_mission(CAMERA_SPEC, FaultPlan((Fault("camera_reorder", AT, FOR),)), base=traversability_only)
    during = _check_common(run, "traversability", "out of order")
    assert max(s.speed_mps for s in during) > 0.5  # went on
    assert run.statuses["traversability"]["out_of_order"] >= 15  # about every second frame of 40
    assert run.statuses["traversability"]["blind"] == 0
    assert _recovered(run)


GPS_SPEC = MissionSpec("field", 3, time_limit_s=25.0)
GPS_AT, GPS_FOR = 5.0, 10.0


def _gps_run(kind: str, params: dict, duration_s: float = GPS_FOR):
    run = run_fault_mission(GPS_SPEC, FaultPlan((Fault(kind, GPS_AT, duration_s, params),)), base=blind_nodes)
    assert run.result.node_errors == {}
    return run


@pytest.mark.parametrize("mode, says", [("silent", "GPS silent"), ("quality0", "GPS without fix")])
def test_without_gps_fixes_the_robot_dead_reckons_and_says_so(mode, says):
    run = _gps_run("gps_no_fix", {"mode": mode})
    during = run.window(GPS_AT + 1.5, GPS_AT + GPS_FOR)
    assert all(says in s.degraded["localization"] and "dead reckoning" in s.degraded["localization"] for s in during)
    assert max(s.speed_mps for s in during) > 0.2  # went on, on odometry and the compass
    assert max(s.pose_error_m for s in during) < 3.0
    after = run.window(GPS_AT + GPS_FOR + 1.0, math.inf)
    assert after and all(s.degraded["localization"] == "" for s in after)


def test_a_50_m_gps_jump_is_rejected_and_ridden_out_on_odometry():
    run = _gps_run("gps_jump", {"offset_m": 50.0})
    during = run.window(GPS_AT + 1.5, GPS_AT + GPS_FOR)
    assert all("GPS fixes rejected" in s.degraded["localization"] for s in during)
    assert max(s.pose_error_m for s in run.samples if s.pose_error_m is not None) < 3.0  # not 50 m
    assert run.statuses["localization"]["rejected"].get("restarts", 0) == 0
    after = run.window(GPS_AT + GPS_FOR + 1.0, math.inf)
    assert after and all(s.degraded["localization"] == "" for s in after)


def _drift_run(check: bool):
    """0.3 m/s of drift from 25 s for 25 s (the check's 20-s window is full by then), robot without camera."""
    cfg = Config()
    if not check:
        loc = cfg.navigation.localization.model_copy(update={"drift_window_s": 0.0})
        cfg = cfg.model_copy(update={"navigation": cfg.navigation.model_copy(update={"localization": loc})})
    plan = FaultPlan((Fault("gps_drift", 25.0, 25.0, {"rate_mps": 0.3}),))
    run = run_fault_mission(MissionSpec("field", 3, time_limit_s=60.0), plan, cfg, base=blind_nodes)
    assert run.result.node_errors == {}
    return run


def test_a_slow_gps_drift_is_told_from_odometry_and_the_robot_dead_reckons_through_it():
    """Inside the gate fix by fix, the drift pulls a pose that trusts every fix (7.5 m at the end);
    against odometry it shows: the fixes are left out (dead reckoning, said) and the pose stays near."""
    with_check, without = _drift_run(True), _drift_run(False)
    err = lambda run: max(s.pose_error_m for s in run.window(25.0, 50.0) if s.pose_error_m is not None)
    assert err(without) > 5.0
    assert err(with_check) < 0.6 * err(without)
    said = [s.t_s for s in with_check.window(25.0, 52.0) if "GPS drifting from odometry" in s.degraded["localization"]]
    assert said and said[0] < 45.0
    assert all("drifting" not in s.degraded["localization"] for s in with_check.samples if s.t_s < 25.0)
    assert not any("drifting" in s.degraded["localization"] for s in without.samples)
    assert max(s.speed_mps for s in with_check.window(said[0], said[0] + 5.0)) > 0.2  # went on


@pytest.mark.parametrize("argv, says", [
    (["--at", "100"], "--at must lie in [0, --time-limit)"),
    (["--at", "nan"], "--at must lie"),
    (["--time-limit", "-1"], "--time-limit must be > 0"),
    (["--resolution", "big"], "--resolution must be WxH"),
    (["--scenario", "moon"], "unknown scenario"),
    (["--seed", "-2"], "--seed must be >= 0"),
])
def test_bench_faults_refuses_bad_arguments_in_one_line_before_any_mission(argv, says, capsys):
    from sarbot.cli import main

    assert main(["bench", "faults", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert says in err and "\n" not in err and "Traceback" not in err
