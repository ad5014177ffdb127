"""What a traversability frame saw free: the map cells along each camera column's ray.

Both obstacle maps the robot keeps (the navigation node's planning grid and the control's
obstacle memory) count evidence per cell the same way: +1 for each frame that puts an obstacle
point in a cell, minus a miss weight for each frame that sees through it (:func:`free_cells`).
With one rule for both, a cell the safety layer holds the robot for is one A* plans around, and
one A* plans through is one the safety layer has forgotten too (field seed 1: the planner had
forgotten a shadow's stereo noise that the memory kept, and the robot stood before it for 45 s).
"""

from __future__ import annotations

import math

import numpy as np

from sarbot import msgs


def one_more_hit(before: float, max_hits: float) -> float:
    """A cell's evidence after one more frame put an obstacle point in it: +1, clamped at ``max_hits``
    (as occupancy maps clamp their log-odds, so a doorway seen shut for a while opens again after a few
    frames that see through it); evidence already above ``max_hits`` stays as it is."""
    return min(before + 1.0, max(before, max_hits))


def free_cells(tr: msgs.Traversability, pose: tuple[float, float, float], cell_m: float, clear_from_m: float,
               range_m: float, camera_x_m: float = 0.0) -> set[tuple[int, int]]:
    """Cells (integer keys floor(map point / ``cell_m``)) a frame saw free.

    Along each column's ray (angle ``tr.alpha_rad``, from the camera ``camera_x_m`` ahead of
    base_link) from ``clear_from_m`` ahead of base_link (where the camera starts seeing the
    ground) to half a cell short of the column's nearest obstacle (its depth taken as the
    distance along the ray), within ``range_m``. A column with no obstacle counts only if it is
    wholly free (f = 1: its ground was seen); others are unknown. ``pose`` (x, y, yaw) of
    base_link in the map frame, m and rad. Every other column is read (rays 1–2 px apart say
    nothing more)."""
    if not (cell_m > 0 and range_m > 0 and math.isfinite(clear_from_m)):
        raise ValueError(f"need cell_m > 0, range_m > 0 and a finite clear_from_m, got {cell_m}, {range_m}, {clear_from_m}")
    a = np.asarray(tr.alpha_rad, dtype=float)
    d = np.asarray(tr.nearest_m, dtype=float)
    f = np.asarray(tr.f, dtype=float)
    known = np.isfinite(d) | (np.isinf(d) & (f >= 1.0))
    end = np.minimum(np.where(np.isfinite(d), d - 0.5 * cell_m, np.inf), range_m)
    keep = known & np.isfinite(a) & ~np.isnan(d) & (end > clear_from_m - camera_x_m)
    if not keep.any():
        return set()
    a, end = a[keep][::2], end[keep][::2]
    r = np.arange(0.0, range_m + cell_m, 0.5 * cell_m)
    start = max(clear_from_m - camera_x_m, 0.0)
    rr = np.broadcast_to(r[None, :], (a.size, r.size))
    sel = (rr >= start) & (rr <= end[:, None])
    bx = camera_x_m + (rr * np.cos(a)[:, None])[sel]
    by = (rr * np.sin(a)[:, None])[sel]
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    p = np.column_stack([x + c * bx - s * by, y + s * bx + c * by])
    return set(map(tuple, np.floor(p / cell_m).astype(np.int64).tolist()))
