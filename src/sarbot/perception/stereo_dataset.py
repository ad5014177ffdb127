"""Stereo datasets with ground truth: read (both layouts) and written (the sarbot layout).

The traversability evaluation on them is :mod:`sarbot.evaluation.traversability`.

Two layouts are read (:func:`open_stereo_dataset` tells them apart):

**KITTI road** (as in ``../shared/data/stereo/kitti_road``)::

    data_road/training/image_2/<cat>_<id>.png         left, rectified
    data_road_right/training/image_3/<cat>_<id>.png   right, rectified
    data_road/training/calib/<cat>_<id>.txt           P2/P3 (+ Tr_cam_to_road)
    data_road/training/gt_image_2/<cat>_road_<id>.png road GT: blue > 0 = road

**sarbot stereo** (what ``sarbot sim export-stereo`` writes)::

    sarbot-stereo.yaml     {format: sarbot-stereo, version: 1, frames: N, ...}
    calib.yaml             sarbot camera YAML
    left/NNNNNN.png        right/NNNNNN.png
    obstacle/NNNNNN.png    uint8 GT per left pixel: 0 ground, 255 obstacle, 128 not evaluated
    disparity/NNNNNN.png   optional GT disparity, KITTI uint16 (d·256, 0 = none)
    height/NNNNNN.png      optional GT height of each pixel's point above the terrain
                           under it, uint16 mm (65535 = nothing rendered)
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import yaml

from sarbot.perception.camera import StereoCamera, load_camera

SARBOT_STEREO_MARKER = "sarbot-stereo.yaml"
SARBOT_STEREO_VERSION = 1
GT_GROUND, GT_IGNORE, GT_OBSTACLE = 0, 128, 255


@dataclass(frozen=True)
class StereoFrame:
    """One frame of a stereo dataset: file paths and its camera model (ground truth optional)."""

    name: str
    left: Path
    right: Path
    camera: StereoCamera
    road_gt: Path | None = None
    obstacle_gt: Path | None = None
    disparity_gt: Path | None = None
    height_gt: Path | None = None


@dataclass(frozen=True)
class StereoDataset:
    """A stereo dataset: its layout (``"kitti-road"`` or ``"sarbot"``) and its frames, sorted by name."""

    root: Path
    layout: str
    frames: tuple[StereoFrame, ...]


def imread_quiet(path: str | Path, flags: int = cv2.IMREAD_COLOR) -> np.ndarray | None:
    """``cv2.imread`` without OpenCV's own warnings on stderr (a corrupt file is the caller's one line)."""
    level = cv2.utils.logging.getLogLevel()
    cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_SILENT)
    try:
        return cv2.imread(str(path), flags)
    finally:
        cv2.utils.logging.setLogLevel(level)


def read_image(path: Path, flags: int = cv2.IMREAD_COLOR) -> np.ndarray:
    """Read an image or raise ``ValueError`` naming the file (cv2.imread only returns None).

    With the default ``IMREAD_COLOR`` the image must be 8-bit (a 16-bit one is not scaled down unseen)."""
    path = Path(path)
    if path.is_dir():
        raise ValueError(f"cannot read image {path}: it is a folder, expected an image file")
    if not path.is_file():
        raise ValueError(f"cannot read image {path}: no such file")
    image = imread_quiet(path, cv2.IMREAD_COLOR | cv2.IMREAD_ANYDEPTH if flags == cv2.IMREAD_COLOR else flags)
    if image is None:
        raise ValueError(f"cannot read image {path} (not an image, or corrupt)")
    if flags == cv2.IMREAD_COLOR and image.dtype != np.uint8:
        raise ValueError(f"image {path} is {image.dtype} ({8 * image.dtype.itemsize}-bit); expected an 8-bit image")
    return image


def read_pair(frame: "StereoFrame") -> tuple[np.ndarray, np.ndarray]:
    """A frame's left and right images (8-bit), checked against its camera's size (``ValueError`` naming the
    file that does not fit)."""
    images = []
    for path in (frame.left, frame.right):
        image = read_image(path)
        if image.shape[:2] != frame.camera.shape:
            raise ValueError(f"image {path} is {image.shape[1]}x{image.shape[0]} px; its camera model expects "
                             f"{frame.camera.width}x{frame.camera.height}")
        images.append(image)
    return images[0], images[1]


def _image_size(path: Path) -> tuple[int, int]:
    image = read_image(path, cv2.IMREAD_UNCHANGED)
    return image.shape[1], image.shape[0]


def open_stereo_dataset(root: str | Path) -> StereoDataset:
    """Open a KITTI-road or sarbot stereo dataset at ``root``; ``ValueError`` if it is neither, or if its
    files do not fit together (see :func:`_open_sarbot`)."""
    root = Path(root)
    if not root.is_dir():
        raise ValueError(f"stereo dataset {root} is not a directory")
    if (root / SARBOT_STEREO_MARKER).is_file():
        return _open_sarbot(root)
    if (root / "data_road" / "training" / "image_2").is_dir():
        return _open_kitti_road(root)
    raise ValueError(
        f"{root} is not a stereo dataset: expected {SARBOT_STEREO_MARKER} (sarbot layout) "
        "or data_road/training/image_2 (KITTI road layout)"
    )


def _open_kitti_road(root: Path) -> StereoDataset:
    train = root / "data_road" / "training"
    right_dir = root / "data_road_right" / "training" / "image_3"
    frames = []
    for left in sorted((train / "image_2").glob("*.png")):
        stem = left.stem  # <cat>_<id>
        cat, _, ident = stem.rpartition("_")
        right = right_dir / left.name
        calib = train / "calib" / f"{stem}.txt"
        for needed in (right, calib):
            if not needed.is_file():
                raise ValueError(f"KITTI road frame {stem}: missing {needed}")
        gt = train / "gt_image_2" / f"{cat}_road_{ident}.png"
        camera = load_camera(calib, _image_size(left))
        frames.append(StereoFrame(stem, left, right, camera, road_gt=gt if gt.is_file() else None))
    if not frames:
        raise ValueError(f"KITTI road dataset {root} has no images in {train / 'image_2'}")
    return StereoDataset(root, "kitti-road", tuple(frames))


_SARBOT_GT = ("obstacle", "disparity", "height")


def _open_sarbot(root: Path) -> StereoDataset:
    """The sarbot layout, checked: the marker a mapping of format, version and ``frames`` N; ``left/`` holds
    exactly ``000000.png`` … N−1; ``right/`` the same names; ``obstacle/``, ``disparity/``, ``height/`` are
    optional, but one there holds the same names too (nothing missing, nothing extra)."""
    mpath = root / SARBOT_STEREO_MARKER
    try:
        meta = yaml.safe_load(mpath.read_text(encoding="utf-8"))
    except (yaml.YAMLError, UnicodeDecodeError) as err:
        raise ValueError(f"{mpath} is not valid YAML: {' '.join(str(err).split())}") from None
    if meta is None:
        meta = {}
    if not isinstance(meta, dict):
        raise ValueError(f"{mpath}: expected a mapping (format, version, frames, ...), got {type(meta).__name__}")
    if meta.get("format") != "sarbot-stereo" or meta.get("version") != SARBOT_STEREO_VERSION:
        raise ValueError(
            f"{mpath}: expected format sarbot-stereo version {SARBOT_STEREO_VERSION}, "
            f"got format {meta.get('format')!r} version {meta.get('version')!r}"
        )
    n = meta.get("frames")
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"{mpath}: frames is {n!r}; expected the number of frames (a whole number >= 1)")
    camera = StereoCamera.from_yaml(root / "calib.yaml")
    names = [p.name for p in sorted((root / "left").glob("*.png"))]
    if not names:
        raise ValueError(f"sarbot stereo dataset {root} has no images in {root / 'left'}")
    if len(names) != n:
        raise ValueError(f"{mpath} says {n} frames, {root / 'left'} holds {len(names)}; expected one left image per frame")
    expected = [f"{i:06d}.png" for i in range(n)]
    if names != expected:
        missing = sorted(set(expected) - set(names))
        extra = sorted(set(names) - set(expected))
        raise ValueError(f"sarbot stereo dataset {root}: left/{missing[0]} is missing and left/{extra[0]} is not a frame "
                         f"(expected 000000.png to {n - 1:06d}.png)")
    want = set(names)
    present = {}
    for sub in ("right", *_SARBOT_GT):
        folder = root / sub
        if not folder.is_dir():
            if sub == "right":
                raise ValueError(f"sarbot stereo dataset {root}: {folder} is missing; expected a right image per frame")
            present[sub] = False
            continue
        have = {p.name for p in folder.glob("*.png")}
        if sub in _SARBOT_GT and not have:
            present[sub] = False
            continue
        missing, extra = sorted(want - have), sorted(have - want)
        if missing:
            raise ValueError(f"sarbot stereo frame {missing[0][:-4]}: missing {folder / missing[0]} "
                             f"({sub}/ holds {len(have & want)} of the {n} frames)")
        if extra:
            raise ValueError(f"sarbot stereo dataset {root}: {folder / extra[0]} is not a frame "
                             f"(no left/{extra[0]}; expected 000000.png to {n - 1:06d}.png)")
        present[sub] = True
    frames = tuple(
        StereoFrame(
            name[:-4],
            root / "left" / name,
            root / "right" / name,
            camera,
            obstacle_gt=root / "obstacle" / name if present["obstacle"] else None,
            disparity_gt=root / "disparity" / name if present["disparity"] else None,
            height_gt=root / "height" / name if present["height"] else None,
        )
        for name in names
    )
    return StereoDataset(root, "sarbot", frames)


class SarbotStereoWriter:
    """Writes a dataset in the sarbot stereo layout (the simulator's export uses this).

    ``obstacle`` ground truth per frame is uint8 with :data:`GT_GROUND`,
    :data:`GT_OBSTACLE` and :data:`GT_IGNORE`; ``disparity`` (optional) float px
    with NaN where there is none; ``height`` (optional) uint16 mm. ``info`` goes
    into the marker file (scenario, seed, ...). The marker is rewritten after
    every frame (its ``frames`` is what the reader checks the folders against);
    ``sarbot sim export-stereo`` writes into a staging folder that takes the
    dataset's name only when the export is done, so an interrupted export is
    never found under it.
    """

    def __init__(self, root: str | Path, camera: StereoCamera, **info) -> None:
        self.root = Path(root)
        self.camera = camera
        self.info = info
        self.frames = 0
        for sub in ("left", "right", "obstacle", "disparity", "height"):
            (self.root / sub).mkdir(parents=True, exist_ok=True)
        camera.to_yaml(self.root / "calib.yaml")

    def add(self, left: np.ndarray, right: np.ndarray, obstacle: np.ndarray, disparity: np.ndarray | None = None,
            height: np.ndarray | None = None) -> str:
        """Write one frame; returns its name. Images must match the camera size."""
        from sarbot.perception.disparity import write_kitti_disparity

        for name, image in (("left", left), ("right", right), ("obstacle", obstacle)):
            self.camera.check_image(image, f"{name} image")
        if obstacle.dtype != np.uint8 or obstacle.ndim != 2:
            raise ValueError(f"obstacle ground truth must be a (rows, cols) uint8 image, got {obstacle.dtype} {obstacle.shape}")
        bad = ~np.isin(obstacle, (GT_GROUND, GT_IGNORE, GT_OBSTACLE))
        if bad.any():
            raise ValueError(f"obstacle ground truth holds values other than 0, 128, 255 (e.g. {obstacle[bad][0]})")
        name = f"{self.frames:06d}"
        for sub, image in (("left", left), ("right", right), ("obstacle", obstacle)):
            if not cv2.imwrite(str(self.root / sub / f"{name}.png"), image):
                raise ValueError(f"cannot write {self.root / sub / name}.png")
        if disparity is not None:
            self.camera.check_image(disparity, "disparity")
            write_kitti_disparity(self.root / "disparity" / f"{name}.png", disparity)
        if height is not None:
            self.camera.check_image(height, "height")
            if height.dtype != np.uint16 or height.ndim != 2:
                raise ValueError(f"height ground truth must be a (rows, cols) uint16 image (mm), got {height.dtype} {height.shape}")
            if not cv2.imwrite(str(self.root / "height" / f"{name}.png"), height):
                raise ValueError(f"cannot write {self.root / 'height' / name}.png")
        self.frames += 1
        meta = {"format": "sarbot-stereo", "version": SARBOT_STEREO_VERSION, "frames": self.frames, **self.info}
        tmp = self.root / (SARBOT_STEREO_MARKER + ".tmp")
        tmp.write_text(yaml.safe_dump(meta, sort_keys=False), encoding="utf-8")
        tmp.replace(self.root / SARBOT_STEREO_MARKER)
        return name
