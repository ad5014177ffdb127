"""Random waypoint lists (issue 20): :func:`validate_waypoints` either accepts, every waypoint
with finite ENU, in range, within the radius and apart from the others, or refuses with a
``ValueError`` naming the waypoint; never another exception, never a silent change (text, true/false
read as numbers)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sarbot.navigation.geodesy import LocalFrame
from sarbot.navigation.waypoints import validate_waypoints

FRAME = LocalFrame(50.844, 4.396)
SETTINGS = settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])

_NUMBER = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.floats(-1, 1).map(lambda x: 50.844 + x / 100),
                    st.floats(-1, 1).map(lambda x: 4.396 + x / 100), st.integers(-400, 400), st.integers(),
                    st.just(10**400), st.floats(-1, 1).map(np.float32), st.integers(-90, 90).map(np.int64))
_ODD = st.one_of(st.none(), st.booleans(), st.text(max_size=8), st.sampled_from(["50.8", "nan", "1e3", ""]),
                 st.binary(max_size=4), st.just(np.bool_(True)), st.complex_numbers(max_magnitude=10))
_COORD = st.one_of(_NUMBER, _NUMBER, _NUMBER, _ODD)
_NEAR = st.tuples(st.floats(-1, 1).map(lambda x: 50.844 + x / 100), st.floats(-1, 1).map(lambda x: 4.396 + x / 100))
_POINT = st.one_of(_NEAR, _NEAR, st.tuples(_COORD, _COORD), st.lists(_COORD, max_size=4), st.tuples(_COORD, _COORD).map(list),
                   _ODD, st.dictionaries(st.text(max_size=3), _COORD, max_size=2))
_LISTS = st.one_of(st.lists(st.one_of(_NEAR, _NEAR, _NEAR, _NEAR, _POINT), min_size=1, max_size=5),
                   st.lists(_NEAR, min_size=1, max_size=4), st.lists(_POINT, max_size=8), st.lists(_POINT, max_size=3).map(tuple), _ODD,
                   st.dictionaries(st.text(max_size=3), _POINT, max_size=2))
_LIMIT = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([1000.0, 2000.0, 0.5, 0.0, -1.0]))


def _real(x) -> bool:
    return (isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, (bool, np.bool_))
            and not isinstance(x, complex))


@SETTINGS
@given(points=_LISTS, radius=st.one_of(st.just(2000.0), st.just(2000.0), _LIMIT),
       sep=st.one_of(st.just(0.5), st.just(0.5), _LIMIT))
def test_a_random_list_is_accepted_with_finite_enu_or_refused(points, radius, sep):
    try:
        out = validate_waypoints(points, FRAME, radius, sep)
    except ValueError as err:
        assert str(err) and "\n" not in str(err)
        return
    assert isinstance(points, (list, tuple)) and len(out) == len(points) >= 1
    assert math.isfinite(radius) and radius > 0 and math.isfinite(sep) and sep >= 0
    for i, (p, w) in enumerate(zip(points, out)):
        assert len(p) == 2 and all(_real(x) for x in p), p  # no text, no true/false read as a number
        assert (w.lat_deg, w.lon_deg) == (float(p[0]), float(p[1]))
        assert -90 <= w.lat_deg <= 90 and -180 <= w.lon_deg <= 180
        assert math.isfinite(w.east_m) and math.isfinite(w.north_m)
        assert math.hypot(w.east_m, w.north_m) <= radius
        for q in out[:i]:
            assert math.hypot(w.east_m - q.east_m, w.north_m - q.north_m) > sep


@settings(max_examples=150, deadline=None)
@given(enu=st.lists(st.tuples(st.floats(-900, 900), st.floats(-900, 900)), min_size=1, max_size=10))
def test_points_within_the_radius_and_apart_are_accepted_where_they_are(enu):
    kept = []
    for e, n in enu:
        if math.hypot(e, n) <= 990 and all(math.hypot(e - a, n - b) > 1.0 for a, b in kept):
            kept.append((e, n))
    geo = [FRAME.to_geodetic(e, n)[:2] for e, n in kept] or [(50.844, 4.396)]
    out = validate_waypoints(geo, FRAME, 1000.0, 0.5)
    for w, (e, n) in zip(out, kept):
        assert w.east_m == pytest.approx(e, abs=1e-3) and w.north_m == pytest.approx(n, abs=1e-3)


@pytest.mark.parametrize("points, radius, sep, why", [
    ([("50.8449", "4.396")], 1000, 0.5, "pair of numbers"),  # before: text read as numbers
    ([(True, False)], 1000, 0.5, "pair of numbers"),  # before: (1.0, 0.0)
    ([(10**400, 4.396)], 1000, 0.5, "pair of numbers"),  # before: OverflowError
    ([(50.8449, 4.396, 0.0)], 1000, 0.5, "pair of numbers"),
    ([(50.8449, 4.396), (50.8449, 4.396)], 1000, math.nan, "min_separation_m"),  # before: accepted
    ([(50.8449, 4.396)], math.inf, 0.5, "max_radius_m"),
    ("50.8449,4.396", 1000, 0.5, "list of"),
    ([(math.nan, 4.396)], 1000, 0.5, "finite"),
])
def test_bad_lists_and_limits_are_refused(points, radius, sep, why):
    with pytest.raises(ValueError, match=why):
        validate_waypoints(points, FRAME, radius, sep)
