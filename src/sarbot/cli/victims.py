"""``sarbot victims ...`` (train, train-verifier, train-cnn, train-box-head, detect), ``sarbot eval
victims|tracking`` and ``sarbot bench detect|train-cascade``: argument parsing and printing only."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from sarbot.cli._common import print_json

MAX_JOBS = 64  # worker processes (a typo of 1000 would start them all)
MAX_THREADS = 256
MAX_SEED = 2**32 - 1
ONNX_SUFFIX = (".onnx",)
VERIFIER_SUFFIXES = (".xml", ".yml", ".yaml", ".json")  # OpenCV FileStorage writes by the name's suffix


def _checks():
    from sarbot.victims import checks

    return checks


def _report(args, report: dict, text: str) -> None:
    if args.json:
        print_json(report)
    else:
        print(text)


def _train_flags(args) -> dict:
    """The trainer's flags given (each checked: range, finite), as ``VictimsTrainConfig`` keys."""
    ck = _checks()
    w, n = ck.whole, ck.number
    given = {
        "width": w("--width", args.width, 6, 96), "height": w("--height", args.height, 6, 96),
        "stages": w("--stages", args.stages, 1), "max_weak_count": w("--max-weak", args.max_weak, 1),
        "num_neg": w("--num-neg", args.num_neg, 1), "features_per_stage": w("--features", args.features, 1),
        "max_per_image": w("--max-per-image", args.max_per_image, 1), "jitter": w("--jitter", args.jitter, 0, 100),
        "seed": w("--seed", args.seed, 0, MAX_SEED), "jobs": w("--jobs", args.jobs, 1, MAX_JOBS),
        "min_hit_rate": n("--min-hit-rate", args.min_hit_rate, 0.5, 1.0, lo_open=True),
        "max_false_alarm": n("--max-false-alarm", args.max_false_alarm, 0.0, 1.0, lo_open=True, hi_open=True),
        "min_box_aspect": n("--min-aspect", args.min_aspect, 0.0, 20.0),
        "mode": args.mode, "boost_type": args.boost,
    }
    if args.bins is not None and not (args.bins == 0 or 2 <= args.bins <= 256):
        raise ValueError(f"--bins must be 0 (exact thresholds) or 2..256 (histogram bins), got {args.bins}")
    given["bins"] = args.bins
    return {k: v for k, v in given.items() if v is not None}


def _one_line_validation(err, what: str) -> ValueError:
    """A pydantic ValidationError (several lines) as one: the first key, its message and the value given."""
    e = err.errors()[0]
    key = ".".join(str(p) for p in e["loc"])
    return ValueError(f"{what}: {key} {e['msg'].lower()} (got {e.get('input')!r})")


def _train(args: argparse.Namespace) -> int:
    from pydantic import ValidationError

    from sarbot.config import VictimsTrainConfig, load_config
    from sarbot.victims.cascade.train import train_cascade, training_data
    from sarbot.victims.formats import load_dataset

    ck = _checks()
    cfg = load_config(args.config).victims.train
    given = _train_flags(args)
    try:
        params = VictimsTrainConfig.model_validate({**cfg.model_dump(), **given})
    except ValidationError as err:
        raise _one_line_validation(err, "the cascade trainer's settings (flags over victims.train)") from None
    if params.width * params.height > 2048:
        raise ValueError(f"--width x --height must be at most 2048 px (a window of {params.width} x {params.height} has too "
                         "many Haar features to train), got " + f"{params.width * params.height}")
    out = ck.output_file(args.out, "--out", args.overwrite, what="a cascade XML file name")
    ckpt = out.with_name(out.name + ".ckpt")
    if ckpt.exists() and not ckpt.is_dir():
        raise ValueError(f"--out {out}: its checkpoint {ckpt} is a file, not a folder; expected none there, or the folder "
                         "a stopped run left")
    args.dataset = _sources(args, args.dataset)
    datasets = [load_dataset(p) for p in args.dataset]
    classes = [c for c in args.classes.split(",")] if args.classes is not None else None
    mirror = [c for c in args.mirror_classes.split(",")] if args.mirror_classes is not None else None
    both = [c for c in args.flip_classes.split(",")] if args.flip_classes is not None else None
    for ds in datasets:
        if classes is not None:
            ds.class_ids(classes, "--classes")
        if mirror is not None:
            ds.class_ids(mirror, "--mirror-classes")
        if both is not None:
            ds.class_ids(both, "--flip-classes")
    if not args.restart:
        from sarbot.victims.cascade.train import check_checkpoint

        check_checkpoint(out, params)  # one that does not fit is named before any work
    positives, bgs, summary = training_data(datasets, params, classes, mirror, args.flip, args.negatives, both)
    summary += _unused_victims(datasets, set(classes or []) | set(mirror or []) | set(both or [])
                               if classes is not None else None)
    if len(positives) < 10:
        raise ValueError(f"only {len(positives)} positive windows in {', '.join(args.dataset)} ({'; '.join(summary)}); "
                         "expected at least 10: label more people, name other --classes or relax the size limits")
    for s in summary:
        print(s, file=sys.stderr)
    t0 = time.perf_counter()
    res = train_cascade(positives, bgs, params, out=out, restart=args.restart)
    total = time.perf_counter() - t0
    report = {"out": str(args.out), "stages": len(res.cascade.stages), "weak": res.cascade.weak_count,
              "positives": len(positives), "negatives_per_stage": params.num_neg, "seconds": round(total, 1),
              "resumed_from": res.resumed_from, "stopped": res.stopped,
              "per_stage": [{"stage": r.stage, "weak": r.weak, "seconds": r.seconds, "positives": r.positives,
                             "false_alarm": r.false_alarm, "acceptance": r.acceptance} for r in res.reports]}
    _report(args, report, f"wrote {args.out}: {report['stages']} stages, {report['weak']} weak classifiers, {total:.1f} s")
    return 0


def _sources(args, paths: list[str], profile: str | None = None) -> list:
    """The datasets as :class:`~sarbot.victims.data.DatasetSource` with ``--format`` and ``--class-map``
    (the map's names checked against them); ``profile`` (``sim``: the sim's four classes) only when a
    format or map is given, so a plain sim export is read as before."""
    from sarbot.victims.formats import sources

    fmt, cmap = getattr(args, "format", None), getattr(args, "class_map", None)
    return sources(paths, fmt, cmap, profile if (fmt or cmap) else None)


def _train_and_validation(args, profile: str | None = None) -> tuple[list, list]:
    """``args.dataset`` and ``args.validation`` as sources (:func:`_sources`), the map checked against all of them."""
    both = _sources(args, list(args.dataset) + list(args.validation), profile)
    return both[:len(args.dataset)], both[len(args.dataset):]


def _unused_victims(datasets, used: set[str] | None) -> list[str]:
    """Lines naming the ``victim`` boxes (orientation not known) a cascade trainer leaves out: it needs
    head-left / head-right (``used``: the classes taken; None: all, victims included)."""
    from sarbot.victims.data import VICTIM

    out = []
    for ds in datasets:
        if VICTIM in ds.classes and (used is not None and VICTIM not in used):
            n = sum(b.cls == ds.classes.index(VICTIM) for im in ds.images for b in im.boxes)
            if n:
                out.append(f"{ds.root.name}: {n} victim boxes not used (head-left / head-right not known; "
                           "name --classes victim to take them as they are, --flip-classes victim both ways)")
    return out


def _dataset_args(p, what: str = "the datasets") -> None:
    """``--format`` and ``--class-map`` for a command that reads datasets."""
    from sarbot.victims.data import CLASS_MAP_FORMAT
    from sarbot.victims.formats import FORMATS

    p.add_argument("--format", choices=FORMATS, help=f"layout of {what} (default: found from each one's files)")
    p.add_argument("--class-map", metavar="MAP", help=f"the class names of {what} onto sarbot's: {CLASS_MAP_FORMAT}")


def _prepare(args: argparse.Namespace) -> int:
    from sarbot.victims.data import check_yolo_dataset
    from sarbot.victims.prepare import parse_holdout, prepare

    ck = _checks()
    holdout = parse_holdout(args.holdout)
    split_off = parse_holdout(args.split_off, "--split-off")
    layout = check_yolo_dataset(args.dataset, headers=False)
    if args.valid:
        check_yolo_dataset(args.valid, headers=False)
    upright = set()
    names = layout.classes
    for n in (args.upright_classes.split(",") if args.upright_classes else (["standing"] if "standing" in names else [])):
        n = n.strip()
        if n not in names and not (n.isdigit() and (not names or int(n) < len(names))):
            raise ValueError(f"--upright-classes: class {n!r} is not in {args.dataset} (its classes: {', '.join(names) or 'numbers'}); "
                             "expected the names of classes whose people stand or sit, comma-separated")
        upright.add(names.index(n) if n in names else int(n))
    out = ck.output_dir(args.out, "--out", "a folder for the prepared dataset (made; train/, valid-shared/, valid-heldout/, split.json)")
    if out.exists() and not args.overwrite:
        raise ValueError(f"--out {out}: already exists; expected a new folder, or --overwrite to replace it")
    r = prepare(Path(args.dataset), out, Path(args.valid) if args.valid else None, upright, args.drop_rotated, holdout,
                args.overwrite, log=sys.stderr, split_off=split_off)
    _report(args, r, f"wrote {out}: {r['train_frames']} training frames of {r['frames']} ({r.get('upright', 0)} upright copies, "
                     f"{r.get('turned_back', 0)} turned back, {r.get('dropped_no_upright_copy', 0)} dropped, "
                     f"{r.get('train_frames_held_out', 0)} in held-out videos"
                     + (f", {r.get('train_val_frames', 0)} split off to train-val/" if split_off else "")
                     + f"); {r['videos']} videos"
                     + (f"; validation: {r['valid_shared']} frames share a video with training, {r['valid_heldout']} do not"
                        if args.valid else ""))
    return 0


def add_commands(subparsers) -> None:
    p = subparsers.add_parser("victims", help="victim detection: train cascades and second looks, detect")
    sub = p.add_subparsers(dest="victims_action", required=True)

    t = sub.add_parser("train", help="train a Haar cascade (OpenCV XML) from YOLO datasets")
    t.add_argument("dataset", nargs="+", help="YOLO dataset directories (images/, labels/, classes.txt)")
    t.add_argument("--out", required=True, help="cascade XML to write (checkpoints go to OUT.ckpt/)")
    t.add_argument("--classes", help="comma-separated positive classes (names or numbers; default all)")
    t.add_argument("--mirror-classes", help="classes used horizontally mirrored (e.g. head-right for a head-left cascade)")
    t.add_argument("--flip", action="store_true", help="also add a mirrored copy of every positive")
    t.add_argument("--flip-classes", help="classes taken both as they are and mirrored (e.g. victim: a real photo's "
                   "body whose head side is not known)")
    t.add_argument("--min-aspect", type=float, help="leave out boxes less than this many times as wide as tall "
                   "(e.g. 1.3: real victims lying across the view; default victims.train.min_box_aspect)")
    t.add_argument("--negatives", help="directory of extra background images (no people)")
    t.add_argument("--width", type=int)
    t.add_argument("--height", type=int)
    t.add_argument("--mode", choices=["BASIC", "CORE", "ALL"])
    t.add_argument("--boost", choices=["GAB", "DAB"], help="Gentle (default) or Discrete AdaBoost")
    t.add_argument("--stages", type=int)
    t.add_argument("--min-hit-rate", type=float)
    t.add_argument("--max-false-alarm", type=float)
    t.add_argument("--max-weak", type=int)
    t.add_argument("--num-neg", type=int, help="negative windows per stage")
    t.add_argument("--features", type=int, help="features drawn per stage")
    t.add_argument("--max-per-image", type=int, help="negative windows taken from one image per stage")
    t.add_argument("--jitter", type=int, help="jittered copies per positive box")
    t.add_argument("--seed", type=int)
    t.add_argument("--bins", type=int, help="histogram bins per feature for boosting (default 256; 0 = exact thresholds)")
    t.add_argument("--jobs", type=int, help="worker processes/threads (default 2)")
    t.add_argument("--restart", action="store_true", help="ignore an existing checkpoint")
    t.add_argument("--overwrite", action="store_true", help="replace an existing OUT (its checkpoint is still resumed; --restart ignores it)")
    _dataset_args(t)
    t.add_argument("--json", action="store_true")
    t.set_defaults(func=_train)
    pp = sub.add_parser("prepare", help="a Roboflow-augmented YOLO dataset made fit for training: one upright copy per frame, "
                                         "a split by video (YOLO out)")
    pp.add_argument("dataset", help="YOLO dataset with augmented copies (NAME_jpg.rf.HASH.jpg; copies share NAME)")
    pp.add_argument("--out", required=True, help="folder to write: train/, and with --valid valid-shared/, valid-heldout/; split.json")
    pp.add_argument("--valid", help="upright, unaugmented frames of the same source (YOLO): the way-up reference and the "
                                    "split's validation side")
    pp.add_argument("--drop-rotated", action="store_true", help="leave out frames with no upright copy (default: turn one back)")
    pp.add_argument("--holdout", metavar="RANGES", help="videos kept out of training, by frame-number ranges: FAMILY:FIRST-LAST,... "
                                                       "(e.g. frame:1000-1499); a video touching a range is held out whole")
    pp.add_argument("--split-off", metavar="RANGES", help="videos whose training frames go to train-val/ instead of train/ "
                                                         "(a validation set of whole videos for choosing thresholds; same form)")
    pp.add_argument("--upright-classes", metavar="NAMES", help="classes of people standing or sitting, comma-separated "
                                                              "(their boxes are taller than wide in an upright image; default: standing)")
    pp.add_argument("--overwrite", action="store_true", help="replace an existing --out folder")
    pp.add_argument("--json", action="store_true")
    pp.set_defaults(func=_prepare)
    d = sub.add_parser("detect", help="detect victims in one image")
    d.add_argument("image")
    d.add_argument("--out", help="PNG with the boxes drawn (head-left red, head-right yellow, upper body blue)")
    d.add_argument("--overwrite", action="store_true", help="replace an existing --out image")
    d.add_argument("--cascade", help="lying-body (head-left) cascade XML (default: config, else the shipped one)")
    d.add_argument("--no-upper-body", action="store_true", help="without OpenCV's stock upper-body cascade")
    d.add_argument("--verifier", help="verifier model (default: config, else the shipped one)")
    d.add_argument("--no-verify", action="store_true", help="without the verifiers: every window of the cascades' stages")
    _network_args(d)
    d.add_argument("--json", action="store_true")
    d.set_defaults(func=_detect)
    v = sub.add_parser("train-verifier", help="train the second look (HOG + colour, boosted trees) at lying-body windows or the network's boxes")
    v.add_argument("dataset", nargs="+", help="YOLO datasets (sim exports) to train on")
    v.add_argument("--validation", nargs="+", required=True, help="datasets the threshold is chosen on (not trained on)")
    v.add_argument("--out", required=True, help="model to write (OpenCV FileStorage XML)")
    v.add_argument("--cascade", help="lying-body cascade whose windows are verified (default: config, else the shipped one; "
                                     "with --person the person cascade's)")
    v.add_argument("--person", action="store_true",
                   help="verify the person cascade's windows (victims.person_cascade: searched once, square boxes)")
    v.add_argument("--network", nargs="?", const="", metavar="ONNX",
                   help="verify the centre-point network's victim boxes instead (ONNX; no value: config's, else the shipped one)")
    v.add_argument("--candidate-threshold", type=float,
                   help="with --network: the heat the boxes it looks at start at (written into the model; default 0.5)")
    v.add_argument("--sample-threshold", type=float,
                   help="with --network: the heat training and validation boxes start at (default: --candidate-threshold; "
                        "lower shows the trees more non-bodies)")
    v.add_argument("--stages", type=int, help="run only the cascade's first N stages (default: all)")
    v.add_argument("--min-neighbors", type=int, help="neighbours a window needs (default: config, else 3)")
    v.add_argument("--stereo", action="store_true", help="windows from the stereo-guided search (needs right/ and calib.yaml)")
    v.add_argument("--classes", help="comma-separated classes whose people are bodies (default: every labelled person)")
    v.add_argument("--keep", type=float, default=0.95, help="share of validation body windows the threshold keeps")
    v.add_argument("--threshold", type=float, help="a fixed score threshold instead (--keep then only reported)")
    v.add_argument("--weak", type=int, default=200, help="boosted trees")
    v.add_argument("--depth", type=int, default=2, help="depth of each tree")
    v.add_argument("--patch", type=int, nargs=2, default=[80, 32], metavar=("W", "H"), help="HOG patch (px, multiples of 8)")
    v.add_argument("--context", type=float, default=1.4, help="the window grown by this around its centre for HOG")
    v.add_argument("--max-negatives", type=int, help="train on at most this many non-body windows (a seeded random draw)")
    v.add_argument("--seed", type=int, default=0, help="seed of the --max-negatives draw")
    v.add_argument("--ridge", type=float, default=1000.0, help="ridge of the box regression (features standardised)")
    v.add_argument("--no-box-regression", dest="box_regression", action="store_false",
                   help="body boxes keep the window's width and width/5 height")
    v.add_argument("--samples", help="NPZ cache of the window features: read if it exists (same datasets and settings), else written")
    v.add_argument("--jobs", type=int, default=2)
    v.add_argument("--overwrite", action="store_true", help="replace an existing --out model")
    _dataset_args(v)
    v.add_argument("--json", action="store_true")
    v.set_defaults(func=_train_verifier)
    c = sub.add_parser("train-cnn", help="train the centre-point network (PyTorch; writes ONNX, run by ONNX Runtime)")
    c.add_argument("dataset", nargs="+", help="YOLO datasets (sim exports, classes by name) to train on")
    c.add_argument("--out", required=True, help="network to write (MODEL.onnx, with MODEL.json beside it)")
    c.add_argument("--validation", nargs="*", default=[], help="datasets for the validation loss each epoch")
    c.add_argument("--every", type=int, default=1, help="take every N-th frame (drives' neighbouring frames are alike)")
    # defaults: sarbot.victims.learned.cnn.TrainSettings
    c.add_argument("--epochs", type=int)
    c.add_argument("--batch", type=int)
    c.add_argument("--lr", type=float)
    c.add_argument("--width", type=int, help="channels at stride 4 (x2, x3 deeper)")
    c.add_argument("--seed", type=int)
    c.add_argument("--zoom", type=float, nargs=2, metavar=("LO", "HI"),
                   help="zoom each training image by a factor drawn from LO..HI (nearer and farther looks; default none)")
    c.add_argument("--threads", type=int)
    c.add_argument("--restart", action="store_true", help="ignore an existing checkpoint")
    c.add_argument("--overwrite", action="store_true", help="replace an existing MODEL.onnx / MODEL.json (its checkpoint is still resumed; --restart ignores it)")
    c.add_argument("--threshold", type=float, help="peak heat a box needs in the detector (written into MODEL.json; without it the detector's default)")
    c.add_argument("--track-threshold", type=float, help="the same for the tracker's detector (written into MODEL.json; "
                                                         "without it the detector's default)")
    _dataset_args(c)
    c.add_argument("--json", action="store_true")
    c.set_defaults(func=_train_cnn)
    r = sub.add_parser("train-box-head", help="train the second stage at the network's boxes (a small CNN on full-resolution "
                                              "crops: class and refined box; PyTorch, writes ONNX)")
    r.add_argument("dataset", nargs="+", help="YOLO datasets (sim exports, classes by name) to train on")
    r.add_argument("--out", required=True, help="head to write (HEAD.onnx, with HEAD.json beside it)")
    r.add_argument("--validation", nargs="*", default=[], help="datasets for the validation loss and accuracy each epoch")
    r.add_argument("--network", help="the centre-point network whose boxes it looks at (ONNX; default: config's, else the shipped one)")
    r.add_argument("--sample-threshold", type=float, default=0.1, help="the network heat training boxes start at")
    r.add_argument("--jitter", type=int, default=3, help="loosely placed copies of each labelled person's box per frame")
    r.add_argument("--background", type=int, default=3, help="random background boxes per frame")
    r.add_argument("--every", type=int, default=1, help="take every N-th frame")
    r.add_argument("--samples", help="NPZ cache of the training crops: read if it exists, else written (validation: NAME.val.npz)")
    r.add_argument("--hard-negatives", metavar="HEAD", help="an earlier head (ONNX): the background crops it takes for a victim "
                                                          "are trained on more often (bootstrapping)")
    r.add_argument("--hard-threshold", type=float, default=0.5, help="the victim probability of the earlier head that makes a "
                                                                     "background crop a hard one")
    r.add_argument("--hard-copies", type=int, default=3, help="how many more times each hard background crop is listed")
    # defaults: sarbot.victims.learned.roi.TrainSettings
    r.add_argument("--epochs", type=int)
    r.add_argument("--batch", type=int)
    r.add_argument("--lr", type=float)
    r.add_argument("--width", type=int, help="channels of the first layer (x2, x4 deeper)")
    r.add_argument("--seed", type=int)
    r.add_argument("--threads", type=int)
    r.add_argument("--overwrite", action="store_true", help="replace an existing HEAD.onnx / HEAD.json")
    r.add_argument("--threshold", type=float, help="victim probability a refined box needs in the detector (written into "
                                                   "HEAD.json; without it the detector's default)")
    r.add_argument("--candidate-threshold", type=float, help="network heat the boxes the detector gives it start at "
                                                             "(written into HEAD.json; without it the detector's default)")
    r.add_argument("--passes", type=int, help="looks at each box, each at the box placed before (1..4, written into "
                                              "HEAD.json; without it the detector's default)")
    _dataset_args(r)
    r.add_argument("--json", action="store_true")
    r.set_defaults(func=_train_box_head)


def detector_config(args, cfg, tracking: bool = False):
    """(config, stage chain) of a ``VictimsConfig`` with the detector flags applied: ``--cascade``,
    ``--verifier``, ``--person-cascade``, ``--person-verifier``, ``--no-verify`` (both cascades),
    ``--network [ONNX]`` (adds the network first), ``--no-network``, ``--no-cascade`` (both),
    ``--no-person-cascade``, ``--no-lying`` (OpenCV's upper-body cascade alone), ``--no-upper-body``.
    ``--person-cascade`` or ``--person-verifier`` adds the person cascade before ``box_head`` when the chain lacks it."""
    from sarbot.config import VictimsPersonVerifierConfig, VictimsVerifierConfig

    stages = list(cfg.tracking_stages() if tracking else cfg.stages)
    update = {}
    for key, model, verifier, section in (("lying_cascade", "cascade", "verifier", VictimsVerifierConfig),
                                          ("person_cascade", "person_cascade", "person_verifier", VictimsPersonVerifierConfig)):
        c = getattr(cfg, key)
        if getattr(args, model, None):
            c = c.model_copy(update={"model": getattr(args, model)})
        if getattr(args, verifier, None):
            c = c.model_copy(update={"verifier": (c.verifier or section()).model_copy(update={"model": getattr(args, verifier)})})
        if getattr(args, "no_verify", False):
            c = c.model_copy(update={"verifier": None})
        update[key] = c
    if getattr(args, "network", None) is not None:  # --network [FILE]: with the network (FILE, else the config's or the shipped one)
        update["network"] = cfg.network.model_copy(update={"model": args.network or cfg.network.model})
        if "network" not in stages:
            stages.insert(0, "network")
    named = getattr(args, "person_cascade", None) or getattr(args, "person_verifier", None)
    if named and "person_cascade" not in stages:  # named (its cascade or its verifier): it runs, before the box head
        stages.insert(stages.index("box_head") if "box_head" in stages else len(stages), "person_cascade")
    drop = set()
    if getattr(args, "no_network", False) or getattr(args, "no_lying", False):
        drop |= {"network", "box_head", "network_verifier"}
    if getattr(args, "no_lying", False) or getattr(args, "no_cascade", False):
        drop |= {"lying_cascade", "person_cascade"}
    if getattr(args, "no_person_cascade", False):
        drop.add("person_cascade")
    if getattr(args, "no_upper_body", False):
        drop.add("upper_body")
    return cfg.model_copy(update=update), [s for s in stages if s not in drop]


def _detector(args, cfg, tracking: bool = False):
    from sarbot.victims.detect import build_detector

    cfg, stages = detector_config(args, cfg, tracking)
    return build_detector(cfg, stages, tracking=tracking)


def _network_args(p) -> None:
    p.add_argument("--network", nargs="?", const="", metavar="ONNX",
                   help="with the centre-point network first (ONNX; no value: config's, else the shipped one)")
    p.add_argument("--no-network", action="store_true", help="without the network (cascades only)")
    p.add_argument("--no-cascade", action="store_true", help="without both cascades (lying-body and person) and their verifiers")
    p.add_argument("--person-cascade", metavar="XML", help="person cascade XML (default: config, else the shipped one); "
                                                          "added to the chain (before box_head) if it is not in it")
    p.add_argument("--person-verifier", metavar="XML", help="its verifier model (default: config, else the shipped one); "
                                                            "adds the person cascade to the chain as --person-cascade does")
    p.add_argument("--no-person-cascade", action="store_true", help="without the person cascade and its verifier")


def _detect(args: argparse.Namespace) -> int:
    import cv2

    from sarbot.config import load_config
    from sarbot.victims.detect import draw_detections

    ck = _checks()
    cfg = load_config(args.config).victims
    img = ck.read_image(args.image, "image")
    out = ck.output_file(args.out, "--out", args.overwrite, ck.IMAGE_OUT_SUFFIXES, "an image file name") if args.out else None
    with _detector(args, cfg) as det:
        t0 = time.perf_counter()
        dets = det.detect(img)
        ms = (time.perf_counter() - t0) * 1e3
    if out is not None:
        ok, data = cv2.imencode(out.suffix.lower(), draw_detections(img, dets))
        if not ok:
            raise ValueError(f"--out {out}: OpenCV cannot encode a {out.suffix} image; expected an image file name "
                             f"({', '.join(ck.IMAGE_OUT_SUFFIXES)})")
        try:
            ck.atomic_write_bytes(out, data.tobytes())
        except OSError as err:
            raise ValueError(f"--out {out}: cannot be written ({err.strerror}); expected a file name in a folder you can write to") from None
    rows = [{"kind": d.kind, "box": list(d.box), "score": d.score} for d in dets]
    if args.json:
        print_json({"image": args.image, "detections": rows, "ms": round(ms, 1)})
    else:
        for r in rows:
            print(f"{r['kind']:10s} {r['box']} score {r['score']:.3g}")
        print(f"{len(rows)} detections, {ms:.1f} ms", file=sys.stderr)
    return 0


def _eval(args: argparse.Namespace) -> int:
    from sarbot.config import load_config
    from sarbot.evaluation.detection import draw_curve, evaluate
    from sarbot.victims.formats import load_dataset
    from sarbot.victims.detect.priors import dataset_priors

    ck = _checks()
    ck.whole("--limit", args.limit, 1, expected="a whole number >= 1 (the first N images)")
    pr_out = ck.output_file(args.pr_curve, "--pr-curve", args.overwrite, (".png",), "a PNG file name") if args.pr_curve else None
    full = load_config(args.config)
    cfg = full.victims
    (source,) = _sources(args, [args.dataset])
    ds = load_dataset(source)
    if args.stereo and source.format not in (None, "yolo"):
        raise ValueError(f"--stereo: needs a sim export (YOLO layout with right/ and calib.yaml); {args.dataset} is {source.format}")
    images = ds.images[:args.limit] if args.limit else ds.images
    with _detector(args, cfg) as det:
        priors = dataset_priors(Path(args.dataset), full, det, images) if args.stereo else None
        r = evaluate(det, ds, priors_fn=priors, limit=args.limit, min_width=cfg.train.min_box_width_px,
                     min_height=cfg.train.min_box_height_px, log=sys.stderr, only_across=args.across_only)
        lying, person = det.stage("lying_cascade"), det.stage("person_cascade")
        r["stereo_guided"] = bool(args.stereo)
        r["upper_body"] = det.stage("upper_body") is not None
        r["lying_cascade"] = str(lying.path) if lying else None
        r["person_cascade"] = str(person.path) if person else None
        r["class_map"] = str(source.class_map) if source.class_map else None
    pr = r.pop("_curve")
    if pr_out is not None:
        title = (f"{Path(args.dataset).name}: {r['ground_truth']} boxes{' across the view' if args.across_only else ''}, "
                 f"{r['images']} images, IoU >= 0.5"
                 + (f" ({r['class_map']})" if r["class_map"] else ""))
        draw_curve(pr, pr_out, title, {"recall": r["recall"], "fp_per_image": r["fp_per_image"], "precision": r["precision"]})
        r["pr_curve"] = str(pr_out)
    _report(args, r, json.dumps(r, indent=1))
    return 0


def _finite(v) -> bool:
    import math

    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def check_drive(root: Path, limit: int | None, poses: tuple[str, ...]) -> None:
    """An exported drive ``sarbot eval tracking`` can run on, checked before any frame is: the folder,
    calib.yaml, poses.jsonl (each record used a JSON object with its frame, image, finite x/y/yaw, boxes
    of [x0, y0, x1, y1] with a person and truncated flag, and for the fused and GPS poses a finite GPS fix
    and heading), each frame's left and right image, victims.json (a datum and people with positions)."""
    ck = _checks()
    want = "an export of 'sarbot sim export-victims'"
    ck.input_dir(root, "drive", expected=want)
    ck.read_camera(root / "calib.yaml")
    pf = ck.input_file(root / "poses.jsonl", "poses file", expected=f"the poses.jsonl of {want}")
    used = 0
    for no, line in enumerate(ck.read_text(pf, "poses file").splitlines(), 1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except json.JSONDecodeError as e:
            raise ValueError(f"{pf} line {no}: not JSON ({e.msg}); expected one JSON object per line") from None
        where = f"{pf} line {no}"
        if not isinstance(rec, dict):
            raise ValueError(f"{where}: a JSON {type(rec).__name__}; expected an object with frame, image, x, y, yaw, boxes")  # noqa: TRY004 - a user's file: one line via main
        missing = [k for k in ("frame", "image", "x", "y", "yaw", "boxes") if k not in rec]
        if missing:
            raise ValueError(f"{where}: missing {', '.join(missing)}; expected a frame record of {want}")
        need = ["x", "y", "yaw"] + (["gps_east_m", "gps_north_m", "heading_rad"] if set(poses) & {"fused", "gps"} else [])
        bad = [k for k in need if not _finite(rec.get(k))]
        if bad:
            raise ValueError(f"{where}: {', '.join(f'{k} {rec.get(k)!r}' for k in bad)}; expected finite numbers"
                             + (" (the fused and gps poses need the GPS fix and heading)" if any(k in bad for k in need[3:]) else ""))
        if not isinstance(rec["image"], str) or not isinstance(rec["boxes"], list):
            raise ValueError(f"{where}: image {rec['image']!r}, boxes {str(rec['boxes'])[:40]}; expected a path and a list")  # noqa: TRY004
        for b in rec["boxes"]:
            box = b.get("box") if isinstance(b, dict) else None
            if not (isinstance(box, list) and len(box) == 4 and all(map(_finite, box)) and "person" in b and "truncated" in b):
                raise ValueError(f"{where}: box {str(b)[:60]}; expected {{'person': id, 'box': [x0, y0, x1, y1], 'truncated': bool}}")
        ck.input_file(root / rec["image"], "left image", expected="the frame's image")
        ck.input_file(root / "right" / Path(rec["image"]).name, "right image", expected="the frame's stereo partner")
        used += 1
        if limit and used == limit:
            break
    if not used:
        raise ValueError(f"{pf}: holds no frames; expected a frame record per line")
    truth = ck.read_json(root / "victims.json", "truth file", dict)
    datum = truth.get("datum")
    if not isinstance(datum, dict) or not all(_finite(datum.get(k)) for k in ("lat_deg", "lon_deg", "alt_m")):
        raise ValueError(f"{root / 'victims.json'}: datum {str(datum)[:60]}; expected a datum with finite lat_deg, lon_deg, alt_m")
    people = truth.get("people")
    if not isinstance(people, list):
        raise ValueError(f"{root / 'victims.json'}: people {str(people)[:40]}; expected a list of people")  # noqa: TRY004
    for p in people:
        if not (isinstance(p, dict) and "id" in p and _finite(p.get("east_m")) and _finite(p.get("north_m"))):
            raise ValueError(f"{root / 'victims.json'}: person {str(p)[:60]}; expected an id and finite east_m, north_m")


def _track_eval(args: argparse.Namespace) -> int:
    from sarbot.config import load_config
    from sarbot.evaluation.tracking import POSE_SOURCES, track_eval

    ck = _checks()
    ck.number("--match-m", args.match_m, 0.0, lo_open=True)
    ck.whole("--limit", args.limit, 1, expected="a whole number >= 1 (the first N frames of each drive)")
    poses = ("truth",) if args.true_pose else tuple(args.pose)
    assert set(poses) <= set(POSE_SOURCES)
    out = None
    if args.out:
        out = ck.output_dir(args.out, "--out", "a folder for the drives' maps")
        for d in args.dataset:
            m = out / f"{Path(d).name}_map.png"
            if m.exists() and not args.overwrite:
                raise ValueError(f"--out {out}: {m.name} already exists; expected a folder without it, or --overwrite to replace it")
    for d in args.dataset:
        check_drive(Path(d), args.limit, poses)
    full = load_config(args.config)
    with _detector(args, full.victims, tracking=True) as det:
        r = track_eval(det, [Path(d) for d in args.dataset], full, args.match_m, args.limit, poses=tuple(args.pose),
                       true_pose=args.true_pose, out_dir=out)
    _report(args, r, json.dumps(r, indent=1))
    return 0


def _check_datasets(roots: list[str], sim_classes: tuple[str, ...] | None = None) -> list:
    """Each dataset's layout and label files checked before any work (:func:`~sarbot.victims.data.check_yolo_dataset`);
    with ``sim_classes`` its classes.txt must name only those (the sim's classes, read by name). A
    :class:`~sarbot.victims.data.DatasetSource` with a format or class map is read whole (its map applied)."""
    from sarbot.victims.data import CheckedLayout, DatasetSource, check_yolo_dataset
    from sarbot.victims.formats import read_dataset

    out = []
    for root in roots:
        if isinstance(root, DatasetSource) and root.mapped:
            ds = read_dataset(root)
            out.append(CheckedLayout(ds.root, ds.classes, [im.path for im in ds.images], {}))
            continue
        layout = check_yolo_dataset(root)
        unknown = [n for n in layout.classes if n not in (sim_classes or layout.classes)]
        if unknown:
            raise ValueError(f"{root}: classes {unknown} are not the sim's classes {list(sim_classes)}; expected a dataset "
                             "'sarbot sim export-victims' wrote (classes.txt naming only those)")
        out.append(layout)
    return out


def _samples_path(value) -> Path | None:
    """``--samples FILE``: read if it exists (checked then), else written there (its folder checked now)."""
    if not value:
        return None
    ck = _checks()
    p = Path(value)
    if p.is_dir() or str(value).endswith("/"):
        raise ValueError(f"--samples {p}: is a folder; expected an NPZ file name (read if it exists, else written)")
    if not p.exists():
        ck.output_file(p, "--samples", what="an NPZ file name (read if it exists, else written)")
    return p


def _train_verifier(args: argparse.Namespace) -> int:
    import numpy as np

    from sarbot.config import load_config
    from sarbot.victims.learned.verify import (
        BoxRegressor,
        VerifierSpec,
        kept_at,
        threshold_keeping,
        train_verifier,
    )
    from sarbot.victims.detect.stages import LyingCascade, PersonCascade
    from sarbot.victims.samples import (
        box_check,
        check_verifier_cache,
        collect_verifier_samples,
        stack,
    )

    ck = _checks()
    if args.max_negatives is not None and args.max_negatives < 1:
        raise ValueError(f"--max-negatives must be >= 1, got {args.max_negatives}")
    for name, t in (("--candidate-threshold", args.candidate_threshold), ("--sample-threshold", args.sample_threshold)):
        if args.network is not None:
            ck.number(name, t, 0, 1, lo_open=True, hi_open=True, expected="in (0, 1)")
        elif t is not None:
            raise ValueError(f"{name} {t}: only with --network (the heat the network's boxes start at); "
                             f"expected no {name} for cascade windows")
    if args.network is not None:
        for name, v in (("--cascade", args.cascade), ("--stages", args.stages), ("--min-neighbors", args.min_neighbors),
                        ("--person", args.person or None)):
            if v is not None:
                given = name if v is True else f"{name} {v}"
                raise ValueError(f"{given}: only for the cascade's windows; expected no {name} with --network "
                                 "(its boxes are verified, not a cascade's)")
    candidate_threshold = 0.5 if args.candidate_threshold is None else args.candidate_threshold
    ck.whole("--stages", args.stages, 1)
    ck.whole("--min-neighbors", args.min_neighbors, 0)
    ck.number("--keep", args.keep, 0.0, 1.0, lo_open=True)
    ck.number("--threshold", args.threshold)
    ck.whole("--weak", args.weak, 1, 100000)
    ck.whole("--depth", args.depth, 1, 25)
    pw, ph = args.patch
    if not all(16 <= v <= 512 and v % 8 == 0 for v in (pw, ph)):
        raise ValueError(f"--patch must be multiples of 8 px, at least 16 and at most 512 each, got {pw} {ph}")
    ck.number("--context", args.context, 1.0, 10.0)
    ck.whole("--seed", args.seed, 0, MAX_SEED)
    ck.number("--ridge", args.ridge, 0.0)
    ck.whole("--jobs", args.jobs, 1, MAX_JOBS)
    cfg = load_config(args.config).victims
    spec = VerifierSpec(tuple(args.patch), args.context)
    stage = PersonCascade if args.person else LyingCascade
    lc = getattr(cfg, stage.name)
    mn = args.min_neighbors if args.min_neighbors is not None else (lc.min_neighbors if lc.min_neighbors is not None else 3)
    args.dataset, args.validation = _train_and_validation(args)
    layouts = _check_datasets(args.dataset + args.validation)
    if args.classes is None and getattr(args, "class_map", None):  # every person a body, "don't care" boxes not
        from sarbot.victims.data import SARBOT_CLASSES

        args.classes = ",".join(SARBOT_CLASSES)
    if args.classes is not None:
        from sarbot.victims.data import YoloDataset

        for lay in layouts:
            YoloDataset(lay.root, lay.classes).class_ids(args.classes.split(","), "--classes")
    if args.stereo:
        for d in args.dataset + args.validation:
            if not (Path(d) / "calib.yaml").is_file() or not (Path(d) / "right").is_dir():
                raise ValueError(f"--stereo: stereo-guided search needs {d}/calib.yaml and {d}/right/ "
                                 "(as 'sarbot sim export-victims' writes)")
    network = None
    if args.network is not None:  # --network [ONNX]: the network's boxes (FILE, config's, or the shipped one)
        from sarbot.victims.learned.cnn import CnnDetector
        from sarbot.victims.shipped import default_network

        network = str(args.network or cfg.network.model or default_network())
        CnnDetector(network)  # a missing, corrupt or foreign model named now, not in a worker
    else:
        from sarbot.victims.cascade.search import load_cascade
        from sarbot.victims.cascade.xml import read_cascade

        cascade = args.cascade or lc.model or stage.shipped_model()
        load_cascade(cascade)
        n = len(read_cascade(cascade).stages)
        if args.stages is not None and args.stages > n:
            raise ValueError(f"--stages must be 1..{n} (the stages of {cascade}), got {args.stages}")
    sample_threshold = candidate_threshold if args.sample_threshold is None else args.sample_threshold
    jobs = [(d, args.config, args.cascade, args.stages, mn, args.stereo, spec.patch, spec.context, args.classes, network,
             sample_threshold, args.person) for d in args.dataset + args.validation]
    check_verifier_cache(Path(args.samples) if args.samples else None, jobs)  # the inputs first, then the outputs
    out = ck.output_file(args.out, "--out", args.overwrite, VERIFIER_SUFFIXES, "a verifier model file name")
    cache = _samples_path(args.samples)
    done = collect_verifier_samples(jobs, cache, args.jobs)
    x, y, t = stack(done, args.dataset)
    use = np.flatnonzero(y >= 0)
    neg = np.flatnonzero(y == 0)
    if args.max_negatives is not None and len(neg) > args.max_negatives:  # a seeded draw: the same model each run
        keep = np.random.default_rng(args.seed).choice(neg, args.max_negatives, replace=False)
        use = np.sort(np.concatenate([np.flatnonzero(y == 1), keep]))
    t0 = time.perf_counter()
    v = train_verifier(x[use], y[use], spec, args.weak, args.depth)
    near = np.all(np.isfinite(t), 1)
    v.boxes = BoxRegressor.fit(x[near], t[near], args.ridge) if args.box_regression else None
    seconds = time.perf_counter() - t0
    v.cascade_stages, v.min_neighbors = args.stages, mn
    if network:
        v.cascade_stages, v.min_neighbors = None, None
        v.target, v.candidate_threshold = "network", float(candidate_threshold)
    vx, vy, vt = stack(done, args.validation)
    s_val, y_val = v.scores_of(vx[vy >= 0]), vy[vy >= 0]
    v.threshold, kept = threshold_keeping(s_val, y_val, args.keep)
    if args.threshold is not None:  # fixed by the user: what it keeps on the validation windows
        v.threshold, kept = float(args.threshold), kept_at(s_val, y_val, args.threshold)
    boxes = box_check(v, vx, vt, lc.box_aspect)
    v.save(out)
    report = {"out": str(args.out), "threshold": round(v.threshold, 4), "validation": kept, "validation_boxes": boxes,
              "training": {"bodies": int(np.sum(y == 1)), "not_bodies": int(np.sum(y == 0)),
                           "not_bodies_used": int(np.sum(y[use] == 0))},
              "train_seconds": round(seconds, 1), "target": v.target, "network": network, "candidate_threshold": v.candidate_threshold,
              "sample_threshold": sample_threshold if network else None,
              "cascade": None if network else (args.cascade or lc.model or "shipped"), "person": bool(args.person),
              "cascade_stages": None if network else args.stages, "min_neighbors": None if network else mn,
              "stereo_guided": bool(args.stereo), "weak": args.weak, "depth": args.depth,
              "patch": list(spec.patch), "context": spec.context, "classes": args.classes}
    _report(args, report, f"wrote {args.out}: threshold {v.threshold:.3f} keeps {kept['bodies_kept']:.3f} of {kept['bodies']} "
                          f"validation bodies and {kept['not_bodies_kept']} of {kept['not_bodies']} non-bodies")
    return 0


def _net_settings(args, flags: tuple[str, ...]) -> dict:
    """The network trainers' flags given, each checked (range, finite)."""
    ck = _checks()
    ck.whole("--every", args.every, 1)
    ck.whole("--epochs", args.epochs, 1)
    ck.whole("--batch", args.batch, 1)
    ck.number("--lr", args.lr, 0.0, 10.0, lo_open=True)
    ck.whole("--width", args.width, 2, 256)
    ck.whole("--seed", args.seed, 0, MAX_SEED)
    ck.whole("--threads", args.threads, 1, MAX_THREADS)
    return {k: getattr(args, k) for k in flags if getattr(args, k) is not None}


def _thresholds(args, names: tuple[str, ...]) -> dict:
    """The detector settings a trainer writes into the model's .json (each given one checked: a heat or
    probability in (0, 1), ``passes`` 1..4), so no model file is edited by hand."""
    out = {}
    for name in names:
        v = getattr(args, name, None)
        if v is None:
            continue
        flag = "--" + name.replace("_", "-")
        if name == "passes":
            _checks().whole(flag, v, 1, 4)
        else:
            _checks().number(flag, v, 0, 1, lo_open=True, hi_open=True, expected="in (0, 1)")
        out[name] = v
    return out


def _needs_torch(command: str) -> None:
    """PyTorch there (the ``train`` extra), checked once the inputs are: it takes seconds to import."""
    try:
        import torch  # noqa: F401
    except ImportError:
        raise SystemExit(f"{command} needs PyTorch: pip install -e '.[train]'") from None


def _train_box_head(args: argparse.Namespace) -> int:
    from sarbot.config import load_config
    from sarbot.victims.learned import cnn, roi
    from sarbot.victims.learned.cnn import CnnDetector
    from sarbot.victims.samples import (
        box_head_made_of,
        box_head_samples,
        check_box_head_cache,
    )
    from sarbot.victims.shipped import default_network

    ck = _checks()
    ck.number("--sample-threshold", args.sample_threshold, 0, 1, lo_open=True, hi_open=True, expected="in (0, 1)")
    ck.whole("--jitter", args.jitter, 0, 100)
    ck.whole("--background", args.background, 0, 100)
    ck.number("--hard-threshold", args.hard_threshold, 0, 1, lo_open=True, hi_open=True, expected="in (0, 1)")
    ck.whole("--hard-copies", args.hard_copies, 1, 100)
    earlier = roi.RoiHead(ck.input_file(args.hard_negatives, "an earlier box head", "--hard-negatives", "an ONNX box head "
                                        "(HEAD.onnx, HEAD.json beside it)")) if args.hard_negatives else None
    detector_settings = _thresholds(args, ("threshold", "candidate_threshold", "passes"))
    settings = roi.TrainSettings(**_net_settings(args, ("epochs", "batch", "lr", "width", "seed", "threads")))
    args.dataset, args.validation = _train_and_validation(args, "sim")
    _check_datasets(args.dataset + args.validation, cnn.CLASSES)
    network = Path(args.network or load_config(args.config).victims.network.model or default_network())
    det = CnnDetector(network)
    if args.samples:  # the inputs first (a cache of other crops), then the outputs
        for roots, c in ((args.dataset, Path(args.samples)), (args.validation, Path(args.samples).with_suffix(".val.npz"))):
            if roots:
                check_box_head_cache(c, box_head_made_of(roots, network, args.sample_threshold, args.jitter, args.background,
                                                         settings.seed, args.every))
    out = ck.output_file(args.out, "--out", args.overwrite, ONNX_SUFFIX, "an ONNX file name (HEAD.onnx; HEAD.json beside it)",
                         beside=(".json",))
    cache = _samples_path(args.samples)
    _needs_torch("train-box-head")

    def samples(roots, cache):
        return box_head_samples(roots, det, network, cache, args.sample_threshold, args.jitter, args.background,
                                settings.seed, args.every)

    train = samples(args.dataset, cache)
    val = samples(args.validation, cache.with_suffix(".val.npz") if cache else None) if args.validation else None
    hard = {}
    if earlier is not None:
        victim_p = earlier.classify_crops(train.x)[:, list(roi.VICTIM)].sum(axis=1)
        train, n_hard = roi.with_hard_negatives(train, victim_p, args.hard_threshold, args.hard_copies)
        hard = {"hard_negatives": {"head": str(args.hard_negatives), "threshold": args.hard_threshold,
                                   "copies": args.hard_copies, "crops": n_hard}}
        print(f"{n_hard} hard background crops (victim probability >= {args.hard_threshold:g} to {args.hard_negatives}), "
              f"each listed {args.hard_copies} more times", file=sys.stderr, flush=True)
    counts = {n: int((train.cls == i).sum()) for i, n in enumerate(roi.CLASSES)}
    print(f"{len(train)} training crops {counts}" + (f"; {len(val)} validation crops" if val else ""), file=sys.stderr, flush=True)
    info = {"network": str(network), "sample_threshold": args.sample_threshold, "datasets": [str(d) for d in args.dataset],
            "validation": [str(d) for d in args.validation], "every": args.every, "jitter": args.jitter,
            "background": args.background, "class_counts": counts, **hard, **detector_settings}
    report = {**roi.train(train, out, settings, val, info=info), **info}
    _report(args, report, f"wrote {args.out}: {settings.epochs} epochs, {report['seconds']:.0f} s")
    return 0


def _train_cnn(args: argparse.Namespace) -> int:
    from sarbot.victims.learned import cnn

    ck = _checks()
    if args.zoom is not None and not 0.25 <= args.zoom[0] <= args.zoom[1] <= 4.0:
        raise SystemExit(f"--zoom needs 0.25 <= LO <= HI <= 4, got {list(map(float, args.zoom))}")
    given = _net_settings(args, ("epochs", "batch", "lr", "width", "seed", "threads", "zoom"))
    detector_settings = _thresholds(args, ("threshold", "track_threshold"))
    if "zoom" in given:
        given["zoom"] = tuple(given["zoom"])
    settings = cnn.TrainSettings(**given)
    out = ck.output_file(args.out, "--out", args.overwrite, ONNX_SUFFIX, "an ONNX file name (MODEL.onnx; MODEL.json beside it)",
                         beside=(".json",))
    ckpt = out.with_suffix(out.suffix + ".ckpt.pt")
    if ckpt.is_dir():
        raise ValueError(f"--out {out}: its checkpoint {ckpt} is a folder; expected none there, or the file a stopped run left")
    if ckpt.exists() and not args.restart:
        cnn.read_checkpoint(ckpt)  # one that cannot be resumed is named before any frame is read
    args.dataset, args.validation = _train_and_validation(args, "sim")
    _check_datasets(args.dataset + args.validation, cnn.CLASSES)
    _needs_torch("train-cnn")
    images, boxes = cnn.load_frames(list(args.dataset), args.every, log=sys.stderr)
    val = cnn.load_frames(list(args.validation), args.every, log=sys.stderr) if args.validation else None
    print(f"{len(images)} training frames, {sum(len(b) for b in boxes)} boxes"
          + (f"; {len(val[0])} validation frames" if val else ""), file=sys.stderr, flush=True)
    info = {"datasets": [str(d) for d in args.dataset], "validation": [str(d) for d in args.validation], "every": args.every,
            **detector_settings}
    report = {**cnn.train(images, boxes, out, settings, val, restart=args.restart, info=info), **info}
    if args.json:
        from sarbot.cli._common import print_json

        print_json(report)
    else:
        print(f"wrote {args.out}: {settings.epochs} epochs, {report['seconds']:.0f} s")
    return 0


def _bench_detect(args: argparse.Namespace) -> int:
    from sarbot.bench.victims import bench_detection
    from sarbot.config import load_config

    _checks().whole("--frames", args.frames, 1)
    rows = bench_detection(Path(args.dataset), load_config(args.config), args.frames)
    if args.json:
        print_json({"detection": rows})
    else:
        for r in rows:
            print(f"{r['detector']:16s} {'stereo-guided' if r['stereo_guided'] else 'whole frame':13s} "
                  f"{r['ms_median']:7.1f} ms median  {r['ms_p90']:7.1f} ms p90  ({r['frames']} frames)")
    return 0


def _bench_train(args: argparse.Namespace) -> int:
    from sarbot.bench.victims import bench_training

    _checks().whole("--jobs", args.jobs, 1, MAX_JOBS)
    rows = bench_training(args.jobs)
    if args.json:
        print_json({"stages": rows, "total_s": round(sum(r["total_s"] for r in rows), 2)})
        return 0
    cols = list(rows[0])
    print("  ".join(f"{c:>10s}" for c in cols))
    for r in rows:
        print("  ".join(f"{r[c]:>10}" for c in cols))
    print(f"total {sum(r['total_s'] for r in rows):.1f} s")
    return 0


def add_bench(bsub) -> None:
    """``sarbot bench detect DATASET`` (the detector's ms per frame) and ``sarbot bench train-cascade``."""
    b = bsub.add_parser("detect", help="ms per 640x480 frame of the victim detector and its parts (an export with right/ and calib.yaml)")
    b.add_argument("dataset")
    b.add_argument("--frames", type=int, default=30)
    b.add_argument("--json", action="store_true")
    b.set_defaults(func=_bench_detect)
    b = bsub.add_parser("train-cascade", help="train a fixed small cascade and print the time per stage")
    b.add_argument("--jobs", type=int, default=2)
    b.add_argument("--json", action="store_true")
    b.set_defaults(func=_bench_train)


def add_eval(esub) -> None:
    """``sarbot eval victims DATASET`` (detection figures) and ``sarbot eval tracking DRIVE ...``."""
    e = esub.add_parser("victims", help="recall / precision / false positives per image on a YOLO dataset")
    e.add_argument("dataset")
    e.add_argument("--cascade", help="lying-body (head-left) cascade XML")
    e.add_argument("--no-upper-body", action="store_true")
    e.add_argument("--verifier", help="verifier model (default: config, else the shipped one)")
    e.add_argument("--no-verify", action="store_true", help="without the verifiers: every window of the cascades' stages")
    e.add_argument("--no-lying", action="store_true", help="OpenCV's upper-body cascade alone (the baseline)")
    e.add_argument("--stereo", action="store_true", help="stereo-guided search (needs right/ and calib.yaml)")
    e.add_argument("--limit", type=int, help="first N images only")
    e.add_argument("--pr-curve", metavar="FILE.png", help="draw precision against recall and recall against FP per image (IoU >= 0.5)")
    e.add_argument("--overwrite", action="store_true", help="replace an existing --pr-curve picture")
    e.add_argument("--across-only", action="store_true",
                   help="count only the boxes lying across the view (at least 1.3 times as wide as tall); the others don't care")
    _dataset_args(e, "the dataset")
    _network_args(e)
    e.add_argument("--json", action="store_true")
    e.set_defaults(func=_eval)
    e = esub.add_parser("tracking", help="tracking and victim positions on exported drives (poses, stereo, truth)")
    e.add_argument("dataset", nargs="+", help="'sarbot sim export-victims' directories")
    e.add_argument("--cascade", help="lying-body (head-left) cascade XML")
    e.add_argument("--no-upper-body", action="store_true")
    e.add_argument("--verifier", help="verifier model (default: config, else the shipped one)")
    e.add_argument("--no-verify", action="store_true", help="without the verifiers: every window of the cascades' stages")
    e.add_argument("--match-m", type=float, default=2.0, help="a report within this of a person finds them (m)")
    e.add_argument("--limit", type=int, help="first N frames of each drive")
    e.add_argument("--pose", nargs="+", choices=["fused", "gps", "truth"], default=["fused"],
                   help="robot pose sources to place victims with, each scored on the same detections (the first gives "
                        "the top-level figures): fused = odometry, GPS and compass filtered (default); gps = each fix and "
                        "heading alone; truth = the simulator's")
    e.add_argument("--true-pose", action="store_true", help="the same as --pose truth")
    e.add_argument("--out", metavar="DIR", help="write a map of each drive there (DRIVE_map.png: paths, people, reports)")
    e.add_argument("--overwrite", action="store_true", help="replace maps already in --out DIR")
    _network_args(e)
    e.add_argument("--json", action="store_true")
    e.set_defaults(func=_track_eval)
