"""Planar poses (SE(2)): angles and pose increments shared by the simulator, control and navigation.

A pose is (x, y, yaw): metres and radians, yaw counter-clockwise from the frame's
x axis (REP 103). An increment is (forward, left, yaw change) in the frame of the
pose it starts from.
"""

from __future__ import annotations

import math

import numpy as np


def wrap_angle(a):
    """Angle(s) wrapped to (−π, π] (rad)."""
    w = np.mod(np.asarray(a, dtype=float) + np.pi, 2 * np.pi) - np.pi
    w = np.where(w == -np.pi, np.pi, w)
    return float(w) if np.ndim(w) == 0 else w


def pose_delta(a: tuple[float, float, float], b: tuple[float, float, float]) -> tuple[float, float, float]:
    """Pose ``b`` seen from pose ``a``: (forward, left) in a's frame (m) and the yaw change (rad)."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    c, s = math.cos(a[2]), math.sin(a[2])
    return c * dx + s * dy, -s * dx + c * dy, wrap_angle(b[2] - a[2])


def compose(a: tuple[float, float, float], d: tuple[float, float, float]) -> tuple[float, float, float]:
    """Pose ``a`` moved by the increment ``d`` (forward, left, yaw change) in a's frame."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return a[0] + c * d[0] - s * d[1], a[1] + s * d[0] + c * d[1], wrap_angle(a[2] + d[2])


def invert(p: tuple[float, float, float]) -> tuple[float, float, float]:
    """The inverse transform: ``compose(p, invert(p))`` is the identity."""
    c, s = math.cos(p[2]), math.sin(p[2])
    return -(c * p[0] + s * p[1]), -(-s * p[0] + c * p[1]), wrap_angle(-p[2])
