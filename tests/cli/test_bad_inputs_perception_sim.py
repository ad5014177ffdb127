"""Bad inputs to the perception, simulator and control commands (issue 20), as a hostile but ordinary user
gives them: missing, empty, corrupt, mismatched and out-of-range files and values.

Every case must end in one line on stderr naming the flag or file, what was wrong and what was expected, an
exit code other than 0, no traceback, and nothing written (the files of the case's folder and of the shared
inputs are the same afterwards, byte for byte: no half-written output, the old outputs untouched).

:data:`CASES` is the table; each case's id starts with its module (``traversability-``, ``sim-``, ``control-``,
``eval-tracking-``) so the cases can be counted per module, and ``before`` records how the case ended before
the fixes of issue 20 (``clear``: a clear error already; ``wrong``: an error naming the wrong thing or several
lines; ``traceback``; ``silent``: a wrong success; ``hang``). The cases that were clear already stay here as
regression guards. Nothing here renders more than a 32 x 24 image; the few cases that must succeed
(``test_export_overwrite_replaces_the_old_dataset``) are after the table.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import stat
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from sarbot.cli import main
from sarbot.config import CameraConfig
from sarbot.perception.camera import StereoCamera
from sarbot.perception.stereo_dataset import GT_GROUND, GT_IGNORE, GT_OBSTACLE, SarbotStereoWriter
from sarbot.perception.synthetic import Box, render_pair

CAM = StereoCamera.from_config(CameraConfig()).scaled(160, 120)  # the default rig at a quarter of its size
CALIB = {"width": 160, "height": 120, "fx": CAM.fx, "fy": CAM.fy, "cx": CAM.cx, "cy": CAM.cy,
         "baseline_m": CAM.baseline_m, "height_m": CAM.height_m, "pitch_rad": CAM.pitch_rad}


# ---------------------------------------------------------------------------------------------- shared inputs
@pytest.fixture(scope="module")
def base(tmp_path_factory) -> Path:
    """Valid inputs every case starts from (never changed by a case; checked afterwards):
    ``L.png``/``R.png`` a 160 x 120 pair, ``calib.yaml``, ``ds/`` a 2-frame sarbot stereo dataset,
    ``kitti/`` a 1-frame KITTI road dataset, ``drive/`` a 2-frame victims export (``sarbot sim export-victims``'s
    layout)."""
    root = tmp_path_factory.mktemp("bad-inputs-base")
    pair = render_pair(CAM, (Box(0.0, 3.0, 0.8, 0.5, 0.7),), seed=0)
    cv2.imwrite(str(root / "L.png"), pair.left)
    cv2.imwrite(str(root / "R.png"), pair.right)
    CAM.to_yaml(root / "calib.yaml")
    writer = SarbotStereoWriter(root / "ds", CAM, scenario="synthetic", seed=0)
    for i in range(2):
        p = render_pair(CAM, (Box(0.3 * i, 3.0, 0.8, 0.5, 0.7),), seed=i)
        gt = np.where(p.obstacle, GT_OBSTACLE, GT_GROUND).astype(np.uint8)
        gt[np.isnan(p.disparity)] = GT_IGNORE
        writer.add(p.left, p.right, gt, p.disparity, np.zeros(CAM.shape, np.uint16))
    k = root / "kitti"
    for sub in ("data_road/training/image_2", "data_road_right/training/image_3", "data_road/training/calib",
                "data_road/training/gt_image_2"):
        (k / sub).mkdir(parents=True)
    cv2.imwrite(str(k / "data_road/training/image_2/um_000000.png"), pair.left)
    cv2.imwrite(str(k / "data_road_right/training/image_3/um_000000.png"), pair.right)
    (k / "data_road/training/calib/um_000000.txt").write_text(kitti_text())
    road = np.zeros((*CAM.shape, 3), np.uint8)
    road[80:, :, 0] = 255
    cv2.imwrite(str(k / "data_road/training/gt_image_2/um_road_000000.png"), road)
    d = root / "drive"
    for sub in ("images", "right", "labels"):
        (d / sub).mkdir(parents=True)
    CAM.to_yaml(d / "calib.yaml")
    (d / "classes.txt").write_text("head-left\nhead-right\nother-pose\nstanding\n")
    records = []
    for i in range(2):
        name = f"{i:06d}.png"
        cv2.imwrite(str(d / "images" / name), pair.left)
        cv2.imwrite(str(d / "right" / name), pair.right)
        (d / "labels" / f"{i:06d}.txt").write_text("0 0.5 0.5 0.25 0.1\n")
        records.append(drive_record(i))
    (d / "poses.jsonl").write_text("".join(json.dumps(r) + "\n" for r in records))
    (d / "victims.json").write_text(json.dumps(drive_truth()))
    return root


def kitti_text(fx: float = CAM.fx, cx: float = CAM.cx, baseline: float = CAM.baseline_m) -> str:
    p2 = [fx, 0, cx, 0, 0, CAM.fy, CAM.cy, 0, 0, 0, 1, 0]
    p3 = [fx, 0, cx, -fx * baseline, 0, CAM.fy, CAM.cy, 0, 0, 0, 1, 0]
    return f"P2: {' '.join(map(str, p2))}\nP3: {' '.join(map(str, p3))}\n"


def drive_record(i: int, **changes) -> dict:
    rec = {"frame": i, "image": f"images/{i:06d}.png", "segment": "drive", "stamp_ns": i * 100_000_000,
           "frame_id": "map", "x": 0.1 * i, "y": 0.0, "yaw": 0.0, "lat_deg": 50.844, "lon_deg": 4.396,
           "gps_east_m": 0.1 * i, "gps_north_m": 0.0, "heading_rad": 0.0, "odom_x": 0.1 * i, "odom_y": 0.0,
           "odom_yaw": 0.0,
           "boxes": [{"person": 0, "class": "head-left", "box": [60, 54, 100, 66], "pixels": 300, "distance_m": 5.0,
                      "truncated": False}]}
    rec.update(changes)
    return {k: v for k, v in rec.items() if v is not DELETE}


def drive_truth() -> dict:
    return {"scenario": "field", "seed": 0, "frame_id": "map (ENU at the datum)",
            "datum": {"lat_deg": 50.844, "lon_deg": 4.396, "alt_m": 0.0},
            "people": [{"id": 0, "east_m": 5.0, "north_m": 0.0, "lat_deg": 50.844, "lon_deg": 4.3967, "kind": "lying",
                        "victim": True, "orientation_rad": 0.0}]}


DELETE = object()  # a value that removes the key


# ---------------------------------------------------------------------------------------------- case setups
def write(rel: str, content: str | bytes) -> Callable:
    def setup(tmp: Path, base: Path) -> None:
        p = tmp / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(content if isinstance(content, bytes) else content.encode())
    return setup


def mkdir(rel: str) -> Callable:
    return lambda tmp, base: (tmp / rel).mkdir(parents=True, exist_ok=True)


def image(rel: str, w: int, h: int, channels: int = 3, dtype=np.uint8) -> Callable:
    def setup(tmp: Path, base: Path) -> None:
        p = tmp / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        shape = (h, w, channels) if channels > 1 else (h, w)
        cv2.imwrite(str(p), (np.random.default_rng(0).random(shape) * 200).astype(dtype))
    return setup


def calib(rel: str = "c.yaml", **changes) -> Callable:
    """A calibration YAML from :data:`CALIB` with keys changed (``DELETE`` removes one)."""
    data = {k: v for k, v in (CALIB | changes).items() if v is not DELETE}
    return write(rel, yaml.safe_dump({"camera": data}))


def copy(src: str, dst: str, then: Callable | None = None) -> Callable:
    """Copy the shared input ``src`` (``ds``, ``kitti``, ``drive``) to ``tmp/dst``, then change it."""
    def setup(tmp: Path, base: Path) -> None:
        shutil.copytree(base / src, tmp / dst)
        if then is not None:
            then(tmp / dst)
    return setup


def both(*setups: Callable) -> Callable:
    def setup(tmp: Path, base: Path) -> None:
        for s in setups:
            s(tmp, base)
    return setup


def rm(*rels: str) -> Callable:
    def change(root: Path) -> None:
        for r in rels:
            p = root / r
            shutil.rmtree(p) if p.is_dir() else p.unlink()
    return change


def chain(*changes: Callable) -> Callable:
    def change(root: Path) -> None:
        for c in changes:
            c(root)
    return change


def put(rel: str, content: str | bytes) -> Callable:
    def change(root: Path) -> None:
        (root / rel).write_bytes(content if isinstance(content, bytes) else content.encode())
    return change


def put_image(rel: str, array: np.ndarray) -> Callable:
    return lambda root: cv2.imwrite(str(root / rel), array)


def ren(a: str, b: str) -> Callable:
    return lambda root: (root / a).rename(root / b)


def marker(**changes) -> Callable:
    def change(root: Path) -> None:
        meta = yaml.safe_load((root / "sarbot-stereo.yaml").read_text()) | changes
        meta = {k: v for k, v in meta.items() if v is not DELETE}
        (root / "sarbot-stereo.yaml").write_text(yaml.safe_dump(meta))
    return change


def poses(*records: dict | str) -> Callable:
    return put("poses.jsonl", "".join((r if isinstance(r, str) else json.dumps(r)) + "\n" for r in records))


def box(b) -> dict:
    return drive_record(0, boxes=[{"person": 0, "class": "head-left", "box": b, "pixels": 300, "distance_m": 5.0,
                                   "truncated": False}])


def truth(**changes) -> Callable:
    t = drive_truth() | changes
    return put("victims.json", json.dumps({k: v for k, v in t.items() if v is not DELETE}))


def readonly(tmp: Path, base: Path) -> None:
    """``tmp/ro``: a folder nothing can be written in (for root, for whom permissions do not count, a bind of
    a read-only system folder is not possible here: see :func:`resolve_ro`)."""
    (tmp / "ro").mkdir()
    (tmp / "ro").chmod(stat.S_IRUSR | stat.S_IXUSR)


def resolve_ro(tmp: Path) -> str:
    """The read-only folder of this machine: ``tmp/ro`` if permissions stop this user, else a system folder
    nothing can be created in (``/sys``, ``/proc``)."""
    for cand in (tmp / "ro", Path("/sys"), Path("/proc")):
        try:
            (cand / ".probe").mkdir()
        except OSError:
            return str(cand)
        (cand / ".probe").rmdir()
    pytest.skip("no read-only folder on this machine")


# ---------------------------------------------------------------------------------------------- the table
@dataclass(frozen=True)
class Case:
    id: str
    argv: str  # placeholders: {tmp} this case's folder, {base} the shared inputs, {ro} a read-only folder
    expect: tuple[str, ...]  # substrings of the one-line error (the flag or file, what was wrong)
    before: str  # clear / wrong / traceback / silent / hang: how it ended before issue 20's fixes
    setup: Callable | None = None


SHOW = "traversability show {base}/L.png {base}/R.png --calib {base}/calib.yaml --out {tmp}/out"
SHOWC = "traversability show {base}/L.png {base}/R.png --calib {tmp}/c.yaml --out {tmp}/out"
SHOWK = "traversability show {base}/L.png {base}/R.png --calib {tmp}/c.txt --out {tmp}/out"
EVAL = "eval traversability {tmp}/ds --quiet"
EVALB = "eval traversability {base}/ds --quiet"
EVALK = "eval traversability {tmp}/kitti --quiet"
BENCH = "bench traversability --size 160x120 --repeat 1"
VIEW = "sim view --frames 0 --width 32 --height 24 --out {tmp}/view"
EXS = "sim export-stereo {tmp}/exp --frames 1 --width 32 --height 24"
EXV = "sim export-victims {tmp}/exp --frames 1 --width 32 --height 24"
BSIM = "bench sim --repeats 1 --seconds 0.1"
DEMO = "control demo --scene teleop"
TRACK = "eval tracking {tmp}/drive --no-network"
TRACKB = "eval tracking {base}/drive --no-network"

CASES = [
    # ---- traversability show: the pair
    Case("traversability-show-left-missing", "traversability show {tmp}/none.png {base}/R.png --calib {base}/calib.yaml --out {tmp}/out",
         ("none.png", "cannot read image"), "wrong"),
    Case("traversability-show-left-empty", "traversability show {tmp}/e.png {base}/R.png --calib {base}/calib.yaml --out {tmp}/out",
         ("e.png", "cannot read image"), "clear", write("e.png", b"")),
    Case("traversability-show-left-corrupt", "traversability show {tmp}/c.png {base}/R.png --calib {base}/calib.yaml --out {tmp}/out",
         ("c.png", "cannot read image"), "wrong", write("c.png", b"\x89PNG\r\n\x1a\n garbage")),
    Case("traversability-show-left-is-a-folder", "traversability show {tmp}/d.png {base}/R.png --calib {base}/calib.yaml --out {tmp}/out",
         ("d.png", "folder"), "clear", mkdir("d.png")),
    Case("traversability-show-right-missing", "traversability show {base}/L.png {tmp}/none.png --calib {base}/calib.yaml --out {tmp}/out",
         ("none.png", "cannot read image"), "wrong"),
    Case("traversability-show-right-other-size", "traversability show {base}/L.png {tmp}/small.png --calib {base}/calib.yaml --out {tmp}/out",
         ("small.png", "80x60", "160x120"), "wrong", image("small.png", 80, 60)),
    Case("traversability-show-tiny-pair", "traversability show {tmp}/t.png {tmp}/t.png --calib {tmp}/c.yaml --out {tmp}/out",
         ("t.png", "8 px wide"), "wrong", both(image("t.png", 8, 6), calib(width=8, height=6, fx=6.0, fy=6.0, cx=3.5, cy=2.5))),
    Case("traversability-show-16bit-image", "traversability show {tmp}/s.png {tmp}/s.png --calib {base}/calib.yaml --out {tmp}/out",
         ("s.png", "8-bit"), "silent", image("s.png", 160, 120, 1, np.uint16)),
    # ---- traversability show: the calibration
    Case("traversability-show-calib-missing", SHOW.replace("{base}/calib.yaml", "{tmp}/none.yaml"),
         ("none.yaml", "No such file"), "clear"),
    Case("traversability-show-calib-empty", SHOWC, ("c.yaml", "empty"), "clear", write("c.yaml", "")),
    Case("traversability-show-calib-corrupt-yaml", SHOWC, ("c.yaml", "not valid YAML"), "wrong", write("c.yaml", "camera: {fx: [1, 2\n")),
    Case("traversability-show-calib-not-a-mapping", SHOWC, ("c.yaml", "mapping"), "clear", write("c.yaml", "- 1\n- 2\n")),
    Case("traversability-show-calib-binary", SHOWC, ("c.yaml",), "wrong", write("c.yaml", bytes(range(256)))),
    Case("traversability-show-calib-is-a-folder", SHOWC, ("c.yaml", "folder"), "clear", mkdir("c.yaml")),
    Case("traversability-show-calib-no-fx", SHOWC, ("c.yaml", "fx", "missing"), "silent", calib(fx=DELETE)),
    Case("traversability-show-calib-no-baseline", SHOWC, ("c.yaml", "baseline_m", "missing"), "silent", calib(baseline_m=DELETE)),
    Case("traversability-show-calib-no-width", SHOWC, ("c.yaml", "width", "missing"), "wrong", calib(width=DELETE)),
    Case("traversability-show-calib-cx-5000", SHOWC, ("c.yaml", "cx", "5000"), "silent", calib(cx=5000.0)),
    Case("traversability-show-calib-cy-negative", SHOWC, ("c.yaml", "cy", "-40"), "silent", calib(cy=-40.0)),
    Case("traversability-show-calib-baseline-1e-9", SHOWC, ("c.yaml", "baseline_m", "1e-09"), "silent", calib(baseline_m=1e-9)),
    Case("traversability-show-calib-baseline-1000", SHOWC, ("c.yaml", "baseline_m", "1000"), "silent", calib(baseline_m=1000.0)),
    Case("traversability-show-calib-baseline-negative", SHOWC, ("c.yaml", "baseline_m", "-0.12"), "wrong", calib(baseline_m=-0.12)),
    Case("traversability-show-calib-fx-nan", SHOWC, ("c.yaml", "fx", "nan"), "wrong", write("c.yaml", yaml.safe_dump({"camera": CALIB}).replace(f"fx: {CAM.fx}", "fx: .nan"))),
    Case("traversability-show-calib-fx-inf", SHOWC, ("c.yaml", "fx", "inf"), "clear", write("c.yaml", yaml.safe_dump({"camera": CALIB}).replace(f"fx: {CAM.fx}", "fx: .inf"))),
    Case("traversability-show-calib-fx-1e6", SHOWC, ("c.yaml", "fx", "1000000"), "silent", calib(fx=1e6, fy=1e6)),
    Case("traversability-show-calib-fx-text", SHOWC, ("c.yaml", "fx", "a number"), "wrong", calib(fx="wide")),
    Case("traversability-show-calib-width-fraction", SHOWC, ("c.yaml", "width", "160.5"), "wrong", calib(width=160.5)),
    Case("traversability-show-calib-width-true", SHOWC, ("c.yaml", "width", "True"), "wrong", calib(width=True)),
    Case("traversability-show-calib-pitch-10", SHOWC, ("c.yaml", "pitch_rad", "10"), "wrong", calib(pitch_rad=10.0)),
    Case("traversability-show-calib-unknown-key", SHOWC, ("c.yaml", "focal"), "wrong", calib(focal=3.0)),
    Case("traversability-show-calib-other-size", SHOWC, ("c.yaml", "640x480", "160x120"), "clear", calib(width=640, height=480, cx=319.5, cy=239.5)),
    Case("traversability-show-kitti-no-p2", SHOWK, ("c.txt", "P2/P3"), "clear", write("c.txt", "P0: 1 2 3\n")),
    Case("traversability-show-kitti-p2-short", SHOWK, ("c.txt", "P2 has 3 numbers"), "clear", write("c.txt", "P2: 1 2 3\nP3: 1 2 3\n")),
    Case("traversability-show-kitti-fx-zero", SHOWK, ("c.txt", "fx", "0"), "wrong", write("c.txt", kitti_text(fx=0.0))),
    Case("traversability-show-kitti-right-of-left", SHOWK, ("c.txt", "not to the right"), "clear", write("c.txt", kitti_text(baseline=-0.1))),
    Case("traversability-show-kitti-cx-5000", SHOWK, ("c.txt", "cx", "5000"), "silent", write("c.txt", kitti_text(cx=5000.0))),
    Case("traversability-show-kitti-empty", SHOWK, ("c.txt", "P2/P3"), "clear", write("c.txt", "")),
    # ---- traversability show: the output folder
    Case("traversability-show-out-is-a-file", SHOW, ("--out", "out", "a file"), "traceback", write("out", "mine")),
    Case("traversability-show-out-under-a-file", SHOW.replace("{tmp}/out", "{tmp}/f/out"), ("--out", "f", "a file"), "traceback", write("f", "mine")),
    Case("traversability-show-out-read-only", SHOW.replace("{tmp}/out", "{ro}/out"), ("--out", "cannot"), "traceback", readonly),
    Case("traversability-show-bad-input-keeps-old-pictures", SHOW.replace("{base}/R.png", "{tmp}/none.png"),
         ("none.png",), "wrong", write("out/overlay.png", b"old picture")),
    # ---- traversability demo
    Case("traversability-demo-out-is-a-file", "traversability demo --out {tmp}/out", ("--out", "a file"), "traceback", write("out", "mine")),
    Case("traversability-demo-out-read-only", "traversability demo --out {ro}/out", ("--out", "cannot"), "traceback", readonly),
    Case("traversability-demo-seed-negative", "traversability demo --out {tmp}/out --seed -1", ("--seed", ">= 0"), "wrong"),
    Case("traversability-demo-config-cx-5000", "--config {tmp}/cfg.yaml traversability demo --out {tmp}/out",
         ("camera section", "cx", "5000"), "silent", write("cfg.yaml", "camera:\n  cx: 5000\n")),
    Case("traversability-show-out-empty", "traversability show {base}/L.png {base}/R.png --calib {base}/calib.yaml --out=",
         ("--out", "empty"), "silent"),
    Case("traversability-demo-seed-text", "traversability demo --out {tmp}/out --seed one", ("--seed", "invalid int"), "clear"),
    # ---- eval traversability: the dataset folder
    Case("traversability-eval-dataset-missing", "eval traversability {tmp}/none --quiet", ("none", "not a directory"), "clear"),
    Case("traversability-eval-dataset-is-a-file", "eval traversability {tmp}/f --quiet", ("f", "not a directory"), "clear", write("f", "x")),
    Case("traversability-eval-dataset-empty", EVAL, ("ds", "not a stereo dataset"), "clear", mkdir("ds")),
    Case("traversability-eval-marker-corrupt", EVAL, ("sarbot-stereo.yaml", "not valid YAML"), "wrong", copy("ds", "ds", put("sarbot-stereo.yaml", "format: [sarbot\n"))),
    Case("traversability-eval-marker-a-list", EVAL, ("sarbot-stereo.yaml", "mapping"), "traceback", copy("ds", "ds", put("sarbot-stereo.yaml", "- 1\n"))),
    Case("traversability-eval-marker-empty", EVAL, ("sarbot-stereo.yaml", "format sarbot-stereo"), "clear", copy("ds", "ds", put("sarbot-stereo.yaml", ""))),
    Case("traversability-eval-marker-is-a-folder", EVAL, ("ds", "not a stereo dataset"), "clear", copy("ds", "ds", chain(rm("sarbot-stereo.yaml"), lambda r: (r / "sarbot-stereo.yaml").mkdir()))),
    Case("traversability-eval-marker-version-2", EVAL, ("sarbot-stereo.yaml", "version 1"), "clear", copy("ds", "ds", marker(version=2))),
    Case("traversability-eval-marker-frames-5", EVAL, ("sarbot-stereo.yaml", "5 frames", "2"), "silent", copy("ds", "ds", marker(frames=5))),
    Case("traversability-eval-marker-frames-0", EVAL, ("sarbot-stereo.yaml", "frames", "0"), "silent", copy("ds", "ds", marker(frames=0))),
    Case("traversability-eval-left-folder-missing", EVAL, ("left", "no images"), "clear", copy("ds", "ds", rm("left"))),
    Case("traversability-eval-marker-frames-missing", EVAL, ("sarbot-stereo.yaml", "frames"), "silent", copy("ds", "ds", marker(frames=DELETE))),
    Case("traversability-eval-marker-frames-text", EVAL, ("sarbot-stereo.yaml", "frames", "many"), "silent", copy("ds", "ds", marker(frames="many"))),
    Case("traversability-eval-calib-missing", EVAL, ("calib.yaml", "No such file"), "clear", copy("ds", "ds", rm("calib.yaml"))),
    Case("traversability-eval-calib-no-fx", EVAL, ("calib.yaml", "fx", "missing"), "silent", copy("ds", "ds", put("calib.yaml", yaml.safe_dump({"camera": {k: v for k, v in CALIB.items() if k != "fx"}})))),
    Case("traversability-eval-calib-cx-5000", EVAL, ("calib.yaml", "cx", "5000"), "silent", copy("ds", "ds", put("calib.yaml", yaml.safe_dump({"camera": CALIB | {"cx": 5000.0}})))),
    Case("traversability-eval-right-missing", EVAL, ("right", "000001.png"), "clear", copy("ds", "ds", rm("right/000001.png"))),
    Case("traversability-eval-extra-right", EVAL, ("right", "000002.png"), "silent", copy("ds", "ds", lambda r: shutil.copy(r / "right/000000.png", r / "right/000002.png"))),
    Case("traversability-eval-extra-left", EVAL, ("sarbot-stereo.yaml", "2 frames", "3"), "silent",
         copy("ds", "ds", lambda r: [shutil.copy(r / f"{s}/000001.png", r / f"{s}/000002.png") for s in ("left", "right", "obstacle", "disparity", "height")])),
    Case("traversability-eval-frame-names-gap", EVAL, ("000002", "000001"), "silent",
         copy("ds", "ds", lambda r: [(r / f"{s}/000001.png").rename(r / f"{s}/000002.png") for s in ("left", "right", "obstacle", "disparity", "height")])),
    Case("traversability-eval-obstacle-missing-one", EVAL, ("obstacle", "000001.png"), "silent", copy("ds", "ds", rm("obstacle/000001.png"))),
    Case("traversability-eval-obstacle-folder-missing", EVAL, ("obstacle",), "silent", copy("ds", "ds", rm("obstacle"))),
    Case("traversability-eval-disparity-missing-one", EVAL, ("disparity", "000000.png"), "silent", copy("ds", "ds", rm("disparity/000000.png"))),
    Case("traversability-eval-height-missing-one", EVAL, ("height", "000000.png"), "silent", copy("ds", "ds", rm("height/000000.png"))),
    Case("traversability-eval-left-corrupt", EVAL, ("left", "000001.png", "cannot read image"), "clear", copy("ds", "ds", put("left/000001.png", b"junk"))),
    Case("traversability-eval-left-other-size", EVAL, ("left", "000001.png", "80x60", "160x120"), "wrong", copy("ds", "ds", put_image("left/000001.png", np.zeros((60, 80, 3), np.uint8)))),
    Case("traversability-eval-obstacle-other-size", EVAL, ("obstacle", "000000.png", "80x60"), "clear", copy("ds", "ds", put_image("obstacle/000000.png", np.zeros((60, 80), np.uint8)))),
    Case("traversability-eval-obstacle-bad-values", EVAL, ("obstacle", "000000.png", "0, 128, 255"), "silent", copy("ds", "ds", put_image("obstacle/000000.png", np.full(CAM.shape, 7, np.uint8)))),
    Case("traversability-eval-obstacle-colour", EVAL, ("obstacle", "000000.png", "single-channel"), "silent", copy("ds", "ds", put_image("obstacle/000000.png", np.full((*CAM.shape, 3), (0, 0, 255), np.uint8)))),
    Case("traversability-eval-disparity-8bit", EVAL, ("disparity", "000000.png", "uint16"), "clear", copy("ds", "ds", put_image("disparity/000000.png", np.zeros(CAM.shape, np.uint8)))),
    Case("traversability-eval-disparity-corrupt", EVAL, ("disparity", "000000.png", "cannot read"), "clear", copy("ds", "ds", put("disparity/000000.png", b"junk"))),
    Case("traversability-eval-disparity-other-size", EVAL, ("disparity", "000000.png", "80x60"), "wrong", copy("ds", "ds", put_image("disparity/000000.png", np.zeros((60, 80), np.uint16)))),
    Case("traversability-eval-height-8bit", EVAL + " --min-height 0.1", ("height", "000000.png", "uint16"), "silent", copy("ds", "ds", put_image("height/000000.png", np.zeros(CAM.shape, np.uint8)))),
    Case("traversability-eval-height-other-size", EVAL + " --min-height 0.1", ("height", "000000.png", "80x60"), "wrong", copy("ds", "ds", put_image("height/000000.png", np.zeros((60, 80), np.uint16)))),
    # ---- eval traversability: the numbers
    Case("traversability-eval-max-range-0", EVALB + " --max-range 0", ("--max-range", "0"), "traceback"),
    Case("traversability-eval-max-range-negative", EVALB + " --max-range -5", ("--max-range", "-5"), "silent"),
    Case("traversability-eval-max-range-nan", EVALB + " --max-range nan", ("--max-range", "nan"), "silent"),
    Case("traversability-eval-max-range-inf", EVALB + " --max-range inf", ("--max-range", "inf"), "silent"),
    Case("traversability-eval-max-range-text", EVALB + " --max-range far", ("--max-range", "invalid float"), "clear"),
    Case("traversability-eval-max-range-without-disparity", EVAL + " --max-range 10", ("disparity", "--max-range"), "clear", copy("ds", "ds", rm("disparity"))),
    Case("traversability-eval-min-height-negative", EVALB + " --min-height -1", ("--min-height", "-1"), "silent"),
    Case("traversability-eval-min-height-nan", EVALB + " --min-height nan", ("--min-height", "nan"), "silent"),
    Case("traversability-eval-min-height-inf", EVALB + " --min-height inf", ("--min-height", "inf"), "silent"),
    Case("traversability-eval-min-height-without-height", EVAL + " --min-height 0.1", ("height", "--min-height"), "silent", copy("ds", "ds", rm("height"))),
    Case("traversability-eval-limit-0", EVALB + " --limit 0", ("--limit", "0"), "silent"),
    Case("traversability-eval-limit-negative", EVALB + " --limit -1", ("--limit", "-1"), "silent"),
    Case("traversability-eval-limit-text", EVALB + " --limit all", ("--limit", "invalid int"), "clear"),
    Case("traversability-eval-out-is-a-file", EVALB + " --out {tmp}/out", ("--out", "a file"), "traceback", write("out", "mine")),
    Case("traversability-eval-out-read-only", EVALB + " --out {ro}/out", ("--out", "cannot"), "traceback", readonly),
    Case("traversability-eval-bad-frame-writes-no-pictures", EVAL + " --out {tmp}/out", ("000001.png", "cannot read image"), "wrong", copy("ds", "ds", put("left/000001.png", b"junk"))),
    # ---- eval traversability: KITTI road layout
    Case("traversability-eval-kitti-right-missing", EVALK, ("image_3", "um_000000.png"), "clear", copy("kitti", "kitti", rm("data_road_right"))),
    Case("traversability-eval-kitti-calib-missing", EVALK, ("calib", "um_000000.txt"), "clear", copy("kitti", "kitti", rm("data_road/training/calib/um_000000.txt"))),
    Case("traversability-eval-kitti-calib-cx-5000", EVALK, ("um_000000.txt", "cx", "5000"), "silent", copy("kitti", "kitti", put("data_road/training/calib/um_000000.txt", kitti_text(cx=5000.0)))),
    Case("traversability-eval-kitti-gt-other-size", EVALK, ("um_road_000000.png", "80x60"), "clear", copy("kitti", "kitti", put_image("data_road/training/gt_image_2/um_road_000000.png", np.zeros((60, 80, 3), np.uint8)))),
    Case("traversability-eval-kitti-right-other-size", EVALK, ("image_3", "um_000000.png", "80x60"), "wrong", copy("kitti", "kitti", put_image("data_road_right/training/image_3/um_000000.png", np.zeros((60, 80, 3), np.uint8)))),
    Case("traversability-eval-kitti-no-images", EVALK, ("image_2", "no images"), "clear", copy("kitti", "kitti", rm("data_road/training/image_2/um_000000.png"))),
    # ---- bench traversability
    Case("traversability-bench-repeat-0", "bench traversability --size 160x120 --repeat 0", ("--repeat", "0"), "wrong"),
    Case("traversability-bench-repeat-negative", "bench traversability --size 160x120 --repeat -3", ("--repeat", "-3"), "wrong"),
    Case("traversability-bench-repeat-1e6", "bench traversability --size 160x120 --repeat 1000000", ("--repeat", "1000000"), "hang"),
    Case("traversability-bench-size-0", "bench traversability --size 0x0 --repeat 1", ("--size", "positive"), "clear"),
    Case("traversability-bench-size-text", "bench traversability --size big --repeat 1", ("--size", "WIDTHxHEIGHT"), "clear"),
    Case("traversability-bench-size-huge", "bench traversability --size 100000x100000 --repeat 1", ("--size", "100000x100000"), "traceback"),
    Case("traversability-bench-size-tiny", "bench traversability --size 8x6 --repeat 1", ("--size", "8x6"), "wrong"),
    Case("traversability-bench-dataset-missing", BENCH + " --dataset {tmp}/none", ("none", "not a directory"), "wrong"),
    Case("traversability-bench-dataset-is-a-file", BENCH + " --dataset {tmp}/f", ("f", "not a directory"), "wrong", write("f", "x")),
    Case("traversability-bench-dataset-broken", BENCH + " --dataset {tmp}/ds", ("sarbot-stereo.yaml", "frames"), "silent", copy("ds", "ds", marker(frames=7))),
    # ---- sim waypoints / view
    Case("sim-waypoints-scenario-unknown", "sim waypoints --scenario moon", ("moon", "field, rubble, passages"), "clear"),
    Case("sim-waypoints-seed-negative", "sim waypoints --seed -1", ("--seed", ">= 0"), "clear"),
    Case("sim-view-out-is-a-file", VIEW, ("--out", "a file"), "traceback", write("view", "mine")),
    Case("sim-view-out-under-a-file", VIEW.replace("{tmp}/view", "{tmp}/f/view"), ("--out", "a file"), "traceback", write("f", "mine")),
    Case("sim-view-out-read-only", VIEW.replace("{tmp}/view", "{ro}/view"), ("--out", "cannot"), "traceback", readonly),
    Case("sim-view-width-0", "sim view --frames 0 --width 0 --out {tmp}/view", ("--width", "0"), "silent"),
    Case("sim-view-width-negative", "sim view --frames 0 --width -32 --out {tmp}/view", ("--width", "-32"), "wrong"),
    Case("sim-view-width-huge", "sim view --frames 0 --width 100000 --height 24 --out {tmp}/view", ("--width", "100000"), "traceback"),
    Case("sim-view-height-0", "sim view --frames 0 --width 32 --height 0 --out {tmp}/view", ("--height", "0"), "silent"),
    Case("sim-view-height-huge", "sim view --frames 0 --width 32 --height 100000 --out {tmp}/view", ("--height", "100000"), "traceback"),
    Case("sim-view-frames-negative", VIEW.replace("--frames 0", "--frames -1"), ("--frames", "-1"), "clear"),
    Case("sim-view-frames-1e6", VIEW.replace("--frames 0", "--frames 1000000"), ("--frames", "1000000"), "hang"),
    Case("sim-view-seed-negative", VIEW + " --seed -1", ("--seed", ">= 0"), "clear"),
    Case("sim-view-scenario-unknown", VIEW + " --scenario moon", ("moon", "field, rubble, passages"), "clear"),
    # ---- sim export-stereo
    Case("sim-export-stereo-out-is-a-file", EXS, ("exp", "a file"), "traceback", write("exp", "mine")),
    Case("sim-export-stereo-out-under-a-file", EXS.replace("{tmp}/exp", "{tmp}/f/exp"), ("f", "a file"), "traceback", write("f", "mine")),
    Case("sim-export-stereo-out-read-only", EXS.replace("{tmp}/exp", "{ro}/exp"), ("exp", "cannot"), "traceback", readonly),
    Case("sim-export-stereo-not-empty", EXS, ("exp", "not empty", "--overwrite"), "clear", write("exp/notes.txt", "mine")),
    Case("sim-export-stereo-overwrite-foreign-folder", EXS + " --overwrite", ("exp", "not a sarbot stereo dataset"), "silent", write("exp/notes.txt", "mine")),
    Case("sim-export-stereo-overwrite-victims-export", EXS + " --overwrite", ("exp", "not a sarbot stereo dataset"), "silent", copy("drive", "exp")),
    Case("sim-export-stereo-frames-0", EXS.replace("--frames 1", "--frames 0"), ("--frames", "0"), "clear"),
    Case("sim-export-stereo-frames-negative", EXS.replace("--frames 1", "--frames -2"), ("--frames", "-2"), "clear"),
    Case("sim-export-stereo-frames-1e7", EXS.replace("--frames 1", "--frames 10000000"), ("--frames", "10000000"), "wrong"),
    Case("sim-export-stereo-width-huge", EXS.replace("--width 32", "--width 100000"), ("--width", "100000"), "traceback"),
    Case("sim-export-stereo-width-0", EXS.replace("--width 32", "--width 0"), ("--width", "0"), "silent"),
    Case("sim-export-stereo-height-negative", EXS.replace("--height 24", "--height -24"), ("--height", "-24"), "wrong"),
    Case("sim-export-stereo-width-text", EXS.replace("--width 32", "--width wide"), ("--width", "invalid int"), "clear"),
    Case("sim-export-stereo-seed-negative", EXS + " --seed -1", ("--seed", ">= 0"), "clear"),
    Case("sim-export-stereo-scenario-unknown", EXS + " --scenario moon", ("moon", "field, rubble, passages"), "clear"),
    # ---- sim export-victims
    Case("sim-export-victims-out-is-a-file", EXV, ("exp", "a file"), "traceback", write("exp", "mine")),
    Case("sim-export-victims-out-read-only", EXV.replace("{tmp}/exp", "{ro}/exp"), ("exp", "cannot"), "traceback", readonly),
    Case("sim-export-victims-not-empty", EXV, ("exp", "not empty", "--overwrite"), "clear", write("exp/notes.txt", "mine")),
    Case("sim-export-victims-overwrite-foreign-folder", EXV + " --overwrite", ("exp", "not a victims export"), "silent", write("exp/notes.txt", "mine")),
    Case("sim-export-victims-overwrite-stereo-dataset", EXV + " --overwrite", ("exp", "not a victims export"), "silent", copy("ds", "exp")),
    Case("sim-export-victims-frames-0", EXV.replace("--frames 1", "--frames 0"), ("--frames", "0"), "clear"),
    Case("sim-export-victims-frames-1e7", EXV.replace("--frames 1", "--frames 10000000"), ("--frames", "10000000"), "wrong"),
    Case("sim-export-victims-width-huge", EXV.replace("--width 32", "--width 100000"), ("--width", "100000"), "traceback"),
    Case("sim-export-victims-height-0", EXV.replace("--height 24", "--height 0"), ("--height", "0"), "silent"),
    # ---- bench sim
    Case("sim-bench-repeats-0", "bench sim --repeats 0", ("--repeats", "0"), "clear"),
    Case("sim-bench-repeats-negative", "bench sim --repeats -1", ("--repeats", "-1"), "clear"),
    Case("sim-bench-repeats-1e9", "bench sim --repeats 1000000000", ("--repeats", "1000000000"), "hang"),
    Case("sim-bench-seconds-0", "bench sim --repeats 1 --seconds 0", ("--seconds", "0"), "clear"),
    Case("sim-bench-seconds-nan", "bench sim --repeats 1 --seconds nan", ("--seconds", "nan"), "wrong"),
    Case("sim-bench-seconds-inf", "bench sim --repeats 1 --seconds inf", ("--seconds", "inf"), "traceback"),
    Case("sim-bench-seconds-1e9", "bench sim --repeats 1 --seconds 1e9", ("--seconds", "1e+09"), "hang"),
    Case("sim-bench-scenario-unknown", BSIM + " --scenario moon", ("moon", "field, rubble, passages"), "clear"),
    Case("sim-bench-seed-negative", BSIM + " --seed -1", ("--seed", ">= 0"), "clear"),
    # ---- control demo / eval missions
    Case("control-demo-out-is-a-file", DEMO + " --out {tmp}/out", ("--out", "a file"), "traceback", write("out", "mine")),
    Case("control-demo-out-under-a-file", DEMO + " --out {tmp}/f/out", ("--out", "a file"), "traceback", write("f", "mine")),
    Case("control-demo-out-read-only", DEMO + " --out {ro}/out", ("--out", "cannot"), "traceback", readonly),
    Case("control-demo-gps-noise-1e6", DEMO + " --gps-noise 1e6", ("--gps-noise", "1e+06"), "hang"),
    Case("control-demo-gps-noise-100", DEMO + " --gps-noise 100", ("--gps-noise", "100"), "silent"),
    Case("control-demo-gps-noise-inf", DEMO + " --gps-noise inf", ("--gps-noise", "inf"), "wrong"),
    Case("control-demo-gps-noise-nan", DEMO + " --gps-noise nan", ("--gps-noise", "nan"), "clear"),
    Case("control-demo-gps-noise-negative", DEMO + " --gps-noise -1", ("--gps-noise", "-1"), "clear"),
    Case("control-demo-gps-noise-text", DEMO + " --gps-noise lots", ("--gps-noise", "invalid float"), "clear"),
    Case("control-demo-lambda-2", DEMO + " --lambda 2", ("--lambda", "[0, 1]"), "clear"),
    Case("control-demo-lambda-nan", DEMO + " --lambda nan", ("--lambda", "[0, 1]"), "clear"),
    Case("control-demo-lambda-without-combined", DEMO + " --strategy reliability --lambda 0.3", ("--lambda", "reliability"), "silent"),
    Case("control-demo-seed-negative", DEMO + " --seed -1", ("--seed", ">= 0"), "wrong"),
    Case("control-demo-scene-unknown", "control demo --scene moon", ("--scene", "invalid choice"), "clear"),
    Case("control-demo-strategy-unknown", DEMO + " --strategy best", ("--strategy", "invalid choice"), "clear"),
    Case("control-missions-lambda-negative", "eval missions --lambda -0.5", ("--lambda", "[0, 1]"), "clear"),
    Case("control-missions-lambda-inf", "eval missions --lambda inf", ("--lambda", "[0, 1]"), "clear"),
    Case("control-missions-seed-negative", "eval missions --seed -1", ("--seed", ">= 0"), "wrong"),
    # ---- eval tracking: the drive folder
    Case("eval-tracking-drive-missing", "eval tracking {tmp}/none --no-network", ("none", "folder"), "wrong"),
    Case("eval-tracking-drive-is-a-file", "eval tracking {tmp}/f --no-network", ("f", "folder"), "wrong", write("f", "x")),
    Case("eval-tracking-drive-empty", TRACK, ("drive", "calib.yaml"), "clear", mkdir("drive")),
    Case("eval-tracking-calib-missing", TRACK, ("calib.yaml", "no such file"), "clear", copy("drive", "drive", rm("calib.yaml"))),
    Case("eval-tracking-calib-no-fx", TRACK, ("calib.yaml", "fx", "missing"), "silent", copy("drive", "drive", put("calib.yaml", yaml.safe_dump({"camera": {k: v for k, v in CALIB.items() if k != "fx"}})))),
    Case("eval-tracking-calib-baseline-1e-9", TRACK, ("calib.yaml", "baseline_m"), "silent", copy("drive", "drive", put("calib.yaml", yaml.safe_dump({"camera": CALIB | {"baseline_m": 1e-9}})))),
    Case("eval-tracking-poses-missing", TRACK, ("poses.jsonl", "no such file"), "clear", copy("drive", "drive", rm("poses.jsonl"))),
    Case("eval-tracking-poses-empty", TRACK, ("poses.jsonl", "empty"), "silent", copy("drive", "drive", put("poses.jsonl", ""))),
    Case("eval-tracking-poses-not-json", TRACK, ("poses.jsonl", "line 1", "not JSON"), "clear", copy("drive", "drive", put("poses.jsonl", "{frame: 0\n"))),
    Case("eval-tracking-poses-not-an-object", TRACK, ("poses.jsonl", "line 1", "object"), "clear", copy("drive", "drive", put("poses.jsonl", "[1, 2]\n"))),
    Case("eval-tracking-poses-missing-key", TRACK, ("poses.jsonl", "line 2", "missing yaw"), "clear", copy("drive", "drive", poses(drive_record(0), drive_record(1, yaw=DELETE)))),
    Case("eval-tracking-poses-x-text", TRACK, ("poses.jsonl", "line 1", "x"), "silent", copy("drive", "drive", poses(drive_record(0, x="east"), drive_record(1)))),
    Case("eval-tracking-poses-x-nan", TRACK, ("poses.jsonl", "line 1", "x"), "silent", copy("drive", "drive", poses(json.dumps(drive_record(0)).replace('"x": 0.0', '"x": NaN'), drive_record(1)))),
    Case("eval-tracking-poses-gps-missing", TRACK, ("poses.jsonl", "line 2", "gps_east_m"), "clear", copy("drive", "drive", poses(drive_record(0), drive_record(1, gps_east_m=DELETE)))),
    Case("eval-tracking-poses-frames-out-of-order", TRACK, ("poses.jsonl", "line 2", "frame"), "silent", copy("drive", "drive", poses(drive_record(1), drive_record(0)))),
    Case("eval-tracking-poses-image-missing", TRACK, ("images/000001.png", "no such file"), "wrong", copy("drive", "drive", rm("images/000001.png"))),
    Case("eval-tracking-poses-right-missing", TRACK, ("right", "000001.png"), "wrong", copy("drive", "drive", rm("right/000001.png"))),
    Case("eval-tracking-poses-image-outside", TRACK, ("image", "L.png"), "wrong", copy("drive", "drive", poses(drive_record(0, image="../../L.png"), drive_record(1)))),
    Case("eval-tracking-box-nan", TRACK, ("poses.jsonl", "line 1", "box"), "silent", copy("drive", "drive", poses("{\"frame\": 0, \"image\": \"images/000000.png\", \"x\": 0, \"y\": 0, \"yaw\": 0, \"gps_east_m\": 0, \"gps_north_m\": 0, \"heading_rad\": 0, \"boxes\": [{\"person\": 0, \"box\": [NaN, 1, 2, 3], \"truncated\": false}]}", drive_record(1)))),
    Case("eval-tracking-box-negative", TRACK, ("poses.jsonl", "line 1", "box"), "silent", copy("drive", "drive", poses(box([-50, -40, -10, -5]), drive_record(1)))),
    Case("eval-tracking-box-outside-image", TRACK, ("poses.jsonl", "line 1", "box", "160x120"), "silent", copy("drive", "drive", poses(box([100, 50, 900, 700]), drive_record(1)))),
    Case("eval-tracking-box-inverted", TRACK, ("poses.jsonl", "line 1", "box"), "silent", copy("drive", "drive", poses(box([100, 60, 50, 20]), drive_record(1)))),
    Case("eval-tracking-box-three-numbers", TRACK, ("poses.jsonl", "line 1", "box"), "wrong", copy("drive", "drive", poses(box([1, 2, 3]), drive_record(1)))),
    Case("eval-tracking-box-unknown-person", TRACK, ("poses.jsonl", "line 1", "person 9"), "silent", copy("drive", "drive", poses(drive_record(0, boxes=[{"person": 9, "box": [60, 54, 100, 66], "truncated": False}]), drive_record(1)))),
    # ---- eval tracking: the truth
    Case("eval-tracking-truth-missing", TRACK, ("victims.json", "no such file"), "clear", copy("drive", "drive", rm("victims.json"))),
    Case("eval-tracking-truth-not-json", TRACK, ("victims.json", "not JSON"), "wrong", copy("drive", "drive", put("victims.json", "{people"))),
    Case("eval-tracking-truth-no-datum", TRACK, ("victims.json", "datum"), "traceback", copy("drive", "drive", truth(datum=DELETE))),
    Case("eval-tracking-truth-datum-lat-200", TRACK, ("victims.json", "lat_deg"), "wrong", copy("drive", "drive", truth(datum={"lat_deg": 200.0, "lon_deg": 4.0, "alt_m": 0.0}))),
    Case("eval-tracking-truth-people-not-a-list", TRACK, ("victims.json", "people"), "traceback", copy("drive", "drive", truth(people={"a": 1}))),
    Case("eval-tracking-truth-person-no-position", TRACK, ("victims.json", "east_m"), "silent", copy("drive", "drive", truth(people=[{"id": 0, "kind": "lying"}]))),
    # ---- eval tracking: the numbers and the output folder
    Case("eval-tracking-match-m-0", TRACKB + " --match-m 0", ("--match-m", "0"), "silent"),
    Case("eval-tracking-match-m-negative", TRACKB + " --match-m -2", ("--match-m", "-2"), "silent"),
    Case("eval-tracking-match-m-nan", TRACKB + " --match-m nan", ("--match-m", "nan"), "silent"),
    Case("eval-tracking-match-m-1e6", TRACKB + " --match-m 1e6", ("--match-m", "1e+06"), "silent"),
    Case("eval-tracking-limit-0", TRACKB + " --limit 0", ("--limit", "0"), "silent"),
    Case("eval-tracking-limit-negative", TRACKB + " --limit -1", ("--limit", "-1"), "silent"),
    Case("eval-tracking-out-is-a-file", TRACKB + " --out {tmp}/out", ("--out", "a file"), "traceback", write("out", "mine")),
    Case("eval-tracking-out-read-only", TRACKB + " --out {ro}/out", ("--out", "cannot"), "traceback", readonly),
    Case("eval-tracking-pose-unknown", TRACKB + " --pose best", ("--pose", "invalid choice"), "clear"),
    Case("eval-tracking-second-drive-broken", "eval tracking {base}/drive {tmp}/drive --no-network --out {tmp}/maps", ("drive", "victims.json"), "traceback", copy("drive", "drive", truth(datum=DELETE))),
]


# ---------------------------------------------------------------------------------------------- the checks
def tree(root: Path) -> dict[str, str]:
    """Every file and folder under ``root`` with a hash of its content (folders: ``dir``)."""
    out = {}
    for p in sorted(root.rglob("*")):
        rel = str(p.relative_to(root))
        out[rel] = "dir" if p.is_dir() else hashlib.sha1(p.read_bytes()).hexdigest()
    return out


def run(argv: list[str], capfd) -> tuple[int, str]:
    """``sarbot ARGV`` in this process: its exit code and stderr (an argparse error is exit code 2)."""
    try:
        code = main(argv)
    except SystemExit as e:  # argparse: usage line(s) and one error line
        code = e.code if isinstance(e.code, int) else 1
    return code, capfd.readouterr().err


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input_gives_one_clear_line_and_writes_nothing(case: Case, base: Path, tmp_path: Path, capfd,
                                                            monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    if case.setup is not None:
        case.setup(tmp_path, base)
    ro = resolve_ro(tmp_path) if "{ro}" in case.argv else ""
    argv = case.argv.format(tmp=tmp_path, base=base, ro=ro).split()
    before_tmp, before_base = tree(tmp_path), tree(base)
    try:
        code, err = run(argv, capfd)
    finally:
        if (tmp_path / "ro").exists():
            (tmp_path / "ro").chmod(stat.S_IRWXU)
    lines = err.strip().splitlines()
    assert code != 0, f"exit code 0 (a silent success): {err!r}"
    assert "Traceback" not in err
    assert lines, "nothing on stderr"
    if not lines[0].startswith("usage:"):  # argparse's own errors come after its usage lines
        assert len(lines) == 1, f"more than one line on stderr: {err!r}"
    assert lines[-1].startswith("sarbot"), lines[-1]
    for text in case.expect:
        assert text.lower() in lines[-1].lower(), f"{text!r} not in {lines[-1]!r}"
    assert tree(tmp_path) == before_tmp, "the case's folder changed (output left behind or old output touched)"
    assert tree(base) == before_base, "the shared inputs changed"


def test_the_table_counts_every_module() -> None:
    """The ids group the cases by module; every case says how it ended before issue 20's fixes."""
    modules = ("traversability-", "sim-", "control-", "eval-tracking-")
    assert all(c.id.startswith(modules) for c in CASES)
    assert all(c.before in ("clear", "wrong", "traceback", "silent", "hang") for c in CASES)
    assert len({c.id for c in CASES}) == len(CASES)


def test_export_overwrite_replaces_the_old_dataset(base, tmp_path, capfd, monkeypatch) -> None:
    """``export-stereo --overwrite`` with fewer frames leaves only the new frames (before: the old ones stayed
    beside them, and ``eval`` scored them); an export that fails half-way leaves the previous one as it was and
    no staging folder behind (before: a half-written folder). Both were silent wrong results; the summary in
    docs/faults.md counts them with the table. The export itself is stood in for by the dataset writer (no
    rendering: the simulator's own export is tested in tests/sim/test_export.py)."""
    import contextlib

    import sarbot.cli.sim as cli_sim
    from sarbot.perception.stereo_dataset import open_stereo_dataset
    from sarbot.sim import export

    def one_frame(sim, stage, frames, progress=True):
        writer = SarbotStereoWriter(stage, CAM, scenario="test", seed=1)
        pair = render_pair(CAM, (), seed=1)
        writer.add(pair.left, pair.right, np.zeros(CAM.shape, np.uint8))
        return {"frames": 1, "out": str(stage)}

    def half_written(sim, stage, frames, progress=True):
        one_frame(sim, stage, frames)
        raise ValueError("rendering failed (test)")

    monkeypatch.setattr(cli_sim, "_sim", lambda args: contextlib.nullcontext())
    out = tmp_path / "exp"
    shutil.copytree(base / "ds", out)  # a previous export: 2 frames with disparity ground truth
    argv = ["sim", "export-stereo", str(out), "--frames", "1", "--overwrite", "--json"]
    monkeypatch.setattr(export, "export_stereo", one_frame)
    assert main(argv) == 0
    assert json.loads(capfd.readouterr().out)["out"] == str(out)
    ds = open_stereo_dataset(out)
    assert len(ds.frames) == 1 and ds.frames[0].disparity_gt is None
    assert sorted(p.name for p in (out / "left").iterdir()) == ["000000.png"]
    before = tree(out)
    monkeypatch.setattr(export, "export_stereo", half_written)
    assert main(argv) == 2
    assert "rendering failed (test)" in capfd.readouterr().err
    assert tree(out) == before  # the previous export as it was
    assert sorted(p.name for p in tmp_path.iterdir()) == ["exp"]  # no staging folder left


def test_export_library_overwrite_clears_what_it_replaces(tmp_path) -> None:
    """The library's own ``overwrite`` (callers without the command line): the old frames, marker, poses
    go before the new ones are written; other files stay."""
    from sarbot.sim.export import _prepare

    for rel in ("left/000000.png", "left/000001.png", "sarbot-stereo.yaml", "poses.jsonl", "notes.txt"):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text("old")
    with pytest.raises(ValueError, match="not empty"):
        _prepare(tmp_path, ["left"], ["sarbot-stereo.yaml", "poses.jsonl"], overwrite=False)
    _prepare(tmp_path, ["left"], ["sarbot-stereo.yaml", "poses.jsonl"], overwrite=True)
    assert sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*")) == ["left", "notes.txt"]
    with pytest.raises(ValueError, match="is a file"):
        _prepare(tmp_path / "notes.txt", ["left"], [], overwrite=True)
