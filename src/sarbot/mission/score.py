"""Scoring a mission against the simulator's truth: victims found, false reports, waypoints, pose error.

As in ``sarbot eval tracking`` (:mod:`sarbot.evaluation.tracking`), a victim is *found* when a report
lies within ``match_m`` of their true position (ENU, horizontal) and each report matches at most one
victim; here the closest pairs are matched first (the offline evaluation takes each victim in view in
turn and gives it its nearest free report, which can differ when reports crowd); an unmatched report
near no person is *false*, one near a found victim a *duplicate*, one near a standing responder a
*responder* report. Unlike the offline evaluation, every victim of the scenario counts as present
(the mission is to find them all, wherever the robot's path takes it).
"""

from __future__ import annotations

import math

import numpy as np


def match_victims(reports: list[dict], people: list[dict], match_m: float) -> dict[int, tuple[dict, float]]:
    """Greedy nearest matching of reports to victims (``people`` that are victims), within ``match_m``:
    report index -> (the victim, distance m); each report and each victim at most once."""
    victims = [p for p in people if p.get("victim", True)]
    pairs = sorted((math.hypot(r["east_m"] - p["east_m"], r["north_m"] - p["north_m"]), i, j)
                   for i, r in enumerate(reports) for j, p in enumerate(victims))
    used_r: dict[int, tuple[dict, float]] = {}
    used_v: set[int] = set()
    for d, i, j in pairs:
        if d > match_m:
            break
        if i not in used_r and j not in used_v:
            used_r[i] = (victims[j], d)
            used_v.add(j)
    return used_r


def score_victims(reports: list[dict], people: list[dict], match_m: float = 2.0) -> dict:
    """``reports`` (each with ``east_m``, ``north_m``; the latest of each victim id), ``people`` (``id``,
    ``victim``, ``east_m``, ``north_m``); returns the counts, the mean error of the matched reports and
    each report's verdict (``verdicts``, in the order given)."""
    if not match_m > 0:
        raise ValueError(f"match_m must be > 0, got {match_m}")
    victims = [p for p in people if p.get("victim", True)]
    used_r = {i: d for i, (_, d) in match_victims(reports, people, match_m).items()}
    verdicts = []
    counts = {"false": 0, "duplicate": 0, "responder": 0}
    for i, r in enumerate(reports):
        if i in used_r:
            verdicts.append("found")
            continue
        near = min(((math.hypot(r["east_m"] - p["east_m"], r["north_m"] - p["north_m"]), p) for p in people),
                   key=lambda t: t[0], default=(math.inf, None))
        if near[0] > match_m:
            v = "false"
        elif not near[1].get("victim", True):
            v = "responder"
        else:
            v = "duplicate"
        counts[v] += 1
        verdicts.append(v)
    errors = list(used_r.values())
    return {"victims_total": len(victims), "victims_found": len(used_r), "false_reports": counts["false"],
            "duplicate_reports": counts["duplicate"], "responder_reports": counts["responder"],
            "victim_position_error_m": float(np.mean(errors)) if errors else None, "verdicts": verdicts}


def waypoints_reached(trajectory_xy: np.ndarray, waypoints: list[tuple[float, float]], radius_m: float) -> int:
    """How many waypoints the true path reached in order: the k-th counts when the path comes within
    ``radius_m`` of it after the last waypoint that counted; one it passed too far from counts not,
    and the next are looked for from the same place on."""
    xy = np.asarray(trajectory_xy, dtype=float).reshape(-1, 2)
    start, reached = 0, 0
    for wx, wy in waypoints:
        near = np.nonzero(np.hypot(xy[start:, 0] - wx, xy[start:, 1] - wy) <= radius_m)[0]
        if near.size:
            start += int(near[0])
            reached += 1
    return reached


def waypoint_closest_m(trajectory_xy: np.ndarray, waypoints: list[tuple[float, float]]) -> list[float | None]:
    """How near (m) the true path came to each waypoint, anywhere along it (None: no path): the
    figure any reach radius can be read against (the robot judges by its own pose, ~1 m off)."""
    xy = np.asarray(trajectory_xy, dtype=float).reshape(-1, 2)
    if not len(xy):
        return [None] * len(waypoints)
    return [round(float(np.hypot(xy[:, 0] - wx, xy[:, 1] - wy).min()), 3) for wx, wy in waypoints]


def collision_episodes(events: list[dict], gap_s: float = 1.0) -> list[dict]:
    """The simulator's contact events (``time_s``, ``with``, ``index``) as collisions: contacts with
    one object that start again within ``gap_s`` of its last contact (a wheel bouncing on rubble,
    the robot pushing on a wall) are one collision; each keeps its first event and ``contacts``."""
    out: list[dict] = []
    last: dict[tuple, tuple[float, dict]] = {}
    for ev in sorted(events, key=lambda e: e["time_s"]):
        key = (ev["with"], ev.get("index"))
        prev = last.get(key)
        if prev is not None and ev["time_s"] - prev[0] <= gap_s:
            prev[1]["contacts"] += 1
            last[key] = (ev["time_s"], prev[1])
            continue
        ep = {**ev, "contacts": 1}
        out.append(ep)
        last[key] = (ev["time_s"], ep)
    return out
