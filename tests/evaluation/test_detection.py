"""Detection scoring with class maps: victims of unknown orientation, "don't care" boxes, bodies across the view, the curve."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from sarbot.evaluation.detection import draw_curve, evaluate
from sarbot.msgs import Detection
from sarbot.victims.data import ClassMap, DatasetSource
from sarbot.victims.formats import load_dataset


class Scripted:
    """A detector that returns, for the n-th image, the n-th list of detections."""

    def __init__(self, per_image: list[list[Detection]]):
        self.per_image, self.n = per_image, 0

    def detect(self, img, priors=None):
        self.n += 1
        return self.per_image[self.n - 1]


def _dataset(root: Path, labels: list[str]) -> Path:
    """Images 640 x 480 (no resizing in the evaluation), classes Fall-Action, Sit, Stand; ``labels`` per image."""
    (root / "images").mkdir(parents=True)
    (root / "labels").mkdir()
    (root / "classes.txt").write_text("Fall-Action\nSit\nStand\n")
    for i, text in enumerate(labels):
        cv2.imwrite(str(root / "images" / f"{i}.png"), np.zeros((480, 640, 3), np.uint8))
        (root / "labels" / f"{i}.txt").write_text(text)
    return root


def _yolo(c: int, x: int, y: int, w: int, h: int) -> str:
    return f"{c} {(x + w / 2) / 640} {(y + h / 2) / 480} {w / 640} {h / 480}\n"


@pytest.fixture
def real(tmp_path):
    """Image 0: a body lying across the view (Fall-Action, 200 x 60) and a sitting person; image 1: a fallen
    person taller than wide and a standing one; image 2: nobody."""
    root = _dataset(tmp_path / "real", [
        _yolo(0, 100, 200, 200, 60) + _yolo(1, 400, 100, 80, 160),
        _yolo(0, 100, 100, 90, 100) + _yolo(2, 400, 100, 60, 200),
        "",
    ])
    return load_dataset(DatasetSource(root, None, ClassMap.parse("Fall-Action=victim,Sit=ignore,Stand=standing")))


def test_a_victim_is_found_by_any_lying_kind_and_not_by_a_standing_box(real):
    dets = [[Detection("head-right", 100, 200, 200, 60, 0.9), Detection("standing", 400, 100, 80, 160, 0.8)],  # on the sitter: ignored
            [Detection("standing", 100, 100, 90, 100, 0.7), Detection("standing", 400, 100, 60, 200, 0.6)],
            [Detection("other-pose", 10, 10, 100, 40, 0.5)]]  # on nobody: a false positive
    r = evaluate(Scripted(dets), real)
    v = r["per_class"]["victim"]
    assert (v["ground_truth"], v["recall"], v["kind_right"]) == (2, 0.5, 0.5)  # the standing box on the fallen person finds nothing
    assert v["across"] == {"ground_truth": 1, "recall": 1.0}  # the 200 x 60 body, head-right found as a victim
    assert r["per_class"]["standing"]["recall"] == 1.0
    assert "ignore" not in r["per_class"] and r["ignored_boxes"] == 1
    assert r["fp_per_image"] == pytest.approx(1 / 3, abs=1e-4)  # the sitter's box is "don't care": only the box on nobody
    assert r["precision"] == pytest.approx(3 / 4, abs=1e-4)  # the standing box on the fallen person overlaps a person: not false


def test_only_the_bodies_across_the_view_can_count(real):
    """With ``only_across`` the fallen person taller than wide and the standing one are "don't care": a detection
    on them is neither found nor false; a box on nobody stays false."""
    dets = [[Detection("head-right", 100, 200, 200, 60, 0.9)],
            [Detection("other-pose", 100, 100, 90, 100, 0.7), Detection("standing", 400, 100, 60, 200, 0.6)],
            [Detection("other-pose", 10, 10, 100, 40, 0.5)]]
    r = evaluate(Scripted(dets), real, only_across=True)
    assert r["ground_truth"] == 1 and r["per_class"]["victim"]["recall"] == 1.0
    assert r["per_class"].get("standing", {"ground_truth": 0})["ground_truth"] == 0
    assert r["fp_per_image"] == pytest.approx(1 / 3, abs=1e-4) and r["precision"] == pytest.approx(1 / 2, abs=1e-4)
    r = evaluate(Scripted([[]] + dets[1:]), real, only_across=True)
    assert r["per_class"]["victim"]["recall"] == 0.0  # the body across the view is missed; the other fallen one does not count


def test_the_curve_ends_at_the_figures_as_configured(real):
    dets = [[Detection("head-left", 100, 200, 200, 60, 0.2)],
            [Detection("other-pose", 100, 100, 90, 100, 0.9), Detection("standing", 400, 100, 60, 200, 0.6)],
            [Detection("other-pose", 10, 10, 100, 40, 0.5), Detection("head-left", 300, 300, 100, 40, 0.95)]]
    r = evaluate(Scripted(dets), real)
    pr = r["_curve"]
    assert list(pr["threshold"]) == [0.95, 0.9, 0.6, 0.5, 0.2]
    assert pr["recall"][-1] == pytest.approx(r["recall"], abs=1e-4) and pr["fp_per_image"][-1] == pytest.approx(r["fp_per_image"], abs=1e-4)
    assert pr["precision"][-1] == pytest.approx(r["precision"], abs=1e-4)
    assert list(pr["recall"]) == pytest.approx([0, 1 / 3, 2 / 3, 2 / 3, 1])
    assert list(pr["fp_per_image"]) == pytest.approx([1 / 3, 1 / 3, 1 / 3, 2 / 3, 2 / 3])
    assert r["recall_at_fp_per_image"] == {"0.1": 0.0, "0.3": 0.0, "0.5": 0.6667}


def test_the_curve_as_a_picture(real, tmp_path):
    r = evaluate(Scripted([[Detection("head-left", 100, 200, 200, 60, 0.2)], [], []]), real)
    out = tmp_path / "pr.png"
    draw_curve(r["_curve"], out, "test", {"recall": r["recall"], "fp_per_image": r["fp_per_image"], "precision": r["precision"]})
    img = cv2.imread(str(out))
    assert img is not None and img.shape[1] > 500
    assert sorted(p.name for p in tmp_path.iterdir()) == ["pr.png", "real"]  # no temporary file left


def test_sim_classes_keep_their_rules(tmp_path):
    """A sim export's classes (no map): found by any kind, the kind only in kind_right, as the sim figures are quoted."""
    root = _dataset(tmp_path / "sim", [_yolo(0, 100, 200, 200, 60)])
    (root / "classes.txt").write_text("head-left\nhead-right\nother-pose\nstanding\n")
    r = evaluate(Scripted([[Detection("other-pose", 100, 200, 200, 60, 0.9)]]), load_dataset(root))
    assert r["per_class"]["head-left"]["recall"] == 1.0 and r["per_class"]["head-left"]["kind_right"] == 0.0
    assert set(r["per_class"]) == {"head-left", "head-right", "other-pose", "standing"}
