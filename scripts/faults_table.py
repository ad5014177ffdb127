"""The faults table of docs/faults.md: ``sarbot bench faults --out build/faults/sensors.json`` (the
sensor faults, one mission each) beside the rows the fault tests write (``pytest -m faults``:
``build/faults/rows/*.json``), as one markdown table on stdout.

    python scripts/faults_table.py [--sensors build/faults/sensors.json] [--rows build/faults/rows]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ORDER = ("link", "processes", "storage")
HEAD = ("| group | fault | injected | missions completed | reports lost | doubled | safe stop | recover | rerun by |\n"
        "|---|---|---:|---:|---:|---:|---|---|---|")


def sensor_rows(path: Path) -> list[str]:
    rows = json.loads(path.read_text())["rows"]
    base = next(r for r in rows if r["name"] == "baseline")
    out = []
    for r in rows:
        if r["name"] == "baseline":
            continue
        done = not r["node_errors"] and r["stopped_reason"] in ("time limit", "all waypoints done", "stuck")
        stop = (f"stopped after {r['stop_s']} s" if r["stop_s"] is not None
                else f"went on (≤ {r['max_speed_mps']} m/s)")
        rec = "-" if r["recover_s"] is None else f"{r['recover_s']} s"
        doubled = r["duplicate_reports"] - base["duplicate_reports"]
        out.append(f"| sensors | {r['name']} | {r['injected']} | {int(done)}/1 ({r['stopped_reason']}) | 0 | "
                   f"{max(doubled, 0)} | {stop} | {rec} | `sarbot bench faults` |")
    return out


def test_rows(folder: Path) -> list[str]:
    rows = [json.loads(p.read_text()) for p in sorted(folder.glob("*.json"))]
    rows.sort(key=lambda r: (ORDER.index(r["group"]) if r["group"] in ORDER else len(ORDER), r["fault"]))
    fmt = lambda v: "-" if v is None else str(v)
    done = lambda r: "-" if r["completed"] is None else f"{int(r['completed'])}/1"
    return [f"| {r['group']} | {r['fault']} | {r['injected']} | {done(r)} | {fmt(r['lost'])} | "
            f"{fmt(r['doubled'])} | {r['safe_stop']} | {r['recover']} | `pytest {r['test']}` |" for r in rows]


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sensors", type=Path, default=Path("build/faults/sensors.json"))
    p.add_argument("--rows", type=Path, default=Path("build/faults/rows"))
    a = p.parse_args()
    lines = [HEAD]
    if a.sensors.exists():
        lines += sensor_rows(a.sensors)
    else:
        print(f"faults_table: {a.sensors} not there (run sarbot bench faults --out {a.sensors}); sensor rows left out",
              file=sys.stderr)
    if a.rows.is_dir():
        lines += test_rows(a.rows)
    else:
        print(f"faults_table: {a.rows} not there (run pytest -m faults); test rows left out", file=sys.stderr)
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
