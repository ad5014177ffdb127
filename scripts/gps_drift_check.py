"""The GPS drift check on simulated drives without rendering: false alarms and detection.

The localization node (the mission's, with the config's ``navigation.localization``) is fed the
simulator's own sensor models, a GpsReceiver (white noise and the wandering bias), WheelOdometry
and the compass's noise, along a random drive (0-1.2 m/s, turns, stops: 25 Hz), and, with
``--drift``, the fault injector's ``gps_drift`` from ``--at`` for ``--duration`` s. Per seed:
whether the drift check ever fired, when it first fired after the drift began, and the pose's
largest error (m) from the drift's start to the drive's end, with the check and without it.

    PYTHONPATH=src python scripts/gps_drift_check.py --seeds 0-49 [--drift 0.2] [--json]
"""

from __future__ import annotations

import argparse
import json
import math
import sys

import numpy as np

from sarbot import msgs
from sarbot.config import NavigationConfig, SimConfig
from sarbot.navigation.geodesy import LocalFrame
from sarbot.navigation.localization import antenna_offset
from sarbot.nodes.base import Inbox
from sarbot.nodes.faults import Fault, FaultInjector, FaultPlan
from sarbot.nodes.localization import LocalizationNode
from sarbot.sim.gps import GpsReceiver, format_gga
from sarbot.sim.odometry import WheelOdometry

DT_NS = 40_000_000  # 25 Hz: odometry and the node's step; compass every 4th, GPS every 5th tick


def drive(seed: int, rate: float, at_s: float, duration_s: float, total_s: float, check: bool,
          overrides: dict | None = None) -> dict:
    rng = np.random.default_rng(seed)
    sim_cfg, nav = SimConfig(), NavigationConfig()
    loc = {**(overrides or {}), **({} if check else {"drift_window_s": 0.0})}
    nav = NavigationConfig.model_validate({**nav.model_dump(), "localization": {**nav.localization.model_dump(), **loc}})
    frame = LocalFrame.from_config(nav)
    gps, odo = GpsReceiver(frame, rng, sim_cfg), WheelOdometry(rng, sim_cfg)
    node = LocalizationNode(nav)
    faults = [Fault("gps_drift", at_s, duration_s, {"rate_mps": rate, "bearing_deg": float(rng.uniform(0, 360))})] if rate else []
    inject = FaultInjector(FaultPlan(tuple(faults)))
    ratio = [0.0]  # the largest gap / allowed seen before the drift (how close normal driving comes)
    if node.check is not None:
        fix = node.check.fix

        def watched(stamp_ns, e, n):
            verdict = fix(stamp_ns, e, n)
            if verdict is not None and stamp_ns / 1e9 < at_s:
                ratio[0] = max(ratio[0], verdict[0] / verdict[1])
            return verdict
        node.check.fix = watched
    x = y = 0.0
    yaw = float(rng.uniform(-math.pi, math.pi))
    v = w = 0.0
    first_s, worst, fired = None, 0.0, False
    for i in range(int(total_s * 1e9 / DT_NS)):
        now = i * DT_NS
        t = now / 1e9
        if i % 50 == 0:  # a new leg every 2 s: speed, turn rate, now and then a stop
            v = 0.0 if rng.random() < 0.15 else float(rng.uniform(0.3, 1.2))
            w = float(rng.normal(0.0, 0.4))
        x, y, yaw = x + v * math.cos(yaw) * 0.04, y + v * math.sin(yaw) * 0.04, yaw + w * 0.04
        ox, oy, oyaw = odo.update(x, y, yaw)
        out = [("sensors/odometry", msgs.Odometry(x_m=ox, y_m=oy, yaw_rad=oyaw, stamp_ns=now))]
        if i % 4 == 0:
            h = yaw + float(rng.normal(0, sim_cfg.heading_sigma_rad))
            out.append(("sensors/compass", msgs.Heading(yaw_rad=math.atan2(math.sin(h), math.cos(h)), stamp_ns=now)))
        if i % 5 == 0:
            ae, an = antenna_offset(nav.localization.gps_antenna_m, yaw)
            out.append(("sensors/nmea", msgs.NmeaSentence(text=format_gga(gps.fix(now, x + ae, y + an, 0.0, v, yaw)), stamp_ns=now)))
        inbox = Inbox(node.subscribes)
        for topic, m in inject(now, out):
            inbox.put(topic, m)
        (_, pose), = node.step(now, inbox) or [(None, None)]
        if "drifting" in node.degraded:
            fired = True
            if first_s is None and rate and t >= at_s:
                first_s = t - at_s
        if pose is not None and t >= at_s:
            worst = max(worst, math.hypot(pose.x_m - x, pose.y_m - y))
    return {"seed": seed, "fired": fired, "detected_after_s": first_s, "pose_err_max_m": round(worst, 2),
            "restarts": node.filter.rejected.get("restarts", 0),
            "gap_ratio_before_max": round(ratio[0], 2)}


def seeds(text: str) -> list[int]:
    a, _, b = text.partition("-")
    return list(range(int(a), int(b or a) + 1))


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=seeds, default=seeds("0-19"))
    p.add_argument("--drift", type=float, default=0.0, help="drift rate in m/s (0: none)")
    p.add_argument("--at", type=float, default=60.0)
    p.add_argument("--duration", type=float, default=30.0)
    p.add_argument("--total", type=float, default=180.0)
    p.add_argument("--set", nargs="*", default=[], metavar="KEY=VALUE",
                   help="navigation.localization values to try, e.g. drift_threshold_m=3")
    p.add_argument("--json", action="store_true")
    a = p.parse_args()
    overrides = {k: float(v) for k, _, v in (kv.partition("=") for kv in a.set)}
    rows = []
    for k, s in enumerate(a.seeds):
        on = drive(s, a.drift, a.at, a.duration, a.total, True, overrides)
        off = drive(s, a.drift, a.at, a.duration, a.total, False, overrides) if a.drift else {}
        rows.append({**on, "pose_err_max_m_without_check": off.get("pose_err_max_m"), "restarts_without_check": off.get("restarts")})
        print(f"seed {s} ({k + 1}/{len(a.seeds)}): {rows[-1]}", file=sys.stderr)
    det = [r["detected_after_s"] for r in rows if r["detected_after_s"] is not None]
    summary = {"drift_mps": a.drift, "seeds": f"{a.seeds[0]}-{a.seeds[-1]}", "drives": len(rows),
               "fired": sum(r["fired"] for r in rows),
               "detected": len(det), "detected_after_s_median": float(np.median(det)) if det else None,
               "detected_after_s_max": max(det) if det else None,
               "gap_ratio_before_max": max(r["gap_ratio_before_max"] for r in rows),
               "pose_err_max_m_median": float(np.median([r["pose_err_max_m"] for r in rows])),
               "pose_err_max_m_median_without_check": (float(np.median([r["pose_err_max_m_without_check"] for r in rows]))
                                                       if a.drift else None)}
    print(json.dumps({"summary": summary, "rows": rows} if a.json else summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
