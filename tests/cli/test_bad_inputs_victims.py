"""Bad inputs to the victims commands, as a hostile but ordinary user types them (issue 20).

``sarbot victims detect|train|train-verifier|train-cnn|train-box-head``, ``sarbot eval victims|tracking``
and ``sarbot bench detect|train-cascade``: missing, empty, corrupt, truncated and random files, a
folder where a file belongs and the other way round, outputs that exist or cannot be written,
numbers out of range or not finite, label boxes that cannot be. Each case must end in one line on
stderr naming the flag or file (no traceback), an exit code other than 0, and no output left
behind (old outputs untouched). Case ids start with the command ("victims-detect-",
"eval-victims-", ...) so they can be counted per command (docs/faults.md, "Bad input: victims").
"""

from __future__ import annotations

import hashlib
import json
import os
import shlex
import shutil
import subprocess
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from sarbot.cli import main
from sarbot.victims.shipped import MODEL_DIR

SIM_CLASSES = "head-left\nhead-right\nother-pose\nstanding\n"


# ---------------------------------------------------------------- the data every case starts from


def make_base(root: Path) -> dict[str, Path]:
    """A tiny YOLO dataset (6 images 160 x 120), a tiny exported drive (3 stereo frames with calibration,
    poses and truth) and an image; the shipped models stand in for good model files."""
    import cv2
    import numpy as np

    from sarbot.config import CameraConfig
    from sarbot.perception.camera import StereoCamera
    from sarbot.victims.synthetic import make_yolo_dataset, textured

    ds = make_yolo_dataset(root / "ds", n_images=6, seed=1)
    drive = root / "drive"
    for d in ("images", "labels", "right"):
        (drive / d).mkdir(parents=True)
    (drive / "classes.txt").write_text(SIM_CLASSES)
    StereoCamera.from_config(CameraConfig()).scaled(160, 120).to_yaml(drive / "calib.yaml")
    rng = np.random.default_rng(2)
    with open(drive / "poses.jsonl", "w") as fp:
        for i in range(3):
            img = textured(rng, 120, 160)
            cv2.imwrite(str(drive / "images" / f"{i:06d}.png"), cv2.cvtColor(img, cv2.COLOR_GRAY2BGR))
            cv2.imwrite(str(drive / "right" / f"{i:06d}.png"), cv2.cvtColor(np.roll(img, -2, axis=1), cv2.COLOR_GRAY2BGR))
            (drive / "labels" / f"{i:06d}.txt").write_text("")
            fp.write(json.dumps({"frame": i, "image": f"images/{i:06d}.png", "segment": "drive", "stamp_ns": i * 10**8,
                                 "x": 0.5 * i, "y": 0.0, "yaw": 0.0, "gps_east_m": 0.5 * i, "gps_north_m": 0.0,
                                 "heading_rad": 0.0, "odom_x": 0.5 * i, "odom_y": 0.0, "odom_yaw": 0.0, "boxes": []}) + "\n")
    (drive / "victims.json").write_text(json.dumps({"datum": {"lat_deg": 48.0, "lon_deg": 11.0, "alt_m": 500.0},
                                                    "people": [{"id": 0, "kind": "prone", "victim": True,
                                                                "east_m": 5.0, "north_m": 1.0}]}))
    return {"ds": ds, "drive": drive, "img": ds / "images" / "0000.png"}


@dataclass
class Env:
    """What a case's command line and setup see: ``tmp`` (the case's own folder) and the shared inputs."""

    tmp: Path
    base: dict[str, Path]
    cleanups: list[Callable] = field(default_factory=list)

    @property
    def fmt(self) -> dict[str, str]:
        return {"tmp": str(self.tmp), **{k: str(v) for k, v in self.base.items()},
                "cascade": str(MODEL_DIR / "lying_head_left.xml"), "verifier": str(MODEL_DIR / "lying_verifier.xml"),
                "net": str(MODEL_DIR / "victims_cnn.onnx"), "head": str(MODEL_DIR / "victims_cnn_box_head.onnx"),
                "netver": str(MODEL_DIR / "victims_cnn_verifier.xml")}

    def path(self, rel: str) -> Path:
        return self.tmp / rel


# ---------------------------------------------------------------- setups: files in the case's folder


def write(rel: str, data: bytes | str = b"old output\n"):
    def setup(env: Env) -> None:
        p = env.path(rel)
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(data.encode() if isinstance(data, str) else data)

    return setup


def random_bytes(rel: str, n: int = 3000):
    import random

    return write(rel, random.Random(rel).randbytes(n))


def folder(rel: str):
    return lambda env: env.path(rel).mkdir(parents=True, exist_ok=True)


def copy_of(src: str, rel: str, cut: float | None = None):
    """A copy of ``src`` (a placeholder name or a path) at ``rel``; with ``cut`` only that share of its bytes (truncated)."""

    def setup(env: Env) -> None:
        s = Path(env.fmt.get(src, src))
        d = env.path(rel)
        d.parent.mkdir(parents=True, exist_ok=True)
        if s.is_dir():
            shutil.copytree(s, d)
        elif cut is None:
            shutil.copy(s, d)
        else:
            data = s.read_bytes()
            d.write_bytes(data[: int(len(data) * cut)])

    return setup


def model_pair(src: str, rel: str, onnx: Callable | None = None, meta=None):
    """A copy of a shipped ONNX model and its .json at ``rel`` (``rel``.onnx, ``rel``.json); ``onnx``: a setup
    writing the .onnx instead; ``meta``: the .json's text (or a function of the shipped one's dict)."""

    def setup(env: Env) -> None:
        s = Path(env.fmt[src])
        d = env.path(rel + ".onnx")
        d.parent.mkdir(parents=True, exist_ok=True)
        if onnx is not None:
            onnx(env)
        else:
            shutil.copy(s, d)
        side = json.loads(s.with_suffix(".json").read_text())
        text = meta(side) if callable(meta) else meta
        d.with_suffix(".json").write_text(json.dumps(side) if text is None else (text if isinstance(text, str) else json.dumps(text)))

    return setup


def dataset(rel: str = "ds", src: str = "ds", labels: dict[int, str] | None = None, classes: str | bytes | None = None,
            edit: Callable | None = None):
    """A copy of a dataset with label files replaced (image number -> text), classes.txt replaced, or ``edit(root)``."""

    def setup(env: Env) -> None:
        root = env.path(rel)
        shutil.copytree(env.fmt[src], root)
        for i, text in (labels or {}).items():
            (root / "labels" / f"{i:04d}.txt" if src == "ds" else root / "labels" / f"{i:06d}.txt").write_text(text)
        if classes is not None:
            (root / "classes.txt").write_bytes(classes.encode() if isinstance(classes, str) else classes)
        if edit is not None:
            edit(root)

    return setup


def read_only(rel: str):
    """A folder no file can be created in (as root, whom permissions do not stop: an immutable folder)."""

    def setup(env: Env) -> None:
        d = env.path(rel)
        d.mkdir(parents=True, exist_ok=True)
        if os.geteuid() == 0:
            if not shutil.which("chattr") or subprocess.run(["chattr", "+i", str(d)], capture_output=True, check=False).returncode:
                pytest.skip("no read-only folder for root here (chattr +i)")
            env.cleanups.append(lambda: subprocess.run(["chattr", "-i", str(d)], capture_output=True, check=False))
        else:
            d.chmod(0o555)
            env.cleanups.append(lambda: d.chmod(0o755))

    return setup


def _first_stages(env: Env, n: int, rel: str) -> None:
    """The shipped cascade's first ``n`` stages at ``rel``."""
    from sarbot.victims.cascade.xml import read_cascade, write_cascade

    write_cascade(read_cascade(env.fmt["cascade"]).truncated(n).compact(), env.path(rel))


def both(*setups):
    def setup(env: Env) -> None:
        for s in setups:
            s(env)

    return setup


def _rm(rel: str):
    def edit(root: Path) -> None:
        p = root / rel
        shutil.rmtree(p) if p.is_dir() else p.unlink()

    return edit


def _poses(transform: Callable[[list[dict]], list] | None = None, text: str | None = None):
    """A copy of the drive (``drive/``) with poses.jsonl rewritten: ``text``, or ``transform(records)`` as JSON lines."""

    def edit(root: Path) -> None:
        p = root / "poses.jsonl"
        if text is not None:
            p.write_text(text)
            return
        recs = [json.loads(line) for line in p.read_text().splitlines()]
        p.write_text("".join(json.dumps(r) + "\n" for r in transform(recs)))

    return dataset("drive", "drive", edit=edit)


def _victims(data) -> Callable:
    return dataset("drive", "drive", edit=lambda root: (root / "victims.json").write_text(data if isinstance(data, str) else json.dumps(data)))


# ---------------------------------------------------------------- the cases


@dataclass(frozen=True)
class Case:
    id: str
    argv: str  # the command line after ``sarbot``, with {placeholders} (Env.fmt)
    names: str  # what the error must name: the flag or the file (placeholders allowed)
    expect: str  # a piece of the one-line error (what was wrong or what was expected)
    setup: Callable | None = None
    argparse: bool = False  # argparse's own error: a usage line, then the error
    got: str | None = None  # the value the error says it got ("FLAG must be ..., got VALUE")


C = Case
DET = "victims detect {img} --no-network"
TRAIN = "victims train {ds} --out {tmp}/c.xml --width 24 --height 8 --stages 1 --num-neg 50 --features 100 --max-weak 2 --jobs 1"
TV = "victims train-verifier {ds} --validation {ds} --out {tmp}/v.xml --cascade {cascade} --jobs 1"
TVN = "victims train-verifier {ds} --validation {ds} --out {tmp}/v.xml --network {net} --jobs 1"
CNN = "victims train-cnn {ds} --out {tmp}/n.onnx --epochs 1 --batch 2 --width 4"
BH = "victims train-box-head {ds} --out {tmp}/h.onnx --epochs 1 --batch 2 --width 4"
EV = "eval victims {ds} --no-network --no-upper-body"
ET = "eval tracking {drive} --no-network --no-upper-body"
BD = "bench detect {drive}"

CASES = [
    # ------------------------------------------------------------ sarbot victims detect
    C("victims-detect-image-missing", "victims detect {tmp}/none.png", "{tmp}/none.png", "no such file"),
    C("victims-detect-image-empty", "victims detect {tmp}/e.png", "{tmp}/e.png", "is empty", write("e.png", b"")),
    C("victims-detect-image-random", "victims detect {tmp}/r.png", "{tmp}/r.png", "not an image", random_bytes("r.png")),
    C("victims-detect-image-truncated", "victims detect {tmp}/t.png", "{tmp}/t.png", "not an image", copy_of("img", "t.png", 0.3)),
    C("victims-detect-image-text", "victims detect {tmp}/t.png", "{tmp}/t.png", "not an image", write("t.png", "hello\n")),
    C("victims-detect-image-folder", "victims detect {tmp}", "{tmp}", "is a folder"),
    C("victims-detect-out-folder", DET + " --out {tmp}", "--out", "is a folder"),
    C("victims-detect-out-exists", DET + " --out {tmp}/old.png", "--out", "already exists", write("old.png")),
    C("victims-detect-out-no-type", DET + " --out {tmp}/boxes", "--out", "expected an image file name"),
    C("victims-detect-out-wrong-type", DET + " --out {tmp}/boxes.txt", "--out", "expected an image file name"),
    C("victims-detect-out-under-a-file", DET + " --out {tmp}/f.txt/b.png", "--out", "is a file", write("f.txt", "x")),
    C("victims-detect-out-read-only", DET + " --out {tmp}/ro/b.png", "--out", "cannot be written to", read_only("ro")),
    C("victims-detect-cascade-missing", DET + " --cascade {tmp}/none.xml", "{tmp}/none.xml", "no such file"),
    C("victims-detect-cascade-empty", DET + " --cascade {tmp}/e.xml", "{tmp}/e.xml", "is empty", write("e.xml", b"")),
    C("victims-detect-cascade-truncated", DET + " --cascade {tmp}/t.xml", "{tmp}/t.xml", "not an OpenCV cascade",
      copy_of("cascade", "t.xml", 0.5)),
    C("victims-detect-cascade-random", DET + " --cascade {tmp}/r.xml", "{tmp}/r.xml", "not an OpenCV cascade", random_bytes("r.xml")),
    C("victims-detect-cascade-folder", DET + " --cascade {tmp}", "{tmp}", "is a folder"),
    C("victims-detect-cascade-is-verifier", DET + " --cascade {verifier}", "{verifier}", "not an OpenCV cascade"),
    C("victims-detect-cascade-is-image", DET + " --cascade {img}", "{img}", "not an OpenCV cascade"),
    C("victims-detect-cascade-json", DET + " --cascade {tmp}/c.xml", "{tmp}/c.xml", "not an OpenCV cascade", write("c.xml", "[]")),
    C("victims-detect-cascade-xml-not-cascade", DET + " --cascade {tmp}/c.xml", "{tmp}/c.xml", "not an OpenCV cascade",
      write("c.xml", '<?xml version="1.0"?>\n<opencv_storage><a>1</a></opencv_storage>\n')),
    C("victims-detect-verifier-missing", DET + " --cascade {cascade} --verifier {tmp}/none.xml", "{tmp}/none.xml", "no such file"),
    C("victims-detect-verifier-empty", DET + " --verifier {tmp}/e.xml", "{tmp}/e.xml", "is empty", write("e.xml", b"")),
    C("victims-detect-verifier-truncated", DET + " --verifier {tmp}/t.xml", "{tmp}/t.xml", "not readable",
      copy_of("verifier", "t.xml", 0.5)),
    C("victims-detect-verifier-random", DET + " --verifier {tmp}/r.xml", "{tmp}/r.xml", "not readable", random_bytes("r.xml")),
    C("victims-detect-verifier-folder", DET + " --verifier {tmp}", "{tmp}", "is a folder"),
    C("victims-detect-verifier-is-cascade", DET + " --verifier {cascade}", "{cascade}", "not a sarbot verifier"),
    C("victims-detect-verifier-of-network", DET + " --verifier {netver}", "{netver}", "network"),
    C("victims-detect-cascade-fewer-stages-than-verifier", DET + " --cascade {tmp}/two.xml --verifier {verifier}", "{tmp}/two.xml",
      "trained on the first", lambda env: _first_stages(env, 2, "two.xml")),
    C("victims-detect-network-missing", "victims detect {img} --network {tmp}/none.onnx", "{tmp}/none.onnx", "no such file"),
    C("victims-detect-network-folder", "victims detect {img} --network {tmp}", "{tmp}", "is a folder"),
    C("victims-detect-network-empty", "victims detect {img} --network {tmp}/n.onnx", "{tmp}/n.onnx", "is empty",
      model_pair("net", "n", onnx=write("n.onnx", b""))),
    C("victims-detect-network-random", "victims detect {img} --network {tmp}/n.onnx", "{tmp}/n.onnx", "not a model ONNX Runtime can run",
      model_pair("net", "n", onnx=random_bytes("n.onnx"))),
    C("victims-detect-network-truncated", "victims detect {img} --network {tmp}/n.onnx", "{tmp}/n.onnx",
      "not a model ONNX Runtime can run", model_pair("net", "n", onnx=copy_of("net", "n.onnx", 0.5))),
    C("victims-detect-network-json-missing", "victims detect {img} --network {tmp}/n.onnx", "{tmp}/n.json", "no such file",
      copy_of("net", "n.onnx")),
    C("victims-detect-network-json-garbage", "victims detect {img} --network {tmp}/n.onnx", "{tmp}/n.json", "not JSON",
      model_pair("net", "n", meta="{not json")),
    C("victims-detect-network-json-array", "victims detect {img} --network {tmp}/n.onnx", "{tmp}/n.json", "holds an empty array",
      model_pair("net", "n", meta="[]")),
    C("victims-detect-network-json-empty-object", "victims detect {img} --network {tmp}/n.onnx", "{tmp}/n.json", "format",
      model_pair("net", "n", meta="{}")),
    C("victims-detect-network-json-other-format", "victims detect {img} --network {tmp}/n.onnx", "{tmp}/n.json", "format 7",
      model_pair("net", "n", meta=lambda m: {**m, "format": 7})),
    C("victims-detect-network-is-box-head", "victims detect {img} --network {head}", "victims_cnn_box_head.json", "input_size"),
    C("victims-detect-network-onnx-of-box-head", "victims detect {img} --network {tmp}/n.onnx", "{tmp}/n.onnx", "inputs",
      model_pair("net", "n", onnx=copy_of("head", "n.onnx"))),
    C("victims-detect-network-is-cascade", "victims detect {img} --network {cascade}", "lying_head_left.json", "no such file"),

    # ------------------------------------------------------------ sarbot victims train
    C("victims-train-dataset-missing", TRAIN.replace("{ds}", "{tmp}/none"), "{tmp}/none", "no such folder"),
    C("victims-train-dataset-is-file", TRAIN.replace("{ds}", "{img}"), "{img}", "is a file"),
    C("victims-train-dataset-no-images", TRAIN.replace("{ds}", "{tmp}/d"), "images", "no images/ folder", folder("d")),
    C("victims-train-dataset-images-empty", TRAIN.replace("{ds}", "{tmp}/d"), "{tmp}/d/images", "holds no images",
      both(folder("d/images"), folder("d/labels"))),
    C("victims-train-dataset-no-labels", TRAIN.replace("{ds}", "{tmp}/ds"), "labels", "no labels/ folder", dataset(edit=_rm("labels"))),
    C("victims-train-label-nan", TRAIN.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt", "not a finite number",
      dataset(labels={0: "0 nan 0.5 0.2 0.1\n"})),
    C("victims-train-label-outside", TRAIN.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt", "outside the image",
      dataset(labels={0: "0 1.5 0.5 0.2 0.1\n"})),
    C("victims-train-label-zero-size", TRAIN.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt", "size",
      dataset(labels={0: "0 0.5 0.5 0 0.1\n"})),
    C("victims-train-classes-unknown", TRAIN + " --classes sitting", "--classes", "unknown class 'sitting'"),
    C("victims-train-classes-empty", TRAIN + " --classes ''", "--classes", "empty"),
    C("victims-train-classes-number-out-of-range", TRAIN + " --classes 5", "--classes", "class 5"),
    C("victims-train-mirror-classes-unknown", TRAIN + " --mirror-classes nobody", "--mirror-classes", "unknown class 'nobody'"),
    C("victims-train-negatives-missing", TRAIN + " --negatives {tmp}/none", "--negatives", "no such folder"),
    C("victims-train-negatives-is-file", TRAIN + " --negatives {img}", "--negatives", "is a file"),
    C("victims-train-negatives-empty", TRAIN + " --negatives {tmp}/neg", "--negatives", "holds no images", folder("neg")),
    C("victims-train-negatives-corrupt-image", TRAIN + " --negatives {tmp}/neg", "{tmp}/neg/bad.png", "not an image",
      both(copy_of("img", "neg/good.png"), random_bytes("neg/bad.png"))),
    C("victims-train-out-folder", TRAIN.replace("{tmp}/c.xml", "{tmp}"), "--out", "is a folder"),
    C("victims-train-out-exists", TRAIN, "--out", "already exists", write("c.xml")),
    C("victims-train-out-under-a-file", TRAIN.replace("{tmp}/c.xml", "{tmp}/f/c.xml"), "--out", "is a file", write("f")),
    C("victims-train-out-read-only", TRAIN.replace("{tmp}/c.xml", "{tmp}/ro/c.xml"), "--out", "cannot be written to", read_only("ro")),
    C("victims-train-width-zero", TRAIN + " --width 0", "--width", "must be", got="0"),
    C("victims-train-width-negative", TRAIN + " --width -4", "--width", "must be", got="-4"),
    C("victims-train-width-below-6", TRAIN + " --width 5", "--width", "must be", got="5"),
    C("victims-train-width-huge", TRAIN + " --width 100000", "--width", "must be", got="100000"),
    C("victims-train-height-zero", TRAIN + " --height 0", "--height", "must be", got="0"),
    C("victims-train-height-huge", TRAIN + " --height 5000", "--height", "must be", got="5000"),
    C("victims-train-stages-zero", TRAIN + " --stages 0", "--stages", "must be", got="0"),
    C("victims-train-stages-negative", TRAIN + " --stages -1", "--stages", "must be", got="-1"),
    C("victims-train-min-hit-rate-zero", TRAIN + " --min-hit-rate 0", "--min-hit-rate", "must be", got="0"),
    C("victims-train-min-hit-rate-above-1", TRAIN + " --min-hit-rate 2", "--min-hit-rate", "must be", got="2"),
    C("victims-train-min-hit-rate-nan", TRAIN + " --min-hit-rate nan", "--min-hit-rate", "must be", got="nan"),
    C("victims-train-max-false-alarm-zero", TRAIN + " --max-false-alarm 0", "--max-false-alarm", "must be", got="0"),
    C("victims-train-max-false-alarm-one", TRAIN + " --max-false-alarm 1", "--max-false-alarm", "must be", got="1"),
    C("victims-train-max-false-alarm-inf", TRAIN + " --max-false-alarm inf", "--max-false-alarm", "must be", got="inf"),
    C("victims-train-max-false-alarm-negative", TRAIN + " --max-false-alarm -0.5", "--max-false-alarm", "must be", got="-0.5"),
    C("victims-train-max-weak-zero", TRAIN + " --max-weak 0", "--max-weak", "must be", got="0"),
    C("victims-train-max-weak-negative", TRAIN + " --max-weak -3", "--max-weak", "must be", got="-3"),
    C("victims-train-num-neg-zero", TRAIN + " --num-neg 0", "--num-neg", "must be", got="0"),
    C("victims-train-num-neg-negative", TRAIN + " --num-neg -10", "--num-neg", "must be", got="-10"),
    C("victims-train-features-zero", TRAIN + " --features 0", "--features", "must be", got="0"),
    C("victims-train-max-per-image-zero", TRAIN + " --max-per-image 0", "--max-per-image", "must be", got="0"),
    C("victims-train-max-per-image-negative", TRAIN + " --max-per-image -1", "--max-per-image", "must be", got="-1"),
    C("victims-train-jitter-negative", TRAIN + " --jitter -1", "--jitter", "must be", got="-1"),
    C("victims-train-jitter-huge", TRAIN + " --jitter 1000000", "--jitter", "must be", got="1000000"),
    C("victims-train-seed-negative", TRAIN + " --seed -1", "--seed", "must be", got="-1"),
    C("victims-train-seed-huge", TRAIN + " --seed 100000000000000000000", "--seed", "must be", got="100000000000000000000"),
    C("victims-train-bins-negative", TRAIN + " --bins -1", "--bins", "must be 0", got="-1"),
    C("victims-train-bins-one", TRAIN + " --bins 1", "--bins", "must be 0", got="1"),
    C("victims-train-bins-huge", TRAIN + " --bins 100000", "--bins", "must be 0", got="100000"),
    C("victims-train-jobs-zero", TRAIN + " --jobs 0", "--jobs", "must be", got="0"),
    C("victims-train-jobs-negative", TRAIN + " --jobs -2", "--jobs", "must be", got="-2"),
    C("victims-train-jobs-huge", TRAIN + " --jobs 100000", "--jobs", "must be", got="100000"),
    C("victims-train-width-not-a-number", TRAIN + " --width wide", "--width", "invalid int value", argparse=True),
    C("victims-train-checkpoint-state-garbage", TRAIN, "{tmp}/c.xml.ckpt/state.json", "not JSON",
      both(copy_of("cascade", "c.xml.ckpt/cascade.xml"), write("c.xml.ckpt/state.json", "{oops"))),
    C("victims-train-checkpoint-state-array", TRAIN, "{tmp}/c.xml.ckpt/state.json", "holds an empty array",
      both(copy_of("cascade", "c.xml.ckpt/cascade.xml"), write("c.xml.ckpt/state.json", "[]"))),
    C("victims-train-checkpoint-state-no-params", TRAIN, "{tmp}/c.xml.ckpt/state.json", "params",
      both(copy_of("cascade", "c.xml.ckpt/cascade.xml"), write("c.xml.ckpt/state.json", "{}"))),
    C("victims-train-checkpoint-cascade-truncated", TRAIN, "{tmp}/c.xml.ckpt/cascade.xml", "checkpoint",
      both(copy_of("cascade", "c.xml.ckpt/cascade.xml", 0.3), write("c.xml.ckpt/state.json", "{}"))),

    # ------------------------------------------------------------ sarbot victims train-verifier
    C("victims-train-verifier-dataset-missing", TV.replace("{ds} --val", "{tmp}/none --val"), "{tmp}/none", "no such folder"),
    C("victims-train-verifier-validation-missing", TV.replace("--validation {ds}", "--validation {tmp}/none"), "{tmp}/none",
      "no such folder"),
    C("victims-train-verifier-validation-no-images", TV.replace("--validation {ds}", "--validation {tmp}/d"), "images",
      "no images/ folder", folder("d")),
    C("victims-train-verifier-out-exists", TV, "--out", "already exists", write("v.xml")),
    C("victims-train-verifier-out-folder", TV.replace("{tmp}/v.xml", "{tmp}"), "--out", "is a folder"),
    C("victims-train-verifier-out-read-only", TV.replace("{tmp}/v.xml", "{tmp}/ro/v.xml"), "--out", "cannot be written to",
      read_only("ro")),
    C("victims-train-verifier-cascade-missing", TV.replace("{cascade}", "{tmp}/none.xml"), "{tmp}/none.xml", "no such file"),
    C("victims-train-verifier-cascade-truncated", TV.replace("{cascade}", "{tmp}/t.xml"), "{tmp}/t.xml", "not an OpenCV cascade",
      copy_of("cascade", "t.xml", 0.5)),
    C("victims-train-verifier-cascade-random", TV.replace("{cascade}", "{tmp}/r.xml"), "{tmp}/r.xml", "not an OpenCV cascade",
      random_bytes("r.xml")),
    C("victims-train-verifier-network-missing", TVN.replace("{net}", "{tmp}/none.onnx"), "{tmp}/none.onnx", "no such file"),
    C("victims-train-verifier-network-random", TVN.replace("{net}", "{tmp}/n.onnx"), "{tmp}/n.onnx", "not a model ONNX Runtime",
      model_pair("net", "n", onnx=random_bytes("n.onnx"))),
    C("victims-train-verifier-candidate-threshold-zero", TVN + " --candidate-threshold 0", "--candidate-threshold", "must be", got="0"),
    C("victims-train-verifier-candidate-threshold-nan", TVN + " --candidate-threshold nan", "--candidate-threshold",
      "must be in (0, 1)", got="nan"),
    C("victims-train-verifier-candidate-threshold-without-network", TV + " --candidate-threshold 0.3", "--candidate-threshold",
      "--network"),
    C("victims-train-verifier-sample-threshold-one", TVN + " --sample-threshold 1", "--sample-threshold", "must be", got="1"),
    C("victims-train-verifier-sample-threshold-without-network", TV + " --sample-threshold 0.3", "--sample-threshold", "--network"),
    C("victims-train-verifier-stages-zero", TV + " --stages 0", "--stages", "must be", got="0"),
    C("victims-train-verifier-stages-negative", TV + " --stages -2", "--stages", "must be", got="-2"),
    C("victims-train-verifier-stages-beyond-cascade", TV + " --stages 999", "--stages", "stages"),
    C("victims-train-verifier-min-neighbors-negative", TV + " --min-neighbors -1", "--min-neighbors", "must be", got="-1"),
    C("victims-train-verifier-classes-unknown", TV + " --classes nobody", "--classes", "unknown class 'nobody'"),
    C("victims-train-verifier-keep-zero", TV + " --keep 0", "--keep", "must be", got="0"),
    C("victims-train-verifier-keep-above-one", TV + " --keep 1.5", "--keep", "must be", got="1.5"),
    C("victims-train-verifier-keep-nan", TV + " --keep nan", "--keep", "must be", got="nan"),
    C("victims-train-verifier-threshold-nan", TV + " --threshold nan", "--threshold", "must be", got="nan"),
    C("victims-train-verifier-threshold-inf", TV + " --threshold inf", "--threshold", "must be", got="inf"),
    C("victims-train-verifier-weak-zero", TV + " --weak 0", "--weak", "must be", got="0"),
    C("victims-train-verifier-weak-huge", TV + " --weak 1000000000", "--weak", "must be", got="1000000000"),
    C("victims-train-verifier-depth-zero", TV + " --depth 0", "--depth", "must be", got="0"),
    C("victims-train-verifier-depth-huge", TV + " --depth 1000", "--depth", "must be", got="1000"),
    C("victims-train-verifier-patch-zero", TV + " --patch 0 0", "--patch", "multiples of 8"),
    C("victims-train-verifier-patch-odd", TV + " --patch 20 16", "--patch", "multiples of 8"),
    C("victims-train-verifier-patch-negative", TV + " --patch -16 16", "--patch", "multiples of 8"),
    C("victims-train-verifier-patch-huge", TV + " --patch 8000 8000", "--patch", "at most"),
    C("victims-train-verifier-context-below-one", TV + " --context 0.5", "--context", "must be", got="0.5"),
    C("victims-train-verifier-context-nan", TV + " --context nan", "--context", "must be", got="nan"),
    C("victims-train-verifier-context-inf", TV + " --context inf", "--context", "must be", got="inf"),
    C("victims-train-verifier-max-negatives-zero", TV + " --max-negatives 0", "--max-negatives", "must be", got="0"),
    C("victims-train-verifier-max-negatives-negative", TV + " --max-negatives -5", "--max-negatives", "must be", got="-5"),
    C("victims-train-verifier-seed-negative", TV + " --seed -1", "--seed", "must be", got="-1"),
    C("victims-train-verifier-ridge-negative", TV + " --ridge -1", "--ridge", "must be", got="-1"),
    C("victims-train-verifier-ridge-nan", TV + " --ridge nan", "--ridge", "must be", got="nan"),
    C("victims-train-verifier-jobs-zero", TV + " --jobs 0", "--jobs", "must be", got="0"),
    C("victims-train-verifier-jobs-huge", TV + " --jobs 100000", "--jobs", "must be", got="100000"),
    C("victims-train-verifier-samples-folder", TV + " --samples {tmp}", "--samples", "is a folder"),
    C("victims-train-verifier-samples-random", TV + " --samples {tmp}/s.npz", "{tmp}/s.npz", "not a samples file",
      random_bytes("s.npz")),
    C("victims-train-verifier-samples-empty", TV + " --samples {tmp}/s.npz", "{tmp}/s.npz", "is empty", write("s.npz", b"")),
    C("victims-train-verifier-samples-other-npz", TV + " --samples {tmp}/s.npz", "{tmp}/s.npz", "not a samples file",
      lambda env: __import__("numpy").savez(env.path("s.npz"), a=[1, 2])),
    C("victims-train-verifier-stereo-without-right", TV + " --stereo", "right", "stereo-guided search needs"),
    C("victims-train-verifier-cascade-with-network", TVN + " --cascade {cascade}", "--cascade", "with --network"),
    C("victims-train-verifier-stages-with-network", TVN + " --stages 3", "--stages", "with --network"),

    # ------------------------------------------------------------ sarbot victims train-cnn
    C("victims-train-cnn-dataset-missing", CNN.replace("{ds}", "{tmp}/none"), "{tmp}/none", "no such folder"),
    C("victims-train-cnn-dataset-other-classes", CNN.replace("{ds}", "{tmp}/ds"), "{tmp}/ds", "not the sim's classes",
      dataset(classes="cat\ndog\n")),
    C("victims-train-cnn-validation-missing", CNN + " --validation {tmp}/none", "{tmp}/none", "no such folder"),
    C("victims-train-cnn-out-exists", CNN, "--out", "already exists", write("n.onnx")),
    C("victims-train-cnn-out-json-exists", CNN, "--out", "already exists", write("n.json")),
    C("victims-train-cnn-out-folder", CNN.replace("{tmp}/n.onnx", "{tmp}"), "--out", "is a folder"),
    C("victims-train-cnn-out-not-onnx", CNN.replace("n.onnx", "n.json"), "--out", ".onnx"),
    C("victims-train-cnn-out-read-only", CNN.replace("{tmp}/n.onnx", "{tmp}/ro/n.onnx"), "--out", "cannot be written to",
      read_only("ro")),
    C("victims-train-cnn-every-zero", CNN + " --every 0", "--every", "must be", got="0"),
    C("victims-train-cnn-every-negative", CNN + " --every -1", "--every", "must be", got="-1"),
    C("victims-train-cnn-epochs-zero", CNN + " --epochs 0", "--epochs", "must be", got="0"),
    C("victims-train-cnn-batch-zero", CNN + " --batch 0", "--batch", "must be", got="0"),
    C("victims-train-cnn-batch-negative", CNN + " --batch -8", "--batch", "must be", got="-8"),
    C("victims-train-cnn-lr-zero", CNN + " --lr 0", "--lr", "must be", got="0"),
    C("victims-train-cnn-lr-negative", CNN + " --lr -0.01", "--lr", "must be", got="-0.01"),
    C("victims-train-cnn-lr-nan", CNN + " --lr nan", "--lr", "must be", got="nan"),
    C("victims-train-cnn-lr-inf", CNN + " --lr inf", "--lr", "must be", got="inf"),
    C("victims-train-cnn-width-zero", CNN + " --width 0", "--width", "must be", got="0"),
    C("victims-train-cnn-width-one", CNN + " --width 1", "--width", "must be", got="1"),
    C("victims-train-cnn-width-huge", CNN + " --width 100000", "--width", "must be", got="100000"),
    C("victims-train-cnn-seed-negative", CNN + " --seed -3", "--seed", "must be", got="-3"),
    C("victims-train-cnn-seed-huge", CNN + " --seed 100000000000000000000", "--seed", "must be", got="100000000000000000000"),
    C("victims-train-cnn-zoom-zero", CNN + " --zoom 0 1", "--zoom", "0.25 <= LO <= HI <= 4"),
    C("victims-train-cnn-zoom-reversed", CNN + " --zoom 2 1", "--zoom", "0.25 <= LO <= HI <= 4"),
    C("victims-train-cnn-zoom-nan", CNN + " --zoom nan 1", "--zoom", "0.25 <= LO <= HI <= 4"),
    C("victims-train-cnn-threads-zero", CNN + " --threads 0", "--threads", "must be", got="0"),
    C("victims-train-cnn-threads-negative", CNN + " --threads -1", "--threads", "must be", got="-1"),
    C("victims-train-cnn-threads-huge", CNN + " --threads 100000", "--threads", "must be", got="100000"),
    C("victims-train-cnn-checkpoint-garbage", CNN, "{tmp}/n.onnx.ckpt.pt", "checkpoint", random_bytes("n.onnx.ckpt.pt")),
    C("victims-train-cnn-label-negative", CNN.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt", "size",
      dataset(labels={0: "0 0.5 0.5 0.2 -0.1\n"})),

    # ------------------------------------------------------------ sarbot victims train-box-head
    C("victims-train-box-head-dataset-missing", BH.replace("{ds}", "{tmp}/none"), "{tmp}/none", "no such folder"),
    C("victims-train-box-head-dataset-other-classes", BH.replace("{ds}", "{tmp}/ds"), "{tmp}/ds", "not the sim's classes",
      dataset(classes="cat\ndog\n")),
    C("victims-train-box-head-validation-missing", BH + " --validation {tmp}/none", "{tmp}/none", "no such folder"),
    C("victims-train-box-head-network-missing", BH + " --network {tmp}/none.onnx", "{tmp}/none.onnx", "no such file"),
    C("victims-train-box-head-network-random", BH + " --network {tmp}/n.onnx", "{tmp}/n.onnx", "not a model ONNX Runtime",
      model_pair("net", "n", onnx=random_bytes("n.onnx"))),
    C("victims-train-box-head-network-is-box-head", BH + " --network {head}", "victims_cnn_box_head.json", "input_size"),
    C("victims-train-box-head-out-exists", BH, "--out", "already exists", write("h.onnx")),
    C("victims-train-box-head-out-folder", BH.replace("{tmp}/h.onnx", "{tmp}"), "--out", "is a folder"),
    C("victims-train-box-head-out-not-onnx", BH.replace("h.onnx", "h.xml"), "--out", ".onnx"),
    C("victims-train-box-head-out-read-only", BH.replace("{tmp}/h.onnx", "{tmp}/ro/h.onnx"), "--out", "cannot be written to",
      read_only("ro")),
    C("victims-train-box-head-sample-threshold-zero", BH + " --sample-threshold 0", "--sample-threshold", "must be", got="0"),
    C("victims-train-box-head-sample-threshold-nan", BH + " --sample-threshold nan", "--sample-threshold", "must be", got="nan"),
    C("victims-train-box-head-jitter-negative", BH + " --jitter -1", "--jitter", "must be", got="-1"),
    C("victims-train-box-head-hard-negatives-missing", BH + " --hard-negatives {tmp}/none.onnx", "--hard-negatives", "no such file"),
    C("victims-train-box-head-hard-negatives-random", BH + " --hard-negatives {tmp}/n.onnx", "{tmp}/n.onnx", "not a model ONNX Runtime",
      model_pair("head", "n", onnx=random_bytes("n.onnx"))),
    C("victims-train-box-head-hard-threshold-one", BH + " --hard-threshold 1", "--hard-threshold", "must be", got="1"),
    C("victims-train-box-head-hard-copies-zero", BH + " --hard-copies 0", "--hard-copies", "must be", got="0"),
    C("victims-train-box-head-jitter-huge", BH + " --jitter 100000000", "--jitter", "must be", got="100000000"),
    C("victims-train-box-head-background-negative", BH + " --background -1", "--background", "must be", got="-1"),
    C("victims-train-box-head-background-huge", BH + " --background 100000000", "--background", "must be", got="100000000"),
    C("victims-train-box-head-every-zero", BH + " --every 0", "--every", "must be", got="0"),
    C("victims-train-box-head-epochs-zero", BH + " --epochs 0", "--epochs", "must be", got="0"),
    C("victims-train-box-head-batch-zero", BH + " --batch 0", "--batch", "must be", got="0"),
    C("victims-train-box-head-lr-nan", BH + " --lr nan", "--lr", "must be", got="nan"),
    C("victims-train-box-head-lr-zero", BH + " --lr 0", "--lr", "must be", got="0"),
    C("victims-train-box-head-width-zero", BH + " --width 0", "--width", "must be", got="0"),
    C("victims-train-box-head-seed-negative", BH + " --seed -1", "--seed", "must be", got="-1"),
    C("victims-train-box-head-threads-zero", BH + " --threads 0", "--threads", "must be", got="0"),
    C("victims-train-box-head-samples-folder", BH + " --samples {tmp}", "--samples", "is a folder"),
    C("victims-train-box-head-samples-random", BH + " --samples {tmp}/s.npz", "{tmp}/s.npz", "not a samples file",
      random_bytes("s.npz")),
    C("victims-train-box-head-samples-other-npz", BH + " --samples {tmp}/s.npz", "{tmp}/s.npz", "not a samples file",
      lambda env: __import__("numpy").savez(env.path("s.npz"), a=[1, 2])),

    # ------------------------------------------------------------ sarbot eval victims
    C("eval-victims-dataset-missing", EV.replace("{ds}", "{tmp}/none"), "{tmp}/none", "no such folder"),
    C("eval-victims-dataset-is-file", EV.replace("{ds}", "{img}"), "{img}", "is a file"),
    C("eval-victims-no-images", EV.replace("{ds}", "{tmp}/d"), "images", "no images/ folder", folder("d")),
    C("eval-victims-images-is-file", EV.replace("{ds}", "{tmp}/d"), "images", "no images/ folder", write("d/images")),
    C("eval-victims-images-empty", EV.replace("{ds}", "{tmp}/d"), "{tmp}/d/images", "holds no images",
      both(folder("d/images"), folder("d/labels"))),
    C("eval-victims-no-labels", EV.replace("{ds}", "{tmp}/ds"), "labels", "no labels/ folder", dataset(edit=_rm("labels"))),
    C("eval-victims-image-corrupt", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/images/0002.png", "not an image",
      dataset(edit=lambda root: (root / "images" / "0002.png").write_bytes(b"\x89PNG\r\n\x1a\n garbage"))),
    C("eval-victims-image-empty", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/images/0002.png", "is empty",
      dataset(edit=lambda root: (root / "images" / "0002.png").write_bytes(b""))),
    C("eval-victims-image-is-folder", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/images/0009.png", "is a folder",
      dataset(edit=lambda root: (root / "images" / "0009.png").mkdir())),
    C("eval-victims-label-nan", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "not a finite number",
      dataset(labels={0: "0 nan 0.5 0.2 0.1\n"})),
    C("eval-victims-label-inf", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "not a finite number",
      dataset(labels={0: "0 0.5 0.5 inf 0.1\n"})),
    C("eval-victims-label-negative-centre", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "outside the image",
      dataset(labels={0: "0 -0.3 0.5 0.2 0.1\n"})),
    C("eval-victims-label-out-of-image", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "outside the image",
      dataset(labels={0: "0 0.95 0.5 0.2 0.1\n"})),
    C("eval-victims-label-pixels-not-normalised", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "outside the image",
      dataset(labels={0: "0 80 60 30 10\n"})),
    C("eval-victims-label-zero-width", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "size",
      dataset(labels={0: "0 0.5 0.5 0 0.1\n"})),
    C("eval-victims-label-negative-height", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "size",
      dataset(labels={0: "0 0.5 0.5 0.2 -0.1\n"})),
    C("eval-victims-label-class-out-of-range", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "class 7",
      dataset(labels={0: "7 0.5 0.5 0.2 0.1\n"})),
    C("eval-victims-label-class-negative", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "class -1",
      dataset(labels={0: "-1 0.5 0.5 0.2 0.1\n"})),
    C("eval-victims-label-class-negative-unnamed", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "class -1",
      dataset(labels={0: "-1 0.5 0.5 0.2 0.1\n"}, edit=_rm("classes.txt"))),
    C("eval-victims-label-class-not-integer", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "integer class",
      dataset(labels={0: "head 0.5 0.5 0.2 0.1\n"})),
    C("eval-victims-label-too-few-fields", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "class cx cy w h",
      dataset(labels={0: "0 0.5 0.5 0.2\n"})),
    C("eval-victims-label-too-many-fields", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt:1", "class cx cy w h",
      dataset(labels={0: "0 0.5 0.5 0.2 0.1 0.3 0.4\n"})),
    C("eval-victims-label-binary", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt", "not UTF-8",
      dataset(edit=lambda root: (root / "labels" / "0000.txt").write_bytes(b"\xff\xfe\x00garbage\x80"))),
    C("eval-victims-label-is-folder", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/0000.txt", "is a folder",
      dataset(edit=lambda root: ((root / "labels" / "0000.txt").unlink(), (root / "labels" / "0000.txt").mkdir()))),
    C("eval-victims-label-without-image", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels/frame_x.txt", "no image",
      dataset(edit=lambda root: (root / "labels" / "frame_x.txt").write_text("0 0.5 0.5 0.2 0.1\n"))),
    C("eval-victims-labels-of-other-images", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/labels", "no image",
      dataset(edit=lambda root: [p.rename(p.with_name("x" + p.name)) for p in (root / "labels").glob("*.txt")])),
    C("eval-victims-classes-binary", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/classes.txt", "not UTF-8",
      dataset(classes=b"\xff\xfe\x80\x81")),
    C("eval-victims-classes-duplicate", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/classes.txt", "twice",
      dataset(classes="head-left\nhead-left\n")),
    C("eval-victims-classes-folder", EV.replace("{ds}", "{tmp}/ds"), "{tmp}/ds/classes.txt", "is a folder",
      dataset(edit=lambda root: ((root / "classes.txt").unlink(), (root / "classes.txt").mkdir()))),
    C("eval-victims-limit-zero", EV + " --limit 0", "--limit", "must be", got="0"),
    C("eval-victims-limit-negative", EV + " --limit -1", "--limit", "must be", got="-1"),
    C("eval-victims-limit-nan", EV + " --limit nan", "--limit", "invalid int value", argparse=True),
    C("eval-victims-cascade-missing", EV + " --cascade {tmp}/none.xml", "{tmp}/none.xml", "no such file"),
    C("eval-victims-cascade-truncated", EV + " --cascade {tmp}/t.xml", "{tmp}/t.xml", "not an OpenCV cascade",
      copy_of("cascade", "t.xml", 0.5)),
    C("eval-victims-cascade-random", EV + " --cascade {tmp}/r.xml", "{tmp}/r.xml", "not an OpenCV cascade", random_bytes("r.xml")),
    C("eval-victims-cascade-empty", EV + " --cascade {tmp}/e.xml", "{tmp}/e.xml", "is empty", write("e.xml", b"")),
    C("eval-victims-cascade-folder", EV + " --cascade {tmp}", "{tmp}", "is a folder"),
    C("eval-victims-verifier-random", EV + " --verifier {tmp}/r.xml", "{tmp}/r.xml", "not readable", random_bytes("r.xml")),
    C("eval-victims-verifier-missing", EV + " --verifier {tmp}/none.xml", "{tmp}/none.xml", "no such file"),
    C("eval-victims-network-random", "eval victims {ds} --network {tmp}/n.onnx", "{tmp}/n.onnx", "not a model ONNX Runtime",
      model_pair("net", "n", onnx=random_bytes("n.onnx"))),
    C("eval-victims-network-json-array", "eval victims {ds} --network {tmp}/n.onnx", "{tmp}/n.json", "holds an empty array",
      model_pair("net", "n", meta="[]")),
    C("eval-victims-stereo-without-calib", EV + " --stereo", "calib.yaml", "stereo-guided search needs"),
    C("eval-victims-stereo-calib-garbage", EV.replace("{ds}", "{tmp}/drive") + " --stereo", "{tmp}/drive/calib.yaml", "camera",
      dataset("drive", "drive", edit=lambda root: (root / "calib.yaml").write_text("camera: [1, 2\n"))),
    C("eval-victims-stereo-right-image-missing", EV.replace("{ds}", "{tmp}/drive") + " --stereo", "{tmp}/drive/right/000001.png",
      "no such file", dataset("drive", "drive", edit=_rm("right/000001.png"))),
    C("eval-victims-stereo-right-image-corrupt", EV.replace("{ds}", "{tmp}/drive") + " --stereo", "{tmp}/drive/right/000001.png",
      "not an image", dataset("drive", "drive", edit=lambda root: (root / "right" / "000001.png").write_text("no"))),

    # ------------------------------------------------------------ class maps and formats (issue 19)
    C("eval-victims-class-map-name-in-no-dataset", EV + " --class-map nobody=victim", "--class-map", "is in no dataset given"),
    C("eval-victims-class-map-not-a-sarbot-class", EV + " --class-map head-left=lying", "--class-map", "'lying' is not a sarbot class"),
    C("eval-victims-class-map-no-equals", EV + " --class-map head-left", "--class-map", "has no '='"),
    C("eval-victims-class-map-twice", EV + " --class-map head-left=victim,head-left=ignore", "--class-map", "mapped twice"),
    C("eval-victims-class-map-empty", EV + " --class-map ''", "--class-map", "empty"),
    C("eval-victims-class-map-leaves-a-class-out", EV.replace("{ds}", "{tmp}/ds") + " --class-map Fall=victim", "--class-map",
      "class 'Stand'", dataset(classes="Fall\nStand\n")),
    C("eval-victims-format-voc-of-a-yolo-folder", EV + " --format voc", "{ds}", "no .xml annotations"),
    C("eval-victims-format-unknown", EV + " --format csv", "--format", "invalid choice", argparse=True),
    C("eval-victims-no-layout", EV.replace("{ds}", "{tmp}/d"), "{tmp}/d", "no images/ folder", folder("d/pictures")),
    C("eval-victims-coco-not-json", EV.replace("{ds}", "{tmp}/ann.json"), "{tmp}/ann.json", "not JSON", write("ann.json", "{oops")),
    C("eval-victims-coco-no-images-list", EV.replace("{ds}", "{tmp}/ann.json"), "{tmp}/ann.json", "'images' is missing",
      write("ann.json", '{"annotations": [], "categories": []}')),
    C("eval-victims-coco-image-missing", EV.replace("{ds}", "{tmp}/ann.json"), "{tmp}/ann.json", "'gone.jpg' is not in",
      write("ann.json", '{"images": [{"id": 1, "file_name": "gone.jpg"}], "annotations": [], "categories": []}')),
    C("eval-victims-coco-two-jsons", EV.replace("{ds}", "{tmp}/c") + " --format coco", "{tmp}/c", "2 .json files",
      both(write("c/a.json", "{}"), write("c/b.json", "{}"))),
    C("eval-victims-voc-not-xml", EV.replace("{ds}", "{tmp}/v"), "{tmp}/v/Annotations/a.xml", "not XML",
      write("v/Annotations/a.xml", "<annotation><filename>")),
    C("eval-victims-voc-image-missing", EV.replace("{ds}", "{tmp}/v"), "{tmp}/v/Annotations/a.xml", "is not in",
      write("v/Annotations/a.xml", "<annotation><filename>a.jpg</filename></annotation>")),
    C("eval-victims-voc-box-not-numbers", EV.replace("{ds}", "{tmp}/v"), "{tmp}/v/Annotations/0000.xml object 1", "four numbers",
      both(copy_of("img", "v/JPEGImages/0000.png"), write("v/Annotations/0000.xml", "<annotation><filename>0000.png</filename>"
           "<object><name>p</name><bndbox><xmin>a</xmin></bndbox></object></annotation>"))),
    C("eval-victims-pr-curve-not-png", EV + " --pr-curve {tmp}/c.jpg", "--pr-curve", "expected a PNG file name"),
    C("eval-victims-pr-curve-exists", EV + " --pr-curve {tmp}/c.png", "--pr-curve", "already exists", write("c.png")),
    C("eval-victims-pr-curve-folder", EV + " --pr-curve {tmp}", "--pr-curve", "is a folder"),
    C("victims-train-class-map-name-in-no-dataset", TRAIN + " --class-map nobody=victim", "--class-map", "is in no dataset given"),
    C("victims-train-classes-not-in-mapped", TRAIN + " --class-map head-left=victim --classes sitting", "--classes",
      "unknown class 'sitting'"),
    C("victims-train-verifier-class-map-bad", TV + " --class-map head-left=lying", "--class-map", "not a sarbot class"),
    C("victims-train-cnn-class-map-name-in-no-dataset", CNN + " --class-map Fall=victim", "--class-map", "is in no dataset given"),
    C("victims-train-cnn-class-map-leaves-a-class-out", CNN.replace("{ds}", "{tmp}/ds") + " --class-map Fall=victim", "--class-map",
      "class 'Stand'", dataset(classes="Fall\nStand\n")),
    C("victims-train-box-head-class-map-bad", BH + " --class-map head-left", "--class-map", "has no '='"),
    C("victims-prepare-dataset-missing", "victims prepare {tmp}/none --out {tmp}/o", "{tmp}/none", "no such folder"),
    C("victims-prepare-valid-no-images", "victims prepare {ds} --valid {tmp}/d --out {tmp}/o", "images", "no images/ folder",
      folder("d")),
    C("victims-prepare-holdout-bad", "victims prepare {ds} --out {tmp}/o --holdout frames", "--holdout", "expected FAMILY:FIRST-LAST"),
    C("victims-prepare-holdout-backwards", "victims prepare {ds} --out {tmp}/o --holdout x:9-3", "--holdout", "ends before it starts"),
    C("victims-prepare-holdout-unknown-family", "victims prepare {ds} --out {tmp}/o --holdout cam:1-3", "--holdout",
      "no video family 'cam'"),
    C("victims-prepare-upright-classes-unknown", "victims prepare {ds} --out {tmp}/o --upright-classes Sit", "--upright-classes",
      "class 'Sit'"),
    C("victims-prepare-out-exists", "victims prepare {ds} --out {tmp}/o", "--out", "already exists", write("o/mine.txt")),
    C("victims-prepare-out-is-file", "victims prepare {ds} --out {tmp}/o", "--out", "is a file", write("o")),

    # ------------------------------------------------------------ sarbot eval tracking
    C("eval-tracking-dataset-missing", ET.replace("{drive}", "{tmp}/none"), "{tmp}/none", "no such folder"),
    C("eval-tracking-dataset-is-file", ET.replace("{drive}", "{img}"), "{img}", "is a file"),
    C("eval-tracking-poses-missing", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/poses.jsonl", "no such file",
      dataset("drive", "drive", edit=_rm("poses.jsonl"))),
    C("eval-tracking-poses-empty", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/poses.jsonl", "is empty", _poses(text="")),
    C("eval-tracking-poses-garbage", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/poses.jsonl", "not JSON",
      _poses(text="{frame: 0\n")),
    C("eval-tracking-poses-array-line", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/poses.jsonl", "line 1",
      _poses(text="[]\n")),
    C("eval-tracking-poses-missing-keys", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/poses.jsonl", "missing",
      _poses(lambda rs: [{"frame": r["frame"]} for r in rs])),
    C("eval-tracking-poses-x-nan", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/poses.jsonl", "x",
      _poses(text='{"frame": 0, "image": "images/000000.png", "x": NaN, "y": 0, "yaw": 0, "boxes": [], '
                  '"gps_east_m": 0, "gps_north_m": 0, "heading_rad": 0}\n')),
    C("eval-tracking-poses-no-gps-for-fused", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/poses.jsonl", "gps_east_m",
      _poses(lambda rs: [{k: v for k, v in r.items() if not k.startswith(("gps", "heading"))} for r in rs])),
    C("eval-tracking-poses-box-not-a-box", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/poses.jsonl", "box",
      _poses(lambda rs: [{**r, "boxes": [{"person": 0, "box": [1, 2]}]} for r in rs])),
    C("eval-tracking-poses-image-missing", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/images/000007.png", "no such file",
      _poses(lambda rs: [{**r, "image": "images/000007.png"} for r in rs])),
    C("eval-tracking-right-image-missing", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/right/000001.png", "no such file",
      dataset("drive", "drive", edit=_rm("right/000001.png"))),
    C("eval-tracking-victims-missing", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/victims.json", "no such file",
      dataset("drive", "drive", edit=_rm("victims.json"))),
    C("eval-tracking-victims-array", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/victims.json", "holds an empty array",
      _victims("[]")),
    C("eval-tracking-victims-empty-object", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/victims.json", "datum",
      _victims("{}")),
    C("eval-tracking-victims-garbage", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/victims.json", "not JSON",
      _victims("victims!")),
    C("eval-tracking-victims-people-not-list", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/victims.json", "people",
      _victims({"datum": {"lat_deg": 48.0, "lon_deg": 11.0, "alt_m": 0.0}, "people": {"0": 1}})),
    C("eval-tracking-victims-datum-nan", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/victims.json", "lat_deg",
      _victims('{"datum": {"lat_deg": NaN, "lon_deg": 11.0, "alt_m": 0.0}, "people": []}')),
    C("eval-tracking-victims-person-without-position", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/victims.json", "east_m",
      _victims({"datum": {"lat_deg": 48.0, "lon_deg": 11.0, "alt_m": 0.0}, "people": [{"id": 0}]})),
    C("eval-tracking-calib-missing", ET.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/calib.yaml", "calib",
      dataset("drive", "drive", edit=_rm("calib.yaml"))),
    C("eval-tracking-match-m-zero", ET + " --match-m 0", "--match-m", "must be", got="0"),
    C("eval-tracking-match-m-negative", ET + " --match-m -2", "--match-m", "must be", got="-2"),
    C("eval-tracking-match-m-nan", ET + " --match-m nan", "--match-m", "must be", got="nan"),
    C("eval-tracking-match-m-inf", ET + " --match-m inf", "--match-m", "must be", got="inf"),
    C("eval-tracking-limit-zero", ET + " --limit 0", "--limit", "must be", got="0"),
    C("eval-tracking-limit-negative", ET + " --limit -1", "--limit", "must be", got="-1"),
    C("eval-tracking-out-is-file", ET + " --out {tmp}/f", "--out", "is a file", write("f")),
    C("eval-tracking-out-read-only", ET + " --out {tmp}/ro", "--out", "cannot be written to", read_only("ro")),
    C("eval-tracking-out-map-exists", ET + " --out {tmp}/maps", "--out", "already exists", write("maps/drive_map.png")),
    C("eval-tracking-cascade-random", ET + " --cascade {tmp}/r.xml", "{tmp}/r.xml", "not an OpenCV cascade", random_bytes("r.xml")),

    # ------------------------------------------------------------ sarbot bench detect / train-cascade
    C("bench-detect-dataset-missing", BD.replace("{drive}", "{tmp}/none"), "{tmp}/none", "no such folder"),
    C("bench-detect-dataset-is-file", BD.replace("{drive}", "{img}"), "{img}", "is a file"),
    C("bench-detect-calib-missing", BD.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/calib.yaml", "no such file",
      dataset("drive", "drive", edit=_rm("calib.yaml"))),
    C("bench-detect-calib-garbage", BD.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/calib.yaml", "camera",
      dataset("drive", "drive", edit=lambda root: (root / "calib.yaml").write_text(": : :\n"))),
    C("bench-detect-no-images", BD.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/images", "no such folder",
      dataset("drive", "drive", edit=_rm("images"))),
    C("bench-detect-images-empty", BD.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/images", "holds no images",
      dataset("drive", "drive", edit=lambda root: [p.unlink() for p in (root / "images").iterdir()])),
    C("bench-detect-no-right", BD.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/right", "no such folder",
      dataset("drive", "drive", edit=_rm("right"))),
    C("bench-detect-right-image-missing", BD.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/right/000001.png", "no such file",
      dataset("drive", "drive", edit=_rm("right/000001.png"))),
    C("bench-detect-image-corrupt", BD.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/images/000001.png", "not an image",
      dataset("drive", "drive", edit=lambda root: (root / "images" / "000001.png").write_text("no"))),
    C("bench-detect-image-is-folder", BD.replace("{drive}", "{tmp}/drive"), "{tmp}/drive/images/000001.png", "is a folder",
      dataset("drive", "drive", edit=lambda root: ((root / "images" / "000001.png").unlink(), (root / "images" / "000001.png").mkdir()))),
    C("bench-detect-frames-zero", BD + " --frames 0", "--frames", "must be", got="0"),
    C("bench-detect-frames-negative", BD + " --frames -1", "--frames", "must be", got="-1"),
    C("bench-train-cascade-jobs-zero", "bench train-cascade --jobs 0", "--jobs", "must be", got="0"),
    C("bench-train-cascade-jobs-negative", "bench train-cascade --jobs -1", "--jobs", "must be", got="-1"),
    C("bench-train-cascade-jobs-huge", "bench train-cascade --jobs 100000", "--jobs", "must be", got="100000"),
]

PREFIXES = ("victims-detect-", "victims-prepare-", "victims-train-verifier-", "victims-train-cnn-", "victims-train-box-head-", "victims-train-",
            "eval-victims-", "eval-tracking-", "bench-detect-", "bench-train-cascade-")


def module_of(case_id: str) -> str:
    """The command a case id belongs to (its longest prefix of :data:`PREFIXES`)."""
    return max((p for p in PREFIXES if case_id.startswith(p)), key=len)[:-1]


# ---------------------------------------------------------------- running a case


def snapshot(*roots: Path) -> dict[str, str]:
    """Every file and folder under ``roots``: relative path -> content hash ("dir" for folders)."""
    out = {}
    for root in roots:
        for p in sorted(root.rglob("*")):
            key = str(p)
            out[key] = "dir" if p.is_dir() else hashlib.sha1(p.read_bytes()).hexdigest()
    return out


@pytest.fixture(scope="module")
def base(tmp_path_factory) -> dict[str, Path]:
    return make_base(tmp_path_factory.mktemp("bad_inputs_base"))


def test_case_ids_are_unique_and_each_belongs_to_a_command():
    ids = [c.id for c in CASES]
    assert len(ids) == len(set(ids))
    for i in ids:
        module_of(i)


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input_ends_in_one_clear_line(case: Case, base, tmp_path, capfd, monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "egl")
    env = Env(tmp_path / "case", base)
    env.tmp.mkdir()
    try:
        if case.setup is not None:
            case.setup(env)
        before = snapshot(env.tmp, *base.values())
        capfd.readouterr()
        argv = shlex.split(case.argv.format(**env.fmt))
        try:
            rc = main(argv)
        except SystemExit as e:  # argparse; or a message, which the interpreter prints to stderr, exit code 1
            rc = e.code
            if isinstance(rc, str):
                print(rc, file=__import__("sys").stderr)
                rc = 1
        out, err = capfd.readouterr()
        after = snapshot(env.tmp, *base.values())
    finally:
        for undo in env.cleanups:
            undo()
    lines = [ln for ln in err.splitlines() if ln.strip()]
    names = case.names.format(**env.fmt)
    assert rc not in (0, None), f"accepted: rc {rc}, stdout {out!r}, stderr {err!r}"
    assert "Traceback" not in err
    if case.argparse:
        assert lines and lines[0].startswith("usage:") and "error:" in lines[-1], err
        lines = lines[-1:]
    assert len(lines) == 1, f"expected one line on stderr, got:\n{err}"
    assert names in lines[0], f"the error does not name {names!r}: {lines[0]}"
    assert case.expect.lower() in lines[0].lower(), f"expected {case.expect!r} in: {lines[0]}"
    if case.got is not None:
        assert lines[0].endswith(f"got {case.got}"), f"expected it to end in 'got {case.got}': {lines[0]}"
    assert after == before, f"files changed: {sorted(set(after.items()) ^ set(before.items()))}"


def test_overwrite_replaces_an_existing_output_and_leaves_no_temporary_file(base, tmp_path, capfd):
    import cv2

    old = tmp_path / "boxes.png"
    old.write_bytes(b"old output\n")
    argv = ["victims", "detect", str(base["img"]), "--no-network", "--out", str(old)]
    assert main(argv) == 2 and old.read_bytes() == b"old output\n"
    assert main(argv + ["--overwrite"]) == 0
    assert cv2.imread(str(old)).shape == cv2.imread(str(base["img"])).shape
    assert sorted(p.name for p in tmp_path.iterdir()) == ["boxes.png"]
    capfd.readouterr()


@pytest.mark.parametrize("size", [(1, 1), (7, 1), (1, 5), (3, 3)])
def test_a_tiny_image_is_searched_without_a_crash(size, tmp_path, capfd):
    import cv2
    import numpy as np

    img = tmp_path / "tiny.png"
    cv2.imwrite(str(img), np.full((size[1], size[0], 3), 128, np.uint8))
    assert main(["victims", "detect", str(img), "--no-network", "--json"]) == 0
    assert json.loads(capfd.readouterr().out)["detections"] == []
