import numpy as np
import pytest

from sarbot.navigation.geodesy import LocalFrame


def test_datum_is_origin_and_known_distances():
    fr = LocalFrame(50.844, 4.396, 0.0)
    e, n, u = fr.to_enu(50.844, 4.396)
    assert (e, n, u) == pytest.approx((0.0, 0.0, 0.0), abs=1e-6)
    # 0.001 deg of latitude at 50.8 deg N: meridian arc 111.245 m/deg (WGS-84)
    e, n, _ = fr.to_enu(50.845, 4.396)
    assert n == pytest.approx(111.245, abs=0.05) and abs(e) < 1e-6
    # 0.001 deg of longitude: (pi/180) * N(phi) * cos(phi) / 1000 = 70.44 m
    e, n, _ = fr.to_enu(50.844, 4.397)
    assert e == pytest.approx(70.44, abs=0.05)


def test_round_trip_arrays():
    fr = LocalFrame(-33.9, 18.4, 12.0)
    e = np.array([0.0, 150.0, -420.5])
    n = np.array([10.0, -75.0, 1000.0])
    lat, lon, alt = fr.to_geodetic(e, n, 0.0)
    e2, n2, u2 = fr.to_enu(lat, lon, alt)
    assert np.allclose(e2, e, atol=1e-6) and np.allclose(n2, n, atol=1e-6) and np.allclose(u2, 0.0, atol=1e-6)


@pytest.mark.parametrize("lat, lon, msg", [(91.0, 0.0, "latitude"), (0.0, 180.5, "longitude"),
                                           (float("nan"), 0.0, "finite")])
def test_bad_coordinates_rejected(lat, lon, msg):
    fr = LocalFrame(0.0, 0.0)
    with pytest.raises(ValueError, match=msg):
        fr.to_enu(lat, lon)


def test_bad_datum_rejected():
    with pytest.raises(ValueError, match="datum"):
        LocalFrame(95.0, 0.0)
