"""``sarbot bench sim``: render time per stereo pair and the physics real-time factor."""

from __future__ import annotations

import math
import time

import numpy as np

from sarbot.config import Config

SIZES = ((320, 240), (640, 480))


def bench_sim(scenario: str, seed: int, config: Config | None = None, repeats: int = 10, seconds: float = 10.0) -> dict:
    """Median render time per stereo pair at 320×240 and 640×480, ground-truth time, physics real-time factor.

    ``stereo_ms_WxH`` times :meth:`~sarbot.sim.world.Simulator.render_stereo` (after one
    warm-up pair), ``truth_ms_WxH`` :func:`~sarbot.sim.truth.frame_truth`, each the median
    of ``repeats``; ``physics_real_time_factor`` is simulated over wall time for
    ``seconds`` of noisy driving (seeded) without rendering.
    """
    from sarbot.sim.truth import frame_truth
    from sarbot.sim.world import Simulator

    if not (isinstance(repeats, int) and repeats > 0 and math.isfinite(seconds) and seconds > 0):
        raise ValueError(f"repeats and seconds must be positive (finite), got repeats {repeats!r}, seconds {seconds!r}")
    res: dict = {"scenario": scenario, "seed": seed}
    for w, h in SIZES:
        with Simulator(scenario, config, w, h).reset(seed=seed) as sim:
            sim.render_stereo()
            ts, tt = [], []
            for _ in range(repeats):
                t0 = time.perf_counter()
                sim.render_stereo()
                t1 = time.perf_counter()
                frame_truth(sim)
                ts.append(t1 - t0)
                tt.append(time.perf_counter() - t1)
            res[f"stereo_ms_{w}x{h}"] = round(1000 * float(np.median(ts)), 1)
            res[f"truth_ms_{w}x{h}"] = round(1000 * float(np.median(tt)), 1)
            res["geoms"] = int(sim.model.ngeom)
    with Simulator(scenario, config).reset(seed=seed) as sim:
        rng = np.random.default_rng(0)
        n = int(round(seconds / sim.sim_cfg.control_period_s))
        t0 = time.perf_counter()
        for _ in range(n):
            sim.step(0.8 + rng.normal(0, 0.1), rng.normal(0, 0.3))
        wall = time.perf_counter() - t0
        res["physics_real_time_factor"] = round(sim.time_s / wall, 1)
        res["mujoco_warnings"] = sim.warnings()
    return res
