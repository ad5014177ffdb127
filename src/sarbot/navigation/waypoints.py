"""The operator's waypoint list: validation against the datum, and reaching one after the other.

Waypoints come as WGS-84 (lat_deg, lon_deg) and are held in the map frame (ENU at
the datum, metres).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from sarbot.navigation.geodesy import LocalFrame, check_lat_lon


@dataclass(frozen=True)
class Waypoint:
    """One waypoint: geodetic (degrees) and map-frame ENU (metres) position."""

    lat_deg: float
    lon_deg: float
    east_m: float
    north_m: float


def _coordinate(x) -> float:
    """A real number (an int, a float, a NumPy number; not a bool, not text), as a float; ValueError else."""
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, (numbers.Real, np.number)) or isinstance(x, np.complexfloating):
        raise ValueError
    try:
        return float(x)
    except (OverflowError, TypeError, ValueError):
        raise ValueError from None


def validate_waypoints(points: Sequence[Sequence[float]], frame: LocalFrame, max_radius_m: float,
                       min_separation_m: float) -> list[Waypoint]:
    """Check a waypoint list and convert it to the map frame.

    ``points`` is a sequence of (lat_deg, lon_deg). Raises ``ValueError`` naming the
    waypoint for: an empty list, a point that is not a pair of numbers (text, true/false and
    numbers too large for a float are not numbers), latitude
    outside [−90, 90] or longitude outside [−180, 180] (or not finite), a point farther than
    ``max_radius_m`` from the datum, and a duplicate (two waypoints within
    ``min_separation_m`` of each other; exact repeats when it is 0). Every accepted waypoint's
    ENU position is finite.
    """
    if not (isinstance(max_radius_m, (numbers.Real, np.number)) and max_radius_m > 0 and math.isfinite(max_radius_m)):
        raise ValueError(f"max_radius_m must be finite and > 0, got {max_radius_m}")
    if not (isinstance(min_separation_m, (numbers.Real, np.number)) and min_separation_m >= 0
            and math.isfinite(min_separation_m)):
        raise ValueError(f"min_separation_m must be finite and >= 0, got {min_separation_m}")
    if isinstance(points, (str, bytes, dict)) or not isinstance(points, Sequence) and not isinstance(points, np.ndarray):
        raise ValueError(f"a waypoint list must be a list of (lat_deg, lon_deg) pairs, got {type(points).__name__}")
    if len(points) == 0:
        raise ValueError("waypoint list is empty; expected at least one (lat_deg, lon_deg)")
    out: list[Waypoint] = []
    for i, p in enumerate(points):
        try:
            if isinstance(p, (str, bytes, dict)) or len(p) != 2:
                raise ValueError
            lat, lon = (_coordinate(x) for x in p)
        except (TypeError, ValueError):
            raise ValueError(f"waypoint {i}: expected a (lat_deg, lon_deg) pair of numbers, got {_short(p)}") from None
        check_lat_lon(lat, lon, f"waypoint {i}")
        e, n, _ = frame.to_enu(lat, lon)
        dist = math.hypot(e, n)
        if not math.isfinite(dist):
            raise ValueError(f"waypoint {i} ({lat:.6f}, {lon:.6f}) has no finite position in the map frame")
        if dist > max_radius_m:
            raise ValueError(f"waypoint {i} ({lat:.6f}, {lon:.6f}) is {dist:.0f} m from the datum "
                             f"({frame.lat0_deg:.6f}, {frame.lon0_deg:.6f}); the limit is {max_radius_m:.0f} m")
        for j, q in enumerate(out):
            sep = math.hypot(e - q.east_m, n - q.north_m)
            if sep <= min_separation_m or (lat, lon) == (q.lat_deg, q.lon_deg):
                raise ValueError(f"waypoint {i} duplicates waypoint {j}: {sep:.2f} m apart "
                                 f"(minimum separation {min_separation_m} m)")
        out.append(Waypoint(lat, lon, float(e), float(n)))
    return out


def _short(p) -> str:
    r = repr(p)
    return r if len(r) <= 60 else r[:56] + "..."


class WaypointTracker:
    """Which waypoint is current: the first neither reached (within ``reach_radius_m``) nor given up
    (:meth:`skip`)."""

    def __init__(self, waypoints: Sequence[Waypoint], reach_radius_m: float):
        if not reach_radius_m > 0:
            raise ValueError(f"reach_radius_m must be > 0, got {reach_radius_m}")
        if not waypoints:
            raise ValueError("waypoint list is empty")
        self.waypoints = list(waypoints)
        self.radius = float(reach_radius_m)
        self.index = 0
        self.skipped: list[int] = []  # indices given up, in order

    @property
    def done(self) -> bool:
        return self.index >= len(self.waypoints)

    @property
    def reached(self) -> int:
        """Waypoints reached (given-up ones not counted)."""
        return self.index - len(self.skipped)

    def skip(self) -> Waypoint | None:
        """Give up the current waypoint (counted in ``skipped``); return the next one."""
        if not self.done:
            self.skipped.append(self.index)
            self.index += 1
        return self.current

    @property
    def current(self) -> Waypoint | None:
        return None if self.done else self.waypoints[self.index]

    def update(self, east_m: float, north_m: float) -> Waypoint | None:
        """Advance past every waypoint within the reach radius of the robot; return the current one."""
        if not (math.isfinite(east_m) and math.isfinite(north_m)):
            raise ValueError(f"the robot's position must be finite, got ({east_m}, {north_m})")
        while not self.done:
            w = self.waypoints[self.index]
            if math.hypot(w.east_m - east_m, w.north_m - north_m) > self.radius:
                break
            self.index += 1
        return self.current
