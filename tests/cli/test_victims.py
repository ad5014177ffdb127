import json

from sarbot.cli import main


def test_train_and_eval_commands(synth_dataset, tmp_path, capsys):
    out = tmp_path / "c.xml"
    rc = main(["victims", "train", str(synth_dataset), "--out", str(out), "--classes", "head-left",
               "--mirror-classes", "head-right", "--width", "24", "--height", "8", "--stages", "2", "--num-neg", "100",
               "--features", "300", "--max-weak", "5", "--jitter", "2", "--jobs", "1", "--json"])
    assert rc == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["stages"] == 2 and out.is_file() and len(rep["per_stage"]) == 2
    rc = main(["eval", "victims", str(synth_dataset), "--cascade", str(out), "--no-upper-body", "--json"])
    assert rc == 0
    r = json.loads(capsys.readouterr().out)
    assert {"images", "recall", "precision", "fp_per_image", "ms_per_frame"} <= set(r)
    assert {"recall", "precision", "fp_per_image"} <= set(r["iou30"])
    assert r["images"] == 24


def test_train_reports_unknown_class(synth_dataset, tmp_path, capsys):
    rc = main(["victims", "train", str(synth_dataset), "--out", str(tmp_path / "x.xml"), "--classes", "sitting"])
    assert rc == 2
    assert "unknown class 'sitting'" in capsys.readouterr().err


def test_negatives_dir_adds_backgrounds(synth_dataset, tmp_path, capsys):
    import cv2
    import numpy as np

    from sarbot.victims.synthetic import textured

    neg = tmp_path / "neg"
    neg.mkdir()
    rng = np.random.default_rng(4)
    for i in range(3):
        cv2.imwrite(str(neg / f"{i}.png"), textured(rng, 120, 160))
    rc = main(["victims", "train", str(synth_dataset), "--negatives", str(neg), "--out", str(tmp_path / "n.xml"),
               "--classes", "head-left", "--width", "24", "--height", "8", "--stages", "1", "--num-neg", "50",
               "--features", "200", "--max-weak", "3", "--jobs", "1"])
    assert rc == 0
    assert "27 backgrounds" in capsys.readouterr().err  # 24 dataset images + 3 from --negatives
    rc = main(["victims", "train", str(synth_dataset), "--negatives", str(tmp_path / "missing"), "--out", str(tmp_path / "m.xml")])
    assert rc == 2


def test_eval_accepts_a_single_unnamed_class(synth_dataset, tmp_path, capsys, tiny_cascade_path):
    import shutil

    ds = tmp_path / "one"
    shutil.copytree(synth_dataset, ds)
    (ds / "classes.txt").unlink()
    for lab in (ds / "labels").glob("*.txt"):  # every body is class 0 = lying person
        lab.write_text("".join("0" + line[1:] + "\n" for line in lab.read_text().splitlines()))
    rc = main(["eval", "victims", str(ds), "--cascade", str(tiny_cascade_path), "--no-upper-body", "--json"])
    assert rc == 0
    r = json.loads(capsys.readouterr().out)
    assert list(r["per_class"]) == ["0"] and r["per_class"]["0"]["ground_truth"] > 0


def test_train_verifier_command_writes_a_model_eval_uses(synth_dataset, tmp_path, capsys, tiny_cascade_path):
    from sarbot.victims.synthetic import make_yolo_dataset

    val = make_yolo_dataset(tmp_path / "val", n_images=12, seed=9)
    model, cache = tmp_path / "v.xml", tmp_path / "s.npz"
    args = ["victims", "train-verifier", str(synth_dataset), "--validation", str(val), "--out", str(model),
            "--cascade", str(tiny_cascade_path), "--min-neighbors", "1", "--patch", "48", "16", "--weak", "20",
            "--samples", str(cache), "--jobs", "1", "--json"]
    assert main(args) == 0
    rep = json.loads(capsys.readouterr().out)
    assert model.is_file() and cache.is_file()
    assert main(args) == 2 and "already exists" in capsys.readouterr().err  # the model is not replaced unasked ...
    args.append("--overwrite")  # ... but with --overwrite
    assert rep["validation"]["bodies_kept"] >= 0.95 and rep["training"]["bodies"] > 0 and rep["min_neighbors"] == 1
    assert main(args) == 0  # the second run reads the cached samples
    assert "samples read from" in capsys.readouterr().err
    assert main(args[:10] + ["2"] + args[11:]) == 2  # other neighbours: the cache does not fit
    assert "other datasets or settings" in capsys.readouterr().err
    rc = main(["eval", "victims", str(val), "--cascade", str(tiny_cascade_path), "--verifier", str(model),
               "--no-upper-body", "--json"])
    assert rc == 0
    assert json.loads(capsys.readouterr().out)["images"] == 12


def test_train_verifier_draws_at_most_the_asked_negatives_of_the_named_classes(synth_dataset, tmp_path, capsys, tiny_cascade_path):
    from sarbot.victims.synthetic import make_yolo_dataset
    from sarbot.victims.learned.verify import Verifier

    val = make_yolo_dataset(tmp_path / "val", n_images=12, seed=9)
    model = tmp_path / "v.xml"
    args = ["victims", "train-verifier", str(synth_dataset), "--validation", str(val), "--out", str(model),
            "--cascade", str(tiny_cascade_path), "--min-neighbors", "1", "--patch", "48", "16", "--weak", "20",
            "--classes", "head-left", "--max-negatives", "15", "--jobs", "1", "--json"]
    assert main(args) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["training"]["not_bodies"] > 15 and rep["training"]["not_bodies_used"] == 15
    assert rep["classes"] == "head-left"
    assert Verifier.load(model).cascade_stages is None
    assert main(args[:-5] + ["--max-negatives", "0", "--json"]) == 2
    assert "--max-negatives must be >= 1" in capsys.readouterr().err


def test_evaluations_and_benchmarks_sit_under_eval_and_bench():
    from sarbot.cli import build_parser

    p = build_parser()
    assert p.parse_args(["eval", "victims", "DS", "--stereo", "--no-network"]).func.__name__ == "_eval"
    assert p.parse_args(["eval", "tracking", "D1", "D2", "--pose", "gps"]).func.__name__ == "_track_eval"
    assert p.parse_args(["bench", "detect", "DS", "--frames", "5"]).func.__name__ == "_bench_detect"
    assert p.parse_args(["bench", "train-cascade", "--jobs", "1"]).func.__name__ == "_bench_train"


def test_detector_flags_edit_the_stage_chain():
    from argparse import Namespace

    from sarbot.cli.victims import detector_config
    from sarbot.config import VictimsConfig

    def flags(**kw):
        base = dict(cascade=None, verifier=None, network=None, no_network=False, no_cascade=False, no_verify=False,
                    no_lying=False, no_upper_body=False)
        return Namespace(**{**base, **kw})

    cfg = VictimsConfig()
    assert detector_config(flags(), cfg)[1] == ["network", "lying_cascade", "box_head", "upper_body"]
    assert detector_config(flags(no_network=True), cfg)[1] == ["lying_cascade", "upper_body"]
    assert detector_config(flags(no_cascade=True), cfg)[1] == ["network", "box_head", "upper_body"]
    assert detector_config(flags(no_lying=True), cfg)[1] == ["upper_body"]
    assert detector_config(flags(no_upper_body=True), cfg)[1] == ["network", "lying_cascade", "box_head"]
    c, stages = detector_config(flags(person_cascade="p.xml"), cfg)  # named: it runs, before the box head
    assert stages == ["network", "lying_cascade", "person_cascade", "box_head", "upper_body"] and c.person_cascade.model == "p.xml"
    assert detector_config(flags(person_cascade="p.xml", no_network=True), cfg)[1] == ["lying_cascade", "person_cascade", "upper_body"]
    c, stages = detector_config(flags(person_verifier="pv.xml"), cfg)  # its verifier named: the stage runs too
    assert stages == ["network", "lying_cascade", "person_cascade", "box_head", "upper_body"]
    assert c.person_cascade.verifier.model == "pv.xml" and c.person_cascade.model is None
    assert "person_cascade" not in detector_config(flags(person_verifier="pv.xml", no_person_cascade=True), cfg)[1]
    c, stages = detector_config(flags(network="n.onnx"), VictimsConfig(stages=["upper_body"]))
    assert stages == ["network", "upper_body"] and c.network.model == "n.onnx"
    c, _ = detector_config(flags(no_verify=True, cascade="c.xml"), cfg)
    assert c.lying_cascade.verifier is None and c.lying_cascade.model == "c.xml"
    c, _ = detector_config(flags(verifier="v.xml"), VictimsConfig(lying_cascade={"verifier": None}))
    assert c.lying_cascade.verifier.model == "v.xml" and c.lying_cascade.verifier.threshold_with_network == 0.0
    assert detector_config(flags(), VictimsConfig(stages=["network", "network_verifier", "upper_body"]), tracking=True)[1] == \
        ["network", "upper_body"]
