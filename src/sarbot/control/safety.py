"""Safety layer beyond the chapter (SPEC §3): speed cap from the nearest obstacle, stale-command stop.

Sits between the fusion's (v, α) and the motors. v in m/s, α in rad relative to
the heading (positive = left), distances in metres from the robot centre,
stamps in integer nanoseconds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sarbot.control.behaviours import NS, ObstacleInput


@dataclass(frozen=True)
class SafeCommand:
    """The command sent to the base: ``v_mps`` after the cap, the unchanged ``alpha_rad``.

    ``cap_mps`` is the speed limit that applied, ``reason`` says which rule (empty
    when the fused command passed unchanged).
    """

    v_mps: float
    alpha_rad: float
    cap_mps: float
    reason: str = ""


def speed_cap(distance_m: float, stop_distance_m: float, decel_mps2: float) -> float:
    """Largest speed that can still stop before ``stop_distance_m``: sqrt(2·a·max(d − d_stop, 0))."""
    if not decel_mps2 > 0:
        raise ValueError(f"decel_mps2 must be > 0, got {decel_mps2}")
    if np.isinf(distance_m):
        return float("inf")
    return float(np.sqrt(2.0 * decel_mps2 * max(distance_m - stop_distance_m, 0.0)))


class SafetyLayer:
    """Caps the fused speed; never raises.

    * Command older than ``command_timeout_s`` (or no command): v = 0.
    * Obstacle data missing, malformed or older than ``obstacle_timeout_s``: v ≤ ``v_unknown_mps``.
    * Otherwise the nearest obstacle d among the camera columns within ``window_rad``
      of α gives v ≤ :func:`speed_cap` (d); a direction outside the field of view
      (no column within the window) gives v ≤ ``v_unknown_mps``.
    """

    def __init__(self, decel_mps2: float = 0.6, stop_distance_m: float = 0.7, window_rad: float = 0.12,
                 v_unknown_mps: float = 0.3, command_timeout_s: float = 0.3, obstacle_timeout_s: float = 0.5):
        for name, val in (("decel_mps2", decel_mps2), ("command_timeout_s", command_timeout_s),
                          ("obstacle_timeout_s", obstacle_timeout_s)):
            if not val > 0:
                raise ValueError(f"{name} must be > 0, got {val}")
        for name, val in (("stop_distance_m", stop_distance_m), ("window_rad", window_rad), ("v_unknown_mps", v_unknown_mps)):
            if not val >= 0:
                raise ValueError(f"{name} must be >= 0, got {val}")
        self.decel = float(decel_mps2)
        self.stop = float(stop_distance_m)
        self.window = float(window_rad)
        self.v_unknown = float(v_unknown_mps)
        self.cmd_timeout = float(command_timeout_s)
        self.obs_timeout = float(obstacle_timeout_s)

    @classmethod
    def from_config(cls, cfg) -> "SafetyLayer":
        """From a :class:`sarbot.config.SafetyConfig`."""
        return cls(cfg.decel_mps2, cfg.stop_distance_m, cfg.window_rad, cfg.v_unknown_mps, cfg.command_timeout_s,
                   cfg.obstacle_timeout_s)

    def nearest_in_direction(self, obstacles: ObstacleInput, alpha_rad: float) -> float | None:
        """Nearest obstacle distance (m) among the columns within the window of α; None outside the view."""
        a = np.asarray(obstacles.alpha_rad, dtype=float).ravel()
        d = np.asarray(obstacles.nearest_m, dtype=float).ravel()
        if a.shape != d.shape or a.size == 0:
            raise ValueError(f"alpha_rad and nearest_m must be non-empty and of one shape, got {a.shape}, {d.shape}")
        sel = np.abs(a - alpha_rad) <= self.window
        if not sel.any():
            return None
        d = d[sel]
        d = np.where(np.isnan(d), 0.0, d)  # an unreadable column is treated as blocked
        return float(d.min())

    def apply(self, v_mps: float, alpha_rad: float, command_stamp_ns: int | None, obstacles: ObstacleInput | None,
              now_ns: int) -> SafeCommand:
        """The capped command for ``now_ns``."""
        try:
            if command_stamp_ns is None or (now_ns - command_stamp_ns) / NS > self.cmd_timeout \
                    or not np.isfinite(v_mps) or not np.isfinite(alpha_rad):
                return SafeCommand(0.0, 0.0 if not np.isfinite(alpha_rad) else float(alpha_rad), 0.0, "command stale")
            v = max(float(v_mps), 0.0)
            if obstacles is None or (now_ns - obstacles.stamp_ns) / NS > self.obs_timeout:
                cap, why = self.v_unknown, "no fresh obstacle data"
            else:
                d = self.nearest_in_direction(obstacles, float(alpha_rad))
                if d is None:
                    cap, why = self.v_unknown, "direction outside the field of view"
                else:
                    cap, why = speed_cap(d, self.stop, self.decel), f"obstacle at {d:.2f} m"
        except (ValueError, TypeError, AttributeError) as err:
            v, cap, why = 0.0, 0.0, f"malformed obstacle data: {err}"
            return SafeCommand(0.0, float(alpha_rad), 0.0, why)
        if v > cap:
            return SafeCommand(cap, float(alpha_rad), cap, why)
        return SafeCommand(v, float(alpha_rad), cap, "")
