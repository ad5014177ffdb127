"""Rows of the faults table (docs/faults.md, "The table"): each fault test (``pytest -m faults``) writes
what it measured to ``build/faults/rows/NAME.json`` before it asserts, so a failing run leaves its
figures too; ``scripts/faults_table.py`` puts them beside ``sarbot bench faults``' rows."""

from __future__ import annotations

import json
from pathlib import Path

ROWS = Path(__file__).resolve().parents[1] / "build" / "faults" / "rows"


def record(name: str, *, group: str, fault: str, injected: int, completed: bool | None, lost: int | None, doubled: int | None,
           safe_stop: str, recover: str, test: str) -> None:
    """One row: ``injected`` times the fault was made, whether the mission ``completed`` (ran to its end
    with no node failing; None: the test runs no whole mission), victim reports ``lost`` and ``doubled`` (None: the test has no reports),
    what the robot did to be safe (``safe_stop``) and how it came back (``recover``), as text with units."""
    ROWS.mkdir(parents=True, exist_ok=True)
    row = {"group": group, "fault": fault, "injected": int(injected), "completed": None if completed is None else bool(completed), "lost": lost,
           "doubled": doubled, "safe_stop": safe_stop, "recover": recover, "test": test}
    tmp = ROWS / f"{name}.json.part"
    tmp.write_text(json.dumps(row, indent=1) + "\n")
    tmp.replace(ROWS / f"{name}.json")
