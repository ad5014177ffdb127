#!/usr/bin/env python3
"""How far the simulated base moves after a zero command, at random places of a site (docs/robot.md, the link).

At ``--places`` random places (x, y in ±20 m, any heading) of ``--scenario`` seed ``--seed``: stand 1 s,
then for each of (0.7 m/s, −1.57 rad), (0.7, 1.57), (1.0, 0) and (−0.5, 0) drive 2 s and stop; prints
the largest distances moved from 0.5 s to 2 s after the stop (with the contacts so far: a place set
down on an obstacle or a person shows them) and the median braking distance of the first 0.5 s.
``.venv/bin/python scripts/brake_scan.py [--places 60]``
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from sarbot.sim.world import Simulator

COMMANDS = ((0.7, -1.57), (0.7, 1.57), (1.0, 0.0), (-0.5, 0.0))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="field")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--places", type=int, default=60)
    args = ap.parse_args()
    sim = Simulator(args.scenario, None, 64, 48).reset(args.seed)
    rng = np.random.default_rng(1)
    rows = []
    for k in range(args.places):
        x, y, yaw = rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-math.pi, math.pi)
        try:
            sim.place_robot(x, y, yaw)
        except ValueError:
            continue
        sim.step(0.0, 0.0, 1.0)
        for v, a in COMMANDS:
            sim.step(v, a, 2.0)
            p0 = sim.pose()
            sim.step(0.0, 0.0, 0.5)
            p1 = sim.pose()
            sim.step(0.0, 0.0, 1.5)
            p2 = sim.pose()
            rows.append((math.hypot(p2[0] - p1[0], p2[1] - p1[1]), math.hypot(p1[0] - p0[0], p1[1] - p0[1]),
                         k, (round(x, 2), round(y, 2), round(yaw, 2)), (v, a), len(sim.collisions)))
    rows.sort(key=lambda r: -r[0])
    print("moved 0.5-2 s after the stop (m) | braking 0-0.5 s (m) | place | command | contacts so far")
    for r in rows[:8]:
        print(f"{r[0]:.3f} | {r[1]:.3f} | #{r[2]} {r[3]} | {r[4]} | {r[5]}")
    print(f"median braking distance {np.median([r[1] for r in rows]):.3f} m over {len(rows)} stops")


if __name__ == "__main__":
    main()
