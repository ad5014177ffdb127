"""The navigation state's size and write time for a map of 10 000 cells of evidence (a 25 m square of
0.25 m cells): `.venv/bin/python scripts/navigation_state_write_time.py [DIR]` (default: a temporary folder)."""

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from sarbot.navigation.progress import NavigationState, Progress, encode_cells

rng = np.random.default_rng(0)
cells = {(i, j): float(rng.integers(1, 13)) / 2 for i in range(-50, 50) for j in range(-50, 50)}
n, keys, vals = encode_cells(cells)
print(f"{n} cells encoded: {len(keys) + len(vals)} bytes")
with tempfile.TemporaryDirectory(dir=sys.argv[1] if len(sys.argv) > 1 else None) as d:
    st = NavigationState(Path(d) / "nav.db", {"robot": "robot"})
    st.begin([(50.8, 4.3)])
    times = []
    for _ in range(20):
        t = time.perf_counter()
        assert st.save(Progress([(50.8, 4.3)], 0, [], cells, 0.25)), st.error
        times.append(time.perf_counter() - t)
    st.close()
print(f"20 writes: median {1e3 * np.median(times):.1f} ms, max {1e3 * max(times):.1f} ms")
