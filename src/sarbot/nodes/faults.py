"""Sensor faults injected between the simulated hardware and the robot's nodes (simulated missions).

A :class:`FaultPlan` holds :class:`Fault` s: a kind, when it starts (``start_s``, s of the mission
clock), how long it lasts (``duration_s``; ``math.inf``: for good) and its parameters. A
:class:`FaultInjector` filters what the world node's sensors send (:attr:`WorldNode.output_filters`),
so every robot node sees the faulty sensor and nothing else changes: the simulator's truth, the
physics and the other sensors stay as they were. Its randomness comes from its ``seed`` alone, so
a mission with faults is as reproducible as one without.

Kinds and their parameters (defaults in :data:`PARAMS`):

- ``camera_stop``: no ``camera/stereo`` frames.
- ``camera_corrupt``: ``mode`` ``noise`` (every pixel of both images random bytes) or ``size``
  (half-size images with a camera info saying so: a driver in the wrong video mode).
- ``camera_late``: each frame delivered ``delay_s`` after its stamp (held back; after the fault the
  backlog comes between the fresh frames).
- ``camera_reorder``: frames swapped pairwise (the newer of two first): stamps go back every second frame.
- ``camera_right_dead``: the right image ``black`` (zeros), ``constant`` (one grey) or ``frozen``
  (the last right image before the fault, again and again: a stuck frame buffer).
- ``gps_no_fix``: ``mode`` ``silent`` (no NMEA sentences) or ``quality0`` (GGA fix quality 0, RMC status V).
- ``gps_jump``: the fixes moved ``offset_m`` towards ``bearing_deg`` (clockwise from north).
- ``gps_drift``: the fixes moved by ``rate_mps`` × the time since the start towards ``bearing_deg``
  (the offset is gone when the fault ends: the receiver has converged again).
- ``clock_step``: every sensor message's stamp moved by ``step_s`` (s; negative: back).
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

import msgspec
import numpy as np
import pymap3d

from sarbot import msgs
from sarbot.navigation.nmea import parse_angle
from sarbot.nodes.base import Outbox
from sarbot.sim.gps import ddmm, nmea_checksum


# each kind's parameters and their defaults
PARAMS: dict[str, dict[str, object]] = {
    "camera_stop": {},
    "camera_corrupt": {"mode": "noise"},
    "camera_late": {"delay_s": 1.0},
    "camera_reorder": {},
    "camera_right_dead": {"mode": "black"},
    "gps_no_fix": {"mode": "silent"},
    "gps_jump": {"offset_m": 50.0, "bearing_deg": 90.0},
    "gps_drift": {"rate_mps": 0.2, "bearing_deg": 90.0},
    "clock_step": {"step_s": 5.0},
}
MODES = {"camera_corrupt": ("noise", "size"), "camera_right_dead": ("black", "constant", "frozen"),
         "gps_no_fix": ("silent", "quality0")}
KINDS = tuple(PARAMS)
CAMERA_KINDS = ("camera_stop", "camera_corrupt", "camera_late", "camera_reorder", "camera_right_dead")
GPS_KINDS = ("gps_no_fix", "gps_jump", "gps_drift")


@dataclass(frozen=True)
class Fault:
    """One fault: ``kind`` (:data:`KINDS`) from ``start_s`` for ``duration_s`` (s of simulated time;
    ``math.inf``: for good), with ``params`` (the kind's keys of :data:`PARAMS`; missing ones take
    the defaults). Checked when made: a bad value is a ValueError of one line."""

    kind: str
    start_s: float
    duration_s: float = math.inf
    params: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.kind not in PARAMS:
            raise ValueError(f"unknown fault kind {self.kind!r}; expected one of {', '.join(KINDS)}")
        for name in ("start_s", "duration_s"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ValueError(f"fault {self.kind}: {name} must be a number, got {v!r}")
        if not (math.isfinite(self.start_s) and self.start_s >= 0):
            raise ValueError(f"fault {self.kind}: start_s must be finite and >= 0 s, got {self.start_s}")
        if not self.duration_s > 0:  # NaN fails too; inf is "for good"
            raise ValueError(f"fault {self.kind}: duration_s must be > 0 s (inf: for good), got {self.duration_s}")
        known = PARAMS[self.kind]
        extra = sorted(set(self.params) - set(known))
        if extra:
            raise ValueError(f"fault {self.kind}: unknown parameter {extra[0]!r}; expected "
                             f"{', '.join(known) or 'none'}")
        full = {**known, **self.params}
        for k, v in full.items():
            if k == "mode":
                if v not in MODES[self.kind]:
                    raise ValueError(f"fault {self.kind}: mode must be one of {', '.join(MODES[self.kind])}, got {v!r}")
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError(f"fault {self.kind}: {k} must be a finite number, got {v!r}")
        if self.kind == "camera_late" and not 0 < full["delay_s"] <= 60:
            raise ValueError(f"fault camera_late: delay_s must lie in (0, 60] s, got {full['delay_s']}")
        if self.kind == "gps_jump" and not 0 < full["offset_m"] <= 10_000:
            raise ValueError(f"fault gps_jump: offset_m must lie in (0, 10000] m, got {full['offset_m']}")
        if self.kind == "gps_drift" and not 0 < full["rate_mps"] <= 100:
            raise ValueError(f"fault gps_drift: rate_mps must lie in (0, 100] m/s, got {full['rate_mps']}")
        if self.kind == "clock_step" and not (full["step_s"] != 0 and abs(full["step_s"]) <= 3600):
            raise ValueError(f"fault clock_step: step_s must be non-zero, at most 3600 s either way, got {full['step_s']}")
        object.__setattr__(self, "params", full)
        object.__setattr__(self, "start_s", float(self.start_s))
        object.__setattr__(self, "duration_s", float(self.duration_s))

    @property
    def end_s(self) -> float:
        return self.start_s + self.duration_s

    def active(self, t_s: float) -> bool:
        """Whether the fault holds at ``t_s`` (s): start ≤ t < end."""
        return self.start_s <= t_s < self.end_s

    def describe(self) -> str:
        """One line: the kind, its parameters, when."""
        ps = ", ".join(f"{k} {v:g}" if isinstance(v, float) else f"{k} {v}" for k, v in self.params.items())
        when = "for good" if math.isinf(self.duration_s) else f"for {self.duration_s:g} s"
        return f"{self.kind}{f' ({ps})' if ps else ''} at {self.start_s:g} s {when}"


@dataclass(frozen=True)
class FaultPlan:
    """The faults of one mission (any number, any overlap; applied in this order)."""

    faults: tuple[Fault, ...] = ()

    def __post_init__(self) -> None:
        fs = tuple(self.faults)
        for f in fs:
            if not isinstance(f, Fault):
                raise ValueError(f"a fault plan holds Fault items, got {type(f).__name__}")
        object.__setattr__(self, "faults", fs)

    def active(self, t_s: float) -> list[Fault]:
        return [f for f in self.faults if f.active(t_s)]


def rewrite_nmea(text: str, east_m: float = 0.0, north_m: float = 0.0, no_fix: bool = False) -> str:
    """A GGA or RMC sentence with its position moved ``east_m``, ``north_m`` (m, in the ENU frame at the
    fix, WGS-84) or marked as no fix (GGA quality 0, RMC status V), with
    its checksum made again; any other sentence comes back as it was."""
    if not text.startswith("$") or "*" not in text:
        return text
    f = text[1:text.index("*")].split(",")
    kind = f[0][-3:]
    if kind not in ("GGA", "RMC"):
        return text
    i = 2 if kind == "GGA" else 3  # latitude's field
    if no_fix:
        if kind == "GGA":
            f[6] = "0"
        else:
            f[2] = "V"
    elif (east_m or north_m) and f[i] and f[i + 2]:
        try:
            lat, lon = parse_angle(f[i], f[i + 1], False), parse_angle(f[i + 2], f[i + 3], True)
        except ValueError:  # a position it cannot read it cannot move either
            return text
        lat2, lon2, _ = pymap3d.enu2geodetic(east_m, north_m, 0.0, lat, lon, 0.0)
        f[i], f[i + 1] = ddmm(lat2, False, decimals=6)
        f[i + 2], f[i + 3] = ddmm(lon2, True, decimals=6)
    body = ",".join(f)
    return f"${body}*{nmea_checksum(body)}"


class FaultInjector:
    """Applies a :class:`FaultPlan` to the sensors' messages: called as ``injector(now_ns, outbox)``
    with what the world node is about to publish at ``now_ns`` (ns of simulated time), it returns
    what the robot gets instead (messages dropped, altered, held back and released later).

    ``counts`` per fault (its :meth:`Fault.describe`): messages dropped, altered or delayed;
    ``first_s``/``last_s`` when each fault first and last touched a message (s)."""

    def __init__(self, plan: FaultPlan, seed: int = 0):
        if not isinstance(plan, FaultPlan):
            raise ValueError(f"need a FaultPlan, got {type(plan).__name__}")
        self.plan = plan
        self.rng = np.random.default_rng(seed)
        self.counts: Counter[str] = Counter()
        self.first_s: dict[str, float] = {}
        self.last_s: dict[str, float] = {}
        self._held: list[tuple[int, int, str, msgs.Message]] = []  # (release ns, order, topic, msg)
        self._order = 0
        self._swap: dict[int, msgs.StereoFrame] = {}  # camera_reorder: the frame waiting for the next, per fault
        self._good_right: np.ndarray | None = None  # the last right image no fault touched

    def _hit(self, fault: Fault, t_s: float) -> None:
        k = fault.describe()
        self.counts[k] += 1
        self.first_s.setdefault(k, t_s)
        self.last_s[k] = t_s

    def _hold(self, release_ns: int, topic: str, msg: msgs.Message) -> None:
        self._held.append((release_ns, self._order, topic, msg))
        self._order += 1

    def __call__(self, now_ns: int, out: Outbox) -> Outbox:
        t = now_ns / msgs.NS_PER_S
        active = self.plan.active(t)
        result: Outbox = []
        for topic, msg in out:
            keep: msgs.Message | None = msg
            for i, fault in enumerate(self.plan.faults):
                if keep is None:
                    break
                if fault in active:
                    keep = self._apply(i, fault, topic, keep, now_ns, t)
            if keep is not None:
                result.append((topic, keep))
        # a reorder fault that ended sends the frame it still held
        for i, fault in enumerate(self.plan.faults):
            if i in self._swap and fault not in active:
                self._hold(now_ns, "camera/stereo", self._swap.pop(i))
        due = sorted((h for h in self._held if h[0] <= now_ns), key=lambda h: h[:2])
        self._held = [h for h in self._held if h[0] > now_ns]
        result = [(topic, msg) for _, _, topic, msg in due] + result  # what was held up comes first
        dead = [f for f in self.plan.faults if f.kind == "camera_right_dead"]
        if dead and not any(f in active for f in dead):  # the last right image before a freeze
            for topic, msg in out:
                if topic == "camera/stereo":
                    self._good_right = msg.right
        return self._stamp_shift(result, active, t)

    def _stamp_shift(self, out: Outbox, active: list[Fault], t: float) -> Outbox:
        steps = [f for f in active if f.kind == "clock_step"]
        if not steps:
            return out
        shift = sum(int(round(f.params["step_s"] * msgs.NS_PER_S)) for f in steps)
        res = []
        for topic, msg in out:
            for f in steps:
                self._hit(f, t)
            res.append((topic, msgspec.structs.replace(msg, stamp_ns=max(0, msg.stamp_ns + shift))))
        return res

    def _apply(self, i: int, fault: Fault, topic: str, msg: msgs.Message, now_ns: int, t: float) -> msgs.Message | None:
        kind, p = fault.kind, fault.params
        if kind in CAMERA_KINDS and topic == "camera/stereo":
            self._hit(fault, t)
            if kind == "camera_stop":
                return None
            if kind == "camera_late":
                self._hold(msg.stamp_ns + int(round(p["delay_s"] * msgs.NS_PER_S)), topic, msg)
                return None
            if kind == "camera_reorder":
                if i in self._swap:
                    self._hold(now_ns + 1, topic, self._swap.pop(i))  # the older one at the next step, after this one
                    return msg
                self._swap[i] = msg
                return None
            if kind == "camera_corrupt":
                if p["mode"] == "noise":
                    return msgspec.structs.replace(msg, left=self.rng.integers(0, 256, msg.left.shape, dtype=np.uint8),
                                                   right=self.rng.integers(0, 256, msg.right.shape, dtype=np.uint8))
                c = msg.camera
                info = msgs.CameraInfo(width=(c.width + 1) // 2, height=(c.height + 1) // 2, fx=c.fx / 2, fy=c.fy / 2,
                                       cx=c.cx / 2, cy=c.cy / 2, baseline_m=c.baseline_m)
                return msgs.StereoFrame(left=np.ascontiguousarray(msg.left[::2, ::2]),
                                        right=np.ascontiguousarray(msg.right[::2, ::2]), camera=info, stamp_ns=msg.stamp_ns)
            if kind == "camera_right_dead":
                if p["mode"] == "black":
                    right = np.zeros_like(msg.right)
                elif p["mode"] == "constant":
                    right = np.full_like(msg.right, 128)
                else:
                    right = msg.right if self._good_right is None else self._good_right
                return msgspec.structs.replace(msg, right=right)
        if kind in GPS_KINDS and topic == "sensors/nmea":
            self._hit(fault, t)
            if kind == "gps_no_fix":
                return None if p["mode"] == "silent" else msgspec.structs.replace(msg, text=rewrite_nmea(msg.text, no_fix=True))
            dist = p["offset_m"] if kind == "gps_jump" else p["rate_mps"] * (t - fault.start_s)
            b = math.radians(p["bearing_deg"])
            text = rewrite_nmea(msg.text, east_m=dist * math.sin(b), north_m=dist * math.cos(b))
            return msgspec.structs.replace(msg, text=text)
        return msg
