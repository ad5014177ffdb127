"""A drive's victim map (``sarbot eval tracking --out DIR``): top-down, map frame (ENU at the
datum: x east, y north, metres), the robot's path, the people and the victim reports."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

VERDICT_STYLE = {"found": ("o", "tab:green"), "false": ("X", "tab:red"), "duplicate": ("o", "tab:orange"),
                 "responder": ("X", "tab:purple"), "victim not present": ("o", "tab:olive")}
KIND_MARK = {"prone": "v", "supine": "^", "curled": "s", "sitting": "P", "standing": "x"}


def _broken(path: list, jump_m: float = 1.5) -> tuple[list, list]:
    """x and y of a path with a gap wherever the robot moved more than ``jump_m`` between frames
    (carried to the next view, not driven), so no line crosses the map there."""
    xs, ys = [], []
    for i, (x, y) in enumerate(path):
        if i and abs(x - path[i - 1][0]) + abs(y - path[i - 1][1]) > jump_m:
            xs.append(float("nan"))
            ys.append(float("nan"))
        xs.append(x)
        ys.append(y)
    return xs, ys


def draw_drive_map(scored: dict, out: Path, match_m: float = 2.0) -> Path:
    """One drive's map from :func:`~sarbot.evaluation.tracking.score_drive`'s result: the true path
    (grey) and the pose the victims were placed with, each person (victims black, responders grey,
    a ``match_m`` circle around each victim present), each report coloured by its verdict."""
    fig, ax = plt.subplots(figsize=(7.5, 7.5), dpi=100)
    ax.plot(*_broken(scored["_true_path"]), "-", c="0.6", lw=2, label="robot, true path")
    if scored["_pose"] != "truth" and scored["_path"]:
        ax.plot(*_broken(scored["_path"]), "-", c="tab:blue", lw=1, label=f"robot, {scored['_pose']} pose")
    present = {v["person"]: v for v in scored["victims"]}
    for p in scored["_people"]:
        victim = p.get("victim", True)
        ax.scatter(p["east_m"], p["north_m"], marker=KIND_MARK.get(p.get("kind"), "o"), s=60,
                   c="k" if victim else "0.55", zorder=4)
        if p["id"] in present:
            found = present[p["id"]]["found"]
            ax.add_patch(plt.Circle((p["east_m"], p["north_m"]), match_m, fill=False, ls="-" if found else ":",
                                    ec="tab:green" if found else "tab:red", lw=1))
    for verdict, (marker, colour) in VERDICT_STYLE.items():
        rs = [r for r in scored["victim_reports"] if r["verdict"] == verdict]
        if rs:
            ax.scatter([r["east_m"] for r in rs], [r["north_m"] for r in rs], marker=marker, s=45, c=colour, zorder=5,
                       edgecolors="k", linewidths=0.5, label=f"report: {verdict} ({len(rs)})")
    for kind, marker in KIND_MARK.items():
        ax.scatter([], [], marker=marker, c="k" if kind != "standing" else "0.55", label=kind)
    ax.set_aspect("equal")
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title(f"{scored['dataset']}: {scored['victims_found']}/{scored['victims_present']} victims found, "
                 f"{scored['false_reports']} false reports (circles: {match_m:g} m)", fontsize=10)
    ax.legend(fontsize=7, loc="best", framealpha=0.8)
    ax.grid(alpha=0.3)
    from sarbot.victims.checks import atomic_path

    try:
        with atomic_path(out) as tmp:  # a temporary .png beside it, then a rename: no half a map
            fig.savefig(tmp, bbox_inches="tight", format="png")
    finally:
        plt.close(fig)
    return out
