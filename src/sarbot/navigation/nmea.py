"""NMEA 0183 input for real GNSS receivers (GGA, RMC), parsed with pynmea2.

:func:`parse_nmea` returns a :class:`sarbot.msgs.GnssFix` for a GGA or RMC sentence —
with ``valid=False`` when the receiver says it has no fix (GGA quality 0, RMC status
V or mode N), ``time_utc_s`` the receiver's time in seconds since midnight UTC and ``stamp_ns``
when the sentence was received — and raises ``ValueError`` with the reason for anything else: a bad
or missing checksum, garbage, non-ASCII or control characters, a sentence type sarbot does not use,
the wrong number of fields, and every field that is not what NMEA says it is (never a valid fix with
wrong numbers): latitude ``ddmm.mmmm`` / longitude ``dddmm.mmmm`` with minutes below 60, within 90° /
180°, hemisphere N/S, E/W; time ``hhmmss.ss``; GGA quality 0–8, satellites and HDOP ≥ 0, altitude
in metres (finite, plausible); RMC status A/V, speed ≥ 0 knots, course in [0, 360) degrees
(360.0, a rounded 359.95+, is 0). No other exception leaves it.
Latitude/longitude in degrees (WGS-84), altitude in metres (above mean sea level, as GGA gives it),
speed in m/s, course in radians clockwise from true north (as NMEA gives it).
"""

from __future__ import annotations

import datetime as dt
import math
import operator
import re

import pynmea2

from sarbot.msgs import GnssFix

KNOT_MPS = 1852.0 / 3600.0
SUPPORTED = ("GGA", "RMC")
MAX_LENGTH = 120  # NMEA 0183 says 82 characters with the line end; some receivers send longer ones
# fields after the address: GGA 14; RMC 11 (NMEA 2.2), 12 (2.3: mode), 13 (4.1: navigational status)
FIELD_COUNTS = {"GGA": (14,), "RMC": (11, 12, 13)}
MAX_SPEED_KN = 1000.0  # receivers report no fix above 1000 knots (export limits); a ground robot far less
ALT_RANGE_M = (-1000.0, 100_000.0)

_LAT = re.compile(r"^(\d{1,2})(\d{2}(?:\.\d*)?)$")  # ddmm.mmmm
_LON = re.compile(r"^(\d{1,3})(\d{2}(?:\.\d*)?)$")  # dddmm.mmmm
_TIME = re.compile(r"^(\d{2})(\d{2})(\d{2}(?:\.\d*)?)$")  # hhmmss.ss
_DATE = re.compile(r"^(\d{2})(\d{2})(\d{2})$")  # ddmmyy
_UNSIGNED = re.compile(r"^\d+(?:\.\d*)?$|^\.\d+$")  # a decimal without sign or exponent
_SIGNED = re.compile(r"^[-+]?(?:\d+(?:\.\d*)?|\.\d+)$")


def _number(x: str, what: str, signed: bool = False) -> float | None:
    """A decimal field (``None`` when empty); ValueError for anything else (no ``nan``, ``1e3``, ``-``)."""
    if x == "":
        return None
    if not (_SIGNED if signed else _UNSIGNED).match(x):
        raise ValueError(f"{what} {x!r} is not a {'' if signed else 'non-negative '}decimal number")
    return float(x)


def _count(x: str, what: str, hi: int | None = None) -> int | None:
    if x == "":
        return None
    if not x.isdigit() or len(x) > 4:
        raise ValueError(f"{what} {x!r} is not a whole number")
    n = int(x)
    if hi is not None and n > hi:
        raise ValueError(f"{what} {n} is out of range, expected 0 to {hi}")
    return n


def _time(x: str) -> float | None:
    """``hhmmss.ss`` as seconds since midnight (``None`` when empty)."""
    if x == "":
        return None
    m = _TIME.match(x)
    if not m or int(m[1]) > 23 or int(m[2]) > 59 or float(m[3]) >= 61.0:  # 60.x: a leap second
        raise ValueError(f"time {x!r} is not hhmmss.ss (UTC)")
    return int(m[1]) * 3600.0 + int(m[2]) * 60.0 + float(m[3])


def parse_angle(value: str, hemi: str, lon: bool) -> float:
    """Degrees of an NMEA ``(d)ddmm.mmmm`` field and its hemisphere (negative S, W); ValueError naming what is wrong."""
    what, pattern, limit, hemis = ("longitude", _LON, 180.0, "EW") if lon else ("latitude", _LAT, 90.0, "NS")
    m = pattern.match(value)
    if not m:
        raise ValueError(f"{what} {value!r} is not {'ddd' if lon else 'dd'}mm.mmmm")
    deg, minutes = int(m[1]), float(m[2])
    if minutes >= 60.0:
        raise ValueError(f"{what} {value!r} has {minutes:g} minutes, expected less than 60")
    out = deg + minutes / 60.0
    if out > limit:
        raise ValueError(f"{what} {value!r} is {out:.6f} degrees, expected at most {limit:g}")
    if len(hemi) != 1 or hemi not in hemis:
        raise ValueError(f"{what} hemisphere {hemi!r}, expected {hemis[0]} or {hemis[1]}")
    return -out if hemi in "SW" else out


def _position(f: list[str]) -> tuple[float, float]:
    """(lat, lon) degrees from the four fields lat, N/S, lon, E/W."""
    if not f[0] or not f[2]:
        raise ValueError("position fields missing in a fix")
    return parse_angle(f[0], f[1], lon=False), parse_angle(f[2], f[3], lon=True)


def parse_nmea(sentence: str, stamp_ns: int = 0) -> GnssFix:
    """Parse one NMEA 0183 sentence (``$..GGA`` or ``$..RMC``, checksum required) received at
    ``stamp_ns`` (integer ns; 0 when the receive time is not known). ValueError with the reason
    for anything that is not such a sentence (see the module's doc); no other exception."""
    if not isinstance(sentence, str):
        raise ValueError(f"NMEA sentence must be a str, got {type(sentence).__name__}")
    try:
        stamp = -1 if isinstance(stamp_ns, bool) else operator.index(stamp_ns)
    except TypeError:
        stamp = -1
    if stamp < 0:
        raise ValueError(f"stamp_ns must be an integer >= 0 (ns), got {stamp_ns!r}")
    stamp_ns = stamp
    text = sentence.strip()
    if not text:
        raise ValueError("empty NMEA sentence")
    if len(text) > MAX_LENGTH:
        raise ValueError(f"NMEA sentence rejected: {len(text)} characters, expected at most {MAX_LENGTH}: {text[:40]!r}...")
    if not (text.isascii() and text.isprintable()):
        raise ValueError(f"malformed NMEA sentence (non-ASCII or control characters): {text[:82]!r}")
    if not text.startswith("$"):
        raise ValueError(f"malformed NMEA sentence (expected '$' first): {text!r}")
    try:
        msg = pynmea2.parse(text, check=True)
    except pynmea2.ChecksumError as err:
        raise ValueError(f"NMEA sentence rejected, bad checksum ({err.args[0]}): {text!r}") from None
    except pynmea2.ParseError as err:
        why = err.args[0][0] if err.args and isinstance(err.args[0], tuple) and err.args[0] else (err.args or ["?"])[0]
        raise ValueError(f"malformed NMEA sentence ({why}): {text!r}") from None
    except Exception as err:  # noqa: BLE001 - pynmea2 on hostile input: its error is the reason, never ours
        raise ValueError(f"malformed NMEA sentence ({type(err).__name__}: {err}): {text!r}") from None
    kind = getattr(msg, "sentence_type", "")
    if kind not in SUPPORTED:
        raise ValueError(f"unsupported NMEA sentence type {kind!r}; expected one of {SUPPORTED}")
    fields = [str(x) for x in getattr(msg, "data", [])]
    if len(fields) not in FIELD_COUNTS[kind]:
        want = " or ".join(map(str, FIELD_COUNTS[kind]))
        raise ValueError(f"malformed NMEA {kind}: {len(fields)} fields, expected {want}: {text!r}")
    try:
        return (_from_gga if kind == "GGA" else _from_rmc)(fields, stamp_ns)
    except (ValueError, TypeError, ArithmeticError) as err:  # MessageError is a ValueError
        raise ValueError(f"malformed NMEA {kind} fields ({err}): {text!r}") from None


def _from_gga(f: list[str], stamp_ns: int) -> GnssFix:
    # time, lat, N/S, lon, E/W, quality, satellites, HDOP, altitude, M, geoid separation, M, DGPS age, station
    if f[5] == "":
        raise ValueError("fix quality missing")
    quality = _count(f[5], "fix quality", hi=8)
    base = dict(sentence="GGA", quality=quality, num_satellites=_count(f[6], "satellites", hi=99),
                hdop=_number(f[7], "HDOP"), time_utc_s=_time(f[0]), stamp_ns=stamp_ns)
    if not quality:
        return GnssFix(valid=False, **base)
    lat, lon = _position(f[1:5])
    alt = _number(f[8], "altitude", signed=True)
    if alt is not None and (f[9] != "M" or not ALT_RANGE_M[0] <= alt <= ALT_RANGE_M[1]):
        raise ValueError(f"altitude {f[8]} {f[9]!r}, expected metres (M) in [{ALT_RANGE_M[0]:g}, {ALT_RANGE_M[1]:g}]")
    return GnssFix(valid=True, lat_deg=lat, lon_deg=lon, alt_m=alt, **base)


def _from_rmc(f: list[str], stamp_ns: int) -> GnssFix:
    # time, status, lat, N/S, lon, E/W, speed (kn), course (deg), date, variation, E/W[, mode[, nav status]]
    when = dict(time_utc_s=_time(f[0]), stamp_ns=stamp_ns)
    if f[1] not in ("A", "V"):
        raise ValueError(f"status {f[1]!r}, expected A (valid) or V (no fix)")
    if f[8] and not (_DATE.match(f[8]) and 1 <= int(f[8][:2]) <= 31 and 1 <= int(f[8][2:4]) <= 12):
        raise ValueError(f"date {f[8]!r} is not ddmmyy")
    if f[1] != "A" or (len(f) > 11 and f[11] == "N"):  # mode N: data not valid
        return GnssFix(sentence="RMC", valid=False, **when)
    lat, lon = _position(f[2:6])
    spd = _number(f[6], "speed")
    if spd is not None and spd > MAX_SPEED_KN:
        raise ValueError(f"speed {spd:g} knots, expected 0 to {MAX_SPEED_KN:g}")
    crs = _number(f[7], "course")
    if crs is not None:
        if crs > 360.0:
            raise ValueError(f"course {crs:g} degrees, expected 0 to 360")
        crs %= 360.0  # 360.0: 359.95 and more, rounded
    return GnssFix(sentence="RMC", valid=True, lat_deg=lat, lon_deg=lon,
                   speed_mps=None if spd is None else spd * KNOT_MPS,
                   course_rad=None if crs is None else math.radians(crs), **when)


def _ddmm(value_deg: float, lon: bool) -> tuple[str, str]:
    hemi = ("E" if value_deg >= 0 else "W") if lon else ("N" if value_deg >= 0 else "S")
    a = abs(value_deg)
    deg = int(a)
    minutes = (a - deg) * 60.0
    if round(minutes, 6) >= 60.0:
        deg, minutes = deg + 1, 0.0
    return (f"{deg:03d}" if lon else f"{deg:02d}") + f"{minutes:09.6f}", hemi


def format_gga(lat_deg: float, lon_deg: float, alt_m: float, time_utc_s: float, quality: int = 1,
               num_satellites: int = 8, hdop: float = 0.9) -> str:
    """A GGA sentence (with checksum, rendered by pynmea2) — for simulated receivers and tests;
    ``time_utc_s`` seconds since midnight UTC (written to the hundredth, truncated)."""
    time_utc = (dt.datetime.min + dt.timedelta(seconds=float(time_utc_s) % 86400.0)).time()
    lat, ns = _ddmm(lat_deg, lon=False)
    lon, ew = _ddmm(lon_deg, lon=True)
    fields = (time_utc.strftime("%H%M%S.%f")[:9], lat, ns, lon, ew, str(int(quality)), f"{num_satellites:02d}",
              f"{hdop:.1f}", f"{alt_m:.2f}", "M", "0.0", "M", "", "")
    return str(pynmea2.GGA("GP", "GGA", fields))
