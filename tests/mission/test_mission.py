"""A short headless mission in lockstep: the same seed gives the same report; the CLI's contract."""

from __future__ import annotations

import json

import numpy as np
import pytest

from sarbot import msgs
from sarbot.cli import main
from sarbot.config import Config, MissionConfig
from sarbot.mission import MissionSpec, robot_nodes, run_mission
from sarbot.nodes import Node

TIMING = ("wall_time_s", "real_time_factor")


class FreeWay(Node):
    """Stand-in traversability: every direction free, and one obstacle point 4 m ahead each frame."""

    name = "traversability"
    subscribes = ("camera/stereo",)
    publishes = ("perception/traversability", "perception/obstacles")
    trigger = "camera/stereo"

    def step(self, now_ns, inbox):
        a = np.linspace(0.57, -0.57, 33)
        return [("perception/traversability", msgs.Traversability(alpha_rad=a, f=np.ones(33), nearest_m=np.full(33, np.inf),
                                                                   stamp_ns=now_ns)),
                ("perception/obstacles", msgs.ObstaclePoints(points_m=np.array([[4.0, 0.0]]), stamp_ns=now_ns))]


class Reporter(Node):
    """Stand-in victims node: reports one victim at a fixed map position once the robot is placed."""

    name = "victims"
    subscribes = ("localization/pose",)
    publishes = ("victims/reports",)
    period_s = 0.5

    def step(self, now_ns, inbox):
        if inbox.latest("localization/pose") is None:
            return []
        return [("victims/reports", msgs.VictimReport(victim_id=1, kind="head-left", east_m=-100.0, north_m=0.0, lat_deg=0.0,
                                                      lon_deg=0.0, confidence=0.9, first_seen_ns=0, last_seen_ns=now_ns,
                                                      sightings=3, stamp_ns=now_ns))]


def _builder(world, cfg, spec):
    return robot_nodes(world, cfg, spec, [FreeWay(), Reporter()])


SPEC = MissionSpec("field", 5, "weighted-sum", None, (160, 120), 2.0)
CFG = Config(mission=MissionConfig(camera_rate_hz=5.0))  # fewer frames to render: the test is about the loop


@pytest.fixture(scope="module")
def reports(tmp_path_factory):
    out = tmp_path_factory.mktemp("mission")
    a = run_mission(SPEC, CFG, builder=_builder, map_path=out / "map.png", log=False)
    b = run_mission(SPEC, CFG, builder=_builder, log=False)
    return a.report(), b.report(), out


def test_the_same_seed_gives_the_same_report_bit_for_bit(reports):
    a, b, _ = reports
    strip = lambda r: json.dumps({k: v for k, v in r.items() if k not in TIMING}, sort_keys=True)  # noqa: E731
    assert strip(a) == strip(b)


def test_the_report_holds_the_mission_figures(reports):
    a, _, out = reports
    for key in ("scenario", "seed", "strategy", "lambda", "waypoints_total", "waypoints_reached", "collisions_obstacle",
                "collisions_person", "victims_total", "victims_found", "false_reports", "victim_position_error_m",
                "sim_time_s", "wall_time_s", "path_length_m", "stopped_reason"):
        assert key in a, key
    assert (a["scenario"], a["seed"], a["strategy"], a["resolution"]) == ("field", 5, "weighted-sum", "160x120")
    assert a["stopped_reason"] == "time limit" and a["sim_time_s"] == pytest.approx(2.0)
    assert a["camera_frames"] == 11 and a["messages"]["camera/stereo"] == 11
    assert a["messages"]["operator/waypoints"] == 1
    assert a["path_length_m"] > 0.3  # it drove off towards the first waypoint
    assert a["false_reports"] == 1 and a["victims_found"] == 0 and a["victim_reports"][0]["verdict"] == "false"
    assert a["node_errors"] == {}
    assert (out / "map.png").stat().st_size > 10_000


@pytest.mark.parametrize("argv, text", [
    (["run", "--headless", "--resolution", "320"], "--resolution must be WxH"),
    (["run", "--headless", "--strategy", "nope"], "--strategy must be one of"),
    (["run", "--headless", "--lambda", "1.5"], "--lambda must lie in [0, 1]"),
    (["run", "--headless", "--scenario", "moon"], "unknown scenario 'moon'"),
    (["run", "--headless", "--report", "/no/such/dir/r.json"], "does not exist"),
    (["run", "--headless", "--time-limit", "0"], "--time-limit must be > 0"),
    (["bench", "missions", "--seeds", "-1"], "--seeds must be >= 0"),
])
def test_bad_flags_give_one_line_and_exit_2(argv, text, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert text in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("argv, says", [
    (["run", "--port", "70000"], "--port must lie in 0..65535"),
    (["run", "--token", "short"], "--token must be at least 8 characters"),
    (["run", "--scenario", "moon"], "moon"),
])
def test_the_live_run_refuses_bad_flags_before_starting_anything(capsys, argv, says):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert says in err and "Traceback" not in err


def test_the_table_runs_lambda_only_where_a_strategy_has_one_and_resumes_from_its_reports(tmp_path, capsys):
    from sarbot.mission.bench import run_missions_table

    short = MissionSpec("field", 5, None, None, (160, 120), 1.0)
    args = (["field"], [5], ["weighted-sum", "combined"], [0.2, 0.8], short.resolution, short.time_limit_s, CFG)
    rows = run_missions_table(*args, builder=_builder, out_dir=tmp_path)
    assert [(r["strategy"], r["lambda"]) for r in rows] == [("weighted-sum", None), ("combined", 0.2), ("combined", 0.8)]
    stems = sorted(p.name for p in tmp_path.iterdir())
    assert stems == sorted(f"field-5-{s}-{lam}-160x120.{ext}" for s, lam in
                           [("weighted-sum", "default"), ("combined", "0.2"), ("combined", "0.8")] for ext in ("json", "png"))
    capsys.readouterr()
    again = run_missions_table(*args, builder=_builder, out_dir=tmp_path)
    assert again == rows and capsys.readouterr().err.count("already in") == 3
    # another time limit is another run: nothing is reused
    other = run_missions_table(["field"], [5], ["weighted-sum"], [None], short.resolution, 0.5, CFG, builder=_builder,
                               out_dir=tmp_path)
    assert "already in" not in capsys.readouterr().err and other[0]["sim_time_s"] == pytest.approx(0.5)
    with pytest.raises(ValueError, match="unknown fusion strategy 'nope'"):
        run_missions_table(["field"], [5], ["nope"], [None], cfg=CFG, builder=_builder)


class Reverse(Node):
    """Stand-in control: full speed backwards, whatever it sees (the start faces into the site)."""

    name = "control"
    subscribes = ()
    publishes = ("control/motors",)
    period_s = 0.1

    def step(self, now_ns, inbox):
        return [("control/motors", msgs.MotorCommand(v_mps=-1.0, alpha_rad=0.0, stamp_ns=now_ns))]


def test_a_robot_that_leaves_the_site_ends_the_mission():
    def builder(world, cfg, spec):
        nodes = robot_nodes(world, cfg, spec, [FreeWay(), Reporter()])
        return [Reverse() if n.name == "control" else n for n in nodes]

    spec = MissionSpec("field", 5, "weighted-sum", None, (160, 120), 20.0)
    rep = run_mission(spec, Config(mission=MissionConfig(camera_rate_hz=2.0)), builder=builder, log=False).report()
    # from (-21, -21) backwards out of the ±25 m site: over 4 m at about 1 m/s, well before 20 s
    assert rep["stopped_reason"] == "left the site" and rep["sim_time_s"] < 10.0
    assert rep["waypoints_reached"] == 0


def test_stuck_is_staying_in_one_place_not_coming_back_to_it():
    from sarbot.mission.runner import _stayed

    t = np.arange(0.0, 30.01, 0.01)
    out_and_back = np.column_stack([t, 15.0 - np.abs(t - 15.0), np.zeros_like(t), np.zeros_like(t)])  # 15 m out, back
    rocking = np.column_stack([t, 0.2 * np.sin(t), 0.1 * np.cos(3 * t), np.zeros_like(t)])  # ±0.2 m on one spot
    k = len(t) - 1
    assert out_and_back[-1, 1] == pytest.approx(out_and_back[0, 1])  # the net move over the window is nil
    assert not _stayed([tuple(r) for r in out_and_back], k, 0.5)
    assert _stayed([tuple(r) for r in rocking], k, 0.5)
    assert not _stayed([tuple(r) for r in rocking], k, 0.15)
