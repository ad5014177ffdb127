"""Scripted 2-D scenes for ``sarbot control demo`` (no simulator needed).

A scene is obstacle points in the map frame (ENU at the datum: x east, y north,
metres), a start pose, waypoints (given here in ENU metres and converted to
WGS-84 lat/lon for the mission, so they go through the same validation as an
operator's list), a time limit, and optionally a scripted joystick.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

POINT_SPACING_M = 0.1


def wall(x0: float, y0: float, x1: float, y1: float, spacing: float = POINT_SPACING_M) -> np.ndarray:
    """Points every ``spacing`` metres along the segment (x0, y0)–(x1, y1), shape (K, 2)."""
    n = max(int(np.ceil(np.hypot(x1 - x0, y1 - y0) / spacing)), 1) + 1
    t = np.linspace(0.0, 1.0, n)
    return np.column_stack([x0 + t * (x1 - x0), y0 + t * (y1 - y0)])


def barrel(x: float, y: float, radius: float = 0.3, spacing: float = POINT_SPACING_M) -> np.ndarray:
    """Points on a circle (a barrel, a tree trunk) of ``radius`` metres, shape (K, 2)."""
    n = max(int(np.ceil(2 * np.pi * radius / spacing)), 6)
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([x + radius * np.cos(a), y + radius * np.sin(a)])


@dataclass(frozen=True)
class Scene:
    """One scripted scene. ``start`` is (x_m, y_m, yaw_rad) in the map frame."""

    name: str
    description: str
    obstacles: np.ndarray
    start: tuple[float, float, float]
    waypoints_enu: tuple[tuple[float, float], ...]
    time_limit_s: float = 120.0
    joystick: Callable[[float], tuple[float, float] | None] | None = field(default=None, repr=False)
    phantom_rate: float = 0.0  # share of camera frames with a phantom obstacle (stereo artefact)

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        pts = np.vstack([self.obstacles, np.array(self.waypoints_enu), np.array([self.start[:2]])])
        return float(pts[:, 0].min()), float(pts[:, 0].max()), float(pts[:, 1].min()), float(pts[:, 1].max())


def _field() -> Scene:
    centres = [(4.0, 0.3), (7.5, -1.2), (9.0, 1.5), (12.8, 4.0), (11.2, 6.5), (13.5, 8.0), (8.0, 10.4), (4.5, 9.4),
               (2.0, 11.0), (6.0, 5.0)]
    obs = np.vstack([barrel(x, y, 0.35) for x, y in centres])
    return Scene("field", "open field with scattered barrels around a 3-waypoint loop", obs, (0.0, 0.0, 0.0),
                 ((12.0, 0.0), (12.0, 10.0), (0.0, 10.0)), 120.0)


def _u_trap() -> Scene:
    # 10 m deep, 5 m wide: deeper than the camera's range, so the back wall is seen only from inside
    obs = np.vstack([wall(13.0, -2.5, 13.0, 2.5), wall(3.0, 2.5, 13.0, 2.5), wall(3.0, -2.5, 13.0, -2.5)])
    return Scene("u-trap", "U-shaped dead end (open towards the robot, deeper than the camera's range) between the "
                 "robot and its waypoint; then back to the start", obs, (0.0, 0.0, 0.0), ((19.0, 0.0), (-1.0, 0.5)),
                 200.0)


def _passage() -> Scene:
    obs = np.vstack([wall(6.0, -10.0, 6.0, 2.2), wall(6.0, 3.8, 6.0, 10.0), barrel(9.0, 2.5, 0.4), barrel(10.0, -1.0, 0.4)])
    return Scene("passage", "a long wall with a 1.6 m doorway off the straight line to the waypoint", obs,
                 (0.0, 0.0, 0.0), ((13.0, 0.0),), 120.0)


def _teleop_stick(t: float) -> tuple[float, float] | None:
    if t < 4.0:
        return (0.6, 0.0)
    if t < 8.0:
        return (0.6, 0.5)
    if t < 11.0:
        return (0.4, -0.3)
    return None


def _teleop() -> Scene:
    obs = np.vstack([barrel(x, y, 0.35) for x, y in [(6.0, -4.0), (9.0, 8.0), (14.0, 3.0)]])
    return Scene("teleop", "the operator drives for 11 s with the stick, then the robot goes on to the waypoint",
                 obs, (0.0, 0.0, 0.0), ((12.0, 6.0),), 90.0, _teleop_stick)


def _clutter() -> Scene:
    rng = np.random.default_rng(7)  # fixed layout
    centres: list[tuple[float, float]] = []
    while len(centres) < 32:
        x, y = rng.uniform(3.0, 18.0), rng.uniform(-6.0, 6.0)
        if all(np.hypot(x - a, y - b) > 1.9 for a, b in centres) and np.hypot(x - 21.0, y) > 2.0:
            centres.append((x, y))
    obs = np.vstack([barrel(x, y, 0.4) for x, y in centres])
    return Scene("clutter", "32 barrels closer together than in the field, gaps of about 1 to 2 m",
                 obs, (0.0, 0.0, 0.0), ((21.0, 0.0), (0.0, 3.0)), 150.0)


def _flicker() -> Scene:
    f = _field()
    return Scene("flicker", "the field, with a phantom obstacle (a stereo artefact) in 40 % of the camera frames",
                 f.obstacles, f.start, f.waypoints_enu, f.time_limit_s, phantom_rate=0.4)


SCENES: dict[str, Callable[[], Scene]] = {"field": _field, "u-trap": _u_trap, "passage": _passage, "clutter": _clutter,
                                          "teleop": _teleop, "flicker": _flicker}


def get_scene(name: str) -> Scene:
    """The scripted scene called ``name``."""
    if name not in SCENES:
        raise ValueError(f"unknown scene {name!r}; expected one of {sorted(SCENES)}")
    return SCENES[name]()
