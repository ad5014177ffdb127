"""WGS-84 geodetic coordinates ↔ a local ENU frame at a datum (pymap3d does the geodesy).

The map frame is ENU at the datum (REP 105): x = east, y = north, z = up, metres.
Latitude and longitude are in degrees (``_deg``), heights in metres above the
WGS-84 ellipsoid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pymap3d

_WGS84 = pymap3d.Ellipsoid.from_name("wgs84")


def check_lat_lon(lat_deg, lon_deg, what: str = "point") -> None:
    """Raise ``ValueError`` unless latitude ∈ [−90, 90] and longitude ∈ [−180, 180] (degrees, finite)."""
    lat = np.asarray(lat_deg, dtype=float)
    lon = np.asarray(lon_deg, dtype=float)
    if not (np.all(np.isfinite(lat)) and np.all(np.isfinite(lon))):
        raise ValueError(f"{what}: latitude/longitude must be finite numbers, got ({lat_deg}, {lon_deg})")
    if np.any(np.abs(lat) > 90.0):
        raise ValueError(f"{what}: latitude {lat_deg} out of range, expected degrees in [-90, 90]")
    if np.any(np.abs(lon) > 180.0):
        raise ValueError(f"{what}: longitude {lon_deg} out of range, expected degrees in [-180, 180]")


@dataclass(frozen=True)
class LocalFrame:
    """A local ENU tangent frame at the datum (``lat0_deg``, ``lon0_deg``, ``alt0_m``) on WGS-84."""

    lat0_deg: float
    lon0_deg: float
    alt0_m: float = 0.0

    def __post_init__(self) -> None:
        check_lat_lon(self.lat0_deg, self.lon0_deg, "datum")
        if abs(self.lat0_deg) > 89.9:
            raise ValueError(f"datum latitude {self.lat0_deg} is too close to a pole for a local ENU map")
        if not np.isfinite(self.alt0_m):
            raise ValueError(f"datum altitude must be finite, got {self.alt0_m}")

    @classmethod
    def from_config(cls, cfg) -> "LocalFrame":
        """From a :class:`sarbot.config.NavigationConfig`."""
        return cls(cfg.datum_lat_deg, cfg.datum_lon_deg, cfg.datum_alt_m)

    def to_enu(self, lat_deg, lon_deg, alt_m=None):
        """(east, north, up) in metres of geodetic point(s); ``alt_m=None`` means the datum's height."""
        check_lat_lon(lat_deg, lon_deg)
        alt = self.alt0_m if alt_m is None else alt_m
        e, n, u = pymap3d.geodetic2enu(lat_deg, lon_deg, alt, self.lat0_deg, self.lon0_deg, self.alt0_m,
                                       ell=_WGS84, deg=True)
        return _out(e), _out(n), _out(u)

    def to_geodetic(self, east_m, north_m, up_m=0.0):
        """(lat_deg, lon_deg, alt_m) of ENU point(s) in metres."""
        e = np.asarray(east_m, dtype=float)
        n = np.asarray(north_m, dtype=float)
        if not (np.all(np.isfinite(e)) and np.all(np.isfinite(n)) and np.all(np.isfinite(up_m))):
            raise ValueError(f"ENU coordinates must be finite, got ({east_m}, {north_m}, {up_m})")
        lat, lon, alt = pymap3d.enu2geodetic(east_m, north_m, up_m, self.lat0_deg, self.lon0_deg, self.alt0_m,
                                             ell=_WGS84, deg=True)
        return _out(lat), _out(lon), _out(alt)


def _out(x):
    a = np.asarray(x, dtype=float)
    return float(a) if a.ndim == 0 else a
