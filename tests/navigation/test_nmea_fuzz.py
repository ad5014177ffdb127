"""NMEA sentences from hostile receivers (issue 20): random text, every truncation, valid sentences
with one field replaced (with a correct checksum, so only the field checks stand between it and a
fix), and the sentences sarbot's own receivers write. :func:`parse_nmea` either refuses with a
``ValueError`` naming the reason or gives a fix whose numbers are the sentence's (an independent
reading of its fields); never another exception, never a valid fix with wrong numbers."""

from __future__ import annotations

import math
import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sarbot.msgs import GnssFix
from sarbot.navigation.nmea import KNOT_MPS, format_gga, parse_nmea

SETTINGS = settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
GGA = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47"
RMC = "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A"


def _checksum(body: str) -> str:
    c = 0
    for ch in body:
        c ^= ord(ch)
    return f"${body}*{c:02X}"


def _parse(sentence) -> GnssFix | None:
    """The fix, or None when refused with a reason (a ValueError); any other exception fails the test."""
    try:
        fix = parse_nmea(sentence, stamp_ns=5)
    except ValueError as err:
        assert str(err) and "\n" not in str(err)
        return None
    assert isinstance(fix, GnssFix) and fix.stamp_ns == 5
    return fix


_DDMM = re.compile(r"^(\d+)(\d\d(?:\.\d*)?)$")


def _degrees(field: str, hemi: str) -> float:
    """The reference reading of a ddmm.mmmm field: refuses (AssertionError) what NMEA does not allow."""
    m = _DDMM.match(field)
    assert m, field
    d, minutes = int(m[1]), float(m[2])
    assert minutes < 60.0
    return (d + minutes / 60.0) * (-1 if hemi in "SW" else 1)


def _check_against_fields(fix: GnssFix, sentence: str) -> None:
    """A fix parse_nmea gave must hold the numbers its sentence's fields say, and each field be
    what NMEA allows (or the sentence should have been refused)."""
    f = sentence.split("*")[0].split(",")[1:]
    for v in (fix.lat_deg, fix.lon_deg, fix.alt_m, fix.hdop, fix.speed_mps, fix.course_rad, fix.time_utc_s):
        assert v is None or math.isfinite(v)
    if fix.sentence == "GGA":
        assert len(f) == 14
        if not fix.valid:
            return
        assert f[5].isdigit() and 1 <= int(f[5]) <= 8 and fix.quality == int(f[5])
        lat, lon = _degrees(f[1], f[2]), _degrees(f[3], f[4])
        assert f[2] in ("N", "S") and f[4] in ("E", "W")
        if f[8]:
            assert f[9] == "M" and fix.alt_m == pytest.approx(float(f[8]))
        if f[7]:
            assert float(f[7]) >= 0 and fix.hdop == float(f[7])
    else:
        assert len(f) in (11, 12, 13)
        if not fix.valid:
            return
        assert f[1] == "A"
        lat, lon = _degrees(f[2], f[3]), _degrees(f[4], f[5])
        assert f[3] in ("N", "S") and f[5] in ("E", "W")
        if f[6]:
            assert float(f[6]) >= 0 and fix.speed_mps == pytest.approx(float(f[6]) * KNOT_MPS)
        if f[7]:
            crs = float(f[7])
            assert 0.0 <= crs <= 360.0 and fix.course_rad == pytest.approx(math.radians(crs % 360.0))
        assert 0.0 <= fix.course_rad < 2 * math.pi if fix.course_rad is not None else True
    assert -90.0 <= lat <= 90.0 and -180.0 <= lon <= 180.0
    assert fix.lat_deg == pytest.approx(lat, abs=1e-12) and fix.lon_deg == pytest.approx(lon, abs=1e-12)
    if fix.time_utc_s is not None:
        t = f[0]
        assert 0 <= int(t[:2]) <= 23 and 0 <= int(t[2:4]) <= 59 and 0 <= float(t[4:]) < 61
        assert fix.time_utc_s == pytest.approx(int(t[:2]) * 3600 + int(t[2:4]) * 60 + float(t[4:]))


# ------------------------------------------------------------------------ random and truncated text

@SETTINGS
@given(st.one_of(st.text(max_size=200), st.binary(max_size=100).map(lambda b: b.decode("latin-1")),
                 st.text(alphabet="$GPAMCR,.*0123456789NSEW-", max_size=90)))
def test_random_text_is_refused_with_a_reason_or_parsed(text):
    fix = _parse(text)
    if fix is not None:
        _check_against_fields(fix, text.strip())


@SETTINGS
@given(st.one_of(st.integers(), st.none(), st.binary(max_size=20), st.lists(st.text(max_size=5), max_size=3)))
def test_what_is_not_text_is_refused(obj):
    assert _parse(obj) is None


@pytest.mark.parametrize("sentence", [GGA, RMC, format_gga(-33.86, -151.21, 12.5, 3723.25),
                                      "$GPGGA,,,,,,0,00,,,M,,M,,*66"], ids=["gga", "rmc", "gga-sw", "gga-nofix"])
def test_every_truncation_is_refused(sentence):
    for cut in range(len(sentence)):
        assert _parse(sentence[:cut]) is None, sentence[:cut]


# ------------------------------------------------------------------------ one field replaced

_FIELD = st.one_of(
    st.text(alphabet="0123456789.-+eEnaifNSEWAVM ", max_size=12),
    st.sampled_from(["", "-5", "nan", "inf", "-inf", "1e3", "999", "360", "360.0", "359.99", "4875.038", "9107.038",
                     "18131.000", "-4807.038", "4807.038", "01131.000", "0", "9", "08", "-1", "A", "V", "N", "X",
                     "246060", "235960.5", "123519.", "+0.5", ".5", "0x10", "1_000", "٣", "\u00e9"]),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-10**6, 10**6).map(str),
)


@SETTINGS
@given(base=st.sampled_from([GGA, RMC, RMC.replace(",W*6A", ",W,A*00"), "$GPGGA,,,,,,0,00,,,M,,M,,*66"]),
       pick=st.integers(0, 20), value=_FIELD, extra=st.integers(-2, 2))
def test_a_field_replaced_gives_the_sentences_numbers_or_a_reason(base, pick, value, extra):
    fields = base[1:].split("*")[0].split(",")
    i = 1 + pick % (len(fields) - 1)
    fields[i] = value.replace(",", "").replace("*", "")
    if extra > 0:
        fields += [""] * extra
    elif extra < 0:
        fields = fields[:extra]
    sentence = _checksum(",".join(fields))
    fix = _parse(sentence)
    if fix is not None:
        _check_against_fields(fix, sentence)


@pytest.mark.parametrize("field, value, reason", [
    (2, "4875.038", "minutes"), (2, "9107.038", "at most 90"), (4, "18131.000", "at most 180"),
    (2, "-4807.038", "latitude"), (2, "nan", "latitude"), (3, "X", "hemisphere"), (1, "996519", "time"),
    (6, "x", "fix quality"), (6, "9", "fix quality"), (8, "-0.9", "HDOP"), (8, "nan", "HDOP"),
    (9, "inf", "altitude"), (9, "1e9", "altitude"), (10, "F", "altitude"),
])
def test_gga_fields_out_of_range_are_refused(field, value, reason):
    f = GGA[1:].split("*")[0].split(",")
    f[field] = value
    with pytest.raises(ValueError, match=reason):
        parse_nmea(_checksum(",".join(f)))


@pytest.mark.parametrize("field, value, reason", [
    (7, "-5", "speed"), (7, "1e3", "speed"), (7, "5000", "speed"), (8, "999", "course"), (8, "-1", "course"),
    (8, "360.5", "course"), (2, "B", "status"), (9, "320394", "date"),
])
def test_rmc_fields_out_of_range_are_refused(field, value, reason):
    f = RMC[1:].split("*")[0].split(",")
    f[field] = value
    with pytest.raises(ValueError, match=reason):
        parse_nmea(_checksum(",".join(f)))


@pytest.mark.parametrize("sentence, reason", [
    (_checksum("GPGGA,123519,4807.038,N,01131.000,E,1,08"), "7 fields, expected 14"),
    (_checksum("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,,,"), "16 fields"),
    (_checksum("GPRMC,123519,A,4807.038,N,01131.000,E"), "6 fields"),
    (_checksum("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,\u00e9"), "non-ASCII"),
    (GGA.replace("123519", "12\x0019"), "control characters"),
    ("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47", "expected '\\$' first"),
    (GGA + " " * 100, None), (GGA[:-2] + "ZZ", "malformed"), (GGA[:-2] + "00", "bad checksum"), ("$" + "A" * 200, "at most 120"),
])
def test_wrong_field_counts_characters_and_checksums_are_refused(sentence, reason):
    if reason is None:  # trailing blanks (a line end) are not part of the sentence
        assert parse_nmea(sentence).valid
        return
    with pytest.raises(ValueError, match=reason):
        parse_nmea(sentence)


def test_a_course_of_360_rounded_is_north():
    f = RMC[1:].split("*")[0].split(",")
    f[8] = "360.0"
    assert parse_nmea(_checksum(",".join(f))).course_rad == 0.0


# ------------------------------------------------------------------------ what sarbot's receivers write

@SETTINGS
@given(lat=st.floats(-89.999, 89.999), lon=st.floats(-179.999, 179.999), alt=st.floats(-400, 9000),
       t=st.floats(0, 86399.99))
def test_format_gga_round_trips(lat, lon, alt, t):
    fix = parse_nmea(format_gga(lat, lon, alt, t))
    assert fix.valid and fix.lat_deg == pytest.approx(lat, abs=1e-7) and fix.lon_deg == pytest.approx(lon, abs=1e-7)
    assert fix.alt_m == pytest.approx(alt, abs=0.006)


@SETTINGS
@given(lat=st.floats(-89.9, 89.9), lon=st.floats(-179.9, 179.9), speed=st.floats(0, 3.0),
       course=st.floats(0, 2 * math.pi, exclude_max=True), stamp=st.integers(0, 10**14))
def test_the_simulated_receivers_sentences_parse(lat, lon, speed, course, stamp):
    """Both sentences the simulated receiver writes parse to its fix (its RMC course 359.96° is written
    360.0: north, not refused)."""
    from sarbot.sim.gps import GpsFix, format_rmc
    from sarbot.sim.gps import format_gga as sim_gga

    gps = GpsFix(stamp_ns=stamp, lat_deg=lat, lon_deg=lon, alt_m=12.0, east_m=0.0, north_m=0.0, hdop=0.9,
                 speed_mps=speed, course_rad=course)
    gga, rmc = parse_nmea(sim_gga(gps)), parse_nmea(format_rmc(gps))
    for fix in (gga, rmc):
        assert fix.valid and fix.lat_deg == pytest.approx(lat, abs=1e-6) and fix.lon_deg == pytest.approx(lon, abs=1e-6)
    assert rmc.speed_mps == pytest.approx(speed, abs=0.01)
    assert math.cos(rmc.course_rad - course) > math.cos(math.radians(0.1))
