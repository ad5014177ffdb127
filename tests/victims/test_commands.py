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
    rc = main(["victims", "eval", str(synth_dataset), "--cascade", str(out), "--no-upper-body", "--json"])
    assert rc == 0
    r = json.loads(capsys.readouterr().out)
    assert {"images", "recall", "precision", "fp_per_image", "ms_per_frame"} <= set(r)
    assert {"recall", "precision", "fp_per_image"} <= set(r["iou30"])
    assert r["images"] == 24


def test_train_reports_unknown_class(synth_dataset, tmp_path, capsys):
    rc = main(["victims", "train", str(synth_dataset), "--out", str(tmp_path / "x.xml"), "--classes", "sitting"])
    assert rc == 2
    assert "unknown class 'sitting'" in capsys.readouterr().err
