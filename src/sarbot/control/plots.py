"""Pictures of a demo run: the path plot and the heat maps of one tick (matplotlib, Agg backend)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sarbot.control.demo import DemoResult  # noqa: E402
from sarbot.control.grid import ActionGrid  # noqa: E402
from sarbot.control.scenes import Scene  # noqa: E402


def plot_path(res: DemoResult, scene: Scene, out: Path) -> Path:
    """Top-down map (x east, y north, metres): obstacles, cells seen, path, waypoints, last plan."""
    fig, ax = plt.subplots(figsize=(8, 7.5), dpi=100)
    if res.seen_cells is not None and len(res.seen_cells):
        ax.scatter(res.seen_cells[:, 0], res.seen_cells[:, 1], s=14, marker="s", c="#f4b6b6", label="cells seen (map)",
                   zorder=1)
    ax.scatter(scene.obstacles[:, 0], scene.obstacles[:, 1], s=3, c="k", label="obstacles", zorder=2)
    tr = res.trajectory
    sc = ax.scatter(tr[:, 0], tr[:, 1], c=np.arange(len(tr)) * 0.1, s=4, cmap="viridis", zorder=3)
    ax.plot(tr[:, 0], tr[:, 1], "-", c="#3b6", lw=0.8, zorder=3, label="robot path")
    fig.colorbar(sc, ax=ax, label="time (s)", shrink=0.8)
    if res.planned is not None:
        ax.plot(res.planned[:, 0], res.planned[:, 1], "--", c="tab:blue", lw=1.2, label="last A* plan", zorder=4)
    for i, (x, y) in enumerate(res.waypoints_xy):
        reached = i < res.waypoints_reached
        ax.add_patch(plt.Circle((x, y), res.reach_radius_m, fill=False, ls=":", ec="tab:green" if reached else "tab:red"))
        ax.plot(x, y, "*", ms=13, c="tab:green" if reached else "tab:red", zorder=5)
        ax.annotate(f"WP{i + 1}", (x, y), xytext=(6, 6), textcoords="offset points")
    x0, y0, yaw0 = scene.start
    ax.plot(x0, y0, "o", c="tab:orange", ms=8, label="start", zorder=5)
    ax.arrow(x0, y0, 0.8 * np.cos(yaw0), 0.8 * np.sin(yaw0), width=0.05, color="tab:orange", zorder=5)
    if res.snapshot is not None:
        sx, sy, _ = res.snapshot.pose
        ax.plot(sx, sy, "D", c="m", ms=7, label=f"heat-map tick (t={res.snapshot.t_s:.1f} s)", zorder=6)
    lam = "" if res.lam is None else f", λ={res.lam:g}"
    ax.set_title(f"{scene.name} — {res.strategy}{lam}: waypoints {res.waypoints_reached}/{res.waypoints_total}, "
                 f"collisions {res.collisions}, {res.path_length_m:.1f} m, {res.time_s:.1f} s", fontsize=10)
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=4, fontsize=8)
    fig.tight_layout()
    out = Path(out)
    fig.savefig(out)
    plt.close(fig)
    return out


def plot_heatmaps(res: DemoResult, grid: ActionGrid, out: Path) -> Path | None:
    """Each active behaviour's objective o_i(v, α) and the strategy's fused score at the snapshot tick.

    α runs from left (+) to right (−) so the picture's left is the robot's left; the
    picture shows |α| ≤ 100° unless the chosen or a preferred action lies further out.
    """
    snap = res.snapshot
    if snap is None or snap.result.objectives is None:
        return None
    r = snap.result
    maps = list(r.objectives.items())
    score = r.score
    s = (score - score.min()) / (np.ptp(score) or 1.0)
    panels = maps + [(f"fused: {r.strategy}", s)]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.8), dpi=100, squeeze=False)
    da = np.degrees(grid.alpha_step_rad) / 2
    dv = grid.v_max_mps / (grid.n_v - 1) / 2
    ext = [np.degrees(grid.alpha[0]) - da, np.degrees(grid.alpha[-1]) + da, -dv, grid.v_max_mps + dv]
    # show |α| ≤ 100° unless an action of interest lies further out (the camera sees ±33°)
    marks = [abs(np.degrees(r.alpha_rad))] + [abs(np.degrees(p[1])) for p in r.preferred.values() if p is not None]
    half = float(min(ext[1], max(100.0, max(marks) + 10.0)))
    for ax, (name, m) in zip(axes[0], panels):
        im = ax.imshow(m, origin="lower", extent=ext, aspect="auto", cmap="magma", vmin=0, vmax=1)
        ax.set_xlim(half, -half)  # robot's left on the picture's left
        ax.set_xlabel("α (deg, + = left)")
        ax.set_ylabel("v (m/s)")
        title = name if name.startswith("fused") else f"{name}  w={r.weights[name]:.2f}"
        ax.set_title(title, fontsize=10)
        ax.plot(np.degrees(r.alpha_rad), r.v_mps, "c+", ms=14, mew=2, label="chosen")
        pref = r.preferred.get(name)
        if pref is not None:
            ax.plot(np.degrees(pref[1]), pref[0], "wo", mfc="none", ms=10, mew=1.5, label="own best")
        fig.colorbar(im, ax=ax, shrink=0.85)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=8, facecolor="#bbbbbb")
    lam = "" if r.lam is None else f", λ={r.lam:g}"
    fig.suptitle(f"t = {snap.t_s:.1f} s: chosen v = {r.v_mps:.2f} m/s, α = {np.degrees(r.alpha_rad):.1f}° "
                 f"({r.strategy}{lam}); shares " + ", ".join(f"{k} {v:.2f}" for k, v in r.shares.items() if v),
                 fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    out = Path(out)
    fig.savefig(out)
    plt.close(fig)
    return out
