"""Simulated GPS receiver: noisy WGS-84 fixes at the datum, as numbers and as NMEA 0183 sentences.

The error model is a slowly wandering bias (first-order Gauss–Markov, ``gps_bias_sigma_m``
stationary spread, ``gps_bias_tau_s`` correlation time) plus white noise (``gps_sigma_m``) per fix,
in the horizontal plane; height gets twice the horizontal noise. Randomness comes only from
the ``rng`` given at construction.
"""

from __future__ import annotations

import datetime as dt
import math
from dataclasses import dataclass

import numpy as np

from sarbot.config import SimConfig
from sarbot.navigation.geodesy import LocalFrame


@dataclass(frozen=True)
class GpsFix:
    stamp_ns: int
    lat_deg: float
    lon_deg: float
    alt_m: float
    east_m: float  # the noisy fix in the map frame (ENU)
    north_m: float
    hdop: float
    speed_mps: float
    course_rad: float  # clockwise from true north, as NMEA reports it
    num_satellites: int = 9
    quality: int = 1


def nmea_checksum(body: str) -> str:
    """Two hex digits: XOR of the characters between '$' and '*'."""
    c = 0
    for ch in body:
        c ^= ord(ch)
    return f"{c:02X}"


def ddmm(value_deg: float, lon: bool, decimals: int = 5) -> tuple[str, str]:
    """An NMEA angle field and its hemisphere: ``(d)ddmm.mmmmm`` with ``decimals`` decimals of minutes."""
    hemi = ("E" if value_deg >= 0 else "W") if lon else ("N" if value_deg >= 0 else "S")
    a = abs(value_deg)
    deg = int(a)
    minutes = round((a - deg) * 60.0, decimals)
    if minutes >= 60.0:
        deg, minutes = deg + 1, 0.0
    return (f"{deg:03d}" if lon else f"{deg:02d}") + f"{minutes:0{decimals + 3}.{decimals}f}", hemi


def _utc(stamp_ns: int) -> dt.datetime:
    return dt.datetime(2026, 1, 1, tzinfo=dt.timezone.utc) + dt.timedelta(microseconds=stamp_ns // 1000)


def format_gga(fix: GpsFix) -> str:
    """``$GPGGA`` sentence of a fix (time of day from ``stamp_ns`` counted from 2026-01-01 UTC)."""
    t = _utc(fix.stamp_ns)
    lat, ns = ddmm(fix.lat_deg, False)
    lon, ew = ddmm(fix.lon_deg, True)
    body = (f"GPGGA,{t:%H%M%S}.{t.microsecond // 10000:02d},{lat},{ns},{lon},{ew},{fix.quality},"
            f"{fix.num_satellites:02d},{fix.hdop:.1f},{fix.alt_m:.2f},M,47.00,M,,")
    return f"${body}*{nmea_checksum(body)}"


def format_rmc(fix: GpsFix) -> str:
    """``$GPRMC`` sentence of a fix (speed in knots, course in degrees from true north)."""
    t = _utc(fix.stamp_ns)
    lat, ns = ddmm(fix.lat_deg, False)
    lon, ew = ddmm(fix.lon_deg, True)
    knots = fix.speed_mps / 0.514444
    course = math.degrees(fix.course_rad) % 360.0
    body = (f"GPRMC,{t:%H%M%S}.{t.microsecond // 10000:02d},A,{lat},{ns},{lon},{ew},{knots:.2f},{course:.1f},"
            f"{t:%d%m%y},,,A")
    return f"${body}*{nmea_checksum(body)}"


class GpsReceiver:
    """Noisy fixes of a true ENU position at a datum; the error model's sizes are ``config``'s
    ``gps_sigma_m``, ``gps_bias_sigma_m`` and ``gps_bias_tau_s``, its GGA fix quality ``gps_differential``'s
    (the ``sim`` section, validated there)."""

    def __init__(self, frame: LocalFrame, rng: np.random.Generator, config: SimConfig | None = None, hdop: float = 0.9):
        cfg = config or SimConfig()
        sigma_m, bias_sigma_m = cfg.gps_sigma_m, cfg.gps_bias_sigma_m
        self.frame, self.rng = frame, rng
        self.sigma_m, self.bias_sigma_m, self.bias_tau_s, self.hdop = sigma_m, bias_sigma_m, cfg.gps_bias_tau_s, hdop
        self.bias = rng.normal(0.0, bias_sigma_m, 3) * np.array([1, 1, 2])
        self.quality = 2 if cfg.gps_differential else 1  # GGA: 2 a differential fix, 1 a standalone one
        self._last_ns: int | None = None

    def fix(self, stamp_ns: int, east_m: float, north_m: float, up_m: float, speed_mps: float = 0.0,
            yaw_rad: float = 0.0) -> GpsFix:
        """A fix of the true position (ENU, m) at time ``stamp_ns``; ``yaw_rad`` is the heading from east."""
        if self._last_ns is not None:
            dt_s = max(0.0, (stamp_ns - self._last_ns) * 1e-9)
            a = math.exp(-dt_s / self.bias_tau_s)
            self.bias = a * self.bias + math.sqrt(1 - a * a) * self.rng.normal(0.0, self.bias_sigma_m, 3) * np.array([1, 1, 2])
        self._last_ns = stamp_ns
        noise = self.rng.normal(0.0, self.sigma_m, 3) * np.array([1, 1, 2])
        e, n, u = np.array([east_m, north_m, up_m]) + self.bias + noise
        lat, lon, alt = self.frame.to_geodetic(e, n, u)
        course = (math.pi / 2 - yaw_rad) % (2 * math.pi)
        return GpsFix(int(stamp_ns), float(lat), float(lon), float(alt), float(e), float(n), self.hdop,
                      float(abs(speed_mps)), course, quality=self.quality)
