import pytest

from sarbot.navigation.geodesy import LocalFrame
from sarbot.navigation.waypoints import WaypointTracker, validate_waypoints

FRAME = LocalFrame(50.844, 4.396)


def test_valid_list_converted_to_enu():
    wps = validate_waypoints([(50.8449, 4.396), (50.844, 4.3975)], FRAME, max_radius_m=500, min_separation_m=0.5)
    assert wps[0].north_m == pytest.approx(100.12, abs=0.05) and abs(wps[0].east_m) < 1e-6
    assert wps[1].east_m == pytest.approx(105.66, abs=0.05)


@pytest.mark.parametrize("points, msg", [
    ([], "empty"),
    ([(50.8449, 4.396), (91.0, 4.396)], "waypoint 1: latitude"),
    ([(50.8449, 200.0)], "waypoint 0: longitude"),
    ([(50.8449, 4.396), (50.8449, 4.396)], "waypoint 1 duplicates waypoint 0"),
    ([(50.8449, 4.396), (50.844902, 4.396)], "duplicates"),  # 0.22 m apart
    ([(50.86, 4.396)], "from the datum"),
    ([("north", 4.0)], "pair of numbers"),
])
def test_invalid_lists_rejected(points, msg):
    with pytest.raises(ValueError, match=msg):
        validate_waypoints(points, FRAME, max_radius_m=1000, min_separation_m=0.5)


def test_tracker_reaches_one_after_the_other():
    wps = validate_waypoints([FRAME.to_geodetic(10, 0)[:2], FRAME.to_geodetic(10, 10)[:2]], FRAME, 100, 0.5)
    tr = WaypointTracker(wps, reach_radius_m=1.0)
    assert tr.update(0.0, 0.0) is wps[0] and tr.reached == 0
    assert tr.update(8.9, 0.0) is wps[0]  # 1.1 m away: not yet
    assert tr.update(9.2, 0.0) is wps[1] and tr.reached == 1  # 0.8 m: reached, the next is current
    assert tr.update(9.5, 9.5) is None and tr.done and tr.reached == 2
    with pytest.raises(ValueError, match="reach_radius_m"):
        WaypointTracker(wps, reach_radius_m=0.0)


def test_the_tracker_refuses_a_position_that_is_not_a_number():
    wps = validate_waypoints([FRAME.to_geodetic(10, 0)[:2]], FRAME, 100, 0.5)
    tr = WaypointTracker(wps, reach_radius_m=1.0)
    with pytest.raises(ValueError, match="finite"):
        tr.update(float("nan"), float("nan"))
    assert tr.index == 0 and not tr.done  # nothing marked reached
