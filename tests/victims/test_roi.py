"""The network's second stage (victims.roi): crops, labels, training, the exported head in OpenCV."""

import json

import cv2
import numpy as np
import pytest

from sarbot.msgs import Detection
from sarbot.victims.learned import roi


def test_crops_are_centred_on_the_box_with_room_for_a_loosely_placed_body():
    r = roi.crop_rects(np.array([[100, 200, 60, 12], [0, 0, 10, 10], [50, 50, 20, 40]]))
    np.testing.assert_allclose(r[0], [130 - 54, 206 - 27, 108, 54])  # 1.8 x the width, the crop's aspect
    assert r[1, 2] == roi.MIN_CROP_W  # a tiny box still shows its surroundings
    assert r[2, 2] == pytest.approx(1.8 * 2 * 40)  # a high box: the crop is twice as wide as its height allows
    np.testing.assert_allclose(r[:, 2] / r[:, 3], roi.CROP[0] / roi.CROP[1])


def test_encode_and_decode_are_inverse_and_in_crop_units():
    boxes = np.array([[100.0, 200, 60, 12], [5, 7, 30, 20]])
    rects = roi.crop_rects(boxes + [[3, -2, 10, 4], [0, 0, 0, 0]])
    c = roi.encode(boxes, rects)
    assert np.all((c > 0) & (c < 1))  # inside their crops
    np.testing.assert_allclose(roi.decode(c, rects), boxes)
    # a head predicting x1 < x0 gives an empty box, not a negative width
    assert roi.decode(np.array([[0.6, 0.4, 0.5, 0.6]]), rects[:1])[0, 2] == 0


def test_a_crop_shows_the_image_there_and_grey_outside_it():
    img = np.zeros((480, 640, 3), np.uint8)
    img[200:212, 100:160] = (0, 0, 255)  # a red bar
    x = roi.crops(img, roi.crop_rects(np.array([[100, 200, 60, 12], [-30, -30, 40, 20]])))
    assert x.shape == (2, roi.CROP[1], roi.CROP[0], 3)
    h, w = roi.CROP[1], roi.CROP[0]
    assert tuple(x[0, h // 2, w // 2]) == (0, 0, 255)  # the bar at the crop's centre
    assert tuple(x[0, 2, 2]) == (0, 0, 0)  # the dark image around it
    assert tuple(x[1, 1, 1]) == (roi.GREY,) * 3  # outside the frame
    big = roi.crops(img, roi.crop_rects(np.array([[0, 100, 600, 120]])))  # shrinking 10x: averaged, not sampled
    assert 0 < big[0, :, :, 2].max() < 255
    with pytest.raises(ValueError, match="uint8 BGR"):
        roi.crops(img[..., 0], np.zeros((1, 4)))


def test_labels_by_overlap_with_the_people_in_the_frame():
    gt = np.array([[100, 100, 80, 16], [400, 300, 30, 60]], float)
    cls = np.array([1, 4])  # head-left, standing
    cands = np.array([[102, 101, 78, 15], [150, 100, 80, 16], [400, 300, 30, 60], [0, 0, 50, 10]], float)
    c, j = roi.label(cands, gt, cls)
    assert c.tolist() == [1, -1, 4, 0]  # the second overlaps too little to say (IoU 0.23)
    assert j.tolist() == [0, 0, 1, -1]
    c, j = roi.label(cands, np.zeros((0, 4)), np.zeros(0, int))
    assert c.tolist() == [0, 0, 0, 0] and j.tolist() == [-1] * 4


def test_jittered_boxes_scatter_around_the_true_box():
    rng = np.random.default_rng(0)
    j = roi.jittered(np.array([[100, 100, 80, 16]]), rng, 2000)
    cx = j[:, 0] + j[:, 2] / 2
    assert abs(np.median(cx) - 140) < 2 and abs(np.median(np.log(j[:, 2] / 80))) < 0.03
    assert 0.25 < np.std(np.log(j[:, 3] / 16)) < 0.35


def _synthetic(n, rng):
    """BGR frames 480 x 640 with bars: head-left (red end left), head-right (red end right), and grey blocks (background)."""
    imgs, gts = [], []
    for _ in range(n):
        img = np.full((480, 640, 3), 90, np.uint8) + rng.integers(0, 20, (480, 640, 1), dtype=np.uint8)
        bs = []
        for k in range(2):
            w = int(rng.integers(50, 150)); h = w // 5
            x, y = int(rng.integers(0, 640 - w)), int(rng.integers(240 * k, 240 * k + 240 - h))
            img[y:y + h, x:x + w] = (230, 160, 40)
            right = bool(rng.random() < 0.5)
            img[y:y + h, (x + w - h if right else x):(x + w if right else x + h)] = (30, 30, 230)
            bs.append((2 if right else 1, x, y, w, h))
        bx, by = int(rng.integers(0, 560)), int(rng.integers(0, 450))
        img[by:by + 25, bx:bx + 70] = (60, 60, 60)
        imgs.append(img)
        gts.append(np.array(bs, float))
    return imgs, gts


def _samples(imgs, gts, rng):
    xs, cl, tg, hb = [], [], [], []
    for img, g in zip(imgs, gts):
        boxes = np.concatenate([roi.jittered(g[:, 1:], rng, 6), roi.random_boxes(rng, 6)])
        c, j = roi.label(boxes, g[:, 1:], g[:, 0].astype(int))
        rects = roi.crop_rects(boxes)
        xs.append(roi.crops(img, rects)); cl.append(c)
        t = np.zeros((len(boxes), 4), np.float32)
        t[j >= 0] = roi.encode(g[j[j >= 0], 1:], rects[j >= 0])
        tg.append(t); hb.append(j >= 0)
    return roi.Samples(np.concatenate(xs), np.concatenate(cl), np.concatenate(tg), np.concatenate(hb))


@pytest.fixture(scope="module")
def tiny_head(tmp_path_factory):
    """A width-8 head trained for 8 epochs on crops of 40 synthetic frames: (path, report)."""
    pytest.importorskip("torch", reason="training needs the 'train' extra (PyTorch)")
    rng = np.random.default_rng(0)
    s = _samples(*_synthetic(40, rng), rng)
    out = tmp_path_factory.mktemp("head") / "h.onnx"
    rep = roi.train(s, out, roi.TrainSettings(epochs=8, batch=64, lr=5e-3, width=8), val=s, log=None)
    return out, rep


def test_the_head_learns_the_class_and_box_and_onnx_runtime_runs_it(tiny_head, tmp_path):
    out, rep = tiny_head
    h = rep["history"]
    assert h[-1]["cls"] < 0.5 * h[0]["cls"] and h[-1]["box"] < 0.7 * h[0]["box"]
    assert json.loads(out.with_suffix(".json").read_text())["classes"] == list(roi.CLASSES)
    head = roi.RoiHead(out, threshold=0.5, candidate_threshold=0.3)
    imgs, gts = _synthetic(6, np.random.default_rng(9))
    from sarbot.victims.data import iou

    before, after, kind_right, n = [], [], 0, 0
    rng = np.random.default_rng(1)
    for img, g in zip(imgs, gts):
        loose = roi.jittered(g[:, 1:], rng, 1, shift=0.1, log_scale=0.2)
        dets = head.refine(img, [Detection("head-left", *(int(v) for v in b), 0.5) for b in loose])
        before += list(np.diag(iou(loose, g[:, 1:])))
        m = iou(np.array([d.box for d in dets], float).reshape(-1, 4), g[:, 1:])
        for j in range(len(g)):
            n += 1
            if len(dets) and m[:, j].max() > 0.3:
                i = int(m[:, j].argmax())
                after.append(m[i, j])
                kind_right += dets[i].kind == roi.CLASSES[int(g[j, 0])]
    assert len(after) >= 0.8 * n  # the bars are kept
    assert np.median(after) > np.median(before)  # and their boxes placed better than the loose candidates
    assert kind_right >= 0.8 * len(after)  # the red end says which way the head lies
    # the grey block alone is not a victim
    assert head.refine(imgs[0], [Detection("head-left", 0, 0, 8, 8, 0.2)]) == []  # below the candidate threshold
    assert head.assess(imgs[0], np.zeros((0, 4)))[0].shape == (0, len(roi.CLASSES))


def test_a_head_file_must_match_this_sarbots_crops(tiny_head, tmp_path):
    out, _ = tiny_head
    (tmp_path / "h.onnx").write_bytes(out.read_bytes())
    meta = json.loads(out.with_suffix(".json").read_text())
    (tmp_path / "h.json").write_text(json.dumps({**meta, "crop": [96, 48]}))
    with pytest.raises(ValueError, match="crop"):
        roi.RoiHead(tmp_path / "h.onnx")
    (tmp_path / "h.json").unlink()
    with pytest.raises(FileNotFoundError, match="h.json"):
        roi.RoiHead(tmp_path / "h.onnx")
    with pytest.raises(ValueError, match="threshold must be in"):
        roi.RoiHead(out, threshold=1.5)


def test_a_crop_cache_of_other_data_is_refused(tmp_path):
    s = roi.Samples(np.zeros((2, roi.CROP[1], roi.CROP[0], 3), np.uint8), np.array([0, 1]), np.zeros((2, 4), np.float32),
                    np.array([False, True]))
    s.save(tmp_path / "c.npz", {"datasets": ["a"]})
    assert roi.Samples.load(tmp_path / "c.npz", {"datasets": ["a"]}).cls.tolist() == [0, 1]
    with pytest.raises(ValueError, match="holds crops of"):
        roi.Samples.load(tmp_path / "c.npz", {"datasets": ["b"]})


def test_a_box_head_needs_the_network_and_is_not_a_second_verifier(tiny_head):
    from sarbot.config import ConfigError, config_from_dict
    from sarbot.victims.detect import VictimDetector
    from sarbot.victims.detect.stages import BoxHead

    with pytest.raises(ConfigError, match="box_head looks at the network's boxes, so network must come before it"):
        config_from_dict({"victims": {"stages": ["lying_cascade", "box_head"]}})
    with pytest.raises(ConfigError, match="name one"):
        config_from_dict({"victims": {"stages": ["network", "network_verifier", "box_head"]}})
    head = BoxHead(config_from_dict({}).victims.box_head, tiny_head[0])
    with pytest.raises(ValueError, match="needs the network"):
        VictimDetector([head], config_from_dict({}).victims.stereo)


def test_train_box_head_learns_from_a_drive_and_the_detector_uses_it(sim_frames, tmp_path, capsys):
    pytest.importorskip("torch", reason="training needs the 'train' extra (PyTorch)")
    from sarbot.cli import main
    from sarbot.config import load_config
    from sarbot.victims.detect import build_detector

    head = tmp_path / "h.onnx"
    args = ["victims", "train-box-head", str(sim_frames), "--validation", str(sim_frames), "--out", str(head),
            "--samples", str(tmp_path / "c.npz"), "--epochs", "2", "--width", "4", "--batch", "64", "--json"]
    assert main(args) == 0
    rep = json.loads(capsys.readouterr().out)
    counts = rep["class_counts"]
    assert counts["background"] > 0 and counts["head-left"] + counts["head-right"] + counts["other-pose"] > 0
    assert len(rep["history"]) == 2 and (tmp_path / "c.npz").is_file() and (tmp_path / "c.val.npz").is_file()
    assert main(args[:-3] + ["--background", "5", "--epochs", "1"]) == 2  # the cache is of other settings
    assert "holds crops of" in capsys.readouterr().err
    # bootstrapping: the crops the shipped head takes for victims are listed 2 more times (same cached crops)
    from sarbot.victims.shipped import default_box_head

    hard_out = tmp_path / "hard.onnx"
    hard_args = [a if a != str(head) else str(hard_out) for a in args[:-3]] + ["--epochs", "1", "--json", "--hard-negatives",
                                                                            str(default_box_head()), "--hard-threshold", "0.05",
                                                                            "--hard-copies", "2"]
    assert main(hard_args) == 0
    hard = json.loads(capsys.readouterr().out)
    n = hard["hard_negatives"]["crops"]
    assert 0 < n <= counts["background"] and hard["hard_negatives"]["copies"] == 2
    assert hard["class_counts"] == {**counts, "background": counts["background"] + 2 * n}
    assert json.loads(hard_out.with_suffix(".json").read_text())["hard_negatives"]["crops"] == n
    cfg = tmp_path / "c.yaml"
    cfg.write_text(f"victims:\n  box_head:\n    model: {head}\n    threshold: 0.01\n")
    det = build_detector(load_config(cfg).victims)
    assert det.stage("box_head").model.threshold == 0.01 and det.stage("network_verifier") is None
    img = cv2.imread(str(sorted((sim_frames / "images").iterdir())[6]))
    dets = det.detect(img)
    assert all(d.kind in ("head-left", "head-right", "other-pose", "standing", "upper-body") for d in dets)
    assert main(["victims", "train-box-head", str(sim_frames), "--out", str(head), "--sample-threshold", "1.5"]) == 2
    assert "--sample-threshold must be in (0, 1)" in capsys.readouterr().err


def test_the_shipped_box_head_decides_which_victim_boxes_stay_and_places_them(sim_frames, build):
    plain = build(["network"], network={"threshold": 0.3})
    img = max((cv2.imread(str(p)) for p in sorted((sim_frames / "images").iterdir())),
              key=lambda f: len([d for d in plain.detect(f) if d.kind != "standing"]))
    cands = [d for d in plain.detect(img) if d.kind != "standing"]
    assert cands, "the shipped network sees someone on the drive"

    def head(t):
        return build(["network", "box_head"], network={"threshold": 0.9}, box_head={"threshold": t})

    got = head(1e-6).detect(img)
    victims = [d for d in got if d.kind != "standing"]
    # victims come from the head's candidate heat (0.3) on, not the network's 0.9; refined, so placed anew
    assert 0 < len(victims) <= len(cands) and all(0 < d.score <= 1 for d in victims)
    assert all(d.kind in ("head-left", "head-right", "other-pose") for d in victims)
    assert all(d.score >= 0.9 for d in got if d.kind == "standing")
    assert [d for d in head(1 - 1e-6).detect(img) if d.kind != "standing"] == []


def test_box_head_settings_are_validated_and_the_tracker_follows_them():
    from sarbot.config import ConfigError, config_from_dict

    with pytest.raises(ConfigError, match=r"victims\.box_head\.threshold"):
        config_from_dict({"victims": {"box_head": {"threshold": 1.5}}})
    cfg = config_from_dict({"victims": {"track": {"skip": ["box_head"]}}}).victims
    assert "box_head" in cfg.stages and "box_head" not in cfg.tracking_stages()
    assert "box_head" in config_from_dict({}).victims.tracking_stages()  # by default the tracker's detector uses it too


def test_a_second_look_is_at_the_placed_box_and_scores_the_mean_of_both(sim_frames):
    from sarbot.victims.shipped import default_box_head

    img = cv2.imread(str(sorted((sim_frames / "images").iterdir())[len(list((sim_frames / "images").iterdir())) // 2]))
    boxes = np.concatenate([roi.random_boxes(np.random.default_rng(3), 6), [[200.0, 250, 90, 20], [400, 300, 60, 14]]])
    once = roi.RoiHead(default_box_head(), threshold=1e-6, passes=1)
    p1, b1 = once.assess(img, boxes)
    q, c = once.assess(img, b1)
    p, b = roi.RoiHead(default_box_head(), threshold=1e-6, passes=2).looks(img, boxes)
    np.testing.assert_allclose(p, (p1 + q) / 2, atol=1e-5)
    np.testing.assert_allclose(b, c, atol=1e-3)  # the second look places the box anew
    # a box that cannot reach the threshold even if the second look were sure is not looked at again
    v1 = p1[:, list(roi.VICTIM)].sum(axis=1)
    lowest = int(np.argmin(v1))
    t = min(0.999, (v1[lowest] + 1) / 2 + 1e-4)
    p, b = roi.RoiHead(default_box_head(), threshold=t, passes=2).looks(img, boxes)
    np.testing.assert_allclose(p[lowest], p1[lowest], atol=1e-6)
    np.testing.assert_allclose(b[lowest], b1[lowest], atol=1e-6)
    assert p[lowest, list(roi.VICTIM)].sum() < t
    with pytest.raises(ValueError, match="passes must be an integer in 1..4"):
        roi.RoiHead(default_box_head(), passes=0)


def test_box_head_passes_are_validated_and_reach_the_head():
    from sarbot.config import ConfigError, config_from_dict
    from sarbot.victims.detect import build_detector

    with pytest.raises(ConfigError, match=r"victims\.box_head\.passes"):
        config_from_dict({"victims": {"box_head": {"passes": 5}}})
    det = build_detector(config_from_dict({"victims": {"box_head": {"passes": 2}, "stages": ["network", "box_head"]}}).victims)
    assert det.stage("box_head").model.passes == 2


def test_train_box_head_writes_the_detector_settings_it_is_given_and_the_head_reads_them(sim_frames, tmp_path, capsys):
    pytest.importorskip("torch", reason="training needs the 'train' extra (PyTorch)")
    from sarbot.cli import main
    from sarbot.victims.learned.roi import RoiHead

    head = tmp_path / "h.onnx"
    args = ["victims", "train-box-head", str(sim_frames), "--out", str(head), "--epochs", "1", "--width", "4",
            "--batch", "64", "--threads", "1"]
    assert main(args + ["--passes", "5"]) == 2
    assert "--passes must be" in capsys.readouterr().err
    assert main(args + ["--candidate-threshold", "0"]) == 2
    assert "--candidate-threshold must be in (0, 1), got 0" in capsys.readouterr().err
    assert main(args + ["--threshold", "0.55", "--candidate-threshold", "0.25", "--passes", "2"]) == 0
    meta = json.loads(head.with_suffix(".json").read_text())
    assert (meta["threshold"], meta["candidate_threshold"], meta["passes"]) == (0.55, 0.25, 2)
    h = RoiHead(head)
    assert (h.threshold, h.candidate_threshold, h.passes) == (0.55, 0.25, 2)


def test_hard_negatives_are_the_background_crops_an_earlier_head_takes_for_victims():
    rng = np.random.default_rng(0)
    s = roi.Samples(rng.integers(0, 255, (6, roi.CROP[1], roi.CROP[0], 3), dtype=np.uint8),
                    np.array([0, 0, 3, 0, -1, 1]), rng.random((6, 4)).astype(np.float32), np.array([0, 0, 1, 0, 1, 1], bool))
    victim_p = np.array([0.9, 0.2, 0.95, 0.5, 0.99, 0.1])
    out, n = roi.with_hard_negatives(s, victim_p, 0.5, 2)
    # crops 0 and 3 are background the head took for a victim; 2 is a victim, 4 unlabelled: not hard
    assert n == 2 and len(out) == 10
    np.testing.assert_array_equal(out.x[6:], s.x[[0, 0, 3, 3]])
    np.testing.assert_array_equal(out.cls, np.r_[s.cls, 0, 0, 0, 0])
    np.testing.assert_array_equal(out.x[:6], s.x)
    same, none = roi.with_hard_negatives(s, victim_p, 0.999, 3)
    assert none == 0 and len(same) == 6
    with pytest.raises(ValueError, match="one victim probability per crop"):
        roi.with_hard_negatives(s, victim_p[:5], 0.5, 2)


def test_crops_already_cut_are_classified_as_the_head_sees_them_in_the_image(sim_frames):
    from sarbot.victims.shipped import default_box_head

    img = cv2.imread(str(sorted((sim_frames / "images").iterdir())[4]))
    boxes = np.concatenate([roi.random_boxes(np.random.default_rng(5), 5), [[200.0, 250, 90, 20]]])
    head = roi.RoiHead(default_box_head())
    p, _ = head.assess(img, boxes)
    q = head.classify_crops(roi.crops(img, roi.crop_rects(boxes)), batch=4)
    np.testing.assert_allclose(q, p, atol=1e-6)
    assert head.classify_crops(np.zeros((0, roi.CROP[1], roi.CROP[0], 3), np.uint8)).shape == (0, len(roi.CLASSES))
