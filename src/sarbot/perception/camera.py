"""Rectified stereo camera model, read from KITTI calibration files or sarbot's YAML.

Pixel coordinates (u, v) have their origin at the top-left corner, u to the right,
v down. The optical frame is x right / y down / z forward; steering angles α follow
REP 103 (radians, positive = left of the optical axis).
"""

from __future__ import annotations

import math
import re
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np
import yaml

from sarbot.config import CameraConfig
from sarbot.msgs import CameraInfo


@dataclass(frozen=True)
class StereoCamera:
    """Rectified stereo pair: left-camera intrinsics (px), baseline (m), image size (px).

    ``height_m`` / ``pitch_rad`` are the nominal mounting (pitch positive = down),
    optional priors; the ground line measures both per frame.
    """

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    baseline_m: float
    height_m: float | None = None
    pitch_rad: float | None = None

    def __post_init__(self) -> None:
        for name in ("width", "height"):
            value = getattr(self, name)
            if not isinstance(value, (int, np.integer)) or value <= 0:
                raise ValueError(f"camera {name} must be a positive integer (px), got {value!r}")
        for name in ("fx", "fy", "baseline_m"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"camera {name} must be a positive finite number, got {value!r}")
        for name in ("cx", "cy"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"camera {name} must be finite, got {getattr(self, name)!r}")

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) in pixels, as OpenCV orders it."""
        return (self.width, self.height)

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, cols), as NumPy orders it."""
        return (self.height, self.width)

    @property
    def hfov_rad(self) -> float:
        """Horizontal field of view in radians."""
        return 2.0 * math.atan(self.width / (2.0 * self.fx))

    def depth_from_disparity(self, disparity: np.ndarray | float) -> np.ndarray | float:
        """Depth z (m) along the optical axis for disparity (px): z = fx·B/d."""
        return self.fx * self.baseline_m / np.asarray(disparity, dtype=np.float64)

    def disparity_from_depth(self, depth_m: np.ndarray | float) -> np.ndarray | float:
        """Disparity (px) of a point at depth z (m)."""
        return self.fx * self.baseline_m / np.asarray(depth_m, dtype=np.float64)

    def column_angles(self) -> np.ndarray:
        """Steering angle α (rad, positive = left, REP 103) of each image column, shape (width,).

        Column u maps to α = atan((cx − u) / fx).
        """
        u = np.arange(self.width, dtype=np.float64)
        return np.arctan((self.cx - u) / self.fx)

    def scaled(self, width: int, height: int) -> "StereoCamera":
        """The same rig for images resized to ``width`` × ``height``."""
        sx, sy = width / self.width, height / self.height
        return replace(
            self,
            width=int(width),
            height=int(height),
            fx=self.fx * sx,
            fy=self.fy * sy,
            cx=(self.cx + 0.5) * sx - 0.5,
            cy=(self.cy + 0.5) * sy - 0.5,
        )

    def check_image(self, image: np.ndarray, name: str = "image") -> None:
        """Raise ``ValueError`` unless ``image`` is a 2-D or 3-channel array of this size."""
        if not isinstance(image, np.ndarray):
            raise ValueError(f"{name} must be a NumPy array, got {type(image).__name__}")
        if image.shape[:2] != self.shape:
            raise ValueError(
                f"{name} is {image.shape[1] if image.ndim > 1 else '?'}x{image.shape[0]} px, "
                f"the camera model expects {self.width}x{self.height}"
            )

    # ---------------------------------------------------------------- config, messages, files
    @classmethod
    def from_config(cls, cfg: CameraConfig) -> "StereoCamera":
        """The rig described by the config's ``camera`` section (``StereoCamera.from_config(CameraConfig())``
        is the default rig); ``ValueError`` naming the section unless it is plausible (:meth:`check_plausible`)."""
        camera = cls(**cfg.model_dump())
        camera.check_plausible("the config's camera section")
        return camera

    def to_info(self) -> CameraInfo:
        """The rig as it travels in messages (:class:`sarbot.msgs.CameraInfo`: intrinsics and baseline;
        the nominal mounting stays here)."""
        return CameraInfo(int(self.width), int(self.height), float(self.fx), float(self.fy), float(self.cx),
                          float(self.cy), float(self.baseline_m))

    @classmethod
    def from_info(cls, info: CameraInfo, height_m: float | None = None, pitch_rad: float | None = None) -> "StereoCamera":
        """The rig of a :class:`sarbot.msgs.CameraInfo`, with the nominal mounting if known."""
        return cls(info.width, info.height, info.fx, info.fy, info.cx, info.cy, info.baseline_m, height_m, pitch_rad)

    @classmethod
    def from_yaml(cls, path: str | Path) -> "StereoCamera":
        """Read sarbot's camera YAML (``camera:`` with the keys :data:`CALIBRATION_KEYS`; ``height_m`` and
        ``pitch_rad``, the nominal mounting, may be left out): every intrinsic must be there (nothing is
        taken from the default rig) and plausible (:meth:`check_plausible`); ``ValueError`` naming the file
        and the key otherwise."""
        path = Path(path)
        where = f"camera file {path}"
        if path.is_dir():
            raise ValueError(f"{where} is a folder, expected a calibration file (YAML)")
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as err:
            raise ValueError(f"cannot read {where}: {err.strerror}") from None
        except UnicodeDecodeError:
            raise ValueError(f"{where} is not text (binary?); expected a YAML calibration") from None
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as err:
            raise ValueError(f"{where} is not valid YAML: {' '.join(str(err).split())}") from None
        if data is None:
            raise ValueError(f"{where} is empty; expected camera: {{{', '.join(CALIBRATION_KEYS)}}}")
        if isinstance(data, dict) and "camera" in data and isinstance(data["camera"], dict):
            data = data["camera"]
        if not isinstance(data, dict):
            raise ValueError(f"{where}: expected a mapping of camera keys ({', '.join(CALIBRATION_KEYS)}), "
                             f"got {type(data).__name__}")
        return cls.from_mapping(data, where)

    @classmethod
    def from_mapping(cls, data: dict, where: str = "camera") -> "StereoCamera":
        """The camera of a calibration mapping (the keys of :meth:`from_yaml`), every value checked;
        ``where`` starts the messages (e.g. ``camera file calib.yaml``)."""
        unknown = [str(k) for k in data if k not in CALIBRATION_KEYS + MOUNTING_KEYS]
        if unknown:
            raise ValueError(f"{where}: unknown key {', '.join(unknown)}; expected {', '.join(CALIBRATION_KEYS)} "
                             f"(and optionally {', '.join(MOUNTING_KEYS)})")
        missing = [k for k in CALIBRATION_KEYS if k not in data]
        if missing:
            raise ValueError(f"{where}: {', '.join(missing)} missing; a calibration gives every one of "
                             f"{', '.join(CALIBRATION_KEYS)}")
        values: dict = {}
        for key in CALIBRATION_KEYS + MOUNTING_KEYS:
            if key not in data or (key in MOUNTING_KEYS and data[key] is None):
                continue
            v = data[key]
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ValueError(f"{where}: {key} is {v!r}; expected a number")
            if not math.isfinite(v):
                raise ValueError(f"{where}: {key} is {v!r}; expected a finite number")
            if key in ("width", "height"):
                if float(v) != int(v):
                    raise ValueError(f"{where}: {key} is {v!r}; expected a whole number of pixels")
                v = int(v)
            values[key] = v if key in ("width", "height") else float(v)
        _check_positive(values, where)
        camera = cls(**values)
        camera.check_plausible(where)
        return camera

    def check_plausible(self, where: str = "camera") -> None:
        """``ValueError`` (starting with ``where``) unless this is a rig a calibration can describe: image
        sizes up to :data:`MAX_IMAGE_PX`, a horizontal and vertical field of view between 0.5 and 170° (fx
        between width / 22 and 115 · width px, fy likewise), the principal point inside the image, a baseline
        of :data:`BASELINE_RANGE_M`, a camera height up to 100 m and a pitch within ±90°."""
        for key in ("width", "height"):
            v = getattr(self, key)
            if v > MAX_IMAGE_PX:
                raise ValueError(f"{where}: {key} {v!r} px; expected at most {MAX_IMAGE_PX} px")
        for key, size in (("fx", self.width), ("fy", self.height)):
            f = float(getattr(self, key))
            lo, hi = size / (2.0 * math.tan(math.radians(85.0))), size / (2.0 * math.tan(math.radians(0.25)))
            if not lo <= f <= hi:
                raise ValueError(f"{where}: {key} {f!r} px is no lens for {size} px (field of view "
                                 f"{math.degrees(2 * math.atan(size / (2 * f))):.3g}°); expected {lo:.3g} to {hi:.4g} px "
                                 "(0.5 to 170°)")
        for key, size in (("cx", self.width), ("cy", self.height)):
            c = float(getattr(self, key))
            if not -0.5 <= c <= size - 0.5:
                raise ValueError(f"{where}: {key} {c!r} px lies outside the {self.width}x{self.height} image; "
                                 f"expected the principal point inside it (-0.5 to {size - 0.5})")
        lo, hi = BASELINE_RANGE_M
        if not lo <= float(self.baseline_m) <= hi:
            raise ValueError(f"{where}: baseline_m {float(self.baseline_m)!r} m; expected {lo:g} to {hi:g} m")
        if self.height_m is not None and not 0.0 < float(self.height_m) <= 100.0:
            raise ValueError(f"{where}: height_m {float(self.height_m)!r} m; expected more than 0, at most 100 m")
        if self.pitch_rad is not None and not -math.pi / 2 <= float(self.pitch_rad) <= math.pi / 2:
            raise ValueError(f"{where}: pitch_rad {float(self.pitch_rad)!r}; expected -1.5708 to 1.5708 rad (±90°)")

    def to_yaml(self, path: str | Path) -> None:
        """Write this model as sarbot camera YAML (round-trips with :meth:`from_yaml`)."""
        data = {k: v for k, v in asdict(self).items() if v is not None}
        data = {k: (int(v) if k in ("width", "height") else float(v)) for k, v in data.items()}
        Path(path).write_text(yaml.safe_dump({"camera": data}, sort_keys=False), encoding="utf-8")

    @classmethod
    def from_kitti(cls, path: str | Path, width: int, height: int) -> "StereoCamera":
        """Read a KITTI calibration file: ``P2``/``P3`` (road, object) or ``P_rect_02``/``P_rect_03``.

        The baseline is (P2[0,3] − P3[0,3]) / fx. KITTI files do not store the image
        size, so it is given (it varies slightly between drives). For KITTI road the
        camera height is taken from ``Tr_cam_to_road`` when present.
        """
        path = Path(path)
        if path.is_dir():
            raise ValueError(f"KITTI calibration {path} is a folder, expected a calibration file")
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as err:
            raise ValueError(f"cannot read KITTI calibration {path}: {err.strerror}") from None
        except UnicodeDecodeError:
            raise ValueError(f"KITTI calibration {path} is not text (binary?)") from None
        entries = parse_kitti_calib(text)
        for left, right in (("P2", "P3"), ("P_rect_02", "P_rect_03")):
            if left in entries and right in entries:
                break
        else:
            raise ValueError(
                f"KITTI calibration {path} has neither P2/P3 nor P_rect_02/P_rect_03 "
                f"(found keys: {', '.join(sorted(entries)) or 'none'})"
            )
        p_left, p_right = (_matrix(entries, k, (3, 4), path) for k in (left, right))
        fx = float(p_left[0, 0])
        for key, v in (("fx", fx), ("fy", float(p_left[1, 1]))):
            if not v > 0:
                raise ValueError(f"KITTI calibration {path}: {left} gives {key} {v!r}; expected a positive focal length (px)")
        baseline = (p_left[0, 3] - p_right[0, 3]) / fx
        if baseline <= 0:
            raise ValueError(f"KITTI calibration {path}: {right} is not to the right of {left} (baseline {baseline:.4f} m)")
        height_m = None
        if "Tr_cam_to_road" in entries:
            tr = _matrix(entries, "Tr_cam_to_road", (3, 4), path)
            height_m = float(abs(tr[1, 3])) or None
        camera = cls(
            width=int(width),
            height=int(height),
            fx=fx,
            fy=float(p_left[1, 1]),
            cx=float(p_left[0, 2]),
            cy=float(p_left[1, 2]),
            baseline_m=float(baseline),
            height_m=height_m,
        )
        camera.check_plausible(f"KITTI calibration {path}")
        return camera


CALIBRATION_KEYS = ("width", "height", "fx", "fy", "cx", "cy", "baseline_m")
"""What a calibration file must give (nothing is taken from the default rig)."""
MOUNTING_KEYS = ("height_m", "pitch_rad")
"""The nominal mounting a calibration file may give (unknown when left out)."""
MAX_IMAGE_PX = 20000
BASELINE_RANGE_M = (0.001, 10.0)
"""The stereo baselines a calibration may give (m): 1 mm to 10 m."""


def _check_positive(values: dict, where: str) -> None:
    """``ValueError`` (starting with ``where``) unless the sizes, focal lengths and baseline are positive."""
    for key in ("width", "height", "fx", "fy", "baseline_m"):
        if not values[key] > 0:
            raise ValueError(f"{where}: {key} is {values[key]!r}; expected a positive number")


_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def parse_kitti_calib(text: str) -> dict[str, np.ndarray]:
    """Parse KITTI's ``key: numbers`` calibration text; numbers may continue on following lines."""
    entries: dict[str, list[float]] = {}
    key: str | None = None
    for line in text.splitlines():
        m = re.match(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*:(.*)$", line)
        if m:
            key = m.group(1)
            entries[key] = [float(x) for x in _NUMBER.findall(m.group(2))]
        elif key is not None and line.strip():
            numbers = _NUMBER.findall(line)
            if numbers and len(numbers) == len(line.split()):
                entries[key].extend(float(x) for x in numbers)
            else:
                key = None  # free text (e.g. a title line) ends the entry
    return {k: np.asarray(v, dtype=np.float64) for k, v in entries.items()}


def _matrix(entries: dict[str, np.ndarray], key: str, shape: tuple[int, int], path: Path) -> np.ndarray:
    values = entries[key]
    if values.size != shape[0] * shape[1]:
        raise ValueError(f"KITTI calibration {path}: {key} has {values.size} numbers, expected {shape[0] * shape[1]}")
    return values.reshape(shape)


def load_camera(path: str | Path, image_size: tuple[int, int] | None = None) -> StereoCamera:
    """Read a camera model from sarbot YAML (``.yaml``/``.yml``) or a KITTI ``.txt`` calibration.

    ``image_size`` (width, height) is required for KITTI files, which do not store it;
    for YAML it is checked against the calibrated size (a calibration is only valid
    for the image size it was made for).
    """
    path = Path(path)
    if path.suffix.lower() in (".yaml", ".yml"):
        camera = StereoCamera.from_yaml(path)
        if image_size is not None and tuple(image_size) != camera.size:
            raise ValueError(
                f"camera file {path} is calibrated for {camera.width}x{camera.height} px, "
                f"the images are {image_size[0]}x{image_size[1]}"
            )
        return camera
    if image_size is None:
        raise ValueError(f"KITTI calibration {path} does not store the image size; give the images' (width, height)")
    return StereoCamera.from_kitti(path, *image_size)
