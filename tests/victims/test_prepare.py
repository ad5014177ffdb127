"""``sarbot victims prepare``: one upright copy per frame of an augmented export, and the split by video."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from sarbot.cli import main
from sarbot.victims.prepare import base_name, frame_key, parse_holdout, turn_labels

STAND = (0, 0.25, 0.5, 0.15, 0.6)  # class 0 (Stand): a tall box


def _scene(seed: int, frame: int) -> np.ndarray:
    """A video's look (smooth random pattern of its own, colour), a little different in each frame."""
    rng = np.random.default_rng(seed)
    base = cv2.resize(rng.normal(0, 1, (6, 6, 3)).astype(np.float32), (96, 96), interpolation=cv2.INTER_CUBIC)
    noise = np.random.default_rng(seed * 100 + frame).normal(0, 0.05, base.shape).astype(np.float32)
    return np.clip(128 + 50 * (base + noise), 0, 255).astype(np.uint8)


def _write(root: Path, name: str, img: np.ndarray, rows) -> None:
    for d in ("images", "labels"):
        (root / d).mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(root / "images" / f"{name}.png"), img)
    (root / "labels" / f"{name}.txt").write_text("".join(f"{c} {a} {b} {w} {h}\n" for c, a, b, w, h in rows))
    (root / "classes.txt").write_text("Stand\n")


@pytest.fixture
def export(tmp_path):
    """Video A (frames 1-3, seed 1) and B (10-12, seed 2) in training, three copies each: turned a quarter turn
    clockwise, grey, upright; frame 3 has no upright copy (turned back by its likeness to the validation
    frame 4 of its video; boxes alone cannot tell a quarter turn from three). Validation: frame 4 of A, frame 20 of a video C (seed 3)."""
    train, valid = tmp_path / "train", tmp_path / "valid"
    for seed, frames in ((1, (1, 2, 3)), (2, (10, 11, 12))):
        for f in frames:
            up = _scene(seed, f)
            cw = np.rot90(up, -1)  # a quarter turn clockwise: one turn counter-clockwise puts it back
            _write(train, f"vid_{f}_png.rf.a{f}", cw, turn_labels([STAND], 3))
            if f != 3:
                _write(train, f"vid_{f}_png.rf.b{f}", cv2.cvtColor(cv2.cvtColor(up, cv2.COLOR_BGR2GRAY), cv2.COLOR_GRAY2BGR), [STAND])
                _write(train, f"vid_{f}_png.rf.c{f}", up, [STAND])
            else:
                _write(train, f"vid_{f}_png.rf.c{f}", np.rot90(up, 2), turn_labels([STAND], 2))
    _write(valid, "vid_4_png.rf.v4", _scene(1, 4), [STAND])
    _write(valid, "vid_20_png.rf.v20", _scene(3, 20), [STAND])
    return train, valid


def test_names_give_frames_and_videos():
    assert base_name("frame_1008_jpg.rf.2bbfd08b.jpg") == "frame_1008_jpg"
    assert frame_key("frame_1008_jpg") == ("frame", 1008)
    assert frame_key("not-fallen012_jpg") == ("not-fallen", 12)
    assert frame_key("rgb_0074_png") == ("rgb", 74)
    assert frame_key("photo") is None


def test_turned_labels_follow_the_image():
    img = np.zeros((40, 80), np.uint8)
    img[5:15, 50:70] = 255  # a box x 50..70, y 5..15 of an 80 x 40 image
    (c, cx, cy, w, h), = turn_labels([(0, 60 / 80, 10 / 40, 20 / 80, 10 / 40)], 1)
    t = np.rot90(img)
    ys, xs = np.nonzero(t)
    H, W = t.shape
    assert (cx, cy, w, h) == pytest.approx(((xs.min() + xs.max() + 1) / 2 / W, (ys.min() + ys.max() + 1) / 2 / H,
                                           (xs.max() + 1 - xs.min()) / W, (ys.max() + 1 - ys.min()) / H))


def test_one_upright_copy_per_frame_and_the_split(export, tmp_path, capsys):
    train, valid = export
    out = tmp_path / "out"
    assert main(["victims", "prepare", str(train), "--valid", str(valid), "--upright-classes", "Stand", "--out", str(out), "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert (r["frames"], r["train_frames"], r["upright"], r["turned_back"]) == (6, 6, 5, 1)
    kept = sorted(p.name for p in (out / "train" / "images").iterdir())
    assert kept == sorted([f"vid_{f}_png.rf.c{f}.png" for f in (1, 2, 10, 11, 12)] + ["vid_3_png.rf.a3.png"])  # colour, upright
    back = cv2.imread(str(out / "train" / "images" / "vid_3_png.rf.a3.png"))
    assert np.array_equal(back, _scene(1, 3))  # turned back exactly (PNG)
    rows = (out / "train" / "labels" / "vid_3_png.rf.a3.txt").read_text().split()
    assert [float(v) for v in rows] == pytest.approx(list(STAND))
    split = json.loads((out / "split.json").read_text())
    assert [v["video"] for v in split["video_list"]] == ["vid:1-4", "vid:10-12", "vid:20-20"]
    assert split["valid_shared_images"] == ["vid_4_png.rf.v4.png"] and split["valid_heldout_images"] == ["vid_20_png.rf.v20.png"]
    assert sorted(p.name for p in (out / "valid-heldout" / "images").iterdir()) == ["vid_20_png.rf.v20.png"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out", "train", "valid"]  # nothing half-written beside it


def test_held_out_videos_leave_training(export, tmp_path, capsys):
    train, valid = export
    out = tmp_path / "out"
    assert main(["victims", "prepare", str(train), "--valid", str(valid), "--out", str(out), "--holdout", "vid:2", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["held_out_videos"] == ["vid:1-4"] and r["train_frames"] == 3 and r["train_frames_held_out"] == 3
    assert (r["valid_shared"], r["valid_heldout"]) == (0, 2)


def test_split_off_videos_go_to_train_val_whole(export, tmp_path, capsys):
    train, valid = export
    out = tmp_path / "out"
    assert main(["victims", "prepare", str(train), "--valid", str(valid), "--out", str(out), "--split-off", "vid:11",
                 "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["split_off_videos"] == ["vid:10-12"] and r["train_frames"] == 3 and r["train_val_frames"] == 3
    assert sorted(p.name for p in (out / "train-val" / "images").iterdir()) == [f"vid_{f}_png.rf.c{f}.png" for f in (10, 11, 12)]
    assert sorted(p.name for p in (out / "train" / "images").iterdir()) == ["vid_1_png.rf.c1.png", "vid_2_png.rf.c2.png",
                                                                          "vid_3_png.rf.a3.png"]
    assert (r["valid_shared"], r["valid_heldout"]) == (1, 1)  # video A still trains
    split = json.loads((out / "split.json").read_text())
    assert [v["split_off"] for v in split["video_list"]] == [False, True, False]
    assert main(["victims", "prepare", str(train), "--out", str(tmp_path / "o2"), "--split-off", "cam:1"]) == 2
    assert "--split-off: no video family 'cam'" in capsys.readouterr().err


@pytest.mark.parametrize("argv, expect", [
    (["--holdout", "vid"], "--holdout: 'vid'; expected FAMILY:FIRST-LAST"),
    (["--split-off", "vid:5-2"], "--split-off: 'vid:5-2' ends before it starts"),
    (["--holdout", "vid:9-3"], "ends before it starts"),
    (["--holdout", "cam:1-3"], "--holdout: no video family 'cam'"),
    (["--upright-classes", "Sit"], "--upright-classes: class 'Sit' is not in"),
])
def test_bad_flags_are_one_line(export, tmp_path, capsys, argv, expect):
    train, valid = export
    assert main(["victims", "prepare", str(train), "--valid", str(valid), "--out", str(tmp_path / "out"), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert expect in err and "\n" not in err and not (tmp_path / "out").exists()


def test_an_existing_out_is_kept_without_overwrite(export, tmp_path, capsys):
    train, _ = export
    out = tmp_path / "out"
    out.mkdir()
    (out / "mine.txt").write_text("keep")
    assert main(["victims", "prepare", str(train), "--out", str(out)]) == 2
    assert "already exists" in capsys.readouterr().err and (out / "mine.txt").read_text() == "keep"
    assert main(["victims", "prepare", str(train), "--out", str(out), "--overwrite"]) == 0
    assert not (out / "mine.txt").exists() and (out / "train" / "images").is_dir()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out", "train", "valid"]


def test_parse_holdout():
    assert dict(parse_holdout("frame:1000-1499, rgb:7")) == {"frame": [(1000, 1499)], "rgb": [(7, 7)]}
