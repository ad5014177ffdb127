"""Class maps and the Pascal VOC / COCO readers, on tiny datasets written here."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from sarbot.victims.data import IGNORE, SARBOT_CLASSES, SIM_CLASSES, ClassMap, DatasetSource
from sarbot.victims.data import read_yolo_dataset as data_read_yolo
from sarbot.victims.formats import load_dataset
from sarbot.victims.formats import detect_format, read_dataset, sources


def _image(path: Path, w: int = 200, h: int = 100) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(path), np.full((h, w, 3), 128, np.uint8))


def _voc(root: Path, objects: list[tuple[str, tuple[int, int, int, int], int]], name: str = "a", size=(200, 100)) -> Path:
    _image(root / "JPEGImages" / f"{name}.jpg", *size)
    objs = "".join(f"<object><name>{n}</name><difficult>{d}</difficult><bndbox><xmin>{b[0]}</xmin><ymin>{b[1]}</ymin>"
                   f"<xmax>{b[2]}</xmax><ymax>{b[3]}</ymax></bndbox></object>" for n, b, d in objects)
    (root / "Annotations").mkdir(parents=True, exist_ok=True)
    p = root / "Annotations" / f"{name}.xml"
    p.write_text(f"<annotation><filename>{name}.jpg</filename><size><width>{size[0]}</width><height>{size[1]}</height>"
                 f"</size>{objs}</annotation>")
    return p


def _coco(root: Path, anns: list[dict], cats=({"id": 1, "name": "fallen"}, {"id": 2, "name": "person"})) -> Path:
    _image(root / "a.jpg")
    _image(root / "b.jpg")
    data = {"images": [{"id": 10, "file_name": "a.jpg", "width": 200, "height": 100},
                       {"id": 11, "file_name": "b.jpg", "width": 200, "height": 100}],
            "annotations": anns, "categories": list(cats)}
    p = root / "_annotations.coco.json"
    p.write_text(json.dumps(data))
    return p


def test_class_map_parses_targets_and_ignores():
    m = ClassMap.parse("Fall-Action=victim, Sit=, Stand=standing,Other=-,X=ignore")
    assert m.pairs == (("Fall-Action", "victim"), ("Sit", IGNORE), ("Stand", "standing"), ("Other", IGNORE), ("X", IGNORE))
    assert m.targets(["Stand", "Fall-Action", "head-left"], "ds") == ["standing", "victim", "head-left"]  # sim names pass
    assert ClassMap.parse("a=victim,*=ignore").targets(["a", "b", "c"], "ds") == ["victim", IGNORE, IGNORE]


@pytest.mark.parametrize("text, expect", [
    ("Fall-Action", "has no '='"), ("=victim", "names no dataset class"), ("a=victim,a=standing", "mapped twice"),
    ("a=lying", "'lying' is not a sarbot class"), ("", "empty"),
])
def test_class_map_bad_text_is_one_line_naming_the_flag(text, expect):
    with pytest.raises(ValueError, match=expect) as err:
        ClassMap.parse(text)
    assert str(err.value).startswith("--class-map:") and "\n" not in str(err.value)


def test_class_not_covered_by_the_map_is_an_error():
    with pytest.raises(ValueError, match=r"--class-map: class 'Sit' of ds is not mapped"):
        ClassMap.parse("Stand=standing").targets(["Stand", "Sit"], "ds")


def test_voc_reads_boxes_names_and_difficult_as_ignore(tmp_path):
    _voc(tmp_path, [("fallen", (10, 20, 110, 60), 0), ("person", (150, 10, 180, 90), 1)])
    assert detect_format(tmp_path) == "voc"
    ds = read_dataset(tmp_path)
    assert ds.classes == ["fallen", "person", IGNORE]
    (im,) = ds.images
    assert (im.width, im.height) == (200, 100)
    assert [(ds.classes[b.cls], b.x0, b.y0, b.x1, b.y1) for b in im.boxes] == [("fallen", 10, 20, 110, 60), ("ignore", 150, 10, 180, 90)]


def test_voc_with_a_class_map_gives_sarbots_classes(tmp_path):
    _voc(tmp_path, [("fallen", (10, 20, 110, 60), 0), ("person", (150, 10, 180, 90), 0)])
    ds = read_dataset(DatasetSource(tmp_path, None, ClassMap.parse("fallen=victim,person=standing")))
    assert ds.classes == [*SARBOT_CLASSES, IGNORE]
    assert [ds.classes[b.cls] for b in ds.images[0].boxes] == ["victim", "standing"]
    sim = read_dataset(DatasetSource(tmp_path, None, ClassMap.parse("fallen=victim,person=ignore"), "sim"))
    assert sim.classes == list(SIM_CLASSES)
    assert [sim.classes[b.cls] for b in sim.images[0].boxes] == ["other-pose"]  # victim -> other-pose, ignore left out


@pytest.mark.parametrize("edit, expect", [
    (lambda p: p.write_text("<annotation><filename>a.jpg"), "not XML"),
    (lambda p: p.write_text("<notes/>"), "root element <notes>"),
    (lambda p: p.write_text(p.read_text().replace("<xmax>110</xmax>", "<xmax>wide</xmax>")), "four numbers"),
    (lambda p: p.write_text(p.read_text().replace("<xmax>110</xmax>", "<xmax>5</xmax>")), "has no size"),
    (lambda p: p.write_text(p.read_text().replace("<xmax>110</xmax>", "<xmax>900</xmax>")), "outside the 200 x 100 image"),
    (lambda p: p.write_text(p.read_text().replace("<width>200</width>", "<width>640</width>")), "says 640 x 100"),
    (lambda p: p.write_text(p.read_text().replace("a.jpg", "z.jpg")), "is not in"),
    (lambda p: p.write_text(p.read_text().replace("<name>fallen</name>", "")), "no <name>"),
])
def test_voc_bad_file_is_one_line_naming_it(tmp_path, edit, expect):
    p = _voc(tmp_path, [("fallen", (10, 20, 110, 60), 0)])
    edit(p)
    if "z.jpg" in p.read_text():
        (tmp_path / "JPEGImages" / "a.jpg").rename(tmp_path / "JPEGImages" / "y.jpg")
    with pytest.raises(ValueError, match=expect) as err:
        read_dataset(tmp_path)
    assert str(p) in str(err.value) and "\n" not in str(err.value)


def test_coco_reads_boxes_and_crowd_as_ignore(tmp_path):
    _coco(tmp_path, [{"id": 1, "image_id": 10, "category_id": 1, "bbox": [10, 20, 100, 40]},
                     {"id": 2, "image_id": 11, "category_id": 2, "bbox": [150, 10, 30, 80], "iscrowd": 1}])
    assert detect_format(tmp_path) == "coco"
    for root in (tmp_path, tmp_path / "_annotations.coco.json"):
        ds = read_dataset(root)
        assert ds.classes == ["fallen", "person", IGNORE]
        assert [(ds.classes[b.cls], b.x0, b.y0, b.x1, b.y1) for im in ds.images for b in im.boxes] == \
            [("fallen", 10, 20, 110, 60), ("ignore", 150, 10, 180, 90)]


def test_coco_category_without_boxes_needs_no_mapping(tmp_path):
    _coco(tmp_path, [{"id": 1, "image_id": 10, "category_id": 1, "bbox": [10, 20, 100, 40]}],
          cats=({"id": 0, "name": "people-supercategory"}, {"id": 1, "name": "fallen"}))
    ds = read_dataset(DatasetSource(tmp_path, "coco", ClassMap.parse("fallen=victim")))
    assert [ds.classes[b.cls] for im in ds.images for b in im.boxes] == ["victim"]


@pytest.mark.parametrize("data, expect", [
    ("[]", "holds an empty array"),
    ('{"images": [], "annotations": []}', "'categories' is missing"),
    ('{"images": [{"id": 10, "file_name": "a.jpg"}], "annotations": [{"image_id": 3, "category_id": 1, "bbox": [1, 1, 5, 5]}],'
     ' "categories": [{"id": 1, "name": "x"}]}', "image_id 3 of no image"),
    ('{"images": [{"id": 10, "file_name": "a.jpg"}], "annotations": [{"image_id": 10, "category_id": 1, "bbox": [1, 1]}],'
     ' "categories": [{"id": 1, "name": "x"}]}', r"bbox \[1, 1\]"),
    ('{"images": [{"id": 10, "file_name": "a.jpg"}], "annotations": [{"image_id": 10, "category_id": 1, "bbox": [1, 1, 0, 5]}],'
     ' "categories": [{"id": 1, "name": "x"}]}', "has no size"),
    ('{"images": [{"id": 10, "file_name": "gone.jpg"}], "annotations": [], "categories": []}', "'gone.jpg' is not in"),
    ('{"images": [{"id": 10, "file_name": "a.jpg", "width": 640}], "annotations": [], "categories": []}', "said to be 640"),
])
def test_coco_bad_file_is_one_line_naming_it(tmp_path, data, expect):
    _image(tmp_path / "a.jpg")
    p = tmp_path / "ann.json"
    p.write_text(data)
    with pytest.raises(ValueError, match=expect) as err:
        read_dataset(p)
    assert str(p) in str(err.value) and "\n" not in str(err.value)


def test_folder_of_no_layout_and_of_two_jsons(tmp_path):
    (tmp_path / "x").mkdir()
    with pytest.raises(ValueError, match="no dataset layout found"):
        detect_format(tmp_path / "x")
    (tmp_path / "y").mkdir()
    for n in ("a.json", "b.json"):
        (tmp_path / "y" / n).write_text("{}")
    with pytest.raises(ValueError, match="2 .json files"):
        read_dataset(tmp_path / "y")


def test_yolo_with_a_class_map_and_names_the_datasets_lack(tmp_path):
    from sarbot.victims.synthetic import make_yolo_dataset

    root = make_yolo_dataset(tmp_path / "ds", n_images=2, seed=1)  # classes head-left, head-right
    (root / "classes.txt").write_text("Fall-Action\nStand\n")
    (src,) = sources([str(root)], None, "Fall-Action=victim,Stand=standing")
    ds = load_dataset(src)  # a mapped source through its map
    with pytest.raises(ValueError, match="load_dataset"):
        data_read_yolo(src)  # the plain YOLO reader does not take one: it would ignore the map
    plain = load_dataset(root)
    assert ds.classes == [*SARBOT_CLASSES, IGNORE]
    assert [[ds.classes[b.cls] for b in im.boxes] for im in ds.images] == \
        [[{"Fall-Action": "victim", "Stand": "standing"}[plain.classes[b.cls]] for b in im.boxes] for im in plain.images]
    with pytest.raises(ValueError, match=r"--class-map: class 'Sit' is in no dataset given"):
        sources([str(root)], None, "Fall-Action=victim,Stand=standing,Sit=ignore")


def test_a_source_is_its_path_and_survives_pickling(tmp_path):
    import pickle

    s = DatasetSource(tmp_path, "voc", ClassMap.parse("a=victim"), "sim")
    assert s == str(tmp_path) and Path(s) == tmp_path
    t = pickle.loads(pickle.dumps(s))
    assert (t.format, t.class_map, t.profile) == ("voc", s.class_map, "sim")
    assert s.key().startswith(str(tmp_path)) and "a=victim" in s.key()
    assert DatasetSource(tmp_path).key() == str(tmp_path)  # a plain path: caches made before still fit


def _as_voc(yolo: Path, root: Path, names: dict[int, str]) -> Path:
    """A YOLO dataset written again as Pascal VOC (Annotations/, JPEGImages/) with other class names."""
    import shutil

    ds = load_dataset(yolo)
    (root / "Annotations").mkdir(parents=True)
    (root / "JPEGImages").mkdir()
    for im in ds.images:
        shutil.copy(im.path, root / "JPEGImages" / im.path.name)
        objs = "".join(f"<object><name>{names[b.cls]}</name><bndbox><xmin>{b.x0:.1f}</xmin><ymin>{b.y0:.1f}</ymin>"
                       f"<xmax>{b.x1:.1f}</xmax><ymax>{b.y1:.1f}</ymax></bndbox></object>" for b in im.boxes)
        (root / "Annotations" / f"{im.path.stem}.xml").write_text(f"<annotation><filename>{im.path.name}</filename>{objs}</annotation>")
    return root


def test_cascade_trainer_on_voc_with_a_map_leaves_unknown_orientations_out(synth_dataset, tmp_path, capsys):
    from sarbot.cli import main

    voc = _as_voc(synth_dataset, tmp_path / "voc", {0: "body-l", 1: "body"})
    out = tmp_path / "c.xml"
    rc = main(["victims", "train", str(voc), "--class-map", "body-l=head-left,body=victim", "--out", str(out),
               "--classes", "head-left", "--width", "24", "--height", "8", "--stages", "1", "--num-neg", "50",
               "--features", "100", "--max-weak", "2", "--jobs", "1", "--json"])
    captured = capsys.readouterr()
    n_victims = sum(b.cls == 1 for im in load_dataset(synth_dataset).images for b in im.boxes)
    assert rc == 0 and out.is_file()
    assert f"voc: {n_victims} victim boxes not used" in captured.err
    plain = tmp_path / "p.xml"
    assert main(["victims", "train", str(synth_dataset), "--out", str(plain), "--classes", "head-left", "--width", "24",
                 "--height", "8", "--stages", "1", "--num-neg", "50", "--features", "100", "--max-weak", "2", "--jobs", "1",
                 "--json"]) == 0
    a, b = json.loads(captured.out), json.loads(capsys.readouterr().out)
    assert a["positives"] == b["positives"]  # the same head-left boxes as the YOLO original


def test_network_trainer_reads_a_mapped_dataset(synth_dataset, tmp_path, capsys):
    pytest.importorskip("torch", reason="training needs the 'train' extra (PyTorch)")
    from sarbot.cli import main
    from sarbot.victims.learned import cnn

    voc = _as_voc(synth_dataset, tmp_path / "voc", {0: "body-l", 1: "body"})
    (src,) = sources([str(voc)], None, "body-l=head-left,body=victim", "sim")
    images, boxes = cnn.load_frames([src])
    classes = sorted({int(c) for b in boxes for c in b[:, 0]})
    assert classes == [cnn.CLASSES.index("head-left"), cnn.CLASSES.index("other-pose")]  # victim -> other-pose
    out = tmp_path / "n.onnx"
    assert main(["victims", "train-cnn", str(voc), "--class-map", "body-l=head-left,body=victim", "--out", str(out),
                 "--epochs", "1", "--batch", "4", "--width", "4", "--json"]) == 0
    assert out.is_file() and json.loads(capsys.readouterr().out)["datasets"] == [str(voc)]


def test_verifier_trainer_with_a_map_and_its_cache(synth_dataset, tmp_path, capsys, tiny_cascade_path):
    from sarbot.cli import main
    from sarbot.victims.synthetic import make_yolo_dataset

    voc = _as_voc(synth_dataset, tmp_path / "voc", {0: "body-l", 1: "body"})
    val = _as_voc(make_yolo_dataset(tmp_path / "val", n_images=12, seed=9), tmp_path / "valvoc", {0: "body-l", 1: "body"})
    model, cache = tmp_path / "v.xml", tmp_path / "s.npz"
    args = ["victims", "train-verifier", str(voc), "--validation", str(val), "--out", str(model), "--cascade",
            str(tiny_cascade_path), "--min-neighbors", "1", "--patch", "48", "16", "--weak", "20", "--samples", str(cache),
            "--jobs", "1", "--json", "--class-map", "body-l=head-left,body=victim"]
    assert main(args) == 0
    rep = json.loads(capsys.readouterr().out)
    assert model.is_file() and rep["training"]["bodies"] > 0 and rep["classes"] == "head-left,head-right,other-pose,standing,victim"
    args[args.index("--class-map") + 1] = "body-l=head-left,body=ignore"  # another map: the cache is of other samples
    assert main(args + ["--overwrite"]) == 2
    assert "other datasets or settings" in capsys.readouterr().err


def test_the_real_validation_set_through_its_class_map(real_valid):
    """fall_action_valid (../shared, licensed: never copied here) as PROVENANCE.md counts it."""
    (src,) = sources([str(real_valid)], None, "Fall-Action=victim,Sit=ignore,Stand=standing")
    ds = load_dataset(src)
    kinds = [ds.classes[b.cls] for im in ds.images for b in im.boxes]
    assert len(ds.images) == 416 and (kinds.count("victim"), kinds.count(IGNORE), kinds.count("standing")) == (101, 152, 165)
    across = [b for im in ds.images for b in im.boxes if ds.classes[b.cls] == "victim" and b.w >= 1.3 * b.h]
    assert len(across) == 24
