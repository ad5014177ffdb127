"""The trainer: stumps, stage thresholds, a tiny cascade trained end to end, and OpenCV agreeing with it."""

import cv2
import numpy as np
import pytest

from sarbot.victims.cascade.boost import SortedValues, best_stump, stage_threshold
from sarbot.victims.cascade.model import evaluate_windows, scan
from sarbot.victims.data import (
    PositiveSpec,
    backgrounds,
    positive_windows,
    read_yolo_dataset,
)
from sarbot.victims.synthetic import textured
from sarbot.victims.cascade.train import DataExhausted, TrainParams, train_cascade
from sarbot.victims.cascade.xml import read_cascade, write_cascade


@pytest.mark.parametrize("boost_type", ["GAB", "DAB"])
def test_stump_separates_separable_data(boost_type):
    rng = np.random.default_rng(0)
    n = 300
    y = np.where(rng.random(n) < 0.4, 1.0, -1.0)
    values = rng.normal(size=(6, n)).astype(np.float32)
    values[4] = np.where(y > 0, 2.0 + rng.random(n), rng.random(n)).astype(np.float32)  # only feature 4 separates
    st = best_stump(SortedValues.from_values(values), y, np.full(n, 1 / n), boost_type)
    assert st.feature == 4
    assert 1.0 < st.threshold < 2.0
    assert np.all(np.sign(st.predict(values[4])) == y)


@pytest.mark.parametrize("boost_type", ["GAB", "DAB"])
def test_histogram_stump_separates_separable_data(boost_type):
    from sarbot.victims.cascade.boost import BinnedValues, best_stump_binned

    # 200 samples and 256 bins: every gap between neighbouring values is a bin edge, so the split is exact
    rng = np.random.default_rng(1)
    n = 200
    y = np.where(rng.random(n) < 0.3, 1.0, -1.0)
    values = rng.normal(size=(5, n)).astype(np.float32)
    values[2] = np.where(y > 0, -3.0 - rng.random(n), rng.random(n)).astype(np.float32)  # positives below
    st = best_stump_binned(BinnedValues.from_values(values, 256), y, np.full(n, 1 / n), boost_type)
    assert st.feature == 2
    assert values[2][y > 0].max() < st.threshold <= values[2][y < 0].min()
    assert st.left > 0 > st.right
    assert np.all(np.sign(st.predict(values[2])) == y)


def test_stump_threshold_respects_opencv_rule_on_ties():
    # values 1, 1, 2, 2: the only split is between 1 and 2; value < threshold goes left
    values = np.array([[1, 2, 1, 2]], np.float32)
    y = np.array([-1.0, 1.0, -1.0, 1.0])
    st = best_stump(SortedValues.from_values(values), y, np.full(4, 0.25))
    assert 1.0 < st.threshold <= 2.0
    assert list(st.predict(values[0])) == [st.left, st.right, st.left, st.right]
    assert st.left < 0 < st.right


def test_stage_threshold_keeps_the_hit_rate():
    scores = np.linspace(-1, 1, 1000)
    t = stage_threshold(scores, 0.995)
    passed = np.mean(scores >= np.float32(np.float32(t) - np.float32(1e-5)))
    assert 0.995 <= passed <= 0.996


@pytest.fixture(scope="module")
def tilted_cascade(synth_dataset, tmp_path_factory):
    """A 2-stage cascade trained on tilted features only (so OpenCV's tilted path is exercised)."""
    from sarbot.victims.cascade.features import generate_features

    ds = read_yolo_dataset(synth_dataset)
    spec = PositiveSpec(tuple(ds.class_ids(["head-left"])), tuple(ds.class_ids(["head-right"])), jitter=4)
    pos, _ = positive_windows(ds, spec, (24, 8), np.random.default_rng(1))
    feats = generate_features(24, 8, "ALL")
    params = TrainParams(width=24, height=8, mode="ALL", stages=2, num_neg=150, features_per_stage=300,
                         max_weak_count=6, max_false_alarm=0.4, jobs=1)
    out = tmp_path_factory.mktemp("tilted") / "tilted.xml"
    train_cascade(pos, backgrounds(ds), params, out=out, log=None, feature_pool=feats.subset(np.flatnonzero(feats.tilted)))
    return pos, out


@pytest.fixture(scope="module")
def tiny(synth_dataset, tmp_path_factory):
    ds = read_yolo_dataset(synth_dataset)
    rng = np.random.default_rng(0)
    spec = PositiveSpec(tuple(ds.class_ids(["head-left"])), tuple(ds.class_ids(["head-right"])), jitter=4)
    pos, stats = positive_windows(ds, spec, (24, 8), rng)
    params = TrainParams(width=24, height=8, mode="ALL", stages=3, num_neg=150, features_per_stage=400,
                         max_weak_count=8, max_false_alarm=0.4, jobs=1)
    out = tmp_path_factory.mktemp("cascade") / "tiny.xml"
    result = train_cascade(pos, backgrounds(ds), params, out=out, log=None)
    return ds, pos, params, out, result


def test_flip_classes_go_in_both_ways_and_narrow_boxes_are_left_out(synth_dataset):
    """A real photo's victim (head side not known) goes in as it is and mirrored; a box less than
    ``min_aspect`` times as wide as tall (a body not lying across the view) is left out and counted."""
    ds = read_yolo_dataset(synth_dataset)
    hl, hr = tuple(ds.class_ids(["head-left"])), tuple(ds.class_ids(["head-right"]))
    win = (24, 8)
    left, _ = positive_windows(ds, PositiveSpec(hl), win, np.random.default_rng(0))
    right, st = positive_windows(ds, PositiveSpec((), hr), win, np.random.default_rng(0))  # head-right mirrored
    both, sb = positive_windows(ds, PositiveSpec(hl, flip_classes=hr), win, np.random.default_rng(0))
    assert st["boxes"] > 0 and len(both) == len(left) + 2 * st["boxes"]
    got = {w.tobytes() for w in both}
    assert all(w.tobytes() in got for w in right)  # the mirrored copies are there
    assert all(w[:, ::-1].tobytes() in got for w in right)  # and the boxes as they are
    aspects = sorted(b.w / b.h for im in ds.images for b in im.boxes if b.cls in hl)
    cut = aspects[len(aspects) // 2]
    some, sn = positive_windows(ds, PositiveSpec(hl, min_aspect=cut), win, np.random.default_rng(0))
    assert sn["too_narrow"] == sum(a < cut for a in aspects) > 0 and sn["boxes"] + sn["too_narrow"] <= len(aspects)
    assert 0 < len(some) < len(left)


def test_tiny_cascade_trains_and_rejects_background(tiny):
    ds, pos, params, out, result = tiny
    assert len(result.cascade.stages) == 3
    assert [r.stage for r in result.reports] == [0, 1, 2]
    depth = evaluate_windows(result.cascade, pos)
    assert np.mean(depth == 3) >= 0.9  # 0.995^3 on the training windows, minus the flat ones
    rng = np.random.default_rng(5)
    bg = np.array([textured(rng, 8, 24) for _ in range(400)])
    assert np.mean(evaluate_windows(result.cascade, bg) == 3) < 0.3


def _opencv_window_decisions(classifier, windows):
    """Accepted or not, per window, by cv2.CascadeClassifier run on the window alone (one position, one scale)."""
    return np.array([len(classifier.detectMultiScale(w, scaleFactor=1.1, minNeighbors=0)) > 0 for w in windows])


@pytest.mark.parametrize("which", ["upright", "tilted"])
def test_opencv_loads_our_xml_and_agrees_window_by_window(which, tiny, tilted_cascade):
    pos, out = (tiny[1], tiny[3]) if which == "upright" else tilted_cascade
    classifier = cv2.CascadeClassifier(str(out))
    assert not classifier.empty()
    assert classifier.getOriginalWindowSize() == (24, 8)
    cascade = read_cascade(out)
    assert bool(np.all(cascade.features.tilted)) == (which == "tilted")
    rng = np.random.default_rng(7)
    negs = np.array([textured(rng, 8, 24) for _ in range(300)])
    windows = np.concatenate([pos[:300], negs])
    mine = evaluate_windows(cascade, windows) == len(cascade.stages)
    theirs = _opencv_window_decisions(classifier, windows)
    assert mine.sum() > 50 and (~mine).sum() > 50  # both decisions occur
    assert np.array_equal(mine, theirs)


def test_opencv_agrees_on_whole_images_stage_by_stage(tiny, tmp_path):
    ds, pos, params, out, result = tiny
    cascade = read_cascade(out)
    grey = cv2.imread(str(ds.images[0].path), cv2.IMREAD_GRAYSCALE)
    for n in range(1, len(cascade.stages) + 1):
        part = cascade.truncated(n)
        write_cascade(part, tmp_path / f"part{n}.xml")
        classifier = cv2.CascadeClassifier(str(tmp_path / f"part{n}.xml"))
        r = classifier.detectMultiScale(grey, scaleFactor=4.0, minNeighbors=0, minSize=(24, 8), maxSize=(24, 8))
        theirs = {(int(x), int(y)) for x, y, _, _ in np.asarray(r).reshape(-1, 4)}
        res = scan(part, grey, step=2, opencv_order=True)
        mine = {tuple(map(int, o)) for o in res.accepted(n)}
        assert len(mine) > 0
        assert mine == theirs


def test_stock_upper_body_cascade_evaluates_identically():
    # OpenCV's own cascade (22 x 18, 30 stages, tilted features): our evaluator gives the same windows
    path = cv2.data.haarcascades + "haarcascade_upperbody.xml"
    cascade = read_cascade(path)
    assert (cascade.width, cascade.height, len(cascade.stages), cascade.weak_count) == (22, 18, 30, 2423)
    rng = np.random.default_rng(3)
    grey = textured(rng, 90, 120)
    classifier = cv2.CascadeClassifier(path)
    for n in (1, 3, 8):
        part = cascade.truncated(n)
        fs = cv2.FileStorage(__import__("sarbot.victims.cascade.xml", fromlist=["x"]).cascade_to_xml(part),
                             cv2.FILE_STORAGE_READ | cv2.FILE_STORAGE_MEMORY)
        c = cv2.CascadeClassifier()
        assert c.read(fs.getNode("cascade"))
        r = c.detectMultiScale(grey, scaleFactor=4.0, minNeighbors=0, minSize=(22, 18), maxSize=(22, 18))
        theirs = {(int(x), int(y)) for x, y, _, _ in np.asarray(r).reshape(-1, 4)}
        mine = {tuple(map(int, o)) for o in scan(part, grey, step=2, opencv_order=True).accepted(n)}
        assert len(mine) > 0 and mine == theirs
    assert not classifier.empty()


def test_interrupted_training_resumes_from_checkpoint(tiny, tmp_path):
    ds, pos, params, out, result = tiny
    short = TrainParams(**{**params.__dict__, "stages": 2})
    target = tmp_path / "resume.xml"
    first = train_cascade(pos, backgrounds(ds), short, out=target, log=None)
    assert len(first.cascade.stages) == 2 and (tmp_path / "resume.xml.ckpt" / "cascade.xml").is_file()
    more = train_cascade(pos, backgrounds(ds), params, out=target, log=None)
    assert more.resumed_from == 2 and len(more.cascade.stages) == 3
    # the resumed third stage is the one an uninterrupted run trains (stage seeds are per stage)
    a, b = read_cascade(target), read_cascade(out)
    assert np.array_equal(a.stages[2].threshold, b.stages[2].threshold)
    other = TrainParams(**{**params.__dict__, "max_false_alarm": 0.3})  # would change the stages already trained
    with pytest.raises(ValueError, match="other parameters"):
        train_cascade(pos, backgrounds(ds), other, out=target, log=None)
    # more stumps and features for the stages still to come: the trained ones are kept
    longer = TrainParams(**{**params.__dict__, "stages": 4, "max_weak_count": params.max_weak_count * 2, "num_neg": 80,
                            "features_per_stage": params.features_per_stage + 100})
    again = train_cascade(pos, backgrounds(ds), longer, out=target, log=None)
    assert again.resumed_from == 3 and len(again.cascade.stages) == 4
    assert np.array_equal(read_cascade(target).stages[2].threshold, b.stages[2].threshold)


def test_clear_error_when_negatives_run_out(tiny):
    ds, pos, params, out, result = tiny
    few = backgrounds(ds)[:1]
    p = TrainParams(**{**params.__dict__, "num_neg": 5000, "max_per_image": 10})
    with pytest.raises(DataExhausted, match=r"only \d+ negative windows left at stage 0 .*add background images"):
        train_cascade(pos, few, p, log=None)


def test_bad_inputs_are_rejected_with_names():
    with pytest.raises(ValueError, match=r"mode\n  Input should be .BASIC., .CORE. or .ALL."):
        TrainParams(mode="FANCY")
    with pytest.raises(ValueError, match="min_hit_rate"):
        TrainParams(min_hit_rate=0.2)
    with pytest.raises(ValueError, match="window is 24x8"):
        train_cascade(np.zeros((20, 10, 10), np.uint8), [], TrainParams(width=24, height=8), log=None)
