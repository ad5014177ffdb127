"""The operator's commands from the console, checked before anything goes on the bus.

A command is one JSON object with a ``type`` (the page sends them over the WebSocket, a script may
POST them to ``/api/command``):

=============  ======================================================================================
``joystick``   ``v_mps`` ∈ [0, v_max] and ``alpha_rad`` ∈ [−α_max, α_max] (the direction to drive, rad,
               positive = left; control's decision grid gives the limits)
``waypoints``  ``waypoints``: 1..``max_waypoints`` points, each ``{lat_deg, lon_deg}`` (WGS-84) or
               ``{east_m, north_m}`` (the map frame), all within ``max_range_m`` of the datum
``mode``       ``mode``: ``autonomous`` or ``teleoperation``
``estop``      ``engaged``: true (stop, latched) or false (release)
``fusion``     ``strategy`` (one of the control's) and optionally ``lam`` ∈ [0, 1] (kept only for a
               strategy that uses λ)
``decision``   ``victim_id`` and ``decision``: ``confirmed``, ``dismissed`` or null (undecided)
``ping``       ``t``: any number, echoed back (the page's round-trip time)
=============  ======================================================================================

:func:`parse_command` returns a typed command or raises :class:`CommandError`, whose text says in one
line (at most :data:`MAX_REASON` characters: a huge string sent is cut) what was wrong and what was
expected; no other exception leaves it, whatever the object. A number is a JSON number (not true/false,
not text), finite, within a float; waypoints are at least ``min_separation_m`` apart (the robot's
navigation refuses closer ones). Nothing here touches the bus.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from sarbot.navigation.geodesy import LocalFrame


class CommandError(ValueError):
    """A command that is refused: the text names what was wrong and what was expected."""


@dataclass(frozen=True)
class Limits:
    """What the console accepts: stick ranges, fusion strategies, waypoint count and range."""

    v_max_mps: float = 1.0
    alpha_max_rad: float = math.pi
    strategies: tuple[str, ...] = ()
    lambda_strategies: tuple[str, ...] = ()  # those λ changes (λ sent with another one is dropped)
    max_waypoints: int = 100
    max_range_m: float = 300.0
    min_separation_m: float = 0.5  # navigation.min_separation_m: the robot refuses waypoints closer than this

    @classmethod
    def from_config(cls, cfg) -> "Limits":
        """From a :class:`sarbot.config.Config` (control's decision grid, the fusion strategies)."""
        from sarbot.control.fusion import STRATEGIES

        g = cfg.control.grid
        return cls(v_max_mps=float(g.v_max_mps), alpha_max_rad=float(g.alpha_max_rad), strategies=tuple(sorted(STRATEGIES)),
                   lambda_strategies=tuple(sorted(n for n, c in STRATEGIES.items() if c.uses_lambda)),
                   min_separation_m=float(cfg.navigation.min_separation_m))

    def as_json(self) -> dict:
        return {"v_max_mps": self.v_max_mps, "alpha_max_rad": self.alpha_max_rad, "strategies": list(self.strategies),
                "lambda_strategies": list(self.lambda_strategies),
                "max_waypoints": self.max_waypoints, "max_range_m": self.max_range_m,
                "min_separation_m": self.min_separation_m}


@dataclass(frozen=True)
class Joystick:
    v_mps: float
    alpha_rad: float


@dataclass(frozen=True)
class Waypoints:
    points: tuple[tuple[float, float], ...]  # (lat_deg, lon_deg)


@dataclass(frozen=True)
class Mode:
    mode: str


@dataclass(frozen=True)
class EStop:
    engaged: bool


@dataclass(frozen=True)
class Fusion:
    strategy: str
    lam: float | None


@dataclass(frozen=True)
class Decision:
    victim_id: int
    decision: str | None


@dataclass(frozen=True)
class Ping:
    t: float


Command = Joystick | Waypoints | Mode | EStop | Fusion | Decision | Ping
TYPES = ("joystick", "waypoints", "mode", "estop", "fusion", "decision", "ping")
MODES = ("autonomous", "teleoperation")
MAX_REASON = 300  # characters of a refusal's text
MAX_VICTIM_ID = 2**63 - 1  # the store's integers


def _short(v: Any, n: int = 60) -> str:
    """``repr(v)``, cut to about ``n`` characters (a command may carry a megabyte string)."""
    try:
        if isinstance(v, str) and len(v) > n:
            v = v[:n]
            return repr(v)[:-1] + "...'"
        if isinstance(v, (list, tuple, dict)) and len(v) > 8:
            return f"a {type(v).__name__} of {len(v)}"
        if isinstance(v, int) and not isinstance(v, bool) and abs(v) > 10**30:
            return f"an integer of {len(str(abs(v)))} digits"
        r = repr(v)
    except Exception:  # noqa: BLE001 - an object whose repr fails
        r = f"a {type(v).__name__}"
    return r if len(r) <= n else r[: n - 3] + "..."


def _number(obj: dict, key: str, what: str) -> float:
    if key not in obj:
        raise CommandError(f"{what}: {key} is missing, expected a number")
    v = obj[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise CommandError(f"{what}: {key} must be a number, got {_short(v)}")
    try:
        v = float(v)
    except OverflowError:
        raise CommandError(f"{what}: {key} must be finite, got {_short(v)}") from None
    if not math.isfinite(v):
        raise CommandError(f"{what}: {key} must be finite, got {v}")
    return v


def _in(v: float, lo: float, hi: float, key: str, what: str, unit: str) -> float:
    if not lo <= v <= hi:
        raise CommandError(f"{what}: {key} {v:g} is out of range, expected {lo:g} to {hi:g}{unit}")
    return v


def _point(p: Any, i: int, frame: LocalFrame, limits: Limits) -> tuple[float, float]:
    what = f"waypoint {i + 1}"
    if not isinstance(p, dict):
        raise CommandError(f"{what}: must be an object {{lat_deg, lon_deg}} or {{east_m, north_m}}, got {_short(p)}")
    if "lat_deg" in p or "lon_deg" in p:
        lat = _in(_number(p, "lat_deg", what), -90.0, 90.0, "lat_deg", what, " degrees")
        lon = _in(_number(p, "lon_deg", what), -180.0, 180.0, "lon_deg", what, " degrees")
        east, north, _ = frame.to_enu(lat, lon)
    elif "east_m" in p or "north_m" in p:
        east, north = _number(p, "east_m", what), _number(p, "north_m", what)
        if math.hypot(east, north) <= limits.max_range_m:
            lat, lon, _ = frame.to_geodetic(east, north)
    else:
        keys = sorted(_short(k, 20) for k in list(p)[:8]) + (["..."] if len(p) > 8 else [])
        raise CommandError(f"{what}: needs lat_deg and lon_deg (or east_m and north_m), got keys [{', '.join(keys)}]")
    dist = math.hypot(east, north)
    if dist > limits.max_range_m:
        raise CommandError(f"{what}: {dist:.0f} m from the site's datum, expected within {limits.max_range_m:g} m")
    return float(lat), float(lon)


def parse_command(obj: Any, limits: Limits, frame: LocalFrame) -> Command:
    """The command in ``obj`` (decoded JSON), checked against ``limits``; :class:`CommandError` (one line,
    at most :data:`MAX_REASON` characters) if refused, and no other exception."""
    try:
        return _parse(obj, limits, frame)
    except CommandError as err:
        text = " ".join(str(err).split())
        if len(text) > MAX_REASON or text != str(err):
            raise CommandError(text[:MAX_REASON - 3] + "..." if len(text) > MAX_REASON else text) from None
        raise
    except Exception as err:  # noqa: BLE001 - a command the checks did not foresee is refused, not raised
        kind = obj.get("type") if isinstance(obj, dict) else None
        raise CommandError(f"{_short(kind, 20)}: not a valid command ({type(err).__name__}: {_short(str(err), 120)})") from None


def _separate(points: list[tuple[float, float]], frame: LocalFrame, limits: Limits) -> None:
    enu = [frame.to_enu(lat, lon)[:2] for lat, lon in points]
    for i in range(1, len(enu)):
        for j in range(i):
            sep = math.hypot(enu[i][0] - enu[j][0], enu[i][1] - enu[j][1])
            if sep < limits.min_separation_m or points[i] == points[j]:
                raise CommandError(f"waypoint {i + 1}: {sep:.2f} m from waypoint {j + 1}, expected at least "
                                   f"{limits.min_separation_m:g} m apart")


def _parse(obj: Any, limits: Limits, frame: LocalFrame) -> Command:
    if not isinstance(obj, dict):
        raise CommandError(f"a command must be a JSON object with a type, got {type(obj).__name__}")
    kind = obj.get("type")
    if not isinstance(kind, str) or kind not in TYPES:
        raise CommandError(f"unknown command type {_short(kind, 40)}, expected one of {', '.join(TYPES)}")
    what = kind
    if kind == "joystick":
        v = _in(_number(obj, "v_mps", what), 0.0, limits.v_max_mps, "v_mps", what, " m/s")
        a = _in(_number(obj, "alpha_rad", what), -limits.alpha_max_rad, limits.alpha_max_rad, "alpha_rad", what, " rad")
        return Joystick(v, a)
    if kind == "waypoints":
        pts = obj.get("waypoints")
        if not isinstance(pts, list) or not pts:
            raise CommandError(f"waypoints: expected a non-empty list of points, got {_short(pts)}")
        if len(pts) > limits.max_waypoints:
            raise CommandError(f"waypoints: {len(pts)} points, expected at most {limits.max_waypoints}")
        points = [_point(p, i, frame, limits) for i, p in enumerate(pts)]
        _separate(points, frame, limits)
        return Waypoints(tuple(points))
    if kind == "mode":
        m = obj.get("mode")
        if not isinstance(m, str) or m not in MODES:
            raise CommandError(f"mode: {_short(m)} is not a mode, expected one of {', '.join(MODES)}")
        return Mode(m)
    if kind == "estop":
        e = obj.get("engaged")
        if not isinstance(e, bool):
            raise CommandError(f"estop: engaged must be true or false, got {_short(e)}")
        return EStop(e)
    if kind == "fusion":
        s = obj.get("strategy")
        if not isinstance(s, str) or s not in limits.strategies:
            raise CommandError(f"fusion: unknown strategy {_short(s)}, expected one of {', '.join(limits.strategies)}")
        lam = None
        if obj.get("lam") is not None:
            lam = _in(_number(obj, "lam", what), 0.0, 1.0, "lam", what, "")
        return Fusion(s, lam if s in limits.lambda_strategies else None)
    if kind == "decision":
        vid = obj.get("victim_id")
        if isinstance(vid, bool) or not isinstance(vid, int) or not 0 <= vid <= MAX_VICTIM_ID:
            raise CommandError(f"decision: victim_id must be an integer >= 0 (at most {MAX_VICTIM_ID}), got {_short(vid)}")
        d = obj.get("decision")
        if d is not None and (not isinstance(d, str) or d not in ("confirmed", "dismissed")):
            raise CommandError(f"decision: {_short(d)} is not a decision, expected confirmed, dismissed or null")
        return Decision(vid, d)
    return Ping(_number(obj, "t", what))
