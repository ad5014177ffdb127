"""``sarbot bench missions``: one headless mission per scenario × seed × strategy × λ, one row each."""

from __future__ import annotations

import itertools
import sys

from sarbot.config import Config
from sarbot.mission.runner import MissionSpec, run_mission

COLUMNS = ("scenario", "seed", "strategy", "lambda", "resolution", "waypoints_reached", "waypoints_total",
           "collisions_obstacle", "collisions_person", "victims_found", "victims_total", "false_reports",
           "victim_position_error_m", "pose_error_m", "path_length_m", "sim_time_s", "wall_time_s",
           "real_time_factor", "stopped_reason")


def mission_name(scenario: str, seed: int, strategy: str | None, lam: float | None, resolution) -> str:
    """File stem of one mission's report and map in ``--out``."""
    res = "default" if resolution is None else f"{resolution[0]}x{resolution[1]}"
    return f"{scenario}-{seed}-{strategy or 'default'}-{'default' if lam is None else f'{lam:g}'}-{res}"


def run_missions_table(scenarios, seeds, strategies, lambdas=(None,), resolution=None, time_limit_s=None,
                       cfg: Config | None = None, builder=None, log=None, out_dir=None) -> list[dict]:
    """The rows (each a mission's report without its per-report and per-collision lists), in the order
    scenario, seed, strategy, λ. ``strategies`` entries may be None (the config's); a strategy that
    has no λ runs once per scenario and seed, not once per λ. With ``out_dir`` each mission's full
    report (JSON) and map (PNG) are written there as it ends, and a mission whose report is already
    there (same config, time limit and resolution) is read instead of run again: a long table resumes."""
    import json
    from pathlib import Path

    from sarbot.control.fusion import STRATEGIES

    cfg = cfg or Config()
    rows = []
    combos = []
    unknown = [s for s in strategies if s is not None and s not in STRATEGIES]
    if unknown:  # before hours of missions, not after
        raise ValueError(f"unknown fusion strategy {unknown[0]!r}; expected one of {', '.join(sorted(STRATEGIES))}")
    for scn, seed, strat, lam in itertools.product(scenarios, seeds, strategies, lambdas):
        if not STRATEGIES[strat or cfg.control.fusion.strategy].uses_lambda:
            lam = None
        if (scn, seed, strat, lam) not in combos:
            combos.append((scn, seed, strat, lam))
    out = None if out_dir is None else Path(out_dir)
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
    stamp = {"config": cfg.model_dump(mode="json", by_alias=True), "time_limit_s": time_limit_s}
    for k, (scn, seed, strat, lam) in enumerate(combos, 1):
        spec = MissionSpec(scn, int(seed), strat, lam, resolution, time_limit_s)
        head = f"mission {k}/{len(combos)}: {scn} seed {seed} {strat or 'default'}" + ("" if lam is None else f" lambda {lam:g}")
        name = mission_name(scn, int(seed), strat, lam, resolution)
        report_path, map_path = (None, None) if out is None else (out / f"{name}.json", out / f"{name}.png")
        rep = None
        if report_path is not None and report_path.exists():
            try:
                old = json.loads(report_path.read_text())
                rep = old["report"] if old.get("run") == stamp else None
            except (ValueError, KeyError, TypeError):
                rep = None
            if rep is not None:
                print(f"{head}: already in {report_path}", file=log or sys.stderr, flush=True)
        if rep is None:
            print(head, file=log or sys.stderr, flush=True)
            kw = {} if builder is None else {"builder": builder}
            rep = run_mission(spec, cfg, log=log, map_path=map_path, **kw).report()
            if report_path is not None:
                tmp = out / f"{name}.json.part"
                tmp.write_text(json.dumps({"run": stamp, "report": rep}, indent=1))
                tmp.replace(report_path)  # never a half-written report
        rows.append({k2: v for k2, v in rep.items() if k2 not in ("victim_reports", "collisions", "messages")})
    return rows


def summarize(rows: list[dict]) -> list[dict]:
    """One line per strategy, λ and resolution over its missions: sums of the counts (waypoints reached
    by the true path and by the robot's own pose, collisions, victims found, false reports), their
    rates, the mean victim position error (over the missions that have one, weighted by victims found),
    the mean wall time per mission and the real-time factor of the whole (simulated / wall time)."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault((r.get("strategy"), r.get("lambda"), r.get("resolution")), []).append(r)
    out = []
    for (strat, lam, res), rs in groups.items():
        tot = lambda k: sum(int(r.get(k) or 0) for r in rs)  # noqa: E731
        wp, wpt, vf, vt = tot("waypoints_reached"), tot("waypoints_total"), tot("victims_found"), tot("victims_total")
        errs = [(r["victim_position_error_m"], r["victims_found"]) for r in rs
                if r.get("victim_position_error_m") is not None and r.get("victims_found")]
        sim, wall = sum(float(r.get("sim_time_s") or 0) for r in rs), sum(float(r.get("wall_time_s") or 0) for r in rs)
        out.append({
            "strategy": strat, "lambda": lam, "resolution": res, "missions": len(rs),
            "waypoints_reached": wp, "waypoints_total": wpt, "waypoints_rate": round(wp / wpt, 3) if wpt else None,
            "waypoints_reached_robot": tot("waypoints_reached_robot"),
            "waypoints_robot_rate": round(tot("waypoints_reached_robot") / wpt, 3) if wpt else None,
            "collisions_person": tot("collisions_person"), "collisions_obstacle": tot("collisions_obstacle"),
            "victims_found": vf, "victims_total": vt, "victims_rate": round(vf / vt, 3) if vt else None,
            "false_reports": tot("false_reports"),
            "victim_position_error_m": round(sum(e * n for e, n in errs) / sum(n for _, n in errs), 3) if errs else None,
            "wall_time_per_mission_s": round(wall / len(rs), 1),
            "real_time_factor": round(sim / wall, 3) if wall > 0 else None,
            "completed": sum(r.get("stopped_reason") == "all waypoints done" for r in rs),
        })
    return out


SUMMARY_COLUMNS = ("strategy", "lambda", "resolution", "missions", "waypoints_reached", "waypoints_total",
                   "waypoints_rate", "waypoints_reached_robot", "waypoints_robot_rate", "collisions_person",
                   "collisions_obstacle", "victims_found", "victims_total", "false_reports",
                   "victim_position_error_m", "wall_time_per_mission_s", "real_time_factor")


def format_table(rows: list[dict], columns: tuple[str, ...] = COLUMNS) -> str:
    """A plain-text table of the main columns."""
    def cell(v):
        if v is None:
            return "-"
        return f"{v:.3g}" if isinstance(v, float) else str(v)

    cols = [c for c in columns if any(c in r for r in rows)]
    table = [cols] + [[cell(r.get(c)) for c in cols] for r in rows]
    widths = [max(len(row[i]) for row in table) for i in range(len(cols))]
    return "\n".join("  ".join(v.ljust(w) for v, w in zip(row, widths)).rstrip() for row in table)
