"""Typed, stamped messages: everything that crosses between sarbot's parts.

Every message is a frozen :class:`msgspec.Struct` with ``stamp_ns`` (integer
nanoseconds: wall clock on a robot, simulated time in the simulator) and
``frame_id`` (REP 105: ``map`` = ENU at the navigation datum, ``odom``,
``base_link``; ``camera`` = the rectified left image, origin top-left; ``wgs84``
for latitude/longitude). Units are SI and radians, as the field names say.

Encoding is msgspec's: MessagePack on the bus (:func:`encode` / :func:`decode`),
JSON with a JSON Schema for logs and the console (:func:`encode_json`,
:func:`json_schema`). Each type carries a versioned tag (``type`` field, e.g.
``sarbot.Goal/1``), so a payload of the wrong type or version does not decode.
NumPy arrays travel as ``{dtype, shape, data}``. :data:`TOPICS` maps each topic
(the key under ``sarbot/<robot-name>/``) to its type.

Construction checks what decoding alone cannot (finite numbers, ranges, shapes):
a malformed message raises :class:`MessageError` (a ``ValueError``), and
:func:`decode` turns every bad payload into one, so a node can drop and count it.
"""

from __future__ import annotations

import base64
import math
from typing import Any, Literal

import msgspec
import numpy as np

__all__ = [
    "MessageError", "Message", "CameraInfo", "StereoFrame", "Traversability", "Joystick", "Goal", "FusedCommand",
    "MotorCommand", "GnssFix", "Odometry", "Pose", "Detection", "Detections", "VictimReport", "GeoPoint",
    "WaypointList", "MissionState", "NmeaSentence", "Heading", "Disparity", "ObstaclePoints", "Path", "GroundLineFit",
    "OccupancyGrid", "OperatorControl", "Clock", "TOPICS", "encode", "decode", "encode_json", "decode_json", "json_schema",
    "topic_type", "NS_PER_S",
]

NS_PER_S = 1_000_000_000
_ALLOWED_DTYPES = frozenset({"uint8", "uint16", "int32", "int64", "float32", "float64", "bool"})


class MessageError(ValueError):
    """A message that cannot be built or decoded; the text says which field and why."""


# --- NumPy arrays in messages -------------------------------------------------------------------

def _enc_hook(obj: Any) -> Any:
    if isinstance(obj, np.ndarray):
        a = np.ascontiguousarray(obj)
        if a.dtype.name not in _ALLOWED_DTYPES:
            raise TypeError(f"arrays of dtype {a.dtype} cannot be sent; expected one of {sorted(_ALLOWED_DTYPES)}")
        return {"dtype": a.dtype.name, "shape": list(a.shape), "data": a.tobytes()}
    if isinstance(obj, np.generic):
        return obj.item()
    raise TypeError(f"cannot encode {type(obj).__name__}")


def _dec_hook(typ: type, obj: Any) -> Any:
    if typ is np.ndarray:
        if not isinstance(obj, dict) or set(obj) != {"dtype", "shape", "data"}:
            raise MessageError(f"an array must be {{dtype, shape, data}}, got {type(obj).__name__}")
        dtype, shape, data = obj["dtype"], obj["shape"], obj["data"]
        if dtype not in _ALLOWED_DTYPES:
            raise MessageError(f"array dtype {dtype!r} is not one of {sorted(_ALLOWED_DTYPES)}")
        if isinstance(data, str):  # JSON carries bytes as base64
            data = base64.b64decode(data)
        if not isinstance(shape, list) or not all(isinstance(n, int) and n >= 0 for n in shape) or len(shape) > 4:
            raise MessageError(f"array shape must be a list of at most 4 sizes >= 0, got {shape!r}")
        n = math.prod(shape) * np.dtype(dtype).itemsize
        if not isinstance(data, (bytes, bytearray, memoryview)) or len(data) != n:
            raise MessageError(f"array of {dtype} {shape} needs {n} bytes, got {len(data) if hasattr(data, '__len__') else data!r}")
        out = np.frombuffer(bytes(data), dtype=dtype).reshape(shape)
        return out  # read-only: a message is frozen, its arrays too
    raise MessageError(f"cannot decode a {typ.__name__}")


# --- checks used by the messages' __post_init__ ---------------------------------------------------

def _finite(msg: Message, *names: str) -> None:
    for n in names:
        v = getattr(msg, n)
        if v is not None and not math.isfinite(v):
            raise MessageError(f"{type(msg).__name__}.{n} must be finite, got {v}")


def _array(msg: Message, name: str, ndim: int | tuple[int, ...], length: int | None = None) -> np.ndarray:
    a = getattr(msg, name)
    if not isinstance(a, np.ndarray):
        raise MessageError(f"{type(msg).__name__}.{name} must be a NumPy array, got {type(a).__name__}")
    dims = (ndim,) if isinstance(ndim, int) else ndim
    if a.ndim not in dims or (length is not None and a.shape[0] != length):
        want = f"{'/'.join(map(str, dims))}-D" + (f" of length {length}" if length is not None else "")
        raise MessageError(f"{type(msg).__name__}.{name} must be {want}, got shape {a.shape}")
    return a


# --- messages ---------------------------------------------------------------------------------------

class Message(msgspec.Struct, frozen=True, kw_only=True, tag_field="type"):
    """Base of every message: when (``stamp_ns``, integer ns) and in which frame (``frame_id``)."""

    stamp_ns: int
    frame_id: str

    def __post_init__(self) -> None:
        if not isinstance(self.stamp_ns, int) or self.stamp_ns < 0:
            raise MessageError(f"{type(self).__name__}.stamp_ns must be an integer >= 0 (ns), got {self.stamp_ns!r}")


class CameraInfo(msgspec.Struct, frozen=True):
    """A rectified stereo camera: pinhole intrinsics of the left image (px, origin top-left) and the
    baseline (m, right camera at −x of the left one)."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    baseline_m: float

    def __post_init__(self) -> None:
        if not (self.width > 0 and self.height > 0 and self.fx > 0 and self.fy > 0 and self.baseline_m > 0):
            raise MessageError(f"CameraInfo needs positive width, height, fx, fy and baseline_m, got {self}")
        if not all(math.isfinite(v) for v in (self.fx, self.fy, self.cx, self.cy, self.baseline_m)):
            raise MessageError(f"CameraInfo fx, fy, cx, cy and baseline_m must be finite, got {self}")


class StereoFrame(Message, frozen=True, kw_only=True, tag="sarbot.StereoFrame/1"):
    """A rectified stereo pair: ``left``, ``right`` (H, W, 3) BGR or (H, W) grey uint8, and the camera."""

    frame_id: str = "camera"
    left: np.ndarray
    right: np.ndarray
    camera: CameraInfo

    def __post_init__(self) -> None:
        super().__post_init__()
        left, right = _array(self, "left", (2, 3)), _array(self, "right", (2, 3))
        if left.shape != right.shape or left.dtype != np.uint8 or right.dtype != np.uint8:
            raise MessageError(f"StereoFrame left and right must be uint8 of one shape, got {left.shape} {left.dtype}, "
                               f"{right.shape} {right.dtype}")
        if left.shape[:2] != (self.camera.height, self.camera.width):
            raise MessageError(f"StereoFrame images are {left.shape[1]}x{left.shape[0]}, the camera "
                               f"{self.camera.width}x{self.camera.height}")


class Traversability(Message, frozen=True, kw_only=True, tag="sarbot.Traversability/1"):
    """The obstacle function per image column (SPEC §1): ``alpha_rad`` each column's direction (rad,
    positive = left, base_link), ``f`` in [0, 1] (1 = free), ``nearest_m`` the nearest obstacle per
    column (inf: none), all (cols,). ``ground_line_found`` and ``status`` say how the frame went;
    ``obstacle_image`` (H, W) uint8 (0 traversable, 255 obstacle, 128 unknown) is optional."""

    frame_id: str = "base_link"
    alpha_rad: np.ndarray
    f: np.ndarray
    nearest_m: np.ndarray
    ground_line_found: bool = True
    status: str = ""
    obstacle_image: np.ndarray | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        n = _array(self, "alpha_rad", 1).shape[0]
        _array(self, "f", 1, n)
        _array(self, "nearest_m", 1, n)
        if self.obstacle_image is not None:
            _array(self, "obstacle_image", 2)


class Joystick(Message, frozen=True, kw_only=True, tag="sarbot.Joystick/1"):
    """The operator's stick: forward speed ``v_mps`` and direction ``alpha_rad`` (rad, positive = left)."""

    frame_id: str = "base_link"
    v_mps: float
    alpha_rad: float

    def __post_init__(self) -> None:
        super().__post_init__()
        _finite(self, "v_mps", "alpha_rad")


class Goal(Message, frozen=True, kw_only=True, tag="sarbot.Goal/1"):
    """The robot's pose and the current go-to-goal target, in the map frame (ENU, m and rad).

    ``target_x_m, target_y_m`` is the planner's path point ahead; ``distance_m`` the remaining
    distance to the current waypoint (d_Goal of eq. 4.9; None = straight-line distance to the target).
    """

    frame_id: str = "map"
    x_m: float
    y_m: float
    yaw_rad: float
    target_x_m: float
    target_y_m: float
    distance_m: float | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        _finite(self, "x_m", "y_m", "yaw_rad", "target_x_m", "target_y_m", "distance_m")


class FusedCommand(Message, frozen=True, kw_only=True, tag="sarbot.FusedCommand/1"):
    """The fusion's action (v m/s, α rad) and why: each behaviour's weight and share, the strategy and λ."""

    frame_id: str = "base_link"
    v_mps: float
    alpha_rad: float
    strategy: str
    lam: float | None
    weights: dict[str, float]
    shares: dict[str, float]
    active: dict[str, bool] = {}
    reasons: dict[str, str] = {}

    def __post_init__(self) -> None:
        super().__post_init__()
        _finite(self, "v_mps", "alpha_rad", "lam")


class MotorCommand(Message, frozen=True, kw_only=True, tag="sarbot.MotorCommand/1"):
    """What the base drives: ``v_mps`` after the safety cap (base_link x), ``alpha_rad`` (positive =
    left); ``cap_mps`` the limit that applied and ``reason`` which rule (empty: passed unchanged)."""

    frame_id: str = "base_link"
    v_mps: float
    alpha_rad: float
    cap_mps: float = math.inf
    reason: str = ""

    def __post_init__(self) -> None:
        super().__post_init__()
        _finite(self, "v_mps", "alpha_rad")


class GnssFix(Message, frozen=True, kw_only=True, tag="sarbot.GnssFix/1"):
    """One receiver report (from NMEA GGA or RMC). ``valid`` False is "no fix" (position fields None).
    Latitude/longitude in degrees (WGS-84), ``course_rad`` clockwise from true north."""

    frame_id: str = "wgs84"
    sentence: Literal["GGA", "RMC"]
    valid: bool
    lat_deg: float | None = None
    lon_deg: float | None = None
    alt_m: float | None = None
    quality: int | None = None  # GGA fix quality (1 GPS, 2 DGPS, 4 RTK fixed, ...)
    num_satellites: int | None = None
    hdop: float | None = None
    speed_mps: float | None = None  # RMC
    course_rad: float | None = None  # RMC
    time_utc_s: float | None = None  # seconds since midnight UTC, as the receiver said

    def __post_init__(self) -> None:
        super().__post_init__()
        _finite(self, "lat_deg", "lon_deg", "alt_m", "hdop", "speed_mps", "course_rad", "time_utc_s")
        if self.valid and (self.lat_deg is None or self.lon_deg is None):
            raise MessageError("GnssFix: a valid fix needs lat_deg and lon_deg")
        if self.lat_deg is not None and not -90.0 <= self.lat_deg <= 90.0:
            raise MessageError(f"GnssFix.lat_deg must lie in [-90, 90], got {self.lat_deg}")
        if self.lon_deg is not None and not -180.0 <= self.lon_deg <= 180.0:
            raise MessageError(f"GnssFix.lon_deg must lie in [-180, 180], got {self.lon_deg}")
        for name, lo, hi in (("speed_mps", 0.0, math.inf), ("hdop", 0.0, math.inf), ("time_utc_s", 0.0, 86401.0)):
            v = getattr(self, name)
            if v is not None and not lo <= v < hi:
                raise MessageError(f"GnssFix.{name} must lie in [{lo:g}, {hi:g}), got {v}")
        if self.course_rad is not None and not 0.0 <= self.course_rad < 2 * math.pi:
            raise MessageError(f"GnssFix.course_rad must lie in [0, 2π) (clockwise from north), got {self.course_rad}")
        for name in ("quality", "num_satellites"):
            v = getattr(self, name)
            if v is not None and not 0 <= v <= 99:
                raise MessageError(f"GnssFix.{name} must lie in [0, 99], got {v}")


class Odometry(Message, frozen=True, kw_only=True, tag="sarbot.Odometry/1"):
    """Wheel odometry: base_link's pose in the odom frame (REP 105: continuous, drifting), m and rad."""

    frame_id: str = "odom"
    x_m: float
    y_m: float
    yaw_rad: float
    child_frame_id: str = "base_link"

    def __post_init__(self) -> None:
        super().__post_init__()
        _finite(self, "x_m", "y_m", "yaw_rad")


class Pose(Message, frozen=True, kw_only=True, tag="sarbot.Pose/1"):
    """base_link's estimated pose in the map frame (ENU at the datum: x east, y north, yaw from east
    towards north), with its 3 × 3 covariance over (x, y, yaw), row-major."""

    frame_id: str = "map"
    x_m: float
    y_m: float
    yaw_rad: float
    covariance: tuple[float, ...] = (0.0,) * 9
    child_frame_id: str = "base_link"

    def __post_init__(self) -> None:
        super().__post_init__()
        _finite(self, "x_m", "y_m", "yaw_rad")
        if len(self.covariance) != 9 or not all(math.isfinite(c) for c in self.covariance):
            raise MessageError(f"Pose.covariance must hold 9 finite values, got {len(self.covariance)}")


class Detection(msgspec.Struct, frozen=True):
    """One detection in an image: ``kind`` (head-left, head-right, other-pose, upper-body, standing), box
    (x, y, w, h) in image pixels (origin top-left), ``score``: windows merged, a verifier's boosted
    score (higher: more body-like) or a network's probability (0–1)."""

    kind: str
    x: int
    y: int
    w: int
    h: int
    score: float

    @property
    def box(self) -> tuple[int, int, int, int]:
        return (self.x, self.y, self.w, self.h)


class Detections(Message, frozen=True, kw_only=True, tag="sarbot.Detections/1"):
    """The victim detector's detections on one left image (``frame_id`` the camera's)."""

    frame_id: str = "camera"
    detections: tuple[Detection, ...] = ()


class VictimReport(Message, frozen=True, kw_only=True, tag="sarbot.VictimReport/1"):
    """One victim, as the tracker places it (map frame, ENU m; and WGS-84 degrees): refined as the robot
    nears, so a later report with the same ``victim_id`` replaces an earlier one. ``snapshot`` is a JPEG
    crop of the latest sighting (may be empty)."""

    frame_id: str = "map"
    victim_id: int
    kind: str
    east_m: float
    north_m: float
    lat_deg: float
    lon_deg: float
    confidence: float
    first_seen_ns: int
    last_seen_ns: int
    sightings: int
    position_sigma_m: float | None = None
    snapshot: bytes = b""

    def __post_init__(self) -> None:
        super().__post_init__()
        _finite(self, "east_m", "north_m", "lat_deg", "lon_deg", "confidence", "position_sigma_m")
        if self.last_seen_ns < self.first_seen_ns or self.sightings < 1:
            raise MessageError(f"VictimReport {self.victim_id}: last seen before first seen or no sightings")


class GeoPoint(msgspec.Struct, frozen=True):
    """A WGS-84 position in degrees."""

    lat_deg: float
    lon_deg: float

    def __post_init__(self) -> None:
        if not (math.isfinite(self.lat_deg) and -90.0 <= self.lat_deg <= 90.0
                and math.isfinite(self.lon_deg) and -180.0 <= self.lon_deg <= 180.0):
            raise MessageError(f"GeoPoint needs lat in [-90, 90] and lon in [-180, 180], got {self.lat_deg}, {self.lon_deg}")


class WaypointList(Message, frozen=True, kw_only=True, tag="sarbot.WaypointList/1"):
    """The operator's waypoints, in order (``frame_id`` ``wgs84``)."""

    frame_id: str = "wgs84"
    waypoints: tuple[GeoPoint, ...]


class MissionState(Message, frozen=True, kw_only=True, tag="sarbot.MissionState/1"):
    """Where the mission stands: ``mode``, the current waypoint, whether it is done, the e-stop."""

    frame_id: str = "map"
    mode: Literal["autonomous", "teleoperation"]
    waypoint_index: int
    waypoints_total: int
    done: bool = False
    estop: bool = False
    status: str = ""


class NmeaSentence(Message, frozen=True, kw_only=True, tag="sarbot.NmeaSentence/1"):
    """One NMEA 0183 sentence as the GPS receiver sent it (``$GPGGA,...*hh``)."""

    frame_id: str = "gps"
    text: str

    def __post_init__(self) -> None:
        super().__post_init__()
        if len(self.text) > 120:  # NMEA sentences are at most 82 characters
            raise MessageError(f"NmeaSentence.text is {len(self.text)} characters, expected at most 120")


class Heading(Message, frozen=True, kw_only=True, tag="sarbot.Heading/1"):
    """A compass heading: base_link's yaw in the map frame (ENU: rad from east towards north)."""

    frame_id: str = "map"
    yaw_rad: float

    def __post_init__(self) -> None:
        super().__post_init__()
        _finite(self, "yaw_rad")


class GroundLineFit(msgspec.Struct, frozen=True):
    """The ground's line in v-disparity space, full-size image rows: d_g(v) = slope·(v − horizon_row)
    (disparity px per row); ``v_top``..``v_bottom`` the rows it was found on, ``support`` its pixels."""

    slope: float
    horizon_row: float
    v_top: int
    v_bottom: int
    support: int


class Disparity(Message, frozen=True, kw_only=True, tag="sarbot.Disparity/1"):
    """The left image's disparity (H, W) float32 px, NaN where there is none, with its camera and the
    ground line traversability found in it (None: none found)."""

    frame_id: str = "camera"
    disparity: np.ndarray
    camera: CameraInfo
    ground_line: GroundLineFit | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        d = _array(self, "disparity", 2)
        if d.shape != (self.camera.height, self.camera.width):
            raise MessageError(f"Disparity is {d.shape[1]}x{d.shape[0]}, the camera {self.camera.width}x{self.camera.height}")


class ObstaclePoints(Message, frozen=True, kw_only=True, tag="sarbot.ObstaclePoints/1"):
    """Obstacles seen in one frame as ground points (K, 2) in metres: x forward, y left (base_link)."""

    frame_id: str = "base_link"
    points_m: np.ndarray

    def __post_init__(self) -> None:
        super().__post_init__()
        p = _array(self, "points_m", 2)
        if p.shape[1] != 2:
            raise MessageError(f"ObstaclePoints.points_m must be (K, 2), got {p.shape}")


class Path(Message, frozen=True, kw_only=True, tag="sarbot.Path/1"):
    """The planned path (K, 2) in the map frame (ENU, m), from the robot to the current waypoint."""

    frame_id: str = "map"
    points_m: np.ndarray
    waypoint_index: int = 0

    def __post_init__(self) -> None:
        super().__post_init__()
        p = _array(self, "points_m", 2)
        if p.shape[1] != 2:
            raise MessageError(f"Path.points_m must be (K, 2), got {p.shape}")


class OccupancyGrid(Message, frozen=True, kw_only=True, tag="sarbot.OccupancyGrid/1"):
    """The obstacles seen so far on an ENU grid: ``cells`` (rows = north, cols = east) uint8, 255
    occupied, 0 free or unseen; ``resolution_m`` per cell; ``origin_m`` the (east, north) of cell (0, 0)'s corner."""

    frame_id: str = "map"
    cells: np.ndarray
    resolution_m: float
    origin_m: tuple[float, float]

    def __post_init__(self) -> None:
        super().__post_init__()
        _array(self, "cells", 2)
        if not (self.resolution_m > 0 and math.isfinite(self.resolution_m)):
            raise MessageError(f"OccupancyGrid.resolution_m must be finite and > 0, got {self.resolution_m}")
        if not all(math.isfinite(v) for v in self.origin_m):
            raise MessageError(f"OccupancyGrid.origin_m must be finite, got {self.origin_m}")


class OperatorControl(Message, frozen=True, kw_only=True, tag="sarbot.OperatorControl/1"):
    """The operator's switches: ``mode`` and the e-stop (latched until released), and optionally the
    fusion ``strategy`` and λ (``lam`` ∈ [0, 1]) to switch to."""

    frame_id: str = "base_link"
    mode: Literal["autonomous", "teleoperation"] = "autonomous"
    estop: bool = False
    strategy: str | None = None
    lam: float | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.lam is not None and not (math.isfinite(self.lam) and 0.0 <= self.lam <= 1.0):
            raise MessageError(f"OperatorControl.lam must lie in [0, 1], got {self.lam}")


class Clock(Message, frozen=True, kw_only=True, tag="sarbot.Clock/1"):
    """The robot's clock: ``stamp_ns`` is its (simulated) time now. ``sarbot robot`` puts one on ``clock``
    every tick; a node in another process run on it (``sarbot node NAME --sim-time``) takes the latest
    as its ``now``, so what it stamps compares with the robot's own stamps. No frame (``frame_id`` empty)."""

    frame_id: str = ""


# --- topics and encoding --------------------------------------------------------------------------

TOPICS: dict[str, type[Message]] = {
    "camera/stereo": StereoFrame,
    "perception/traversability": Traversability,
    "operator/joystick": Joystick,
    "operator/waypoints": WaypointList,
    "navigation/goal": Goal,
    "control/fused": FusedCommand,
    "control/motors": MotorCommand,
    "sensors/gnss": GnssFix,
    "sensors/odometry": Odometry,
    "localization/pose": Pose,
    "victims/detections": Detections,
    "victims/reports": VictimReport,
    "mission/state": MissionState,
    "sensors/nmea": NmeaSentence,
    "sensors/compass": Heading,
    "perception/disparity": Disparity,
    "perception/obstacles": ObstaclePoints,
    "navigation/path": Path,
    "navigation/grid": OccupancyGrid,
    "operator/control": OperatorControl,
    "clock": Clock,
}

_ENCODER = msgspec.msgpack.Encoder(enc_hook=_enc_hook)
_JSON_ENCODER = msgspec.json.Encoder(enc_hook=_enc_hook)
_DECODERS: dict[type, msgspec.msgpack.Decoder] = {}
_JSON_DECODERS: dict[type, msgspec.json.Decoder] = {}


def topic_type(topic: str) -> type[Message]:
    """The message type of a topic (a key of :data:`TOPICS`)."""
    try:
        return TOPICS[topic]
    except KeyError:
        raise MessageError(f"unknown topic {topic!r}; expected one of {sorted(TOPICS)}") from None


def encode(msg: Message) -> bytes:
    """The message as MessagePack (what goes on the bus)."""
    return _ENCODER.encode(msg)


def _decode(decoders: dict, make, data: bytes | str, typ: type[Message]) -> Message:
    dec = decoders.get(typ) or decoders.setdefault(typ, make(typ, dec_hook=_dec_hook))
    try:
        return dec.decode(data)
    except MessageError:
        raise
    except (msgspec.DecodeError, ValueError, TypeError, OverflowError) as err:
        raise MessageError(f"not a {typ.__name__} message: {err}") from None
    except RecursionError:  # arrays nested thousands deep where an array's {dtype, shape, data} belongs
        raise MessageError(f"not a {typ.__name__} message: nested too deeply") from None
    except Exception as err:  # noqa: BLE001 - hostile bytes: whatever breaks, the caller gets a MessageError
        raise MessageError(f"not a {typ.__name__} message: {type(err).__name__}: {err}") from None


def decode(data: bytes, typ: type[Message]) -> Message:
    """A message of type ``typ`` from MessagePack; any bad payload (wrong type or version, truncated,
    out of range, nested too deeply, random bytes) raises :class:`MessageError`, and nothing else does."""
    return _decode(_DECODERS, msgspec.msgpack.Decoder, data, typ)


def encode_json(msg: Message) -> bytes:
    """The message as JSON (logs, the console)."""
    return _JSON_ENCODER.encode(msg)


def decode_json(data: bytes | str, typ: type[Message]) -> Message:
    """A message of type ``typ`` from JSON; bad payloads raise :class:`MessageError`."""
    return _decode(_JSON_DECODERS, msgspec.json.Decoder, data, typ)


def _schema_hook(typ: type) -> dict:
    if typ is np.ndarray:
        return {"type": "object", "properties": {"dtype": {"type": "string"}, "shape": {"type": "array", "items": {"type": "integer"}},
                                                  "data": {"type": "string", "contentEncoding": "base64"}},
                "required": ["dtype", "shape", "data"]}
    raise NotImplementedError(typ)


def json_schema(typ: type[Message]) -> dict:
    """The JSON Schema of a message type (what a log names as the schema of its JSON messages)."""
    return msgspec.json.schema(typ, schema_hook=_schema_hook)
