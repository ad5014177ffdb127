"""The person cascade: a second Viola–Jones stage, searched once, whose boxes are other-pose."""

import json

import pytest

from sarbot.cli import main


@pytest.fixture(scope="module")
def person_models(synth_dataset, tmp_path_factory):
    """A tiny cascade trained through the CLI on every body, mirrored (as the shipped person cascade),
    and a verifier of its windows trained with ``train-verifier --person``."""
    from sarbot.victims.synthetic import make_yolo_dataset

    d = tmp_path_factory.mktemp("person")
    cascade, verifier = d / "person.xml", d / "person_verifier.xml"
    assert main(["victims", "train", str(synth_dataset), "--out", str(cascade), "--classes", "head-left,head-right",
                 "--flip", "--width", "24", "--height", "8", "--stages", "3", "--num-neg", "150", "--features", "400",
                 "--max-weak", "8", "--jitter", "3", "--mode", "ALL", "--jobs", "1"]) == 0
    val = make_yolo_dataset(d / "val", n_images=12, seed=9)
    assert main(["victims", "train-verifier", str(synth_dataset), "--validation", str(val), "--out", str(verifier),
                 "--person", "--cascade", str(cascade), "--min-neighbors", "1", "--patch", "48", "16", "--weak", "20",
                 "--jobs", "1"]) == 0
    return cascade, verifier, val


def _person_only(cascade, verifier=None, **section):
    from sarbot.config import VictimsConfig
    from sarbot.victims.detect import build_detector

    v = {"model": str(verifier)} if verifier else None
    cfg = VictimsConfig(stages=["person_cascade"], person_cascade={"model": str(cascade), "verifier": v, **section})
    return build_detector(cfg, parallel=False)


def test_the_person_cascade_searches_once_and_its_boxes_are_other_pose(person_models, synth_dataset):
    import cv2

    from sarbot.victims.data import read_yolo_dataset

    cascade, _, _ = person_models
    det = _person_only(cascade, box_aspect=3.0)
    stage = det.stage("person_cascade")
    assert stage.right is None  # one search: its positives were mirrored in training
    ds = read_yolo_dataset(synth_dataset)
    kinds, mirrored = set(), []
    for im in ds.images[:12]:
        img = cv2.imread(str(im.path))
        _, _, m = stage.windows(cv2.cvtColor(img, cv2.COLOR_BGR2GRAY))
        mirrored += list(m)
        kinds |= {d.kind for d in det.detect(img)}
    assert len(mirrored) > 0 and not any(mirrored)
    assert kinds == {"other-pose"}


def test_the_person_verifier_keeps_fewer_windows_than_the_cascade_alone(person_models):
    """The verifier trained by ``train-verifier --person`` loads in the stage and cuts windows; its
    file records the person cascade's settings."""
    from sarbot.victims.learned.verify import Verifier

    import cv2

    from sarbot.victims.data import read_yolo_dataset

    cascade, verifier, val = person_models
    assert Verifier.load(verifier).min_neighbors == 1
    plain = _person_only(cascade, min_neighbors=1, box_aspect=3.0)
    checked = _person_only(cascade, verifier, box_aspect=3.0)
    n_plain = n_checked = 0
    for im in read_yolo_dataset(val).images:
        img = cv2.imread(str(im.path))
        n_plain += len(plain.detect(img))
        n_checked += len(checked.detect(img))
    assert 0 < n_checked < n_plain


def test_eval_and_detect_flags_name_the_person_cascade(person_models, tmp_path, capsys):
    cascade, verifier, val = person_models
    cfg = tmp_path / "c.yaml"
    cfg.write_text("victims:\n  stages: [lying_cascade, person_cascade, upper_body]\n  person_cascade:\n    box_aspect: 3.0\n")
    base = ["--config", str(cfg), "eval", "victims", str(val), "--json", "--no-upper-body",
            "--person-cascade", str(cascade), "--person-verifier", str(verifier)]
    assert main(base) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["person_cascade"] == str(cascade) and r["lying_cascade"] is not None
    assert main(base + ["--no-person-cascade"]) == 0
    assert json.loads(capsys.readouterr().out)["person_cascade"] is None
    assert main(base + ["--no-cascade"]) == 0  # both cascades out: nothing but the upper body, itself out
    r = json.loads(capsys.readouterr().out)
    assert r["person_cascade"] is None and r["lying_cascade"] is None and r["fp_per_image"] == 0


def test_the_box_head_must_come_after_the_person_cascade():
    from sarbot.config import VictimsConfig

    with pytest.raises(ValueError, match="person_cascade must come before it"):
        VictimsConfig(stages=["network", "box_head", "person_cascade"])
    VictimsConfig(stages=["network", "person_cascade", "box_head"])


def test_train_verifier_person_is_for_cascade_windows_only(tmp_path, capsys, synth_dataset):
    rc = main(["victims", "train-verifier", str(synth_dataset), "--validation", str(synth_dataset),
               "--out", str(tmp_path / "v.xml"), "--network", "--person"])
    assert rc == 2
    err = capsys.readouterr().err
    assert "--person" in err and "with --network" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "v.xml").exists()


def test_the_shipped_cascades_find_real_fallen_people(real_valid):
    """The shipped person cascade and its verifier on the first 80 real validation photos (../shared; 40 fallen
    people there): the chapter's detector alone, as the model card measures it (0.78 at 0.16 FP per image when
    written), and the simulator-trained lying cascade alone finds none of them."""
    from sarbot.config import VictimsConfig
    from sarbot.evaluation.detection import evaluate
    from sarbot.victims.data import ClassMap, DatasetSource
    from sarbot.victims.detect import build_detector
    from sarbot.victims.formats import load_dataset

    ds = load_dataset(DatasetSource(real_valid, None, ClassMap.parse("Fall-Action=victim,Sit=ignore,Stand=standing")))
    with build_detector(VictimsConfig(stages=["lying_cascade", "person_cascade"])) as det:
        r = evaluate(det, ds, limit=80)
    v = r["per_class"]["victim"]
    assert v["ground_truth"] == 40 and v["recall"] >= 0.6 and r["fp_per_image"] <= 0.3
    with build_detector(VictimsConfig(stages=["lying_cascade"])) as det:
        assert evaluate(det, ds, limit=80)["per_class"]["victim"]["recall"] <= 0.05


def test_beside_the_network_the_person_verifier_keeps_its_own_threshold(person_models):
    """The lying cascade's verifier keeps windows from 0 beside the network (its scale); the person
    cascade's keeps the threshold its trainer wrote."""
    from sarbot.config import VictimsConfig
    from sarbot.victims.detect.stages import LyingCascade, PersonCascade
    from sarbot.victims.learned.verify import Verifier

    cascade, verifier, _ = person_models
    cfg = VictimsConfig(person_cascade={"model": str(cascade), "verifier": {"model": str(verifier)}},
                        lying_cascade={"model": str(cascade), "verifier": {"model": str(verifier)}})
    network = object()  # only "is there a network before it" matters here
    person = PersonCascade.from_config(cfg, network, False)
    assert person.verify_threshold is None and person.verifier.threshold == Verifier.load(verifier).threshold
    assert LyingCascade.from_config(cfg, network, False).verify_threshold == 0.0
