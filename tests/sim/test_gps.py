import numpy as np
import pytest

from sarbot.config import SimConfig
from sarbot.navigation.geodesy import LocalFrame
from sarbot.navigation.nmea import parse_nmea
from sarbot.sim.gps import GpsReceiver, format_gga, format_rmc, nmea_checksum


def test_nmea_sentences_parse_back():
    frame = LocalFrame(50.844, 4.396, 60.0)
    gps = GpsReceiver(frame, np.random.default_rng(0), SimConfig(gps_sigma_m=0.0, gps_bias_sigma_m=0.0))
    fix = gps.fix(3_723_450_000_000, 12.0, -7.5, 0.5, speed_mps=0.8, yaw_rad=np.pi / 2)  # heading north
    gga, rmc = format_gga(fix), format_rmc(fix)
    assert gga.startswith("$GPGGA,010203.45,") and rmc.startswith("$GPRMC,010203.45,A,")
    body, cs = gga[1:].split("*")
    assert nmea_checksum(body) == cs
    for sentence in (gga, rmc):
        parsed = parse_nmea(sentence)
        assert parsed.valid
        assert parsed.lat_deg == pytest.approx(fix.lat_deg, abs=2e-7)
        assert parsed.lon_deg == pytest.approx(fix.lon_deg, abs=2e-7)
    e, n, _ = frame.to_enu(fix.lat_deg, fix.lon_deg, fix.alt_m)
    assert (e, n) == pytest.approx((12.0, -7.5), abs=1e-3)
    assert parse_nmea(rmc).course_rad == pytest.approx(0.0, abs=1e-3)  # north
    assert parse_nmea(rmc).speed_mps == pytest.approx(0.8, abs=0.01)


def test_noise_statistics_and_determinism():
    frame = LocalFrame(50.844, 4.396, 0.0)
    cfg = SimConfig(gps_sigma_m=0.5, gps_bias_sigma_m=0.0)
    a = GpsReceiver(frame, np.random.default_rng(5), cfg)
    b = GpsReceiver(frame, np.random.default_rng(5), cfg)
    fa = [a.fix(i * 200_000_000, 0.0, 0.0, 0.0) for i in range(2000)]
    fb = [b.fix(i * 200_000_000, 0.0, 0.0, 0.0) for i in range(2000)]
    assert fa == fb
    east = np.array([f.east_m for f in fa])
    assert np.std(east) == pytest.approx(0.5, rel=0.1)
    assert abs(np.mean(east)) < 0.05


def test_bad_noise_parameters():
    with pytest.raises(ValueError, match="gps_sigma_m"):
        SimConfig(gps_sigma_m=-1.0)  # the receiver's noise sizes are validated where they are stated


def test_the_default_receiver_is_a_differential_gps_and_says_so():
    frame = LocalFrame(50.844, 4.396, 0.0)
    errors = []
    for seed in range(400):  # one fix of each of many receivers: white noise and bias drawn afresh
        f = GpsReceiver(frame, np.random.default_rng(seed)).fix(0, 3.0, -2.0, 0.0)
        errors.append(np.hypot(f.east_m - 3.0, f.north_m + 2.0))
    assert 0.7 < np.percentile(errors, 95) < 1.1  # sub-metre, as config.SimConfig states
    assert parse_nmea(format_gga(f)).quality == 2
    standalone = SimConfig(gps_sigma_m=0.5, gps_bias_sigma_m=0.8, gps_differential=False)
    g = GpsReceiver(frame, np.random.default_rng(0), standalone).fix(0, 0.0, 0.0, 0.0)
    assert parse_nmea(format_gga(g)).quality == 1
