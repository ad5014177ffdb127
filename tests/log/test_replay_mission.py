"""A short headless mission with the robot's own nodes, recorded, then replayed through fresh
perception and navigation nodes: the same victim reports and detections, bit for bit."""

from __future__ import annotations

import pytest

from sarbot import msgs
from sarbot.cli import main
from sarbot.log import LogReader, Recorder, replay
from sarbot.mission import runner


@pytest.fixture(scope="module")
def mission_log(tmp_path_factory):
    from sarbot.config import Config

    # a seed whose first 2 s already hold victim reports (seed 0's come later with the box head of 2026-12-25)
    spec = runner.MissionSpec(scenario="field", seed=2, time_limit_s=2.0, resolution=(160, 120))
    cfg = runner.mission_config(Config(), spec)
    path = tmp_path_factory.mktemp("mission") / "field-2.mcap"
    with Recorder(path) as rec:
        rec.describe_run(cfg, tick_ns=int(round(cfg.sim.control_period_s * msgs.NS_PER_S)), scenario="field", seed=2)
        result = runner.run_mission(spec, cfg, taps=[rec], log=False)
    return path, result


def test_the_mission_replays_to_the_same_reports(mission_log, capsys):
    path, live = mission_log
    log = LogReader(path)
    result = replay(log)
    assert result.recorded and result.identical, result.first_difference
    assert {r.victim_id: msgs.encode(r) for r in result.replayed} == {r.victim_id: msgs.encode(r) for r in live.reports}
    assert set(result.fed) >= {"camera/stereo", "sensors/nmea", "sensors/compass", "sensors/odometry"}
    assert result.tick_ns == 20_000_000 and result.node_errors == {}
    dets = replay(log, output="victims/detections")
    assert len(dets.recorded) == log.counts["/sarbot/victims/detections"] > 0 and dets.identical

    assert main(["replay", str(path)]) == 0
    assert "identical to the" in capsys.readouterr().out


def test_a_recorded_run_says_which_log_it_left_in_its_report_and_on_stderr(tmp_path, capsys):
    log, report = tmp_path / "run.mcap", tmp_path / "report.json"
    assert main(["run", "--headless", "--scenario", "field", "--seed", "0", "--time-limit", "1", "--resolution", "160x120",
                 "--report", str(report), "--record", str(log)]) == 0
    import json

    rec = json.loads(report.read_text())["recording"]
    assert rec["state"] == "recording" and rec["file"] == str(log) and rec["error"] == ""
    assert rec["messages"] == LogReader(log).info()["messages"] > 0
    assert f"wrote {log} ({rec['messages']} messages)" in capsys.readouterr().err
