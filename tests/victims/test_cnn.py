import json

import cv2
import numpy as np
import pytest

from sarbot.victims.learned import cnn


def perfect_outputs(boxes, grid):
    """The outputs a perfect network would give for these boxes: the targets themselves."""
    heat, idx, size, off = cnn.make_targets(np.asarray(boxes, np.float32), grid)
    gw, gh = grid
    s = np.zeros((2, gh * gw), np.float32)
    o = np.zeros((2, gh * gw), np.float32)
    s[:, idx], o[:, idx] = size.T, off.T
    return heat, s.reshape(2, gh, gw), o.reshape(2, gh, gw)


def test_targets_decode_back_to_the_boxes_and_their_kinds():
    boxes = [(0, 40.0, 50.0, 120.0, 70.0), (1, 200.0, 150.0, 300.0, 181.0), (3, 10.0, 100.0, 22.0, 140.0)]
    heat, size, off = perfect_outputs(boxes, (80, 60))
    assert heat.shape == (4, 60, 80) and heat.max() == 1.0
    dets = cnn.decode(heat, size, off, scale=(2.0, 2.0), threshold=0.5, image_size=(640, 480))
    assert sorted(d.kind for d in dets) == ["head-left", "head-right", "standing"]
    for c, x0, y0, x1, y1 in boxes:
        d = next(d for d in dets if d.kind == cnn.KINDS[cnn.CLASSES[c]])
        assert d.box == pytest.approx((2 * x0, 2 * y0, 2 * (x1 - x0), 2 * (y1 - y0)), abs=1.0)  # input px -> image px
        assert d.score == pytest.approx(1.0)


def test_only_peaks_above_the_threshold_become_boxes_and_overlaps_keep_the_best():
    heat, size, off = perfect_outputs([(0, 40.0, 50.0, 120.0, 70.0)], (80, 60))
    assert cnn.decode(heat * 0.4, size, off, threshold=0.5) == []
    # the same body seen as head-left (1.0) and head-right (0.8): one box, the stronger kind
    heat[1] = heat[0] * 0.8
    dets = cnn.decode(heat, size, off, threshold=0.5)
    assert [(d.kind, round(d.score, 2)) for d in dets] == [("head-left", 1.0)]


def test_a_body_whose_heat_is_shared_between_poses_is_found_with_the_likeliest_kind():
    heat, size, off = perfect_outputs([(0, 40.0, 50.0, 120.0, 70.0)], (80, 60))
    h = heat[0].copy()
    heat[0], heat[1], heat[2] = 0.35 * h, 0.3 * h, 0.3 * h  # no pose alone passes 0.5
    dets = cnn.decode(heat, size, off, threshold=0.5)
    assert [d.kind for d in dets] == ["head-left"] and dets[0].score == pytest.approx(1 - 0.65 * 0.7 * 0.7, abs=1e-4)
    heat[3] = 0.45 * h  # a standing person's map is not combined with them
    assert [d.kind for d in cnn.decode(heat, size, off, threshold=0.5)] == ["head-left"]


def test_decode_names_wrong_output_shapes():
    with pytest.raises(ValueError, match=r"heat \(4, gh, gw\)"):
        cnn.decode(np.zeros((3, 60, 80), np.float32), np.zeros((2, 60, 80)), np.zeros((2, 60, 80)))


def test_a_mirrored_frame_swaps_head_left_and_head_right():
    rng = np.random.default_rng(1)
    img = np.zeros((240, 320, 3), np.uint8)
    boxes = np.array([[0, 10, 20, 90, 40], [2, 200, 100, 230, 150]], np.float32)
    for _ in range(40):
        out, b = cnn._augment(img, boxes, rng)
        if b[0, 0] == 1:  # flipped
            assert b[0, 1:].tolist() == [230, 20, 310, 40] and b[1, 0] == 2
            return
    pytest.fail("no flip in 40 draws")


def test_a_zoomed_frame_moves_its_boxes_with_it_and_drops_those_mostly_outside():
    img = np.zeros((240, 320, 3), np.uint8)
    img[100:120, 100:180] = 255
    boxes = np.array([[0, 100, 100, 180, 120], [3, 0, 0, 20, 40]], np.float32)
    for seed in range(100):
        out, b = cnn._augment(img, boxes, np.random.default_rng(seed), zoom=(1.5, 1.5))
        if b[:, 0].tolist() == [0.0] and 0 < b[0, 1] and b[0, 3] < 320:  # not flipped (else class 1), not cut
            break
    else:
        pytest.fail("no unflipped draw with the body inside")
    x0, y0, x1, y1 = b[0, 1:].round().astype(int)
    assert (x1 - x0, y1 - y0) == (120, 30)  # 80 x 20 zoomed 1.5 times
    bright = np.argwhere(out.max(axis=2) > 150)
    assert bright[:, 0].min() >= y0 - 1 and bright[:, 0].max() <= y1 and bright[:, 1].min() >= x0 - 1 and bright[:, 1].max() <= x1


def test_frames_are_read_by_class_name_and_unknown_classes_named(tmp_path):
    root = tmp_path / "ds"
    (root / "images").mkdir(parents=True)
    (root / "labels").mkdir()
    (root / "classes.txt").write_text("standing\nhead-left\n")  # another order than the sim's
    cv2.imwrite(str(root / "images" / "0.png"), np.zeros((480, 640, 3), np.uint8))
    (root / "labels" / "0.txt").write_text("1 0.5 0.5 0.25 0.05\n0 0.1 0.5 0.02 0.1\n")
    imgs, boxes = cnn.load_frames([root])
    assert imgs.shape == (1, 240, 320, 3)
    assert boxes[0][:, 0].tolist() == [0.0, 3.0]  # head-left, standing in CLASSES' order
    assert boxes[0][0, 1:] == pytest.approx([120, 114, 200, 126])
    (root / "classes.txt").write_text("dog\nhead-left\n")
    with pytest.raises(ValueError, match="'dog'"):
        cnn.load_frames([root])


def test_a_network_file_needs_its_description(tmp_path):
    (tmp_path / "n.onnx").write_bytes(b"")
    with pytest.raises(FileNotFoundError, match="n.json"):
        cnn.CnnDetector(tmp_path / "n.onnx")
    (tmp_path / "n.json").write_text(json.dumps({"format": 99, "input_size": [320, 240]}))
    with pytest.raises(ValueError, match="format 99"):
        cnn.CnnDetector(tmp_path / "n.onnx")
    (tmp_path / "n.json").write_text(json.dumps({"format": cnn.FORMAT, "input_size": list(cnn.INPUT_SIZE)}))
    (tmp_path / "n.onnx").write_bytes(b"not an onnx file")  # a corrupt model file is named, not a crash in the runtime
    with pytest.raises(ValueError, match="n.onnx: not a model ONNX Runtime can run"):
        cnn.CnnDetector(tmp_path / "n.onnx")


def _synthetic(n, rng):
    """Frames (240 x 320 RGB) with one or two bright bars (head-left: a red end on the left)."""
    imgs, boxes = [], []
    for _ in range(n):
        img = np.full((240, 320, 3), 90, np.uint8) + rng.integers(0, 20, (240, 320, 1), dtype=np.uint8)
        bs = []
        for _ in range(int(rng.integers(1, 3))):
            w = int(rng.integers(40, 100)); h = w // 4
            x, y = int(rng.integers(0, 320 - w)), int(rng.integers(0, 240 - h))
            img[y:y + h, x:x + w] = (40, 160, 230)
            img[y:y + h, x:x + h] = (230, 30, 30)
            bs.append((0, x, y, x + w, y + h))
        imgs.append(img)
        boxes.append(np.asarray(bs, np.float32))
    return np.stack(imgs), boxes


SETTINGS = dict(epochs=6, batch=16, lr=5e-3, width=8)


@pytest.fixture(scope="module")
def tiny_network(tmp_path_factory):
    """A width-8 network trained for 6 epochs on 48 synthetic frames: (path, training report, frames, boxes)."""
    pytest.importorskip("torch", reason="training needs the 'train' extra (PyTorch)")
    imgs, boxes = _synthetic(48, np.random.default_rng(0))
    out = tmp_path_factory.mktemp("net") / "n.onnx"
    return out, cnn.train(imgs, boxes, out, cnn.TrainSettings(**SETTINGS), log=None), imgs, boxes


def test_training_learns_and_onnx_runtime_runs_the_exported_network_as_pytorch_does(tiny_network):
    import torch

    out, rep, imgs, boxes = tiny_network
    hist = rep["history"]
    assert hist[-1]["heat"] < 0.5 * hist[0]["heat"]
    assert json.loads(out.with_suffix(".json").read_text())["classes"] == list(cnn.CLASSES)
    net = cnn.build_network(SETTINGS["width"])
    net.load_state_dict(torch.load(out.with_suffix(".onnx.ckpt.pt"), weights_only=False)["net"])
    net.eval()
    test_imgs, _ = _synthetic(1, np.random.default_rng(5))
    with torch.no_grad():
        ref = [t[0].numpy() for t in net(torch.from_numpy(test_imgs[0].transpose(2, 0, 1)[None].copy()).float() / 255)]
    det = cnn.CnnDetector(out, threshold=0.2)
    for a, b in zip(det.raw(cv2.cvtColor(test_imgs[0], cv2.COLOR_RGB2BGR)), ref):  # ONNX Runtime gives PyTorch's outputs
        assert np.abs(a - b).max() < 1e-3
    # a resumed run with the same settings starts after the last epoch: nothing changes
    assert cnn.train(imgs, boxes, out, cnn.TrainSettings(**SETTINGS), log=None)["history"] == hist
    with pytest.raises(ValueError, match="--restart"):  # other settings do not resume someone else's checkpoint
        cnn.train(imgs, boxes, out, cnn.TrainSettings(**{**SETTINGS, "lr": 1e-3}), log=None)

def test_cascades_add_only_the_people_the_network_did_not_see():
    from sarbot.msgs import Detection
    from sarbot.victims.detect.merge import not_seen_yet

    net = [Detection("head-left", 100, 100, 80, 16, 0.9)]
    cascade = [Detection("head-right", 104, 98, 76, 18, 3.0), Detection("head-left", 300, 200, 60, 12, 2.0)]
    assert not_seen_yet(cascade, net) == [cascade[1]]
    assert not_seen_yet(cascade, []) == cascade


def test_the_detect_command_runs_the_network_alone(tiny_network, tmp_path, capsys):
    from sarbot.cli import main

    out = tiny_network[0]
    imgs, _ = _synthetic(1, np.random.default_rng(7))
    img = cv2.resize(cv2.cvtColor(imgs[0], cv2.COLOR_RGB2BGR), (640, 480), interpolation=cv2.INTER_NEAREST)
    cv2.imwrite(str(tmp_path / "f.png"), img)
    (tmp_path / "c.yaml").write_text("victims:\n  network:\n    threshold: 0.05\n")
    assert main(["--config", str(tmp_path / "c.yaml"), "victims", "detect", str(tmp_path / "f.png"), "--network", str(out),
                 "--no-cascade", "--no-upper-body", "--out", str(tmp_path / "d.png"), "--json"]) == 0
    dets = json.loads(capsys.readouterr().out)["detections"]
    want = cnn.CnnDetector(out, threshold=0.05).detect(img)
    assert want and [(d["kind"], d["box"]) for d in dets] == [(d.kind, list(d.box)) for d in want]
    assert cv2.imread(str(tmp_path / "d.png")).shape == img.shape


def test_train_cnn_names_a_bad_zoom_before_reading_any_frame(tmp_path):
    pytest.importorskip("torch", reason="training needs the 'train' extra (PyTorch)")
    from sarbot.cli import main

    with pytest.raises(SystemExit, match=r"--zoom needs 0.25 <= LO <= HI <= 4, got \[2.0, 1.0\]"):
        main(["victims", "train-cnn", str(tmp_path / "no-such-dataset"), "--out", str(tmp_path / "n.onnx"), "--zoom", "2", "1"])


def test_train_cnn_writes_the_detector_thresholds_it_is_given_and_the_detector_reads_them(sim_frames, tmp_path, capsys):
    pytest.importorskip("torch", reason="training needs the 'train' extra (PyTorch)")
    from sarbot.cli import main
    from sarbot.config import load_config
    from sarbot.victims.detect import build_detector

    out = tmp_path / "n.onnx"
    args = ["victims", "train-cnn", str(sim_frames), "--out", str(out), "--epochs", "1", "--batch", "4", "--width", "4",
            "--threads", "1"]
    assert main(args + ["--threshold", "1.5"]) == 2  # named before any frame is read
    assert "--threshold must be in (0, 1), got 1.5" in capsys.readouterr().err
    assert main(args + ["--threshold", "0.65", "--track-threshold", "0.45"]) == 0
    meta = json.loads(out.with_suffix(".json").read_text())
    assert (meta["threshold"], meta["track_threshold"]) == (0.65, 0.45)
    (tmp_path / "c.yaml").write_text(f"victims:\n  network:\n    model: {out}\n")
    cfg = load_config(tmp_path / "c.yaml").victims
    assert build_detector(cfg, ["network"]).stage("network").threshold == 0.65
    assert build_detector(cfg, ["network"], tracking=True).stage("network").threshold == 0.45
