"""Shared test fixtures: where the shared real data lives, and a skip when it is absent."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("SARBOT_SHARED", REPO.parent / "shared"))
STEREO_DATA = SHARED / "data" / "stereo"


@pytest.fixture
def stereo_data() -> Path:
    """``../shared/data/stereo`` (or ``$SARBOT_SHARED/data/stereo``); skips when it is absent."""
    if not STEREO_DATA.is_dir():
        pytest.skip(f"shared stereo data not found at {STEREO_DATA} (set SARBOT_SHARED)")
    return STEREO_DATA
