"""Shared test fixtures: where the shared real data lives, and a skip when it is absent."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("SARBOT_SHARED", REPO.parent / "shared"))
STEREO_DATA = SHARED / "data" / "stereo"
REAL_VALID = SHARED / "data" / "victims_real" / "fall_action_valid"


@pytest.fixture
def stereo_data() -> Path:
    """``../shared/data/stereo`` (or ``$SARBOT_SHARED/data/stereo``); skips when it is absent."""
    if not STEREO_DATA.is_dir():
        pytest.skip(f"shared stereo data not found at {STEREO_DATA} (set SARBOT_SHARED)")
    return STEREO_DATA


@pytest.fixture
def real_valid() -> Path:
    """``../shared/data/victims_real/fall_action_valid`` (real photos, licensed: never copied here); skips when absent."""
    if not REAL_VALID.is_dir():
        pytest.skip(f"real photos not found at {REAL_VALID} (set SARBOT_SHARED)")
    return REAL_VALID


@pytest.fixture(scope="session")
def synth_dataset(tmp_path_factory):
    from sarbot.victims.synthetic import make_yolo_dataset

    return make_yolo_dataset(tmp_path_factory.mktemp("victims") / "ds", n_images=24)


@pytest.fixture(scope="session")
def tiny_cascade_path(synth_dataset, tmp_path_factory):
    """A 3-stage 24 x 8 head-left cascade trained on the synthetic dataset."""
    from sarbot.victims.data import (
        PositiveSpec,
        backgrounds,
        positive_windows,
        read_yolo_dataset,
    )
    from sarbot.victims.cascade.train import TrainParams, train_cascade

    ds = read_yolo_dataset(synth_dataset)
    spec = PositiveSpec(tuple(ds.class_ids(["head-left"])), tuple(ds.class_ids(["head-right"])), jitter=4)
    pos, _ = positive_windows(ds, spec, (24, 8), np.random.default_rng(0))
    params = TrainParams(width=24, height=8, mode="ALL", stages=3, num_neg=150, features_per_stage=400,
                         max_weak_count=8, max_false_alarm=0.4, jobs=1)
    out = tmp_path_factory.mktemp("cascade") / "tiny.xml"
    train_cascade(pos, backgrounds(ds), params, out=out, log=None)
    return out


@pytest.fixture(scope="session")
def sim_frames(tmp_path_factory):
    """Frames of a short simulated drive past victims (field, seed 3, 320 x 240)."""
    import os

    os.environ.setdefault("MUJOCO_GL", "egl")
    from sarbot.cli import main

    out = tmp_path_factory.mktemp("drive") / "field_3"
    assert main(["sim", "export-victims", str(out), "--scenario", "field", "--seed", "3", "--frames", "12",
                 "--width", "320", "--height", "240"]) == 0
    return out
