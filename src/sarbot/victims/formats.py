"""Datasets in other layouts than YOLO, and other class names: Pascal VOC, COCO, class maps.

:func:`read_dataset` reads a :class:`~sarbot.victims.data.DatasetSource` (a path with a format, a
class map and a profile) into the same :class:`~sarbot.victims.data.YoloDataset` the YOLO reader
gives, so every trainer and the evaluation read all three alike. Layouts (:func:`detect_format`):

- **YOLO**: ``images/``, ``labels/*.txt`` (``class cx cy w h``, normalised), ``classes.txt``.
- **Pascal VOC**: ``Annotations/*.xml`` with ``JPEGImages/`` (or ``images/``), or an XML file beside
  each image. Per object ``name`` and ``bndbox`` (``xmin ymin xmax ymax``, pixels as written);
  ``difficult`` 1 makes it a "don't care" box, as in VOC's own evaluation.
- **COCO**: one JSON (``images``, ``annotations`` with ``bbox`` [x, y, w, h] px, ``categories``),
  named as the dataset or the one ``*.json`` in the folder or its ``annotations/``; images beside
  it or in ``images/``. ``iscrowd`` 1 makes a box "don't care".

A class map (:class:`~sarbot.victims.data.ClassMap`) turns the dataset's class names into sarbot's:
a mapped dataset's classes are :data:`~sarbot.victims.data.SARBOT_CLASSES` and ``ignore`` (in that
order), or with the ``sim`` profile the sim's four (``victim`` → ``other-pose``, ``ignore`` left out).
Only classes that have boxes need a mapping. Errors are one line naming the file, field or flag.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

from sarbot.victims.data import (
    EDGE_TOLERANCE,
    IGNORE,
    IMAGE_SUFFIXES,
    SARBOT_CLASSES,
    SIM_CLASSES,
    VICTIM,
    Box,
    ClassMap,
    DatasetSource,
    LabelledImage,
    YoloDataset,
    check_yolo_dataset,
    read_yolo_dataset,
)

FORMATS = ("yolo", "voc", "coco")
LAYOUTS = ("YOLO (images/, labels/, classes.txt), Pascal VOC (Annotations/*.xml with JPEGImages/, or an XML "
           "beside each image) or COCO (one annotations JSON)")
VOC_FORMAT = "a Pascal VOC annotation (<annotation> with <filename> and <object>s of <name> and <bndbox> xmin ymin xmax ymax)"
COCO_FORMAT = ("a COCO annotations file (a JSON object with images [{id, file_name}], annotations "
               "[{image_id, category_id, bbox [x, y, w, h]}] and categories [{id, name}])")


def detect_format(root: str | Path, flag: str = "--format") -> str:
    """``yolo``, ``voc`` or ``coco`` from what ``root`` holds (see the module doc); ``ValueError`` naming it otherwise."""
    from sarbot.victims.checks import input_dir

    p = Path(root)
    if p.is_file() and p.suffix.lower() == ".json":
        return "coco"
    input_dir(p, "dataset", expected=f"a dataset folder: {LAYOUTS}")
    if (p / "images").is_dir() and (p / "labels").is_dir():
        return "yolo"
    if (p / "Annotations").is_dir() or any(p.glob("*.xml")) or ((p / "images").is_dir() and any((p / "images").glob("*.xml"))):
        return "voc"
    if _coco_files(p):
        return "coco"
    raise ValueError(f"{p}: no dataset layout found; expected {LAYOUTS} (or name it with {flag})")


def _coco_files(p: Path) -> list[Path]:
    return sorted(p.glob("*.json")) + (sorted((p / "annotations").glob("*.json")) if (p / "annotations").is_dir() else [])


_Raw = tuple[list[str], list[tuple[Path, int, int, list[tuple[int, float, float, float, float, bool]]]]]


def read_raw(root: str | Path, fmt: str | None = None) -> tuple[str, Path, _Raw]:
    """(format, root, (class names, images)) with each image as (path, width, height, boxes) and each box
    (class index, x0, y0, x1, y1 px, don't care) as the dataset gives them."""
    fmt = fmt or detect_format(root)
    if fmt not in FORMATS:
        raise ValueError(f"--format {fmt}: not a dataset format; expected one of {', '.join(FORMATS)}")
    reader = {"yolo": _read_yolo_raw, "voc": _read_voc, "coco": _read_coco}[fmt]
    return fmt, Path(root), reader(Path(root))


def _read_yolo_raw(root: Path) -> _Raw:
    layout = check_yolo_dataset(root, headers=False)
    ds = read_yolo_dataset(root)
    names = layout.classes or [str(i) for i in range(max((b.cls for im in ds.images for b in im.boxes), default=-1) + 1)]
    return names, [(im.path, im.width, im.height, [(b.cls, b.x0, b.y0, b.x1, b.y1, False) for b in im.boxes]) for im in ds.images]


def _image_header_size(path: Path, what: str) -> tuple[int, int]:
    """An image's width and height from its header (PIL reads no pixels), ``ValueError`` naming it if it is none."""
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as im:
            return im.size
    except (UnidentifiedImageError, OSError) as err:
        raise ValueError(f"image {path} ({what}): not an image that can be read ({type(err).__name__}); "
                         "expected a PNG or JPEG image") from None


def _box(where: str, x0: float, y0: float, x1: float, y1: float, w: int, h: int) -> tuple[float, float, float, float]:
    """A box checked (finite, of some size, inside the image to within :data:`EDGE_TOLERANCE` of its size) and clipped."""
    if not all(math.isfinite(v) for v in (x0, y0, x1, y1)):
        raise ValueError(f"{where}: box ({x0}, {y0})..({x1}, {y1}) has a coordinate that is not a finite number; "
                         "expected pixel coordinates")
    if x1 <= x0 or y1 <= y0:
        raise ValueError(f"{where}: box ({x0:g}, {y0:g})..({x1:g}, {y1:g}) has no size; expected x1 > x0 and y1 > y0 px")
    tx, ty = max(1.0, EDGE_TOLERANCE * w), max(1.0, EDGE_TOLERANCE * h)
    if x0 < -tx or y0 < -ty or x1 > w + tx or y1 > h + ty:
        raise ValueError(f"{where}: box ({x0:g}, {y0:g})..({x1:g}, {y1:g}) reaches outside the {w} x {h} image; "
                         "expected a box inside it")
    return max(0.0, x0), max(0.0, y0), min(float(w), x1), min(float(h), y1)


def _find_image(name: str, dirs: list[Path], stem: str | None = None) -> Path | None:
    for d in dirs:
        q = d / name
        if name and q.is_file():
            return q
    for d in dirs:  # by the annotation's own name (a <filename> that was renamed since)
        for suffix in IMAGE_SUFFIXES + tuple(s.upper() for s in IMAGE_SUFFIXES):
            q = d / f"{stem or Path(name).stem}{suffix}"
            if q.is_file():
                return q
    return None


def _read_voc(root: Path) -> _Raw:
    from sarbot.victims.checks import read_text

    if (root / "Annotations").is_dir():
        xmls = sorted((root / "Annotations").glob("*.xml"))
        dirs = [d for d in (root / "JPEGImages", root / "images", root) if d.is_dir()]
    else:
        xmls = sorted(root.glob("*.xml")) or sorted((root / "images").glob("*.xml"))
        dirs = [root, root / "images"]
    if not xmls:
        raise ValueError(f"{root}: no .xml annotations; expected {VOC_FORMAT} per image in Annotations/")
    names: list[str] = []
    images = []
    for x in xmls:
        try:
            tree = ET.fromstring(read_text(x, "VOC annotation"))
        except ET.ParseError as err:
            raise ValueError(f"{x}: not XML ({err}); expected {VOC_FORMAT}") from None
        if tree.tag != "annotation":
            raise ValueError(f"{x}: root element <{tree.tag}>; expected {VOC_FORMAT}")
        fname = (tree.findtext("filename") or "").strip()
        path = _find_image(fname, dirs, x.stem)
        if path is None:
            raise ValueError(f"{x}: its image {fname or x.stem + '.*'} is not in {', '.join(map(str, dirs))}; "
                             "expected the image <filename> names beside the annotations or in JPEGImages/")
        w, h = _image_header_size(path, f"of {x.name}")
        size = tree.find("size")
        if size is not None and size.findtext("width") and size.findtext("height"):
            try:
                aw, ah = int(float(size.findtext("width"))), int(float(size.findtext("height")))
            except ValueError:
                raise ValueError(f"{x}: <size> {size.findtext('width')!r} x {size.findtext('height')!r} is not a number; "
                                 f"expected {VOC_FORMAT}") from None
            if (aw, ah) != (w, h) and aw > 0 and ah > 0:
                raise ValueError(f"{x}: <size> says {aw} x {ah}, its image {path.name} is {w} x {h}; "
                                 "expected the size of the image the boxes were drawn on")
        boxes = []
        for k, obj in enumerate(tree.iter("object"), 1):
            where = f"{x} object {k}"
            name = (obj.findtext("name") or "").strip()
            bb = obj.find("bndbox")
            if not name or bb is None:
                raise ValueError(f"{where}: {'no <name>' if not name else 'no <bndbox>'}; expected {VOC_FORMAT}")
            try:
                x0, y0, x1, y1 = (float(bb.findtext(t)) for t in ("xmin", "ymin", "xmax", "ymax"))
            except (TypeError, ValueError):
                raise ValueError(f"{where}: <bndbox> without four numbers xmin ymin xmax ymax; expected {VOC_FORMAT}") from None
            difficult = (obj.findtext("difficult") or "0").strip() in ("1", "true", "True")
            if name not in names:
                names.append(name)
            boxes.append((names.index(name), *_box(where, x0, y0, x1, y1, w, h), difficult))
        images.append((path, w, h, boxes))
    return names, images


def _read_coco(root: Path) -> _Raw:
    from sarbot.victims.checks import read_json

    if root.is_file():
        ann = root
    else:
        files = _coco_files(root)
        if len(files) != 1:
            raise ValueError(f"{root}: {'no' if not files else len(files)} .json files in it or annotations/"
                             f"{' (' + ', '.join(f.name for f in files[:3]) + ')' if files else ''}; expected one, "
                             f"{COCO_FORMAT}, or the file named as the dataset")
        ann = files[0]
    data = read_json(ann, "COCO annotations file")
    for key in ("images", "annotations", "categories"):
        if not isinstance(data.get(key), list):
            raise ValueError(f"{ann}: {key!r} is {'missing' if key not in data else 'not a list'}; expected {COCO_FORMAT}")
    cats = {}
    for c in data["categories"]:
        if not (isinstance(c, dict) and "id" in c and isinstance(c.get("name"), str)):
            raise ValueError(f"{ann}: category {str(c)[:60]}; expected {{id, name}} in {COCO_FORMAT}")
        cats[c["id"]] = c["name"]
    names = list(dict.fromkeys(cats.values()))
    dirs = [d for d in (ann.parent, ann.parent / "images", ann.parent.parent / "images", root if root.is_dir() else ann.parent) if d.is_dir()]
    images, by_id = [], {}
    for im in data["images"]:
        if not (isinstance(im, dict) and "id" in im and isinstance(im.get("file_name"), str)):
            raise ValueError(f"{ann}: image {str(im)[:60]}; expected {{id, file_name}} in {COCO_FORMAT}")
        path = _find_image(im["file_name"], dirs)
        if path is None:
            raise ValueError(f"{ann}: image {im['file_name']!r} is not in {', '.join(map(str, dirs))}; "
                             "expected the images beside the JSON or in images/")
        w, h = _image_header_size(path, f"of {ann.name}")
        if im.get("width") not in (None, w) or im.get("height") not in (None, h):
            raise ValueError(f"{ann}: image {im['file_name']} said to be {im.get('width')} x {im.get('height')}, it is "
                             f"{w} x {h}; expected the size of the image the boxes were drawn on")
        by_id[im["id"]] = len(images)
        images.append((path, w, h, []))
    for k, a in enumerate(data["annotations"]):
        where = f"{ann} annotation {k} (id {a.get('id') if isinstance(a, dict) else '?'})"
        if not isinstance(a, dict) or a.get("image_id") not in by_id or a.get("category_id") not in cats:
            what = ("not an object" if not isinstance(a, dict) else
                    f"image_id {a.get('image_id')!r} of no image" if a.get("image_id") not in by_id else
                    f"category_id {a.get('category_id')!r} of no category")
            raise ValueError(f"{where}: {what}; expected {COCO_FORMAT}")
        bb = a.get("bbox")
        if not (isinstance(bb, list) and len(bb) == 4 and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in bb)):
            raise ValueError(f"{where}: bbox {str(bb)[:40]}; expected [x, y, width, height] in pixels")
        path, w, h, boxes = images[by_id[a["image_id"]]]
        x, y, bw, bh = (float(v) for v in bb)
        boxes.append((names.index(cats[a["category_id"]]), *_box(where, x, y, x + bw, y + bh, w, h), bool(a.get("iscrowd", 0))))
    if not images:
        raise ValueError(f"{ann}: lists no images; expected {COCO_FORMAT}")
    return names, images


def used_names(raw: _Raw) -> set[str]:
    names, images = raw
    return {names[b[0]] for _, _, _, boxes in images for b in boxes}


def read_dataset(source: DatasetSource | str | Path) -> YoloDataset:
    """A dataset of any of the three layouts, its classes mapped by the source's class map and profile
    (see the module doc)."""
    src = source if isinstance(source, DatasetSource) else DatasetSource(source)
    fmt, root, raw = read_raw(src, src.format)
    names, images = raw
    cmap = src.class_map
    if cmap is None and src.profile is None:  # as the dataset names them ("don't care" boxes as ignore)
        classes = list(names) + ([IGNORE] if any(b[5] for im in images for b in im[3]) and IGNORE not in names else [])
        target = {n: n for n in names}
    else:
        used = [n for n in names if n in used_names(raw)]
        mapped = (cmap or ClassMap(())).targets(used, str(root))
        target = dict(zip(used, mapped, strict=True))
        classes = list(SIM_CLASSES) if src.profile == "sim" else [*SARBOT_CLASSES, IGNORE]
    ds = YoloDataset(root if root.is_dir() else root.parent, classes)
    for path, w, h, boxes in images:
        out = []
        for c, x0, y0, x1, y1, dont_care in boxes:
            t = IGNORE if dont_care else target[names[c]]
            if src.profile == "sim":
                if t == IGNORE:
                    continue
                t = "other-pose" if t == VICTIM else t
            out.append(Box(classes.index(t), x0, y0, x1, y1))
        ds.images.append(LabelledImage(path, w, h, tuple(out)))
    return ds


def load_dataset(source: DatasetSource | str | Path) -> YoloDataset:
    """Any dataset a command is given: a plain YOLO folder as it is (:func:`sarbot.victims.data.read_yolo_dataset`),
    one with a format, class map or profile through :func:`read_dataset`."""
    if isinstance(source, DatasetSource) and source.mapped:
        return read_dataset(source)
    return read_yolo_dataset(source)


def class_names(source: DatasetSource | str | Path) -> set[str]:
    """Every class name a dataset has (its classes.txt, VOC names, COCO categories), for checking a map's names."""
    src = source if isinstance(source, DatasetSource) else DatasetSource(source)
    _, _, (names, _) = read_raw(src, src.format)
    return set(names)


def _found_format(path) -> str | None:
    """The layout found (VOC, COCO), or None for YOLO and for a folder of no layout (the YOLO reader then says what is missing)."""
    try:
        fmt = detect_format(path)
    except ValueError:
        return None
    return None if fmt == "yolo" else fmt


def sources(paths: list[str], fmt: str | None, class_map: str | None, profile: str | None = None,
            flag: str = "--class-map") -> list[DatasetSource]:
    """:class:`DatasetSource` of each path with ``--format`` (else the layout found) and ``--class-map``
    (parsed, and checked against the datasets: a name of the map that none of them has is an error
    naming ``flag``)."""
    cmap = ClassMap.parse(class_map, flag) if class_map is not None else None
    out = [DatasetSource(p, fmt or _found_format(p), cmap, profile) for p in paths]
    if cmap is not None and out:
        seen = set().union(*(class_names(s) for s in out))
        unknown = cmap.unknown(seen)
        if unknown:
            raise ValueError(f"{flag}: class {unknown[0]!r} is in no dataset given (their classes: "
                             f"{', '.join(sorted(seen))}); expected names the datasets use")
    return out
