"""Mission scoring on known answers: victims matched within 2 m, waypoints in order, collisions merged."""

from __future__ import annotations

import numpy as np
import pytest

from sarbot.mission.score import collision_episodes, score_victims, waypoint_closest_m, waypoints_reached

PEOPLE = [{"id": 0, "victim": True, "east_m": 0.0, "north_m": 0.0},
          {"id": 1, "victim": True, "east_m": 10.0, "north_m": 0.0},
          {"id": 2, "victim": False, "east_m": 20.0, "north_m": 0.0},
          {"id": 3, "victim": True, "east_m": 30.0, "north_m": 0.0}]


def _r(e, n):
    return {"east_m": e, "north_m": n}


def test_reports_are_found_duplicate_responder_or_false():
    reports = [_r(1.0, 0.0), _r(0.5, 0.0), _r(10.0, 1.9), _r(20.5, 0.0), _r(40.0, 0.0)]
    s = score_victims(reports, PEOPLE, 2.0)
    # the closest pair first: the report 0.5 m from victim 0 is its match, the one at 1 m a duplicate
    assert s["verdicts"] == ["duplicate", "found", "found", "responder", "false"]
    assert (s["victims_total"], s["victims_found"], s["false_reports"]) == (3, 2, 1)
    assert (s["duplicate_reports"], s["responder_reports"]) == (1, 1)
    assert s["victim_position_error_m"] == pytest.approx((0.5 + 1.9) / 2)


def test_a_report_beyond_the_radius_finds_nobody():
    s = score_victims([_r(2.01, 0.0)], PEOPLE, 2.0)
    assert s["victims_found"] == 0 and s["false_reports"] == 1 and s["victim_position_error_m"] is None


def test_waypoints_count_in_order_only():
    path = np.array([[0, 0], [5, 0], [10, 0], [10, 5]], float)
    assert waypoints_reached(path, [(5, 0.5), (10, 5), (0, 0)], 1.0) == 2  # (0, 0) was passed before, not after
    assert waypoints_reached(path, [(10, 5), (5, 0)], 1.0) == 1


def test_a_missed_waypoint_does_not_void_the_ones_after_it():
    path = np.array([[0, 0], [5, 0], [10, 0], [10, 5]], float)
    assert waypoints_reached(path, [(5, 3.0), (10, 0.5), (10, 5)], 1.0) == 2  # (5, 3) missed by 2 m
    assert waypoints_reached(path, [(10, 0), (5, 0), (10, 5)], 1.0) == 2  # (5, 0) only before (10, 0)


def test_contacts_with_one_object_close_in_time_are_one_collision():
    ev = [{"time_s": t, "with": w, "index": i} for t, w, i in
          [(1.0, "obstacle", 4), (1.5, "obstacle", 4), (2.4, "obstacle", 4), (2.5, "person", 0), (5.0, "obstacle", 4)]]
    ep = collision_episodes(ev, gap_s=1.0)
    assert [(e["time_s"], e["with"], e["contacts"]) for e in ep] == [(1.0, "obstacle", 3), (2.5, "person", 1), (5.0, "obstacle", 1)]


def test_the_closest_approach_to_each_waypoint_is_measured_along_the_whole_path():
    path = np.array([[0, 0], [5, 0], [10, 0], [10, 5]], float)
    assert waypoint_closest_m(path, [(5, 3.0), (10, 5), (-3, 4)]) == [3.0, 0.0, 5.0]
    assert waypoint_closest_m(np.zeros((0, 2)), [(1, 1)]) == [None]


def test_the_missions_summary_sums_per_strategy_and_weights_the_error_by_victims_found():
    from sarbot.mission.bench import summarize

    def row(strat, wp, wpt, own, vf, vt, err, sim, wall, why="all waypoints done", person=0):
        return {"strategy": strat, "lambda": None, "resolution": "320x240", "waypoints_reached": wp,
                "waypoints_total": wpt, "waypoints_reached_robot": own, "collisions_person": person,
                "collisions_obstacle": 1, "victims_found": vf, "victims_total": vt, "false_reports": 2,
                "victim_position_error_m": err, "sim_time_s": sim, "wall_time_s": wall, "stopped_reason": why}

    rows = [row("a", 5, 6, 6, 3, 4, 1.0, 100.0, 200.0), row("a", 2, 6, 3, 1, 4, 3.0, 240.0, 480.0, "time limit"),
            row("a", 0, 6, 0, 0, 4, None, 10.0, 20.0, "stuck", person=1), row("b", 6, 6, 6, 4, 4, 0.5, 60.0, 30.0)]
    a, b = summarize(rows)
    assert (a["missions"], a["waypoints_reached"], a["waypoints_total"], a["waypoints_reached_robot"]) == (3, 7, 18, 9)
    assert a["waypoints_rate"] == round(7 / 18, 3) and a["waypoints_robot_rate"] == 0.5
    assert (a["victims_found"], a["victims_total"], a["false_reports"], a["collisions_person"]) == (4, 12, 6, 1)
    assert a["victim_position_error_m"] == pytest.approx((3 * 1.0 + 1 * 3.0) / 4)
    assert a["real_time_factor"] == 0.5 and a["wall_time_per_mission_s"] == pytest.approx(700 / 3, abs=0.05)
    assert a["completed"] == 1 and b["completed"] == 1 and b["real_time_factor"] == 2.0
